//! `hide=` (issue 21): which names it resolves, the notice of an unknown one, and what a state,
//! its curves and its CSV exports leave out: nothing of a hidden value reaches the page (the host
//! page gets the values by the message API, `Lab.values`).

use tablet_crushing_lab::i18n::ENGLISH;
use tablet_crushing_lab::report::Out;
use tablet_crushing_lab::session::Session;
use tablet_crushing_lab::views::{CurvesView, Hide, SpokenPart};

const MYSTERY: &str = "preset=custom&E=2345&sy=67.8&F=1&hide=E,sy&lock=E,nu,sy,r";

#[test]
fn names_resolve_to_outputs_and_params_and_unknown_ones_are_noticed() {
    let hide = Hide::parse(" yield_force_n, E ,,sy,nonsense,E,yield_force");
    // The plastic onset is the yield force in the continuous convention: hidden with it.
    assert_eq!(hide.outputs, vec!["yield_force_n", "plastic_onset_force_n"]);
    assert_eq!(hide.params, vec!["E", "sy"]);
    // The CSV name is not the API key: unknown (the link names outputs as state.outputs does).
    assert_eq!(hide.unknown, vec!["nonsense", "yield_force"]);
    let notices = hide.notices();
    assert_eq!(notices.len(), 2);
    assert_eq!(notices[0].key, "hide");
    assert_eq!(notices[0].code.id(), "hide_unknown");
    assert!(
        notices[0].message.contains("\"nonsense\""),
        "{}",
        notices[0].message
    );
    assert!(Hide::parse("").is_empty());
    assert_eq!(
        Hide::from_query("?F=2&hide=E&hide=displacement_mm"),
        Hide::parse("E,displacement_mm")
    );
}

#[test]
fn the_query_line_loses_the_hidden_pairs_only() {
    let hide = Hide::parse("E,sy");
    assert_eq!(
        hide.strip_query("preset=custom&E=2345&nu=0.3&sy=67.8"),
        "preset=custom&nu=0.3"
    );
    assert_eq!(Hide::default().strip_query("E=1&sy=2"), "E=1&sy=2");
}

#[test]
fn a_state_view_hides_readouts_spoken_parts_and_the_values_themselves() {
    let s = Session::open("preset=kostrolith-sphere&F=12&hide=yield_force_n,displacement_mm");
    let view = s.view(&ENGLISH);
    let y = view
        .readouts
        .iter()
        .find(|r| r.key == "yield_force_n")
        .unwrap();
    assert!(y.hidden);
    assert!(matches!(y.value, Out::Missing));
    let r = view
        .readouts
        .iter()
        .find(|r| r.key == "contact_radius_mm")
        .unwrap();
    assert!(!r.hidden && matches!(r.value, Out::Number(_)));
    assert!(!view
        .spoken
        .iter()
        .any(|p| matches!(p, SpokenPart::Number { key, .. } if *key == "displacement_mm")));
    // Nothing of the value reaches the page (issue 31): the host gets it (Lab.values).
    let json = serde_json::to_value(&view).unwrap();
    assert!(json["outputs"]["yield_force_n"].is_null());
    assert!(json["outputs"]["plastic_onset_force_n"].is_null());
    assert!(json["outputs"]["contact_radius_mm"].as_f64().unwrap() > 0.0);
    assert!(s.state().yield_force_n.unwrap() > 0.0);
}

#[test]
fn curves_lose_the_hidden_series_and_columns() {
    let mut s = Session::open("preset=kostrolith-sphere&hide=displacement_mm");
    let params = s.params().clone();
    let hide = s.hide().clone();
    let view = CurvesView::new(&params, s.curves(), None, &ENGLISH).hiding(&hide);
    assert!(view.columns.iter().all(|(n, _)| *n != "displacement_mm"));
    assert!(view.columns.iter().any(|(n, _)| *n == "force_n"));
    let series: Vec<&str> = view
        .charts
        .iter()
        .flat_map(|c| c.series.iter().map(|x| x.curve))
        .collect();
    assert!(!series.contains(&"displacement_mm"), "{series:?}");
    assert!(series.contains(&"contact_radius_mm"));
}

#[test]
fn the_csv_of_a_mystery_tablet_says_neither_e_nor_sy() {
    let mut s = Session::open(MYSTERY);
    assert_eq!(s.params().youngs_modulus_mpa, 2345.0);
    let csv = s.export_csv();
    assert!(csv.contains("# param,nu,"), "the other parameters stay");
    for needle in ["# param,E,", "# param,sy,", "E=", "sy="] {
        assert!(!csv.contains(needle), "{needle} in the CSV");
    }
    // No field of the file is either value (digits inside a longer number are another number).
    let fields: Vec<&str> = csv.split([',', '\n', '&', '=']).collect();
    assert!(!fields.iter().any(|f| *f == "2345" || *f == "67.8"));
    // The same tablet without hide= says both (the test above can fail).
    let plain = Session::open("preset=custom&E=2345&sy=67.8&F=1").export_csv();
    assert!(plain.contains("# param,E,2345,") && plain.contains("sy=67.8"));
}

#[test]
fn the_csv_drops_a_hidden_output_row_and_column() {
    let mut s = Session::open("preset=kostrolith-sphere&F=3&hide=yield_force_n,height_mm");
    let csv = s.export_csv();
    assert!(!csv.contains("# output,yield_force,"));
    assert!(csv.contains("# output,contact_radius,"));
    assert!(csv.contains(
        "\nforce_N,displacement_mm,contact_radius_mm,pde_contact_radius_mm,hertz_displacement_mm\n"
    ));
}

#[test]
fn the_batch_csv_drops_hidden_breaking_forces() {
    let q = "shape=cylinder&test=diametral&batch=5&hide=breaking_force_n";
    let csv = Session::open(q).export_batch_csv().expect("a batch");
    assert!(!csv.contains("mean_breaking_force"));
    assert!(csv.contains("\ntablet,tensile_strength_MPa\n"), "{csv}");
    let plain = Session::open("shape=cylinder&test=diametral&batch=5")
        .export_batch_csv()
        .unwrap();
    assert!(plain.contains("mean_breaking_force"));
}

#[test]
fn the_batch_csv_drops_a_hidden_tensile_strength() {
    let q = "shape=cylinder&test=diametral&batch=5&hide=tensile_stress_mpa";
    let csv = Session::open(q).export_batch_csv().expect("a batch");
    assert!(!csv.contains("tensile_strength"), "{csv}");
    assert!(csv.contains("mean_breaking_force"));
    assert!(csv.contains("\ntablet,breaking_force_N\n"), "{csv}");
}

#[test]
fn a_parameter_and_the_output_of_its_value_hide_together() {
    // The force set is the force applied: hiding either leaves neither to read.
    let by_output = Hide::parse("force_n");
    assert!(by_output.param("F") && by_output.output("force_n"));
    let by_param = Hide::parse("unload");
    assert!(by_param.output("unload_from_n") && by_param.param("unload"));
    assert!(!Hide::parse("E").output("force_n"));
}

#[test]
fn the_breaking_force_and_the_force_a_tablet_broke_at_hide_together() {
    for list in [
        "breaking_force_n",
        "broken_at_n",
        "broken_at_n,breaking_force_n",
    ] {
        let h = Hide::parse(list);
        assert!(
            h.output("breaking_force_n") && h.output("broken_at_n"),
            "{list}"
        );
        // With the batch's figures of the forces (hide.rs DERIVED), each once.
        let mut unique = h.outputs.clone();
        unique.sort();
        unique.dedup();
        assert_eq!(unique.len(), h.outputs.len(), "{list}: each once");
        assert_eq!(h.outputs.len(), 7, "{list}: {:?}", h.outputs);
    }
    // A broken tablet's state hides both in its readouts.
    let s = Session::open("shape=cylinder&test=diametral&F=500&hide=broken_at_n");
    let view = s.view(&ENGLISH);
    for key in ["breaking_force_n", "broken_at_n"] {
        if let Some(r) = view.readouts.iter().find(|r| r.key == key) {
            assert!(r.hidden, "{key} shown");
        }
    }
    assert!(view
        .readouts
        .iter()
        .any(|r| r.key == "breaking_force_n" && r.hidden));
}

/// The state view's Play and energy sentences as the page renders them (English).
fn sentences(query: &str) -> (String, Option<String>) {
    let s = Session::open(query);
    let view = s.view(&ENGLISH);
    (
        view.ui.now.play.end.render(),
        view.ui.now.energy_line.as_ref().map(|t| t.render()),
    )
}

#[test]
fn the_sentences_of_play_and_the_energy_line_mask_a_hidden_output() {
    let q = "preset=kostrolith-sphere&F=8&unload=8";
    let (end, energy) = sentences(q);
    assert!(end.chars().any(|c| c.is_ascii_digit()), "{end}");
    assert!(energy.as_ref().unwrap().chars().any(|c| c.is_ascii_digit()));
    let (end, energy) = sentences(&format!("{q}&hide=displacement_mm"));
    assert!(!end.chars().any(|c| c.is_ascii_digit()), "{end}");
    assert!(
        energy.unwrap().chars().any(|c| c.is_ascii_digit()),
        "not said"
    );
    let (_, energy) = sentences(&format!("{q}&hide=energy_absorbed_nmm"));
    assert!(
        !energy.as_ref().unwrap().chars().any(|c| c.is_ascii_digit()),
        "{energy:?}"
    );
    // A diametral test's default maximum is not its breaking force rounded up.
    let d = "shape=cylinder&test=diametral&F=1";
    let at = |q: &str| {
        let s = Session::open(q);
        let v = s.view(&ENGLISH);
        (
            v.ui.now.play.default_max_force_n,
            s.state().breaking_force_n.unwrap(),
        )
    };
    let (max, fb) = at(d);
    assert!(max >= fb && max < fb * 1.01, "{max} {fb}");
    let (max, fb) = at(&format!("{d}&hide=breaking_force_n"));
    assert!(max > fb * 1.01, "{max} {fb}");
    let (end, _) = sentences(&format!("{d}&F=100000&hide=breaking_force_n"));
    assert!(!end.chars().any(|c| c.is_ascii_digit()), "{end}");
}

#[test]
fn an_output_row_knows_its_key_without_formatting_it() {
    use tablet_crushing_lab::report::OUTPUTS;
    for o in OUTPUTS {
        assert!(o.has_key(o.key()), "{}", o.key());
        assert!(!o.has_key(&format!("{}x", o.key())));
        assert_eq!(o.has_key(o.name), o.key() == o.name, "{}", o.name);
    }
}
