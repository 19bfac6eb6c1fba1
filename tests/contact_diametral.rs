//! The breaking-force test's formulas (issue 14), each against an independent route:
//! the approach of the platens against a numerical 2D elasticity solution, the breaking force
//! against πDt·σ/2, Pitt's biconvex formula against the flat-faced one as the domes vanish, and
//! the seeded Weibull batch against its own definition and its distribution's moments.

mod common;

use common::gauss_legendre;
use std::f64::consts::PI;
use tablet_crushing_lab::contact::{
    strengths_mpa, tablet_strength_mpa, Batch, Tablet, ValidityWarning,
};

/// The stress (σ_xx, σ_yy) at (0, y) of a disk of radius R under Hertz pressure of total P (per
/// unit thickness) on the two arcs of half-width a at (0, ±R): each pressure element is a force
/// toward the centre, so each antipodal pair is the two-point-load disk of Timoshenko & Goodier
/// (Theory of Elasticity, §41): two Flamant fields σ_r = −(2 dP/π) cos θ / r plus a uniform
/// tension 2 dP/(πD). Summed over the elements, the uniform part is 2P/(πD).
fn disk_stress(p: f64, r_disk: f64, a: f64, y: f64, rule: &[(f64, f64)]) -> (f64, f64) {
    let (mut sxx, mut syy) = (0.0, 0.0);
    for &(x, w) in rule {
        // s = a sin θ: p(s) ds = (2P/π) cos²θ dθ, θ ∈ [−π/2, π/2].
        let theta = 0.5 * PI * x;
        let dp = 2.0 * p / PI * theta.cos().powi(2) * 0.5 * PI * w;
        let phi = a * theta.sin() / r_disk;
        for sign in [1.0, -1.0] {
            let (px, py) = (sign * r_disk * phi.sin(), sign * r_disk * phi.cos());
            let (dx, dy) = (-px, y - py);
            let r = dx.hypot(dy);
            let (ex, ey) = (dx / r, dy / r);
            let cos_t = -(ex * px + ey * py) / r_disk; // angle from the load direction (inward)
            let sr = -2.0 * dp / PI * cos_t / r;
            sxx += sr * ex * ex;
            syy += sr * ey * ey;
        }
    }
    let t = 2.0 * p / (PI * 2.0 * r_disk);
    (sxx + t, syy + t)
}

/// Composite Gauss–Legendre on [−1, 1] with panels graded geometrically toward 0 (down to
/// 1e-7), for the Flamant kernel's peak under a point close to the contact.
fn graded_rule() -> Vec<(f64, f64)> {
    let gl = gauss_legendre(12);
    let mut edges: Vec<f64> = (0..=100)
        .map(|k| 10f64.powf(-7.0 * k as f64 / 100.0))
        .collect();
    edges.push(0.0);
    let mut out = Vec::new();
    for win in edges.windows(2) {
        let (hi, lo) = (win[0], win[1]);
        for &(x, w) in &gl {
            let u = lo + (hi - lo) * (x + 1.0) / 2.0;
            let wu = w * (hi - lo) / 2.0;
            out.push((u, wu));
            out.push((-u, wu));
        }
    }
    out
}

/// The change of the loaded diameter, −2∫₀^R ε_yy(0, y) dy, in plane strain.
fn numeric_approach(p: f64, r_disk: f64, e: f64, nu: f64, a: f64) -> f64 {
    let rule_s = graded_rule();
    let rule_y = gauss_legendre(48);
    // Panels graded geometrically toward the contact, down to 1e-7 R.
    let mut edges = vec![0.0];
    for k in (0..=70).rev() {
        edges.push(r_disk * (1.0 - 10f64.powf(-7.0 * k as f64 / 70.0)));
    }
    edges.push(r_disk);
    edges.dedup();
    let mut total = 0.0;
    for win in edges.windows(2) {
        let (lo, hi) = (win[0], win[1]);
        for &(x, w) in &rule_y {
            let y = lo + (hi - lo) * (x + 1.0) / 2.0;
            let (sxx, syy) = disk_stress(p, r_disk, a, y, &rule_s);
            let eyy = ((1.0 - nu * nu) * syy - nu * (1.0 + nu) * sxx) / e;
            total += eyy * w * (hi - lo) / 2.0;
        }
    }
    -2.0 * total
}

#[test]
fn the_approach_formula_matches_the_numerical_disk_solution() {
    // 8 mm × 3 mm lactose tablet (Table 1), and a softer, thinner one.
    let mut worst: f64 = 0.0;
    for (c, t, e, nu) in [(4.0, 3.0, 3570.0, 0.12), (5.0, 2.0, 800.0, 0.3)] {
        let tablet = Tablet {
            diameter_mm: 2.0 * c,
            thickness_mm: t,
            band_mm: None,
            length_mm: None,
        };
        let e_star = e / (1.0 - nu * nu);
        for f in [5.0, 50.0, 400.0] {
            let b = tablet.contact_half_width_mm(e_star, f);
            let numeric = numeric_approach(f / t, c, e, nu, b);
            let formula = tablet.approach_mm(e, nu, f);
            let rel = (formula / numeric - 1.0).abs();
            let b_over_r = b / c;
            eprintln!(
                "c {c} t {t} E {e} ν {nu} F {f}: b/R {b_over_r:.4}, Δ formula {formula:.6e} mm, \
                 numeric {numeric:.6e} mm, rel {rel:.2e}"
            );
            // Johnson's form is the small-contact limit: the gap grows with b/R, below 0.3 %
            // while b/R < 0.05 (the figures per ν: the next test).
            assert!(rel < 0.003 || b_over_r > 0.05, "{rel} at b/R {b_over_r}");
            worst = worst.max(rel);
        }
    }
    assert!(worst < 0.015, "{worst}");
}

#[test]
fn the_half_width_is_hertz_line_contact() {
    // Johnson (1985) §4.3: p0 = √(P E*/(π R)), and P = (π/2) p0 b (the elliptic pressure's
    // resultant): so b = 2P/(π p0), a second expression of the same contact.
    let tablet = Tablet {
        diameter_mm: 10.0,
        thickness_mm: 3.5,
        band_mm: None,
        length_mm: None,
    };
    let e_star = 5000.0 / (1.0 - 0.31f64.powi(2));
    for f in [1.0, 80.0, 300.0] {
        let p = f / 3.5;
        let p0 = (p * e_star / (PI * 5.0)).sqrt();
        let b = tablet.contact_half_width_mm(e_star, f);
        assert!((b / (2.0 * p / (PI * p0)) - 1.0).abs() < 1e-14, "{f}");
    }
    assert_eq!(tablet.contact_half_width_mm(e_star, 0.0), 0.0);
    assert_eq!(tablet.approach_mm(5000.0, 0.31, 0.0), 0.0);
}

#[test]
fn the_breaking_force_of_a_flat_tablet_is_pi_d_t_sigma_over_two() {
    for (d, t, ts) in [(8.0, 3.0, 1.5), (10.0, 3.5, 4.0), (13.0, 6.0, 0.4)] {
        let tablet = Tablet {
            diameter_mm: d,
            thickness_mm: t,
            band_mm: None,
            length_mm: None,
        };
        let f_b = tablet.breaking_force_n(ts).unwrap();
        let expected = PI * d * t * ts / 2.0;
        assert!(
            (f_b / expected - 1.0).abs() < 4.0 * f64::EPSILON,
            "{f_b} vs {expected}"
        );
        // And σ_t = 2F/(πDt) reaches the strength there.
        let sigma = tablet.tensile_stress_mpa(f_b).unwrap();
        assert!((sigma / ts - 1.0).abs() < 4.0 * f64::EPSILON);
        assert!((tablet.tensile_stress_mpa(10.0).unwrap() - 20.0 / (PI * d * t)).abs() < 1e-15);
    }
}

#[test]
fn pitt_tends_to_the_flat_form_as_the_band_reaches_the_thickness() {
    // At W = t Pitt's bracket is 5.99 t/D − 0.116, the flat-faced Fell–Newton bracket is 5 t/D:
    // how close Pitt's fit comes to the exact flat result over its fitted t/D range.
    let d = 10.0;
    let mut worst: f64 = 0.0;
    for t in [1.2, 2.0, 3.0, 4.4] {
        let flat = Tablet {
            diameter_mm: d,
            thickness_mm: t,
            band_mm: None,
            length_mm: None,
        };
        let nearly_flat = Tablet {
            band_mm: Some(t * (1.0 - 1e-9)),
            ..flat
        };
        let ratio = nearly_flat.tensile_stress_mpa(100.0).unwrap()
            / flat.tensile_stress_mpa(100.0).unwrap();
        let at_w_eq_t = 5.0 * t / d / (5.99 * t / d - 0.116);
        eprintln!("t/D {:.2}: Pitt / Fell–Newton at W → t = {ratio:.4}", t / d);
        assert!((ratio / at_w_eq_t - 1.0).abs() < 1e-8);
        worst = worst.max((ratio - 1.0).abs());
    }
    eprintln!(
        "largest Pitt − Fell–Newton gap at W = t over t/D 0.12–0.44: {:.1} %",
        worst * 100.0
    );
    assert!(worst < 0.15, "{worst}");
    // Domes add material off the band: a thinner band at the same t gives a higher stress per N
    // than the flat tablet of thickness t would.
    let biconvex = Tablet {
        diameter_mm: 10.0,
        thickness_mm: 4.0,
        band_mm: Some(2.5),
        length_mm: None,
    };
    let k = 2.84 * 0.4 - 0.126 * 4.0 / 2.5 + 3.15 * 0.25 + 0.01;
    assert!((biconvex.tensile_stress_mpa(50.0).unwrap() - 500.0 / (PI * 100.0) / k).abs() < 1e-13);
    let f_b = biconvex.breaking_force_n(2.0).unwrap();
    assert!((f_b - 2.0 * PI * 100.0 * k / 10.0).abs() < 1e-12);
}

#[test]
fn validity_flags_wide_contacts_and_pitt_outside_its_fit() {
    let flat = Tablet {
        diameter_mm: 10.0,
        thickness_mm: 3.0,
        band_mm: None,
        length_mm: None,
    };
    assert!(flat.warnings(1.0, 0.1 * 5.0 * 0.99, 1e9).is_empty());
    assert!(matches!(
        flat.warnings(1.0, 0.1 * 5.0 * 1.01, 1e9)[..],
        [ValidityWarning::DiametralWideContact { .. }]
    ));
    let inside = Tablet {
        diameter_mm: 10.0,
        thickness_mm: 4.0,
        band_mm: Some(2.5),
        length_mm: None,
    };
    assert!(inside.warnings(1.0, 0.01, 1e9).is_empty());
    let thin_band = Tablet {
        band_mm: Some(0.4),
        ..inside
    };
    assert!(matches!(
        thin_band.warnings(1.0, 0.01, 1e9)[..],
        [ValidityWarning::PittOutsideFit { .. }]
    ));
    // The line contact yields where its Hertz peak pressure 2F/(πbW) passes s_y.
    let (f, b) = (100.0, 0.2);
    let p0 = 2.0 * f / (PI * b * 2.5);
    assert!((inside.peak_pressure_mpa(f, b) - p0).abs() < 1e-12);
    assert!(inside.warnings(f, b, 1.01 * p0).is_empty());
    assert!(matches!(
        inside.warnings(f, b, 0.99 * p0)[..],
        [ValidityWarning::DiametralPlasticContact { .. }]
    ));
    // A band so thin that Pitt's bracket is ≤ 0 has no stress (the model refuses it).
    let no_band = Tablet {
        band_mm: Some(0.01),
        ..inside
    };
    assert_eq!(no_band.tensile_stress_per_n(), None);
}

#[test]
fn the_batch_is_its_seeded_weibull_draws() {
    use rand_chacha::rand_core::SeedableRng;
    use rand_distr::{Distribution, OpenClosed01};
    let (ts, m, seed) = (1.5, 10.0, 7);
    let s = strengths_mpa(ts, m, seed, 50).unwrap();
    // The same seed, the same batch; another seed, another.
    assert_eq!(s, strengths_mpa(ts, m, seed, 50).unwrap());
    assert_ne!(s, strengths_mpa(ts, m, seed + 1, 50).unwrap());
    // A batch of 10 is the first ten of a batch of 50, and tablet i is the i-th.
    assert_eq!(strengths_mpa(ts, m, seed, 10).unwrap()[..], s[..10]);
    for i in 1..=50 {
        assert_eq!(tablet_strength_mpa(ts, m, seed, i), Some(s[i - 1]));
    }
    assert_eq!(tablet_strength_mpa(ts, m, seed, 0), Some(ts));
    // σ_i = σ_0 (−ln U_i)^{1/m} with U_i ∈ (0, 1] from ChaCha8 seeded the same way.
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
    for &x in &s {
        let u: f64 = OpenClosed01.sample(&mut rng);
        let expected = ts * (-u.ln()).powf(1.0 / m);
        assert!((x / expected - 1.0).abs() < 1e-14, "{x} vs {expected}");
    }
}

#[test]
fn a_large_batch_converges_to_the_weibull_mean_and_spread() {
    // Γ(1 + 1/m) and Γ(1 + 2/m) for m = 10 and m = 5 (tabulated values).
    let gamma = |x: f64| match x {
        x if (x - 1.1).abs() < 1e-12 => 0.951_350_769_866_873_2,
        x if (x - 1.2).abs() < 1e-12 => 0.918_168_742_399_760_6,
        x if (x - 1.4).abs() < 1e-12 => 0.887_263_817_503_075_4,
        _ => unreachable!(),
    };
    let n = 200_000;
    for m in [10.0, 5.0] {
        let ts = 2.0;
        let s = strengths_mpa(ts, m, 1, n).unwrap();
        let mean = s.iter().sum::<f64>() / n as f64;
        let var = s.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1) as f64;
        let mean_exact = ts * gamma(1.0 + 1.0 / m);
        let var_exact = ts * ts * (gamma(1.0 + 2.0 / m) - gamma(1.0 + 1.0 / m).powi(2));
        let se = (var_exact / n as f64).sqrt();
        eprintln!(
            "m {m}: mean {mean:.5} vs σ0Γ(1+1/m) {mean_exact:.5} ({:.1} SE); SD {:.5} vs {:.5}",
            (mean - mean_exact) / se,
            var.sqrt(),
            var_exact.sqrt()
        );
        assert!((mean - mean_exact).abs() < 5.0 * se);
        assert!((var.sqrt() / var_exact.sqrt() - 1.0).abs() < 0.01);
    }
}

#[test]
fn the_batch_summary_is_that_of_its_tablets() {
    let tablet = Tablet {
        diameter_mm: 10.0,
        thickness_mm: 3.5,
        band_mm: None,
        length_mm: None,
    };
    let b = Batch::test(&tablet, 4.0, 10.0, 3, 10).unwrap();
    assert_eq!(b.forces_n.len(), 10);
    // Each tablet breaks where Fell–Newton's σ_t = 2F/(πDt) reaches its strength σ:
    // F_b = π·D·t·σ/2 = π·10·3.5·σ/2 = 17.5π·σ.
    for (f, s) in b.forces_n.iter().zip(&b.tensile_mpa) {
        let by_hand = 17.5 * PI * s;
        assert!(
            (f / by_hand - 1.0).abs() < 1e-14,
            "{f} vs {by_hand} at σ = {s}"
        );
    }
    let mean = b.forces_n.iter().sum::<f64>() / 10.0;
    assert!((b.mean_n - mean).abs() < 1e-12);
    assert!(b.min_n <= b.mean_n && b.mean_n <= b.max_n);
    assert!(b.forces_n.contains(&b.min_n) && b.forces_n.contains(&b.max_n));
    let tm = b.tensile_mpa.iter().sum::<f64>() / 10.0;
    let sd = (b.tensile_mpa.iter().map(|x| (x - tm).powi(2)).sum::<f64>() / 9.0).sqrt();
    assert!((b.tensile_mean_mpa - tm).abs() < 1e-12 && (b.tensile_sd_mpa - sd).abs() < 1e-12);
    assert_eq!(Batch::test(&tablet, 4.0, 10.0, 3, 0), None);
    assert_eq!(
        Batch::test(&tablet, 4.0, 10.0, 3, 1)
            .unwrap()
            .tensile_sd_mpa,
        0.0
    );
}

mod properties {
    use proptest::prelude::*;
    use tablet_crushing_lab::contact::{
        SphereLaw, SphereMaterial, SphereModel, Tablet, YieldConvention,
    };

    fn log_uniform(lo: f64, hi: f64) -> impl Strategy<Value = f64> {
        (lo.ln()..hi.ln()).prop_map(f64::exp)
    }

    proptest! {
        /// Over random round tablets (flat or biconvex inside Pitt's bracket > 0): the stress at
        /// F_b is the strength, and the approach and the half-width grow with the force.
        #[test]
        fn breaking_and_contact_are_consistent(
            d in log_uniform(3.0, 25.0),
            t_over_d in 0.1f64..0.6,
            band_frac in 0.3f64..1.0,
            biconvex in any::<bool>(),
            ts in log_uniform(0.05, 20.0),
            e in log_uniform(100.0, 2e4),
            nu in 0.0f64..0.45,
        ) {
            let t = t_over_d * d;
            let tablet = Tablet {
                diameter_mm: d,
                thickness_mm: t,
                band_mm: biconvex.then_some(band_frac * t),
                length_mm: None,
            };
            if let Some(f_b) = tablet.breaking_force_n(ts) {
                prop_assert!(f_b > 0.0 && f_b.is_finite());
                let s = tablet.tensile_stress_mpa(f_b).unwrap();
                prop_assert!((s / ts - 1.0).abs() < 1e-12);
                let e_star = e / (1.0 - nu * nu);
                let (b1, b2) = (tablet.contact_half_width_mm(e_star, 0.5 * f_b), tablet.contact_half_width_mm(e_star, f_b));
                prop_assert!(b2 > b1 && ((b2 / b1) - 2f64.sqrt()).abs() < 1e-12);
                let (a1, a2) = (tablet.approach_mm(e, nu, 0.5 * f_b), tablet.approach_mm(e, nu, f_b));
                // Monotone while the contact is narrow (4R/b > e^{1.5}, b/R < 0.9).
                if b2 < 0.9 * 0.5 * d {
                    prop_assert!(a2 > a1 && a1 > 0.0, "{a1} {a2}");
                }
            } else {
                prop_assert!(biconvex, "a flat tablet always has F_b");
            }
        }

        /// Below yield the three sphere laws are one law; above it Hertz is stiffest and
        /// Antonyuk softest, for any material.
        #[test]
        fn the_laws_share_hertz_below_yield(
            r in log_uniform(0.01, 20.0),
            e in log_uniform(10.0, 1e5),
            nu in 0.0f64..0.49,
            sy_over_e in log_uniform(1e-3, 0.1),
            f_over_fy in log_uniform(1e-3, 1e3),
        ) {
            let m = SphereMaterial {
                radius_mm: r,
                youngs_modulus_mpa: e,
                poisson_ratio: nu,
                micro_yield_strength_mpa: sy_over_e * e,
            };
            let laws = SphereModel::ALL
                .map(|k| SphereLaw::with_model(m, YieldConvention::Continuous, k).unwrap());
            let f = f_over_fy * laws[0].yield_force_n();
            let w: Vec<f64> = laws.iter().map(|l| l.displacement_mm(f).unwrap()).collect();
            if f_over_fy <= 1.0 {
                prop_assert!(w[0] == w[1] && w[1] == w[2]);
            } else if f_over_fy > 1.001 {
                prop_assert!(w[2] < w[1] && w[1] < w[0], "{w:?}");
            }
        }
    }
}

/// The figures of `src/contact/diametral.rs`'s module doc, each at the ν it names: the gap
/// between Johnson's approach and the numerical disk solution at b/R = 0.012, 0.04, 0.11, 0.24
/// for ν = 0.12 (lactose, Table 1) and ν = 0.3, the 8 mm × 3 mm tablet of E = 3570 MPa; the
/// force is the one that gives that b/R (b = √(4FR/(πtE*)), so F = π t E* b² / (4R)).
#[test]
fn the_approach_error_figures_are_those_of_the_module_doc() {
    let (c, t, e) = (4.0, 3.0, 3570.0);
    let tablet = Tablet {
        diameter_mm: 2.0 * c,
        thickness_mm: t,
        band_mm: None,
        length_mm: None,
    };
    // (ν, b/R, relative gap in % as the module doc states it, to ±0.05 points).
    let stated = [
        (0.12, 0.012, 0.063),
        (0.12, 0.04, 0.258),
        (0.12, 0.11, 0.844),
        (0.12, 0.24, 2.084),
        (0.3, 0.012, 0.041),
        (0.3, 0.04, 0.163),
        (0.3, 0.11, 0.503),
        (0.3, 0.24, 1.109),
    ];
    for (nu, b_over_r, stated_pct) in stated {
        let e_star = e / (1.0 - nu * nu);
        let b = b_over_r * c;
        let f = PI * t * e_star * b * b / (4.0 * c);
        assert!((tablet.contact_half_width_mm(e_star, f) / b - 1.0).abs() < 1e-12);
        let numeric = numeric_approach(f / t, c, e, nu, b);
        let formula = tablet.approach_mm(e, nu, f);
        let gap_pct = 100.0 * (1.0 - formula / numeric);
        // A thin tablet is nearer plane stress, ε_yy = (σ_yy − ν σ_xx)/E: the same stresses (the
        // disk's field has no elastic constant) through plane strain's strain with
        // ν' = ν/(1+ν), E' = E(1+2ν)/(1+ν)². Plane strain gives the smaller approach.
        let (nu_ps, e_ps) = (nu / (1.0 + nu), e * (1.0 + 2.0 * nu) / (1.0 + nu).powi(2));
        let plane_stress = numeric_approach(f / t, c, e_ps, nu_ps, b);
        let plane_stress_pct = 100.0 * (plane_stress / numeric - 1.0);
        eprintln!(
            "  plane stress {plane_stress:.6e} mm, {plane_stress_pct:.2} % above plane strain"
        );
        // The module doc's figures: 1.5 % at ν = 0.12, 9.9–10.4 % at ν = 0.3.
        let (lo, hi) = if nu < 0.2 { (1.4, 1.6) } else { (9.8, 10.5) };
        assert!(
            (lo..hi).contains(&plane_stress_pct),
            "ν {nu} b/R {b_over_r}: {plane_stress_pct} %"
        );
        eprintln!("ν {nu} b/R {b_over_r}: F {f:.2} N, formula {formula:.6e} mm, numeric {numeric:.6e} mm, gap {gap_pct:.3} %");
        assert!(
            (gap_pct - stated_pct).abs() < 0.05,
            "ν {nu} b/R {b_over_r}: {gap_pct} %"
        );
    }
}

/// `ts` is the batch's Weibull scale (the `ts` help text): 1 − 1/e ≈ 63 % of a batch breaks
/// below it, and the batch's mean strength and force are ts·Γ(1 + 1/m) and F_b(ts)·Γ(1 + 1/m),
/// Γ(1.1) = 0.951 350 769 866 873 2 (tabulated), as the help states for m = 10.
#[test]
fn a_large_batch_has_the_mean_and_quantile_the_ts_help_states() {
    let tablet = Tablet {
        diameter_mm: 10.0,
        thickness_mm: 3.5,
        band_mm: None,
        length_mm: None,
    };
    let (ts, m, n) = (1.5, 10.0, 20_000);
    let gamma_1_1 = 0.951_350_769_866_873_2;
    assert!((libm::tgamma(1.0 + 1.0 / m) / gamma_1_1 - 1.0).abs() < 1e-12);
    assert!(format!("{gamma_1_1:.3}") == "0.951");
    let help = tablet_crushing_lab::params::spec("ts").unwrap().help;
    assert!(
        help.contains("0.951·ts at m = 10") && help.contains("63 %"),
        "{help}"
    );
    let batch = Batch::test(&tablet, ts, m, 7, n).unwrap();
    let mean_exact = ts * gamma_1_1;
    eprintln!(
        "mean strength {:.5} MPa vs ts·Γ(1.1) {mean_exact:.5}; mean force {:.3} N vs {:.3}",
        batch.tensile_mean_mpa,
        batch.mean_n,
        tablet.breaking_force_n(mean_exact).unwrap()
    );
    assert!((batch.tensile_mean_mpa / mean_exact - 1.0).abs() < 0.01);
    let force_exact = tablet.breaking_force_n(mean_exact).unwrap();
    assert!((batch.mean_n / force_exact - 1.0).abs() < 0.01);
    // Not ts itself: the mean is 4.9 % below it, far outside this batch's 0.1 % scatter.
    assert!(batch.tensile_mean_mpa < 0.97 * ts);
    let below = batch.tensile_mpa.iter().filter(|&&s| s < ts).count() as f64 / n as f64;
    assert!((below - (1.0 - (-1.0f64).exp())).abs() < 0.01, "{below}");
}
