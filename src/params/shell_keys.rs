//! The shell's own link keys: page state in the link that is not simulation state. The parser
//! passes them over, saying only what it reads other than as written (`parse::check_shell_key`);
//! the shell reads them from this list.

/// The link key of a kept batch of the breaking-force test (issue 23; its text:
/// [`super::parse_keep`]).
pub const KEEP_KEY: &str = "keep";

/// Keys the page itself uses that are not simulation state (the shell's own link keys): the
/// parser passes them over without a notice, and the shell reads them from this list.
pub const SHELL_KEYS: &[ShellKey] = &[
    ShellKey {
        key: "embed",
        help: "1: the page as a component of course material (fewer controls)",
    },
    ShellKey {
        key: "explain",
        help: "1: the explanation panel opens",
    },
    ShellKey {
        key: "pin",
        help: "a share-link query whose curves are drawn dotted for comparison",
    },
    ShellKey {
        key: "contrast",
        help: "1: high contrast (projector); 0: off even when the system asks for more contrast",
    },
    ShellKey {
        key: "origin",
        help: "a comma list of the origins whose pages may script the embedded lab by messages",
    },
    ShellKey {
        key: "show",
        help: "a comma list of the panels shown in embed mode (play, compare, export, explain, …)",
    },
    ShellKey {
        key: "lock",
        help: "a comma list of parameter keys the student cannot change (the host page still can)",
    },
    ShellKey {
        key: "hide",
        help:
            "a comma list of outputs (yield_force_n) and parameters (E) the student does not see \
               (a hidden parameter is locked too); hidden from view, not secret",
    },
    ShellKey {
        key: "screen",
        help: "the task screen: crush, breaking (the breaking test) or lab; without it the \
               screen the state belongs to",
    },
    ShellKey {
        key: "adv",
        help: "1: the Advanced settings are open",
    },
    ShellKey {
        key: "lang",
        help: "the page's language (en, de, es, fr); without it the browser's preferred one",
    },
    ShellKey {
        key: "stress",
        help: "the stress map inside the tablet open, with its component: sx, sy, shear (the \
               diametral test's disc), shear, sz, sr, st (a sphere's Hertz field), or 1 for the \
               field's first",
    },
    ShellKey {
        key: "lot",
        help: "the batch (lot) number the breaking test's report and batch CSV print (the batch \
               panel's field says what it keeps: www/teach/lot.js)",
    },
    ShellKey {
        key: KEEP_KEY,
        help: "a kept batch, shown beside the current one: the share-link query that makes it \
               (material, size, test, ts, m, seed, batch)",
    },
];

/// A key of the page's own (not simulation state) that a link may carry.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ShellKey {
    pub key: &'static str,
    pub help: &'static str,
}
