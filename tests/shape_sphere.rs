//! The compressed sphere (science.md §6.1): volume conservation, Eqs. 25–26 on the mesh,
//! the zero-force sphere's radial error, continuity in ω, errors.

mod common;
use common::{bulge_radius_mm, is_closed, paper_cutaway, sectional_volume_mm3};

use glam::DVec3;
use std::f64::consts::PI;
use tablet_crushing_lab::pde::{BoundaryConditions, BoundaryCurve, PdeSolution, SolidGrid};
use tablet_crushing_lab::shape::*;

fn shape(rs: f64, omega: f64, rc: f64) -> TabletShape {
    let input = SphereShapeInput {
        radius_mm: rs,
        displacement_mm: omega,
        contact_radius_mm: rc,
    };
    sphere_shape(&input, 1, 64).unwrap()
}

/// Eq. (6) contact radius √(r_s ω) and the geometric one √(r_s ω − ω²/4) (science.md §3.4).
fn eq6(rs: f64, omega: f64) -> f64 {
    (rs * omega).sqrt()
}
fn geometric(rs: f64, omega: f64) -> f64 {
    (rs * omega - 0.25 * omega * omega).max(0.0).sqrt()
}

#[test]
fn volume_is_conserved_from_zero_to_large_strain() {
    let rs = 0.7; // Kostrolith granule (Table 1)
    let v0 = 4.0 / 3.0 * PI * rs * rs * rs;
    let mut worst: f64 = 0.0;
    for i in 0..=32 {
        let omega = 1.6 * rs * i as f64 / 32.0;
        for rc in [eq6(rs, omega), geometric(rs, omega)] {
            let s = shape(rs, omega, rc);
            let rel = s.volume_mm3() / v0 - 1.0;
            worst = worst.max(rel.abs());
            assert!(rel.abs() < 0.01, "ω = {omega}: volume error {rel}");
            // Eq. (25): full height 2(r_s − ω/2); Eq. (26): the imposed flat radius.
            assert!((s.full_height_mm() - (2.0 * rs - omega)).abs() < 1e-12);
            assert!((s.contact_radius_mm() - rc).abs() < 1e-12);
            assert!(s.mirrored);
        }
    }
    println!("worst sphere volume error over ω ∈ [0, 1.6 r_s]: {worst:.1e}");
    assert!(worst < 1e-8);
}

/// The conserved volume measured without the library's volume code (which the R_b root find
/// drives): (a) a quadrature of the solid's section areas from its surface points alone
/// (tests/common, Green + midpoint/Richardson, accurate to ~1e-10 here), to 1e-8 of 4/3 π r_s³;
/// (b) the enclosed volume of the closed triangle mesh (divergence theorem) on a 128 × 1 × 512
/// grid, an inscribed polyhedron: below 4/3 π r_s³ by less than 2e-4 (chords in u and v).
#[test]
fn volume_is_conserved_by_independent_measures() {
    let rs = 0.7;
    let v0 = 4.0 / 3.0 * PI * rs * rs * rs;
    let fine = SolidGrid {
        u_divisions: 128,
        w_divisions: 1,
        v_divisions: 512,
        ..SolidGrid::paper()
    };
    for omega in [0.0, 0.35, 0.7, 1.12] {
        for rc in [eq6(rs, omega), geometric(rs, omega)] {
            let s = shape(rs, omega, rc);
            let quad = sectional_volume_mm3(&s, 100, 32) / v0 - 1.0;
            assert!(
                quad.abs() < 1e-8,
                "ω = {omega}, r_c = {rc}: quadrature {quad:e}"
            );
            let mesh = s.mesh(&fine).enclosed_volume_mm3() / v0 - 1.0;
            assert!(
                mesh < 0.0 && mesh > -2e-4,
                "ω = {omega}, r_c = {rc}: mesh {mesh:e}"
            );
        }
    }
}

#[test]
fn zero_force_sphere_radial_error() {
    let rs = 1.0;
    let radial = |sol: &PdeSolution| {
        let mut worst: f64 = 0.0;
        for i in 0..=400 {
            for k in 0..8 {
                let p = sol.point(i as f64 / 400.0, k as f64 * 0.7, 1.0);
                worst = worst.max((p.length() - rs).abs() / rs);
            }
        }
        worst
    };
    // The four circles on the true sphere (R_b = r_s): the pure 4-circle approximation.
    let curves = [0, 1, 2, 3].map(|k| {
        let t = k as f64 / 3.0;
        BoundaryCurve::circle(DVec3::new(0.0, 0.0, t * rs), rs * (1.0 - t * t).sqrt(), 64)
    });
    let plain = PdeSolution::solve(&BoundaryConditions::FourCurves(curves), 1).unwrap();
    let e_plain = radial(&plain);
    let v_plain = 2.0 * plain.volume_mm3() / (4.0 / 3.0 * PI);
    // The volume-matched zero-force shape the app uses.
    let s = shape(rs, 0.0, 0.0);
    let e_used = radial(s.solution());
    let rb = bulge_radius_mm(&s);
    println!(
        "R_b = r_s: worst radial error {:.2} % of r_s, volume {:.2} % low; \
         volume-matched R_b = {rb:.4} r_s: worst radial error {:.2} %",
        100.0 * e_plain,
        100.0 * (1.0 - v_plain),
        100.0 * e_used
    );
    assert!((e_plain - 0.0487).abs() < 5e-4, "{e_plain}");
    assert!((1.0 - v_plain - 0.0312).abs() < 5e-4, "{v_plain}");
    assert!((e_used - 0.0468).abs() < 5e-4, "{e_used}");
    assert!((rb - 1.016).abs() < 1e-3);
    // The equator and the poles are on the sphere.
    assert!((s.solution().point(1.0, 0.3, 1.0) - DVec3::new(0.0, 0.0, rs)).length() < 1e-12);
    assert!((s.full_height_mm() - 2.0 * rs).abs() < 1e-12);
}

#[test]
fn eqs_25_26_equal_the_mesh_measurements() {
    let (rs, omega) = (0.7, 0.3);
    let rc = eq6(rs, omega);
    let s = shape(rs, omega, rc);
    let mesh = s.mesh(&SolidGrid::paper());
    let (lo, hi) = mesh.bounding_box();
    let height = (hi[2] - lo[2]) as f64;
    assert!(
        (height - s.full_height_mm()).abs() < 1e-6,
        "{height} vs {}",
        s.full_height_mm()
    );
    // The top ring: vertices on the platen plane z = H, farthest from the axis.
    let top = hi[2];
    let ring = mesh
        .positions
        .iter()
        .filter(|p| (p[2] - top).abs() < 1e-6)
        .map(|p| (p[0] as f64).hypot(p[1] as f64))
        .fold(0.0, f64::max);
    assert!(
        (ring - s.contact_radius_mm()).abs() < 1e-6,
        "{ring} vs {rc}"
    );
    assert!(
        (lo[2] as f64 + s.full_height_mm() / 2.0).abs() < 1e-6,
        "mirrored about z = 0"
    );
}

#[test]
fn mirrored_sphere_mesh_is_closed_outward_and_matches_the_volume() {
    for omega in [0.0, 0.2, 1.0] {
        let s = shape(1.0, omega, eq6(1.0, omega));
        let mesh = s.mesh(&SolidGrid::paper());
        assert!(mesh.check_finite());
        assert!(is_closed(&mesh), "ω = {omega}");
        let fine = SolidGrid {
            u_divisions: 48,
            w_divisions: 2,
            v_divisions: 128,
            ..SolidGrid::paper()
        };
        let rel = s.mesh(&fine).enclosed_volume_mm3() / s.volume_mm3() - 1.0;
        assert!(
            rel < 0.0 && rel > -0.01,
            "ω = {omega}: inscribed mesh volume {rel}"
        );
        let cut = s.mesh(&paper_cutaway());
        assert!(is_closed(&cut) && cut.enclosed_volume_mm3() > 0.0);
    }
}

#[test]
fn shape_is_continuous_in_displacement() {
    let rs = 0.7;
    let grid = SolidGrid::paper();
    let step = 1e-6;
    for omega in [0.0, 0.05, 0.5, 1.0] {
        let a = shape(rs, omega, eq6(rs, omega)).mesh(&grid);
        let b = shape(rs, omega + step, eq6(rs, omega + step)).mesh(&grid);
        assert_eq!(a.positions.len(), b.positions.len());
        let d = a
            .positions
            .iter()
            .zip(&b.positions)
            .map(|(p, q)| (0..3).map(|i| (p[i] - q[i]).abs()).fold(0.0f32, f32::max))
            .fold(0.0f32, f32::max);
        // √(r_s ω) has an unbounded slope at ω = 0: √(r_s·step) bounds the move there.
        let bound = if omega == 0.0 {
            2.0 * (rs * step).sqrt()
        } else {
            1e-3
        };
        assert!((d as f64) < bound, "ω = {omega}: max vertex move {d}");
    }
}

#[test]
fn bad_inputs_are_typed_errors() {
    let ok = SphereShapeInput {
        radius_mm: 1.0,
        displacement_mm: 0.5,
        contact_radius_mm: 0.7,
    };
    assert!(sphere_shape(&ok, 1, 64).is_ok());
    for bad in [
        SphereShapeInput {
            radius_mm: 0.0,
            ..ok.clone()
        },
        SphereShapeInput {
            radius_mm: f64::NAN,
            ..ok.clone()
        },
        SphereShapeInput {
            displacement_mm: -0.1,
            ..ok.clone()
        },
        SphereShapeInput {
            displacement_mm: 2.0,
            ..ok.clone()
        },
        SphereShapeInput {
            displacement_mm: 5.0,
            ..ok.clone()
        },
        SphereShapeInput {
            contact_radius_mm: f64::INFINITY,
            ..ok.clone()
        },
        SphereShapeInput {
            contact_radius_mm: 100.0,
            ..ok.clone()
        },
    ] {
        assert!(sphere_shape(&bad, 1, 64).is_err(), "{bad:?}");
    }
    assert!(sphere_shape(&ok, 0, 64).is_err());
    // Near the limit (ω = 1.98 r_s) it still works.
    let edge = SphereShapeInput {
        radius_mm: 1.0,
        displacement_mm: 1.98,
        contact_radius_mm: 1.4,
    };
    let s = sphere_shape(&edge, 1, 64).unwrap();
    assert!((s.volume_mm3() / (4.0 / 3.0 * PI) - 1.0).abs() < 0.01);
    assert!(is_closed(&s.mesh(&SolidGrid::paper())));
}
