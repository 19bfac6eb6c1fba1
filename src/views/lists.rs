//! A link's comma lists (`lock=`, `hide=`, `show=`): read once, bounded. A list is the
//! author's, and a 100 kB name would fill an embedded page with the link's text.

use crate::params::Notice;
use crate::text::{Arg, NoticeCode};

/// The most names a link's list (`lock=`, `hide=`, `show=`) is read for, and the longest name:
/// a list is the author's, and a 100 kB name would fill the page with the link's text.
pub const MAX_LIST_NAMES: usize = 64;
pub const MAX_NAME_CHARS: usize = 40;

/// The names of a link's comma list, trimmed and non-empty, at most [`MAX_LIST_NAMES`] of them,
/// each cut to [`MAX_NAME_CHARS`] characters; and whether the list was cut.
pub fn list_names(list: &str) -> (Vec<String>, bool) {
    let mut cut = false;
    let mut names = Vec::new();
    for name in list.split(',').map(str::trim).filter(|n| !n.is_empty()) {
        if names.len() == MAX_LIST_NAMES {
            cut = true;
            break;
        }
        let short: String = name.chars().take(MAX_NAME_CHARS).collect();
        cut |= short.len() < name.len();
        names.push(short);
    }
    (names, cut)
}

/// The values of link key `key` in `query` (with or without `?`), each a comma list.
pub fn query_lists<'q>(query: &'q str, key: &'q str) -> impl Iterator<Item = String> + 'q {
    let q = query.strip_prefix('?').unwrap_or(query);
    form_urlencoded::parse(q.as_bytes())
        .filter(move |(k, _)| k == key)
        .map(|(_, v)| v.into_owned())
}

/// The notice of a link list cut to [`MAX_LIST_NAMES`] names of [`MAX_NAME_CHARS`] characters.
pub fn list_cut_notice(key: &'static str) -> Notice {
    Notice::new(
        key,
        NoticeCode::ListCut,
        vec![
            ("key", Arg::text(key)),
            ("names", Arg::text(MAX_LIST_NAMES.to_string())),
            ("chars", Arg::text(MAX_NAME_CHARS.to_string())),
        ],
    )
}

/// The notices of a link list `key`'s names that no table knows (each `code`'s, with its
/// `name`), and of the list cut to its limits.
pub fn list_notices(
    key: &'static str,
    code: NoticeCode,
    unknown: &[String],
    cut: bool,
) -> Vec<Notice> {
    let mut out: Vec<Notice> = unknown
        .iter()
        .map(|name| Notice::new(key, code, vec![("name", Arg::text(name.as_str()))]))
        .collect();
    if cut {
        out.push(list_cut_notice(key));
    }
    out
}
