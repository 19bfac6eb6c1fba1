//! Helpers shared by the integration tests: checks and sample shapes that only the tests use,
//! built on the crate's public API (they used to be public functions of the library).
//!
//! Each test crate includes this module with `mod common;` and uses a part of it.
#![allow(dead_code)]

use glam::{DVec3, Vec3};
use std::collections::HashMap;
use std::f64::consts::PI;
use tablet_crushing_lab::contact::{Series, SphereLaw, SphereUnloading};
use tablet_crushing_lab::mesh::TriangleMesh;
use tablet_crushing_lab::pde::{
    BoundaryConditions, BoundaryCurve, PdeError, PdeSolution, SolidGrid,
};
use tablet_crushing_lab::shape::TabletShape;

/// Closed and consistently oriented: after welding vertices closer than 1e-6 of the bounding-box
/// diagonal, every edge is used by exactly two triangles, once in each direction. Triangles that
/// weld to a point or a segment are ignored. An empty mesh is not closed.
pub fn is_closed(mesh: &TriangleMesh) -> bool {
    if mesh.indices.is_empty() || !mesh.check_finite() {
        return false;
    }
    let rep = weld(mesh);
    let mut edges: HashMap<(u32, u32), u32> = HashMap::new();
    for t in mesh.indices.chunks_exact(3) {
        let [a, b, c] = [rep[t[0] as usize], rep[t[1] as usize], rep[t[2] as usize]];
        if a == b || b == c || a == c {
            continue;
        }
        for e in [(a, b), (b, c), (c, a)] {
            *edges.entry(e).or_default() += 1;
        }
    }
    !edges.is_empty()
        && edges
            .iter()
            .all(|(&(a, b), &n)| n == 1 && edges.get(&(b, a)) == Some(&1))
}

/// Map each vertex to a representative of its cluster of coincident vertices (hash grid).
fn weld(mesh: &TriangleMesh) -> Vec<u32> {
    let (lo, hi) = mesh.bounding_box();
    let diagonal = Vec3::from(hi)
        .as_dvec3()
        .distance(Vec3::from(lo).as_dvec3());
    let tol = (1e-6 * diagonal).max(f64::MIN_POSITIVE);
    let pos = |i: usize| Vec3::from(mesh.positions[i]).as_dvec3();
    let key = |p: DVec3| {
        let q = (p / tol).floor();
        (q.x as i64, q.y as i64, q.z as i64)
    };
    let mut cells: HashMap<(i64, i64, i64), Vec<u32>> = HashMap::new();
    let mut rep = Vec::with_capacity(mesh.positions.len());
    for i in 0..mesh.positions.len() {
        let p = pos(i);
        let (kx, ky, kz) = key(p);
        let neighbours = (-1..=1).flat_map(|dx| {
            (-1..=1).flat_map(move |dy| (-1..=1).map(move |dz| (kx + dx, ky + dy, kz + dz)))
        });
        let found = neighbours
            .filter_map(|k| cells.get(&k))
            .flatten()
            .copied()
            .find(|&j| p.distance(pos(j as usize)) <= tol);
        rep.push(found.unwrap_or_else(|| {
            cells.entry((kx, ky, kz)).or_default().push(i as u32);
            i as u32
        }));
    }
    rep
}

/// The paper's Fig. 5 cut-away: v ∈ [π/2, 2π] at the paper's v spacing π/10 (15 divisions).
pub fn paper_cutaway() -> SolidGrid {
    SolidGrid {
        v_divisions: 15,
        v_start: 0.5 * std::f64::consts::PI,
        ..SolidGrid::paper()
    }
}

/// The 8 corners of cell (i, j, k) of `grid` (i along u, j along w, k along v), ordered
/// (u,w,v) = (0,0,0), (1,0,0), (1,1,0), (0,1,0), then the same at v_{k+1}. `None` out of range.
pub fn cell_corners(
    grid: &SolidGrid,
    solution: &PdeSolution,
    i: usize,
    j: usize,
    k: usize,
) -> Option<[DVec3; 8]> {
    if i >= grid.u_divisions || j >= grid.w_divisions || k >= grid.v_divisions {
        return None;
    }
    let p = |di: usize, dj: usize, dk: usize| {
        let (u, v, w) = grid.node(i + di, j + dj, k + dk);
        solution.point(u, v, w)
    };
    Some([
        p(0, 0, 0),
        p(1, 0, 0),
        p(1, 1, 0),
        p(0, 1, 0),
        p(0, 0, 1),
        p(1, 0, 1),
        p(1, 1, 1),
        p(0, 1, 1),
    ])
}

/// The biharmonic operator (∂²_u + ∂²_v)² applied to the truncated series from the closed-form
/// mode profiles: mode n contributes (A_n'''' − 2n²A_n'' + n⁴A_n) cos nv + (…B_n…) sin nv,
/// Eq. (7). R is excluded: it is a spectral correction, not a solution of Eq. (7) (science.md §5.4).
pub fn biharmonic_residual(sol: &PdeSolution, u: f64, v: f64) -> DVec3 {
    let mut acc = DVec3::ZERO;
    for n in 1..=sol.modes() {
        let nf = n as f64;
        let d = |k| sol.mode_profile(n, u, k).unwrap();
        let ((a0, b0), (a2, b2), (a4, b4)) = (d(0), d(2), d(4));
        let la = a4 - a2 * (2.0 * nf * nf) + a0 * nf.powi(4);
        let lb = b4 - b2 * (2.0 * nf * nf) + b0 * nf.powi(4);
        let (s, c) = (nf * v).sin_cos();
        acc += la * c + lb * s;
    }
    acc
}

/// An oval (elliptical) flat-faced tablet: four coaxial ellipses of semi-axes (a, b) scaled by
/// [0.85, 1, 1, 0.85] (a rounded band) at z_k = k·H/3. Only n = 1 survives, as for circles, with
/// A_1x = a·s(u) and B_1y = b·s(u).
pub fn oval_shape(
    semi_x_mm: f64,
    semi_y_mm: f64,
    height_mm: f64,
    modes: usize,
    samples: usize,
) -> Result<TabletShape, PdeError> {
    let scale = [0.85, 1.0, 1.0, 0.85];
    let curves = [0, 1, 2, 3].map(|k| {
        let z = height_mm * k as f64 / 3.0;
        BoundaryCurve::ellipse(
            DVec3::new(0.0, 0.0, z),
            semi_x_mm * scale[k],
            semi_y_mm * scale[k],
            samples,
        )
    });
    Ok(TabletShape::single(
        PdeSolution::solve(&BoundaryConditions::FourCurves(curves), modes)?,
        false,
        None,
    ))
}

/// The sphere shape's bulge radius R_b, read from the solution's u = 0 circle (ρ_0 = R_b).
pub fn bulge_radius_mm(shape: &TabletShape) -> f64 {
    let p = shape.solution().point(0.0, 0.0, 1.0);
    p.x.hypot(p.y)
}

/// Pure Hertz, Eq. (2), from 0 to `max_force_n`, continued past yield: uniform in ω, with
/// (ω', F_y) when F_y ≤ `max_force_n`, sorted by force, one point per force; contact radius
/// Eq. (6). An invalid maximum gives an empty series.
pub fn hertz_curve(law: &SphereLaw, max_force_n: f64, samples: usize) -> Series {
    let (fy, wy) = (law.yield_force_n(), law.yield_displacement_mm());
    let w_max = match law.hertz_displacement_mm(max_force_n) {
        Ok(w) if w.is_finite() => w,
        _ => return Series::default(),
    };
    let n = samples.max(2);
    let mut pts: Vec<(f64, f64)> = (0..n - 1)
        .map(|i| {
            let w = w_max * i as f64 / (n - 1) as f64;
            ((fy * (w / wy).powf(1.5)).min(max_force_n), w)
        })
        .collect();
    if fy <= max_force_n {
        pts.push((fy, wy));
    }
    pts.push((max_force_n, w_max));
    pts.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.total_cmp(&b.1)));
    pts.dedup_by(|a, b| a.0 == b.0);
    let r = law.material().radius_mm;
    series(pts.into_iter().map(|(f, w)| (f, w, (r * w).sqrt())))
}

/// The unloading curve from (ω_max, F_max) down to (ω_p, 0), uniform in ω, about `samples`
/// points (at least 2); contact radius √(R_p (ω − ω_p)) on the unloading cap (science.md §3.7).
pub fn unloading_curve(u: &SphereUnloading, samples: usize) -> Series {
    let n = samples.max(2);
    let (w_p, w_max) = (u.residual_displacement_mm, u.max_displacement_mm);
    let span = w_max - w_p;
    let radius = |w: f64| {
        (u.unloading_curvature_radius_mm * (w - w_p))
            .max(0.0)
            .sqrt()
    };
    let mut pts = vec![(u.max_force_n, w_max, radius(w_max))];
    if u.branch_top_force_n() < u.max_force_n {
        pts.push((u.branch_top_force_n(), w_max, radius(w_max)));
    }
    if span > 0.0 {
        for i in 1..n {
            let w = w_p + span * (1.0 - i as f64 / (n - 1) as f64);
            pts.push((u.force_n(w), w, radius(w)));
        }
    }
    series(pts)
}

fn series(points: impl IntoIterator<Item = (f64, f64, f64)>) -> Series {
    let mut s = Series::default();
    for (f, w, r) in points {
        s.force_n.push(f);
        s.displacement_mm.push(w);
        s.contact_radius_mm.push(r);
    }
    s
}

/// Volume of a tablet whose sections u = const are plane curves at height z(u) (true for the
/// coaxial sphere and cylinder shapes), measured from the solid's surface points alone, without
/// the library's volume code: V = ∫₀¹ A(u) z'(u) du with the section area
/// A(u) = ½ ∮ (x y_v − y x_v) dv (Green's theorem). The midpoint rule on `nu` and 2·`nu` panels in
/// u, combined by one Richardson step (error O(nu⁻⁴)); the trapezoid rule on `nv` points in v
/// (spectrally accurate for the periodic integrand); derivatives by central differences of
/// `point`. × 2 for the mirrored hemisphere.
pub fn sectional_volume_mm3(shape: &TabletShape, nu: usize, nv: usize) -> f64 {
    let sol = shape.solution();
    let h = 1e-6;
    let tau = std::f64::consts::TAU;
    let midpoint = |nu: usize| {
        let mut v = 0.0;
        for i in 0..nu {
            let u = (i as f64 + 0.5) / nu as f64;
            let mut area = 0.0;
            for k in 0..nv {
                let t = tau * k as f64 / nv as f64;
                let p = sol.point(u, t, 1.0);
                let pv = (sol.point(u, t + h, 1.0) - sol.point(u, t - h, 1.0)) / (2.0 * h);
                area += 0.5 * (p.x * pv.y - p.y * pv.x);
            }
            area *= tau / nv as f64;
            let dz = (sol.point(u + h, 0.0, 0.0).z - sol.point(u - h, 0.0, 0.0).z) / (2.0 * h);
            v += area * dz / nu as f64;
        }
        v
    };
    let v = (4.0 * midpoint(2 * nu) - midpoint(nu)) / 3.0;
    v * if shape.mirrored { 2.0 } else { 1.0 }
}

/// Gauss–Legendre nodes and weights on [−1, 1] (Newton on P_n).
pub fn gauss_legendre(n: usize) -> Vec<(f64, f64)> {
    (0..n)
        .map(|i| {
            let mut x = (PI * (i as f64 + 0.75) / (n as f64 + 0.5)).cos();
            let mut dp = 0.0;
            for _ in 0..100 {
                let (mut p0, mut p1) = (1.0, x);
                for k in 2..=n {
                    let p2 = ((2 * k - 1) as f64 * x * p1 - (k - 1) as f64 * p0) / k as f64;
                    p0 = p1;
                    p1 = p2;
                }
                dp = n as f64 * (x * p1 - p0) / (x * x - 1.0);
                let dx = p1 / dp;
                x -= dx;
                if dx.abs() < 1e-15 {
                    break;
                }
            }
            (x, 2.0 / ((1.0 - x * x) * dp * dp))
        })
        .collect()
}
