//! One fact, one place (docs: design.md): formulas that several laws share are written once in
//! `src/` and called by the others, so that a correction lands everywhere at once.

use std::path::Path;

/// The Rust sources under `dir`, with their paths.
fn sources(dir: &Path, out: &mut Vec<(String, String)>) {
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        if path.is_dir() {
            sources(&path, out);
        } else if path.extension().is_some_and(|e| e == "rs") {
            let text = std::fs::read_to_string(&path).unwrap();
            out.push((path.display().to_string(), text));
        }
    }
}

/// The lines of `src/` (comments left out, spaces removed) that contain all of `parts`.
fn code_lines_with(parts: &[&str]) -> Vec<String> {
    let mut files = Vec::new();
    sources(
        &Path::new(env!("CARGO_MANIFEST_DIR")).join("src"),
        &mut files,
    );
    let mut hits = Vec::new();
    for (path, text) in files {
        for (i, line) in text.lines().enumerate() {
            let code: String = line
                .split("//")
                .next()
                .unwrap_or("")
                .chars()
                .filter(|c| !c.is_whitespace())
                .collect();
            if parts.iter().all(|p| code.contains(p)) {
                hits.push(format!("{path}:{}: {}", i + 1, line.trim()));
            }
        }
    }
    hits
}

#[test]
fn the_effective_modulus_is_computed_in_one_place() {
    // E* = E/(1−γ²) against a rigid platen (science.md §1), in any spelling of γ².
    let mut hits = code_lines_with(&["/(1.0-", "poisson_ratio*poisson_ratio"]);
    hits.extend(code_lines_with(&["/(1.0-", "poisson_ratio.powi(2)"]));
    hits.extend(code_lines_with(&["/(1.0-", "nu*nu"]));
    hits.extend(code_lines_with(&["/(1.0-", "nu.powi(2)"]));
    assert_eq!(
        hits.len(),
        1,
        "E* should have one home:\n{}",
        hits.join("\n")
    );
}
