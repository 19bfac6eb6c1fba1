//! The one guard of what a link promises (issue 31): its `lock=` holds on every path a value can
//! come in by, its `hide=` on every path one goes out by. A change comes from a [`Source`]:
//!
//! ```text
//! Page   the page's own inputs: controls, keys, charts, the in-page API, a file opened or
//!        dropped, the batch, the screens, Reset. Locked keys are refused with a notice; the
//!        rest is merged with the locked keys held at their values, and a change that would
//!        still move one (a reload of the material, a cross-field clamp) is refused whole.
//! Crush  a played crush: as the page, but it may move the force rows (F, unload) of a locked
//!        force: it runs the author's crush and comes back to them (Session::restore_locked).
//! Host   the course page (the message API): the author. Not filtered; the locked keys then
//!        hold at the host's values.
//! ```

use crate::params::key;
use crate::params::{spec, Kind, Notice, Params, Value};
use crate::text::{parse_number, Arg, NoticeCode};
use crate::views::{Hide, Lock};

/// Who asks for a change.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Source {
    Page,
    Crush,
    Host,
}

impl Source {
    /// `page`, `crush` or `host` (the wasm boundary's names); anything else is the page.
    pub fn from_id(id: &str) -> Source {
        match id {
            "crush" => Source::Crush,
            "host" => Source::Host,
            _ => Source::Page,
        }
    }
}

/// The lock and what is hidden, and the values the locked keys hold.
#[derive(Clone, Debug)]
pub struct Guard {
    pub lock: Lock,
    pub hide: Hide,
    /// The locked keys' values: the link's, or the host's last.
    held: Params,
    /// Whether the host set the state (then `held` is the host's last state).
    by_host: bool,
}

impl Guard {
    /// The guard of a link `query` opened on `params`.
    pub fn new(query: &str, params: &Params) -> Guard {
        let hide = Hide::from_query(query);
        let lock = Lock::from_query(query, &hide);
        Guard {
            lock,
            hide,
            held: params.clone(),
            by_host: false,
        }
    }

    /// The locked keys that `source` may not move.
    fn held_keys(&self, source: Source) -> impl Iterator<Item = &'static str> + '_ {
        self.lock
            .table_keys()
            .filter(move |k| !(source == Source::Crush && spec(k).is_some_and(|s| s.force)))
    }

    /// The part of `partial` that `source` may apply, and the notices of what it may not.
    pub fn admit(
        &self,
        partial: &[(String, String)],
        source: Source,
    ) -> (Vec<(String, String)>, Vec<Notice>) {
        if source == Source::Host {
            return (partial.to_vec(), Vec::new());
        }
        let mut allowed = Vec::new();
        let mut refused: Vec<Notice> = Vec::new();
        for (k, v) in partial {
            let held = self.held_keys(source).any(|h| h == k);
            if !held {
                allowed.push((k.clone(), v.clone()));
            } else if !refused.iter().any(|n| &n.key == k) {
                refused.push(self.lock.refusal(k));
            }
        }
        (allowed, refused)
    }

    /// The pairs that hold the locked keys at their values, merged into a change of `source`.
    pub fn held_pairs(&self, source: Source) -> Vec<(String, String)> {
        if source == Source::Host {
            return Vec::new();
        }
        self.held_keys(source)
            .filter_map(|k| spec(k).map(|s| (k.to_string(), s.text(&self.held))))
            .collect()
    }

    /// The first locked key that `params` would move (`source` may not), if any. A preset that
    /// becomes the custom material because an unlocked material value changed is no move: the
    /// material's values are what the lock holds.
    pub fn moved(&self, params: &Params, source: Source) -> Option<&'static str> {
        if source == Source::Host {
            return None;
        }
        self.held_keys(source).find(|k| {
            let s = spec(k).expect("a key of the table");
            let (now, was) = (s.get(params), s.get(&self.held));
            match (now, was) {
                (Value::Number(a), Value::Number(b)) => a.to_bits() != b.to_bits(),
                (Value::Choice("custom"), Value::Choice(_)) if *k == key::PRESET => false,
                (a, b) => a != b,
            }
        })
    }

    /// Whether the value `text` of key `key` differs from the one the lock holds (a key the
    /// lock does not hold never does).
    pub fn would_change(&self, key: &str, text: &str) -> bool {
        let Some(s) = spec(key).filter(|s| self.lock.locks(s.key)) else {
            return false;
        };
        match (s.kind, s.get(&self.held)) {
            (Kind::Number { .. }, Value::Number(held)) => parse_number(text.trim()) != Some(held),
            _ => s.text(&self.held) != text.trim(),
        }
    }

    /// The locked key that keeps a file from being opened, if one does
    /// ([`crate::views::lock::FILE_KEYS`]).
    pub fn file_blocked_by(&self) -> Option<&'static str> {
        self.lock.file_blocked_by()
    }

    /// The values the locked keys hold.
    pub fn held(&self) -> &Params {
        &self.held
    }

    /// The host set these params: the locked keys hold at them from now on, and Reset returns
    /// to them ([`Guard::host_state`]).
    pub fn hold(&mut self, params: &Params) {
        self.held = params.clone();
        self.by_host = true;
    }

    /// The state the host last set, if it set one: the author's, which Reset returns to.
    pub fn host_state(&self) -> Option<&Params> {
        self.by_host.then_some(&self.held)
    }
}

/// The notice of a change refused whole because it would move the locked `by` (`key`: the
/// first key it asked to change).
pub fn moved_notice(key: &str, by: &str) -> Notice {
    Notice::new(
        key,
        NoticeCode::LockedChange,
        vec![("key", Arg::text(key)), ("by", Arg::text(by))],
    )
}

/// The notice of a file not opened because the lock holds `key`.
pub fn file_notice(file: &str, key: &str) -> Notice {
    Notice::new(
        "import",
        NoticeCode::ImportLocked,
        vec![("file", Arg::text(file)), ("key", Arg::text(key))],
    )
}
