//! The kept batch's link key `keep=` (issue 23): its text is a batch's own parameters, which
//! recompute the same batch; a text that is not one gives one notice and no kept batch, never
//! an error; the page's own parser passes the key over.

use tablet_crushing_lab::export::{kept_batch_to_csv, CsvStyle};
use tablet_crushing_lab::i18n::ENGLISH;
use tablet_crushing_lab::model::batch_of;
use tablet_crushing_lab::params::{kept_query, parse_keep, parse_query, KEEP_KEY, SHELL_KEYS};
use tablet_crushing_lab::session::Session;
use tablet_crushing_lab::text::NoticeCode;
use tablet_crushing_lab::views::KeptView;
use tablet_crushing_lab::views::NOTHING_HIDDEN;

const MCC: &str = "preset=mcc-typical&test=diametral&batch=10&seed=7&m=12";

#[test]
fn a_kept_batch_is_recomputed_from_its_text_exactly() {
    // The state under the platens (force, tablet, camera) is not in the text: not the batch's.
    let page = format!("{MCC}&tablet=3&F=20&az=40");
    let (params, notices) = parse_query(&page);
    assert!(notices.is_empty(), "{notices:?}");
    let text = kept_query(&params);
    for key in ["F=", "tablet=", "az="] {
        assert!(!text.split('&').any(|kv| kv.starts_with(key)), "{text}");
    }
    for key in [
        "preset=mcc-typical",
        "test=diametral",
        "batch=10",
        "seed=7",
        "m=12",
    ] {
        assert!(text.split('&').any(|kv| kv == key), "{key} in {text}");
    }
    let kept = parse_keep(&text).unwrap();
    let own = Session::open(&page).state().batch.clone().unwrap();
    assert_eq!(batch_of(&kept).unwrap(), own);
    // Its text is canonical: kept again, it reads the same.
    assert_eq!(kept_query(&kept), text);
}

#[test]
fn the_view_names_the_material_and_holds_the_batch() {
    let view = KeptView::new(MCC, &ENGLISH, &NOTHING_HIDDEN);
    assert!(view.notices.is_empty());
    assert_eq!(view.material.unwrap().render(), "MCC tablet (typical)");
    assert_eq!(view.seed, Some(7));
    assert_eq!(view.batch.unwrap().0.forces_n.len(), 10);
    let dcp = KeptView::new(
        "preset=dcp-typical&test=diametral&batch=10",
        &ENGLISH,
        &NOTHING_HIDDEN,
    );
    assert_eq!(dcp.material.unwrap().render(), "DCP tablet (typical)");
    // The canonical text: the preset's values written out, as in the page's own link.
    let query = dcp.query.unwrap();
    assert!(query.contains("preset=dcp-typical&E=8000&"), "{query}");
    assert_eq!(
        KeptView::new(&query, &ENGLISH, &NOTHING_HIDDEN)
            .query
            .as_deref(),
        Some(query.as_str())
    );
}

#[test]
fn a_text_that_holds_no_batch_gives_one_notice_and_no_batch() {
    for (text, code) in [
        ("", NoticeCode::KeepNoBatch),
        ("preset=mcc-typical&batch=10", NoticeCode::KeepNoBatch),
        ("preset=mcc-typical&test=diametral", NoticeCode::KeepNoBatch),
        (
            "preset=mcc-typical&test=diametral&batch=0",
            NoticeCode::KeepNoBatch,
        ),
        (
            "preset=lactose-sphere&test=diametral&batch=10",
            NoticeCode::KeepNoBatch,
        ),
        (
            "preset=mcc-typical&test=diametral&batch=abc",
            NoticeCode::KeepMalformed,
        ),
        (
            "preset=mcc-typical&test=diametral&batch=10000",
            NoticeCode::KeepMalformed,
        ),
        (
            "preset=nothing&test=diametral&batch=10",
            NoticeCode::KeepMalformed,
        ),
        ("zzz=1&test=diametral&batch=10", NoticeCode::KeepMalformed),
        ("%ZZ%%&&==", NoticeCode::KeepMalformed),
    ] {
        let notice = parse_keep(text)
            .err()
            .unwrap_or_else(|| panic!("{text:?} was kept"));
        assert_eq!(notice.code, code, "{text:?}: {}", notice.message);
        assert_eq!(notice.key, KEEP_KEY);
        assert!(
            notice.message.ends_with("no batch is kept"),
            "{}",
            notice.message
        );
        let view = KeptView::new(text, &ENGLISH, &NOTHING_HIDDEN);
        assert!(view.batch.is_none() && view.query.is_none() && view.material.is_none());
        assert_eq!(view.notices.len(), 1, "{text:?}");
        assert!(kept_batch_to_csv(text, CsvStyle::default(), &NOTHING_HIDDEN).is_none());
    }
    // A long text is quoted short: the notice is a sentence, not the text.
    let long = format!("{MCC}&E={}", "9".repeat(500));
    let notice = parse_keep(&long).unwrap_err();
    assert!(notice.message.len() < 200, "{}", notice.message);
    assert_eq!(
        notice
            .args
            .iter()
            .find(|(k, _)| *k == "key")
            .map(|(_, v)| format!("{v:?}")),
        Some("Text(\"E\")".into())
    );
}

#[test]
fn the_page_parser_passes_keep_over_and_old_links_are_unchanged() {
    assert!(SHELL_KEYS.iter().any(|k| k.key == KEEP_KEY));
    let with = format!(
        "{MCC}&keep={}",
        form_urlencoded_like("preset=dcp-typical&test=diametral&batch=10")
    );
    let (p, notices) = parse_query(&with);
    assert!(notices.is_empty(), "{notices:?}");
    assert_eq!(p, parse_query(MCC).0);
    // The page's own link is the state's: keep= is the shell's to write.
    assert_eq!(p.to_query(), parse_query(MCC).0.to_query());
}

#[test]
fn the_kept_csv_names_its_material_and_has_the_batchs_rows() {
    let csv = kept_batch_to_csv(MCC, CsvStyle::default(), &NOTHING_HIDDEN).unwrap();
    assert!(
        csv.lines().any(|l| l == "# material,MCC tablet (typical)"),
        "{csv}"
    );
    let own = Session::open(MCC).export_batch_csv().unwrap();
    let rows = |c: &str| {
        c.lines()
            .filter(|l| !l.starts_with('#'))
            .map(String::from)
            .collect::<Vec<_>>()
    };
    assert_eq!(rows(&csv), rows(&own));
    assert_eq!(rows(&csv).len(), 11);
    // The state's own batch CSV names its material too.
    assert!(
        own.lines().any(|l| l == "# material,MCC tablet (typical)"),
        "{own}"
    );
}

/// `a=b&c=d` as a value inside a query (only `=` and `&` need escaping here).
fn form_urlencoded_like(s: &str) -> String {
    s.replace('=', "%3D").replace('&', "%26")
}
