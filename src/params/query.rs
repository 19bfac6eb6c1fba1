//! The URL codec: a query string in, the canonical share-link query out; and the shell's own
//! link keys, which the parser passes over.

use super::parse::parse;
use super::row::{Effect, Spec};
use super::table::PARAMS;
use super::{Notice, Params};

/// Parses a URL query string (with or without the leading `?`).
pub fn parse_query(query: &str) -> (Params, Vec<Notice>) {
    let q = query.strip_prefix('?').unwrap_or(query);
    let pairs: Vec<(String, String)> = form_urlencoded::parse(q.as_bytes())
        .map(|(k, v)| (k.into_owned(), v.into_owned()))
        .collect();
    parse(&pairs)
}

impl Params {
    /// The canonical share-link query: every key of the table, in table order.
    pub fn to_query(&self) -> String {
        self.to_query_of(|_| true)
    }

    /// The canonical query of the rows `include` picks, in table order (a kept batch's:
    /// [`super::kept_query`]).
    pub fn to_query_of(&self, include: impl Fn(&Spec) -> bool) -> String {
        let mut out = form_urlencoded::Serializer::new(String::new());
        for s in PARAMS.iter().filter(|s| include(s)) {
            if s.omit != Some(s.get(self)) {
                out.append_pair(s.key, &s.text(self));
            }
        }
        out.finish()
    }

    /// The key/value pairs of the canonical state, for merging a partial update over it.
    pub fn to_pairs(&self) -> Vec<(String, String)> {
        PARAMS
            .iter()
            .map(|s| (s.key.to_string(), s.text(self)))
            .collect()
    }

    /// The values of the rows of one effect, as text: equal texts, equal values.
    pub fn texts_of(&self, effect: Effect) -> Vec<String> {
        PARAMS
            .iter()
            .filter(|s| s.effect == effect)
            .map(|s| s.text(self))
            .collect()
    }

    /// True when `other` differs from `self` in the camera at most: nothing to recompute.
    pub fn same_but_view(&self, other: &Params) -> bool {
        PARAMS
            .iter()
            .filter(|s| s.effect != Effect::View)
            .all(|s| s.get(self) == s.get(other))
    }
}
