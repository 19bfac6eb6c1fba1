//! Capsule and oval tablets (issue 22 §3): the PDE solids of non-circular boundary curves
//! measured against the exact tablets, written here independently of the library.
//!
//! Exact volumes (L length, r half width, t thickness, W band, d = (t − W)/2 cup depth,
//! R = (r² + d²)/(2d) cup radius):
//! - capsule: band W·(πr² + 2r(L − 2r)) (stadium area) + 2 domes; a dome is the cup's circular
//!   segment swept along the straight sides, A_seg·(L − 2r) with A_seg = R²·θ − r·(R − d),
//!   θ = asin(r/R) (segment = sector − triangle, e.g. CRC Standard Mathematical Tables, "circular
//!   segment"), plus the two quarter-sphere ends, which together are one cap πd²(3R − d)/3
//!   (Archimedes' spherical cap);
//! - oval: the round biconvex tablet (πr²W + 2·πd²(3R − d)/3) stretched by L/(2r) along y
//!   (an affine map scales volume by its determinant).

mod common;
use common::is_closed;

use std::f64::consts::PI;
use tablet_crushing_lab::model::CURVE_SAMPLES;
use tablet_crushing_lab::pde::SolidGrid;
use tablet_crushing_lab::shape::{elongated_shape, ElongatedShapeInput, Outline};

fn cup(r: f64, t: f64, w: f64) -> (f64, f64) {
    let d = 0.5 * (t - w);
    (d, (r * r + d * d) / (2.0 * d))
}

fn exact_capsule(l: f64, r: f64, t: f64, w: f64) -> f64 {
    let stadium = PI * r * r + 2.0 * r * (l - 2.0 * r);
    if w >= t {
        return stadium * t;
    }
    let (d, big_r) = cup(r, t, w);
    // The circular segment of height d (more than a semicircle once d > R): its half-angle is
    // acos((R − d)/R), which asin(r/R) equals only while d ≤ R.
    let segment = big_r * big_r * ((big_r - d) / big_r).acos() - r * (big_r - d);
    let cap = PI * d * d * (3.0 * big_r - d) / 3.0;
    stadium * w + 2.0 * (segment * (l - 2.0 * r) + cap)
}

fn exact_oval(l: f64, r: f64, t: f64, w: f64) -> f64 {
    let round = if w >= t {
        PI * r * r * t
    } else {
        let (d, big_r) = cup(r, t, w);
        PI * r * r * w + 2.0 * PI * d * d * (3.0 * big_r - d) / 3.0
    };
    round * l / (2.0 * r)
}

fn grid(res: usize) -> SolidGrid {
    SolidGrid {
        u_divisions: res,
        w_divisions: res,
        v_divisions: 2 * res,
        v_start: 0.0,
        v_end: std::f64::consts::TAU,
    }
}

const CASES: [(f64, f64, f64, f64); 6] = [
    // (L, r, t, W): the capsule, a flat-faced one, a thin band, deep cups, L/D = 1.7, and
    // a cup deeper than the half-width (d = 4.5 > r: issue 34's audit).
    (16.0, 4.0, 5.0, 3.0),
    (16.0, 4.0, 5.0, 5.0),
    (19.0, 4.5, 6.0, 2.0),
    (14.0, 3.5, 6.5, 2.5),
    (13.6, 4.0, 4.0, 3.0),
    (16.0, 4.0, 10.0, 1.0),
];

#[test]
fn the_solids_enclose_the_exact_volumes_within_half_a_percent_at_the_default_modes() {
    for (outline, exact) in [
        (
            Outline::Capsule,
            exact_capsule as fn(f64, f64, f64, f64) -> f64,
        ),
        (Outline::Oval, exact_oval),
    ] {
        for (l, r, t, w) in CASES {
            for modes in [1, 5] {
                let input = ElongatedShapeInput {
                    outline,
                    length_mm: l,
                    radius_mm: r,
                    thickness_mm: t,
                    band_mm: w,
                };
                let shape = elongated_shape(&input, modes, CURVE_SAMPLES).unwrap();
                let want = exact(l, r, t, w);
                let rel = shape.volume_mm3() / want - 1.0;
                eprintln!("{outline:?} L {l} r {r} t {t} W {w} N {modes}: {rel:+.5}");
                assert!(
                    rel.abs() < 5e-3,
                    "{outline:?} {l} {r} {t} {w} N = {modes}: {rel}"
                );
                // Height from the spines: the overall thickness.
                assert!((shape.full_height_mm() - t).abs() < 1e-9 * t);
                // Closed and watertight across the joins, whole and cut away.
                let mesh = shape.mesh(&grid(10));
                assert!(is_closed(&mesh), "{outline:?} {l} {r} {t} {w}");
                let mut cut = grid(10);
                cut.v_start = 0.5 * PI;
                assert!(is_closed(&shape.mesh(&cut)));
                // The mesh's own volume converges to the exact one as the grid is refined
                // (chords of the outline lose area at res 10: 20 segments around it).
                let coarse = mesh.enclosed_volume_mm3() / want - 1.0;
                assert!(coarse < 0.0 && coarse > -0.03, "mesh at res 10: {coarse}");
                eprintln!("  mesh at res 10: {coarse:+.4}");
                let fine = shape.mesh(&grid(40)).enclosed_volume_mm3() / want - 1.0;
                assert!(fine.abs() < 5e-3, "mesh at res 40: {fine}");
            }
        }
    }
}

#[test]
fn the_outline_of_the_band_is_the_stadium_and_the_ellipse() {
    // At the mid-plane of the band every surface point lies on the exact outline.
    let (l, r, t, w) = (16.0, 4.0, 5.0, 3.0);
    let a = 0.5 * l - r;
    for outline in [Outline::Capsule, Outline::Oval] {
        let input = ElongatedShapeInput {
            outline,
            length_mm: l,
            radius_mm: r,
            thickness_mm: t,
            band_mm: w,
        };
        let shape = elongated_shape(&input, 1, CURVE_SAMPLES).unwrap();
        let band = &shape.patches[1];
        let mut worst: f64 = 0.0;
        for j in 0..400 {
            let v = std::f64::consts::TAU * j as f64 / 400.0;
            let p = band.point(0.5, v, 1.0);
            let off = match outline {
                // Distance to the core segment x = 0, |y| ≤ a, minus r.
                Outline::Capsule => p.x.hypot((p.y.abs() - a).max(0.0)) - r,
                // The ellipse's implicit form, scaled to mm.
                Outline::Oval => r * (((p.x / r).powi(2) + (p.y / (0.5 * l)).powi(2)).sqrt() - 1.0),
            };
            worst = worst.max(off.abs());
        }
        eprintln!("{outline:?}: band mid-plane off the outline by {worst:.2e} mm");
        assert!(worst < 5e-3 * r, "{outline:?}: {worst}");
    }
}

#[test]
fn a_capsule_whose_cup_is_deeper_than_its_half_width_has_its_whole_segment() {
    use tablet_crushing_lab::shape::capsule_volume_mm3;
    // r 4, L 16, h 10, band 1: d = 4.5 > r (issue 34's audit found −6.75 % with asin(r/R)).
    let (l, r, h, w) = (16.0_f64, 4.0_f64, 10.0_f64, 1.0_f64);
    let d = 0.5 * (h - w);
    let cup = (r * r + d * d) / (2.0 * d);
    // The dome's cross-section along the sides, integrated in height: the chord of the cup's
    // circle at each z above the band's plane (its centre at z = d − R), by Simpson's rule.
    let n = 20_000;
    let chord = |z: f64| 2.0 * (cup * cup - (z - (d - cup)).powi(2)).max(0.0).sqrt();
    let dz = d / n as f64;
    let section: f64 = (0..=n)
        .map(|i| {
            let k = if i == 0 || i == n {
                1.0
            } else if i % 2 == 1 {
                4.0
            } else {
                2.0
            };
            k * chord(i as f64 * dz)
        })
        .sum::<f64>()
        * dz
        / 3.0;
    let cap = std::f64::consts::PI * d * d * (3.0 * cup - d) / 3.0;
    let band = w * (std::f64::consts::PI * r * r + 2.0 * r * (l - 2.0 * r));
    let want = band + 2.0 * (section * (l - 2.0 * r) + cap);
    let got = capsule_volume_mm3(l, r, h, w);
    assert!((got / want - 1.0).abs() < 1e-6, "{got} mm³ against {want}");
    // A shallow cup (d ≤ R) is unchanged: the segment there is the same either way.
    let (h2, d2) = (5.0_f64, 2.0_f64);
    let cup2 = (r * r + d2 * d2) / (2.0 * d2);
    let asin_form = w * (std::f64::consts::PI * r * r + 2.0 * r * (l - 2.0 * r))
        + 2.0
            * ((cup2 * cup2 * (r / cup2).asin() - r * (cup2 - d2)) * (l - 2.0 * r)
                + std::f64::consts::PI * d2 * d2 * (3.0 * cup2 - d2) / 3.0);
    assert!((capsule_volume_mm3(l, r, h2, w) / asin_form - 1.0).abs() < 1e-12);
}
