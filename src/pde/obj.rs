//! Boundary curves as Wavefront OBJ polylines (the paper kept its curves in .OBJ files, §3).
//!
//! ```text
//! v x y z            one vertex (mm)
//! l i_1 i_2 … i_M i_1  one closed polyline; a repeated last index closes it and is dropped
//! ```
//!
//! A small reader of just these two statements, each error with its 1-based line number; the
//! other statements of polygonal OBJ (`f`, `vt`, `o`, `g`, …) are skipped, free-form geometry
//! (`cstype`, `curv`, …) is rejected. Coordinates are read as f64, so a write → read round trip
//! is exact. tests/pde_obj.rs cross-checks the reader against the `obj-rs` crate.
//!
//! References: Wavefront OBJ specification (v, l, f statements); paper.md §3 ("These curves are
//! saved in external .OBJ files").

use super::boundary::BoundaryCurve;
use super::BoundaryConditions;
use crate::text::parse_number;
use glam::DVec3;
use std::fmt;
use std::fmt::Write as _;

/// A malformed OBJ text: the 1-based line, what kind of problem, and the reason (English).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ObjError {
    pub line: usize,
    pub kind: ObjProblem,
    pub reason: String,
}

/// What is wrong with an OBJ text, for a message in the page's language.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum ObjProblem {
    /// A statement that is not polygonal OBJ (`given`): most likely not an OBJ file at all.
    NotObj { given: String },
    /// A coordinate that is not a finite number (`nan`, `inf`, `1e999`, a word).
    BadNumber { given: String },
    /// A coordinate beyond [`ObjLimits::max_abs_coordinate_mm`].
    HugeCoordinate { given: String },
    /// More vertices than [`ObjLimits::max_vertices`].
    TooManyVertices,
    /// More polylines than [`ObjLimits::max_curves`] (`found` so far).
    TooManyCurves,
    /// A polyline of more points than [`ObjLimits::max_curve_points`], or more points in all
    /// polylines than [`ObjLimits::max_vertices`] (indices may repeat vertices).
    TooManyPoints,
    /// No `l` element at all.
    NoCurves,
    /// Anything else (bad index, too few points, …): `reason` says what.
    Malformed,
}

/// Limits on an untrusted file (the page's import); [`ObjLimits::NONE`] for trusted text.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ObjLimits {
    /// Vertices (`v`), and points of all polylines together (an `l` may reuse vertices).
    pub max_vertices: usize,
    pub max_abs_coordinate_mm: f64,
    /// Polylines (`l`).
    pub max_curves: usize,
    /// Points of one polyline.
    pub max_curve_points: usize,
}

impl ObjLimits {
    pub const NONE: ObjLimits = ObjLimits {
        max_vertices: usize::MAX,
        max_abs_coordinate_mm: f64::INFINITY,
        max_curves: usize::MAX,
        max_curve_points: usize::MAX,
    };
}

/// A polyline as read: its curve, the line of its `l` element, and whether it was closed (its
/// last index repeats its first, or its last point is its first).
#[derive(Debug, Clone, PartialEq)]
pub struct ReadPolyline {
    pub curve: BoundaryCurve,
    pub line: usize,
    pub closed: bool,
}

impl fmt::Display for ObjError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "OBJ line {}: {}", self.line, self.reason)
    }
}

impl std::error::Error for ObjError {}

fn err<T>(line: usize, reason: impl Into<String>) -> Result<T, ObjError> {
    err_of(line, ObjProblem::Malformed, reason)
}

fn err_of<T>(line: usize, kind: ObjProblem, reason: impl Into<String>) -> Result<T, ObjError> {
    Err(ObjError {
        line,
        kind,
        reason: reason.into(),
    })
}

/// Comment stripping: everything from '#' on.
fn strip_comment(line: &str) -> &str {
    line.find('#').map_or(line, |i| &line[..i])
}

/// A 1-based (or negative, relative) OBJ vertex index checked against the `count` defined so far.
fn check_index(tok: &str, count: usize, line: usize) -> Result<usize, ObjError> {
    if tok.is_empty() {
        return err(line, "missing vertex index");
    }
    let Ok(idx) = tok.parse::<i64>() else {
        return err(line, format!("bad vertex index '{tok}'"));
    };
    let n = count as i64;
    if idx == 0 || idx > n || idx < -n {
        return err(
            line,
            format!("vertex index {idx} out of range ({count} defined before this line)"),
        );
    }
    Ok(if idx > 0 { idx - 1 } else { n + idx } as usize)
}

/// Statements of polygonal OBJ that carry nothing for curves: skipped.
const SKIPPED: [&str; 10] = ["vt", "vn", "vp", "f", "fo", "p", "o", "s", "mg", "mtllib"];

/// Curves with the line number of each polyline, and the file's last line.
fn read_with_lines(text: &str) -> Result<(Vec<BoundaryCurve>, Vec<usize>, usize), ObjError> {
    let (polylines, last) = read_polylines(text, ObjLimits::NONE)?;
    let lines = polylines.iter().map(|p| p.line).collect();
    Ok((
        polylines.into_iter().map(|p| p.curve).collect(),
        lines,
        last,
    ))
}

/// Every polyline of an OBJ text within `limits`, and the file's last line.
pub fn read_polylines(
    text: &str,
    limits: ObjLimits,
) -> Result<(Vec<ReadPolyline>, usize), ObjError> {
    let mut vertices = Vec::new();
    let mut polylines = Vec::new();
    let mut points_read = 0usize;
    let mut lines = text.lines().enumerate();
    let mut last_line = 0;
    while let Some((i, raw)) = lines.next() {
        let line = i + 1;
        last_line = line;
        let mut buf = strip_comment(raw).to_string();
        // Backslash continuation joins the next line.
        while let Some(stripped) = buf.strip_suffix('\\') {
            let mut joined = stripped.to_string();
            joined.push(' ');
            match lines.next() {
                Some((k, next)) => {
                    last_line = k + 1;
                    joined.push_str(strip_comment(next));
                }
                None => return err(line, "line continuation '\\' at the end of the file"),
            }
            buf = joined;
        }
        let toks: Vec<&str> = buf.split_whitespace().collect();
        let Some((&stmt, args)) = toks.split_first() else {
            continue;
        };
        match stmt {
            "v" => {
                if !(3..=4).contains(&args.len()) {
                    return err(
                        line,
                        format!("vertex needs 3 or 4 numbers, found {}", args.len()),
                    );
                }
                if vertices.len() >= limits.max_vertices {
                    return err_of(
                        line,
                        ObjProblem::TooManyVertices,
                        format!("more than {} vertices", limits.max_vertices),
                    );
                }
                let mut c = [0.0; 3];
                for (x, a) in c.iter_mut().zip(args) {
                    *x = match parse_number(a) {
                        Some(x) if x.is_finite() && x.abs() <= limits.max_abs_coordinate_mm => x,
                        Some(x) if x.is_finite() => {
                            return err_of(
                                line,
                                ObjProblem::HugeCoordinate {
                                    given: a.to_string(),
                                },
                                format!(
                                    "coordinate {a} is beyond ±{} mm",
                                    limits.max_abs_coordinate_mm
                                ),
                            )
                        }
                        _ => {
                            return err_of(
                                line,
                                ObjProblem::BadNumber {
                                    given: a.to_string(),
                                },
                                format!("bad number '{a}' in vertex"),
                            )
                        }
                    };
                }
                vertices.push(DVec3::from(c));
            }
            "l" => {
                if args.len() < 2 {
                    return err(
                        line,
                        format!(
                            "missing vertex index: a polyline needs at least 2, found {}",
                            args.len()
                        ),
                    );
                }
                // Bounded before the points are read: a file of many short polylines over a few
                // vertices made 49 453 patches (issue 31).
                if polylines.len() >= limits.max_curves {
                    return err_of(
                        line,
                        ObjProblem::TooManyCurves,
                        format!("more than {} polylines", limits.max_curves),
                    );
                }
                points_read += args.len();
                if args.len() > limits.max_curve_points || points_read > limits.max_vertices {
                    return err_of(
                        line,
                        ObjProblem::TooManyPoints,
                        format!(
                            "more than {} points in a polyline, or {} in all",
                            limits.max_curve_points, limits.max_vertices
                        ),
                    );
                }
                let mut idx = Vec::with_capacity(args.len());
                for a in args {
                    // `v` or `v/vt`; the texture index is not used.
                    let mut parts = a.split('/');
                    idx.push(check_index(
                        parts.next().unwrap_or(""),
                        vertices.len(),
                        line,
                    )?);
                    if parts.count() > 1 {
                        return err(line, format!("polyline vertex '{a}' is not 'v' or 'v/vt'"));
                    }
                }
                // A closed polyline repeats its first index at the end: drop it (v = 2π ≡ 0).
                let mut closed = false;
                if idx.first() == idx.last() {
                    idx.pop();
                    closed = true;
                }
                if idx.len() < 3 {
                    return err(
                        line,
                        format!(
                            "too few points: {} unique vertices, a closed curve needs at least 3",
                            idx.len()
                        ),
                    );
                }
                let mut points: Vec<DVec3> = idx.iter().map(|&i| vertices[i]).collect();
                // Or its last point is its first (another vertex at the same place): dropped too.
                if !closed && points.len() > 3 && points.first() == points.last() {
                    points.pop();
                    closed = true;
                }
                polylines.push(ReadPolyline {
                    curve: BoundaryCurve { points },
                    line,
                    closed,
                });
            }
            "g" | "usemtl" if args.len() != 1 => {
                return err(line, format!("'{stmt}' needs exactly one name"));
            }
            "g" | "usemtl" => {}
            other if SKIPPED.contains(&other) => {}
            other => {
                return err_of(
                    line,
                    ObjProblem::NotObj {
                        given: other.chars().take(40).collect(),
                    },
                    format!(
                        "unsupported statement '{other}' (only v, l and polygonal OBJ are read)"
                    ),
                )
            }
        }
    }
    if polylines.is_empty() {
        return err_of(
            last_line.max(1),
            ObjProblem::NoCurves,
            "end of file: no polyline ('l' element) found",
        );
    }
    Ok((polylines, last_line))
}

/// Read closed boundary curves from OBJ text: each `l` element is one curve over its `v` vertices;
/// a repeated last index (closing the loop) is dropped.
pub fn read_obj(text: &str) -> Result<Vec<BoundaryCurve>, ObjError> {
    read_with_lines(text).map(|(c, _, _)| c)
}

/// Read exactly four curves (u = 0, 1/3, 2/3, 1, in file order) with equal sample counts and
/// return them as [`BoundaryConditions::FourCurves`].
pub fn four_curves_from_obj(text: &str) -> Result<BoundaryConditions, ObjError> {
    let (curves, lines, last) = read_with_lines(text)?;
    if curves.len() != 4 {
        let line = lines.get(4).copied().unwrap_or(last.max(1));
        return err(
            line,
            format!(
                "wrong number of curves: expected 4 polylines (u = 0, 1/3, 2/3, 1), found {}",
                curves.len()
            ),
        );
    }
    let m = curves[0].points.len();
    for (k, c) in curves.iter().enumerate().skip(1) {
        if c.points.len() != m {
            return err(
                lines[k],
                format!(
                    "curve {k} has {} points but curve 0 has {m}; the four curves need equal sampling",
                    c.points.len()
                ),
            );
        }
    }
    let [a, b, c, d]: [BoundaryCurve; 4] = match curves.try_into() {
        Ok(arr) => arr,
        Err(_) => return err(last.max(1), "wrong number of curves"),
    };
    Ok(BoundaryConditions::FourCurves([a, b, c, d]))
}

/// Write curves as OBJ: one object, vertices and one closed `l` (first index repeated) per curve.
/// Coordinates use Rust's shortest round-trip formatting, so reading back is exact.
pub fn write_obj(curves: &[BoundaryCurve]) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "# Tablet Crushing Lab boundary curves: {} closed polylines (mm)",
        curves.len()
    );
    let mut base = 1usize;
    for (k, c) in curves.iter().enumerate() {
        let _ = writeln!(s, "o curve_{k}");
        for p in &c.points {
            let _ = writeln!(s, "v {} {} {}", p.x, p.y, p.z);
        }
        if !c.points.is_empty() {
            s.push('l');
            for i in 0..c.points.len() {
                let _ = write!(s, " {}", base + i);
            }
            let _ = writeln!(s, " {base}");
        }
        base += c.points.len();
    }
    s
}
