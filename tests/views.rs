//! The page's views, built natively with a catalogue passed in: readouts, warnings, the spoken
//! sentence, chart captions, the schema and the state's one schema, in English and in German
//! (the page's own `www/i18n/de.json`).

use tablet_crushing_lab::contact::ValidityWarning;
use tablet_crushing_lab::i18n::{Catalogue, ENGLISH};
use tablet_crushing_lab::model::compute;
use tablet_crushing_lab::params::parse_query;
use tablet_crushing_lab::report::Out;
use tablet_crushing_lab::views::{
    charts_in, flag_in, readouts, schema, spoken_in, ReadoutView, SpokenPart, StateView,
    WarningView, NOTHING_HIDDEN,
};

/// The page's German catalogue, read as the page reads it.
fn german() -> Catalogue {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/www/i18n/de.json");
    let json: serde_json::Map<String, serde_json::Value> =
        serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap();
    Catalogue::new(
        json.into_iter()
            .filter_map(|(k, v)| Some((k, v.as_str()?.to_string()))),
    )
}

fn readout<'a>(all: &'a [ReadoutView<'a>], key: &str) -> &'a ReadoutView<'a> {
    all.iter()
        .find(|r| r.key == key)
        .unwrap_or_else(|| panic!("no readout {key}"))
}

#[test]
fn a_readout_reads_in_english_and_in_german() {
    // The default: the Kostrolith sphere at 3 × its plastic-onset force, past yield.
    let (p, _) = parse_query("");
    let state = compute(&p).unwrap().state;
    let de = german();
    assert!(de.len() > 300, "de.json read: {} texts", de.len());

    let en = readouts(&state, &ENGLISH);
    let regime = readout(&en, "regime");
    assert_eq!(regime.label, "Regime");
    assert_eq!(regime.text.as_deref(), Some("elastic–plastic"));
    assert!(matches!(
        regime.value,
        Out::Text {
            id: "elastic-plastic",
            ..
        }
    ));
    assert_eq!(
        readout(&en, "displacement_mm").label,
        "Displacement ω (both platens)"
    );

    let de_readouts = readouts(&state, &de);
    let regime = readout(&de_readouts, "regime");
    assert_eq!(regime.label, "Bereich");
    assert_eq!(regime.text.as_deref(), Some("elastisch-plastisch"));
    // The value is the state's, whatever the language.
    assert_eq!(regime.value, readout(&en, "regime").value);
    assert_eq!(
        readout(&de_readouts, "displacement_mm").label,
        "Verschiebung ω (beide Platten)"
    );
}

#[test]
fn a_warning_has_its_flag_in_english_for_the_api_and_in_german_for_the_page() {
    // A force past the sphere's limit is clamped to ω = r_s: ω/d = 0.5, past the 0.1 of
    // small strains.
    let (p, notices) = parse_query("F=1e9");
    assert_eq!(notices[0].code, "out_of_range");
    let state = compute(&p).unwrap().state;
    let w = state
        .warnings
        .iter()
        .find(|w| matches!(w, ValidityWarning::SphereLargeStrain { .. }))
        .expect("a large-strain warning");
    let view = WarningView::new(w, &ENGLISH, &NOTHING_HIDDEN);
    assert_eq!(view.id, "sphere-large-strain");
    assert_eq!(view.flag, "⚠ outside validity");
    assert_eq!(view.page_flag, "⚠ outside validity");
    assert!(view.concerns.contains(&"displacement_mm"));
    assert!(view.message.contains("50.0 %"), "{}", view.message);
    assert!(view
        .template
        .starts_with("The sphere is compressed by {ratio_pct} %"));
    assert_eq!(flag_in(w, &ENGLISH), "⚠ outside validity");

    // In German the page's texts are German, the API's stay English.
    let de = german();
    let view = WarningView::new(w, &de, &NOTHING_HIDDEN);
    assert_eq!(view.flag, "⚠ outside validity");
    assert!(
        view.message
            .starts_with("The sphere is compressed by 50.0 %"),
        "{}",
        view.message
    );
    assert_eq!(view.page_flag, "⚠ außerhalb der Gültigkeit");
    assert_eq!(flag_in(w, &de), "⚠ außerhalb der Gültigkeit");
    assert!(
        view.template.starts_with("Die Kugel ist um {ratio_pct} %"),
        "{}",
        view.template
    );
    assert!(view.template.contains("{limit_pct}"), "{}", view.template);
}

#[test]
fn the_spoken_sentence_and_the_chart_captions_follow_the_catalogue() {
    let (p, _) = parse_query("");
    let state = compute(&p).unwrap().state;
    let de = german();
    let first_phrase = |parts: &[SpokenPart]| match parts.first() {
        Some(SpokenPart::Number { phrase, key, .. }) => (phrase.to_string(), key.to_string()),
        other => panic!("{other:?}"),
    };
    assert_eq!(
        first_phrase(&spoken_in(&state, &ENGLISH)),
        ("Force".to_string(), "force_n".to_string())
    );
    assert_eq!(
        first_phrase(&spoken_in(&state, &de)),
        ("Kraft".to_string(), "force_n".to_string())
    );
    let test = p.effective_test();
    let en = charts_in(p.shape, p.yield_convention, test, &ENGLISH);
    let de_charts = charts_in(p.shape, p.yield_convention, test, &de);
    assert_eq!(en[0].caption, "Displacement against force");
    assert_eq!(de_charts[0].caption, "Verschiebung über der Kraft");
    assert_eq!(en[0].overlay, de_charts[0].overlay);
}

#[test]
fn the_schema_labels_follow_the_catalogue_and_the_rest_does_not() {
    let de = german();
    let (en, de) = (schema(&ENGLISH), schema(&de));
    let force = |s: &tablet_crushing_lab::views::Schema| {
        let row = s.params.iter().find(|r| r.key == "F").unwrap();
        (row.label.to_string(), row.unit.to_string(), row.force)
    };
    assert_eq!(force(&en), ("Platen force F".into(), "N".into(), true));
    assert_eq!(force(&de), ("Plattenkraft F".into(), "N".into(), true));
    assert_eq!(en.params.len(), de.params.len());
    assert_eq!(en.outputs.len(), de.outputs.len());
}

#[test]
fn the_state_view_has_the_fields_the_page_reads() {
    let (p, notices) = parse_query("F=1e9");
    let state = compute(&p).unwrap().state;
    let view = StateView::new(&p, &state, &notices, "curves".into(), None, &ENGLISH);
    let json = serde_json::to_value(&view).unwrap();
    let keys: Vec<&str> = json
        .as_object()
        .unwrap()
        .keys()
        .map(|k| k.as_str())
        .collect();
    let mut expected = vec![
        "params",
        "outputs",
        "readouts",
        "spoken",
        "query",
        "notices",
        "curves_key",
        "unloading_key",
        "webgl",
        "webgl_error",
        "ui",
        "imported",
    ];
    let mut sorted = keys.clone();
    sorted.sort_unstable();
    expected.sort_unstable();
    assert_eq!(sorted, expected);
    // The notice crosses with its string code, the warnings with their English flag.
    assert_eq!(json["notices"][0]["code"], "out_of_range");
    assert_eq!(json["notices"][0]["key"], "F");
    assert_eq!(json["outputs"]["warnings"][0]["flag"], "⚠ outside validity");
    assert_eq!(
        json["outputs"]["warnings"][0]["page_flag"],
        "⚠ outside validity"
    );
    assert!(json["outputs"]["warnings"][0]["template"]
        .as_str()
        .unwrap()
        .contains("{ratio_pct}"));
    assert_eq!(json["params"]["shape"], "sphere");
    assert_eq!(json["query"], p.to_query());
    // What applies, as the page reads it (tests/views_applies.rs checks the choices).
    assert_eq!(json["ui"]["batch_panel"], false);
    assert_eq!(json["ui"]["not_used"]["batch"], "shape");
    assert_eq!(json["ui"]["play"]["ready"]["id"], "ui.play_ready");
    assert!(json["ui"]["topics"]
        .as_array()
        .unwrap()
        .contains(&"yield".into()));
}

#[test]
fn a_readout_that_is_zero_to_the_scale_of_its_quantity_reads_0() {
    use tablet_crushing_lab::views::readable::ZERO_TO_SCALE;
    // At F = 0 and after unloading, the PDE's contact radius and coefficients carry round-off
    // (2.2e-16 mm, 9.9e-32 mm); no readout may show it, and the API's outputs keep it.
    let mut noisy_outputs = 0;
    for q in [
        "F=0",
        "F=0&unload=5",
        "preset=kostrolith-sphere&F=0&unload=3.44",
        "shape=cylinder&F=0",
        "shape=biconvex&F=0",
        "preset=mcc-typical&test=diametral&F=0",
    ] {
        let (p, _) = parse_query(q);
        let out = compute(&p).unwrap();
        let s = &out.state;
        let size_mm = s.initial_volume_mm3.cbrt();
        let all = readouts(s, &ENGLISH);
        for r in &all {
            if let Out::Number(v) = r.value {
                let tiny = v != 0.0 && v.abs() < 1e-9 * size_mm;
                assert!(!tiny, "{q}: {} reads {v:e}", r.key);
            }
        }
        let pde = tablet_crushing_lab::report::OUTPUTS
            .iter()
            .find(|o| o.key() == "pde_contact_radius_mm")
            .unwrap();
        if let Out::Number(v) = (pde.value)(s) {
            if v != 0.0 && v.abs() < ZERO_TO_SCALE * size_mm {
                noisy_outputs += 1;
            }
        }
    }
    assert!(noisy_outputs > 0, "the outputs keep the exact values");
    // A small but real reading stays: the Hertz approach at 1 µN.
    let (p, _) = parse_query("F=0.000001");
    let s = compute(&p).unwrap().state;
    let all = readouts(&s, &ENGLISH);
    assert_eq!(
        readout(&all, "displacement_mm").value,
        Out::Number(s.displacement_mm)
    );
    assert!(s.displacement_mm > 0.0);
}

#[test]
fn the_charts_force_axis_is_the_sliders_range() {
    use tablet_crushing_lab::views::CurvesView;
    for q in [
        "preset=kostrolith-sphere",
        "preset=mcc-typical&test=diametral",
        "shape=cylinder",
    ] {
        let (p, _) = parse_query(q);
        let out = compute(&p).unwrap();
        let view = CurvesView::new(&p, &out.curves, None, &ENGLISH);
        assert_eq!(view.force_range_n, out.state.force_max_n, "{q}");
        let last = *out.curves.force_n.last().unwrap();
        assert!(
            last <= view.force_range_n,
            "{q}: the curves are inside the axis"
        );
        if let Some(f_b) = out.state.breaking_force_n {
            // Just past F_b: the breaking marker stands inside the chart.
            assert!(
                view.force_range_n > f_b && view.force_range_n <= 1.65 * f_b,
                "{q}"
            );
        }
    }
}
