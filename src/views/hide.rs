//! The link key `hide=` (issue 21): a comma list of outputs (their API keys, as in
//! `state.outputs`: `yield_force_n`) and parameters (`E`, `sy`) the student does not see. Their
//! readouts say "hidden", their chart series and CSV columns are dropped, a hidden parameter's
//! value is not shown (the shell locks it too), and a warning that could say a hidden value says
//! `?` for its numbers. Hidden from view, not secret: the scripting API's `state.outputs` and
//! `state.params` keep the values (a host page grades with them), and so does the page's link.

use crate::contact::ValidityWarning;
use crate::params::{Notice, PARAMS};
use crate::report::OUTPUTS;
use crate::text::{Arg, Args, NoticeCode};

/// What a link hides: the names of both tables it knows, and the ones it does not.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Hide {
    /// The API keys of the hidden outputs (`yield_force_n`), in link order.
    pub outputs: Vec<String>,
    /// The keys of the hidden parameters (`E`), in link order; the shell locks them as well.
    pub params: Vec<&'static str>,
    /// The names neither table knows (each said in a notice).
    pub unknown: Vec<String>,
}

/// Nothing hidden.
pub static NOTHING_HIDDEN: Hide = Hide {
    outputs: Vec::new(),
    params: Vec::new(),
    unknown: Vec::new(),
};

/// A parameter that is an output's value too (the force set is the force applied, `unload` the
/// force unloaded from): hiding either hides both, or the other would say it.
const SAME_QUANTITY: [(&str, &str); 2] = [("F", "force_n"), ("unload", "unload_from_n")];

/// Two outputs that are always the same number: a broken tablet's `broken_at_n` is its breaking
/// force. Hiding either hides both. (The yield force and `plastic_onset_force_n` agree only in
/// the continuous convention: not paired, the README says so.)
const SAME_OUTPUT: [(&str, &str); 1] = [("breaking_force_n", "broken_at_n")];

/// Said in place of a hidden value's number in a sentence (a warning): the same in every language.
pub const HIDDEN_NUMBER: &str = "?";

impl Hide {
    /// The names of a comma list (`yield_force_n,E`): outputs by API key, parameters by URL key.
    pub fn parse(list: &str) -> Hide {
        let mut hide = Hide::default();
        hide.add(list);
        hide
    }

    /// The `hide=` of a URL query (`?preset=custom&hide=E,sy`); several are one list.
    pub fn from_query(query: &str) -> Hide {
        let q = query.strip_prefix('?').unwrap_or(query);
        let mut hide = Hide::default();
        for (_, list) in form_urlencoded::parse(q.as_bytes()).filter(|(k, _)| k == "hide") {
            hide.add(&list);
        }
        hide
    }

    /// Adds the names of a comma list, and the other of each [`SAME_QUANTITY`] and
    /// [`SAME_OUTPUT`] pair.
    fn add(&mut self, list: &str) {
        for name in list.split(',').map(str::trim).filter(|n| !n.is_empty()) {
            if OUTPUTS.iter().any(|o| o.has_key(name)) {
                if !self.output(name) {
                    self.outputs.push(name.to_string());
                }
            } else if let Some(p) = PARAMS.iter().find(|p| p.key == name) {
                if !self.param(p.key) {
                    self.params.push(p.key);
                }
            } else if !self.unknown.iter().any(|u| u == name) {
                self.unknown.push(name.to_string());
            }
        }
        for (param, output) in SAME_QUANTITY {
            if self.param(param) && !self.output(output) {
                self.outputs.push(output.to_string());
            } else if self.output(output) && !self.param(param) {
                self.params.push(param);
            }
        }
        for (a, b) in SAME_OUTPUT {
            if self.output(a) != self.output(b) {
                let other = if self.output(a) { b } else { a };
                self.outputs.push(other.to_string());
            }
        }
    }

    pub fn is_empty(&self) -> bool {
        self.outputs.is_empty() && self.params.is_empty()
    }

    /// Whether the output of API key `key` (`yield_force_n`) is hidden.
    pub fn output(&self, key: &str) -> bool {
        self.outputs.iter().any(|k| k == key)
    }

    /// Whether a curve column `name` (an output key, `force_n`) is shown: the force, every
    /// chart's x, always is.
    pub fn shows_column(&self, name: &str) -> bool {
        name == "force_n" || !self.output(name)
    }

    /// Whether the parameter `key` is hidden.
    pub fn param(&self, key: &str) -> bool {
        self.params.contains(&key)
    }

    /// Whether a sentence about outputs `concerns` could say a hidden value: it concerns a
    /// hidden output, or any parameter is hidden (a warning's numbers may be material values).
    pub fn masks(&self, concerns: &[&str]) -> bool {
        !self.params.is_empty() || concerns.iter().any(|k| self.output(k))
    }

    /// Masks the numbers of a state's sentence ([`crate::views::applies::Text`]) that says one
    /// of the outputs `says` ([`crate::views::applies::says`]) when one of them is hidden.
    pub fn mask_text(&self, text: &mut crate::views::applies::Text) {
        if crate::views::applies::says(text.id)
            .iter()
            .any(|k| self.output(k))
        {
            text.args = Hide::mask_args(&text.args);
        }
    }

    /// A warning's English sentence and arguments as a page that hides this says them: its
    /// numbers `?` where it could say a hidden value ([`Hide::masks`]).
    pub fn said(&self, w: &ValidityWarning) -> (String, Args) {
        if self.masks(w.concerns()) {
            let args = Hide::mask_args(&w.args());
            (crate::text::render(w.template(), &args), args)
        } else {
            (w.message(), w.args())
        }
    }

    /// `args` with every number said as [`HIDDEN_NUMBER`] (texts stay: ids and keys).
    pub fn mask_args(args: &Args) -> Args {
        Args(
            args.iter()
                .map(|(name, a)| match a {
                    Arg::Text(_) => (*name, a.clone()),
                    _ => (*name, Arg::text(HIDDEN_NUMBER)),
                })
                .collect(),
        )
    }

    /// A link without its hidden parameters' pairs (the CSV's `# query` line; the query is
    /// canonical, [`crate::params::Params::to_query`]: its keys are written as they are).
    pub fn strip_query(&self, query: &str) -> String {
        let mut out = String::new();
        for pair in query.split('&') {
            if !self.param(pair.split('=').next().unwrap_or(pair)) {
                if !out.is_empty() {
                    out.push('&');
                }
                out.push_str(pair);
            }
        }
        out
    }

    /// The notices of the names neither table knows.
    pub fn notices(&self) -> Vec<Notice> {
        self.unknown
            .iter()
            .map(|name| {
                Notice::new(
                    "hide",
                    NoticeCode::HideUnknown,
                    vec![("name", Arg::text(name.as_str()))],
                )
            })
            .collect()
    }
}
