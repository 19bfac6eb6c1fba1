//! Property tests over random valid materials and forces (proptest).
//!
//! Materials are drawn log-uniformly over wide but physical ranges: r_s ∈ [1e-3, 1e2] mm,
//! E ∈ [1, 1e6] MPa, γ ∈ [0, 0.499], s_y/E* ∈ [1e-4, 0.5]; forces as F/F_y ∈ [1e-6, 1e6].

mod common;
use common::unloading_curve;

use proptest::prelude::*;
use tablet_crushing_lab::contact::{
    CylinderLaw, CylinderMaterial, Regime, SphereLaw, SphereMaterial, YieldConvention,
};

fn log_uniform(lo: f64, hi: f64) -> impl Strategy<Value = f64> {
    (lo.ln()..hi.ln()).prop_map(f64::exp)
}

fn sphere_material() -> impl Strategy<Value = SphereMaterial> {
    (
        log_uniform(1e-3, 1e2),
        log_uniform(1.0, 1e6),
        0.0..0.499f64,
        log_uniform(1e-4, 0.5),
    )
        .prop_map(|(r, e, g, ratio)| SphereMaterial {
            radius_mm: r,
            youngs_modulus_mpa: e,
            poisson_ratio: g,
            micro_yield_strength_mpa: ratio * e / (1.0 - g * g),
        })
}

fn convention() -> impl Strategy<Value = YieldConvention> {
    prop_oneof![
        Just(YieldConvention::Paper),
        Just(YieldConvention::Continuous)
    ]
}

fn rel(a: f64, b: f64) -> f64 {
    ((a - b) / b).abs()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(512))]

    #[test]
    fn loading_is_monotone(m in sphere_material(), c in convention(),
                           a in log_uniform(1e-6, 1e6), b in log_uniform(1e-6, 1e6)) {
        let law = SphereLaw::new(m, c).unwrap();
        let (lo, hi) = if a <= b { (a, b) } else { (b, a) };
        let fy = law.yield_force_n();
        prop_assert!(law.displacement_mm(lo * fy).unwrap() <= law.displacement_mm(hi * fy).unwrap());
        let wy = law.yield_displacement_mm();
        prop_assert!(law.force_n(lo * wy).unwrap() <= law.force_n(hi * wy).unwrap());
    }

    #[test]
    fn round_trip_to_1e12(m in sphere_material(), c in convention(), ratio in log_uniform(1e-6, 1e6)) {
        // F → ω → F to 1e-12 relative, outside the paper plateau.
        let law = SphereLaw::new(m, c).unwrap();
        let f = ratio * law.yield_force_n();
        prop_assume!(f <= law.yield_force_n() || f > law.plastic_onset_force_n());
        let back = law.force_n(law.displacement_mm(f).unwrap()).unwrap();
        prop_assert!(rel(back, f) < 1e-12, "{} vs {}", back, f);
    }

    #[test]
    fn states_and_curves_have_no_nan(m in sphere_material(), c in convention(),
                                     ratio in log_uniform(1e-6, 1e6)) {
        let law = SphereLaw::new(m, c).unwrap();
        let f = ratio * law.yield_force_n();
        let s = law.state(f).unwrap();
        for x in [s.displacement_mm, s.contact_radius_mm, s.mechanical_contact_radius_mm,
                  s.geometric_contact_radius_mm] {
            prop_assert!(x.is_finite() && x >= 0.0);
        }
        prop_assert_eq!(s.regime == Regime::Elastic, f <= law.yield_force_n());
        let curve = law.loading_curve(f, 40);
        prop_assert!(!curve.is_empty());
        for x in curve.force_n.iter().chain(&curve.displacement_mm).chain(&curve.contact_radius_mm) {
            prop_assert!(x.is_finite());
        }
        let u = law.unloading_from(f).unwrap();
        for x in [u.residual_displacement_mm, u.unloading_curvature_radius_mm,
                  u.plastic_contact_radius_mm, u.energy_absorbed_nmm] {
            prop_assert!(x.is_finite() && x >= 0.0);
        }
        let uc = unloading_curve(&u, 20);
        for x in uc.force_n.iter().chain(&uc.displacement_mm).chain(&uc.contact_radius_mm) {
            prop_assert!(x.is_finite());
        }
    }

    #[test]
    fn continuous_at_yield(m in sphere_material(), eps in log_uniform(1e-12, 1e-6)) {
        // A relative step eps around yield moves ω and F by O(eps): no jump. Local exponents are
        // 2/3 and 6/7 for ω(F), 3/2 and 7/6 for F(ω) (science.md §3.3), so the tolerance is 3·eps
        // plus rounding.
        let law = SphereLaw::new(m, YieldConvention::Continuous).unwrap();
        let (fy, wy) = (law.yield_force_n(), law.yield_displacement_mm());
        let up = law.displacement_mm(fy * (1.0 + eps)).unwrap();
        let down = law.displacement_mm(fy * (1.0 - eps)).unwrap();
        prop_assert!((up - down) / wy < 3.0 * eps + 1e-14);
        let fu = law.force_n(wy * (1.0 + eps)).unwrap();
        let fd = law.force_n(wy * (1.0 - eps)).unwrap();
        prop_assert!((fu - fd) / fy < 3.0 * eps + 1e-14);
        prop_assert!((fu - fd) / fy > 2.0 * eps);
    }

    #[test]
    fn unloading_below_loading_and_reload_hits_max(m in sphere_material(), c in convention(),
                                                   ratio in log_uniform(1e-3, 1e4),
                                                   t in 0.0..1.0f64) {
        let law = SphereLaw::new(m, c).unwrap();
        let f_max = ratio * law.yield_force_n();
        let u = law.unloading_from(f_max).unwrap();
        let w = u.residual_displacement_mm + t * (u.max_displacement_mm - u.residual_displacement_mm);
        prop_assert!(u.force_n(w) <= law.force_n(w).unwrap() * (1.0 + 1e-12) + 1e-300);
        prop_assert!(rel(u.displacement_mm(f_max), u.max_displacement_mm) < 1e-12);
        prop_assert!(u.residual_displacement_mm <= u.max_displacement_mm);
    }

    #[test]
    fn cylinder_linear(r in log_uniform(0.1, 50.0), h in log_uniform(0.1, 50.0),
                       e in log_uniform(1.0, 1e6), g in 0.0..0.499f64, f in log_uniform(1e-6, 1e6)) {
        let law = CylinderLaw::new(CylinderMaterial {
            radius_mm: r, height_mm: h, youngs_modulus_mpa: e, poisson_ratio: g,
        }).unwrap();
        let s = law.stroke_mm(f).unwrap();
        prop_assert!(s.is_finite());
        prop_assert!((law.stroke_mm(3.0 * f).unwrap() - 3.0 * s).abs() <= 1e-14 * s.abs());
        // Sign follows the aspect ratio (science.md §4).
        let limit = law.sign_change_aspect_ratio();
        if h / r < limit * (1.0 - 1e-9) { prop_assert!(s > 0.0); }
        if h / r > limit * (1.0 + 1e-9) { prop_assert!(s < 0.0); }
        if s != 0.0 { prop_assert!(rel(law.force_n(s).unwrap(), f) < 1e-12); }
    }
}
