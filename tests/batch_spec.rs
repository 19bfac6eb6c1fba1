//! A batch against its specification (issue 33 §4): the force's SD and RSD computed
//! independently, each tablet's standing and the verdict by the rule the page names (every
//! tablet within the limits, a limit itself within), the limits in links with their notices, and
//! what the state, the CSV and `hide=` show of them.

use std::f64::consts::PI;
use tablet_crushing_lab::contact::{Specification, Standing};
use tablet_crushing_lab::i18n::ENGLISH;
use tablet_crushing_lab::params::parse_query;
use tablet_crushing_lab::report::{Out, OUTPUTS};
use tablet_crushing_lab::session::Session;

const ROUND: &str = "preset=mcc-typical&shape=cylinder&test=diametral&batch=10&seed=3";

fn batch_of(q: &str) -> tablet_crushing_lab::contact::Batch {
    Session::open(q).state().batch.clone().expect("a batch")
}

fn output(s: &Session, key: &str) -> Out {
    let row = OUTPUTS.iter().find(|o| o.key() == key).expect(key);
    (row.value)(s.state())
}

#[test]
fn sd_and_rsd_of_the_forces_agree_with_a_two_pass_computation() {
    let b = batch_of(ROUND);
    let n = b.forces_n.len() as f64;
    // Welford's one-pass update, not the two-pass sum the code uses.
    let (mut mean, mut m2) = (0.0, 0.0);
    for (k, f) in b.forces_n.iter().enumerate() {
        let d = f - mean;
        mean += d / (k + 1) as f64;
        m2 += d * (f - mean);
    }
    let sd = (m2 / (n - 1.0)).sqrt();
    assert!((b.mean_n / mean - 1.0).abs() < 1e-13);
    assert!((b.sd_n / sd - 1.0).abs() < 1e-12, "{} vs {sd}", b.sd_n);
    assert!((b.rsd_pct - 100.0 * sd / mean).abs() < 1e-10);
    assert!(
        b.sd_n > 0.0 && b.rsd_pct > 1.0 && b.rsd_pct < 30.0,
        "{}",
        b.rsd_pct
    );
    // A flat round disc breaks at F = π D t σ / 2 (Fell & Newton 1970): F ∝ σ, so the force's
    // RSD is the strength's.
    let strength_rsd = 100.0 * b.tensile_sd_mpa / b.tensile_mean_mpa;
    assert!(
        (b.rsd_pct - strength_rsd).abs() < 1e-9,
        "{} vs {strength_rsd}",
        b.rsd_pct
    );
    let (p, _) = parse_query(ROUND);
    let d_mm = 2.0 * p.radius_mm;
    for (f, s) in b.forces_n.iter().zip(&b.tensile_mpa) {
        assert!((f / (PI * d_mm * p.height_mm * s / 2.0) - 1.0).abs() < 1e-12);
    }
    // One tablet: no spread to speak of.
    let one = batch_of("preset=mcc-typical&shape=cylinder&test=diametral&batch=1");
    assert_eq!((one.sd_n, one.rsd_pct), (0.0, 0.0));
}

#[test]
fn standing_and_verdict_follow_every_tablet_within_the_limits() {
    let b = batch_of(ROUND);
    let mut sorted = b.forces_n.clone();
    sorted.sort_by(f64::total_cmp);
    // Limits on the 3rd and 8th force: those two are within (a limit is within), two below,
    // two above.
    let (lo, hi) = (sorted[2], sorted[7]);
    let spec = Specification::from_values(0.0, lo, hi);
    let standings = b.standings(&spec);
    for (f, s) in b.forces_n.iter().zip(&standings) {
        let expected = if *f < lo {
            Standing::Below
        } else if *f > hi {
            Standing::Above
        } else {
            Standing::Within
        };
        assert_eq!(*s, expected, "{f} against {lo}…{hi}");
    }
    let v = b.verdict(&spec).unwrap();
    assert_eq!((v.below, v.within, v.above), (2, 6, 2));
    assert!(!v.meets());
    // The extreme forces as limits: all within, the batch meets it.
    let all = Specification::from_values(0.0, sorted[0], sorted[9]);
    let v = b.verdict(&all).unwrap();
    assert_eq!((v.within, v.meets()), (10, true));
    // One-sided limits judge one side only.
    let lower_only = Specification::from_values(0.0, sorted[5], 0.0);
    assert_eq!(b.verdict(&lower_only).unwrap().below, 5);
    let upper_only = Specification::from_values(0.0, 0.0, sorted[5]);
    assert_eq!(b.verdict(&upper_only).unwrap().above, 4);
    // A nominal value alone is no limit: no verdict.
    assert_eq!(
        b.verdict(&Specification::from_values(200.0, 0.0, 0.0)),
        None
    );
    assert_eq!(b.verdict(&Specification::default()), None);
}

#[test]
fn limits_in_a_link_reach_the_state_and_its_outputs() {
    let b = batch_of(ROUND);
    let mut sorted = b.forces_n.clone();
    sorted.sort_by(f64::total_cmp);
    // Round limits between the forces so the link's values are exact.
    let lo = ((sorted[0] + sorted[1]) / 2.0).round();
    let hi = 1000.0;
    let q = format!("{ROUND}&lo={lo}&hi={hi}&nom=200");
    let s = Session::open(&q);
    assert!(s.notices().is_empty(), "{:?}", s.notices());
    let below = b.forces_n.iter().filter(|&&f| f < lo).count() as f64;
    assert!(below >= 1.0);
    assert_eq!(output(&s, "batch_within"), Out::Number(10.0 - below));
    assert!(matches!(
        output(&s, "batch_meets"),
        Out::Flag { value: false, .. }
    ));
    assert_eq!(output(&s, "batch_rsd_pct"), Out::Number(b.rsd_pct));
    assert_eq!(output(&s, "batch_sd_n"), Out::Number(b.sd_n));
    assert_eq!(output(&s, "batch_mean_n"), Out::Number(b.mean_n));
    let json = serde_json::to_value(s.view(&ENGLISH)).unwrap();
    let batch = &json["outputs"]["batch"];
    assert_eq!(batch["lower_n"].as_f64(), Some(lo));
    assert_eq!(batch["upper_n"].as_f64(), Some(hi));
    assert_eq!(batch["nominal_n"].as_f64(), Some(200.0));
    assert_eq!(batch["within"].as_f64(), Some(10.0 - below));
    let standing: Vec<&str> = batch["standing"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_str().unwrap())
        .collect();
    assert_eq!(
        standing.iter().filter(|s| **s == "below").count() as f64,
        below
    );
    assert!(!standing.contains(&"above"));
    // Without limits: no standing, no verdict, the spread still said.
    let plain = serde_json::to_value(Session::open(ROUND).view(&ENGLISH)).unwrap();
    assert!(plain["outputs"]["batch"]["standing"]
        .as_array()
        .unwrap()
        .is_empty());
    assert!(
        plain["outputs"]["batch"]["within"].is_null()
            && plain["outputs"]["batch"]["meets"].is_null()
    );
    assert!(plain["outputs"]["batch"]["rsd_pct"].as_f64().unwrap() > 0.0);
}

#[test]
fn an_upper_limit_below_the_lower_one_is_raised_to_it_with_a_notice() {
    let (p, notices) = parse_query(&format!("{ROUND}&lo=150&hi=120"));
    assert_eq!(p.spec_lower_n, 150.0);
    assert_eq!(p.spec_upper_n, 150.0);
    assert_eq!(notices.len(), 1, "{notices:?}");
    assert_eq!(notices[0].key, "hi");
    assert_eq!(notices[0].code.id(), "out_of_range");
    // A limit past the range: the range's end, said on its own field.
    let (p, notices) = parse_query(&format!("{ROUND}&lo=5000"));
    assert_eq!(p.spec_lower_n, 1000.0);
    assert_eq!(
        notices.iter().map(|n| n.key.as_str()).collect::<Vec<_>>(),
        ["lo"]
    );
    let (p, notices) = parse_query(&format!("{ROUND}&hi=-3"));
    assert_eq!(p.spec_upper_n, 0.0);
    assert_eq!(
        notices.iter().map(|n| n.key.as_str()).collect::<Vec<_>>(),
        ["hi"]
    );
    let (_, notices) = parse_query(&format!("{ROUND}&nom=abc"));
    assert_eq!(
        notices.iter().map(|n| n.key.as_str()).collect::<Vec<_>>(),
        ["nom"]
    );
    // Equal limits are a valid (if strict) specification.
    let (p, notices) = parse_query(&format!("{ROUND}&lo=150&hi=150"));
    assert!(notices.is_empty(), "{notices:?}");
    assert_eq!((p.spec_lower_n, p.spec_upper_n), (150.0, 150.0));
}

#[test]
fn the_limits_round_trip_through_the_share_link() {
    let s = Session::open(&format!("{ROUND}&lo=150.5&hi=240&nom=200"));
    let link = s.params().to_query();
    for pair in ["lo=150.5", "hi=240", "nom=200"] {
        assert!(link.split('&').any(|p| p == pair), "{pair} in {link}");
    }
    // Unset limits are left out of the link.
    let plain = Session::open(ROUND).params().to_query();
    assert!(
        !plain
            .split('&')
            .any(|p| p.starts_with("lo=") || p.starts_with("hi=")),
        "{plain}"
    );
    let again = Session::open(&link);
    assert_eq!(again.params(), s.params());
}

#[test]
fn the_batch_csv_states_the_specification_and_marks_each_tablet() {
    let b = batch_of(ROUND);
    let mut sorted = b.forces_n.clone();
    sorted.sort_by(f64::total_cmp);
    let lo = ((sorted[1] + sorted[2]) / 2.0).round();
    let s = Session::open(&format!("{ROUND}&lo={lo}&nom=200"));
    let csv = s.export_batch_csv().unwrap();
    assert!(
        csv.contains(&format!("# summary,sd_breaking_force,{},N\n", b.sd_n)),
        "{csv}"
    );
    assert!(csv.contains(&format!("# summary,rsd_breaking_force,{},%\n", b.rsd_pct)));
    assert!(csv.contains(&format!("# summary,lower_limit,{lo},N\n")));
    assert!(csv.contains("# summary,nominal_breaking_force,200,N\n"));
    assert!(!csv.contains("upper_limit"));
    assert!(
        csv.contains("# summary,tablets_within_limits,8,\n"),
        "{csv}"
    );
    assert!(csv.contains("\n# verdict,fails\n"), "{csv}");
    let rows: Vec<&str> = csv.lines().filter(|l| !l.starts_with('#')).collect();
    assert_eq!(
        rows[0],
        "tablet,breaking_force_N,tensile_strength_MPa,standing"
    );
    for (row, f) in rows[1..].iter().zip(&b.forces_n) {
        let standing = if *f < lo { "below" } else { "within" };
        assert!(row.ends_with(&format!(",{standing}")), "{row} ({f})");
    }
    // No limits: no verdict, no standing column.
    let plain = Session::open(ROUND).export_batch_csv().unwrap();
    assert!(!plain.contains("# verdict") && !plain.contains(",standing"));
    assert!(plain.contains("# summary,rsd_breaking_force,"));
}

#[test]
fn hiding_the_forces_hides_their_statistics_and_verdict() {
    let q = format!("{ROUND}&lo=100&hi=300&hide=breaking_force_n");
    let s = Session::open(&q);
    let json = serde_json::to_value(s.view(&ENGLISH)).unwrap();
    let batch = &json["outputs"]["batch"];
    for key in [
        "mean_n", "min_n", "max_n", "sd_n", "rsd_pct", "within", "meets",
    ] {
        assert!(batch[key].is_null(), "{key}: {}", batch[key]);
    }
    assert!(batch["forces_n"].as_array().unwrap().is_empty());
    assert!(batch["standing"].as_array().unwrap().is_empty());
    for key in [
        "batch_mean_n",
        "batch_sd_n",
        "batch_rsd_pct",
        "batch_within",
        "batch_meets",
    ] {
        assert!(
            json["outputs"][key].is_null(),
            "{key}: {}",
            json["outputs"][key]
        );
    }
    let csv = s.export_batch_csv().unwrap();
    for word in ["breaking_force", "verdict", "within", "standing"] {
        assert!(!csv.contains(word), "{word} in {csv}");
    }
    // Hiding the RSD (an exercise asking for it) hides its twin the SD, not the forces.
    let s = Session::open(&format!("{ROUND}&hide=batch_rsd_pct"));
    let json = serde_json::to_value(s.view(&ENGLISH)).unwrap();
    assert!(
        json["outputs"]["batch"]["rsd_pct"].is_null() && json["outputs"]["batch"]["sd_n"].is_null()
    );
    assert!(json["outputs"]["batch"]["mean_n"].as_f64().is_some());
    assert_eq!(
        json["outputs"]["batch"]["forces_n"]
            .as_array()
            .unwrap()
            .len(),
        10
    );
    let csv = s.export_batch_csv().unwrap();
    assert!(!csv.contains("rsd_breaking_force") && !csv.contains("sd_breaking_force"));
    assert!(csv.contains("mean_breaking_force"));
    // A hidden limit is not in the state or the CSV; the verdict it gives still is.
    let s = Session::open(&format!("{ROUND}&lo=100&hi=300&hide=lo"));
    let json = serde_json::to_value(s.view(&ENGLISH)).unwrap();
    assert!(json["outputs"]["batch"]["lower_n"].is_null());
    assert_eq!(json["outputs"]["batch"]["upper_n"].as_f64(), Some(300.0));
    assert!(json["outputs"]["batch"]["within"].as_f64().is_some());
    let csv = s.export_batch_csv().unwrap();
    assert!(
        !csv.contains("lower_limit") && !csv.contains("lo=100"),
        "{csv}"
    );
}
