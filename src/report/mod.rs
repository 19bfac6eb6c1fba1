//! The report tables: what the page, the API and the exports report, with the English texts and
//! what each concerns. The output table ([`outputs`]), the chart table ([`charts`]) and the
//! validity warnings' texts ([`warnings`]). Below the catalogue, which lists their texts by id.

pub mod charts;
pub mod outputs;
pub mod warnings;

/// A text of the tables (a key, an id, a unit): serialised as serde's unit variant, which
/// serde_json writes as the string itself and serde-wasm-bindgen turns into one JS string made
/// once and shared, not a new one per state (issue 20: the state's keys were most of its
/// conversion).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Interned(pub &'static str);

impl serde::Serialize for Interned {
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        serializer.serialize_unit_variant("", 0, self.0)
    }
}

/// `#[serde(serialize_with)]` of a `&'static str` field: as [`Interned`].
pub fn interned<S: serde::Serializer>(s: &&'static str, serializer: S) -> Result<S::Ok, S::Error> {
    serde::Serialize::serialize(&Interned(s), serializer)
}

pub use charts::{ChartSpec, Role, SeriesSpec, CHARTS, FORCE_AXIS_LABEL};
pub use outputs::{
    law_label, regime_label, Out, OutputSpec, Section, Spoken, BRANCHES, BROKEN_LABELS, OUTPUTS,
    VERDICT_LABELS,
};
