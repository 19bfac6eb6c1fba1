//! The page's state machine (src/session.rs), natively: what each kind of change recomputes,
//! what a refused change keeps, and the notices the page shows.

use tablet_crushing_lab::params::{force_limit_n, force_range_n, parse_query};
use tablet_crushing_lab::session::Session;

fn pairs(list: &[(&str, &str)]) -> Vec<(String, String)> {
    list.iter()
        .map(|(k, v)| (k.to_string(), v.to_string()))
        .collect()
}

#[test]
fn a_force_change_remeshes_and_keeps_the_curves() {
    let mut s = Session::open("");
    let key = s.curves().key.clone();
    let (rev, d0) = (s.mesh_revision(), s.state().displacement_mm);
    s.update(&pairs(&[("F", "1")]), Vec::new());
    assert!(s.notices().is_empty(), "{:?}", s.notices());
    assert_eq!(s.params().force_n, 1.0);
    assert_ne!(s.state().displacement_mm, d0);
    assert_eq!(s.mesh_revision(), rev + 1);
    assert_eq!(s.curves_key(), key, "the material did not change");
    assert!(s.state().triangles > 0);
    assert_eq!(s.state().triangles, s.mesh().triangle_count());
}

#[test]
fn a_camera_change_recomputes_nothing() {
    let mut s = Session::open("");
    let rev = s.mesh_revision();
    s.update(&pairs(&[("az", "90"), ("zoom", "2")]), Vec::new());
    assert_eq!(s.params().view_azimuth_deg, 90.0);
    assert_eq!(s.mesh_revision(), rev);
}

#[test]
fn a_material_change_recomputes_the_curves() {
    let mut s = Session::open("");
    let key = s.curves().key.clone();
    s.update(&pairs(&[("E", "900")]), Vec::new());
    assert_ne!(s.curves_key(), key);
    let key = s.curves_key();
    assert_eq!(s.curves().key, key);
    assert!(s.curves().force_n.len() > 2);
}

#[test]
fn a_refused_change_keeps_the_last_good_state_with_a_notice() {
    // ν → 0.49 and a tall cylinder is accepted; the laws refuse nothing in range, so refuse via
    // the caller's own notice path: a value of the wrong type changes nothing.
    let mut s = Session::open("");
    let before = s.params().clone();
    s.update(
        &[],
        vec![tablet_crushing_lab::params::Notice::new(
            "F",
            tablet_crushing_lab::text::NoticeCode::ValueType,
            vec![("key", tablet_crushing_lab::i18n::Arg::text("F"))],
        )],
    );
    assert_eq!(s.params(), &before);
    assert_eq!(s.notices().len(), 1);
}

#[test]
fn choosing_custom_material_stays_custom() {
    // Bug: "Custom material" in the list snapped back to Kostrolith.
    let mut s = Session::open("");
    let before = s.params().clone();
    s.update(&pairs(&[("preset", "custom")]), Vec::new());
    assert_eq!(
        s.params().preset,
        None,
        "custom, not {:?}",
        s.params().preset
    );
    assert_eq!(s.params().youngs_modulus_mpa, before.youngs_modulus_mpa);
    assert_eq!(s.params().force_n, before.force_n);
    // It stays custom through a force change and in its share link.
    s.update(&pairs(&[("F", "1")]), Vec::new());
    assert_eq!(s.params().preset, None);
    let (p, _) = parse_query(&s.params().to_query());
    assert_eq!(p.preset, None);
    // And a preset chosen again loads it.
    s.update(&pairs(&[("preset", "kostrolith-sphere")]), Vec::new());
    assert_eq!(s.params().preset, Some("kostrolith-sphere"));
}

#[test]
fn unknown_keys_are_named_once() {
    let mut s = Session::open("a=1&b=2&a=3&embed=1");
    let unknown: Vec<_> = s
        .notices()
        .iter()
        .filter(|n| n.message.starts_with("ignored unknown"))
        .collect();
    assert_eq!(unknown.len(), 1);
    assert_eq!(unknown[0].message, "ignored unknown parameter(s): a, b");
    s.set_query("x=1&y=1&x=1&y=2");
    assert_eq!(s.notices()[0].message, "ignored unknown parameter(s): x, y");
}

#[test]
fn huge_numbers_are_written_short_in_notices() {
    let s = Session::open("F=1e308&E=-1e300");
    for n in s.notices() {
        assert!(n.message.len() < 120, "{}", n.message);
    }
    assert!(
        s.notices().iter().any(|n| n.message.contains("1e308")),
        "{:?}",
        s.notices()
    );
}

#[test]
fn a_typed_force_past_the_slider_range_is_accepted_up_to_the_laws_limit() {
    // Bug: for E 500, ν 0.25, s_y 30, r 0.5 a typed 3 N was clamped to 2 N (the slider's range).
    let mut s = Session::open("E=500&nu=0.25&sy=30&r=0.5");
    let range = force_range_n(s.params());
    assert!(range < 3.0, "the slider's own range is {range} N");
    s.update(&pairs(&[("F", "3")]), Vec::new());
    assert!(s.notices().is_empty(), "{:?}", s.notices());
    assert_eq!(s.params().force_n, 3.0);
    // The slider and the charts grow to include it; the state says it is past small strain.
    assert!(s.state().force_max_n >= 3.0);
    assert!(*s.curves().force_n.last().unwrap() >= 3.0);
    assert!(!s.state().warnings.is_empty());
    // Past the law's own limit (ω = r_s) it is clamped, with a notice.
    let limit = force_limit_n(s.params());
    s.update(&pairs(&[("F", &format!("{}", 10.0 * limit))]), Vec::new());
    assert_eq!(s.params().force_n, limit);
    assert_eq!(s.notices().len(), 1);
    assert!(
        (s.state().displacement_mm - 0.5).abs() < 1e-6 * 0.5,
        "ω = r_s at the limit"
    );
}

#[test]
fn the_unloading_branch_is_cached_by_its_key() {
    let mut s = Session::open("F=0.2&unload=0.5");
    let key = s.unloading_key().expect("on the unloading branch");
    let n = s.unloading_curves().expect("a branch").force_n.len();
    assert!(n > 2);
    assert_eq!(s.unloading_curves().unwrap().key, key);
    s.update(&pairs(&[("F", "0.3")]), Vec::new());
    assert_eq!(
        s.unloading_key(),
        None,
        "a force alone is on the loading curve"
    );
    assert!(s.unloading_curves().is_none());
    let mut c = Session::open("preset=lactose-cylinder-4mm&unload=5");
    assert!(c.unloading_curves().is_none(), "a cylinder retraces Eq. 1");
}

#[test]
fn exports_are_of_the_current_state() {
    let mut s = Session::open("F=1");
    let obj = s.export_obj();
    assert!(obj.lines().filter(|l| l.starts_with("f ")).count() > 100);
    assert!(s.export_stl().len() > 84);
    assert_eq!(
        s.export_curves_obj()
            .lines()
            .filter(|l| l.starts_with("l "))
            .count(),
        4
    );
    let csv = s.export_csv();
    assert!(csv.contains("# query,"));
    assert!(csv.contains(&format!("# output,force,{},N", s.state().force_n)));
}

#[test]
fn a_default_force_rounded_up_past_its_range_is_not_refused_on_reopening() {
    // E = 8: the default force rounded to three digits (2.01 N) was above the range (2.005 N), so
    // the share link reopened with a notice and another force (found by proptest).
    for q in [
        "E=8",
        "E=8&preset=lactose-sphere",
        "preset=lactose-cylinder-5mm&E=7",
    ] {
        let s = Session::open(q);
        let again = Session::open(&s.params().to_query());
        assert!(again.notices().is_empty(), "{q}: {:?}", again.notices());
        assert_eq!(again.params(), s.params(), "{q}");
    }
}
