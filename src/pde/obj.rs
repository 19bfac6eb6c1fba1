//! Boundary curves as Wavefront OBJ polylines (the paper kept its curves in .OBJ files, §3).
//!
//! ```text
//! v x y z            one vertex (mm)
//! l i_1 i_2 … i_M i_1  one closed polyline; a repeated last index closes it and is dropped
//! ```
//!
//! Parsing uses the `obj-rs` crate's raw parser (`obj::raw::parse_obj`), which keeps `l` elements
//! as polylines (`tobj` folds `l` into its face list and so cannot tell a polyline from a polygon).
//! Two things of obj-rs are covered here by a line-numbered pre-scan of the same statements:
//! its errors carry no line number, and its free-form statements (`cstype`, `curv`, `bmat`, …)
//! are `unimplemented!()`, i.e. they panic, so the pre-scan rejects every statement outside the
//! polygonal subset before obj-rs sees the text. obj-rs stores positions as f32; the curves keep
//! the pre-scan's f64 coordinates so that a write → read round trip is exact.
//!
//! References: Wavefront OBJ specification (v, l, f statements); paper.md §3 ("These curves are
//! saved in external .OBJ files").

use super::boundary::BoundaryCurve;
use super::BoundaryConditions;
use glam::DVec3;
use std::fmt;
use std::fmt::Write as _;

/// A malformed OBJ text: the 1-based line and the reason. Line 0 means the whole file (an error
/// reported by obj-rs that the pre-scan did not attribute to a line).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ObjError {
    pub line: usize,
    pub reason: String,
}

impl fmt::Display for ObjError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.line == 0 {
            write!(f, "OBJ file: {}", self.reason)
        } else {
            write!(f, "OBJ line {}: {}", self.line, self.reason)
        }
    }
}

impl std::error::Error for ObjError {}

fn err<T>(line: usize, reason: impl Into<String>) -> Result<T, ObjError> {
    Err(ObjError {
        line,
        reason: reason.into(),
    })
}

/// The same comment stripping as obj-rs's lexer: everything from '#' on.
fn strip_comment(line: &str) -> &str {
    line.find('#').map_or(line, |i| &line[..i])
}

/// A 1-based (or negative, relative) OBJ index checked against the `count` items defined so far.
fn check_index(tok: &str, count: usize, kind: &str, line: usize) -> Result<usize, ObjError> {
    if tok.is_empty() {
        return err(line, format!("missing {kind} index"));
    }
    let Ok(idx) = tok.parse::<i64>() else {
        return err(line, format!("bad {kind} index '{tok}'"));
    };
    let n = count as i64;
    if idx == 0 || idx > n || idx < -n {
        return err(
            line,
            format!("{kind} index {idx} out of range ({count} defined before this line)"),
        );
    }
    Ok(if idx > 0 { idx - 1 } else { n + idx } as usize)
}

struct Scan {
    vertices: Vec<DVec3>,
    /// Line number of each `l` statement, in order.
    polyline_lines: Vec<usize>,
    last_line: usize,
}

/// Line-numbered validation of every statement, mirroring what obj-rs accepts.
fn scan(text: &str) -> Result<Scan, ObjError> {
    let mut vertices = Vec::new();
    let (mut n_vt, mut n_vn) = (0usize, 0usize);
    let mut polyline_lines = Vec::new();
    let mut lines = text.lines().enumerate();
    let mut last_line = 0;
    while let Some((i, raw)) = lines.next() {
        let line = i + 1;
        last_line = line;
        let mut buf = strip_comment(raw).to_string();
        // Backslash continuation, as obj-rs's lexer joins it.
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
        let numbers = |want: &[usize], what: &str| -> Result<Vec<f64>, ObjError> {
            if !want.contains(&args.len()) {
                return err(
                    line,
                    format!("{what} needs {want:?} numbers, found {}", args.len()),
                );
            }
            args.iter()
                .map(|a| match a.parse::<f64>() {
                    Ok(x) if x.is_finite() => Ok(x),
                    _ => err(line, format!("bad number '{a}' in {what}")),
                })
                .collect()
        };
        match stmt {
            "v" => {
                let c = numbers(&[3, 4], "vertex")?;
                vertices.push(DVec3::new(c[0], c[1], c[2]));
            }
            "vt" => {
                numbers(&[1, 2, 3], "texture coordinate")?;
                n_vt += 1;
            }
            "vn" => {
                numbers(&[3], "normal")?;
                n_vn += 1;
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
                let parts0 = args[0].split('/').count();
                for a in args {
                    let parts: Vec<&str> = a.split('/').collect();
                    check_index(parts[0], vertices.len(), "vertex", line)?;
                    if parts.len() > 2 || parts.len() != parts0 {
                        return err(
                            line,
                            format!("polyline vertex '{a}' is not 'v' or 'v/vt' like the first"),
                        );
                    }
                    if let Some(t) = parts.get(1) {
                        check_index(t, n_vt, "texture", line)?;
                    }
                }
                polyline_lines.push(line);
            }
            "f" | "fo" => {
                if args.len() < 3 {
                    return err(
                        line,
                        format!("a face needs at least 3 vertices, found {}", args.len()),
                    );
                }
                let parts0 = args[0].split('/').count();
                for a in args {
                    let parts: Vec<&str> = a.split('/').collect();
                    if parts.len() > 3 || parts.len() != parts0 {
                        return err(
                            line,
                            format!("face vertex '{a}' has an inconsistent format"),
                        );
                    }
                    check_index(parts[0], vertices.len(), "vertex", line)?;
                    if let Some(t) = parts.get(1).filter(|t| !(t.is_empty() && parts.len() == 3)) {
                        check_index(t, n_vt, "texture", line)?;
                    }
                    if let Some(nrm) = parts.get(2) {
                        check_index(nrm, n_vn, "normal", line)?;
                    }
                }
            }
            "p" => {
                for a in args {
                    check_index(a, vertices.len(), "vertex", line)?;
                }
            }
            "o" | "mtllib" => {}
            "g" | "usemtl" => {
                if args.len() != 1 {
                    return err(line, format!("'{stmt}' needs exactly one name"));
                }
            }
            "s" | "mg" => {
                let ok = args.len() == 1 && (args[0] == "off" || args[0].parse::<u32>().is_ok());
                if !ok {
                    return err(line, format!("'{stmt}' needs 'off' or a group number"));
                }
            }
            other => {
                return err(
                    line,
                    format!(
                        "unsupported statement '{other}' (only v, l and polygonal OBJ are read)"
                    ),
                )
            }
        }
    }
    Ok(Scan {
        vertices,
        polyline_lines,
        last_line,
    })
}

/// Curves with the line number of each polyline, and the file's last line.
fn read_with_lines(text: &str) -> Result<(Vec<BoundaryCurve>, Vec<usize>, usize), ObjError> {
    let scan = scan(text)?;
    let raw = obj::raw::parse_obj(text.as_bytes()).map_err(|e| ObjError {
        line: 0,
        reason: format!("OBJ parser: {e}"),
    })?;
    if raw.lines.len() != scan.polyline_lines.len() || raw.positions.len() != scan.vertices.len() {
        return err(
            0,
            "OBJ parser and pre-scan disagree on the number of elements",
        );
    }
    if raw.lines.is_empty() {
        return err(
            scan.last_line.max(1),
            "end of file: no polyline ('l' element) found",
        );
    }
    let mut curves = Vec::with_capacity(raw.lines.len());
    for (poly, &line) in raw.lines.iter().zip(&scan.polyline_lines) {
        let mut idx: Vec<usize> = match poly {
            obj::raw::object::Line::P(v) => v.clone(),
            obj::raw::object::Line::PT(v) => v.iter().map(|&(p, _)| p).collect(),
        };
        // A closed polyline repeats its first index at the end: drop the duplicate (v = 2π ≡ 0).
        if idx.len() > 1 && idx.first() == idx.last() {
            idx.pop();
        }
        let mut points = Vec::with_capacity(idx.len());
        for &i in &idx {
            match scan.vertices.get(i) {
                Some(p) => points.push(*p),
                None => return err(line, format!("vertex index {} out of range", i + 1)),
            }
        }
        if points.len() < 3 {
            return err(
                line,
                format!(
                    "too few points: {} unique vertices, a closed curve needs at least 3",
                    points.len()
                ),
            );
        }
        curves.push(BoundaryCurve { points });
    }
    Ok((curves, scan.polyline_lines, scan.last_line))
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
