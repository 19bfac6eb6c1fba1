//! The exercise file (issue 21): the format's examples in www/exercises/ read and grade as
//! the player will; every bad file gives messages naming the field.

use tablet_crushing_lab::exercise::{json, parse, Kind, Tolerance};
use tablet_crushing_lab::session::Session;

const ISSUE_EXAMPLE: &str = r#"{ "title": "Crushing a Kostrolith sphere",
  "intro": "…",
  "lab": "preset=kostrolith-sphere&lock=E,nu,sy,r&hide=yield_force_n",
  "tasks": [
    { "id": "yield", "prompt": "At what force does it start to yield (N)?", "points": 2,
      "answer": { "output": "yield_force_n", "tolerance": "2%" } },
    { "id": "flatten", "prompt": "Set a force that flattens it by 0.1 mm.", "points": 1,
      "reach": { "output": "displacement_mm", "target": 0.1, "tolerance": 0.005 } },
    { "id": "law", "prompt": "Which law describes the loading past yield?", "points": 1,
      "choose": { "options": ["Hertz", "Antonyuk", "Ahmat"], "correct": 1 } } ],
  "pass": 0.75 }"#;

/// The messages of a file that must not parse.
fn errors(text: &str) -> Vec<String> {
    parse(text).expect_err("a bad file")
}

/// The issue's example with `from` replaced by `to` (once).
fn broken(from: &str, to: &str) -> String {
    assert!(ISSUE_EXAMPLE.contains(from), "{from}");
    ISSUE_EXAMPLE.replacen(from, to, 1)
}

#[test]
fn the_issue_example_reads_and_grades() {
    let x = parse(ISSUE_EXAMPLE).unwrap();
    assert_eq!(
        x.title.get("de"),
        "Crushing a Kostrolith sphere",
        "English stands in"
    );
    assert_eq!(x.tasks.len(), 3);
    assert_eq!(x.max_points(), 4.0);
    assert!(x.passed(3.0) && !x.passed(2.0));
    assert_eq!(
        x.tasks[0].kind,
        Kind::Answer {
            output: Some("yield_force_n".into()),
            param: None,
            tolerance: Tolerance::Relative(0.02)
        }
    );
    // answer: typed against the state's value, 2 % either way.
    assert!(x.tasks[0].right(1.02, 1.0) && x.tasks[0].right(0.98, 1.0));
    assert!(!x.tasks[0].right(1.03, 1.0) && !x.tasks[0].right(f64::NAN, 1.0));
    // reach: the state's value against the target, 0.1 ± 0.005.
    assert!(x.tasks[1].right(f64::NAN, 0.105) && !x.tasks[1].right(0.0, 0.106));
    // choose: the option's index.
    assert!(x.tasks[2].right(1.0, f64::NAN) && !x.tasks[2].right(0.0, f64::NAN));
}

#[test]
fn a_bad_file_names_the_field() {
    let cases: Vec<(String, &str)> =
        vec![
        ("{ nope".into(), "not JSON: line 1, column 3"),
        (
            "[1, 2]".into(),
            "(file): expected an object, found an array",
        ),
        (broken(r#""tasks": ["#, r#""tasks_": ["#), "tasks: missing"),
        (
            broken(r#""output": "yield_force_n""#, r#""output": "yield_force""#),
            "tasks[0].answer.output: unknown output \"yield_force\"",
        ),
        (
            broken(r#""tolerance": "2%""#, r#""tolerance": -0.1"#),
            "tasks[0].answer.tolerance: expected a number or \"N%\", not negative",
        ),
        (
            broken(r#""tolerance": "2%""#, r#""tolerance": "-2%""#),
            "tasks[0].answer.tolerance: expected a number or \"N%\", not negative",
        ),
        (
            broken(r#""tolerance": 0.005"#, r#""tolerance": "five""#),
            "tasks[1].reach.tolerance: expected a number or \"N%\", found \"five\"",
        ),
        (
            broken(r#""tolerance": 0.005"#, r#""tolerance": true"#),
            "tasks[1].reach.tolerance: expected a number or \"N%\", found a boolean",
        ),
        (
            broken(r#""target": 0.1"#, r#""target": "0.1""#),
            "tasks[1].reach.target: expected a number",
        ),
        (
            broken(r#""correct": 1"#, r#""correct": 3"#),
            "tasks[2].choose.correct: expected the index of an option (0 … 2)",
        ),
        (
            broken(r#""points": 2"#, r#""points": 0"#),
            "tasks[0].points: expected a positive number",
        ),
        (
            broken(r#""id": "law""#, r#""id": "yield""#),
            "tasks[2].id: \"yield\" is used twice",
        ),
        (
            broken(r#""pass": 0.75"#, r#""pass": 75"#),
            "pass: expected a share from 0 to 1, found 75",
        ),
        (
            broken("hide=yield_force_n", "hide=nonsense"),
            "lab: hide: unknown output or parameter \"nonsense\"",
        ),
        // Issue 32: what the validator let through, each costly in class.
        (
            broken(r#""pass": 0.75"#, r#""passs": 0.75"#),
            "passs: unknown field; did you mean \"pass\"?",
        ),
        (
            broken(r#""tolerance": "2%""#, r#""tolerence": "2%""#),
            "tasks[0].answer.tolerence: unknown field; did you mean \"tolerance\"?",
        ),
        (
            broken(r#""prompt": "Set"#, r#""promt": "x", "prompt": "Set"#),
            "tasks[1].promt: unknown field; did you mean \"prompt\"?",
        ),
        (
            broken("preset=kostrolith-sphere&", "preset=kostrolith-sphere&E=500000&"),
            "lab: E = 500000 MPa is outside",
        ),
        (
            broken("lock=E,nu,sy,r", "lock=E,nu,sy,rr"),
            "lab: lock: unknown parameter \"rr\"",
        ),
        (
            broken("preset=kostrolith-sphere&", "preset=kostrolith-sphere&Ee=5&"),
            "lab: ignored unknown parameter(s): Ee",
        ),
        (
            broken("&hide=yield_force_n", "&hide=yield_force_n#embed=0"),
            "lab: a link's query has no '#'",
        ),
        (
            broken("preset=kostrolith-sphere&", "preset=kostrolith-sphere&embed=0&"),
            "lab: embed= is the player's to set",
        ),
        (
            broken(r#""id": "flatten""#, r#""id": "flat ten""#),
            "tasks[1].id: expected an identifier",
        ),
        (
            broken("&hide=yield_force_n", ""),
            "tasks[0].answer.output: the page shows \"yield_force_n\"",
        ),
        (
            broken(
                r#""title": "Crushing a Kostrolith sphere""#,
                r#""title": {"xx": "?"}"#,
            ),
            "title.xx: unknown language",
        ),
        (
            broken(
                r#""choose": {"#,
                r#""answer": { "output": "force_n", "tolerance": 1 }, "choose": {"#,
            ),
            "tasks[2]: expected one of \"answer\", \"reach\" or \"choose\", found answer, choose",
        ),
        (
            broken(
                r#""answer": { "output": "yield_force_n", "tolerance": "2%" }"#,
                r#""answer": { "param": "Q", "tolerance": "2%" }"#,
            ),
            "tasks[0].answer.param: unknown number parameter \"Q\"",
        ),
        (
            broken(
                r#", "points": 1,
      "choose""#,
                r#", "points": 1, "feedback": 3,
      "choose""#,
            ),
            "tasks[2].feedback: expected",
        ),
    ];
    for (text, expected) in cases {
        let got = errors(&text);
        assert!(
            got.iter().any(|m| m.starts_with(expected)),
            "expected {expected:?}, got {got:?}"
        );
    }
    // A bank of questions is refused before it is read.
    let task = r#"{ "id": "t", "prompt": "?", "choose": { "options": ["a", "b"], "correct": 0 } }"#;
    let many = format!(
        r#"{{ "title": "x", "tasks": [{}] }}"#,
        vec![task; tablet_crushing_lab::exercise::MAX_TASKS + 1].join(",")
    );
    assert_eq!(errors(&many), vec!["tasks: 101 tasks; at most 100"]);
    // Every problem is said, not only the first.
    let two = broken(r#""tolerance": "2%""#, r#""tolerance": -1"#).replacen(
        r#""correct": 1"#,
        r#""correct": 9"#,
        1,
    );
    assert_eq!(errors(&two).len(), 2, "{:?}", errors(&two));
}

#[test]
fn the_reader_is_json() {
    assert_eq!(
        json::parse(r#" "a\"\u00e9\ud83d\ude00\n" "#).unwrap(),
        json::Json::String("a\"é😀\n".into())
    );
    for bad in [
        "",
        "01",
        "+1",
        ".5",
        "1.",
        "[1,]",
        "{\"a\" 1}",
        "\"open",
        "tru",
        "1 2",
        "NaN",
    ] {
        assert!(json::parse(bad).is_err(), "{bad:?} is no JSON");
    }
    assert!(json::parse(&"[".repeat(1000))
        .unwrap_err()
        .contains("nested too deeply"));
    assert_eq!(json::parse("-1.5e3").unwrap(), json::Json::Number(-1500.0));
}

#[test]
fn the_project_examples_read_and_their_answers_hold_in_the_lab() {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/www/exercises");
    let mut names: Vec<_> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "json"))
        .collect();
    names.sort();
    assert!(names.len() >= 3, "{names:?}");
    for path in names {
        let x = parse(&std::fs::read_to_string(&path).unwrap())
            .unwrap_or_else(|e| panic!("{path:?}: {e:?}"));
        let s = Session::open(&x.lab);
        assert!(
            s.notices().is_empty(),
            "{path:?}: the lab link is clean: {:?}",
            s.notices()
        );
        assert!(
            x.title.get("en").len() > 3 && x.title.get("de").len() > 3,
            "{path:?}: English and German"
        );
        for t in &x.tasks {
            assert!(!t.prompt.get("de").is_empty());
        }
    }
}

#[test]
fn the_batch_example_is_right_about_its_batch() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/www/exercises/batch-spec.json");
    let x = parse(&std::fs::read_to_string(path).unwrap()).unwrap();
    let s = Session::open(&x.lab);
    assert!(s.notices().is_empty(), "{:?}", s.notices());
    let batch = s.state().batch.as_ref().expect("a batch");
    let choice = |i: usize| match x.tasks[i].kind {
        Kind::Choose { correct, .. } => correct,
        _ => panic!("task {i}: a choice"),
    };
    // Option 0 says it meets the minimum of 200 N.
    assert_eq!(
        choice(0) == 0,
        batch.mean_n >= 200.0,
        "mean {} N",
        batch.mean_n
    );
    // The RSD from the ten forces as the table shows them (4 digits), by the usual formula.
    let forces: Vec<f64> = batch.forces_n.iter().map(|&f| read_off(f)).collect();
    let n = forces.len() as f64;
    let mean = forces.iter().sum::<f64>() / n;
    let sd = (forces.iter().map(|f| (f - mean).powi(2)).sum::<f64>() / (n - 1.0)).sqrt();
    let truth = batch.rsd_pct;
    assert!(
        x.tasks[1].right(100.0 * sd / mean, truth),
        "{} vs {truth}",
        100.0 * sd / mean
    );
    // Dividing by n instead of n − 1 is off by √(9/10): outside the tolerance.
    let by_n = 100.0 * sd * ((n - 1.0) / n).sqrt() / mean;
    assert!(!x.tasks[1].right(by_n, truth), "{by_n} vs {truth}");
    // Option 0 says every tablet is within 180 … 250 N, as the lab's verdict judges it.
    let verdict = batch.verdict(&s.params().specification()).expect("limits");
    assert_eq!(choice(2) == 0, verdict.meets(), "{verdict:?}");
    let within = forces.iter().all(|f| (180.0..=250.0).contains(f));
    assert_eq!(within, verdict.meets(), "the intro's limits are the lab's");
}

/// A shipped exercise as its file says.
fn shipped(name: &str) -> tablet_crushing_lab::exercise::Exercise {
    let path = format!("{}/www/exercises/{name}", env!("CARGO_MANIFEST_DIR"));
    parse(&std::fs::read_to_string(path).unwrap()).unwrap()
}

/// A readout as the page shows it: the value to its 4 significant digits, read back.
fn read_off(v: f64) -> f64 {
    tablet_crushing_lab::text::parse_number(&tablet_crushing_lab::text::format_number(v, 4, false))
        .unwrap()
}

/// Issue 32, item 9: each shipped exercise solved the way a student would, from what the page
/// shows, within the tolerance the file states (the mystery tablet opened above its own yield
/// force, where Hertz gave E 14.7 % off; the flattening asked for needed 6.24 N on a 5 N slider).
#[test]
fn the_shipped_exercises_can_be_solved_from_what_the_page_shows() {
    use tablet_crushing_lab::params::{force_max_n, parse_query};
    // The mystery tablet: E from the opening state's force and displacement readouts by Hertz,
    // F = (E*/3) √(2 r ω³), E* = E/(1 − ν²) (its intro), with r and ν as the intro gives them.
    let x = shipped("mystery-tablet.json");
    let s = Session::open(&x.lab);
    let (f, w) = (
        read_off(s.state().force_n),
        read_off(s.state().displacement_mm),
    );
    let (r, nu) = (0.7, 0.3);
    let e = 3.0 * f / (2.0 * r * w.powi(3)).sqrt() * (1.0 - nu * nu);
    let truth = s.params().youngs_modulus_mpa;
    assert!(
        x.tasks[0].right(e, truth),
        "Hertz from F = {f} N, ω = {w} mm gives E = {e} MPa against {truth} MPa"
    );
    // The Kostrolith sphere: the flattening is reached on the force slider (0 … its maximum,
    // in the slider's steps), the task's tolerance met at some step.
    let x = shipped("kostrolith-yield.json");
    let (base, _) = parse_query(&x.lab);
    let fmax = force_max_n(&base);
    let reached = (0..=100).any(|i| {
        let (p, _) = parse_query(&format!("{}&F={}", x.lab, fmax * i as f64 / 100.0));
        let out = tablet_crushing_lab::model::compute(&p).unwrap();
        x.tasks[1].right(f64::NAN, out.state.displacement_mm)
    });
    assert!(
        reached,
        "the flattening of {:?} is past the slider's {fmax} N",
        x.tasks[1].kind
    );
}

/// Issue 32, item 2: a check counts only in the lab the exercise set up: its locked values, and
/// for a reach task its test and shape.
#[test]
fn a_check_is_graded_only_in_the_exercises_lab() {
    use tablet_crushing_lab::exercise::conditions::{Now, Refusal};
    use tablet_crushing_lab::params::{spec, Value};
    let x = shipped("kostrolith-yield.json");
    let lab = Session::open(&x.lab);
    // The lab's parameters as the player reads them from its state, `changed` set over them.
    let reading = |changed: Vec<(&'static str, Now)>| {
        let params = lab.params().clone();
        move |k: &str| {
            if let Some((_, v)) = changed.iter().find(|(c, _)| *c == k) {
                return v.clone();
            }
            match spec(k).map(|s| s.get(&params)) {
                Some(Value::Number(v)) => Now::Number(v),
                Some(Value::Choice(id)) => Now::Text(id.to_string()),
                Some(Value::Toggle(b)) => Now::Toggle(b),
                None => Now::Missing,
            }
        }
    };
    for i in 0..x.tasks.len() {
        assert_eq!(
            x.refusal(i, reading(vec![])),
            None,
            "task {i} in its own lab"
        );
        // An unlocked value moved (the force): still graded.
        assert_eq!(x.refusal(i, reading(vec![("F", Now::Number(4.0))])), None);
    }
    // A dropped file or a forged record moved the locked E: no task is graded.
    let e = lab.params().youngs_modulus_mpa * 1.5;
    for i in 0..x.tasks.len() {
        assert_eq!(
            x.refusal(i, reading(vec![("E", Now::Number(e))])),
            Some(Refusal::Locked {
                key: "E",
                label: "Young's modulus E"
            })
        );
    }
    assert_eq!(
        x.refusal(0, reading(vec![("E", Now::Missing)])),
        Some(Refusal::Locked {
            key: "E",
            label: "Young's modulus E"
        }),
        "a lab that does not say E is not the exercise's"
    );
    // The reach task (flatten, task 1) in the diametral test: not graded, the others are.
    let diametral = || reading(vec![("test", Now::Text("diametral".into()))]);
    assert_eq!(
        x.refusal(1, diametral()),
        Some(Refusal::Setting {
            key: "test",
            label: "Test",
            expected: "axial",
            expected_label: "Axial (along the axis)"
        })
    );
    assert_eq!(x.refusal(0, diametral()), None);
    // The locked material (E, ν, s_y, r) holds its preset and shape too, as the lab's guard does.
    let keys: Vec<&str> = x.locked_values().iter().map(|(k, _)| *k).collect();
    assert_eq!(keys, ["E", "nu", "sy", "r", "preset", "shape"]);
}

/// Issue 32, items 3 and 5: one pass mark for the page and the gradebook, range-checked; the
/// numbers a right response lies in, for a SCORM 2004 pattern.
#[test]
fn one_pass_mark_and_the_right_responses_range() {
    let x = parse(ISSUE_EXAMPLE).unwrap();
    assert_eq!(x.pass_share(None), 0.75);
    assert_eq!(
        x.pass_share(Some(0.5)),
        0.5,
        "the LMS's mastery where it gives one"
    );
    for bad in [-0.5, 1.5, f64::NAN] {
        assert_eq!(x.pass_share(Some(bad)), 0.75, "{bad}: out of range");
    }
    assert!(
        !x.passed_at(0.0, Some(-0.5)),
        "a mastery of −50 % passes nothing"
    );
    assert!(x.passed_at(2.0, Some(0.5)) && !x.passed(2.0));
    // answer: 2 % around the lab's value; reach: the target's tolerance; choose: none.
    let (lo, hi) = x.tasks[0].range(1.0).unwrap();
    assert!((lo - 0.98).abs() < 1e-12 && (hi - 1.02).abs() < 1e-12);
    assert_eq!(
        x.tasks[1].range(f64::NAN),
        Some((0.095, 0.10500000000000001))
    );
    assert_eq!(x.tasks[2].range(1.0), None);
}

/// Issue 32, item 2: checks a task allows, its own or the exercise's default.
#[test]
fn attempts_are_the_tasks_else_the_exercises() {
    let x = parse(
        &broken(r#""pass": 0.75"#, r#""pass": 0.75, "attempts": 3"#).replacen(
            r#""points": 2,"#,
            r#""points": 2, "attempts": 1,"#,
            1,
        ),
    )
    .unwrap();
    assert_eq!(
        (0..3).map(|i| x.attempts_of(i)).collect::<Vec<_>>(),
        [Some(1), Some(3), Some(3)]
    );
    assert_eq!(
        parse(ISSUE_EXAMPLE).unwrap().attempts_of(0),
        None,
        "unlimited"
    );
    for bad in ["0", "1.5", "100", "\"3\""] {
        let e = errors(&broken(
            r#""pass": 0.75"#,
            &format!(r#""pass": 0.75, "attempts": {bad}"#),
        ));
        assert!(
            e.iter()
                .any(|m| m.starts_with("attempts: expected a whole number of checks from 1 to 99")),
            "{bad}: {e:?}"
        );
    }
}
