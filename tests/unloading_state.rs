//! The state on the sphere's unloading branch (`unload` = F_max): it starts on the loading curve
//! at F_max, ends at F = 0 with the residual displacement of science.md §3.7, the shape follows
//! it (height Eq. 25 grows back), and a cylinder retraces Eq. 1.

use tablet_crushing_lab::contact::{Regime, Shape, SphereLaw, SphereMaterial, YieldConvention};
use tablet_crushing_lab::model::compute_state;
use tablet_crushing_lab::params::{parse_query, update, Params};

fn state(q: &str) -> tablet_crushing_lab::model::State {
    let (p, notices) = parse_query(q);
    assert!(notices.is_empty(), "{notices:?}");
    compute_state(&p).unwrap().0
}

#[test]
fn unloading_ends_at_the_residual_displacement_of_the_core() {
    let p = Params::default();
    let law = SphereLaw::new(p.sphere_material(), p.yield_convention).unwrap();
    let f_max = 5.0;
    let unl = law.unloading_from(f_max).unwrap();
    assert!(unl.residual_displacement_mm > 0.0);

    let top = state(&format!("F={f_max}"));
    let end = state(&format!("F=0&unload={f_max}"));
    assert!(end.unloading_branch && !top.unloading_branch);
    assert_eq!(end.displacement_mm, unl.residual_displacement_mm);
    assert_eq!(end.contact_radius_mm, 0.0);
    assert_eq!(end.regime, Regime::Elastic);
    assert_eq!(
        end.unloading.as_ref().unwrap().energy_absorbed_nmm,
        unl.energy_absorbed_nmm
    );
    // Just below F_max the branch is next to the loading curve's point.
    let near = state(&format!("F={}&unload={f_max}", f_max * (1.0 - 1e-9)));
    assert!((near.displacement_mm - top.displacement_mm).abs() < 1e-6 * top.displacement_mm);
    assert!((near.height_mm - top.height_mm).abs() < 1e-6);
    // Elastic recovery: the height grows back, but not all the way.
    let unloaded = state("F=0");
    assert!(end.height_mm > top.height_mm && end.height_mm < unloaded.height_mm);
    // The branch lies above the loading curve in displacement (a loop), monotone in F.
    let mut last = end.displacement_mm;
    for i in 1..20 {
        let f = f_max * i as f64 / 20.0;
        let s = state(&format!("F={f}&unload={f_max}"));
        let loading = law.displacement_mm(f).unwrap();
        assert!(s.displacement_mm >= loading - 1e-12, "F = {f}");
        assert!(s.displacement_mm >= last);
        assert_eq!(s.displacement_mm, unl.displacement_mm(f));
        last = s.displacement_mm;
    }
}

/// `compute_state` on the unloading branch against science.md §3.7 written out here from the
/// loading law's ω_max and E* (not through the model's unloading code): a_p = √(r_s ω_max/2),
/// R_p = 4E* a_p³/(3F_max), ω_p = ω_max − 2a_p²/R_p, ω(F) = ω_p + (3F/(E*√(2R_p)))^{2/3}; the flat
/// (Eq. 26 of the solid) √(R_p (ω − ω_p)) and the height (Eq. 25) 2r_s − ω. Also against the
/// contact API directly: `SphereUnloading`'s ω_p and R_p, and its F(ω) at the state's ω gives F.
#[test]
fn unloading_state_follows_the_contact_law_of_science_3_7() {
    let base = Params::default();
    assert_eq!(base.shape, Shape::Sphere);
    let material = SphereMaterial {
        radius_mm: base.radius_mm,
        youngs_modulus_mpa: base.youngs_modulus_mpa,
        poisson_ratio: base.poisson_ratio,
        micro_yield_strength_mpa: base.micro_yield_strength_mpa,
    };
    let rs = material.radius_mm;
    for convention in [YieldConvention::Continuous, YieldConvention::Paper] {
        let law = SphereLaw::new(material, convention).unwrap();
        let e_star = law.effective_modulus_mpa();
        // Far enough past yield that the §3.7 formula applies in both conventions (ω_p > 0).
        let f_max = 20.0 * law.yield_force_n();
        let w_max = law.displacement_mm(f_max).unwrap();
        let a_p = (rs * w_max / 2.0).sqrt();
        let r_p = 4.0 * e_star * a_p.powi(3) / (3.0 * f_max);
        let w_p = w_max - 2.0 * a_p * a_p / r_p;
        assert!(
            w_p > 0.0 && r_p > rs,
            "{convention:?}: ω_p {w_p}, R_p {r_p}"
        );
        let unl = law.unloading_from(f_max).unwrap();
        let rel = |a: f64, b: f64| (a - b).abs() / b.abs().max(1e-300);
        assert!(rel(unl.residual_displacement_mm, w_p) < 1e-12);
        assert!(rel(unl.unloading_curvature_radius_mm, r_p) < 1e-12);
        for i in 0..=10 {
            let f = f_max * i as f64 / 10.0 * (1.0 - 1e-9);
            let p = Params {
                force_n: f,
                unload_from_n: f_max,
                yield_convention: convention,
                ..base.clone()
            };
            let (state, shape) = compute_state(&p).unwrap();
            assert!(state.unloading_branch, "F = {f}");
            let w = w_p + (3.0 * f / (e_star * (2.0 * r_p).sqrt())).powf(2.0 / 3.0);
            let flat = (r_p * (w - w_p)).sqrt();
            assert!(
                rel(state.displacement_mm, w) < 1e-12,
                "F = {f}: ω {}",
                state.displacement_mm
            );
            assert!(
                (state.contact_radius_mm - flat).abs() < 1e-12 * rs,
                "F = {f}"
            );
            assert!(
                (shape.contact_radius_mm() - flat).abs() < 1e-9 * rs,
                "F = {f}: Eq. 26"
            );
            assert!(
                (shape.full_height_mm() - (2.0 * rs - w)).abs() < 1e-12 * rs,
                "Eq. 25"
            );
            assert!(
                (unl.force_n(state.displacement_mm) - f).abs() < 1e-9 * f_max,
                "F = {f}"
            );
        }
    }
}

#[test]
fn past_f_max_or_for_a_cylinder_the_loading_curve_holds() {
    assert!(!state("F=6&unload=5").unloading_branch);
    let c = state("preset=lactose-cylinder-4mm&F=20&unload=40");
    let c0 = state("preset=lactose-cylinder-4mm&F=20");
    assert!(!c.unloading_branch);
    assert_eq!(c.displacement_mm, c0.displacement_mm);
}

#[test]
fn a_force_alone_returns_to_the_loading_curve_and_unload_is_in_the_link() {
    let (p, _) = parse_query("F=1&unload=5");
    assert_eq!(p.unload_from_n, 5.0);
    assert!(p.to_query().contains("unload=5"));
    assert!(!Params::default().to_query().contains("unload"));
    let pair = |k: &str, v: &str| vec![(k.to_string(), v.to_string())];
    let (q, _) = update(&p, &pair("F", "2"));
    assert_eq!(q.unload_from_n, 0.0);
    let (q, _) = update(&p, &pair("preset", "lactose-sphere"));
    assert_eq!(q.unload_from_n, 0.0);
    let (q, _) = update(
        &p,
        &[("F".into(), "2".into()), ("unload".into(), "5".into())],
    );
    assert_eq!((q.force_n, q.unload_from_n), (2.0, 5.0));
}

#[test]
fn the_validity_limit_is_where_the_core_starts_warning() {
    use tablet_crushing_lab::model::{compute, validity_limit_force_n};
    for q in ["preset=lactose-sphere", "preset=lactose-cylinder-4mm", ""] {
        let (p, _) = parse_query(q);
        let out = compute(&p).unwrap();
        if let Some(f) = validity_limit_force_n(&p, &out.curves) {
            let warned = |f: f64| {
                let (p, _) = parse_query(&format!("{q}&F={f}"));
                let s = compute_state(&p).unwrap().0;
                s.warnings
                    .iter()
                    .any(|w| w.id().ends_with("large-strain") || w.id() == "cylinder-large-stroke")
            };
            assert!(warned(f * 1.01), "{q}: warned just above {f} N");
            assert!(!warned(f * 0.99), "{q}: not warned just below {f} N");
        }
    }
    let (p, _) = parse_query("preset=lactose-sphere");
    assert!(validity_limit_force_n(&p, &compute(&p).unwrap().curves).is_some());
}

#[test]
fn warnings_on_the_unloading_branch_are_those_of_the_displacement_shown() {
    // Found in review: lactose sphere unloading from 7 N to 0.01 N shows ω/d ≈ 0.15 but had
    // no large-strain warning (it was taken from the loading curve at 0.01 N).
    let (p, _) = tablet_crushing_lab::params::parse_query("preset=lactose-sphere&F=0.01&unload=7");
    let (state, _) = tablet_crushing_lab::model::compute_state(&p).unwrap();
    let ratio = state.displacement_mm / (2.0 * p.radius_mm);
    assert!(ratio > 0.1, "ω/d = {ratio}");
    assert!(
        state
            .warnings
            .iter()
            .any(|w| w.id() == "sphere-large-strain"),
        "{:?}",
        state.warnings
    );
}
