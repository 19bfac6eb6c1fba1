//! What applies to a state (src/views/applies.rs): the shell shows these and derives none of them.

use std::collections::BTreeMap;

use tablet_crushing_lab::i18n::{Catalogue, UI_TEXTS};
use tablet_crushing_lab::model::compute_state;
use tablet_crushing_lab::params::{parse_query, spec, PARAMS};
use tablet_crushing_lab::views::applies::{applies, lock_implies, Applies, NotUsed};

fn of(query: &str, catalogue: &Catalogue) -> Applies {
    let (p, _) = parse_query(query);
    let (state, _) = compute_state(&p).expect("state");
    applies(&p, &state, catalogue)
}

fn english(query: &str) -> Applies {
    of(query, &Catalogue::default())
}

fn german() -> Catalogue {
    let path = format!("{}/www/i18n/de.json", env!("CARGO_MANIFEST_DIR"));
    let texts: BTreeMap<String, String> =
        serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap();
    Catalogue::new(texts)
}

#[test]
fn a_sphere_has_no_batch_panel_whatever_its_test_says() {
    // A sphere is loaded axially: test=diametral does not apply to it, nor does the batch.
    let a = english("shape=sphere&test=diametral&batch=10");
    assert!(!a.batch_panel && !a.batch_csv);
    assert!(!a.play.loads_only);
    assert_eq!(a.not_used.get("test"), Some(&NotUsed::Shape));
    assert_eq!(a.not_used.get("batch"), Some(&NotUsed::Shape));
    assert_eq!(a.not_used.get("law"), None);
    let d = english("shape=cylinder&test=diametral&batch=10");
    assert!(d.batch_panel && d.batch_csv && d.play.loads_only);
    assert_eq!(d.not_used.get("batch"), None);
    assert_eq!(d.not_used.get("fric"), Some(&NotUsed::Test));
}

#[test]
fn an_axial_cylinder_has_no_batch_csv() {
    let a = english("shape=cylinder&batch=3");
    assert!(!a.batch_panel, "the batch panel is the diametral test's");
    assert!(!a.batch_csv, "no batch computed in the axial test");
    assert_eq!(a.not_used.get("batch"), Some(&NotUsed::Test));
    let (p, _) = parse_query("shape=cylinder&batch=3");
    assert!(compute_state(&p).unwrap().0.batch.is_none());
}

#[test]
fn a_biconvex_tablet_has_its_own_law_and_end_of_play() {
    let cylinder = english("shape=cylinder");
    assert_eq!(cylinder.law.render(), "Eq. 1");
    assert_eq!(cylinder.play.end.id, "ui.play_unloaded_cylinder");
    let biconvex = english("shape=biconvex");
    assert_ne!(biconvex.law.render(), "Eq. 1");
    assert_eq!(
        biconvex.law.render(),
        "crown as a sphere, Corrected Eq. 5 (continuous)"
    );
    assert_ne!(biconvex.play.end.id, cylinder.play.end.id);
    assert!(!biconvex.play.end.render().contains("cylinder law"));
    assert_eq!(biconvex.model_line.id, "ui.yield_point");
    assert!(
        biconvex.energy_line.is_none(),
        "no unloading law for a crown"
    );
    let diametral = english("shape=biconvex&test=diametral");
    assert_eq!(diametral.law.render(), "diametral, Pitt et al.");
    assert_eq!(diametral.model_line.id, "ui.model_diametral_biconvex");
    assert!(diametral.topics.contains(&"pitt") && diametral.topics.contains(&"breaking"));
    assert!(!diametral.topics.contains(&"pde"));
    assert_eq!(english("shape=cylinder").model_line.id, "ui.cylinder_law");
    let sphere = english("F=0&unload=5");
    assert_eq!(sphere.play.end.id, "ui.play_unloaded_sphere");
    assert_eq!(sphere.energy_line.as_ref().unwrap().id, "ui.energy_loop");
    assert!(sphere.topics.contains(&"unloading") && !sphere.topics.contains(&"hertz"));
}

#[test]
fn plays_default_maximum_is_the_breaking_force_rounded_up() {
    let (p, _) = parse_query("shape=cylinder&test=diametral");
    let (s, _) = compute_state(&p).unwrap();
    let fb = s.breaking_force_n.unwrap();
    let a = english("shape=cylinder&test=diametral");
    // Rounded up to 4 significant digits: at or above F_b, less than one unit of the 4th digit.
    let unit = 10f64.powi(fb.log10().floor() as i32 - 3);
    assert!(a.play.default_max_force_n >= fb && a.play.default_max_force_n - fb < unit);
    assert_eq!(a.play.end.id, "ui.play_holds");
    assert_eq!(a.play.ready.id, "ui.play_ready_diametral");
    // An axial test goes to the current force.
    let axial = english("shape=cylinder&F=2.5");
    assert_eq!(axial.play.default_max_force_n, 2.5);
    assert_eq!(axial.play.ready.id, "ui.play_ready");
    let broken = english(&format!("shape=cylinder&test=diametral&F={}", fb * 1.5));
    assert!(broken.play.end.render().starts_with("Broken at "));
}

#[test]
fn a_locked_crush_goes_to_the_authors_force_and_none_at_0() {
    // lock=F: the crush's maximum is the force the link sets, not a typed one.
    assert_eq!(english("F=2.5").play.locked_max_force_n, Some(2.5));
    // An unloaded state's author crushed to `unload`: that is the maximum.
    assert_eq!(english("F=1&unload=3").play.locked_max_force_n, Some(3.0));
    // F = 0: nothing to crush, Play is off.
    assert_eq!(english("F=0").play.locked_max_force_n, None);
    // A diametral test crushes to the author's force as well (it may stop short of F_b).
    let (p, _) = parse_query("shape=cylinder&test=diametral");
    let (s, _) = compute_state(&p).unwrap();
    let fb = s.breaking_force_n.unwrap();
    let broken = english(&format!("shape=cylinder&test=diametral&F={}", fb * 1.5));
    assert_eq!(broken.play.locked_max_force_n, Some(fb * 1.5));
    assert!(broken.play.end.render().starts_with("Broken at "));
}

#[test]
fn band_is_no_material_value_of_the_lock_groups() {
    let preset = lock_implies(spec("preset").unwrap());
    assert!(!preset.contains(&"band"), "{preset:?}");
    for key in ["shape", "E", "nu", "sy", "r", "h", "ts"] {
        assert!(preset.contains(&key), "{key} in {preset:?}");
    }
    assert!(lock_implies(spec("band").unwrap()).is_empty());
    assert_eq!(lock_implies(spec("E").unwrap()), ["preset", "shape"]);
    assert_eq!(lock_implies(spec("shape").unwrap()), ["preset"]);
    assert_eq!(lock_implies(spec("F").unwrap()), ["unload"]);
    assert_eq!(lock_implies(spec("unload").unwrap()), ["F"]);
    // Each implied key is a row of the table.
    for s in PARAMS {
        for k in lock_implies(s) {
            assert!(spec(k).is_some() && k != s.key, "{} → {k}", s.key);
        }
    }
}

#[test]
fn a_pinned_curve_is_named_by_its_preset_or_material_and_its_convention_by_its_label() {
    // The yield convention by its choice label, not its id ("paper").
    let paper = english("yield=paper");
    assert_eq!(paper.law.render(), "Eq. 5 as printed (paper)");
    assert_eq!(paper.pin.render(), "Kostrolith sphere (r 0.7 mm)");
    assert_eq!(paper.convention.id, "ui.explain_convention_paper");
    assert_eq!(paper.convention.render(), "paper: Eq. 5 as printed");
    let continuous = english("");
    assert_eq!(continuous.law.render(), "Corrected Eq. 5 (continuous)");
    assert_eq!(continuous.convention.id, "ui.explain_convention_continuous");
    // A material value off its preset: the custom material, by shape and E (4 digits).
    let custom = english("shape=cylinder&E=1234.5678");
    assert_eq!(custom.pin.id, "ui.pin_custom");
    assert_eq!(custom.pin.render(), "custom cylinder, E 1235 MPa");
    // In German: the German labels.
    let de = german();
    assert_eq!(
        of("yield=paper", &de).law.render(),
        "Gl. 5 wie gedruckt (Artikel)"
    );
    assert_eq!(of("", &de).pin.render(), "Kostrolith-Kugel (r 0,7 mm)");
    assert_eq!(
        of("shape=cylinder&E=1234.5678", &de).pin.render(),
        "eigene zylinder, E 1235 MPa"
    );
}

#[test]
fn the_texts_are_in_the_catalogues_language() {
    let de = german();
    let a = of("shape=biconvex&test=diametral", &de);
    assert_eq!(
        a.model_line.template,
        de.get("ui.model_diametral_biconvex", "")
    );
    assert!(
        a.model_line.render().starts_with("Diametrale Druckprüfung"),
        "{}",
        a.model_line.render()
    );
    assert_eq!(a.law.render(), "diametral, Pitt u. a.");
    assert_eq!(
        a.play.ready.render(),
        "Bereit: belastet über den Durchmesser von 0 bis zur Maximalkraft."
    );
    let s = of("shape=cylinder", &de);
    assert_eq!(s.law.render(), "Gl. 1");
    // Every text the views can choose has its English in UI_TEXTS.
    let queries = [
        "",
        "F=0&unload=5",
        "shape=cylinder",
        "shape=biconvex",
        "shape=biconvex&test=diametral",
        "shape=cylinder&test=diametral&F=1000",
    ];
    for q in queries {
        let a = english(q);
        let texts = [
            &a.play.ready,
            &a.play.end,
            &a.pin,
            &a.law,
            &a.convention,
            &a.model_line,
        ];
        for t in texts.into_iter().chain(a.energy_line.as_ref()) {
            assert!(
                UI_TEXTS
                    .iter()
                    .any(|(id, en)| *id == t.id && *en == t.template),
                "{}",
                t.id
            );
        }
    }
}

#[test]
fn plays_default_follows_the_material_and_the_test() {
    // The basis changes with the material or the test, not with the force (a crush moves it).
    let sphere = english("preset=kostrolith-sphere");
    let same = english("preset=kostrolith-sphere&F=1");
    assert_eq!(sphere.play.basis, same.play.basis);
    let mcc = english("preset=mcc-typical&test=diametral");
    assert_ne!(mcc.play.basis, sphere.play.basis);
    assert_ne!(mcc.play.basis, english("preset=mcc-typical").play.basis);
    assert_ne!(
        mcc.play.basis,
        english("preset=mcc-typical&test=diametral&E=900")
            .play
            .basis
    );
    // MCC diametral: the default breaks the tablet (the sphere's 3.44 N did not).
    let (p, _) = parse_query("preset=mcc-typical&test=diametral");
    let fb = p.breaking_force_n().unwrap();
    assert!(
        mcc.play.default_max_force_n >= fb,
        "{} < {fb}",
        mcc.play.default_max_force_n
    );
    assert!(sphere.play.default_max_force_n < fb);
}

#[test]
fn an_elongated_tablet_has_the_batch_no_test_menu_and_its_own_texts() {
    use tablet_crushing_lab::views::screens::Screen;
    for shape in ["capsule", "oval"] {
        let a = english(&format!("shape={shape}&batch=10"));
        // The breaking test's panel and its CSV, as for a round tablet; Play only loads.
        assert!(a.batch_panel && a.batch_csv && a.play.loads_only, "{shape}");
        // No test menu (no axial law), and the elongated key applies.
        assert_eq!(a.not_used.get("test"), Some(&NotUsed::Shape), "{shape}");
        for key in ["L", "band", "h", "ts", "batch"] {
            assert_eq!(a.not_used.get(key), None, "{shape}: {key}");
        }
        assert!(a.model_line.render().contains("Pitt & Heasley"), "{shape}");
        assert!(a.model_line.render().contains("axial contact"), "{shape}");
        assert_eq!(a.law.id, "ui.pin_law_diametral_elongated");
        assert!(a.topics.contains(&"elongated") && a.topics.contains(&"breaking"));
        assert!(!a.topics.contains(&"line") && !a.topics.contains(&"pitt"));
        // It belongs on the breaking test; the crush would take the round tablet instead.
        assert_eq!(a.screens.home, "breaking");
        assert_eq!(a.screens.entry[0], "shape=cylinder&test=axial");
    }
    // L is not a round tablet's key.
    assert_eq!(
        english("shape=biconvex&test=diametral").not_used.get("L"),
        Some(&NotUsed::Shape)
    );
    let ids = |s: Screen| s.choices().shape;
    assert!(!ids(Screen::Crush).contains(&"capsule") && !ids(Screen::Crush).contains(&"oval"));
    assert!(ids(Screen::Breaking).contains(&"capsule") && ids(Screen::Breaking).contains(&"oval"));
    assert!(!ids(Screen::Breaking).contains(&"sphere"));
}

/// `ui.charts` says what the curves hold: the charts are shown exactly where one of their series
/// has a point, for every shape in either test (an elongated tablet's curves are all empty: no
/// law gives its approach or contact width).
#[test]
fn the_charts_are_shown_exactly_where_their_curves_have_points() {
    use tablet_crushing_lab::session::Session;
    use tablet_crushing_lab::views::charts;
    for shape in ["sphere", "cylinder", "biconvex", "capsule", "oval"] {
        for test in ["axial", "diametral"] {
            let query = format!("shape={shape}&test={test}");
            let mut s = Session::open(&query);
            let shown = s.view(&Catalogue::default()).ui.now.charts;
            let (p, curves, _) = s.curves_with_hide();
            let drawn = charts(p.shape, p.yield_convention, p.effective_test())
                .iter()
                .flat_map(|c| c.series.iter())
                .any(|series| {
                    curves.columns().iter().any(|(name, column)| {
                        *name == series.curve && column.iter().any(|v| v.is_finite())
                    })
                });
            assert_eq!(shown, drawn, "{query}");
        }
    }
}
