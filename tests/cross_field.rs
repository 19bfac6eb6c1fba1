//! Cross-field constraints (issue 19): a combination of keys that cannot be computed moves only
//! the offending key, with a notice; every other key of the link keeps its value.

use proptest::prelude::*;
use tablet_crushing_lab::model::compute;
use tablet_crushing_lab::params::{parse_query, spec, update, Notice, Params};

/// The link's keys that have no notice keep the value given, and the state computes.
fn check_link(q: &str) -> Result<(Params, Vec<Notice>), String> {
    let (p, notices) = parse_query(q);
    if let Err(e) = compute(&p) {
        return Err(format!("{q}: not computed ({e:?}); {notices:?}"));
    }
    for (key, given) in form_urlencoded::parse(q.as_bytes()) {
        let s = spec(&key).ok_or_else(|| format!("{q}: unknown key {key}"))?;
        let noticed = notices.iter().any(|n| n.key == key);
        let kept = match given.parse::<f64>() {
            Ok(v) => s.text(&p).parse::<f64>() == Ok(v),
            Err(_) => s.text(&p) == given,
        };
        if !noticed && !kept {
            return Err(format!(
                "{q}: {key} = {given} became {} without a notice; {notices:?}",
                s.text(&p)
            ));
        }
    }
    Ok((p, notices))
}

#[test]
fn a_biconvex_tablet_too_thin_for_pitts_fit_moves_its_band_only() {
    // D = 10 mm, t = 0.3 mm: Pitt's bracket 2.84 t/D − 0.126 t/W + 3.15 W/D + 0.01 is > 0 only
    // for W > 0.2268 mm (root of 0.315 W² + 0.0952 W − 0.0378), above the 2/3·h cap of 0.2 mm.
    let q = "shape=biconvex&test=diametral&r=5&h=0.3&band=0.1";
    let (p, notices) = check_link(q).unwrap();
    assert_eq!((p.radius_mm, p.height_mm), (5.0, 0.3));
    assert!(p.band_mm > 0.2268 && p.band_mm < 0.3, "{}", p.band_mm);
    assert_eq!(notices.len(), 1, "{notices:?}");
    assert_eq!(notices[0].key, "band");
}

#[test]
fn a_tablet_too_thin_for_pitts_fit_with_any_band_moves_its_height() {
    // D = 100 mm, t = 0.1 mm: t/D = 0.001, far below the 0.0229 at which a band W = 0.9 t has a
    // positive bracket ((2.84 + 3.15·0.9) t/D − 0.126/0.9 + 0.01 > 0 ⇔ t/D > 0.13/5.675).
    let q = "shape=biconvex&test=diametral&r=50&h=0.1&band=0.05";
    let (p, notices) = check_link(q).unwrap();
    assert_eq!(p.radius_mm, 50.0);
    // Raised to where W = 2/3 h is enough: t/D > 0.179/4.94 = 0.03623, so h > 3.623 mm, +5 %.
    assert_eq!(p.height_mm, 3.8);
    assert!(
        notices
            .iter()
            .any(|n| n.key == "h" && n.code == "height_too_thin"),
        "{notices:?}"
    );
}

#[test]
fn the_tablet_under_the_platens_is_one_of_the_batch() {
    let (p, notices) = check_link("shape=cylinder&test=diametral&batch=3&tablet=5").unwrap();
    assert_eq!((p.batch, p.tablet), (3, 3));
    assert_eq!(notices.len(), 1, "{notices:?}");
    assert_eq!(notices[0].key, "tablet");
    assert_eq!(notices[0].message, "tablet = 5 is outside 0 … 3; used 3");
    // Without a batch there is only the nominal tablet, 0.
    let (p, notices) = check_link("shape=cylinder&test=diametral&batch=0&tablet=2").unwrap();
    assert_eq!((p.batch, p.tablet), (0, 0));
    assert_eq!(notices.len(), 1, "{notices:?}");
    assert_eq!(notices[0].message, "tablet = 2 is outside 0 … 0; used 0");
    // A smaller batch set from a control takes the tablet with it, and says so.
    let (current, _) = parse_query("shape=cylinder&test=diametral&batch=10&tablet=7");
    assert_eq!(current.tablet, 7);
    let (p, notices) = update(&current, &[("batch".into(), "3".into())]);
    assert_eq!((p.batch, p.tablet), (3, 3));
    assert!(notices.iter().any(|n| n.key == "tablet"), "{notices:?}");
}

/// A value from 10^lo to 10^hi, written to 3 significant digits as a user would.
fn typed(lo: f64, hi: f64) -> impl Strategy<Value = String> {
    (lo..hi).prop_map(|e: f64| format!("{:.2e}", 10f64.powf(e)))
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    #[test]
    fn a_link_loses_no_more_than_its_offending_key(
        shape in prop::sample::select(vec!["sphere", "cylinder", "biconvex"]),
        test in prop::sample::select(vec!["axial", "diametral"]),
        r in typed(-2.0, 1.7),
        h in typed(-1.0, 1.7),
        band in typed(-2.0, 1.7),
        batch in 0usize..=60,
        tablet in 0usize..=60,
    ) {
        let q = format!(
            "shape={shape}&test={test}&r={r}&h={h}&band={band}&batch={batch}&tablet={tablet}"
        );
        match check_link(&q) {
            Ok((p, _)) => prop_assert!(p.tablet <= p.batch, "{}: {:?}", q, p),
            Err(e) => prop_assert!(false, "{}", e),
        }
    }
}
