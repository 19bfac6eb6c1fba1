//! The README's "URL parameters" table against the Rust table it documents (issue 19): every key
//! of [`PARAMS`] and [`SHELL_KEYS`] has a row, each number's range is the row's min … max, each
//! choice lists the row's ids, and the force limit the F row states is the one the code applies.

use tablet_crushing_lab::contact::CylinderLaw;
use tablet_crushing_lab::params::{force_limit_n, parse_query, Kind, PARAMS, SHELL_KEYS};

/// The README's URL-parameter table: (keys, values cell) per row.
fn parameter_rows() -> Vec<(Vec<String>, String)> {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/README.md");
    let text = std::fs::read_to_string(path).unwrap();
    let section = text
        .split("\n## URL parameters")
        .nth(1)
        .expect("a URL parameters section")
        .split("\n## ")
        .next()
        .unwrap();
    let mut rows = Vec::new();
    for line in section.lines().filter(|l| l.starts_with("| `")) {
        let cells: Vec<&str> = line.trim_matches('|').split(" | ").collect();
        assert_eq!(cells.len(), 3, "three cells: {line}");
        let keys = backticked(cells[0]);
        rows.push((keys, cells[2].trim().to_string()));
    }
    assert!(rows.len() > 20, "the table was found: {} rows", rows.len());
    rows
}

/// The `code` spans of a cell, in order.
fn backticked(cell: &str) -> Vec<String> {
    cell.split('`')
        .skip(1)
        .step_by(2)
        .map(str::to_string)
        .collect()
}

/// Splits a cell at the commas outside parentheses (one part per key of the row).
fn parts(cell: &str) -> Vec<String> {
    let (mut out, mut depth, mut current) = (Vec::new(), 0, String::new());
    for c in cell.chars() {
        match c {
            '(' => depth += 1,
            ')' => depth -= 1,
            ',' if depth == 0 => {
                out.push(current.trim().to_string());
                current.clear();
                continue;
            }
            _ => {}
        }
        current.push(c);
    }
    out.push(current.trim().to_string());
    out
}

/// A number as the README writes it: `100 000`, `−85`, `2³²−1`.
fn number(text: &str) -> f64 {
    let t: String = text
        .chars()
        .filter(|c| !c.is_whitespace())
        .collect::<String>()
        .replace('−', "-");
    if let Some(rest) = t.strip_prefix("2³²") {
        return 2f64.powi(32) + rest.parse::<f64>().unwrap_or(0.0);
    }
    t.parse()
        .unwrap_or_else(|_| panic!("not a number: {text:?}"))
}

/// `min … max` of a values part, parenthesized remarks left out.
fn range(part: &str) -> (f64, f64) {
    let mut plain = String::new();
    let mut depth = 0;
    for c in part.chars() {
        match c {
            '(' => depth += 1,
            ')' => depth -= 1,
            _ if depth == 0 => plain.push(c),
            _ => {}
        }
    }
    let (lo, hi) = plain
        .split_once('…')
        .unwrap_or_else(|| panic!("no range in {part:?}"));
    (number(lo), number(hi))
}

#[test]
fn every_key_has_a_row_of_the_readme_with_its_range_or_choices() {
    let rows = parameter_rows();
    for s in PARAMS {
        let (keys, values) = rows
            .iter()
            .find(|(keys, _)| keys.iter().any(|k| k == s.key))
            .unwrap_or_else(|| panic!("{} has no row in the README's URL parameters", s.key));
        let i = keys.iter().position(|k| k == s.key).unwrap();
        let part = parts(values)
            .get(i)
            .cloned()
            .unwrap_or_else(|| panic!("{}: no value for key {i} in {values:?}", s.key));
        match s.kind {
            // A force's limit is the law's, not the row's: the sentence is checked below.
            Kind::Number { .. } if s.force => {}
            Kind::Number { min, max, .. } => {
                assert_eq!(range(&part), (min, max), "{}: README says {part:?}", s.key);
            }
            Kind::Choice(choices) => {
                let ids: Vec<&str> = choices.iter().map(|(id, _)| *id).collect();
                assert_eq!(backticked(values), ids, "{}: README says {values:?}", s.key);
            }
            Kind::Toggle => {
                assert_eq!(backticked(values), ["1", "0"], "{}", s.key);
            }
        }
    }
    for k in SHELL_KEYS {
        assert!(
            rows.iter().any(|(keys, _)| keys.iter().any(|x| x == k.key)),
            "the shell key {} has no row in the README",
            k.key
        );
    }
    // And no row documents a key the code does not read.
    for (keys, _) in &rows {
        for k in keys {
            assert!(
                PARAMS.iter().any(|s| s.key == k) || SHELL_KEYS.iter().any(|s| s.key == k),
                "the README documents {k}, which no table has"
            );
        }
    }
}

#[test]
fn the_cylinders_force_limit_is_the_stroke_the_readme_states() {
    let rows = parameter_rows();
    let (_, f) = rows.iter().find(|(keys, _)| keys == &["F"]).unwrap();
    // "cylinders: a stroke of <words>, <fraction>·h)".
    let after = f
        .split("cylinders: a stroke of ")
        .nth(1)
        .expect("the F row states the cylinder's limit");
    let (stated, _) = after.split_once("·h").unwrap_or_else(|| {
        panic!("the cylinder's limit is not written as a fraction of h: {after:?}")
    });
    let fraction = number(stated.rsplit(", ").next().unwrap());
    for q in [
        "preset=lactose-cylinder-4mm",
        "shape=cylinder&h=7.5&E=800&nu=0.3",
    ] {
        let (p, _) = parse_query(q);
        let per_newton = CylinderLaw::new(p.cylinder_material())
            .unwrap()
            .stroke_mm(1.0)
            .unwrap()
            .abs();
        // Eq. 1 is linear in F: the limit's stroke over the height is the stated fraction.
        let stroke_over_height = force_limit_n(&p) * per_newton / p.height_mm;
        assert!(
            (stroke_over_height / fraction - 1.0).abs() < 1e-12,
            "{q}: the limit is a stroke of {stroke_over_height}·h, the README says {fraction}·h"
        );
    }
}
