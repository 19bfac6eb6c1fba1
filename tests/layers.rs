//! The layers of `src/` import downward only, no modules import each other in a circle, and no
//! source file is over 700 lines.
//!
//! The layers are read from the table in `docs/architecture.md` (between the `layers:begin` and
//! `layers:end` marks), so the document and this check cannot disagree. The imports are read
//! from the sources with a small parser: `use crate::…` and `use super::…` trees, and `crate::…`
//! and `super::…` paths in code (comments and string literals are skipped; `super` inside an
//! inline `mod tests { … }` is that module's parent, as Rust reads it).

use std::collections::{BTreeMap, BTreeSet};
use std::fs;
use std::path::{Path, PathBuf};

const MAX_LINES: usize = 700;

/// A module path below the crate root, e.g. `["contact", "sphere"]`.
type ModPath = Vec<String>;

/// The layers of `docs/architecture.md`: top-level module → (layer number, layer name).
fn layers() -> BTreeMap<String, (usize, String)> {
    let doc =
        fs::read_to_string(root().join("docs/architecture.md")).expect("docs/architecture.md");
    let begin = doc
        .find("<!-- layers:begin -->")
        .expect("a <!-- layers:begin --> mark");
    let end = doc
        .find("<!-- layers:end -->")
        .expect("a <!-- layers:end --> mark");
    let mut out = BTreeMap::new();
    let mut number = 0;
    for line in doc[begin..end].lines() {
        // A row: | `units`, `text` | what it holds |
        let Some(first) = line.strip_prefix('|').and_then(|l| l.split('|').next()) else {
            continue;
        };
        let modules: Vec<String> = first
            .split(',')
            .filter_map(|m| {
                let m = m.trim();
                m.strip_prefix('`')?
                    .strip_suffix('`')
                    .map(|m| m.trim_end_matches('/').to_string())
            })
            .collect();
        if modules.is_empty() {
            continue;
        }
        number += 1;
        let name = modules.join(", ");
        for m in modules {
            assert!(
                out.insert(m.clone(), (number, name.clone())).is_none(),
                "docs/architecture.md names `{m}` in two layers"
            );
        }
    }
    assert!(
        out.len() >= 10,
        "too few layers read from docs/architecture.md: {out:?}"
    );
    out
}

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// Every `.rs` file under `dir`.
fn sources(dir: &Path, out: &mut Vec<PathBuf>) {
    for entry in fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        if path.is_dir() {
            sources(&path, out);
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
}

/// The module a file is: `src/contact/sphere.rs` → `contact::sphere`, `src/pde/mod.rs` → `pde`.
fn module_of(file: &Path) -> ModPath {
    let rel = file.strip_prefix(root().join("src")).unwrap();
    let mut parts: ModPath = rel
        .iter()
        .map(|c| c.to_string_lossy().trim_end_matches(".rs").to_string())
        .collect();
    if parts.last().is_some_and(|p| p == "mod" || p == "lib") {
        parts.pop();
    }
    parts
}

/// The source with comments, string and char literals blanked (so braces and paths in them do
/// not count); line breaks are kept, for the line numbers of the messages.
fn code_only(src: &str) -> String {
    let b = src.as_bytes();
    let mut out = String::with_capacity(src.len());
    let mut i = 0;
    while i < b.len() {
        let rest = &src[i..];
        if rest.starts_with("//") {
            let n = rest.find('\n').unwrap_or(rest.len());
            i += n;
        } else if rest.starts_with("/*") {
            let n = rest.find("*/").map_or(rest.len(), |n| n + 2);
            out.extend(rest[..n].chars().filter(|&c| c == '\n'));
            i += n;
        } else if rest.starts_with("r#\"") || rest.starts_with("r\"") {
            let (open, close) = if rest.starts_with("r#") {
                (3, "\"#")
            } else {
                (2, "\"")
            };
            let n = rest[open..]
                .find(close)
                .map_or(rest.len(), |n| open + n + close.len());
            out.push_str("\"\"");
            out.extend(rest[..n].chars().filter(|&c| c == '\n'));
            i += n;
        } else if b[i] == b'"' {
            let mut j = i + 1;
            while j < b.len() && b[j] != b'"' {
                j += if b[j] == b'\\' { 2 } else { 1 };
            }
            out.push_str("\"\"");
            out.extend(src[i..j.min(b.len())].chars().filter(|&c| c == '\n'));
            i = j + 1;
        } else if b[i] == b'\'' {
            // A char literal ('{', '\n', '\u{2026}'), or a lifetime ('a), which has no closing
            // quote after its first character.
            let mut chars = rest[1..].char_indices();
            let literal_len = match chars.next() {
                Some((_, '\\')) => rest[2..].find('\'').map(|n| n + 3),
                Some((_, c)) => rest[1 + c.len_utf8()..]
                    .starts_with('\'')
                    .then(|| c.len_utf8() + 2),
                None => None,
            };
            match literal_len {
                Some(n) => {
                    out.push_str("' '");
                    i += n;
                }
                None => {
                    out.push('\'');
                    i += 1;
                }
            }
        } else {
            let c = rest.chars().next().unwrap();
            out.push(c);
            i += c.len_utf8();
        }
    }
    out
}

/// Expands a use tree (`a::{b, c::{d, self}}`) into its paths, each a list of segments.
fn expand(tree: &str) -> Vec<Vec<String>> {
    // `F as G` names F; then the spaces go.
    let mut tokens = tree.split_whitespace();
    let mut tree = String::new();
    while let Some(t) = tokens.next() {
        if t == "as" {
            let alias = tokens.next().unwrap_or("");
            tree.extend(alias.chars().filter(|&c| c == ',' || c == '}'));
        } else {
            tree.push_str(t);
        }
    }
    let mut out = Vec::new();
    expand_into(&tree, &[], &mut out);
    out
}

fn expand_into(tree: &str, prefix: &[String], out: &mut Vec<Vec<String>>) {
    match tree.find('{') {
        None => {
            let mut p = prefix.to_vec();
            p.extend(tree.split("::").filter(|s| !s.is_empty()).map(String::from));
            out.push(p);
        }
        Some(open) => {
            let mut p = prefix.to_vec();
            p.extend(
                tree[..open]
                    .split("::")
                    .filter(|s| !s.is_empty())
                    .map(String::from),
            );
            let inner = &tree[open + 1..tree.rfind('}').unwrap_or(tree.len())];
            // Split the group at top-level commas.
            let (mut depth, mut start) = (0, 0);
            for (k, c) in inner.char_indices() {
                match c {
                    '{' => depth += 1,
                    '}' => depth -= 1,
                    ',' if depth == 0 => {
                        expand_into(&inner[start..k], &p, out);
                        start = k + 1;
                    }
                    _ => {}
                }
            }
            if start < inner.len() {
                expand_into(&inner[start..], &p, out);
            }
        }
    }
}

/// One import: the importing module, the imported path (from the crate root) and where.
struct Import {
    from: ModPath,
    to: Vec<String>,
    file: String,
    line: usize,
}

/// The path an import names, from the crate root; `None` for `std::…`, `self::…` and the like.
fn resolve(module: &[String], segments: &[String]) -> Option<Vec<String>> {
    let mut segs = segments
        .iter()
        .map(|s| s.trim_start_matches("r#").to_string());
    match segs.next()?.as_str() {
        "crate" => Some(segs.filter(|s| s != "self").collect()),
        "super" => {
            let mut base = module.to_vec();
            base.pop();
            let mut rest: Vec<String> = segs.collect();
            while rest.first().is_some_and(|s| s == "super") {
                rest.remove(0);
                base.pop();
            }
            base.extend(rest.into_iter().filter(|s| s != "self"));
            Some(base)
        }
        _ => None,
    }
}

/// Every import of one file.
fn imports_of(file: &Path) -> Vec<Import> {
    let src = fs::read_to_string(file).unwrap();
    let code = code_only(&src);
    let file_module = module_of(file);
    let name = file.strip_prefix(root()).unwrap().display().to_string();
    let mut out = Vec::new();
    // Inline modules (`mod tests {`): their `super` is the file's module.
    let mut inline: Vec<(String, usize)> = Vec::new();
    let mut depth = 0usize;
    let mut line = 1;
    let bytes = code.as_bytes();
    let mut i = 0;
    let module_here = |inline: &[(String, usize)]| {
        let mut m = file_module.clone();
        m.extend(inline.iter().map(|(n, _)| n.clone()));
        m
    };
    while i < bytes.len() {
        let rest = &code[i..];
        let at_word_start = i == 0
            || !(bytes[i - 1].is_ascii_alphanumeric() || matches!(bytes[i - 1], b'_' | b':'));
        let c = bytes[i];
        if c == b'\n' {
            line += 1;
        } else if c == b'{' {
            depth += 1;
        } else if c == b'}' {
            depth = depth.saturating_sub(1);
            if inline.last().is_some_and(|&(_, d)| d == depth) {
                inline.pop();
            }
        } else if at_word_start && rest.starts_with("mod ") {
            let after = rest[4..].trim_start();
            let ident: String = after
                .chars()
                .take_while(|&c| c.is_alphanumeric() || c == '_')
                .collect();
            if after[ident.len()..].trim_start().starts_with('{') {
                inline.push((ident, depth));
            }
        } else if at_word_start && rest.starts_with("use ") {
            let end = rest.find(';').unwrap_or(rest.len());
            let here = module_here(&inline);
            for path in expand(&rest[4..end]) {
                if let Some(to) = resolve(&here, &path) {
                    out.push(Import {
                        from: here.clone(),
                        to,
                        file: name.clone(),
                        line,
                    });
                }
            }
            line += rest[..end].matches('\n').count();
            i += end;
            continue;
        } else if at_word_start && (rest.starts_with("crate::") || rest.starts_with("super::")) {
            let n = rest
                .find(|c: char| !(c.is_alphanumeric() || c == '_' || c == ':'))
                .unwrap_or(rest.len());
            let segs: Vec<String> = rest[..n]
                .split("::")
                .filter(|s| !s.is_empty())
                .map(String::from)
                .collect();
            let here = module_here(&inline);
            if let Some(to) = resolve(&here, &segs) {
                out.push(Import {
                    from: here,
                    to,
                    file: name.clone(),
                    line,
                });
            }
            i += n;
            continue;
        }
        i += 1;
    }
    out
}

/// The longest prefix of `path` that is a module of `src/`.
fn module_named(path: &[String], modules: &BTreeSet<ModPath>) -> ModPath {
    (0..=path.len())
        .rev()
        .map(|n| path[..n].to_vec())
        .find(|p| modules.contains(p))
        .unwrap_or_default()
}

/// A cycle of the graph, if it has one (depth-first search, in a fixed order).
fn find_cycle(edges: &BTreeMap<ModPath, BTreeSet<ModPath>>) -> Option<Vec<ModPath>> {
    fn visit(
        n: &ModPath,
        edges: &BTreeMap<ModPath, BTreeSet<ModPath>>,
        state: &mut BTreeMap<ModPath, u8>,
        stack: &mut Vec<ModPath>,
    ) -> Option<Vec<ModPath>> {
        state.insert(n.clone(), 1);
        stack.push(n.clone());
        for m in edges.get(n).into_iter().flatten() {
            match state.get(m) {
                Some(1) => {
                    let k = stack.iter().position(|s| s == m).unwrap();
                    let mut cycle = stack[k..].to_vec();
                    cycle.push(m.clone());
                    return Some(cycle);
                }
                Some(_) => {}
                None => {
                    if let Some(c) = visit(m, edges, state, stack) {
                        return Some(c);
                    }
                }
            }
        }
        stack.pop();
        state.insert(n.clone(), 2);
        None
    }
    let mut state = BTreeMap::new();
    for n in edges.keys() {
        if !state.contains_key(n) {
            if let Some(c) = visit(n, edges, &mut state, &mut Vec::new()) {
                return Some(c);
            }
        }
    }
    None
}

fn show(m: &[String]) -> String {
    if m.is_empty() {
        "crate".into()
    } else {
        m.join("::")
    }
}

struct Graph {
    files: Vec<PathBuf>,
    modules: BTreeSet<ModPath>,
    imports: Vec<Import>,
}

fn graph() -> Graph {
    let mut files = Vec::new();
    sources(&root().join("src"), &mut files);
    files.sort();
    let modules: BTreeSet<ModPath> = files.iter().map(|f| module_of(f)).collect();
    let imports = files.iter().flat_map(|f| imports_of(f)).collect();
    Graph {
        files,
        modules,
        imports,
    }
}

#[test]
fn every_module_of_src_is_in_a_layer_of_the_architecture_doc() {
    let layers = layers();
    let g = graph();
    for m in &g.modules {
        if let Some(top) = m.first() {
            assert!(
                layers.contains_key(top),
                "src module `{}` is in no layer of docs/architecture.md (between its layers marks)",
                show(m)
            );
        }
    }
    for top in layers.keys() {
        assert!(
            g.modules.contains(&vec![top.clone()]),
            "docs/architecture.md lists `{top}`, which is no module of src/"
        );
    }
}

#[test]
fn modules_import_only_from_their_own_layer_or_below() {
    let layers = layers();
    let g = graph();
    let mut upward = Vec::new();
    for imp in &g.imports {
        let to = module_named(&imp.to, &g.modules);
        let (Some(from_top), Some(to_top)) = (imp.from.first(), to.first()) else {
            continue;
        };
        let (Some(&(from_layer, ref from_name)), Some(&(to_layer, ref to_name))) =
            (layers.get(from_top), layers.get(to_top))
        else {
            continue; // a module in no layer fails the test above
        };
        if to_layer > from_layer {
            upward.push(format!(
                "{}:{}: `{}` (layer {from_layer}: {from_name}) imports `crate::{}` (layer {to_layer}: {to_name})",
                imp.file,
                imp.line,
                show(&imp.from),
                imp.to.join("::")
            ));
        }
    }
    assert!(
        upward.is_empty(),
        "a layer imports only from itself and the layers below (docs/architecture.md, Layers):\n{}",
        upward.join("\n")
    );
}

#[test]
fn no_modules_import_each_other_in_a_cycle() {
    let g = graph();
    // An edge between siblings below the two modules' common parent: `contact::sphere` →
    // `contact::unloading`, `views::charts` → `report` (as `views` → `report`). A module's
    // imports of its parent or its children (re-exports, `super::*` in tests) are no edges.
    let mut edges: BTreeMap<ModPath, BTreeSet<ModPath>> = BTreeMap::new();
    let mut at: BTreeMap<(ModPath, ModPath), String> = BTreeMap::new();
    for imp in &g.imports {
        let from = module_named(&imp.from, &g.modules);
        let to = module_named(&imp.to, &g.modules);
        let common = from.iter().zip(&to).take_while(|(a, b)| a == b).count();
        if common == from.len() || common == to.len() {
            continue;
        }
        let (a, b) = (from[..=common].to_vec(), to[..=common].to_vec());
        at.entry((a.clone(), b.clone()))
            .or_insert_with(|| format!("{}:{}", imp.file, imp.line));
        edges.entry(a).or_default().insert(b);
    }
    if let Some(cycle) = find_cycle(&edges) {
        let steps: Vec<String> = cycle
            .windows(2)
            .map(|w| {
                format!(
                    "  {} → {} ({})",
                    show(&w[0]),
                    show(&w[1]),
                    at[&(w[0].clone(), w[1].clone())]
                )
            })
            .collect();
        panic!(
            "modules import each other in a cycle:\n{}",
            steps.join("\n")
        );
    }
}

#[test]
fn no_source_file_is_over_700_lines() {
    let g = graph();
    let long: Vec<String> = g
        .files
        .iter()
        .filter_map(|f| {
            let n = fs::read_to_string(f).unwrap().lines().count();
            (n > MAX_LINES)
                .then(|| format!("{}: {n} lines", f.strip_prefix(root()).unwrap().display()))
        })
        .collect();
    assert!(
        long.is_empty(),
        "source files over {MAX_LINES} lines:\n{}",
        long.join("\n")
    );
}

/// The parser itself, on the forms the sources use.
#[test]
fn the_import_parser_reads_use_trees_paths_and_inline_modules() {
    assert_eq!(
        expand("crate::{a::B, c::{d, e::F as G}}"),
        vec![
            vec!["crate", "a", "B"],
            vec!["crate", "c", "d"],
            vec!["crate", "c", "e", "F"],
        ]
    );
    let m: ModPath = vec!["contact".into(), "sphere".into()];
    assert_eq!(
        resolve(&m, &["super".into(), "hertz".into()]),
        Some(vec!["contact".to_string(), "hertz".to_string()])
    );
    assert_eq!(resolve(&m, &["std".into(), "fmt".into()]), None);
    let code = code_only("let s = \"crate::i18n\"; // crate::web\nlet c = '{'; crate::x::y();");
    assert!(!code.contains("i18n") && !code.contains("web") && code.contains("crate::x::y"));
    assert_eq!(code.matches('\n').count(), 1);
}
