//! Ahmat cylinder law, Eq. (1) at the top rim (science.md §4).

use std::f64::consts::PI;
use tablet_crushing_lab::contact::{
    preset, CylinderLaw, CylinderMaterial, Regime, AHMAT_FIT_FACTOR, DEFAULT_CYLINDER_HEIGHT_MM,
};

fn rel(a: f64, b: f64) -> f64 {
    ((a - b) / b).abs()
}

fn cyl(id: &str) -> CylinderMaterial {
    preset(id).unwrap().cylinder_material().unwrap()
}

/// Eq. (1) of the paper in full, at any (z, r), ω_z0 = 0, written independently of the library.
fn eq1_omega(m: &CylinderMaterial, f: f64, z: f64, r: f64) -> f64 {
    let (c, h, e, g) = (
        m.radius_mm,
        m.height_mm,
        m.youngs_modulus_mpa,
        m.poisson_ratio,
    );
    let a = PI * c * c;
    100.0 * f * z * z * (1.0 + g) / (a * h * e)
        * (z * z * g / (r * r) - (1.0 - g) / 2.0 + g * g / (g - 1.0) * (1.0 - c * c / (r * r)))
}

#[test]
fn fit_factor_is_100() {
    assert_eq!(AHMAT_FIT_FACTOR, 100.0);
}

#[test]
fn stroke_is_minus_eq1_at_the_rim() {
    // 1e-14 relative against the full Eq. (1) evaluated at z = h, r = c.
    for id in ["lactose-cylinder-4mm", "lactose-cylinder-5mm"] {
        let m = cyl(id);
        let law = CylinderLaw::new(m).unwrap();
        for f in [0.5, 10.0, 123.0, 1e4] {
            let expected = -eq1_omega(&m, f, m.height_mm, m.radius_mm);
            assert!(rel(law.stroke_mm(f).unwrap(), expected) < 1e-14);
        }
    }
}

#[test]
fn linear_and_reversible() {
    let law = CylinderLaw::new(cyl("lactose-cylinder-4mm")).unwrap();
    let k = law.compliance_mm_per_n();
    assert_eq!(law.stroke_mm(0.0).unwrap(), 0.0);
    for f in [1e-6, 0.1, 3.0, 100.0, 1e5] {
        let s = law.stroke_mm(f).unwrap();
        assert!(rel(s, k * f) < 1e-15);
        assert!(rel(law.stroke_mm(2.0 * f).unwrap(), 2.0 * s) < 1e-15);
        assert!(rel(law.force_n(s).unwrap(), f) < 1e-14);
    }
    let series = law.loading_curve(200.0, 11);
    assert_eq!(series.len(), 11);
    assert_eq!(*series.force_n.last().unwrap(), 200.0);
    for i in 0..series.len() {
        assert!(rel(series.displacement_mm[i], k * series.force_n[i]) < 1e-15 || i == 0);
        assert_eq!(series.contact_radius_mm[i], 4.0);
    }
}

#[test]
fn presets_with_default_height_shorten() {
    // h = 3 mm: h/c = 0.75 and 0.6, below the sign-change ratios, so the stroke is positive.
    for id in ["lactose-cylinder-4mm", "lactose-cylinder-5mm"] {
        let m = cyl(id);
        assert_eq!(m.height_mm, DEFAULT_CYLINDER_HEIGHT_MM);
        let law = CylinderLaw::new(m).unwrap();
        let s = law.state(100.0).unwrap();
        assert!(s.stroke_mm > 0.0);
        assert_eq!(s.regime, Regime::Linear);
        assert!(s.warnings.is_empty(), "{:?}", s.warnings);
        assert!(rel(s.deformed_height_mm, 3.0 - s.stroke_mm) < 1e-15);
        // science.md §4: with k = 100 about 39–42 times the Hooke value F h/(A E).
        let hooke = 100.0 * 3.0 / (PI * m.radius_mm.powi(2) * m.youngs_modulus_mpa);
        let times = s.stroke_mm / hooke;
        assert!((38.5..42.5).contains(&times), "{id}: {times}");
    }
}

#[test]
fn sign_change_aspect_ratio() {
    // science.md §4: 1.915 for γ = 0.12, 1.371 for γ = 0.21 (to the printed 3 decimals).
    for (id, limit) in [
        ("lactose-cylinder-4mm", 1.915),
        ("lactose-cylinder-5mm", 1.371),
    ] {
        let m = cyl(id);
        let law = CylinderLaw::new(m).unwrap();
        let l = law.sign_change_aspect_ratio();
        assert!((l - limit).abs() < 5e-4, "{id}: {l}");
        let with_h = |h: f64| CylinderLaw::new(CylinderMaterial { height_mm: h, ..m }).unwrap();
        let below = with_h(m.radius_mm * l * (1.0 - 1e-6));
        let above = with_h(m.radius_mm * l * (1.0 + 1e-6));
        assert!(below.stroke_mm(10.0).unwrap() > 0.0);
        assert!(
            above.stroke_mm(10.0).unwrap() < 0.0,
            "tall tablet: Eq. 1 predicts lengthening"
        );
        assert!(below.state(10.0).unwrap().warnings.is_empty());
        let w = above.state(10.0).unwrap().warnings;
        assert_eq!(w.len(), 1);
        assert_eq!(w[0].id(), "cylinder-sign-change");
        // Inverse for a tall tablet takes the (negative) stroke it produces.
        let s = above.stroke_mm(10.0).unwrap();
        assert!(rel(above.force_n(s).unwrap(), 10.0) < 1e-12);
        assert!(above.force_n(-s).is_err());
    }
    let zero = CylinderLaw::new(CylinderMaterial {
        radius_mm: 1.0,
        height_mm: 1.0,
        youngs_modulus_mpa: 100.0,
        poisson_ratio: 0.0,
    })
    .unwrap();
    assert_eq!(zero.sign_change_aspect_ratio(), f64::INFINITY);
}

#[test]
fn large_stroke_is_flagged() {
    let law = CylinderLaw::new(cyl("lactose-cylinder-5mm")).unwrap();
    // 0.2·h = 0.6 mm of stroke.
    let f_limit = 0.6 / law.compliance_mm_per_n();
    assert!(law.state(0.99 * f_limit).unwrap().warnings.is_empty());
    let w = law.state(1.01 * f_limit).unwrap().warnings;
    assert_eq!(w.len(), 1);
    assert_eq!(w[0].id(), "cylinder-large-stroke");
    assert!(w[0].message().contains("20.2 %"), "{}", w[0].message());
}
