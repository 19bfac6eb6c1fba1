//! A validity warning as the page and the API read it: its id, its English sentence with the
//! template's arguments, the readouts it flags and the mark beside them; and the mark in the
//! page's language.

use serde::Serialize;

use crate::contact::ValidityWarning;
use crate::i18n::{warning, Catalogue};
use crate::text::Args;

#[derive(Serialize)]
pub struct WarningView {
    pub id: &'static str,
    /// In English; the page says `warning.<id>.message` of its catalogue with `args`.
    pub message: String,
    pub args: Args,
    /// The output keys whose readouts it flags.
    pub concerns: &'static [&'static str],
    /// The mark beside a flagged readout.
    pub flag: &'static str,
}

impl From<&ValidityWarning> for WarningView {
    fn from(w: &ValidityWarning) -> WarningView {
        WarningView {
            id: w.id(),
            message: w.message(),
            args: w.args(),
            concerns: w.concerns(),
            flag: w.flag(),
        }
    }
}

/// The mark beside a readout `w` flags, in the language of `catalogue` (the view's `flag` is
/// the API's English; the page shows this one).
pub fn flag_in<'a>(w: &ValidityWarning, catalogue: &'a Catalogue) -> &'a str {
    catalogue.get(&warning(w.id(), "flag"), w.flag())
}
