//! The theory curves as the page reads them (`Lab.curves()`): the columns, the charts that draw
//! them in the catalogue's language, the force above which the laws are flagged, the breaking
//! force where the curves end, and the notice if they could not be computed.

use serde::Serialize;

use super::charts::{charts_in, ChartView};
use crate::i18n::Catalogue;
use crate::model::Curves;
use crate::params::{force_max_n, Params};

/// The curves' one schema. The columns cross as typed arrays (the shell converts them, hence
/// not serialised here); every other field as JSON, after them.
#[derive(Serialize)]
pub struct CurvesView<'a> {
    #[serde(skip)]
    pub columns: Vec<(&'static str, &'a [f64])>,
    /// The curves' cache key, opaque ([`crate::text::opaque_key`]): `state.curves_key` names them.
    pub key: String,
    /// The charts' force axis spans 0 to this (N): the slider's range ([`force_max_n`]), so the
    /// charts and the slider agree; a diametral test's curves end before it, at F_b.
    pub force_range_n: f64,
    pub validity_limit_force_n: Option<f64>,
    pub charts: Vec<ChartView<'a>>,
    /// Diametral: where the curves end, for the chart's break marker (issue 14).
    pub breaking_force_n: Option<f64>,
    pub notice: Option<String>,
}

impl<'a> CurvesView<'a> {
    /// The view of `curves` computed from `params`; `notice`: why they are empty, if they are.
    pub fn new(
        params: &Params,
        curves: &'a Curves,
        notice: Option<String>,
        catalogue: &'a Catalogue,
    ) -> CurvesView<'a> {
        CurvesView {
            columns: curves.columns().to_vec(),
            key: crate::text::opaque_key(&curves.key),
            force_range_n: force_max_n(params),
            validity_limit_force_n: crate::model::validity_limit_force_n(params, curves),
            charts: charts_in(
                params.shape,
                params.yield_convention,
                params.effective_test(),
                catalogue,
            ),
            breaking_force_n: curves.breaking_force_n,
            notice,
        }
    }
}

impl CurvesView<'_> {
    /// These curves as a page that hides `hide` draws them: the series (and columns) of hidden
    /// outputs dropped (a curve's name is the output key of its current point).
    pub fn hiding(mut self, hide: &super::hide::Hide) -> Self {
        // The force is every chart's x: its column stays.
        self.columns.retain(|(name, _)| hide.shows_column(name));
        for chart in &mut self.charts {
            chart.series.retain(|s| !hide.output(s.curve));
        }
        if hide.output("breaking_force_n") {
            self.breaking_force_n = None;
        }
        self
    }
}

/// The sphere's unloading branch (`Lab.unloadingCurves()`): its columns and key.
pub struct UnloadingView<'a> {
    pub columns: Vec<(&'static str, &'a [f64])>,
    /// Opaque, as [`CurvesView::key`]: `state.unloading_key` names it.
    pub key: String,
}

impl<'a> UnloadingView<'a> {
    /// The branch as a page that hides `hide` draws it: the columns of hidden outputs dropped
    /// (as [`CurvesView::hiding`]; the force stays, every chart's x).
    pub fn new(curves: &'a Curves, hide: &super::hide::Hide) -> UnloadingView<'a> {
        let mut columns = curves.columns().to_vec();
        columns.retain(|(name, _)| hide.shows_column(name));
        UnloadingView {
            columns,
            key: crate::text::opaque_key(&curves.key),
        }
    }
}
