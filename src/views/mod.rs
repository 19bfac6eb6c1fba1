//! What the page shows, built natively from the state and the tables with the catalogue passed
//! in: the schema, the state's readouts, warnings and spoken sentence, the charts' labels and
//! the curves, and what applies to a state (`state.ui`: panels, controls, texts). Above the catalogue ([`crate::i18n`]), below the web shell, which only converts
//! these views to JS values; `cargo test` sees all of it (`tests/views.rs`).

pub mod applies;
pub mod charts;
pub mod curves;
pub mod explain;
pub mod hide;
pub mod kept;
pub mod lists;
pub mod lock;
pub mod readable;
pub mod schema;
pub mod screens;
pub mod spoken;
pub mod state;
pub mod warnings;

pub use charts::{charts, charts_in, ChartView, SeriesView};
pub use curves::{CurvesView, UnloadingView};
pub use hide::{Hide, NOTHING_HIDDEN};
pub use kept::KeptView;
pub use lock::Lock;
pub use schema::{schema, Schema};
pub use spoken::{spoken, spoken_in, SpokenPart};
pub use state::{readouts, NoticeView, ReadoutView, StateView};
pub use warnings::{flag_in, WarningView};
