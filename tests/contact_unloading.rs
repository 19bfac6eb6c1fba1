//! Unloading and reloading of the sphere (science.md §3.7), checked against the closed-form
//! construction and a numerical quadrature of the loop area.

mod common;
use common::unloading_curve;

use tablet_crushing_lab::contact::{preset, SphereLaw, SphereMaterial, YieldConvention};

fn rel(a: f64, b: f64) -> f64 {
    ((a - b) / b).abs()
}

fn kostrolith() -> SphereMaterial {
    preset("kostrolith-sphere")
        .unwrap()
        .sphere_material()
        .unwrap()
}

/// Composite Gauss–Legendre (5 points) of f on [a, b] with n panels; f smooth on each call.
fn integrate(f: impl Fn(f64) -> f64, a: f64, b: f64, n: usize) -> f64 {
    let x = [
        0.0,
        -0.538_469_310_105_683,
        0.538_469_310_105_683,
        -0.906_179_845_938_664,
        0.906_179_845_938_664,
    ];
    let w = [
        0.568_888_888_888_889,
        0.478_628_670_499_366,
        0.478_628_670_499_366,
        0.236_926_885_056_189,
        0.236_926_885_056_189,
    ];
    let h = (b - a) / n as f64;
    let mut sum = 0.0;
    for i in 0..n {
        let m = a + (i as f64 + 0.5) * h;
        for k in 0..5 {
            sum += w[k] * f(m + 0.5 * h * x[k]);
        }
    }
    sum * 0.5 * h
}

#[test]
fn elastic_unloading_retraces_hertz() {
    for conv in YieldConvention::ALL {
        let law = SphereLaw::new(kostrolith(), conv).unwrap();
        let f_max = 0.7 * law.yield_force_n();
        let u = law.unloading_from(f_max).unwrap();
        assert_eq!(u.residual_displacement_mm, 0.0);
        assert_eq!(u.energy_absorbed_nmm, 0.0);
        assert_eq!(u.unloading_curvature_radius_mm, 0.7);
        assert_eq!(u.plastic_contact_radius_mm, 0.0);
        for t in [0.0, 0.1, 0.5, 0.9, 1.0] {
            let w = t * u.max_displacement_mm;
            // Same curve as loading, 1e-12 relative.
            let a = u.force_n(w);
            let b = law.force_n(w).unwrap();
            assert!((a - b).abs() <= 1e-12 * f_max);
        }
    }
}

#[test]
fn plastic_unloading_closed_form_and_reloading() {
    // Continuous convention, F_max = 5 F_y: the §3.7 formulas recomputed here. Tolerance 1e-13.
    let m = kostrolith();
    let law = SphereLaw::new(m, YieldConvention::Continuous).unwrap();
    let f_max = 5.0 * law.yield_force_n();
    let u = law.unloading_from(f_max).unwrap();
    let w_max = law.displacement_mm(f_max).unwrap();
    let e_star = m.youngs_modulus_mpa / (1.0 - m.poisson_ratio.powi(2));
    let a_p = (m.radius_mm * w_max / 2.0).sqrt();
    let r_p = 4.0 * e_star * a_p.powi(3) / (3.0 * f_max);
    let w_p = w_max - 2.0 * a_p * a_p / r_p;
    assert_eq!(u.max_displacement_mm, w_max);
    assert!(rel(u.plastic_contact_radius_mm, a_p) < 1e-13);
    assert!(rel(u.unloading_curvature_radius_mm, r_p) < 1e-13);
    assert!(rel(u.residual_displacement_mm, w_p) < 1e-12);
    assert!(
        r_p > m.radius_mm,
        "plastic flattening increases the cap radius"
    );
    assert!(w_p > 0.0 && w_p < w_max);
    // F_unl(ω) = (E*/3)√(2R_p)(ω − ω_p)^{3/2} at interior points.
    for t in [0.1, 0.5, 0.9] {
        let w = w_p + t * (w_max - w_p);
        let f = e_star / 3.0 * (2.0 * r_p).sqrt() * (w - w_p).powf(1.5);
        assert!(rel(u.force_n(w), f) < 1e-12);
        assert!(rel(u.displacement_mm(f), w) < 1e-12);
    }
    // Reloading to F_max reaches ω_max, and the loading law continues from there.
    assert!(rel(u.displacement_mm(f_max), w_max) < 1e-15);
    // ...also through the formula path, not only the clamp at F_max (1e-11 for a 1e-12 step).
    assert!(rel(u.displacement_mm(f_max * (1.0 - 1e-12)), w_max) < 1e-11);
    assert_eq!(u.force_n(w_max), f_max);
    assert_eq!(u.force_n(u.residual_displacement_mm), 0.0);
    assert_eq!(u.displacement_mm(0.0), u.residual_displacement_mm);
}

#[test]
fn unloading_lies_below_loading_and_energy_matches_quadrature() {
    // Loop area by 5-point Gauss on 400 panels per smooth piece, to 1e-9 of the loading work.
    for conv in YieldConvention::ALL {
        let law = SphereLaw::new(kostrolith(), conv).unwrap();
        for ratio in [1.05, 1.3, 2.0, 3.0, 5.0, 20.0, 100.0] {
            let f_max = ratio * law.yield_force_n();
            let u = law.unloading_from(f_max).unwrap();
            let (w_p, w_max, w_y) = (
                u.residual_displacement_mm,
                u.max_displacement_mm,
                law.yield_displacement_mm(),
            );
            for i in 0..=400 {
                let w = w_p + (w_max - w_p) * i as f64 / 400.0;
                let load = law.force_n(w).unwrap();
                assert!(
                    u.force_n(w) <= load * (1.0 + 1e-12) || w >= w_max,
                    "{conv:?} F/Fy={ratio} at w={w}"
                );
            }
            let load = |w: f64| law.force_n(w).unwrap();
            let mut w_load = integrate(load, 0.0, w_y.min(w_max), 400);
            if w_max > w_y {
                w_load += integrate(load, w_y, w_max, 400);
            }
            let w_unl = integrate(|w| u.force_n(w), w_p, w_max, 400);
            let energy = w_load - w_unl;
            assert!(
                (u.energy_absorbed_nmm - energy).abs() <= 1e-9 * w_load,
                "{conv:?} F/Fy={ratio}: {} vs {energy}",
                u.energy_absorbed_nmm
            );
            assert!(u.energy_absorbed_nmm >= 0.0);
            // Work on the loading curve: closed form against quadrature.
            assert!(rel(law.loading_work_nmm(w_max).unwrap(), w_load) < 1e-9);
        }
    }
}

#[test]
fn energy_and_residual_grow_with_load() {
    let law = SphereLaw::new(kostrolith(), YieldConvention::Continuous).unwrap();
    let mut prev = (0.0, 0.0);
    for ratio in [1.0, 1.01, 1.1, 2.0, 5.0, 10.0, 100.0, 1e4] {
        let u = law.unloading_from(ratio * law.yield_force_n()).unwrap();
        assert!(u.energy_absorbed_nmm >= prev.0);
        assert!(u.residual_displacement_mm >= prev.1);
        prev = (u.energy_absorbed_nmm, u.residual_displacement_mm);
    }
    // At yield the construction degenerates to Hertz: R_p → r_s, ω_p → 0 (science.md §3.7).
    let u = law
        .unloading_from(law.yield_force_n() * (1.0 + 1e-9))
        .unwrap();
    assert!(rel(u.unloading_curvature_radius_mm, 0.7) < 1e-6);
    assert!(u.residual_displacement_mm < 1e-8 * law.yield_displacement_mm());
}

#[test]
fn paper_convention_clamp_near_yield() {
    // On the plateau and just past it, the paper loading curve runs above Hertz; the documented
    // clamp gives R_p = r_s, ω_p = 0 and a vertical drop to F_e(ω_max) first.
    let law = SphereLaw::new(kostrolith(), YieldConvention::Paper).unwrap();
    let plateau = law.unloading_from(1.2 * law.yield_force_n()).unwrap();
    assert_eq!(plateau.residual_displacement_mm, 0.0);
    assert_eq!(plateau.unloading_curvature_radius_mm, 0.7);
    assert!(plateau.energy_absorbed_nmm.abs() < 1e-15);
    assert_eq!(plateau.max_displacement_mm, law.yield_displacement_mm());
    assert!(rel(plateau.branch_top_force_n(), law.yield_force_n()) < 1e-12);

    let just_past = law.unloading_from(1.6 * law.yield_force_n()).unwrap();
    assert_eq!(just_past.residual_displacement_mm, 0.0);
    assert!(just_past.branch_top_force_n() < just_past.max_force_n);
    assert!(just_past.energy_absorbed_nmm > 0.0);
    let curve = unloading_curve(&just_past, 20);
    assert_eq!(curve.force_n[0], just_past.max_force_n);
    assert_eq!(curve.force_n[1], just_past.branch_top_force_n());
    assert_eq!(curve.displacement_mm[0], curve.displacement_mm[1]);

    // Far past yield the paper curve is below Hertz again and the §3.7 formula applies.
    let far = law.unloading_from(20.0 * law.yield_force_n()).unwrap();
    assert!(far.residual_displacement_mm > 0.0);
    assert_eq!(far.branch_top_force_n(), far.max_force_n);
}

#[test]
fn unloading_curve_shape() {
    let law = SphereLaw::new(kostrolith(), YieldConvention::Continuous).unwrap();
    let u = law.unloading_from(4.0).unwrap();
    let s = unloading_curve(&u, 50);
    assert_eq!(s.len(), 50);
    assert_eq!(s.force_n[0], 4.0);
    assert_eq!(*s.force_n.last().unwrap(), 0.0);
    assert_eq!(
        *s.displacement_mm.last().unwrap(),
        u.residual_displacement_mm
    );
    for i in 1..s.len() {
        assert!(s.force_n[i] < s.force_n[i - 1]);
        assert!(s.displacement_mm[i] < s.displacement_mm[i - 1]);
    }
    // Contact radius at ω_max equals Eq. 6 on loading, √(r_s ω_max) (1e-12 relative).
    assert!(rel(s.contact_radius_mm[0], (0.7 * u.max_displacement_mm).sqrt()) < 1e-12);
    assert_eq!(*s.contact_radius_mm.last().unwrap(), 0.0);
    // Zero load: a single point, no NaN.
    let z = law.unloading_from(0.0).unwrap();
    let s = unloading_curve(&z, 10);
    assert_eq!(s.len(), 1);
    assert!(s
        .force_n
        .iter()
        .chain(&s.displacement_mm)
        .all(|x| x.is_finite()));
}

#[test]
fn unloading_methods_clamp_bad_input_without_nan() {
    let law = SphereLaw::new(kostrolith(), YieldConvention::Continuous).unwrap();
    let u = law.unloading_from(4.0).unwrap();
    for x in [f64::NAN, f64::NEG_INFINITY, -1.0, 0.0, 1e300, f64::INFINITY] {
        assert!(u.force_n(x).is_finite());
        assert!(u.displacement_mm(x).is_finite());
    }
    assert_eq!(u.force_n(f64::NAN), 0.0);
    assert_eq!(u.displacement_mm(f64::NAN), u.residual_displacement_mm);
    assert_eq!(u.force_n(1e300), 4.0);
    assert_eq!(u.displacement_mm(1e300), u.max_displacement_mm);
}
