//! The Bloor–Wilson solver against science.md §5: the M_1 matrix, the remainder test vector,
//! the biharmonic residual per mode, boundary curves met with R, circles, errors.

mod common;
use common::{biharmonic_residual, cell_corners, is_closed, oval_shape, paper_cutaway};

use glam::{DMat4, DVec3, DVec4};
use proptest::prelude::*;
use std::f64::consts::TAU;
use tablet_crushing_lab::pde::*;

fn curve(m: usize, f: impl Fn(f64) -> DVec3) -> BoundaryCurve {
    BoundaryCurve {
        points: (0..m).map(|j| f(TAU * j as f64 / m as f64)).collect(),
    }
}

const UK: [f64; 4] = [0.0, 1.0 / 3.0, 2.0 / 3.0, 1.0];

/// Paper-basis row [e^{nu}, e^{−nu}, u e^{nu}, u e^{−nu}] (science.md §5.3, option A).
fn paper_row(n: f64, u: f64) -> [f64; 4] {
    [
        (n * u).exp(),
        (-n * u).exp(),
        u * (n * u).exp(),
        u * (-n * u).exp(),
    ]
}

/// Non-circular curves with content in every mode up to 16, different per curve.
fn rich_curves(m: usize) -> [BoundaryCurve; 4] {
    [0, 1, 2, 3].map(|k| {
        let kf = k as f64;
        curve(m, move |v| {
            let mut p = DVec3::new(0.2 * kf, -0.1 * kf, 1.5 * kf);
            for n in 1..=16 {
                let nf = n as f64;
                let amp = 1.0 / nf;
                p.x += amp * (nf * v + 0.3 * kf).cos() * (1.0 + 0.1 * kf);
                p.y += amp * (nf * v + 0.7 * kf + 0.2).sin();
                p.z += 0.05 * amp * (nf * v + kf).cos();
            }
            p
        })
    })
}

#[test]
#[allow(clippy::approx_constant)] // the table's printed 6-digit e and 1/e, compared to 1e-6
fn m1_matrix_matches_science_table_and_solver_satisfies_it() {
    // Table of science.md §5.3, entries to 1e-6.
    let table = [
        [1.0, 1.0, 0.0, 0.0],
        [1.395612, 0.716531, 0.465204, 0.238844],
        [1.947734, 0.513417, 1.298489, 0.342278],
        [2.718282, 0.367879, 2.718282, 0.367879],
    ];
    let rows = UK.map(|u| paper_row(1.0, u));
    for (r, t) in rows.iter().zip(&table) {
        for (a, b) in r.iter().zip(t) {
            assert!((a - b).abs() < 1e-6, "{a} vs {b}");
        }
    }
    // cond₂ = σ_max/σ_min from the eigenvalues of MᵀM (power iteration), ≈ 328.8.
    let m = DMat4::from_cols_array_2d(&rows).transpose(); // rows as rows
    let mtm = m.transpose() * m;
    let inv = mtm.inverse();
    let power = |a: DMat4| {
        let mut x = DVec4::ONE;
        let mut lam = 0.0;
        for _ in 0..500 {
            let y = a * x;
            lam = y.length() / x.length();
            x = y.normalize();
        }
        lam
    };
    let cond = (power(mtm) * power(inv)).sqrt();
    assert!((cond - 328.8).abs() < 0.1, "cond₂(M_1) = {cond}");

    // The solver's mode-1 coefficients, converted to the paper's ordering, satisfy
    // M_1·[a_11..a_14] = [c_01..c_31] (the DFT cosine coefficients of the four curves).
    let curves = rich_curves(64);
    let sol = PdeSolution::solve(&BoundaryConditions::FourCurves(curves.clone()), 3).unwrap();
    let mc = sol.mode_coefficients(1).unwrap();
    for (k, c) in curves.iter().enumerate() {
        let ck: DVec3 = c
            .points
            .iter()
            .enumerate()
            .map(|(j, p)| *p * (TAU * j as f64 / 64.0).cos())
            .sum::<DVec3>()
            * (2.0 / 64.0);
        let r = paper_row(1.0, UK[k]);
        // paper ordering a_n1..a_n4 multiplies [e^{nu}, e^{−nu}, u e^{nu}, u e^{−nu}].
        let lhs = mc.a_paper_mm[0] * r[0]
            + mc.a_paper_mm[1] * r[1]
            + mc.a_paper_mm[2] * r[2]
            + mc.a_paper_mm[3] * r[3];
        assert!((lhs - ck).length() < 1e-12, "curve {k}: {lhs} vs {ck}");
    }
}

#[test]
fn remainder_test_vector_of_science_5_4() {
    let c = curve(64, |v| {
        DVec3::new(v.cos() + 0.1 * (3.0 * v).cos(), 0.0, 0.0)
    });
    let bc = BoundaryConditions::FourCurves([c.clone(), c.clone(), c.clone(), c]);
    let s = PdeSolution::solve(&bc, 1).unwrap();
    assert_eq!(s.beta(), 2.0);
    assert!((s.point(0.5, 0.0, 1.0).x - 1.099303).abs() < 1e-6);
    assert!((s.point(1.0 / 6.0, 0.0, 1.0).x - 1.101186).abs() < 1e-6);
    for u in UK {
        assert!((s.point(u, 0.0, 1.0).x - 1.1).abs() < 1e-14, "node u = {u}");
    }
    // Without R (remove it by using N = 3, which captures cos 3v exactly): exact N = 3 values.
    let s3 = PdeSolution::solve(&bc, 3).unwrap();
    assert!((s3.point(0.5, 0.0, 1.0).x - 1.097870).abs() < 1e-6);
    assert!((s3.point(1.0 / 6.0, 0.0, 1.0).x - 1.103766).abs() < 1e-6);
    assert!(s3.coefficients().max_remainder_mm < 1e-12);
}

#[test]
fn biharmonic_residual_is_round_off_for_every_mode_1_to_16() {
    let sol = PdeSolution::solve(&BoundaryConditions::FourCurves(rich_curves(64)), 16).unwrap();
    let mut worst: f64 = 0.0;
    for n in 1..=16 {
        let nf = n as f64;
        for i in 0..=20 {
            let u = i as f64 / 20.0;
            let d = |k| sol.mode_profile(n, u, k).unwrap();
            let ((a0, b0), (a2, b2), (a4, b4)) = (d(0), d(2), d(4));
            // Scale: the size of the largest term n⁴|A| of the operator.
            let scale = nf.powi(4) * (a0.abs().max(b0.abs()).max_element())
                + a4.abs().max(b4.abs()).max_element()
                + 1e-300;
            let la = a4 - a2 * (2.0 * nf * nf) + a0 * nf.powi(4);
            let lb = b4 - b2 * (2.0 * nf * nf) + b0 * nf.powi(4);
            let rel = la.abs().max(lb.abs()).max_element() / scale;
            worst = worst.max(rel);
            assert!(rel < 1e-13, "mode {n} at u = {u}: relative residual {rel}");
        }
    }
    // The whole truncated series, relative to its largest operator term.
    let mut scale: f64 = 0.0;
    for n in 1..=16 {
        let (a, b) = sol.mode_profile(n, 0.0, 0).unwrap();
        scale = scale.max((n as f64).powi(4) * a.abs().max(b.abs()).max_element());
    }
    for i in 0..=10 {
        for k in 0..16 {
            let r = biharmonic_residual(&sol, i as f64 / 10.0, k as f64 * 0.4);
            assert!(r.abs().max_element() / scale < 1e-12);
        }
    }
    println!("worst per-mode relative biharmonic residual: {worst:.2e}");
}

#[test]
fn closed_form_derivatives_agree_with_finite_differences() {
    let sol = PdeSolution::solve(&BoundaryConditions::FourCurves(rich_curves(64)), 6).unwrap();
    let h = 1e-5;
    for n in [1, 3, 6] {
        for u in [0.2, 0.5, 0.8] {
            let a = |uu: f64, k| sol.mode_profile(n, uu, k).unwrap().0;
            let fd1 = (a(u + h, 0) - a(u - h, 0)) / (2.0 * h);
            let fd2 = (a(u + h, 1) - a(u - h, 1)) / (2.0 * h);
            let fd4 = (a(u + h, 3) - a(u - h, 3)) / (2.0 * h);
            let tol = |x: DVec3| 1e-6 * (1.0 + x.abs().max_element());
            assert!((fd1 - a(u, 1)).abs().max_element() < tol(fd1));
            assert!((fd2 - a(u, 2)).abs().max_element() < tol(fd2));
            assert!((fd4 - a(u, 4)).abs().max_element() < tol(fd4));
        }
    }
    // ∂χ/∂u of the whole solution (with R) against a central difference of χ.
    let d = sol.derivative_u(0.4, 1.0, 1.0);
    let fd = (sol.point(0.4 + h, 1.0, 1.0) - sol.point(0.4 - h, 1.0, 1.0)) / (2.0 * h);
    assert!((d - fd).length() < 1e-6 * (1.0 + d.length()));
}

fn max_boundary_error(sol: &PdeSolution, curves: &[BoundaryCurve; 4]) -> f64 {
    let m = curves[0].points.len();
    let mut worst: f64 = 0.0;
    for (k, c) in curves.iter().enumerate() {
        for (j, p) in c.points.iter().enumerate() {
            let q = sol.point(UK[k], TAU * j as f64 / m as f64, 1.0);
            worst = worst.max((q - *p).abs().max_element());
        }
    }
    worst
}

#[test]
fn non_circular_curves_are_met_to_1e_12_with_the_remainder() {
    let curves = rich_curves(64);
    let bc = BoundaryConditions::FourCurves(curves.clone());
    for n in [1, 2, 5, 8, 12, 16] {
        let sol = PdeSolution::solve(&bc, n).unwrap();
        let err = max_boundary_error(&sol, &curves);
        assert!(err < 1e-12, "N = {n}: boundary error {err:e}");
        if n < 16 {
            assert!(
                sol.coefficients().max_remainder_mm > 1e-6,
                "R should be doing work at N = {n}"
            );
        }
    }
}

#[test]
fn fig3_rectangles_with_five_modes() {
    // 48 samples: the perimeter 12 of the first rectangle puts sample 4 on its corner (2, 1).
    let curves = fig3_rectangles(48);
    let sol = PdeSolution::solve(&BoundaryConditions::FourCurves(curves.clone()), 5).unwrap();
    assert!(max_boundary_error(&sol, &curves) < 1e-12);
    let c = sol.coefficients();
    assert!(c.max_higher_mode_mm > 1e-3, "a rectangle has n ≥ 2 content");
    assert!(
        c.max_remainder_mm > 1e-3,
        "N = 5 cannot hold a corner: R restores it"
    );
    let corner = sol.point(0.0, TAU * 4.0 / 48.0, 1.0);
    assert!(
        (corner - DVec3::new(2.0, 1.0, 0.0)).length() < 1e-12,
        "{corner}"
    );
    // Spine through the rectangles' centres; height by Eq. (25) general form.
    assert!((sol.height_mm() - 3.6).abs() < 1e-12);
    assert!((sol.spine(1.0) - DVec3::new(0.9, 0.2, 3.6)).length() < 1e-12);
    let v = sol.volume_mm3();
    assert!(v.is_finite() && v > 0.0);
}

#[test]
fn position_derivative_conditions_are_met() {
    let p0 = BoundaryCurve::rectangle(DVec3::ZERO, 2.0, 1.0, 48);
    let p1 = BoundaryCurve::ellipse(DVec3::new(0.0, 0.0, 2.0), 1.0, 0.6, 48);
    let d0 = curve(48, |v| DVec3::new(0.5 * v.cos(), 0.5 * v.sin(), 1.0));
    let d1 = curve(48, |v| {
        DVec3::new(-0.3 * v.cos(), 0.2 * (2.0 * v).sin(), 3.0)
    });
    let bc = BoundaryConditions::PositionDerivative {
        p0: p0.clone(),
        p1: p1.clone(),
        d0: d0.clone(),
        d1: d1.clone(),
    };
    let sol = PdeSolution::solve(&bc, 4).unwrap();
    for j in 0..48 {
        let v = TAU * j as f64 / 48.0;
        assert!((sol.point(0.0, v, 1.0) - p0.points[j]).length() < 1e-12);
        assert!((sol.point(1.0, v, 1.0) - p1.points[j]).length() < 1e-12);
        assert!((sol.derivative_u(0.0, v, 1.0) - d0.points[j]).length() < 1e-11);
        assert!((sol.derivative_u(1.0, v, 1.0) - d1.points[j]).length() < 1e-11);
    }
    // Spine: A_0(0) = 0 (means), A_0'(0) = (0, 0, 1).
    assert!((sol.spine(0.0)).length() < 1e-12);
}

#[test]
fn circles_keep_only_mode_one_and_the_spine() {
    // Circles with a phase φ: x = x0 + r cos(v+φ), y = y0 + r sin(v+φ) (science.md §2, Eqs. 18–24).
    let (x0, y0, phi) = (0.7, -0.4, 0.3);
    let radii = [1.0, 1.3, 1.2, 0.8];
    let curves = [0, 1, 2, 3].map(|k| {
        let r = radii[k];
        curve(64, move |v| {
            DVec3::new(
                x0 + r * (v + phi).cos(),
                y0 + r * (v + phi).sin(),
                k as f64 * 0.5,
            )
        })
    });
    for n in [1, 4, 16] {
        let sol = PdeSolution::solve(&BoundaryConditions::FourCurves(curves.clone()), n).unwrap();
        let c = sol.coefficients();
        assert!(
            c.max_higher_mode_mm < 1e-12,
            "higher {}",
            c.max_higher_mode_mm
        );
        // R is the round-off residual of the circles, amplified by M_β⁻¹ (≈ 1e-12 at β = 17).
        assert!(
            c.max_remainder_mm < 1e-11,
            "remainder {}",
            c.max_remainder_mm
        );
        assert!(max_boundary_error(&sol, &curves) < 1e-12);
        for i in 0..=10 {
            let (a1, b1) = sol.mode_profile(1, i as f64 / 10.0, 0).unwrap();
            assert!((a1.x - b1.y).abs() < 1e-12, "A_1x = B_1y (Eq. 20)");
            assert!((a1.y + b1.x).abs() < 1e-12, "A_1y = −B_1x (Eq. 24)");
        }
        // Eq. (26) = ρ_3 exactly; A_1x(1) = r cos φ.
        assert!((sol.contact_radius_mm() - 0.8).abs() < 1e-12);
        assert!((c.a_1x_at_1_mm - 0.8 * phi.cos()).abs() < 1e-12);
        assert!((c.a_1y_at_1_mm - 0.8 * phi.sin()).abs() < 1e-12);
        // Spine: A_0x ≡ x0, A_0y ≡ y0, linear z (equal spacing): Eq. (17), (25).
        let s = sol.spine_coefficients();
        assert!((s[0].x - x0).abs() < 1e-12 && (s[0].y - y0).abs() < 1e-12);
        assert!(s[1].x.abs() < 1e-12 && s[2].z.abs() < 1e-12 && s[3].z.abs() < 1e-12);
        assert!((c.spine_z[1] - 1.5).abs() < 1e-12 && (sol.height_mm() - 1.5).abs() < 1e-12);
    }
}

#[test]
fn eq25_general_form_for_an_unevenly_spaced_spine() {
    let z = [0.0, 0.2, 1.4, 2.0];
    let curves = [0, 1, 2, 3].map(|k| BoundaryCurve::circle(DVec3::new(0.0, 0.0, z[k]), 1.0, 32));
    let sol = PdeSolution::solve(&BoundaryConditions::FourCurves(curves), 1).unwrap();
    let c = sol.coefficients();
    assert!((sol.height_mm() - 2.0).abs() < 1e-12);
    assert!(
        (c.spine_z[1] - 2.0).abs() > 0.1,
        "a_01z alone is not the height here"
    );
    assert!((c.spine_z[1] + c.spine_z[2] + c.spine_z[3] - 2.0).abs() < 1e-12);
}

#[test]
fn oval_tablet_from_ellipses() {
    let (a, b, h) = (6.0, 3.5, 4.0);
    let shape = oval_shape(a, b, h, 3, 64).unwrap();
    let sol = shape.solution();
    let c = sol.coefficients();
    assert!(c.max_higher_mode_mm < 1e-12 && c.max_remainder_mm < 1e-12);
    assert!((c.a_1x_at_1_mm - 0.85 * a).abs() < 1e-12);
    assert!((c.b_1y_at_1_mm - 0.85 * b).abs() < 1e-12);
    assert!(c.a_1y_at_1_mm.abs() < 1e-12 && c.b_1x_at_1_mm.abs() < 1e-12);
    assert!((shape.full_height_mm() - h).abs() < 1e-12);
    // Volume: an elliptic section scales a circle's, so V = π a b ∫ s(u)² H du; check against a
    // circle of radius 1 with the same scale profile.
    let circ = oval_shape(1.0, 1.0, h, 1, 64).unwrap();
    assert!((shape.volume_mm3() / (a * b) - circ.volume_mm3()).abs() < 1e-9 * circ.volume_mm3());
    // The oval's mesh is closed and its enclosed volume agrees within mesh resolution.
    let grid = SolidGrid {
        u_divisions: 24,
        w_divisions: 4,
        v_divisions: 128,
        ..SolidGrid::paper()
    };
    let mesh = shape.mesh(&grid);
    assert!(mesh.check_finite() && is_closed(&mesh));
    let rel = mesh.enclosed_volume_mm3() / shape.volume_mm3() - 1.0;
    assert!(rel.abs() < 5e-3, "mesh vs parametric volume: {rel}");
}

#[test]
fn solver_errors_are_typed() {
    let c = BoundaryCurve::circle(DVec3::ZERO, 1.0, 16);
    let four = BoundaryConditions::FourCurves([c.clone(), c.clone(), c.clone(), c.clone()]);
    assert_eq!(
        PdeSolution::solve(&four, 0),
        Err(PdeError::InvalidModes { modes: 0 })
    );
    assert!(matches!(
        PdeSolution::solve(&four, MAX_MODES + 1),
        Err(PdeError::InvalidModes { .. })
    ));
    assert!(matches!(
        PdeSolution::solve(&four, 8),
        Err(PdeError::InvalidSamples { .. })
    ));
    assert!(PdeSolution::solve(&four, 7).is_ok());
    let short = BoundaryCurve::circle(DVec3::ZERO, 1.0, 12);
    let bad = BoundaryConditions::FourCurves([c.clone(), short, c.clone(), c.clone()]);
    assert!(matches!(
        PdeSolution::solve(&bad, 1),
        Err(PdeError::SampleCountMismatch { curve: 1, .. })
    ));
    let mut nan = c.clone();
    nan.points[3].y = f64::NAN;
    let bad = BoundaryConditions::FourCurves([c.clone(), c.clone(), nan, c.clone()]);
    assert_eq!(
        PdeSolution::solve(&bad, 1),
        Err(PdeError::NonFinite {
            curve: 2,
            sample: 3
        })
    );
    let empty = BoundaryCurve { points: vec![] };
    let bad = BoundaryConditions::FourCurves([empty.clone(), empty.clone(), empty.clone(), empty]);
    assert!(PdeSolution::solve(&bad, 1).is_err());
    // Display names the problem.
    assert!(PdeError::InvalidModes { modes: 0 }
        .to_string()
        .contains("N = 0"));
}

#[test]
fn solid_grid_defaults_and_validation() {
    let g = SolidGrid::default();
    assert_eq!(g, SolidGrid::paper());
    assert_eq!(g.cell_count(), 2000);
    assert!(g.validate().is_ok());
    assert!(paper_cutaway().validate().is_ok());
    let big = SolidGrid {
        u_divisions: 64,
        w_divisions: 64,
        v_divisions: 256,
        ..g.clone()
    };
    assert!(big.validate().is_ok());
    assert_eq!(big.cell_count(), 64 * 64 * 256);
    for bad in [
        SolidGrid {
            u_divisions: 0,
            ..g.clone()
        },
        SolidGrid {
            w_divisions: 1000,
            ..g.clone()
        },
        SolidGrid {
            v_divisions: 2,
            ..g.clone()
        },
        SolidGrid {
            v_start: 2.0,
            v_end: 1.0,
            ..g.clone()
        },
        SolidGrid {
            v_start: -0.1,
            ..g.clone()
        },
        SolidGrid {
            v_end: 7.0,
            ..g.clone()
        },
        SolidGrid {
            v_end: f64::NAN,
            ..g.clone()
        },
    ] {
        assert!(
            matches!(bad.validate(), Err(PdeError::InvalidGrid { .. })),
            "{bad:?}"
        );
        assert!(bad.sanitized().validate().is_ok());
    }
}

#[test]
fn hexahedral_cells_tile_the_solid() {
    // Σ of the 2000 paper cells' volumes (each split into 6 tetrahedra) ≈ the parametric volume.
    let shape = oval_shape(2.0, 2.0, 3.0, 1, 64).unwrap();
    let g = SolidGrid::paper();
    let mut count = 0;
    let mut vol = 0.0;
    for i in 0..g.u_divisions {
        for j in 0..g.w_divisions {
            for k in 0..g.v_divisions {
                let c = cell_corners(&g, shape.solution(), i, j, k).unwrap();
                count += 1;
                let tet = |a: usize, b: usize, d: usize, e: usize| {
                    (c[b] - c[a]).dot((c[d] - c[a]).cross(c[e] - c[a])) / 6.0
                };
                vol += tet(0, 1, 3, 4)
                    + tet(1, 2, 3, 6)
                    + tet(1, 3, 4, 6)
                    + tet(3, 4, 6, 7)
                    + tet(1, 4, 5, 6);
            }
        }
    }
    assert_eq!(count, g.cell_count());
    assert!(cell_corners(&g, shape.solution(), 10, 0, 0).is_none());
    let rel = vol.abs() / shape.volume_mm3() - 1.0;
    assert!(rel.abs() < 0.03, "cells vs parametric volume {rel}");
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]

    #[test]
    fn random_curves_are_met_and_never_nan(
        coeffs in proptest::collection::vec(-2.0f64..2.0, 4 * 3 * 6),
        n in 1usize..=8,
        u in -1.0f64..2.0, v in -10.0f64..10.0, w in -1.0f64..2.0,
    ) {
        let curves = [0, 1, 2, 3].map(|k| {
            let c = coeffs[k * 18..(k + 1) * 18].to_vec();
            curve(40, move |v| {
                let mut p = DVec3::new(0.0, 0.0, k as f64);
                for m in 0..6 {
                    let t = (m as f64 + 1.0) * v;
                    p += DVec3::new(c[m] * t.cos(), c[6 + m] * t.sin(), 0.1 * c[12 + m] * t.cos());
                }
                p
            })
        });
        let sol = PdeSolution::solve(&BoundaryConditions::FourCurves(curves.clone()), n).unwrap();
        prop_assert!(max_boundary_error(&sol, &curves) < 1e-11);
        prop_assert!(sol.point(u, v, w).is_finite());
        prop_assert!(sol.point(f64::NAN, f64::INFINITY, f64::NAN).is_finite());
        prop_assert!(sol.volume_mm3().is_finite());
        let c = sol.coefficients();
        prop_assert!(c.max_higher_mode_mm.is_finite() && c.max_remainder_mm.is_finite());
    }
}
