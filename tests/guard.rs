//! The one guard of a link's promises (issue 31, src/session/guard.rs): `lock=` holds on every
//! path a value comes in by (the page's inputs, a file, a crush, the batch, Reset), the host may
//! set a locked key and it then holds there; nothing hidden reaches the page's state; a batch
//! belongs to the tablets it tested.

use tablet_crushing_lab::export::CsvStyle;
use tablet_crushing_lab::i18n::ENGLISH;
use tablet_crushing_lab::session::{Session, Source};
use tablet_crushing_lab::text::NoticeCode;

/// The shipped mystery-tablet exercise's lab (www/exercises/mystery-tablet.json).
const MYSTERY: &str =
    "preset=custom&shape=sphere&E=2345&nu=0.3&sy=67.8&r=0.7&F=0.2&hide=E,sy&lock=E,nu,sy,r";

fn pairs(list: &[(&str, &str)]) -> Vec<(String, String)> {
    list.iter()
        .map(|(k, v)| (k.to_string(), v.to_string()))
        .collect()
}

fn codes(s: &Session) -> Vec<&'static str> {
    s.notices().iter().map(|n| n.code.id()).collect()
}

#[test]
fn the_page_cannot_change_a_locked_key_nor_what_would_change_it() {
    let mut s = Session::open(MYSTERY);
    for (key, value) in [
        ("E", "1000"),
        ("preset", "kostrolith-sphere"),
        ("shape", "cylinder"),
    ] {
        s.update(&pairs(&[(key, value)]), Vec::new());
        assert_eq!(s.params().youngs_modulus_mpa, 2345.0, "{key}");
        assert_eq!(s.params().shape.id(), "sphere", "{key}");
        assert!(
            codes(&s).iter().any(|c| c.starts_with("locked")),
            "{key}: {:?}",
            codes(&s)
        );
    }
    // What is not locked changes, the locked keys stay.
    s.update(&pairs(&[("F", "0.05"), ("E", "9")]), Vec::new());
    assert_eq!(s.params().force_n, 0.05);
    assert_eq!(s.params().youngs_modulus_mpa, 2345.0);
    assert_eq!(codes(&s), ["locked"]);
}

#[test]
fn a_crush_moves_a_locked_force_and_comes_back_to_it() {
    let mut s = Session::open("preset=kostrolith-sphere&F=3&lock=F");
    s.update(&pairs(&[("F", "1")]), Vec::new());
    assert_eq!(s.params().force_n, 3.0, "the page may not");
    // A crush runs to the author's force whatever maximum the page gives.
    assert!(s.crush(20.0, 80.0, 100.0));
    assert_eq!(s.params().force_n, 1.5);
    assert!(s.crush(60.0, 80.0, 100.0));
    assert_eq!((s.params().force_n, s.params().unload_from_n), (1.5, 3.0));
    s.restore_locked();
    assert_eq!((s.params().force_n, s.params().unload_from_n), (3.0, 0.0));
    // Without a lock, the page's maximum.
    let mut free = Session::open("preset=kostrolith-sphere&F=3");
    assert!(free.crush(40.0, 80.0, 5.0));
    assert_eq!(free.params().force_n, 5.0);
    assert!(!free.crush(10.0, 80.0, 0.0), "no crush to 0 N");
}

#[test]
fn the_host_may_set_a_locked_key_and_it_then_holds_there_even_after_reset() {
    let mut s = Session::open(MYSTERY);
    s.update_from(Source::Host, &pairs(&[("E", "3000")]), Vec::new());
    assert_eq!(s.params().youngs_modulus_mpa, 3000.0);
    s.update(&pairs(&[("E", "2345")]), Vec::new());
    assert_eq!(s.params().youngs_modulus_mpa, 3000.0, "held at the host's");
    s.update(&pairs(&[("F", "0.01")]), Vec::new());
    s.reset();
    assert_eq!(
        s.params().youngs_modulus_mpa,
        3000.0,
        "Reset keeps the host's"
    );
    assert_eq!(s.params().force_n, 0.2, "the state the host set");
}

#[test]
fn a_file_that_would_change_a_locked_key_is_refused_and_nothing_changes() {
    // The page's own curves of a cylinder, as "OBJ: boundary curves" writes them.
    let cylinder = Session::open("shape=cylinder&preset=mcc-typical&F=0");
    let text = cylinder.export_curves_obj();
    let mut s = Session::open(MYSTERY);
    let before = s.params().clone();
    s.open_curves(&text, "cylinder.obj", text.len());
    assert_eq!(s.params(), &before);
    assert!(s.imported().is_none());
    assert_eq!(codes(&s), ["import_locked"]);
    // Any file: a shape shown from a file would replace the locked tablet.
    let mut l = Session::open("preset=kostrolith-sphere&lock=r");
    l.open_curves("v 0 0 0\n", "x.obj", 8);
    assert_eq!(codes(&l), ["import_locked"]);
    // Not locked: the file opens (a recognised cylinder sets its values).
    let mut open = Session::open("preset=kostrolith-sphere&lock=F");
    open.open_curves(&text, "cylinder.obj", text.len());
    assert!(
        codes(&open).contains(&"import_locked"),
        "F is locked and the file sets F = 0: {:?}",
        codes(&open)
    );
    let mut free = Session::open("preset=kostrolith-sphere");
    free.open_curves(&text, "cylinder.obj", text.len());
    assert_eq!(free.params().shape.id(), "cylinder");
}

#[test]
fn nothing_hidden_is_in_the_state_the_page_gets() {
    let s = Session::open(MYSTERY);
    let json = serde_json::to_string(&s.view(&ENGLISH)).unwrap();
    for hidden in ["2345", "67.8"] {
        assert!(!json.contains(hidden), "{hidden} in {json}");
    }
    let view = serde_json::to_value(s.view(&ENGLISH)).unwrap();
    assert!(view["params"]["E"].is_null() && view["params"]["sy"].is_null());
    assert_eq!(view["params"]["nu"], 0.3, "what is only locked is shown");
    assert!(!view["query"].as_str().unwrap().contains("E="));
    // The exports leave it out too.
    let mut s = s;
    let csv = s.export_csv_styled(CsvStyle::default());
    let numbers = csv
        .split(|c: char| !(c.is_ascii_digit() || c == '.'))
        .filter_map(|t| t.parse::<f64>().ok());
    for x in numbers {
        assert!(x != 2345.0 && x != 67.8, "{x} in {csv}");
    }
}

#[test]
fn a_hidden_breaking_force_is_in_no_limit_nor_in_plays_default() {
    let q = "shape=cylinder&test=diametral&preset=mcc-typical";
    let open = Session::open(q);
    let fb = open.state().breaking_force_n.unwrap();
    let s = Session::open(&format!("{q}&hide=breaking_force_n"));
    let view = serde_json::to_value(s.view(&ENGLISH)).unwrap();
    // The limit is twice F_b rounded up to a readable number: not F_b's digits.
    let limit = view["outputs"]["force_limit_n"].as_f64().unwrap();
    assert!(limit >= 2.0 * fb && limit <= 3.0 * fb, "{limit} for {fb}");
    let max = view["ui"]["play"]["default_max_force_n"].as_f64().unwrap();
    assert!(max > fb, "it still breaks");
    assert_eq!(max, view["outputs"]["force_max_n"].as_f64().unwrap());
    let text = view.to_string();
    for v in [fb, 2.0 * fb] {
        assert!(!text.contains(&format!("{v:.4}")), "{v} in {text}");
    }
}

#[test]
fn a_batch_is_cleared_when_its_tablets_change_and_a_picked_tablet_is_said() {
    let mut s = Session::open("shape=cylinder&test=diametral&preset=mcc-typical&ts=4");
    for i in 1..=10 {
        assert!(s.test_tablet(10, i, 1.0));
    }
    assert_eq!((s.params().batch, s.params().tablet), (10, 10));
    let view = s.view(&ENGLISH);
    let line = view
        .ui
        .now
        .batch_tablet
        .as_ref()
        .expect("the tablet is said");
    assert!(line.render().contains("tablet 10"), "{}", line.render());
    // Another shape: the batch is of the cylinders, cleared, saying so; the capsule breaks at
    // the strength the page shows.
    s.update(&pairs(&[("shape", "capsule")]), Vec::new());
    assert_eq!((s.params().batch, s.params().tablet), (0, 0));
    assert!(
        codes(&s).contains(&NoticeCode::BatchCleared.id()),
        "{:?}",
        codes(&s)
    );
    assert_eq!(s.state().tablet_strength_mpa, Some(4.0));
    // A change that does not make the tablets (the force, the mesh) keeps the batch.
    let mut k = Session::open("shape=cylinder&test=diametral&preset=mcc-typical&batch=10");
    k.update(&pairs(&[("res", "12"), ("F", "3")]), Vec::new());
    assert_eq!(k.params().batch, 10);
}
