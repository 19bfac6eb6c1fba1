//! The report tables: what the page, the API and the exports report, with the English texts and
//! what each concerns. The output table ([`outputs`]), the chart table ([`charts`]) and the
//! validity warnings' texts ([`warnings`]). Below the catalogue, which lists their texts by id.

pub mod charts;
pub mod outputs;
pub mod warnings;

pub use charts::{ChartSpec, Role, SeriesSpec, CHARTS, FORCE_AXIS_LABEL};
pub use outputs::{
    law_label, regime_label, Out, OutputSpec, Section, Spoken, BRANCHES, BROKEN_LABELS, OUTPUTS,
};
