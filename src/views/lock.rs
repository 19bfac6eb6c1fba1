//! The link key `lock=`: a comma list of parameter keys the student cannot change (issue 21),
//! resolved once against the parameter table. A key whose change would change a locked one is
//! locked with it ([`super::applies::lock_implies`]: a material value locks the preset and the
//! shape, …), and a hidden parameter (`hide=`) is locked too: a student could otherwise read it
//! off a slider's position. The session holds the locked keys at their values on every path the
//! page has (`crate::session::Guard`); the host page (the message API) is the author and may set
//! them.

use crate::params::key;
use serde::Serialize;

use super::applies::Text;
use super::hide::Hide;
use super::lists::{list_names, list_notices, query_lists};
use super::state::NoticeView;
use crate::i18n::Catalogue;
use crate::params::{spec, Notice, PARAMS};
use crate::text::{Arg, NoticeCode};

/// The keys a file sets when it shows another tablet (a recognised one sets them; a shape shown
/// from a file replaces the tablet they make): where one is locked, no file is opened.
pub const FILE_KEYS: [&str; 5] = [key::SHAPE, key::R, key::H, key::BAND, key::L];

/// The keys a batch sets (its size, the tablet under the platens, the force of its ramp): where
/// one is locked, no batch is crushed.
pub const BATCH_KEYS: [&str; 3] = [key::BATCH, key::TABLET, key::F];

/// What a link locks: each locked key with the locked key that implies it (`None`: the link
/// names it, or hides it), and the names the table does not know.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Lock {
    pub keys: Vec<(&'static str, Option<&'static str>)>,
    pub unknown: Vec<String>,
    /// The list was longer than [`MAX_LIST_NAMES`] names, or a name longer than
    /// [`MAX_NAME_CHARS`].
    pub cut: bool,
}

impl Lock {
    /// The `lock=` of a URL query (several are one list) and the parameters `hide` hides.
    pub fn from_query(query: &str, hide: &Hide) -> Lock {
        let mut lock = Lock::default();
        let mut direct: Vec<&'static str> = Vec::new();
        for list in query_lists(query, "lock") {
            let (names, cut) = list_names(&list);
            lock.cut |= cut;
            for name in names {
                match spec(&name) {
                    Some(s) if !direct.contains(&s.key) => direct.push(s.key),
                    Some(_) => {}
                    None if !lock.unknown.contains(&name) => lock.unknown.push(name),
                    None => {}
                }
            }
        }
        for key in &hide.params {
            if !direct.contains(key) {
                direct.push(key);
            }
        }
        lock.keys = direct.iter().map(|k| (*k, None)).collect();
        for key in &direct {
            let row = spec(key).expect("a key of the table");
            for implied in super::applies::lock_implies(row) {
                if !lock.locks(implied) {
                    lock.keys.push((implied, Some(*key)));
                }
            }
        }
        lock
    }

    pub fn is_empty(&self) -> bool {
        self.keys.is_empty()
    }

    /// Whether the student may not change `key`.
    pub fn locks(&self, key: &str) -> bool {
        self.keys.iter().any(|(k, _)| *k == key)
    }

    /// The locked key that locks `key` with it, if another one does.
    pub fn implied_by(&self, key: &str) -> Option<&'static str> {
        self.keys
            .iter()
            .find(|(k, _)| *k == key)
            .and_then(|(_, by)| *by)
    }

    /// The locked keys in table order.
    pub fn table_keys(&self) -> impl Iterator<Item = &'static str> + '_ {
        PARAMS.iter().map(|s| s.key).filter(|k| self.locks(k))
    }

    /// The notice of a refused change of `key` (given as the input named it).
    pub fn refusal(&self, key: &str) -> Notice {
        match self.implied_by(key) {
            Some(by) => Notice::new(
                key,
                NoticeCode::LockedBy,
                vec![("key", Arg::text(key)), ("by", Arg::text(by))],
            ),
            None => Notice::new(key, NoticeCode::Locked, vec![("key", Arg::text(key))]),
        }
    }

    /// The locked key that keeps a file from being opened, if one does ([`FILE_KEYS`]).
    pub fn file_blocked_by(&self) -> Option<&'static str> {
        FILE_KEYS.into_iter().find(|k| self.locks(k))
    }

    /// Whether the lock holds a force a crush sets (F or unload).
    pub fn force_locked(&self) -> bool {
        PARAMS.iter().any(|s| s.force && self.locks(s.key))
    }

    /// The notices of the names the table does not know, and of a list cut to its limits.
    pub fn notices(&self) -> Vec<Notice> {
        list_notices("lock", NoticeCode::LockUnknown, &self.unknown, self.cut)
    }
}

/// What the link's lock and hide keep the page from doing (`Lab.guard()`): fixed for the page's
/// life, so the page reads it once.
#[derive(Serialize)]
pub struct GuardView<'a> {
    /// The locked keys, and for each the locked key that locks it with it (`""`: the link
    /// names it, or hides it).
    pub locked: Vec<&'static str>,
    pub locked_by: Vec<&'static str>,
    /// What the link hides: the outputs by API key, the parameters by URL key (a hidden
    /// parameter is locked too).
    pub hidden_outputs: Vec<&'a str>,
    pub hidden_params: &'a [&'static str],
    /// A force a crush sets is locked: Play runs the author's crush (`Session::crush`).
    pub force_locked: bool,
    /// A key a batch sets is locked: no batch is crushed ([`BATCH_KEYS`]).
    pub batch_locked: bool,
    /// Why no file can be opened (the button and the drop target are off), or `null`.
    pub file_off: Option<Text>,
    /// Why the page offers no link of its state (Copy link, Embed, a pin in the link), or `null`:
    /// with anything hidden, a link would carry it.
    pub links_off: Option<Text>,
    /// The notices of the link's lock and hide lists (unknown names, a list cut).
    pub notices: Vec<NoticeView>,
}

impl<'a> GuardView<'a> {
    pub fn new(lock: &Lock, hide: &'a Hide, catalogue: &Catalogue) -> GuardView<'a> {
        let key_arg = |key: &'static str| vec![("key", Arg::text(key))];
        let mut notices = lock.notices();
        notices.extend(hide.notices());
        GuardView {
            locked: lock.keys.iter().map(|(k, _)| *k).collect(),
            locked_by: lock.keys.iter().map(|(_, by)| by.unwrap_or("")).collect(),
            hidden_outputs: hide.outputs.iter().map(String::as_str).collect(),
            hidden_params: &hide.params,
            force_locked: lock.force_locked(),
            batch_locked: BATCH_KEYS.iter().any(|k| lock.locks(k)),
            file_off: lock
                .file_blocked_by()
                .map(|k| Text::new(catalogue, "ui.file_off", key_arg(k))),
            links_off: (!hide.is_empty()).then(|| Text::new(catalogue, "ui.links_off", vec![])),
            notices: notices.iter().map(NoticeView::from).collect(),
        }
    }
}
