//! The compressed cylinder (science.md §6.2): volume across strokes and friction, Eqs. 25–26,
//! continuity, errors.

mod common;
use common::{is_closed, sectional_volume_mm3};

use std::f64::consts::PI;
use tablet_crushing_lab::pde::SolidGrid;
use tablet_crushing_lab::shape::*;

fn cyl(stroke: f64, friction: f64) -> TabletShape {
    let input = CylinderShapeInput {
        radius_mm: 5.0,
        height_mm: 4.0,
        stroke_mm: stroke,
        friction,
    };
    cylinder_shape(&input, 1, 64).unwrap()
}

fn radius(s: &TabletShape, u: f64) -> f64 {
    let p = s.solution().point(u, 0.0, 1.0);
    p.x.hypot(p.y)
}

#[test]
fn volume_is_conserved_for_every_friction() {
    let v0 = PI * 25.0 * 4.0;
    let mut worst: f64 = 0.0;
    for kappa in [0.0, 0.25, 0.5, 1.0] {
        for i in 0..=12 {
            let stroke = 2.0 * i as f64 / 12.0; // up to 50 % strain
            let s = cyl(stroke, kappa);
            let rel = s.volume_mm3() / v0 - 1.0;
            worst = worst.max(rel.abs());
            assert!(rel.abs() < 0.01, "κ = {kappa}, Δ = {stroke}: {rel}");
            assert!(
                (s.full_height_mm() - (4.0 - stroke)).abs() < 1e-12,
                "Eq. (25)"
            );
            assert!(!s.mirrored);
        }
    }
    println!("worst cylinder volume error: {worst:.1e}");
    assert!(worst < 1e-8);
}

/// The conserved volume measured without the library's volume code (which gives δ_b): (a) a
/// quadrature of the solid's section areas from its surface points alone (tests/common), to 1e-8
/// of π c² h; (b) the enclosed volume of the closed triangle mesh (divergence theorem) on a
/// 128 × 1 × 512 grid, an inscribed polyhedron: below π c² h by less than 2e-4.
#[test]
fn volume_is_conserved_by_independent_measures() {
    let v0 = PI * 25.0 * 4.0;
    let fine = SolidGrid {
        u_divisions: 128,
        w_divisions: 1,
        v_divisions: 512,
        ..SolidGrid::paper()
    };
    for kappa in [0.0, 0.5, 1.0] {
        for stroke in [-1.0, 0.0, 1.0, 2.0] {
            let s = cyl(stroke, kappa);
            let quad = sectional_volume_mm3(&s, 100, 32) / v0 - 1.0;
            assert!(
                quad.abs() < 1e-8,
                "κ = {kappa}, Δ = {stroke}: quadrature {quad:e}"
            );
            let mesh = s.mesh(&fine).enclosed_volume_mm3() / v0 - 1.0;
            assert!(
                mesh < 0.0 && mesh > -2e-4,
                "κ = {kappa}, Δ = {stroke}: mesh {mesh:e}"
            );
        }
    }
}

#[test]
fn frictionless_is_uniform_and_full_friction_holds_the_ends() {
    let stroke = 1.0;
    let h: f64 = 3.0;
    let c_uniform = 5.0 * (4.0 / h).sqrt();
    let free = cyl(stroke, 0.0);
    // Eq. (26) = ρ_3 = c_e = c' at κ = 0.
    assert!((free.contact_radius_mm() - c_uniform).abs() < 1e-12);
    let spread = (0..=20)
        .map(|i| (radius(&free, i as f64 / 20.0) / c_uniform - 1.0).abs())
        .fold(0.0, f64::max);
    assert!(
        spread < 1e-3,
        "uniform within the M_1 interpolant's wobble: {spread}"
    );
    let held = cyl(stroke, 1.0);
    assert!(
        (held.contact_radius_mm() - 5.0).abs() < 1e-12,
        "ends held at c"
    );
    assert!((radius(&held, 0.0) - 5.0).abs() < 1e-12);
    assert!(radius(&held, 0.5) > c_uniform, "barrelled");
    // Intermediate friction lies between.
    let mid = cyl(stroke, 0.5);
    assert!(mid.contact_radius_mm() < c_uniform && mid.contact_radius_mm() > 5.0);
    assert!(radius(&mid, 0.5) > radius(&free, 0.5) && radius(&mid, 0.5) < radius(&held, 0.5));
}

#[test]
fn circles_only_mode_one_and_mesh_measurements() {
    let s = cyl(0.8, 0.5);
    let c = s.solution().coefficients();
    assert!(c.max_higher_mode_mm < 1e-12 && c.max_remainder_mm < 1e-11);
    assert!((c.a_1x_at_1_mm - c.b_1y_at_1_mm).abs() < 1e-12);
    assert!((c.a_1y_at_1_mm + c.b_1x_at_1_mm).abs() < 1e-12);
    assert!((c.spine_z[1] - 3.2).abs() < 1e-12 && c.spine_z[2].abs() < 1e-12);
    let mesh = s.mesh(&SolidGrid::paper());
    assert!(mesh.check_finite() && is_closed(&mesh));
    let (lo, hi) = mesh.bounding_box();
    assert!(((hi[2] - lo[2]) as f64 - s.full_height_mm()).abs() < 1e-5);
    let ring = mesh
        .positions
        .iter()
        .filter(|p| (p[2] - hi[2]).abs() < 1e-5)
        .map(|p| (p[0] as f64).hypot(p[1] as f64))
        .fold(0.0, f64::max);
    assert!((ring - s.contact_radius_mm()).abs() < 1e-5);
    let fine = SolidGrid {
        u_divisions: 32,
        w_divisions: 2,
        v_divisions: 256,
        ..SolidGrid::paper()
    };
    let rel = s.mesh(&fine).enclosed_volume_mm3() / s.volume_mm3() - 1.0;
    assert!(rel < 0.0 && rel > -2e-3, "mesh volume {rel}");
}

#[test]
fn continuous_in_stroke_and_friction() {
    let grid = SolidGrid::paper();
    let move_of = |a: &TabletShape, b: &TabletShape| {
        let (ma, mb) = (a.mesh(&grid), b.mesh(&grid));
        ma.positions
            .iter()
            .zip(&mb.positions)
            .map(|(p, q)| (0..3).map(|i| (p[i] - q[i]).abs()).fold(0.0f32, f32::max))
            .fold(0.0f32, f32::max) as f64
    };
    for kappa in [0.0, 0.5, 1.0] {
        for stroke in [0.0, 0.5, 1.5] {
            let d = move_of(&cyl(stroke, kappa), &cyl(stroke + 1e-6, kappa));
            assert!(d < 1e-4, "κ = {kappa}, Δ = {stroke}: {d}");
        }
    }
    for kappa in [0.0, 0.5, 1.0 - 1e-6] {
        let d = move_of(&cyl(1.0, kappa), &cyl(1.0, kappa + 1e-6));
        assert!(d < 1e-4, "κ = {kappa}: {d}");
    }
}

#[test]
fn bad_inputs_are_typed_errors() {
    let ok = CylinderShapeInput {
        radius_mm: 5.0,
        height_mm: 4.0,
        stroke_mm: 1.0,
        friction: 0.3,
    };
    assert!(cylinder_shape(&ok, 1, 64).is_ok());
    for bad in [
        CylinderShapeInput {
            radius_mm: -1.0,
            ..ok.clone()
        },
        CylinderShapeInput {
            height_mm: 0.0,
            ..ok.clone()
        },
        CylinderShapeInput {
            stroke_mm: 4.0,
            ..ok.clone()
        },
        CylinderShapeInput {
            stroke_mm: f64::NAN,
            ..ok.clone()
        },
        CylinderShapeInput {
            stroke_mm: -20.0,
            ..ok.clone()
        },
        CylinderShapeInput {
            friction: 1.5,
            ..ok.clone()
        },
        CylinderShapeInput {
            friction: f64::NAN,
            ..ok.clone()
        },
    ] {
        assert!(cylinder_shape(&bad, 1, 64).is_err(), "{bad:?}");
    }
    // Extension (negative stroke) necks the barrel but still conserves volume.
    let ext = CylinderShapeInput {
        stroke_mm: -1.0,
        friction: 1.0,
        ..ok
    };
    let s = cylinder_shape(&ext, 1, 64).unwrap();
    assert!((s.volume_mm3() / (PI * 100.0) - 1.0).abs() < 1e-8);
}
