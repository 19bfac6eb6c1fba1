//! Table 1 presets and the small enums' stable ids.

use tablet_crushing_lab::contact::{
    preset, Regime, Shape, SphereLaw, ValidityWarning, YieldConvention, DEFAULT_CYLINDER_HEIGHT_MM,
    PRESETS, TABLE1_TENSILE_STRENGTH_MPA,
};

#[test]
fn four_presets_with_table1_values_exactly() {
    let ids: Vec<&str> = PRESETS.iter().map(|p| p.id).collect();
    assert_eq!(
        ids[..4],
        [
            "lactose-sphere",
            "kostrolith-sphere",
            "lactose-cylinder-4mm",
            "lactose-cylinder-5mm"
        ]
    );
    // The Table 1 rows get the stated default tensile strength; the rest are "typical" rows
    // that say so and name their sources.
    for p in &PRESETS[..4] {
        assert_eq!(
            p.tensile_strength_mpa, TABLE1_TENSILE_STRENGTH_MPA,
            "{}",
            p.id
        );
    }
    for p in &PRESETS[4..] {
        assert!(
            p.id.ends_with("-typical") && p.name.contains("(typical)"),
            "{}",
            p.id
        );
        assert!(p.source.starts_with("typical: "), "{}", p.id);
        assert!(p.tensile_strength_mpa > 0.0 && p.shape == Shape::Cylinder);
    }
    let rows = [
        (
            "lactose-sphere",
            Shape::Sphere,
            0.1,
            2080.0,
            0.30,
            616.6,
            None,
            "Wu et al., 2003",
        ),
        (
            "kostrolith-sphere",
            Shape::Sphere,
            0.7,
            820.0,
            0.28,
            71.007,
            None,
            "Antonyuk et al., 2005",
        ),
        (
            "lactose-cylinder-4mm",
            Shape::Cylinder,
            4.0,
            3570.0,
            0.12,
            222.22,
            Some(3.0),
            "Wu et al., 2008",
        ),
        (
            "lactose-cylinder-5mm",
            Shape::Cylinder,
            5.0,
            2640.0,
            0.21,
            34.013,
            Some(3.0),
            "Ahmat et al., 2010",
        ),
    ];
    for (id, shape, r, e, g, sy, h, source) in rows {
        let p = preset(id).unwrap();
        assert_eq!(p.shape, shape);
        assert_eq!(p.radius_mm, r);
        assert_eq!(p.youngs_modulus_mpa, e);
        assert_eq!(p.poisson_ratio, g);
        assert_eq!(p.micro_yield_strength_mpa, sy);
        assert_eq!(p.height_mm, h);
        assert_eq!(p.source, source);
        assert!(!p.name.is_empty());
        assert_eq!(p.sphere_material().is_some(), shape == Shape::Sphere);
        assert_eq!(p.cylinder_material().is_some(), shape == Shape::Cylinder);
    }
    assert_eq!(DEFAULT_CYLINDER_HEIGHT_MM, 3.0);
    assert!(preset("chalk").is_none());
}

#[test]
fn kostrolith_table_value_reproduces_printed_eq5() {
    // science.md §8.2: s_y = 71.007 is Eq. 5 as printed with ω' = 0.011 mm.
    let m = preset("kostrolith-sphere")
        .unwrap()
        .sphere_material()
        .unwrap();
    let law = SphereLaw::new(m, YieldConvention::Paper).unwrap();
    // 71.007 is 71.006619 rounded: ω' ∝ s_y² moves by 2·5.4e-6 relative, i.e. 1.2e-7 mm.
    assert!((law.yield_displacement_mm() - 0.011).abs() < 1.5e-7);
}

#[test]
fn ids_round_trip() {
    assert_eq!(YieldConvention::default(), YieldConvention::Continuous);
    assert_eq!(YieldConvention::ALL.len(), 2);
    for c in YieldConvention::ALL {
        assert_eq!(YieldConvention::from_id(c.id()), Some(c));
        assert!(c.description().ends_with('.'));
    }
    assert_eq!(YieldConvention::Paper.id(), "paper");
    assert_eq!(YieldConvention::Continuous.id(), "continuous");
    assert_eq!(YieldConvention::from_id("Paper"), None);
    for s in [Shape::Sphere, Shape::Cylinder] {
        assert_eq!(Shape::from_id(s.id()), Some(s));
    }
    assert_eq!(Shape::from_id("cube"), None);
    assert_eq!(
        [Regime::Elastic, Regime::ElasticPlastic, Regime::Linear].map(Regime::id),
        ["elastic", "elastic-plastic", "linear"]
    );
}

#[test]
fn warning_ids_unique_and_messages_carry_numbers() {
    let all = [
        ValidityWarning::SphereLargeStrain { ratio: 0.18 },
        ValidityWarning::SphereBeyondDiameter { ratio: 1.5 },
        ValidityWarning::PaperYieldJump,
        ValidityWarning::CylinderLargeStroke { ratio: 0.25 },
        ValidityWarning::CylinderSignChange {
            aspect_ratio: 2.0,
            limit: 1.915,
        },
        ValidityWarning::DiametralWideContact { ratio: 0.125 },
        ValidityWarning::DiametralPlasticContact {
            peak_pressure_mpa: 123.0,
            yield_mpa: 60.0,
        },
        ValidityWarning::PittOutsideFit {
            band_ratio: 0.04,
            thickness_ratio: 0.4,
        },
        ValidityWarning::CrownAsSphere {
            cup_radius_mm: 16.25,
        },
        ValidityWarning::CrownBeyondDome { ratio: 1.01 },
    ];
    let mut ids: Vec<&str> = all.iter().map(|w| w.id()).collect();
    ids.sort();
    ids.dedup();
    assert_eq!(ids.len(), all.len());
    assert!(all[0].message().contains("18.0 %"));
    assert!(all[1].message().contains("150 %"));
    assert!(all[2].message().contains("1.414"));
    assert!(all[3].message().contains("25.0 %"));
    assert!(all[4].message().contains("2.000") && all[4].message().contains("1.915"));
    assert!(all[5].message().contains("13 %") && all[6].message().contains("123 MPa"));
    assert!(all[7].message().contains("0.040") && all[8].message().contains("16.250"));
    assert!(all[9].message().contains("101 %"));
    for w in &all {
        assert!(w.id().chars().all(|c| c.is_ascii_lowercase() || c == '-'));
    }
}
