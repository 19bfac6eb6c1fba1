//! The chart table: one row per chart, with its axis and series labels in English. The page's
//! charts (`crate::views::charts`) and the curves' columns follow from these rows.

use super::outputs::{BOTH, SPHERE};
use crate::contact::{Shape, YieldConvention};

/// How a chart draws a series (the page picks colours and widths from it).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Role {
    /// The contact law.
    Model,
    /// A read-out of the PDE solid.
    Pde,
    /// Pure Hertz continued past yield, a reference line.
    Reference,
}

impl Role {
    pub fn id(self) -> &'static str {
        match self {
            Role::Model => "model",
            Role::Pde => "pde",
            Role::Reference => "reference",
        }
    }
}

/// One series of a chart: a column of [`crate::model::Curves`] against the force.
#[derive(Clone, Copy, Debug)]
pub struct SeriesSpec {
    /// The curve's name in the curves object; where it is also an output key, the chart's
    /// current point is that output.
    pub curve: &'static str,
    /// Legend label, for a sphere and for a cylinder.
    pub label: (&'static str, &'static str),
    /// The legend label in the diametral test; `None`: not drawn there.
    pub diametral: Option<&'static str>,
    pub role: Role,
    pub shapes: &'static [Shape],
    /// Drawn only in this yield convention.
    pub convention: Option<YieldConvention>,
    /// The chart's current point sits on it.
    pub point: bool,
}

/// One chart: the force on x, its series on y.
#[derive(Clone, Copy, Debug)]
pub struct ChartSpec {
    pub id: &'static str,
    /// Short y-axis labels (the figure caption says the rest), for a sphere and a cylinder.
    pub y_label: (&'static str, &'static str),
    /// The y-axis label in the diametral test: its symbol only, since the breaking test's charts
    /// are low (a plot ~60 px high on a laptop's first screen) and a word clipped there.
    pub y_diametral: &'static str,
    /// The figure caption: axial (every shape), and in the diametral test.
    pub caption: (&'static str, &'static str),
    pub series: &'static [SeriesSpec],
    /// The curve column an overlay (a pinned curve, the unloading branch) draws on this chart.
    pub overlay: &'static str,
}

/// The x axis of every chart.
pub const FORCE_AXIS_LABEL: &str = "Force F (N)";

const fn series(curve: &'static str, label: &'static str, role: Role) -> SeriesSpec {
    SeriesSpec {
        curve,
        label: (label, label),
        diametral: None,
        role,
        shapes: BOTH,
        convention: None,
        point: true,
    }
}

/// The chart table: displacement, contact radius and height against force.
pub const CHARTS: &[ChartSpec] = &[
    ChartSpec {
        id: "displacement",
        y_label: ("ω (mm)", "stroke (mm)"),
        y_diametral: "Δ (mm)",
        caption: (
            "Displacement against force",
            "Platen approach against force",
        ),
        overlay: "displacement_mm",
        series: &[
            SeriesSpec {
                label: ("ω, Eqs. 2–3 (mm)", "stroke, Eq. 1 (mm)"),
                diametral: Some("approach Δ, Johnson 1985 (mm)"),
                ..series("displacement_mm", "", Role::Model)
            },
            SeriesSpec {
                shapes: SPHERE,
                convention: Some(YieldConvention::Paper),
                point: false,
                ..series(
                    "hertz_displacement_mm",
                    "Hertz, Eq. 2 continued (mm)",
                    Role::Reference,
                )
            },
        ],
    },
    ChartSpec {
        id: "radius",
        y_label: ("radius (mm)", "radius (mm)"),
        y_diametral: "b (mm)",
        caption: (
            "Contact radius against force",
            "Contact half-width against force",
        ),
        overlay: "contact_radius_mm",
        series: &[
            SeriesSpec {
                shapes: SPHERE,
                diametral: Some("b, Hertz line contact (mm)"),
                ..series("contact_radius_mm", "r_c, Eq. 6 (mm)", Role::Model)
            },
            SeriesSpec {
                label: ("PDE, Eq. 26 (mm)", "top radius, PDE Eq. 26 (mm)"),
                ..series("pde_contact_radius_mm", "", Role::Pde)
            },
        ],
    },
    ChartSpec {
        id: "height",
        y_label: ("height (mm)", "height (mm)"),
        y_diametral: "D − Δ (mm)",
        caption: ("Height against force", "Loaded diameter against force"),
        overlay: "height_mm",
        series: &[SeriesSpec {
            diametral: Some("D − Δ (mm)"),
            ..series("height_mm", "height, Eq. 25 (mm)", Role::Pde)
        }],
    },
];
