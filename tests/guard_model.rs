//! A model-based test of the session (issue 31): random sequences of what a page does (set a
//! value, type a bad one, the host's change, open or drop a file, test a tablet of a batch, play
//! a crush, Reset, enter a screen, open the page's own link) on a random link with random
//! `lock=` and `hide=` lists, with invariants after each step:
//!
//! - a locked key never changes but by the host (a crush may move a locked force; the next
//!   step that is not a crush has it back; a locked preset becomes the custom material where an
//!   unlocked material value changes, as no other preset loads);
//! - no hidden value, nor a number that follows it, is in what the session renders for the page
//!   (the state view, the curves, the CSV exports, the notices): checked by taint, against a twin
//!   session whose hidden values (and E, s_y, σ_t, which the hidden outputs follow) differ by
//!   1.23 %: a number of the view that equals a hidden value to 4 significant digits (8 where it
//!   is written to full precision) in both sessions, at the same place, says it;
//! - the outputs are those a fresh session computes from the params (no hidden state);
//! - with nothing hidden, the page's own link reopens the same params.
//!
//! Seeded: `GUARD_SEED` (default 31) and `GUARD_CASES` (default 48); a failure prints the link
//! and the shrunk sequence of actions.

use proptest::prelude::*;
use proptest::test_runner::{Config, RngSeed, TestRunner};
use serde_json::Value as Json;

use tablet_crushing_lab::export::CsvStyle;
use tablet_crushing_lab::i18n::ENGLISH;
use tablet_crushing_lab::params::{spec, Kind, Params, Value, PARAMS};
use tablet_crushing_lab::session::{Session, Source};
use tablet_crushing_lab::text::round_sig;
use tablet_crushing_lab::views::state::OutputsView;
use tablet_crushing_lab::views::{CurvesView, NOTHING_HIDDEN};

/// Links the sequences start from: every shape and test, a batch, a custom material.
const BASES: [&str; 7] = [
    "preset=kostrolith-sphere&F=3",
    "preset=custom&shape=sphere&E=2345.67&nu=0.3&sy=67.8123&r=0.7&F=0.2",
    "preset=mcc-typical&shape=cylinder&F=40",
    "preset=mcc-typical&shape=cylinder&test=diametral&ts=2.34567",
    "preset=mcc-typical&shape=cylinder&test=diametral&batch=10&seed=7&ts=1.87654",
    "shape=biconvex&preset=mcc-typical&test=diametral&F=30",
    "shape=capsule&preset=mcc-typical&test=diametral",
];

/// What a link may hide (each list as `hide=` writes it).
const HIDES: [&str; 11] = [
    "",
    "",
    "E",
    "E,sy",
    "ts",
    "breaking_force_n",
    "yield_force_n",
    "displacement_mm",
    "F",
    "tensile_stress_mpa",
    "contact_radius_mm",
];

/// What a link may lock.
const LOCKS: [&str; 8] = ["", "", "F", "E", "shape", "preset", "batch,seed", "r"];

/// A step of the page.
#[derive(Clone, Debug)]
enum Action {
    /// A control or the in-page API sets `key` to a value at `at` ∈ [0, 1] of its range.
    Set(&'static str, f64),
    /// A typed value that is no good value.
    Bad(&'static str, &'static str),
    /// The host page (the message API) sets `key`.
    Host(&'static str, f64),
    /// A file: the page's own curves of another tablet (recognised), or a shape only.
    File(bool),
    /// Tablet `i` of a batch of `n`, at fraction `t` of its ramp.
    Tablet(usize, usize, f64),
    /// A played crush at `position` of 80 to a maximum of `max` N.
    Crush(f64, f64),
    /// The end of a played crush: the locked keys back.
    CrushEnd,
    Reset,
    /// The entry change of screen `i` (Crush, Breaking test, Lab).
    Screen(usize),
}

fn keys() -> Vec<&'static str> {
    PARAMS
        .iter()
        .map(|s| s.key)
        .filter(|k| !["az", "el", "zoom"].contains(k))
        .collect()
}

fn action() -> impl Strategy<Value = Action> {
    let key = prop::sample::select(keys());
    prop_oneof![
        4 => (key.clone(), 0.0..1.0).prop_map(|(k, at)| Action::Set(k, at)),
        1 => (key.clone(), prop::sample::select(vec!["abc", "-3", "1e400", "1,5", "", "-0", "1e-320"]))
            .prop_map(|(k, v)| Action::Bad(k, v)),
        1 => (key, 0.0..1.0).prop_map(|(k, at)| Action::Host(k, at)),
        1 => any::<bool>().prop_map(Action::File),
        2 => (1usize..=10, 1usize..=10, prop::sample::select(vec![0.0, 0.5, 1.0]))
            .prop_map(|(n, i, t)| Action::Tablet(n, i.min(n), t)),
        2 => (0.0..80.0, prop::sample::select(vec![0.0, 2.0, 50.0, 500.0]))
            .prop_map(|(p, m)| Action::Crush(p, m)),
        1 => Just(Action::CrushEnd),
        1 => Just(Action::Reset),
        1 => (0usize..3).prop_map(Action::Screen),
    ]
}

/// A value at `at` of the row's range, as text: log rows log-uniformly, choices by index.
fn value_at(key: &str, at: f64) -> String {
    let s = spec(key).expect("a key of the table");
    match s.kind {
        Kind::Number {
            min,
            max,
            log,
            integer,
            ..
        } => {
            // The forces' rows are as wide as any material allows: a small part of them.
            let max = if s.force { max.min(200.0) } else { max };
            let v = if log && min > 0.0 {
                min * (max / min).powf(at)
            } else {
                min + at * (max - min)
            };
            let v = if integer { v.round() } else { round_sig(v, 7) };
            v.to_string()
        }
        Kind::Choice(choices) => {
            let i = ((at * choices.len() as f64) as usize).min(choices.len() - 1);
            choices[i].0.to_string()
        }
        Kind::Toggle => if at < 0.5 { "0" } else { "1" }.to_string(),
    }
}

/// The page's own curves of another tablet, and a shape only (an ellipse the lab does not make).
fn file(recognised: bool) -> String {
    if recognised {
        Session::open("shape=cylinder&preset=mcc-typical&r=4.321&h=2.5&F=0").export_curves_obj()
    } else {
        let text = Session::open("shape=cylinder&preset=mcc-typical&F=0").export_curves_obj();
        // Stretch x: no tablet of the lab's.
        text.lines()
            .map(|l| match l.strip_prefix("v ") {
                Some(rest) => {
                    let xyz: Vec<f64> = rest
                        .split_whitespace()
                        .map(|t| t.parse().unwrap())
                        .collect();
                    format!("v {} {} {}", 1.3 * xyz[0], xyz[1], xyz[2])
                }
                None => l.to_string(),
            })
            .collect::<Vec<_>>()
            .join("\n")
    }
}

fn pairs(key: &str, value: String) -> Vec<(String, String)> {
    vec![(key.to_string(), value)]
}

fn act(s: &mut Session, a: &Action) {
    match a {
        Action::Set(k, at) => s.update(&pairs(k, value_at(k, *at)), Vec::new()),
        Action::Bad(k, v) => s.update(&pairs(k, v.to_string()), Vec::new()),
        Action::Host(k, at) => {
            s.update_from(Source::Host, &pairs(k, value_at(k, *at)), Vec::new());
        }
        Action::File(recognised) => {
            let text = file(*recognised);
            s.open_curves(&text, "tablet.obj", text.len());
        }
        Action::Tablet(n, i, t) => {
            s.test_tablet(*n, *i, *t);
        }
        Action::Crush(p, max) => {
            s.crush(*p, 80.0, *max);
        }
        Action::CrushEnd => s.restore_locked(),
        Action::Reset => s.reset(),
        Action::Screen(i) => {
            let entry = s.view(&ENGLISH).ui.now.screens.entry[*i].clone();
            let list: Vec<(String, String)> = form_urlencoded::parse(entry.as_bytes())
                .map(|(k, v)| (k.into_owned(), v.into_owned()))
                .collect();
            s.update(&list, Vec::new());
        }
    }
}

/// Everything the session renders for the page, as one JSON tree: the state view, the curves as
/// the page gets them (columns and the rest), the unloading branch's columns, the CSV exports.
fn rendered(s: &mut Session) -> Json {
    let view = serde_json::to_value(s.view(&ENGLISH)).unwrap();
    s.curves();
    let notice = s.curves_notice().map(|n| n.message.clone());
    let (params, curves, hide) = s.curves_with_hide();
    let cv = CurvesView::new(params, curves, notice, &ENGLISH).hiding(hide);
    let columns: serde_json::Map<String, Json> = cv
        .columns
        .iter()
        .map(|(name, values)| (name.to_string(), serde_json::json!(values)))
        .collect();
    let curves_json = serde_json::to_value(&cv).unwrap();
    let csv = s.export_csv_styled(CsvStyle::default());
    let batch_csv = s.export_batch_csv_styled(CsvStyle::default());
    serde_json::json!({
        "view": view, "curves": curves_json, "columns": columns,
        "csv": csv, "batch_csv": batch_csv,
    })
}

/// The significant digits a number's text has (`0.0512` 3, `2345.67` 6, `1.5e-7` 2).
fn digits_of(text: &str) -> usize {
    let mantissa = text.split(['e', 'E']).next().unwrap_or("");
    mantissa
        .trim_start_matches(['0', '.'])
        .chars()
        .filter(char::is_ascii_digit)
        .count()
}

/// The numbers of a text, in order, with their significant digits (a decimal point, an
/// exponent).
fn numbers_in(text: &str) -> Vec<(f64, usize)> {
    let b = text.as_bytes();
    let mut out = Vec::new();
    let mut i = 0;
    while i < b.len() {
        if b[i].is_ascii_digit() {
            let start = i;
            while i < b.len() && (b[i].is_ascii_digit() || b[i] == b'.') {
                i += 1;
            }
            if i + 1 < b.len() && (b[i] == b'e' || b[i] == b'E') {
                let mut j = i + 1;
                if j < b.len() && (b[j] == b'-' || b[j] == b'+') {
                    j += 1;
                }
                if j < b.len() && b[j].is_ascii_digit() {
                    i = j;
                    while i < b.len() && b[i].is_ascii_digit() {
                        i += 1;
                    }
                }
            }
            if let Ok(v) = text[start..i].parse::<f64>() {
                out.push((v, digits_of(&text[start..i])));
            }
        } else {
            i += 1;
        }
    }
    out
}

/// Every number of a tree with its place (a text's numbers by their index in it) and its
/// significant digits as written.
fn leaves(j: &Json, path: String, out: &mut Vec<(String, (f64, usize))>) {
    match j {
        Json::Number(n) => {
            let v = n.as_f64().unwrap();
            out.push((path, (v, digits_of(&v.to_string()))));
        }
        Json::String(t) => {
            for (i, v) in numbers_in(t).into_iter().enumerate() {
                out.push((format!("{path}#{i}"), v));
            }
        }
        Json::Array(a) => {
            for (i, x) in a.iter().enumerate() {
                leaves(x, format!("{path}[{i}]"), out);
            }
        }
        Json::Object(o) => {
            for (k, x) in o {
                leaves(x, format!("{path}.{k}"), out);
            }
        }
        _ => {}
    }
}

fn same4(a: f64, b: f64) -> bool {
    a != 0.0 && round_sig(a, 4) == round_sig(b, 4)
}

/// Whether a number written with `digits` significant digits says `v`: one of fewer than 4 says
/// no value to 4 digits; one written to full precision (8 or more) says it only if it is it to 8
/// digits (a curve's samples are multiples of a force, and one of many lands near any value to
/// 4 digits); one rounded for display, to 4 digits.
fn says((x, digits): (f64, usize), v: f64) -> bool {
    match digits {
        0..=3 => false,
        4..=7 => same4(x, v),
        _ => x != 0.0 && round_sig(x, 8) == round_sig(v, 8),
    }
}

/// The hidden quantities' values in a session: its hidden params' and outputs'.
fn hidden_values(s: &Session) -> Vec<(String, f64)> {
    let hide = s.hide().clone();
    let mut out = Vec::new();
    for p in hide.params.iter().filter_map(|k| spec(k)) {
        if let Value::Number(v) = p.get(s.params()) {
            out.push((p.key.to_string(), v));
        }
    }
    let outputs = serde_json::to_value(OutputsView(s.state(), &ENGLISH, &NOTHING_HIDDEN)).unwrap();
    for k in &hide.outputs {
        if let Some(v) = outputs[k.as_str()].as_f64() {
            out.push((k.clone(), v));
        }
    }
    out
}

/// The twin of a link: its hidden numbers, and E, s_y and σ_t, 1.23 % up (down at the top of
/// their range).
fn twin_query(base: &str, hide: &str) -> String {
    let (mut p, _) = tablet_crushing_lab::params::parse_query(base);
    let mut keys: Vec<&str> = hide.split(',').filter(|k| spec(k).is_some()).collect();
    keys.extend(["E", "sy", "ts"]);
    for k in keys {
        let s = spec(k).unwrap();
        if let (Value::Number(v), Kind::Number { max, .. }) = (s.get(&p), s.kind) {
            let up = v * 1.0123;
            s.set(
                &mut p,
                Value::Number(if up <= max { up } else { v / 1.0123 }),
            );
        }
    }
    p.to_query()
}

fn link(base: &str, hide: &str, lock: &str) -> String {
    let mut q = base.to_string();
    if !hide.is_empty() {
        q += &format!("&hide={hide}");
    }
    if !lock.is_empty() {
        q += &format!("&lock={lock}");
    }
    q
}

fn numbers_of(p: &Params) -> Vec<(&'static str, Value)> {
    PARAMS.iter().map(|s| (s.key, s.get(p))).collect()
}

/// Runs `actions` from the link and checks the invariants after each; `Err` says which failed.
fn run(base: &str, hide: &str, lock: &str, actions: &[Action]) -> Result<(), String> {
    let mut a = Session::open(&link(base, hide, lock));
    let mut b = Session::open(&link(&twin_query(base, hide), hide, lock));
    // The locked keys' values, as the test itself follows them (the host may move them).
    let locked: Vec<&'static str> = a.lock().table_keys().collect();
    let mut held = a.params().clone();
    for (step, action) in actions.iter().enumerate() {
        act(&mut a, action);
        act(&mut b, action);
        let at = |what: String| format!("step {step} ({action:?}): {what}");
        if let Action::Host(..) = action {
            held = a.params().clone();
        }
        // 1. The lock holds.
        let crushing = matches!(action, Action::Crush(..));
        for k in &locked {
            let s = spec(k).unwrap();
            if crushing && s.force {
                continue;
            }
            // An unlocked material value changed makes the material custom: the locked values
            // are what the lock holds, not the preset's name (no other preset loads).
            if *k == "preset" && s.get(a.params()) == Value::Choice("custom") {
                continue;
            }
            if s.get(a.params()) != s.get(&held) {
                return Err(at(format!(
                    "locked {k} moved: {:?} → {:?}",
                    s.get(&held),
                    s.get(a.params())
                )));
            }
        }
        // 2. Nothing hidden is rendered: a number that follows a hidden value in both twins.
        let (ra, rb) = (rendered(&mut a), rendered(&mut b));
        let (mut la, mut lb) = (Vec::new(), Vec::new());
        leaves(&ra, String::new(), &mut la);
        leaves(&rb, String::new(), &mut lb);
        let lb: std::collections::HashMap<String, (f64, usize)> = lb.into_iter().collect();
        let (ha, hb) = (hidden_values(&a), hidden_values(&b));
        let limit = |s: &Session| s.state().force_limit_n;
        for ((name, va), (_, vb)) in ha.iter().zip(&hb) {
            if same4(*va, *vb) {
                continue; // the twin did not move it: no test of it here
            }
            // A force the host's change clamped to the largest force accepted is that limit,
            // which the page shows: not the link's value any more.
            if same4(*va, limit(&a)) && same4(*vb, limit(&b)) {
                continue;
            }
            for (path, x) in &la {
                if says(*x, *va) && lb.get(path).is_some_and(|y| says(*y, *vb)) {
                    return Err(at(format!("hidden {name} = {va} is said at {path}")));
                }
            }
        }
        // The page's state has no hidden key's value.
        let view = &ra["view"];
        for k in &a.hide().params {
            if !view["params"][*k].is_null() {
                return Err(at(format!("hidden param {k} in state.params")));
            }
        }
        for k in &a.hide().outputs {
            if !view["outputs"][k.as_str()].is_null() {
                return Err(at(format!("hidden output {k} in state.outputs")));
            }
        }
        if a.imported().is_some() {
            continue;
        }
        // 3. No hidden state: the outputs are those of the params, computed afresh.
        let fresh = Session::open(&link(&a.params().to_query(), hide, lock));
        let out = |s: &Session| {
            serde_json::to_value(OutputsView(s.state(), &ENGLISH, &NOTHING_HIDDEN)).unwrap()
        };
        let (now, again) = (out(&a), out(&fresh));
        if now != again {
            let differ: Vec<String> = now
                .as_object()
                .unwrap()
                .iter()
                .filter(|(k, v)| again[k.as_str()] != **v)
                .map(|(k, v)| format!("{k}: {v} ≠ {}", again[k.as_str()]))
                .collect();
            return Err(at(format!(
                "outputs differ from a fresh compute of {}: {differ:?}",
                a.params().to_query()
            )));
        }
        // 4. The page's own link reopens the same params (a page that hides offers none).
        if a.hide().is_empty() {
            let query = view["query"].as_str().unwrap();
            let reopened = Session::open(query);
            if numbers_of(reopened.params()) != numbers_of(a.params()) {
                return Err(at(format!("the link {query} reopens another state")));
            }
        }
    }
    Ok(())
}

#[test]
fn the_session_keeps_its_promises_on_random_sequences() {
    let seed = std::env::var("GUARD_SEED")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(31);
    let cases = std::env::var("GUARD_CASES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(48);
    let config = Config {
        cases,
        rng_seed: RngSeed::Fixed(seed),
        failure_persistence: None,
        ..Config::default()
    };
    let mut runner = TestRunner::new(config);
    let strategy = (
        prop::sample::select(BASES.to_vec()),
        prop::sample::select(HIDES.to_vec()),
        prop::sample::select(LOCKS.to_vec()),
        prop::collection::vec(action(), 1..14),
    );
    let result = runner.run(&strategy, |(base, hide, lock, actions)| {
        run(base, hide, lock, &actions)
            .map_err(|e| TestCaseError::fail(format!("{e}\n  link: {}", link(base, hide, lock))))
    });
    if let Err(e) = result {
        panic!("GUARD_SEED={seed}: {e}");
    }
}
