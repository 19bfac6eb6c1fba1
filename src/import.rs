//! Boundary curves from a file, on the page (issue 22 §4): the limits on an untrusted file, the
//! recognition of a round tablet's curves, and the notices that say what happened.
//!
//! ```text
//! file ≤ MAX_FILE_BYTES, ≤ MAX_VERTICES vertices, |coordinate| ≤ MAX_COORDINATE_MM, finite
//! every polyline closed (its last index, or point, is its first); 4 curves per patch, the curves
//!   of a patch equally sampled (the solver interpolates them at the same v_j)
//! recognised: the curves are those the page itself draws for an unloaded sphere, cylinder or
//!   biconvex tablet whose r, h, band are read off the circles (rounded to 1 µm): the tablet is
//!   built again from those params (F = 0) and its exported curves match the file's to
//!   RECOGNISE_TOLERANCE of its size. Then the params are set, as any change sets them.
//! otherwise: a shape only, the solid of the curves (shape::import) with no contact law.
//! ```
//!
//! The file's curves are the shape's own: scaled by s, the solid scales by s, its volume by s³
//! (the PDE is linear in its boundary data).

use crate::export;
use crate::model;
use crate::params::key;
use crate::params::{self, Notice, Params};
use crate::pde::{read_polylines, BoundaryCurve, ObjError, ObjLimits, ObjProblem};
use crate::shape::{shape_from_curves, TabletShape};
use crate::text::{Arg, NoticeCode};

/// The largest file the page opens (bytes); the shell checks it too, before reading.
pub const MAX_FILE_BYTES: usize = 5 * 1024 * 1024;
/// The most vertices a file may have (and points in all its curves together).
pub const MAX_VERTICES: usize = 200_000;
/// The most curves a file may have: 32 patches of 4, eleven times a biconvex tablet's 12.
pub const MAX_CURVES: usize = 128;
/// The most points a curve may have (the page's own curves have 64).
pub const MAX_CURVE_POINTS: usize = 4096;
/// The most nodes the solid's mesh may have, at the mesh resolution in use: its patches ×
/// (u × v + the ends' w × v); the page's own tablets have at most 3 patches, 25 000 at res 64.
pub const MAX_MESH_NODES: usize = 400_000;
/// The largest |coordinate| (mm): a tablet a metre across is not a tablet, and the solver's
/// sums stay far from overflow.
pub const MAX_COORDINATE_MM: f64 = 1000.0;
/// How close (relative to the curves' size) the file's curves must be to the page's own.
pub const RECOGNISE_TOLERANCE: f64 = 1e-6;

/// An imported shape the page shows as a shape only.
#[derive(Debug, Clone, PartialEq)]
pub struct Imported {
    pub file: String,
    pub curves: Vec<BoundaryCurve>,
    pub shape: TabletShape,
    /// The solid's volume (mm³), computed once with the shape (it is a quadrature over the
    /// patches: not again at every change of the page).
    pub volume_mm3: f64,
    /// The Fourier modes the shape was solved with (the page's `modes`, within the curves'
    /// sampling): a change of `modes` solves it again.
    pub modes: usize,
}

impl Imported {
    /// The shape solved again with `modes` Fourier modes (the page's `modes` changed).
    pub fn solved_with(&self, modes: usize) -> Result<Imported, crate::pde::PdeError> {
        let shape = shape_from_curves(&self.curves, modes)?;
        Ok(Imported {
            file: self.file.clone(),
            curves: self.curves.clone(),
            volume_mm3: shape.volume_mm3(),
            shape,
            modes,
        })
    }
}

/// What opening a file gives.
#[derive(Debug, Clone, PartialEq)]
pub enum Outcome {
    /// A round tablet's curves: the changes that set it (URL keys), and the notice saying so.
    Recognised {
        pairs: Vec<(String, String)>,
        notice: Notice,
    },
    /// Any other shape, with the notice saying so.
    ShapeOnly(Box<Imported>, Notice),
}

fn bad(code: NoticeCode, file: &str, line: usize, mut args: Vec<(&'static str, Arg)>) -> Notice {
    args.insert(0, ("line", Arg::text(line.to_string())));
    args.insert(0, ("file", Arg::text(file)));
    Notice::new("import", code, args)
}

fn obj_notice(file: &str, e: ObjError) -> Notice {
    let line = e.line;
    match e.kind {
        ObjProblem::NotObj { given } => bad(
            NoticeCode::ImportNotObj,
            file,
            line,
            vec![("given", Arg::text(given))],
        ),
        ObjProblem::BadNumber { given } => bad(
            NoticeCode::ImportBadNumber,
            file,
            line,
            vec![("given", Arg::text(given))],
        ),
        ObjProblem::HugeCoordinate { given } => bad(
            NoticeCode::ImportHugeCoordinate,
            file,
            line,
            vec![
                ("given", Arg::text(given)),
                ("limit", Arg::Number(MAX_COORDINATE_MM)),
            ],
        ),
        ObjProblem::TooManyVertices => bad(
            NoticeCode::ImportTooManyVertices,
            file,
            line,
            vec![("limit", Arg::text(MAX_VERTICES.to_string()))],
        ),
        ObjProblem::TooManyCurves => bad(
            NoticeCode::ImportTooManyCurves,
            file,
            line,
            vec![("limit", Arg::text(MAX_CURVES.to_string()))],
        ),
        ObjProblem::TooManyPoints => bad(
            NoticeCode::ImportTooManyPoints,
            file,
            line,
            vec![
                ("limit", Arg::text(MAX_CURVE_POINTS.to_string())),
                ("total", Arg::text(MAX_VERTICES.to_string())),
            ],
        ),
        ObjProblem::NoCurves => bad(NoticeCode::ImportNoCurves, file, line, vec![]),
        ObjProblem::Malformed => bad(
            NoticeCode::ImportMalformed,
            file,
            line,
            vec![("reason", Arg::text(e.reason))],
        ),
    }
}

/// Opens `text`, a file named `file` of `declared_bytes` (0: unknown), against the current `params` (its modes and the rest of
/// its material); `Err` is the notice of a bad file, the current tablet untouched.
pub fn open(
    text: &str,
    file: &str,
    declared_bytes: usize,
    params: &Params,
) -> Result<Outcome, Notice> {
    let bytes = text.len().max(declared_bytes);
    if bytes > MAX_FILE_BYTES {
        let mb = |b: usize| Arg::Fixed {
            number: b as f64 / (1024.0 * 1024.0),
            decimals: 1,
        };
        return Err(Notice::new(
            "import",
            NoticeCode::ImportTooBig,
            vec![
                ("file", Arg::text(file)),
                ("size", mb(bytes)),
                ("limit", mb(MAX_FILE_BYTES)),
            ],
        ));
    }
    let limits = ObjLimits {
        max_vertices: MAX_VERTICES,
        max_abs_coordinate_mm: MAX_COORDINATE_MM,
        max_curves: MAX_CURVES,
        max_curve_points: MAX_CURVE_POINTS,
    };
    let (polylines, last_line) = read_polylines(text, limits).map_err(|e| obj_notice(file, e))?;
    if let Some(open) = polylines.iter().find(|p| !p.closed) {
        return Err(bad(NoticeCode::ImportOpenCurve, file, open.line, vec![]));
    }
    if polylines.len() < 4 || !polylines.len().is_multiple_of(4) {
        let line = polylines.last().map_or(last_line, |p| p.line);
        return Err(bad(
            NoticeCode::ImportTooFewCurves,
            file,
            line,
            vec![("found", Arg::text(polylines.len().to_string()))],
        ));
    }
    for patch in polylines.chunks(4) {
        let expected = patch[0].curve.points.len();
        if let Some(p) = patch.iter().find(|p| p.curve.points.len() != expected) {
            return Err(bad(
                NoticeCode::ImportSampling,
                file,
                p.line,
                vec![
                    ("found", Arg::text(p.curve.points.len().to_string())),
                    ("expected", Arg::text(expected.to_string())),
                ],
            ));
        }
    }
    // A curve of one point, or of points on a line, bounds no solid (a 0 mm³ shape): said.
    if let Some(p) = polylines.iter().find(|p| degenerate(&p.curve)) {
        return Err(bad(NoticeCode::ImportDegenerate, file, p.line, vec![]));
    }
    // The mesh is bounded before the solve: patches × the nodes of one at this resolution.
    let nodes = mesh_nodes(polylines.len() / 4, &model::grid(params));
    if nodes > MAX_MESH_NODES {
        return Err(mesh_notice(file, nodes));
    }
    let curves: Vec<BoundaryCurve> = polylines.into_iter().map(|p| p.curve).collect();
    if let Some(pairs) = recognise(&curves, params) {
        let values = pairs
            .iter()
            .filter(|(k, _)| k != key::F)
            .map(|(k, v)| format!("{k} = {v}"))
            .collect::<Vec<_>>()
            .join(", ");
        let notice = Notice::new(
            "import",
            NoticeCode::ImportRecognised,
            vec![("file", Arg::text(file)), ("values", Arg::text(values))],
        );
        return Ok(Outcome::Recognised { pairs, notice });
    }
    let shape = shape_from_curves(&curves, params.modes).map_err(|e| {
        Notice::new(
            "import",
            NoticeCode::ImportSolveFailed,
            vec![
                ("file", Arg::text(file)),
                ("error", Arg::text(e.to_string())),
            ],
        )
    })?;
    let notice = Notice::new(
        "import",
        NoticeCode::ImportShapeOnly,
        vec![
            ("file", Arg::text(file)),
            ("curves", Arg::text(curves.len().to_string())),
            ("patches", Arg::text(shape.patches.len().to_string())),
        ],
    );
    // Curves that enclose nothing (four copies of one curve) make a solid of no volume: said.
    let volume_mm3 = shape.volume_mm3();
    let size = curves
        .iter()
        .flat_map(|c| c.points.iter())
        .map(|p| p.abs().max_element())
        .fold(0.0, f64::max);
    let encloses = volume_mm3.abs() > 1e-9 * size.powi(3);
    if !encloses {
        return Err(Notice::new(
            "import",
            NoticeCode::ImportNoVolume,
            vec![("file", Arg::text(file))],
        ));
    }
    let imported = Imported {
        file: file.to_string(),
        curves,
        shape,
        volume_mm3,
        modes: params.modes,
    };
    Ok(Outcome::ShapeOnly(Box::new(imported), notice))
}

/// The nodes of the mesh of `patches` patches on `grid`: the outer surface (u × v per patch) and
/// the two ends and cut faces (w × v, u × w), as `crate::mesh::chain_mesh` makes them.
pub fn mesh_nodes(patches: usize, grid: &crate::pde::SolidGrid) -> usize {
    let (w, v) = (grid.w_divisions + 1, grid.v_divisions + 1);
    let rows = patches * grid.u_divisions + 1;
    rows * v + 2 * w * v + 2 * rows * w
}

/// The notice of a file whose solid's mesh would have `nodes` nodes, over [`MAX_MESH_NODES`].
pub fn mesh_notice(file: &str, nodes: usize) -> Notice {
    Notice::new(
        "import",
        NoticeCode::ImportMeshTooBig,
        vec![
            ("file", Arg::text(file)),
            ("nodes", Arg::text(nodes.to_string())),
            ("limit", Arg::text(MAX_MESH_NODES.to_string())),
        ],
    )
}

/// Whether a curve bounds nothing: its points all in one place or on one line.
fn degenerate(curve: &BoundaryCurve) -> bool {
    let Some(&a) = curve.points.first() else {
        return true;
    };
    let size = curve
        .points
        .iter()
        .map(|p| p.distance(a))
        .fold(0.0, f64::max);
    let Some(&b) = curve
        .points
        .iter()
        .find(|p| p.distance(a) > 1e-9 * size.max(1e-300))
    else {
        return true;
    };
    let line = (b - a).normalize();
    curve
        .points
        .iter()
        .all(|p| (*p - a).cross(line).length() <= 1e-9 * size)
}

/// A circle about the z axis: (radius, z), or `None`, to `tol` mm.
fn axial_circle(curve: &BoundaryCurve, tol: f64) -> Option<(f64, f64)> {
    let p0 = curve.points.first()?;
    let (r, z) = (p0.truncate().length(), p0.z);
    curve
        .points
        .iter()
        .all(|p| (p.truncate().length() - r).abs() <= tol && (p.z - z).abs() <= tol)
        .then_some((r, z))
}

/// 1 µm: the page's own params are typed to that at most.
fn micrometres(x: f64) -> String {
    let v = (x * 1e6).round() / 1e6;
    v.to_string()
}

/// The changes that make the page's tablet draw these curves unloaded, if one does.
fn recognise(curves: &[BoundaryCurve], params: &Params) -> Option<Vec<(String, String)>> {
    let size = curves
        .iter()
        .flat_map(|c| c.points.iter())
        .map(|p| p.abs().max_element())
        .fold(1.0, f64::max);
    let tol = RECOGNISE_TOLERANCE * size;
    let Some(circles) = curves
        .iter()
        .map(|c| axial_circle(c, tol))
        .collect::<Option<Vec<(f64, f64)>>>()
    else {
        return recognise_elongated(curves, params, tol);
    };
    let r_max = circles.iter().map(|c| c.0).fold(0.0, f64::max);
    let (z_min, z_max) = circles
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), c| {
            (a.min(c.1), b.max(c.1))
        });
    let height = z_max - z_min;
    let candidates: Vec<Vec<(&str, String)>> = match circles.len() {
        4 => vec![
            vec![
                (key::SHAPE, "cylinder".into()),
                (key::R, micrometres(circles[0].0)),
                (key::H, micrometres(height)),
            ],
            // The hemisphere's pole is at z = r (its equator's radius is the volume-conserving
            // ρ_0, a little over r: shape/sphere.rs).
            vec![(key::SHAPE, "sphere".into()), (key::R, micrometres(height))],
        ],
        12 => vec![vec![
            (key::SHAPE, "biconvex".into()),
            (key::R, micrometres(r_max)),
            (key::H, micrometres(height)),
            (key::BAND, micrometres(circles[7].1 - circles[4].1)),
        ]],
        _ => return None,
    };
    first_rebuilt(curves, params, tol, candidates)
}

/// A flat outline in a plane z = const, centred on the axis: (half-length along x, half-width
/// along y, z), or `None`, to `tol` mm.
fn flat_outline(curve: &BoundaryCurve, tol: f64) -> Option<(f64, f64, f64)> {
    let z = curve.points.first()?.z;
    curve
        .points
        .iter()
        .all(|p| (p.z - z).abs() <= tol)
        .then(|| {
            let half = |f: fn(&glam::DVec3) -> f64| {
                curve.points.iter().map(|p| f(p).abs()).fold(0.0, f64::max)
            };
            (half(|p| p.x), half(|p| p.y), z)
        })
}

/// A capsule's or an oval's curves, as "OBJ: boundary curves" writes them: flat outlines (the
/// long axis along x or y); 4 curves for a flat-faced tablet (the band alone), 12 for band and domes.
/// Which outline it is, and its values, are settled by building each candidate again.
fn recognise_elongated(
    curves: &[BoundaryCurve],
    params: &Params,
    tol: f64,
) -> Option<Vec<(String, String)>> {
    let outlines: Vec<(f64, f64, f64)> = curves
        .iter()
        .map(|c| flat_outline(c, tol))
        .collect::<Option<_>>()?;
    let half_x = outlines.iter().map(|o| o.0).fold(0.0, f64::max);
    let half_y = outlines.iter().map(|o| o.1).fold(0.0, f64::max);
    let (half_length, half_width) = (half_x.max(half_y), half_x.min(half_y));
    let (z_min, z_max) = outlines
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), o| {
            (a.min(o.2), b.max(o.2))
        });
    let height = z_max - z_min;
    let band = match outlines.len() {
        4 => height,
        // The band is the middle patch, as for the biconvex tablet.
        12 => outlines[7].2 - outlines[4].2,
        _ => return None,
    };
    let candidates = ["capsule", "oval"]
        .into_iter()
        .map(|shape| {
            vec![
                (key::SHAPE, shape.to_string()),
                (key::TEST, "diametral".to_string()),
                (key::L, micrometres(2.0 * half_length)),
                (key::R, micrometres(half_width)),
                (key::H, micrometres(height)),
                (key::BAND, micrometres(band)),
            ]
        })
        .collect();
    first_rebuilt(curves, params, tol, candidates)
}

/// The first candidate whose tablet, built again unloaded, draws `curves` to `tol` mm.
fn first_rebuilt(
    curves: &[BoundaryCurve],
    params: &Params,
    tol: f64,
    candidates: Vec<Vec<(&str, String)>>,
) -> Option<Vec<(String, String)>> {
    let samples = curves[0].points.len();
    candidates.into_iter().find_map(|candidate| {
        let mut pairs: Vec<(String, String)> = candidate
            .into_iter()
            .map(|(k, v)| (k.to_string(), v))
            .collect();
        pairs.push((key::F.into(), "0".into()));
        let (p, _) = params::update(params, &pairs);
        let (_, shape) = model::compute_state(&p).ok()?;
        let ours = export::boundary_curves(&shape, samples);
        let matches = ours.len() == curves.len()
            && ours.iter().zip(curves).all(|(a, b)| {
                a.points.len() == b.points.len()
                    && a.points
                        .iter()
                        .zip(&b.points)
                        .all(|(x, y)| x.distance(*y) <= tol)
            });
        let shape_kept = p.shape.id() == pairs[0].1;
        (matches && shape_kept).then_some(pairs)
    })
}
