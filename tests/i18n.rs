//! The catalogue of the tables' strings, notice codes with arguments, and the CSV's style.

use std::collections::{BTreeMap, BTreeSet};

use tablet_crushing_lab::export::{curves_to_csv, curves_to_csv_styled, CsvStyle};
use tablet_crushing_lab::i18n::{english, notice_template, render, Arg, Catalogue};
use tablet_crushing_lab::model::compute;
use tablet_crushing_lab::params::{parse_query, update, Params};
use tablet_crushing_lab::text::NoticeCode;

/// The `{name}` placeholders of a template.
fn placeholders(t: &str) -> BTreeSet<String> {
    let mut out = BTreeSet::new();
    let mut rest = t;
    while let Some(i) = rest.find('{') {
        let after = &rest[i + 1..];
        match after.find('}') {
            Some(j)
                if after[..j]
                    .chars()
                    .all(|c| c.is_ascii_alphanumeric() || c == '_') =>
            {
                if j > 0 {
                    out.insert(after[..j].to_string());
                }
                rest = &after[j + 1..];
            }
            _ => rest = after,
        }
    }
    out
}

fn json_file(name: &str) -> BTreeMap<String, String> {
    let path = format!("{}/www/i18n/{name}.json", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
    serde_json::from_str(&text).unwrap_or_else(|e| panic!("{path}: {e}"))
}

/// A language's catalogue: the page's texts, and the explanation's prose fetched when it opens.
fn catalogue_file(lang: &str) -> BTreeMap<String, String> {
    let mut all = json_file(lang);
    all.extend(json_file(&format!("{lang}.explain")));
    all
}

#[test]
fn the_explanations_prose_is_in_its_own_file_and_only_there() {
    for lang in ["de", "es", "fr"] {
        let page = json_file(lang);
        let prose = json_file(&format!("{lang}.explain"));
        assert!(
            prose.len() > 30,
            "{lang}.explain.json: {} texts",
            prose.len()
        );
        // The panels that load later: the explanation, the stress map (issue 34) and the batch
        // panel (issue 33), but for the core's line under the view (ui.batch_tablet_line).
        let later = |k: &String| {
            k.starts_with("explain.")
                || k.starts_with("stress.")
                || (k.starts_with("ui.batch_") && k != "ui.batch_tablet_line")
        };
        assert!(prose.keys().all(later), "{lang}.explain.json");
        assert!(!page.keys().any(later), "{lang}.json");
    }
}

#[test]
fn ids_are_unique_and_cover_every_row() {
    let all = english();
    let ids: BTreeSet<&str> = all.iter().map(|(k, _)| k.as_str()).collect();
    assert_eq!(ids.len(), all.len(), "duplicate ids");
    for s in tablet_crushing_lab::params::PARAMS {
        assert!(
            ids.contains(format!("param.{}.label", s.key).as_str()),
            "{}",
            s.key
        );
    }
    for o in tablet_crushing_lab::report::OUTPUTS {
        if o.section != tablet_crushing_lab::report::Section::Data {
            let id = if o.label.0 == o.label.1 {
                format!("output.{}.label", o.name)
            } else {
                format!("output.{}.label.sphere", o.name)
            };
            assert!(ids.contains(id.as_str()), "{id}");
        }
    }
    for code in NoticeCode::ALL {
        assert!(ids.contains(format!("notice.{}", code.id()).as_str()));
    }
    assert!(ids.contains("warning.paper-yield-jump.message"));
    assert!(ids.contains("chart.height.y"));
    assert!(ids.contains("chart.displacement.y.cylinder"));
    assert!(ids.contains("output.displacement.label.cylinder"));
}

/// The missing-key test of the Rust tables: every language has every id English has (rows added
/// later included), with the same placeholders.
#[test]
fn every_language_has_every_id_with_its_placeholders() {
    for lang in ["de", "es", "fr"] {
        let file = catalogue_file(lang);
        let mut missing = Vec::new();
        for (id, en) in english() {
            match file.get(&id) {
                None => missing.push(id),
                Some(t) => assert_eq!(
                    placeholders(t),
                    placeholders(en),
                    "{lang} {id}: placeholders differ"
                ),
            }
        }
        assert!(
            missing.is_empty(),
            "{lang} lacks {} ids: {missing:?}",
            missing.len()
        );
    }
}

#[test]
fn a_catalogue_translates_known_ids_and_falls_back_to_english() {
    let c = Catalogue::new([
        (
            "param.E.label".to_string(),
            "Elastizitätsmodul E".to_string(),
        ),
        ("no.such.id".to_string(), "x".to_string()),
    ]);
    assert_eq!(c.len(), 2);
    assert_eq!(
        c.get("param.E.label", "Young's modulus E"),
        "Elastizitätsmodul E"
    );
    assert_eq!(
        c.get("param.nu.label", "Poisson ratio γ"),
        "Poisson ratio γ"
    );
}

#[test]
fn a_catalogue_finds_every_id_of_a_whole_language_and_keeps_the_first_of_a_repeated_one() {
    // A real catalogue, in its file's order (not sorted): each id gives its own text.
    let de: serde_json::Map<String, serde_json::Value> =
        serde_json::from_str(include_str!("../www/i18n/de.json")).unwrap();
    let pairs: Vec<(String, String)> = de
        .iter()
        .filter_map(|(k, v)| Some((k.clone(), v.as_str()?.to_string())))
        .collect();
    let c = Catalogue::new(pairs.clone());
    assert_eq!(c.len(), pairs.len());
    for (id, text) in &pairs {
        assert_eq!(c.get(id, "English"), text, "{id}");
    }
    assert_eq!(c.get("no.such.id", "English"), "English");
    // An id given twice has its first text.
    let twice = Catalogue::new([
        ("b".to_string(), "first".to_string()),
        ("a".to_string(), "A".to_string()),
        ("b".to_string(), "second".to_string()),
    ]);
    assert_eq!(twice.get("b", "English"), "first");
    assert_eq!(twice.get("a", "English"), "A");
}

#[test]
fn notices_carry_their_code_and_canonical_arguments() {
    let (_, n) = parse_query("F=1e9");
    assert_eq!(n.len(), 1);
    assert_eq!(n[0].code, "out_of_range");
    let given = n[0].args.iter().find(|(k, _)| *k == "given").unwrap();
    assert_eq!(
        given.1,
        Arg::Typed {
            typed: 1e9,
            unit: "N"
        }
    );
    assert_eq!(
        n[0].message,
        render(notice_template("out_of_range"), &n[0].args)
    );
    assert!(
        n[0].message.starts_with("F = 1e9 N is outside 0 N … "),
        "{}",
        n[0].message
    );

    // Every notice of a set of bad inputs has a known code and fills all its placeholders.
    let bad = [
        "E=abc",
        "E=3&E=abc",
        "shape=cube",
        "modes=2.5",
        "cut=maybe",
        "nu=0.9",
        "zzz=1",
        "preset=lactose-cylinder-4mm&shape=sphere",
    ];
    let mut codes = BTreeSet::new();
    for q in bad {
        let (_, notices) = parse_query(q);
        assert!(!notices.is_empty(), "{q}");
        for n in notices {
            let t = notice_template(n.code.id());
            assert!(!t.is_empty(), "{q}: unknown code {}", n.code);
            let names: BTreeSet<String> = n.args.iter().map(|(k, _)| k.to_string()).collect();
            assert_eq!(placeholders(t), names, "{q}: {}", n.code);
            assert!(!n.message.contains('{'), "{q}: {}", n.message);
            codes.insert(n.code.id());
        }
    }
    assert!(codes.len() >= 7, "{codes:?}");
    // A typed value goes through the same path. A decimal comma that cannot mean anything else
    // is read in every language; one that could be a thousands separator is said.
    let (p, n) = update(&Params::default(), &[("nu".into(), "0,35".into())]);
    assert!(n.is_empty(), "{n:?}");
    assert_eq!(p.poisson_ratio, 0.35);
    let (p, n) = update(&Params::default(), &[("E".into(), "1,500".into())]);
    assert_eq!(n[0].code, "ambiguous_comma");
    let kept = Params::default().youngs_modulus_mpa;
    assert_eq!(
        n[0].message,
        format!("E = \"1,500\" could be 1.5 or 1500: write it with a point or without the comma; kept {kept}")
    );
    assert_eq!(p.youngs_modulus_mpa, kept);
}

#[test]
fn csv_in_the_decimal_comma_style_says_so_and_holds_the_same_numbers() {
    let (p, _) = parse_query("preset=kostrolith-sphere&F=3");
    let out = compute(&p).unwrap();
    let plain = curves_to_csv(&p, &out.state, &out.curves, None);
    let styled = curves_to_csv_styled(
        &p,
        &out.state,
        &out.curves,
        None,
        CsvStyle::for_decimal_comma(true),
    );
    assert!(
        plain.contains("\n# format,\"separator=,\",decimal=.\n"),
        "{plain:.300}"
    );
    assert!(
        styled.contains("\n# format;\"separator=;\";decimal=,\n"),
        "{styled:.300}"
    );
    // The query stays canonical (dot decimals, its own commas untouched).
    assert!(styled.contains(&format!("# query;{}\n", p.to_query())));
    let rows = |csv: &str, sep: char| -> Vec<Vec<String>> {
        let header = csv.lines().position(|l| l.starts_with("force_N")).unwrap();
        csv.lines()
            .skip(header + 1)
            .map(|l| l.split(sep).map(String::from).collect())
            .collect()
    };
    let (a, b) = (rows(&plain, ','), rows(&styled, ';'));
    assert_eq!(a.len(), b.len());
    assert!(
        b.iter().any(|r| r.iter().any(|f| f.contains(','))),
        "decimal commas"
    );
    for (ra, rb) in a.iter().zip(&b) {
        assert_eq!(ra.len(), 6);
        assert_eq!(rb.len(), 6);
        for (fa, fb) in ra.iter().zip(rb) {
            assert!(!fb.contains('.'), "{fb}");
            assert_eq!(*fa, fb.replace(',', "."));
        }
    }
    let f_line = styled
        .lines()
        .find(|l| l.starts_with("# param;F;"))
        .unwrap();
    assert_eq!(f_line, "# param;F;3;N;Platen force F");
    let e_line = styled
        .lines()
        .find(|l| l.starts_with("# output;displacement;"))
        .unwrap();
    assert_eq!(
        e_line,
        format!(
            "# output;displacement;{};mm",
            out.state.displacement_mm.to_string().replace('.', ",")
        )
    );
}

/// The shell's ids: the keys of www/i18n/en.js, en-notices.js, en-stress.js (the stress map's)
/// and en-batch.js (the batch panel's)
/// and the data-i18n ids of index.html and of the explanation's prose.
fn shell_ids() -> BTreeSet<String> {
    let root = env!("CARGO_MANIFEST_DIR");
    let mut ids = BTreeSet::new();
    let en = std::fs::read_to_string(format!("{root}/www/i18n/en.js")).unwrap()
        + &std::fs::read_to_string(format!("{root}/www/i18n/en-notices.js")).unwrap()
        + &std::fs::read_to_string(format!("{root}/www/i18n/en-stress.js")).unwrap()
        + &std::fs::read_to_string(format!("{root}/www/i18n/en-batch.js")).unwrap()
        + &std::fs::read_to_string(format!("{root}/www/i18n/en-explain.js")).unwrap();
    for line in en.lines() {
        let line = line.trim_start();
        if let Some(rest) = line.strip_prefix('\'') {
            if let Some(end) = rest.find("':") {
                ids.insert(rest[..end].to_string());
            }
        }
    }
    // The static page, and the explanation's structure (www/teach/explainbody.js: its words are
    // in en-explain.js above).
    let html = std::fs::read_to_string(format!("{root}/index.html")).unwrap()
        + &std::fs::read_to_string(format!("{root}/www/teach/explainbody.js")).unwrap();
    for attr in [
        "data-i18n=\"",
        "data-i18n-title=\"",
        "data-i18n-aria-label=\"",
    ] {
        for (i, _) in html.match_indices(attr) {
            let rest = &html[i + attr.len()..];
            ids.insert(rest[..rest.find('"').unwrap()].to_string());
        }
    }
    ids
}

/// A language lists no id that neither the tables, the shell's sentences nor the page has (a
/// renamed or removed row leaves none behind).
#[test]
fn no_language_keeps_an_id_english_no_longer_has() {
    let shell = shell_ids();
    assert!(shell.contains("ui.copy_link") && shell.contains("explain.pde.p3"));
    assert!(shell.contains("ui.canvas_label") && shell.contains("notice.screen_unknown"));
    let core: BTreeSet<String> = english().into_iter().map(|(k, _)| k).collect();
    assert!(
        shell.is_disjoint(&core),
        "{:?}",
        shell.intersection(&core).collect::<Vec<_>>()
    );
    for lang in ["de", "es", "fr"] {
        let file = catalogue_file(lang);
        let stale: Vec<&String> = file
            .keys()
            .filter(|k| !core.contains(*k) && !shell.contains(*k))
            .collect();
        assert!(stale.is_empty(), "{lang}: {stale:?}");
        let missing: Vec<&String> = shell.iter().filter(|k| !file.contains_key(*k)).collect();
        assert!(missing.is_empty(), "{lang} lacks {missing:?}");
        println!("{lang}: {} ids", file.len());
    }
    println!(
        "English: {} of the tables, {} of the shell",
        core.len(),
        shell.len()
    );
}

/// Every id the views ask for exists in the catalogue: in the diametral test (its own labels,
/// captions and spoken phrases) and for a biconvex tablet (the sphere's texts), so no text of
/// issue 14 stays English for want of an id.
#[test]
fn every_view_asks_for_ids_the_catalogue_has_in_every_shape_and_test() {
    use tablet_crushing_lab::contact::{LoadTest, Shape};
    use tablet_crushing_lab::i18n::output_label_for;
    use tablet_crushing_lab::report::OUTPUTS;
    use tablet_crushing_lab::views::{charts_in, readouts, spoken_in, SpokenPart};
    let ids: BTreeSet<String> = english().into_iter().map(|(k, _)| k).collect();
    // Every id of the catalogue reads as itself in marks: a text the views show that is not
    // marked was asked for under an id no catalogue has (it fell back to English).
    let marked = Catalogue::new(ids.iter().map(|id| (id.clone(), format!("⟦{id}⟧"))));
    let mut asked: Vec<String> = Vec::new();
    let mut unmarked: Vec<String> = Vec::new();
    let mut see = |text: &str| match text.strip_prefix('⟦').and_then(|t| t.strip_suffix('⟧')) {
        Some(id) => asked.push(id.to_string()),
        None => unmarked.push(text.to_string()),
    };
    for q in [
        "",
        "shape=cylinder",
        "shape=biconvex",
        "shape=cylinder&test=diametral&F=40",
        "shape=biconvex&test=diametral&F=40",
    ] {
        let (p, _) = parse_query(q);
        let out = compute(&p).unwrap();
        for c in charts_in(p.shape, p.yield_convention, p.effective_test(), &marked) {
            see(c.caption);
            see(c.x_label);
            see(c.y_label);
            c.series.iter().for_each(|s| see(s.label));
        }
        for part in spoken_in(&out.state, &marked) {
            match part {
                SpokenPart::Number { phrase, .. } => see(&phrase),
                SpokenPart::Text { text } => see(&text),
            }
        }
        for r in readouts(&out.state, &marked) {
            see(&r.label);
            r.text.iter().for_each(|t| see(t));
        }
    }
    assert!(
        unmarked.is_empty(),
        "texts the views show without an id: {unmarked:?}"
    );
    for o in OUTPUTS {
        for shape in Shape::ALL {
            for test in LoadTest::ALL {
                asked.push(output_label_for(o, shape, test).0);
            }
        }
    }
    assert!(asked
        .iter()
        .any(|id| id == "chart.radius.caption.diametral"));
    assert!(asked.iter().any(|id| id == "spoken.displacement.diametral"));
    let missing: BTreeSet<&String> = asked
        .iter()
        .filter(|id| !ids.contains(*id))
        // Data rows' labels are the API's and the CSV's only: they have no id.
        .filter(|id| {
            !OUTPUTS.iter().any(|o| {
                o.section == tablet_crushing_lab::report::Section::Data
                    && id.starts_with(&format!("output.{}.label", o.name))
            })
        })
        .collect();
    assert!(
        missing.is_empty(),
        "ids the views ask for but no catalogue has: {missing:?}"
    );
}

#[test]
fn the_batch_csv_takes_the_decimal_comma_style_too() {
    use tablet_crushing_lab::session::Session;
    let s = Session::open("preset=lactose-cylinder-4mm&test=diametral&batch=3");
    let plain = s.export_batch_csv().unwrap();
    let styled = s
        .export_batch_csv_styled(CsvStyle::for_decimal_comma(true))
        .unwrap();
    assert!(
        plain.contains("\n# format,\"separator=,\",decimal=.\n"),
        "{plain}"
    );
    assert!(
        styled.contains("\n# format;\"separator=;\";decimal=,\n"),
        "{styled}"
    );
    let rows = |csv: &str, sep: char| -> Vec<Vec<String>> {
        csv.lines()
            .filter(|l| !l.starts_with('#'))
            .map(|l| l.split(sep).map(String::from).collect())
            .collect()
    };
    let (a, b) = (rows(&plain, ','), rows(&styled, ';'));
    assert_eq!(a.len(), 4);
    assert_eq!(a.len(), b.len());
    assert!(b[1..].iter().all(|r| r[1].contains(',')), "{styled}");
    for (ra, rb) in a.iter().zip(&b) {
        assert_eq!(ra.len(), 3);
        for (fa, fb) in ra.iter().zip(rb) {
            assert_eq!(*fa, fb.replace(',', "."));
        }
    }
}

#[test]
fn an_echoed_placeholder_in_an_argument_is_not_filled_again() {
    use tablet_crushing_lab::i18n::{render, Arg, Args};
    let args = Args(vec![
        ("given", Arg::text("{used}")),
        ("used", Arg::Number(2.0)),
    ]);
    assert_eq!(
        render("{given} → {used}, {other}", &args),
        "{used} → 2, {other}"
    );
    assert_eq!(render("{", &args), "{");
    assert_eq!(render("a {used", &args), "a {used");
}

/// Significant digits of each number in `text` (`113.1` → 4, `4295000000` → 10, `1.5e-7` → 2):
/// leading zeros do not count, trailing zeros of a whole number written out do.
fn significant_digit_counts(text: &str) -> Vec<usize> {
    let mut counts = Vec::new();
    let bytes: Vec<char> = text.chars().collect();
    let mut i = 0;
    while i < bytes.len() {
        if !bytes[i].is_ascii_digit() {
            i += 1;
            continue;
        }
        let start = i;
        while i < bytes.len() && (bytes[i].is_ascii_digit() || bytes[i] == '.') {
            i += 1;
        }
        let mantissa: String = bytes[start..i].iter().collect();
        // Skip an exponent: it is not a significant digit.
        if i < bytes.len() && bytes[i] == 'e' {
            i += 1;
            while i < bytes.len()
                && (bytes[i] == '-' || bytes[i] == '+' || bytes[i].is_ascii_digit())
            {
                i += 1;
            }
        }
        let digits: String = mantissa.chars().filter(char::is_ascii_digit).collect();
        let mut significant = digits.trim_start_matches('0');
        if mantissa.contains('.') {
            significant = significant.trim_end_matches('0');
        }
        counts.push(significant.len());
    }
    counts
}

#[test]
fn notice_numbers_show_four_significant_digits_and_the_params_keep_the_exact_value() {
    // The Kostrolith sphere: F ≤ 48.904… N, where it is flattened by its radius.
    let (p, n) = parse_query("preset=kostrolith-sphere&F=150");
    assert_eq!(n.len(), 1, "{n:?}");
    assert_eq!(
        n[0].message, "F = 150 N is outside 0 N … 48.9 N; used 48.9 N",
        "the sentence rounds"
    );
    assert!(
        (p.force_n - 48.904_215_625_026_42).abs() < 1e-9,
        "the params keep the exact limit: {}",
        p.force_n
    );
    // What the user typed is echoed as typed, to 6 significant digits.
    let (_, n) = parse_query("preset=kostrolith-sphere&F=150.123456789");
    assert!(
        n[0].message.starts_with("F = 150.123 N is outside"),
        "{}",
        n[0].message
    );
    // A kept value that is a number (a link's 17 digits) reads as one.
    let (_, n) = parse_query("r=0.048278795001384045&r=Infinity");
    assert!(n[0].message.ends_with("kept 0.0482788"), "{}", n[0].message);
    // Every number of a notice has at most 6 significant digits (4 as written, 6 as given).
    let links = [
        "shape=cylinder&test=diametral&F=1500",
        "seed=99999999999",
        "seed=12.5",
        "E=1e9",
        "E=0.000000123456789",
        "nu=0.987654321",
        "shape=biconvex&r=5&h=0.333333333&band=0.5",
        "shape=biconvex&r=4.7777777&h=3.33333333&band=7",
        "shape=biconvex&test=diametral&r=5&h=0.3&band=0.1",
        "F=123456.789&shape=sphere",
        "F=-0.33333333333",
        "h=7.442450350952156e-115",
        "r=0.048278795001384045&r=Infinity",
        "h=abc&h=0.123456789012",
    ];
    for q in links {
        let (_, notices) = parse_query(q);
        assert!(!notices.is_empty(), "{q}");
        for notice in &notices {
            for (name, arg) in notice.args.iter() {
                let text = arg.english();
                for digits in significant_digit_counts(&text) {
                    assert!(digits <= 6, "{q}: {name} = {text} in {}", notice.message);
                }
            }
        }
    }
}

/// The exercise player's catalogues (www/i18n/exercise/<lang>.json) have every sentence of its
/// English (src/exercise/texts.rs), with the same placeholders, and no other.
#[test]
fn every_language_has_the_exercise_players_sentences() {
    use tablet_crushing_lab::exercise::texts::PLAYER_TEXTS;
    let english: BTreeMap<&str, &str> = PLAYER_TEXTS.iter().copied().collect();
    assert_eq!(english.len(), PLAYER_TEXTS.len(), "duplicate ids");
    for lang in ["de", "es", "fr"] {
        let file = json_file(&format!("exercise/{lang}"));
        let ids: BTreeSet<&str> = file.keys().map(String::as_str).collect();
        assert_eq!(ids, english.keys().copied().collect(), "{lang}");
        for (id, text) in &file {
            assert_eq!(
                placeholders(text),
                placeholders(english[id.as_str()]),
                "{lang}: {id}"
            );
            assert_ne!(
                text.as_str(),
                english[id.as_str()],
                "{lang}: {id} is English"
            );
        }
    }
}
