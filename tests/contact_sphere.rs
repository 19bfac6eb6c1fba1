//! Sphere law (Eqs. 2–6): exact checkpoints, independent references, science.md §7 values.
//!
//! Independent routes used here (none calls the library's Cardano code):
//! - bisection on the explicit law F(ω) = (π/2)s_y r_s[ω − (1/3)ω'^{1/3}ω^{2/3}] (science.md §3.2);
//! - Eq. (3) with J from Eq. (4) exactly as printed in the paper;
//! - Hertz's closed-form inverse ω = (3F/(E*√(2r_s)))^{2/3} written directly from Eq. (2).

mod common;
use common::hertz_curve;

use std::f64::consts::{PI, SQRT_2};
use tablet_crushing_lab::contact::{
    preset, Regime, SphereLaw, SphereMaterial, ValidityWarning, YieldConvention,
};

fn rel(a: f64, b: f64) -> f64 {
    ((a - b) / b).abs()
}

/// |actual − printed| within half a unit of the printed 6th significant figure.
fn assert_sig6(actual: f64, printed: f64, what: &str) {
    let e = printed.abs().log10().floor() as i32;
    let tol = 0.5 * 10f64.powi(e - 5) * (1.0 + 1e-9);
    assert!(
        (actual - printed).abs() <= tol,
        "{what}: {actual} vs printed {printed} (tol {tol:e})"
    );
}

fn kostrolith() -> SphereMaterial {
    preset("kostrolith-sphere")
        .unwrap()
        .sphere_material()
        .unwrap()
}
fn lactose() -> SphereMaterial {
    preset("lactose-sphere").unwrap().sphere_material().unwrap()
}

/// A few materials spanning the presets and beyond, for the exact and reference tests.
fn materials() -> Vec<SphereMaterial> {
    vec![
        kostrolith(),
        lactose(),
        SphereMaterial {
            radius_mm: 5.0,
            youngs_modulus_mpa: 2.0e5,
            poisson_ratio: 0.0,
            micro_yield_strength_mpa: 3.0,
        },
        SphereMaterial {
            radius_mm: 0.01,
            youngs_modulus_mpa: 10.0,
            poisson_ratio: 0.49,
            micro_yield_strength_mpa: 4.0,
        },
    ]
}

/// Independent ω' from Eq. (5) (science.md §3.3), computed here rather than read from the law.
fn omega_y(m: &SphereMaterial, c: YieldConvention) -> f64 {
    let e_star = m.youngs_modulus_mpa / (1.0 - m.poisson_ratio.powi(2));
    let q = PI * m.micro_yield_strength_mpa / (2.0 * e_star);
    match c {
        YieldConvention::Paper => m.radius_mm * q * q,
        YieldConvention::Continuous => 2.0 * m.radius_mm * q * q,
    }
}

/// Explicit law (science.md §3.2).
fn f_ep(m: &SphereMaterial, w_y: f64, w: f64) -> f64 {
    PI / 2.0 * m.micro_yield_strength_mpa * m.radius_mm * (w - w_y.cbrt() * w.powf(2.0 / 3.0) / 3.0)
}

/// Bisection of F_ep(ω) = F on [ω', ω_hi]; F_ep(ω) ≥ (π/3)s_y r_s ω for ω ≥ ω' bounds the root.
fn bisect_ep(m: &SphereMaterial, w_y: f64, f: f64) -> f64 {
    let mut lo = w_y;
    let mut hi = (3.0 * f / (PI * m.micro_yield_strength_mpa * m.radius_mm)).max(w_y) * 1.01;
    for _ in 0..2000 {
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi {
            break;
        }
        if f_ep(m, w_y, mid) < f {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}

/// Eq. (3) with J of Eq. (4), exactly as printed (39,366 = 39366, science.md §2).
fn eq3_printed(m: &SphereMaterial, w_y: f64, f: f64) -> f64 {
    let (r, sy) = (m.radius_mm, m.micro_yield_strength_mpa);
    let k = w_y * PI * sy * r;
    let j = k
        * (1458.0 * f * (f * (2.0 * k + 729.0 * f)).sqrt()
            + 39366.0 * f * f
            + k * k
            + 486.0 * k * f);
    let j3 = j.cbrt();
    1.0 / (81.0 * r * sy) * (j3 / PI + w_y * sy * r * (k + 324.0 * f) / j3 + (k + 162.0 * f) / PI)
}

/// Hertz inverse written directly from Eq. (2).
fn hertz_omega(m: &SphereMaterial, f: f64) -> f64 {
    let e_star = m.youngs_modulus_mpa / (1.0 - m.poisson_ratio.powi(2));
    (3.0 * f / (e_star * (2.0 * m.radius_mm).sqrt())).powf(2.0 / 3.0)
}

fn log_grid(lo: f64, hi: f64, n: usize) -> impl Iterator<Item = f64> {
    (0..=n).map(move |i| lo * (hi / lo).powf(i as f64 / n as f64))
}

#[test]
fn exact_rational_checkpoints_continuous() {
    // science.md §3.5: x³ − x²/3 = φ has rational roots at these loads. Tolerance 1e-14 relative.
    for m in materials() {
        let law = SphereLaw::new(m, YieldConvention::Continuous).unwrap();
        let (fy, wy) = (law.yield_force_n(), law.yield_displacement_mm());
        for (f_ratio, w_ratio) in [
            (1.0, 1.0),
            (8.0 / 3.0, 64.0 / 27.0),
            (63.0 / 16.0, 27.0 / 8.0),
            (10.0, 8.0),
        ] {
            let w = law.displacement_mm(f_ratio * fy).unwrap();
            assert!(
                rel(w / wy, w_ratio) < 1e-14,
                "{m:?} F/Fy={f_ratio}: {}",
                w / wy
            );
        }
    }
}

#[test]
fn exact_checkpoints_paper_relative_to_onset() {
    // In the paper convention the same roots sit at F/F_ep(ω') (science.md §3.5, last line).
    let law = SphereLaw::new(kostrolith(), YieldConvention::Paper).unwrap();
    let (fo, wy) = (law.plastic_onset_force_n(), law.yield_displacement_mm());
    for (f_ratio, w_ratio) in [
        (8.0 / 3.0, 64.0 / 27.0),
        (63.0 / 16.0, 27.0 / 8.0),
        (10.0, 8.0),
    ] {
        let w = law.displacement_mm(f_ratio * fo).unwrap();
        assert!(rel(w / wy, w_ratio) < 1e-14);
    }
}

#[test]
fn matches_bisection_on_explicit_law_and_hertz_closed_form() {
    // Tolerance 1e-12 relative, F/F_y from 1e-6 to 1e6, both conventions, outside the plateau.
    for m in materials() {
        for c in YieldConvention::ALL {
            let law = SphereLaw::new(m, c).unwrap();
            let w_y = omega_y(&m, c);
            assert!(rel(law.yield_displacement_mm(), w_y) < 1e-14);
            for ratio in log_grid(1e-6, 1e6, 240) {
                let f = ratio * law.yield_force_n();
                if f > law.yield_force_n() && f <= law.plastic_onset_force_n() {
                    continue;
                }
                let w = law.displacement_mm(f).unwrap();
                let reference = if f <= law.yield_force_n() {
                    hertz_omega(&m, f)
                } else {
                    bisect_ep(&m, w_y, f)
                };
                assert!(
                    rel(w, reference) < 1e-12,
                    "{c:?} {m:?} F/Fy={ratio}: {w} vs {reference}"
                );
            }
        }
    }
}

#[test]
fn stable_form_matches_eq3_as_printed() {
    // Eq. (3)–(4) literally; float64 accuracy of both is ~1e-16 (science.md §3.6). Tolerance 1e-12.
    for m in materials() {
        for c in YieldConvention::ALL {
            let law = SphereLaw::new(m, c).unwrap();
            let w_y = omega_y(&m, c);
            for ratio in log_grid(1.0 + 1e-9, 1e6, 120) {
                let f = ratio * law.plastic_onset_force_n();
                let w = law.displacement_mm(f).unwrap();
                let printed = eq3_printed(&m, w_y, f);
                assert!(
                    rel(w, printed) < 1e-12,
                    "{c:?} F/Fo={ratio}: {w} vs {printed}"
                );
            }
        }
    }
}

#[test]
fn eq3_as_printed_at_hertz_yield_force_jumps_back_in_paper_convention() {
    // science.md §3.3: with Eq. 5 as printed, Eq. 3 at F = F_e(ω') returns 0.745451·ω'.
    // This documents why the paper convention needs the plateau. Tolerance: 6 significant figures.
    let m = kostrolith();
    let law = SphereLaw::new(m, YieldConvention::Paper).unwrap();
    let w = eq3_printed(&m, law.yield_displacement_mm(), law.yield_force_n());
    assert_sig6(w / law.yield_displacement_mm(), 0.745451, "Eq3(F_e(w'))/w'");
}

#[test]
fn round_trip_force_displacement_force() {
    // F → ω → F to 1e-12 relative over F/F_y ∈ [1e-6, 1e6], outside the paper plateau.
    for m in materials() {
        for c in YieldConvention::ALL {
            let law = SphereLaw::new(m, c).unwrap();
            for ratio in log_grid(1e-6, 1e6, 300) {
                let f = ratio * law.yield_force_n();
                if f > law.yield_force_n() && f <= law.plastic_onset_force_n() {
                    continue;
                }
                let back = law.force_n(law.displacement_mm(f).unwrap()).unwrap();
                assert!(rel(back, f) < 1e-12, "{c:?} F/Fy={ratio}: {back} vs {f}");
            }
            // ω → F → ω too.
            for ratio in log_grid(1e-6, 1e6, 300) {
                let w = ratio * law.yield_displacement_mm();
                if c == YieldConvention::Paper && w == law.yield_displacement_mm() {
                    continue;
                }
                let back = law.displacement_mm(law.force_n(w).unwrap()).unwrap();
                assert!(rel(back, w) < 1e-12, "{c:?} w/wy={ratio}");
            }
        }
    }
}

#[test]
fn continuous_convention_is_continuous_at_yield() {
    // Both sides of yield agree to 1e-11 relative for a 1e-12 step; F_ep(ω') = F_e(ω') exactly.
    for m in materials() {
        let law = SphereLaw::new(m, YieldConvention::Continuous).unwrap();
        let (fy, wy) = (law.yield_force_n(), law.yield_displacement_mm());
        assert_eq!(law.plastic_onset_force_n(), fy);
        assert_eq!(law.displacement_mm(fy).unwrap(), wy);
        assert!(rel(law.displacement_mm(fy * (1.0 + 1e-12)).unwrap(), wy) < 1e-11);
        assert!(rel(law.displacement_mm(fy * (1.0 - 1e-12)).unwrap(), wy) < 1e-11);
        assert!(rel(law.force_n(wy * (1.0 + 1e-12)).unwrap(), fy) < 1e-11);
        // Independent: Hertz (Eq. 2) and the explicit Eq. 3 law agree at ω' (science.md §3.3).
        let e_star = m.youngs_modulus_mpa / (1.0 - m.poisson_ratio.powi(2));
        let w = omega_y(&m, YieldConvention::Continuous);
        let fe = e_star / 3.0 * (2.0 * m.radius_mm * w.powi(3)).sqrt();
        assert!(rel(f_ep(&m, w, w), fe) < 1e-13);
        assert!(rel(fy, fe) < 1e-13);
    }
}

#[test]
fn paper_convention_has_sqrt2_jump_and_plateau() {
    for m in materials() {
        let law = SphereLaw::new(m, YieldConvention::Paper).unwrap();
        let (fy, fo, wy) = (
            law.yield_force_n(),
            law.plastic_onset_force_n(),
            law.yield_displacement_mm(),
        );
        // F_ep(ω')/F_e(ω') = √2 to 1e-12 (science.md §3.3).
        assert!(rel(fo / fy, SQRT_2) < 1e-12);
        // Plateau: ω stays at ω' between F_y and F_ep(ω').
        for t in [1e-12, 0.25, 0.5, 0.999_999, 1.0] {
            assert_eq!(law.displacement_mm(fy + t * (fo - fy)).unwrap(), wy);
        }
        // Just past ω' the force is already √2·F_y (within 1e-10 for a 1e-12 step).
        assert!(rel(law.force_n(wy * (1.0 + 1e-12)).unwrap(), fo) < 1e-10);
        assert_eq!(law.force_n(wy).unwrap(), fy);
    }
}

#[test]
fn loading_is_monotone() {
    // Dense sweep across the yield region and far beyond: ω(F) non-decreasing, F(ω) non-decreasing.
    for m in materials() {
        for c in YieldConvention::ALL {
            let law = SphereLaw::new(m, c).unwrap();
            let mut prev = 0.0;
            for ratio in log_grid(1e-6, 1e6, 5000) {
                let w = law.displacement_mm(ratio * law.yield_force_n()).unwrap();
                assert!(w >= prev, "{c:?} at F/Fy={ratio}");
                prev = w;
            }
            let mut prev = 0.0;
            for ratio in log_grid(1e-6, 1e6, 5000) {
                let f = law.force_n(ratio * law.yield_displacement_mm()).unwrap();
                assert!(f >= prev, "{c:?} at w/wy={ratio}");
                prev = f;
            }
        }
    }
}

#[test]
fn science_md_section7_yield_data() {
    // science.md §7, 6 significant figures.
    let rows = [
        (
            lactose(),
            2285.71,
            0.0179557,
            0.819823,
            1.15940,
            0.0359114,
            2.31881,
        ),
        (
            kostrolith(),
            889.757,
            0.0110001,
            0.404865,
            0.572565,
            0.0220002,
            1.14513,
        ),
    ];
    for (m, e_star, w_p, fe_p, fep_p, w_c, fy_c) in rows {
        let p = SphereLaw::new(m, YieldConvention::Paper).unwrap();
        let c = SphereLaw::new(m, YieldConvention::Continuous).unwrap();
        assert_sig6(p.effective_modulus_mpa(), e_star, "E*");
        assert_sig6(p.yield_displacement_mm(), w_p, "w'_P");
        assert_sig6(p.yield_force_n(), fe_p, "F_e(w'_P)");
        assert_sig6(p.plastic_onset_force_n(), fep_p, "F_ep(w'_P)");
        assert_sig6(c.yield_displacement_mm(), w_c, "w'_C");
        assert_sig6(c.yield_force_n(), fy_c, "F_y,C");
    }
}

#[test]
fn science_md_section7_spot_checks() {
    // Hertz spot checks F_e(ω = 0.01 mm) and ω_e(F = 0.1 N), 6 significant figures. Both are
    // below yield in both conventions.
    for (m, fe, we) in [
        (lactose(), 0.340734, 0.00441628),
        (kostrolith(), 0.350925, 0.00433036),
    ] {
        for conv in YieldConvention::ALL {
            let law = SphereLaw::new(m, conv).unwrap();
            assert_sig6(law.force_n(0.01).unwrap(), fe, "F_e(0.01)");
            assert_sig6(law.displacement_mm(0.1).unwrap(), we, "w_e(0.1)");
        }
    }
}

#[test]
fn science_md_section7_mode_c_table_kostrolith() {
    // science.md §7.1, 6 significant figures: F, ω, ω/d, r_c (Eq. 6), a_mech, a_geo.
    let law = SphereLaw::new(kostrolith(), YieldConvention::Continuous).unwrap();
    let rows = [
        (
            0.5,
            0.572565,
            Regime::Elastic,
            0.0138593,
            0.00989949,
            0.0984962,
            0.0696473,
            0.0982521,
        ),
        (
            1.0,
            1.14513,
            Regime::Elastic,
            0.0220002,
            0.0157145,
            0.124097,
            0.0877501,
            0.123609,
        ),
        (
            5.0,
            5.72565,
            Regime::ElasticPlastic,
            0.0924278,
            0.0660199,
            0.254361,
            0.179860,
            0.250127,
        ),
    ];
    for (ratio, f, regime, w, w_d, rc, a_mech, a_geo) in rows {
        let force = ratio * law.yield_force_n();
        assert_sig6(force, f, "F");
        let s = law.state(force).unwrap();
        assert_eq!(s.regime, regime);
        assert_sig6(s.displacement_mm, w, "w");
        assert_sig6(s.displacement_mm / 1.4, w_d, "w/d");
        assert_sig6(s.contact_radius_mm, rc, "r_c");
        assert_sig6(s.mechanical_contact_radius_mm, a_mech, "a_mech");
        assert_sig6(s.geometric_contact_radius_mm, a_geo, "a_geo");
        assert!(s.warnings.is_empty(), "{:?}", s.warnings);
    }
}

#[test]
fn science_md_section3_5_near_linearity_table() {
    // science.md §3.5: ω/ω' at F/F_ep(ω'), 6 significant figures, same in both conventions.
    let rows = [
        (1.5, 1.42139),
        (2.0, 1.83249),
        (3.0, 2.63609),
        (4.0, 3.42389),
        (5.0, 4.20122),
        (7.0, 5.73461),
        (20.0, 15.3963),
        (50.0, 37.0370),
        (100.0, 72.4602),
    ];
    for conv in YieldConvention::ALL {
        let law = SphereLaw::new(kostrolith(), conv).unwrap();
        for (ratio, w_ratio) in rows {
            let w = law
                .displacement_mm(ratio * law.plastic_onset_force_n())
                .unwrap();
            assert_sig6(w / law.yield_displacement_mm(), w_ratio, "w/w'");
        }
    }
}

#[test]
fn contact_radii_definitions() {
    // science.md §3.4: Eq. 6 = √2 · a_mech exactly; a_geo from the truncation formula. 1e-15.
    let law = SphereLaw::new(kostrolith(), YieldConvention::Continuous).unwrap();
    for f in [0.0, 0.3, 1.0, 7.0, 40.0] {
        let s = law.state(f).unwrap();
        let r = 0.7;
        let w = s.displacement_mm;
        assert!((s.contact_radius_mm - (r * w).sqrt()).abs() <= 1e-15);
        assert!((s.contact_radius_mm - SQRT_2 * s.mechanical_contact_radius_mm).abs() <= 1e-15);
        assert!((s.geometric_contact_radius_mm - (r * w - w * w / 4.0).sqrt()).abs() <= 1e-15);
    }
}

#[test]
fn regimes_and_warnings() {
    let k = SphereLaw::new(kostrolith(), YieldConvention::Paper).unwrap();
    let below = k.state(0.5 * k.yield_force_n()).unwrap();
    assert_eq!(below.regime, Regime::Elastic);
    assert!(below.warnings.is_empty());
    let at = k.state(k.yield_force_n()).unwrap();
    assert_eq!(at.regime, Regime::Elastic);
    assert_eq!(at.warnings, vec![ValidityWarning::PaperYieldJump]);
    let plateau = k.state(1.2 * k.yield_force_n()).unwrap();
    assert_eq!(plateau.regime, Regime::ElasticPlastic);
    assert!(plateau.warnings.contains(&ValidityWarning::PaperYieldJump));

    // No jump warning in the continuous convention.
    let c = SphereLaw::new(kostrolith(), YieldConvention::Continuous).unwrap();
    assert!(c
        .state(3.0 * c.yield_force_n())
        .unwrap()
        .warnings
        .is_empty());

    // Lactose: yield at ω'/d = 0.18 (science.md §8), so large strain is flagged at yield.
    let l = SphereLaw::new(lactose(), YieldConvention::Continuous).unwrap();
    let s = l.state(l.yield_force_n()).unwrap();
    match s.warnings.as_slice() {
        [ValidityWarning::SphereLargeStrain { ratio }] => assert!(rel(*ratio, 0.179557) < 1e-5),
        other => panic!("{other:?}"),
    }
    // Far beyond: the displacement exceeds the diameter.
    let s = l.state(1e4 * l.yield_force_n()).unwrap();
    assert!(s
        .warnings
        .iter()
        .any(|w| w.id() == "sphere-beyond-diameter"));
    assert!(s.geometric_contact_radius_mm.is_finite());
}

#[test]
fn loading_curve_resolves_yield() {
    for conv in YieldConvention::ALL {
        let law = SphereLaw::new(kostrolith(), conv).unwrap();
        let f_max = 10.0 * law.yield_force_n();
        let s = law.loading_curve(f_max, 200);
        assert_eq!(s.force_n.len(), s.displacement_mm.len());
        assert_eq!(s.force_n.len(), s.contact_radius_mm.len());
        assert!(s.len() >= 200 && s.len() <= 240, "{}", s.len());
        assert_eq!(s.force_n[0], 0.0);
        assert_eq!(*s.force_n.last().unwrap(), f_max);
        for i in 1..s.len() {
            assert!(s.force_n[i] > s.force_n[i - 1]);
            assert!(s.displacement_mm[i] >= s.displacement_mm[i - 1]);
        }
        // Yield point exactly, and in the paper convention both ends of the jump at ω'.
        let wy = law.yield_displacement_mm();
        let at_wy: Vec<f64> = (0..s.len())
            .filter(|&i| s.displacement_mm[i] == wy)
            .map(|i| s.force_n[i])
            .collect();
        assert!(at_wy.contains(&law.yield_force_n()));
        assert!(at_wy.contains(&law.plastic_onset_force_n()));
        // Dense near yield: points within 1 % of ω' on both sides.
        let near = |lo: f64, hi: f64| {
            s.displacement_mm
                .iter()
                .filter(|w| **w > lo && **w < hi)
                .count()
        };
        assert!(near(0.99 * wy, wy) >= 3);
        assert!(near(wy, 1.01 * wy) >= 3);
        // Points lie on the law; radii are Eq. 6.
        for i in 0..s.len() {
            let w = s.displacement_mm[i];
            assert!((s.contact_radius_mm[i] - (0.7 * w).sqrt()).abs() < 1e-15);
            if w != wy {
                assert!(rel(law.force_n(w).unwrap(), s.force_n[i]) < 1e-12 || s.force_n[i] == 0.0);
            }
        }
    }
}

#[test]
fn hertz_curve_continues_past_yield() {
    let law = SphereLaw::new(kostrolith(), YieldConvention::Paper).unwrap();
    let s = hertz_curve(&law, 3.0 * law.yield_force_n(), 50);
    assert!(s.len() >= 50);
    let m = kostrolith();
    for i in 0..s.len() {
        assert!(
            rel(s.displacement_mm[i], hertz_omega(&m, s.force_n[i])) < 1e-12 || s.force_n[i] == 0.0
        );
    }
    assert!(s.force_n.contains(&law.yield_force_n()));
    // Just past ω' the paper law is √2 above Hertz: the gap the page shows with this curve.
    let w = law.yield_displacement_mm() * 1.0001;
    let i = s.displacement_mm.iter().position(|x| *x > w).unwrap();
    assert!(law.force_n(w).unwrap() > 1.4 * s.force_n[i - 1]);
}

#[test]
fn tiny_sample_counts_still_give_endpoints() {
    let law = SphereLaw::new(kostrolith(), YieldConvention::Continuous).unwrap();
    for n in [0, 1, 2, 3] {
        let s = law.loading_curve(2.0, n);
        assert_eq!(s.force_n[0], 0.0);
        assert_eq!(*s.force_n.last().unwrap(), 2.0);
        let h = hertz_curve(&law, 2.0, n);
        assert!(h.len() >= 2);
    }
    assert_eq!(law.loading_curve(0.0, 10).len(), 1);
}
