//! What the page shows, built natively from the state and the tables with the catalogue's texts:
//! the spoken sentence and the charts' labels. Above the catalogue ([`crate::i18n`]), below the
//! web shell, which only converts these views to JS values.

pub mod charts;
pub mod spoken;

pub use charts::{charts, charts_in, ChartView, SeriesView};
pub use spoken::{spoken, spoken_in, SpokenPart};

/// A translator: the text of a catalogue id ([`crate::i18n`]), or the English given.
pub type Tr<'a> = &'a dyn Fn(&str, &'static str) -> &'static str;
