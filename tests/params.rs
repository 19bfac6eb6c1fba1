//! The parameter table, presets and the URL codec: every bad value gets a notice and a safe value;
//! the canonical query restores exactly the same params.

use proptest::prelude::*;
use tablet_crushing_lab::contact::{preset, Shape, YieldConvention, PRESETS};
use tablet_crushing_lab::params::{force_max_n, parse_query, spec, update, Kind, Params, PARAMS};

fn pairs(list: &[(&str, &str)]) -> Vec<(String, String)> {
    list.iter()
        .map(|(k, v)| (k.to_string(), v.to_string()))
        .collect()
}

#[test]
fn an_empty_query_gives_the_default_without_notices() {
    let (p, notices) = parse_query("");
    assert_eq!(p, Params::default());
    assert!(notices.is_empty(), "{notices:?}");
    assert_eq!(p.preset, Some("kostrolith-sphere"));
    assert_eq!(p.yield_convention, YieldConvention::Continuous);
    assert_eq!((p.modes, p.resolution), (1, 10));
    assert!(p.force_n > 0.0 && p.force_n <= force_max_n(&p));
}

#[test]
fn the_canonical_query_round_trips_exactly() {
    let q = "shape=sphere&E=1234.5678901234&nu=0.3123456789&sy=55.55555555&r=0.712345678&F=1.0000000000000002&yield=paper&modes=3&res=17&cut=0&az=-12.5&el=33.25&zoom=1.75";
    let (p, notices) = parse_query(q);
    assert!(notices.is_empty(), "{notices:?}");
    let (back, notices) = parse_query(&p.to_query());
    assert!(notices.is_empty(), "{notices:?}");
    assert_eq!(back, p);
    assert_eq!(back.force_n, 1.0000000000000002);
    assert_eq!(back.preset, None, "edited material is custom");
}

#[test]
fn each_preset_loads_its_table_1_values() {
    for pr in PRESETS.iter() {
        let (p, notices) = parse_query(&format!("preset={}", pr.id));
        assert!(notices.is_empty(), "{}: {notices:?}", pr.id);
        assert_eq!(p.preset, Some(pr.id));
        assert_eq!(p.shape, pr.shape);
        assert_eq!(p.youngs_modulus_mpa, pr.youngs_modulus_mpa);
        assert_eq!(p.poisson_ratio, pr.poisson_ratio);
        assert_eq!(p.radius_mm, pr.radius_mm);
        let (again, _) = parse_query(&p.to_query());
        assert_eq!(again, p);
    }
}

#[test]
fn explicit_values_override_the_preset() {
    let (p, notices) = parse_query("preset=lactose-sphere&E=3000");
    assert!(notices.is_empty());
    assert_eq!(p.youngs_modulus_mpa, 3000.0);
    assert_eq!(p.radius_mm, preset("lactose-sphere").unwrap().radius_mm);
    assert_eq!(p.preset, None);
}

#[test]
fn bad_values_are_clamped_or_defaulted_with_a_notice_naming_the_key() {
    let cases: &[(&str, &str, f64)] = &[
        ("E=-5", "E", 1.0),
        ("E=abc", "E", 820.0),
        ("nu=0.7", "nu", 0.49),
        ("nu=NaN", "nu", 0.28),
        ("r=inf", "r", 0.7),
        ("sy=0", "sy", 0.1),
        ("modes=99", "modes", 16.0),
        ("modes=2.5", "modes", 3.0),
        ("res=1", "res", 4.0),
        ("zoom=1e9", "zoom", 8.0),
    ];
    for (q, key, used) in cases {
        let (p, notices) = parse_query(q);
        assert_eq!(notices.len(), 1, "{q}: {notices:?}");
        assert_eq!(notices[0].key, *key, "{q}");
        assert!(
            notices[0].message.contains(key),
            "{q}: {}",
            notices[0].message
        );
        let got: f64 = spec(key).map(|s| s.text(&p)).unwrap().parse().unwrap();
        assert_eq!(got, *used, "{q}");
    }
}

#[test]
fn force_is_clamped_to_the_materials_range() {
    let (p, notices) = parse_query("F=1e9");
    assert_eq!(notices.len(), 1);
    assert_eq!(p.force_n, force_max_n(&p));
    let (p, notices) = parse_query("F=-1");
    assert_eq!(notices.len(), 1);
    assert_eq!(p.force_n, 0.0);
}

#[test]
fn bad_choices_and_unknown_keys_are_listed() {
    let (p, notices) =
        parse_query("shape=cube&yield=maybe&preset=chalk&cut=perhaps&colour=red&x=1");
    let keys: Vec<&str> = notices.iter().map(|n| n.key.as_str()).collect();
    assert!(keys.contains(&"shape") && keys.contains(&"yield") && keys.contains(&"preset"));
    assert!(keys.contains(&"cut"));
    assert!(notices
        .iter()
        .any(|n| n.message.contains("colour") && n.message.contains('x')));
    assert_eq!(p.shape, Shape::Sphere);
    assert_eq!(p.yield_convention, YieldConvention::Continuous);
}

#[test]
fn markup_in_the_query_comes_back_as_plain_text() {
    let (_, notices) = parse_query("E=%3Cimg%20src=x%20onerror=alert(1)%3E");
    assert_eq!(notices.len(), 1);
    // The message quotes the input (as text; the shell never inserts it as HTML), shortened.
    assert!(notices[0].message.contains("<img"));
    let (_, notices) = parse_query(&format!("E={}", "9".repeat(500) + "x"));
    assert!(notices[0].message.chars().count() < 200);
}

#[test]
fn choosing_a_preset_or_shape_loads_its_material_and_force() {
    let p0 = Params::default();
    let (p, notices) = update(&p0, &pairs(&[("preset", "lactose-cylinder-4mm")]));
    assert!(notices.is_empty(), "{notices:?}");
    assert_eq!(p.shape, Shape::Cylinder);
    assert_eq!(p.radius_mm, 4.0);
    assert!(p.force_n > 0.0 && p.force_n <= force_max_n(&p));
    let (p, _) = update(&p0, &pairs(&[("shape", "cylinder")]));
    assert_eq!(p.shape, Shape::Cylinder);
    assert!(p.preset.is_some());
    // One material value: the rest stays, the preset becomes custom, the force is kept.
    let (p, _) = update(&p0, &pairs(&[("E", "900")]));
    assert_eq!(p.youngs_modulus_mpa, 900.0);
    assert_eq!(p.radius_mm, p0.radius_mm);
    assert_eq!(p.force_n, p0.force_n);
    assert_eq!(p.preset, None);
    // Back to the preset's value: the preset is recognised again.
    let (p, _) = update(&p, &pairs(&[("E", "820")]));
    assert_eq!(p.preset, Some("kostrolith-sphere"));
}

#[test]
fn the_table_is_consistent() {
    for s in PARAMS {
        assert!(spec(s.key).is_some());
        if let Kind::Number { min, max, .. } = s.kind {
            assert!(min < max, "{}", s.key);
        }
        assert!(
            !s.text(&Params::default()).is_empty(),
            "{} has a value",
            s.key
        );
    }
}

proptest! {
    // 10 000 cases each (issue #13): the parser is cheap, so this costs seconds, and it is the
    // native half of the fuzzing (tests/e2e/fuzz.test.mjs is the page's half).
    #![proptest_config(ProptestConfig::with_cases(10_000))]

    /// Any query text: no panic, finite values inside the table's ranges, and a canonical query
    /// that parses back to the same params without notices.
    #[test]
    fn any_query_gives_safe_params(q in "[a-zA-Z=&%0-9.+-]{0,80}") {
        let (p, _) = parse_query(&q);
        for s in PARAMS {
            if let Kind::Number { min, max, .. } = s.kind {
                let v: f64 = spec(s.key).map(|s| s.text(&p)).unwrap().parse().unwrap();
                prop_assert!(v.is_finite());
                if s.key != "F" {
                    prop_assert!(v >= min && v <= max, "{} = {}", s.key, v);
                }
            }
        }
        prop_assert!(p.force_n >= 0.0 && p.force_n <= force_max_n(&p));
        let (back, notices) = parse_query(&p.to_query());
        prop_assert!(notices.is_empty(), "{:?}", notices);
        prop_assert_eq!(back, p);
    }

    #[test]
    fn any_value_of_any_key_is_safe(key_index in 0usize..PARAMS.len(), value in ".{0,30}") {
        let key = PARAMS[key_index].key;
        let (p, _) = update(&Params::default(), &[(key.to_string(), value)]);
        prop_assert!(p.force_n.is_finite());
        let (back, _) = parse_query(&p.to_query());
        prop_assert_eq!(back, p);
    }
}

#[test]
fn a_malformed_update_keeps_the_current_value() {
    let (p0, _) = parse_query("yield=paper&E=900&F=2");
    for (k, v) in [
        ("E", "abc"),
        ("yield", "bogus"),
        ("cut", "maybe"),
        ("preset", "chalk"),
        ("F", ""),
    ] {
        let (p, notices) = update(&p0, &pairs(&[(k, v)]));
        assert_eq!(p, p0, "{k}={v} changed the state");
        assert_eq!(notices.len(), 1, "{k}={v}: {notices:?}");
        assert_eq!(notices[0].key, k);
        assert!(
            notices[0].message.contains("kept"),
            "{}",
            notices[0].message
        );
    }
    // In a URL too: a later malformed repeat keeps the earlier value.
    let (p, notices) = parse_query("E=900&E=oops");
    assert_eq!(p.youngs_modulus_mpa, 900.0);
    assert_eq!(notices.len(), 1);
    // And an earlier malformed value that a later one replaces is named, not dropped unseen.
    let (p, notices) = parse_query("h=--1&h=0.35");
    assert_eq!(p.height_mm, 0.35);
    assert_eq!(notices.len(), 1, "{notices:?}");
    assert_eq!(notices[0].key, "h");
    assert!(notices[0].message.contains("--1"), "{}", notices[0].message);
}

#[test]
fn a_shape_alone_opens_that_shapes_default_preset() {
    assert_eq!(
        parse_query("shape=sphere").0.preset,
        Some("kostrolith-sphere")
    );
    assert_eq!(parse_query("shape=cylinder").0.shape, Shape::Cylinder);
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]

    /// The whole force range the slider offers computes, for any sphere material of the table's
    /// ranges (the maximum is rounded up for the slider but never past ω = r_s).
    #[test]
    fn the_maximum_force_computes_for_any_sphere(
        e in 1.0f64..100_000.0, nu in 0.0f64..0.49, sy in 0.1f64..10_000.0, r in 0.01f64..50.0,
    ) {
        let q = format!("shape=sphere&E={e}&nu={nu}&sy={sy}&r={r}");
        let (mut p, _) = parse_query(&q);
        p.force_n = force_max_n(&p);
        prop_assert!(tablet_crushing_lab::model::compute(&p).is_ok(), "{}", q);
    }
}

#[test]
fn a_stiff_strong_sphere_computes_at_the_top_of_its_force_range() {
    // Found in review: rounding the maximum up to 500 N asked for ω ≈ 1.5 mm > 2 r_s.
    let (mut p, _) = parse_query("shape=sphere&E=2080&nu=0.3&r=0.7&sy=360");
    p.force_n = force_max_n(&p);
    assert!(
        tablet_crushing_lab::model::compute(&p).is_ok(),
        "F_max = {}",
        p.force_n
    );
}

#[test]
fn a_spheres_force_range_is_a_few_times_its_yield_and_the_charts_span_it() {
    use tablet_crushing_lab::model::compute;
    // Issue 23: the Kostrolith sphere's charts spanned 0–20 N for a 1.145 N yield.
    for q in [
        "preset=kostrolith-sphere",
        "preset=lactose-sphere",
        "shape=sphere",
        "shape=biconvex",
    ] {
        let (p, _) = tablet_crushing_lab::params::parse_query(q);
        let out = compute(&p).unwrap();
        let s = &out.state;
        let onset = s.plastic_onset_force_n.unwrap();
        let ratio = s.force_max_n / onset;
        assert!(
            (1.0..=6.0).contains(&ratio) || s.force_max_n == s.force_limit_n,
            "{q}: range {} N is {ratio} × the onset",
            s.force_max_n
        );
        assert!(
            s.force_n <= s.force_max_n,
            "{q}: the opening force is inside"
        );
        // The slider's range is the charts' x range: the curves end at it.
        assert_eq!(out.curves.force_n.last(), Some(&s.force_max_n), "{q}");
    }
    // The diametral test: just past F_b.
    let (p, _) = tablet_crushing_lab::params::parse_query("preset=mcc-typical&test=diametral");
    let s = compute(&p).unwrap().state;
    let f_b = s.breaking_force_n.unwrap();
    assert!(
        s.force_max_n > f_b && s.force_max_n <= 1.65 * f_b,
        "{} vs {f_b}",
        s.force_max_n
    );
}

#[test]
fn a_force_typed_past_the_range_grows_it_past_the_force() {
    // The slider's thumb stands inside its track: a round range above the force, within the limit.
    let (p, _) = parse_query("E=500&nu=0.25&sy=30&r=0.5");
    let range = force_max_n(&p);
    let (p, _) = parse_query(&format!("E=500&nu=0.25&sy=30&r=0.5&F={}", 1.5 * range));
    let grown = force_max_n(&p);
    assert!(grown > p.force_n, "{grown} > {}", p.force_n);
    assert!(grown <= tablet_crushing_lab::params::force_limit_n(&p));
}

/// Links that fail loudly or mean plainly what they say (issue 31, found by probing hostile links).
#[test]
fn odd_numbers_in_links_are_what_they_plainly_mean_and_write_back_short() {
    use tablet_crushing_lab::params::{parse_query, update, Params};
    // -0 is 0, and is written so.
    let (p, n) = parse_query("F=-0");
    assert!(n.is_empty(), "{n:?}");
    assert!(p.force_n == 0.0 && p.force_n.is_sign_positive());
    assert!(
        p.to_query().split('&').any(|kv| kv == "F=0"),
        "{}",
        p.to_query()
    );
    // A subnormal force is written in exponent form, and reads back the same.
    let (p, _) = parse_query("F=1e-320");
    let q = p.to_query();
    assert!(q.split('&').any(|kv| kv == "F=1e-320"), "{q}");
    assert!(q.len() < 300, "{}", q.len());
    assert_eq!(parse_query(&q).0.force_n.to_bits(), p.force_n.to_bits());
    // A force at the limit stays at it, without a notice, when a material value moves the
    // limit by its last bits.
    let (at, _) = parse_query("preset=kostrolith-sphere&F=1e9");
    let limit = at.force_n;
    let (p, n) = update(
        &at,
        &[("sy".into(), format!("{}", at.micro_yield_strength_mpa))],
    );
    assert!(n.is_empty(), "{n:?}");
    assert_eq!(p.force_n, limit);
    let mut nudged = at.clone();
    nudged.force_n = limit * (1.0 + 4e-16);
    let (p, n) = update(&nudged, &[("nu".into(), format!("{}", at.poisson_ratio))]);
    assert!(n.is_empty(), "a last-bit overshoot is the limit: {n:?}");
    assert_eq!(p.force_n, limit);
    // A thousand unknown keys are one short notice.
    let many: Vec<String> = (0..1000).map(|i| format!("k{i}=1")).collect();
    let (_, n) = parse_query(&many.join("&"));
    assert_eq!(n.len(), 1);
    assert!(n[0].message.len() < 200, "{}", n[0].message);
    assert!(n[0].message.contains("1000 in all"), "{}", n[0].message);
    let _ = Params::default();
}

/// The named keys are the table's, each once, in its order (issue 31: a key is a typed name,
/// `params::key::F`, so a misspelt one does not compile).
#[test]
fn the_named_keys_are_the_tables() {
    use tablet_crushing_lab::params::{key, PARAMS};
    let table: Vec<&str> = PARAMS.iter().map(|s| s.key).collect();
    assert_eq!(key::ALL.to_vec(), table);
}
