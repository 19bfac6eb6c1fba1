//! The parameter and output tables: every key round-trips through every path that derives from
//! the rows, and every output row is where its row says.

use tablet_crushing_lab::contact::{LoadTest, Shape, SphereModel, YieldConvention};
use tablet_crushing_lab::i18n::Tr;
use tablet_crushing_lab::model::{compute_state, Curves};
use tablet_crushing_lab::report::{Out, OutputSpec, Section, CHARTS, OUTPUTS};
use tablet_crushing_lab::views::{self, SpokenPart};

/// The output row of an API key.
fn output(key: &str) -> Option<&'static OutputSpec> {
    OUTPUTS.iter().find(|o| o.key() == key)
}
use tablet_crushing_lab::params::{
    parse_query, spec, update, Effect, Params, Value, CUSTOM, PARAMS, SHELL_KEYS,
};

/// Every field of [`Params`] at a value none of the defaults has. A struct literal: a new field
/// does not compile until it is listed here, and a field no row reads or writes fails the
/// round trip below.
fn every_field_changed() -> Params {
    Params {
        shape: Shape::Sphere,
        preset: None,
        youngs_modulus_mpa: 1234.5,
        poisson_ratio: 0.3125,
        micro_yield_strength_mpa: 55.25,
        radius_mm: 0.8125,
        height_mm: 3.5,
        force_n: 0.75,
        yield_convention: YieldConvention::Paper,
        modes: 3,
        resolution: 17,
        cutaway: false,
        friction: 0.375,
        view_azimuth_deg: -12.5,
        view_elevation_deg: 33.25,
        view_zoom: 1.75,
        unload_from_n: 1.5,
        test: LoadTest::Diametral,
        tensile_strength_mpa: 2.75,
        sphere_model: SphereModel::ThorntonNing,
        band_mm: 2.25,
        length_mm: 21.5,
        batch: 7,
        weibull_modulus: 12.5,
        seed: 42,
        tablet: 3,
        spec_nominal_n: 90.5,
        spec_lower_n: 60.0,
        spec_upper_n: 120.0,
    }
}

/// Rows with one legal value, which write no field: `orient`, whose other choice is offered
/// only to be refused with a notice (tests/orientation.rs).
const ONE_VALUE: &[&str] = &["orient"];

#[test]
fn every_field_round_trips_through_the_query_with_no_notice() {
    let p = every_field_changed();
    let d = Params::default();
    for s in PARAMS {
        if s.key != "shape" && !ONE_VALUE.contains(&s.key) {
            assert_ne!(s.get(&p), s.get(&d), "{}: pick a non-default value", s.key);
        }
    }
    let (back, notices) = parse_query(&p.to_query());
    assert!(notices.is_empty(), "{notices:?}");
    assert_eq!(back, p);
    // And as an update over the defaults, as the controls and the scripting API send it.
    let (back, notices) = update(&d, &p.to_pairs());
    assert!(notices.is_empty(), "{notices:?}");
    assert_eq!(back, p);
}

#[test]
fn every_row_writes_what_it_reads() {
    let p = every_field_changed();
    for s in PARAMS {
        let mut q = Params::default();
        s.set(&mut q, s.get(&p));
        assert_eq!(s.get(&q), s.get(&p), "{}", s.key);
        assert_eq!(s.text(&q), s.text(&p), "{}", s.key);
        // The other rows are untouched.
        for t in PARAMS
            .iter()
            .filter(|t| t.key != s.key && t.key != "preset")
        {
            assert_eq!(
                t.get(&q),
                t.get(&Params::default()),
                "{} wrote {}",
                s.key,
                t.key
            );
        }
    }
}

#[test]
fn each_row_that_changes_the_curves_changes_their_key_and_no_other_does() {
    let base = Params::default();
    let changed = every_field_changed();
    for s in PARAMS.iter().filter(|s| !ONE_VALUE.contains(&s.key)) {
        let mut p = base.clone();
        s.set(&mut p, s.get(&changed));
        if s.key == "shape" {
            s.set(&mut p, Value::Choice("cylinder"));
        }
        let differs = Curves::key_of(&p) != Curves::key_of(&base);
        match s.effect {
            Effect::Curves => assert!(differs, "{} must change the curves' key", s.key),
            Effect::State | Effect::View if s.key != "F" => {
                assert!(!differs, "{} must not change the curves' key", s.key)
            }
            _ => {}
        }
        assert_eq!(
            base.same_but_view(&p),
            s.effect == Effect::View,
            "{}: view-only is the View rows",
            s.key
        );
    }
}

#[test]
fn a_new_preset_replaces_exactly_the_material_rows() {
    let mut p = every_field_changed();
    p.shape = Shape::Sphere;
    let (q, _) = update(&p, &[("preset".into(), "lactose-sphere".into())]);
    for s in PARAMS {
        let kept = s.get(&q) == s.get(&p);
        if s.is_material() && s.key != "shape" {
            assert!(!kept, "{} must come from the preset", s.key);
        } else if !s.force && s.key != "preset" && s.key != "shape" {
            assert!(kept, "{} must be kept", s.key);
        }
    }
}

#[test]
fn shell_keys_are_no_parameters_and_pass_without_notice() {
    for k in SHELL_KEYS {
        assert!(spec(k.key).is_none(), "{}", k.key);
        // A value of the key's own kind (an origin's is an origin).
        let value = if k.key == "origin" {
            "https://example.org"
        } else {
            "1"
        };
        let (_, notices) = parse_query(&format!("{}={value}", k.key));
        assert!(notices.is_empty(), "{}: {notices:?}", k.key);
    }
    // What the page would read other than as written is said (issue 31).
    for (q, code) in [
        ("embed=maybe", "not_toggle"),
        ("explain=2", "not_toggle"),
        ("origin=", "origin_empty"),
        ("origin=example.org", "origin_not_origin"),
    ] {
        let (_, notices) = parse_query(q);
        assert_eq!(
            notices.iter().map(|n| n.code.id()).collect::<Vec<_>>(),
            [code],
            "{q}"
        );
    }
    let (_, notices) = parse_query("embed=true&explain=yes&origin=https://a.org,*");
    assert!(notices.is_empty(), "{notices:?}");
}

#[test]
fn rows_state_their_shapes_and_choices_consistently() {
    for s in PARAMS {
        assert!(!s.shapes.is_empty(), "{}", s.key);
        assert!(!s.help.is_empty() && !s.label.is_empty(), "{}", s.key);
    }
    assert_eq!(spec("preset").unwrap().text(&every_field_changed()), CUSTOM);
    // s_y is the contact's yield pressure: the sphere law's, and the diametral test's line
    // contacts' (an axial cylinder, Eq. 1, does not read it, but its diametral test does).
    assert!(spec("sy").unwrap().shapes.contains(&Shape::Cylinder));
    assert!(!spec("h").unwrap().shapes.contains(&Shape::Sphere));
    // Rows of one test only: the page marks them "not used" in the other.
    for s in PARAMS {
        assert!(!s.tests.is_empty(), "{}", s.key);
    }
    for key in ["yield", "law", "fric", "unload"] {
        assert_eq!(spec(key).unwrap().tests, [LoadTest::Axial], "{key}");
    }
    for key in ["ts", "batch", "m", "seed", "tablet", "nom", "lo", "hi"] {
        assert_eq!(spec(key).unwrap().tests, [LoadTest::Diametral], "{key}");
    }
}

#[test]
fn output_keys_are_unique_and_carry_their_unit_suffix() {
    // `key()` is the name plus `unit.suffix()`, so the suffix is checked against the unit a
    // reader sees (`symbol()`), spelled out here: a row whose unit and key disagree fails.
    let suffix_of_symbol = |symbol: &str| match symbol {
        "" => "",
        "mm" => "_mm",
        "mm³" => "_mm3",
        "N" => "_n",
        "N·mm" => "_nmm",
        "MPa" => "_mpa",
        "%" => "_pct",
        other => panic!("a unit this test does not know: {other}"),
    };
    let mut seen = std::collections::BTreeSet::new();
    for o in OUTPUTS {
        let key = o.key();
        assert!(seen.insert(key), "{key} twice");
        assert_eq!(
            key,
            format!("{}{}", o.name, suffix_of_symbol(o.unit.symbol())),
            "{key} in {}",
            o.unit.symbol()
        );
        // A name carries no unit of its own (no `height_mm_mm`, no unitless `force_n`).
        for suffix in ["_mm", "_mm3", "_n", "_nmm", "_mpa", "_pct"] {
            assert!(
                !o.name.ends_with(suffix),
                "{}: the name ends in {suffix}",
                o.name
            );
        }
        assert!(!o.label.0.is_empty() && !o.label.1.is_empty(), "{}", o.name);
    }
    // Every key of the API is documented in the README's `outputs` paragraph (the coefficients
    // by their family, `a_00z_mm` … `a_03z_mm`, `a_1x_at_1_mm`, …).
    let readme =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/README.md")).unwrap();
    let api = readme
        .split("`outputs` holds")
        .nth(1)
        .and_then(|rest| rest.split("\n## ").next())
        .expect("the README's outputs paragraph");
    for o in OUTPUTS
        .iter()
        .filter(|o| o.section != Section::Coefficients)
    {
        assert!(
            api.contains(&format!("`{}`", o.key())),
            "the README's API section does not name {}",
            o.key()
        );
    }
}

#[test]
fn every_output_is_defined_where_its_row_says() {
    for q in [
        "",
        "preset=lactose-cylinder-4mm",
        "F=0.2&unload=0.5",
        "yield=paper&F=2",
        "preset=lactose-cylinder-4mm&test=diametral",
        "shape=biconvex&test=diametral&batch=10",
        "shape=biconvex&law=thornton-ning",
    ] {
        let (p, notices) = parse_query(q);
        assert!(notices.is_empty(), "{q}: {notices:?}");
        let (state, _) = compute_state(&p).unwrap();
        for o in OUTPUTS {
            let v = (o.value)(&state);
            if o.section != Section::Data
                && o.applies(&state)
                && o.name != "residual_displacement"
                && o.name != "energy_absorbed"
                && o.name != "broken_at"
            {
                assert!(v != Out::Missing, "{q}: {} missing", o.name);
            }
            if let Out::Number(x) = v {
                assert!(x.is_finite(), "{q}: {} = {x}", o.name);
            }
        }
    }
}

#[test]
fn warnings_concern_outputs_that_exist() {
    for q in [
        "preset=lactose-sphere&F=100",
        "yield=paper&F=2",
        "preset=lactose-cylinder-4mm&h=40&F=1000",
    ] {
        let (p, _) = parse_query(q);
        let (state, _) = compute_state(&p).unwrap();
        assert!(!state.warnings.is_empty(), "{q}");
        for w in &state.warnings {
            assert!(!w.concerns().is_empty());
            for k in w.concerns() {
                assert!(output(k).is_some(), "{}: {k}", w.id());
            }
        }
    }
}

#[test]
fn the_spoken_sentence_follows_the_rows() {
    let (p, _) = parse_query("");
    let (state, _) = compute_state(&p).unwrap();
    let parts = views::spoken(&state);
    let keys: Vec<&str> = parts
        .iter()
        .filter_map(|x| match x {
            SpokenPart::Number { key, .. } => Some(*key),
            _ => None,
        })
        .collect();
    assert_eq!(keys, ["force_n", "displacement_mm", "contact_radius_mm"]);
    assert_eq!(
        parts.last(),
        Some(&SpokenPart::Text {
            text: Tr::English("elastic–plastic")
        })
    );
    // A cylinder's stroke; a sphere past small strain says so, once.
    let (p, _) = parse_query("preset=lactose-cylinder-4mm");
    let (state, _) = compute_state(&p).unwrap();
    assert!(matches!(
        views::spoken(&state)[1],
        SpokenPart::Number {
            phrase: Tr::English("stroke"),
            ..
        }
    ));
    let (p, _) = parse_query("preset=lactose-sphere&F=100");
    let (state, _) = compute_state(&p).unwrap();
    let parts = views::spoken(&state);
    let said = SpokenPart::Text {
        text: Tr::English("outside the small-strain range of the law"),
    };
    assert_eq!(parts.iter().filter(|x| **x == said).count(), 1, "{parts:?}");
    // The unloading branch is said; loading is not.
    let (p, _) = parse_query("F=0.2&unload=0.5");
    let (state, _) = compute_state(&p).unwrap();
    assert!(views::spoken(&state).contains(&SpokenPart::Text {
        text: Tr::English("unloading")
    }));
}

#[test]
fn chart_series_are_curve_columns_and_their_points_outputs() {
    let columns: Vec<&str> = Curves::default().columns().iter().map(|c| c.0).collect();
    for c in CHARTS {
        assert!(columns.contains(&c.overlay), "{}", c.overlay);
        for s in c.series {
            assert!(columns.contains(&s.curve), "{}", s.curve);
            if s.point {
                assert!(output(s.curve).is_some(), "{}", s.curve);
            }
        }
    }
    let axial = LoadTest::Axial;
    let sphere = views::charts(Shape::Sphere, YieldConvention::Continuous, axial);
    let paper = views::charts(Shape::Sphere, YieldConvention::Paper, axial);
    let cylinder = views::charts(Shape::Cylinder, YieldConvention::Continuous, axial);
    assert_eq!(sphere[0].series.len(), 1);
    assert_eq!(
        paper[0].series.len(),
        2,
        "the Hertz continuation in the paper convention"
    );
    assert_eq!(cylinder[1].series.len(), 1);
    assert_eq!(cylinder[0].y_label, "stroke (mm)");
    assert_eq!(cylinder[0].caption, "Displacement against force");
    // Diametral: approach, half-width and loaded diameter, one series each, for both shapes.
    for shape in [Shape::Cylinder, Shape::Biconvex] {
        let d = views::charts(shape, YieldConvention::Paper, LoadTest::Diametral);
        assert_eq!(d[0].y_label, "Δ (mm)");
        assert_eq!(d[0].caption, "Platen approach against force");
        assert!(d.iter().all(|c| c.series.len() == 1), "{d:?}");
        assert_eq!(d[1].series[0].curve, "contact_radius_mm");
    }
}
