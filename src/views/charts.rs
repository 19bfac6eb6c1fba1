//! The charts of a shape, convention and test as the page draws them: the series that apply,
//! their labels in the catalogue's language.

use serde::Serialize;

use crate::contact::{LoadTest, Shape, YieldConvention};
use crate::i18n::{chart_caption, chart_series, chart_y, Catalogue, CHART_X, ENGLISH};
use crate::report::{CHARTS, FORCE_AXIS_LABEL};

/// A chart as drawn for one shape and convention: only the series that apply, labels resolved.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ChartView<'a> {
    pub id: &'static str,
    pub caption: &'a str,
    pub x_label: &'a str,
    pub y_label: &'a str,
    pub overlay: &'static str,
    pub series: Vec<SeriesView<'a>>,
}

#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct SeriesView<'a> {
    pub curve: &'static str,
    pub label: &'a str,
    pub role: &'static str,
    pub point: bool,
}

/// The charts for a shape, yield convention and test (spheres: pass [`LoadTest::Axial`]).
pub fn charts(
    shape: Shape,
    convention: YieldConvention,
    test: LoadTest,
) -> Vec<ChartView<'static>> {
    charts_in(shape, convention, test, &ENGLISH)
}

/// [`charts`] in the language of `catalogue`.
pub fn charts_in<'a>(
    shape: Shape,
    convention: YieldConvention,
    test: LoadTest,
    catalogue: &'a Catalogue,
) -> Vec<ChartView<'a>> {
    let tr = |id: &str, english: &'static str| -> &'a str { catalogue.get(id, english) };
    let diametral = test == LoadTest::Diametral && shape.stands_on_edge();
    let pick = |pair: (&'static str, &'static str)| shape.pick(pair);
    CHARTS
        .iter()
        .map(|c| ChartView {
            id: c.id,
            caption: tr(
                &chart_caption(c, diametral),
                if diametral { c.caption.1 } else { c.caption.0 },
            ),
            x_label: tr(CHART_X, FORCE_AXIS_LABEL),
            y_label: tr(
                &chart_y(c, shape, diametral),
                if diametral {
                    c.y_diametral
                } else {
                    pick(c.y_label)
                },
            ),
            overlay: c.overlay,
            series: c
                .series
                .iter()
                // Diametral: a series is drawn where it has a diametral label, for either shape.
                .filter(|s| diametral || s.shapes.contains(&shape))
                .filter(|s| s.convention.is_none_or(|k| k == convention))
                .filter_map(|s| {
                    let label = if diametral {
                        s.diametral?
                    } else {
                        pick(s.label)
                    };
                    Some(SeriesView {
                        curve: s.curve,
                        label: tr(&chart_series(c, s, shape, diametral), label),
                        role: s.role.id(),
                        point: s.point,
                    })
                })
                .collect(),
        })
        .collect()
}
