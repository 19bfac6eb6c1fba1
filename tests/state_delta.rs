//! What a change sends to the page (issue 20): the state, of its `ui` only the fields that differ
//! from the `ui` last sent (`AppliesSince`), not the schema-like parts again when only the force
//! moves.

use serde_json::Value;
use tablet_crushing_lab::i18n::ENGLISH;
use tablet_crushing_lab::session::Session;
use tablet_crushing_lab::views::applies::{applies, Applies, AppliesSince};

fn ui_of(s: &Session) -> Applies {
    applies(s.params(), s.state(), &ENGLISH)
}

/// The JSON of `now` as sent after `sent`.
fn since(now: &Applies, sent: Option<&Applies>) -> serde_json::Map<String, Value> {
    let view = AppliesSince {
        now: now.clone(),
        sent,
    };
    match serde_json::to_value(&view).unwrap() {
        Value::Object(m) => m,
        other => panic!("not an object: {other}"),
    }
}

fn update(s: &mut Session, key: &str, value: &str) {
    s.update(&[(key.to_string(), value.to_string())], Vec::new());
}

#[test]
fn without_a_ui_sent_the_whole_ui_is_sent_as_derived() {
    // Every field of Applies, in its order: the field list of AppliesSince is complete.
    for query in [
        "",
        "shape=cylinder",
        "test=diametral&batch=10",
        "unload=5&F=1",
    ] {
        let s = Session::open(query);
        let ui = ui_of(&s);
        assert_eq!(
            Value::Object(since(&ui, None)),
            serde_json::to_value(&ui).unwrap(),
            "{query}"
        );
        let keys: Vec<String> = since(&ui, None).keys().cloned().collect();
        let derived: Vec<String> = match serde_json::to_value(&ui).unwrap() {
            Value::Object(m) => m.keys().cloned().collect(),
            _ => unreachable!(),
        };
        assert_eq!(keys, derived);
    }
    // The state's own JSON, as `Lab.state()` gives it, has the whole `ui`.
    let s = Session::open("");
    let view = s.view(&ENGLISH);
    let state = serde_json::to_value(&view).unwrap();
    assert_eq!(state["ui"], serde_json::to_value(ui_of(&s)).unwrap());
}

#[test]
fn a_change_of_the_force_sends_only_the_fields_of_ui_it_changes() {
    let mut s = Session::open("");
    let first = ui_of(&s);
    assert!(
        since(&first, Some(&first)).is_empty(),
        "nothing changed, nothing sent"
    );

    let f = s.params().force_n;
    update(&mut s, "F", &(f * 0.7).to_string());
    let after_force = ui_of(&s);
    let sent = since(&after_force, Some(&first));
    assert!(
        sent.contains_key("play"),
        "Play's default maximum is the force: {:?}",
        sent.keys()
    );
    for part in [
        "screens",
        "not_used",
        "topics",
        "pin",
        "law",
        "convention",
        "batch_panel",
        "batch_csv",
    ] {
        assert!(
            !sent.contains_key(part),
            "{part} sent again: {:?}",
            sent.keys()
        );
    }

    // Another shape: what applies changes, and is sent.
    update(&mut s, "shape", "cylinder");
    let after_shape = since(&ui_of(&s), Some(&after_force));
    for part in ["not_used", "model_line"] {
        assert!(
            after_shape.contains_key(part),
            "{part} not sent: {:?}",
            after_shape.keys()
        );
    }
}

/// The params as a state sends them after `sent`.
fn params_since(s: &Session, sent: Option<&tablet_crushing_lab::params::Params>) -> Value {
    serde_json::to_value(tablet_crushing_lab::views::state::ParamsView(
        s.params(),
        sent,
        &tablet_crushing_lab::views::NOTHING_HIDDEN,
    ))
    .unwrap()
}

#[test]
fn a_change_sends_only_the_params_that_differ_and_the_page_can_merge_them() {
    let mut s = Session::open("preset=lactose-cylinder-5mm&F=12");
    let full = params_since(&s, None);
    let Value::Object(full) = full else {
        panic!("not an object")
    };
    assert_eq!(
        full.len(),
        tablet_crushing_lab::params::PARAMS.len(),
        "no params sent: all of them"
    );
    let sent = s.params().clone();
    assert_eq!(
        params_since(&s, Some(&sent)),
        serde_json::json!({}),
        "nothing changed: nothing sent"
    );
    update(&mut s, "F", "30");
    assert_eq!(
        params_since(&s, Some(&sent)),
        serde_json::json!({ "F": 30.0 })
    );
    // A preset changes several: each is sent, and merged over what the page has they give the
    // whole params exactly.
    update(&mut s, "preset", "mcc-typical");
    let Value::Object(delta) = params_since(&s, Some(&sent)) else {
        panic!("not an object")
    };
    assert!(delta.len() > 1 && delta.contains_key("preset"), "{delta:?}");
    let mut merged = full.clone();
    merged.extend(delta);
    assert_eq!(Value::Object(merged), params_since(&s, None));
}
