//! The orientation of an elongated tablet in the breaking test (issue 33 §6): across its width
//! (the one with a law), or end to end along its length, refused with a notice that says why;
//! whatever the path (link, control, another shape's link), the tablet is tested across its
//! width and nothing else of the link is lost.

use tablet_crushing_lab::params::{parse_query, spec, update, Value};

const CAPSULE: &str = "shape=capsule&preset=mcc-typical&r=4&h=4&band=3&L=16&test=diametral";

#[test]
fn end_to_end_is_refused_with_a_notice_at_its_field_and_the_rest_of_the_link_kept() {
    let (asked, notices) = parse_query(&format!("{CAPSULE}&orient=length&ts=2.5&batch=10"));
    let (plain, none) = parse_query(&format!("{CAPSULE}&ts=2.5&batch=10"));
    assert!(none.is_empty(), "{none:?}");
    assert_eq!(notices.len(), 1, "{notices:?}");
    assert_eq!(notices[0].key, "orient");
    assert_eq!(notices[0].code.id(), "lengthwise_no_law");
    // It says why, and what is done instead.
    for words in ["no formula", "end to end", "capsule", "across its width"] {
        assert!(
            notices[0].message.contains(words),
            "{words}: {}",
            notices[0].message
        );
    }
    assert_eq!(asked, plain, "the refusal changes nothing else");
    assert_eq!(asked.breaking_force_n(), plain.breaking_force_n());
    // The link it reopens as has no orientation: the default, across the width.
    assert!(!asked.to_query().contains("orient"), "{}", asked.to_query());
}

#[test]
fn an_oval_is_refused_alike_and_across_its_width_is_taken_without_a_word() {
    let oval = CAPSULE.replace("capsule", "oval");
    let (_, notices) = parse_query(&format!("{oval}&orient=length"));
    assert_eq!(
        notices.iter().map(|n| n.code.id()).collect::<Vec<_>>(),
        ["lengthwise_no_law"]
    );
    assert!(
        notices[0].message.contains("oval"),
        "{}",
        notices[0].message
    );
    let (_, notices) = parse_query(&format!("{oval}&orient=width"));
    assert!(notices.is_empty(), "{notices:?}");
}

#[test]
fn a_control_asking_end_to_end_gets_the_notice_and_keeps_the_state() {
    let (current, _) = parse_query(&format!("{CAPSULE}&F=40&batch=5&tablet=2"));
    let (after, notices) = update(&current, &[("orient".into(), "length".into())]);
    assert_eq!(
        notices.iter().map(|n| n.key.as_str()).collect::<Vec<_>>(),
        ["orient"]
    );
    assert_eq!(after, current);
}

#[test]
fn an_unknown_orientation_is_named_and_a_round_tablet_has_none_to_choose() {
    let (p, notices) = parse_query(&format!("{CAPSULE}&orient=sideways"));
    assert_eq!(notices.len(), 1, "{notices:?}");
    assert_eq!(notices[0].key, "orient");
    assert!(
        notices[0].message.contains("sideways"),
        "{}",
        notices[0].message
    );
    assert_eq!(p, parse_query(CAPSULE).0);
    // The row is the elongated tablets' only: a round tablet lies on its edge, loaded across a
    // diameter, whatever the link says.
    let row = spec("orient").unwrap();
    assert_eq!(row.get(&p), Value::Choice("width"));
    let round = "shape=cylinder&preset=mcc-typical&test=diametral";
    let (q, notices) = parse_query(&format!("{round}&orient=length"));
    assert!(
        notices.iter().all(|n| n.code.id() != "lengthwise_no_law"),
        "{notices:?}"
    );
    assert_eq!(q, parse_query(round).0);
}

#[test]
fn the_batch_csv_records_how_the_tablets_lay() {
    use tablet_crushing_lab::session::Session;
    let csv = Session::open(&format!("{CAPSULE}&batch=6&orient=length"))
        .export_batch_csv()
        .unwrap();
    assert!(csv.contains("\n# orientation,width\n"), "{csv}");
    let csv = Session::open("shape=cylinder&preset=mcc-typical&test=diametral&batch=6")
        .export_batch_csv()
        .unwrap();
    assert!(csv.contains("\n# orientation,diameter\n"), "{csv}");
}
