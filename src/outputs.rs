//! The output table: one row per quantity the page reports, with its label, unit, number format
//! and where it appears (readouts, CSV, the spoken sentence); and the chart table, one row per
//! chart with its axis and series labels. The scripting API's `outputs`, the CSV header, the
//! readouts, the aria-live sentence and the chart labels all follow from these rows. A new output
//! is a field of [`State`] plus one row.

use serde::Serialize;

use crate::contact::{LoadTest, Regime, Shape, ValidityWarning, YieldConvention};
use crate::model::State;
use crate::units::Unit;

/// A value of an output. Serialised as the API has it: a number, a text's id, or `null`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Out {
    Number(f64),
    /// A stable id (the API's value) and how a reader sees it.
    Text {
        id: &'static str,
        label: &'static str,
    },
    /// A yes/no (the API's value, a boolean) and how a reader sees it.
    Flag {
        value: bool,
        label: &'static str,
    },
    /// Not defined for this state (a cylinder's yield force, the loading curve's F_max).
    Missing,
}

impl Serialize for Out {
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        match *self {
            Out::Number(v) => serializer.serialize_f64(v),
            Out::Text { id, .. } => serializer.serialize_str(id),
            Out::Flag { value, .. } => serializer.serialize_bool(value),
            Out::Missing => serializer.serialize_none(),
        }
    }
}

impl Out {
    fn maybe(v: Option<f64>) -> Out {
        v.map_or(Out::Missing, Out::Number)
    }

    fn count(n: usize) -> Out {
        Out::Number(n as f64)
    }

    fn same(id: &'static str) -> Out {
        Out::Text { id, label: id }
    }
}

/// Where a row's value is listed on the page.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Section {
    /// The readouts beside the view.
    Readouts,
    /// The PDE coefficients (a details panel); nested as `coefficients` in the API.
    Coefficients,
    /// The API and the CSV only.
    Data,
}

/// How a row enters the spoken (aria-live) sentence.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Spoken {
    No,
    /// "phrase value unit", with the phrase for a sphere and for a cylinder (a biconvex tablet
    /// takes the sphere's: its crown is loaded by the sphere law). A diametral label's phrase
    /// replaces it in the diametral test.
    Phrase(&'static str, &'static str),
    /// The value's label alone, unless it is the given id.
    Label {
        unless: Option<&'static str>,
    },
}

/// One row of the output table.
#[derive(Clone, Copy, Debug)]
pub struct OutputSpec {
    /// The quantity's name: the CSV key; the API key is the name with the unit's suffix.
    pub name: &'static str,
    pub unit: Unit,
    /// The readout's label, for a sphere and for a cylinder (a biconvex tablet: the sphere's).
    pub label: (&'static str, &'static str),
    /// In the diametral test: the label and the spoken phrase in place of those above.
    pub diametral: Option<(&'static str, &'static str)>,
    /// The tests whose readouts list it.
    pub tests: &'static [LoadTest],
    pub section: Section,
    /// In the CSV header.
    pub csv: bool,
    /// Kept in embed mode.
    pub essential: bool,
    pub spoken: Spoken,
    /// The shapes whose readouts list it (the API has every row, `null` where undefined).
    pub shapes: &'static [Shape],
    /// Significant digits shown.
    pub digits: u8,
    pub value: fn(&State) -> Out,
}

impl OutputSpec {
    /// The API key: the name with the unit suffix of [`crate::units`].
    pub fn key(&self) -> String {
        format!("{}{}", self.name, self.unit.suffix())
    }

    pub fn label(&self, shape: Shape) -> &'static str {
        match shape {
            Shape::Sphere | Shape::Biconvex => self.label.0,
            Shape::Cylinder => self.label.1,
        }
    }

    /// The label for a shape in a test: the diametral one where there is one.
    pub fn label_for(&self, shape: Shape, test: LoadTest) -> &'static str {
        match (test, self.diametral) {
            (LoadTest::Diametral, Some((label, _))) => label,
            _ => self.label(shape),
        }
    }

    /// Whether a state's readouts list the row.
    pub fn applies(&self, state: &State) -> bool {
        self.shapes.contains(&state.shape) && self.tests.contains(&state.test)
    }
}

const BOTH: &[Shape] = &Shape::ALL;
/// The shapes a sphere law loads: the sphere and (axially) the biconvex tablet's crown.
const SPHERE: &[Shape] = &[Shape::Sphere, Shape::Biconvex];
const ROUND: &[Shape] = &[Shape::Cylinder, Shape::Biconvex];
const BICONVEX: &[Shape] = &[Shape::Biconvex];
const TESTS: &[LoadTest] = &LoadTest::ALL;
const AXIAL: &[LoadTest] = &[LoadTest::Axial];
const DIAMETRAL: &[LoadTest] = &[LoadTest::Diametral];

/// A row with the common defaults: a readout for both shapes, in the CSV, 4 digits, not spoken.
const fn row(
    name: &'static str,
    unit: Unit,
    label: &'static str,
    value: fn(&State) -> Out,
) -> OutputSpec {
    OutputSpec {
        name,
        unit,
        label: (label, label),
        diametral: None,
        tests: TESTS,
        section: Section::Readouts,
        csv: true,
        essential: false,
        spoken: Spoken::No,
        shapes: BOTH,
        digits: 4,
        value,
    }
}

/// A row of the diametral test only (round tablets).
const fn diametral(o: OutputSpec) -> OutputSpec {
    OutputSpec {
        shapes: ROUND,
        tests: DIAMETRAL,
        ..o
    }
}

const fn data(
    name: &'static str,
    unit: Unit,
    label: &'static str,
    value: fn(&State) -> Out,
) -> OutputSpec {
    OutputSpec {
        section: Section::Data,
        ..row(name, unit, label, value)
    }
}

const fn coefficient(
    name: &'static str,
    label: &'static str,
    value: fn(&State) -> Out,
) -> OutputSpec {
    OutputSpec {
        section: Section::Coefficients,
        csv: false,
        ..row(name, Unit::Mm, label, value)
    }
}

pub fn law_label(m: crate::contact::SphereModel) -> &'static str {
    use crate::contact::SphereModel;
    match m {
        SphereModel::Antonyuk => "Antonyuk (Eq. 3)",
        SphereModel::ThorntonNing => "Thornton–Ning",
        SphereModel::Hertz => "Hertz (Eq. 2)",
    }
}

pub fn regime_label(r: Regime) -> &'static str {
    match r {
        Regime::Elastic => "elastic",
        Regime::ElasticPlastic => "elastic–plastic",
        Regime::Linear => "linear",
    }
}

/// The values of the `branch` output: on the loading curve, on the unloading branch.
pub const BRANCHES: [&str; 2] = ["loading", "unloading"];

/// How the `broken` readout reads: not broken, broken (the API's value is the boolean).
pub const BROKEN_LABELS: [&str; 2] = ["intact", "broken"];

/// The output table, in the order the readouts and the CSV list it.
pub const OUTPUTS: &[OutputSpec] = &[
    data("shape", Unit::None, "Shape", |s| Out::same(s.shape.id())),
    OutputSpec {
        spoken: Spoken::Phrase("Force", "Force"),
        ..data("force", Unit::N, "Force F", |s| Out::Number(s.force_n))
    },
    OutputSpec {
        label: (
            "Displacement ω (both platens)",
            "Platen stroke (shortening)",
        ),
        essential: true,
        diametral: Some(("Platen approach Δ (Johnson §5.6)", "approach")),
        spoken: Spoken::Phrase("displacement", "stroke"),
        ..row("displacement", Unit::Mm, "", |s| {
            Out::Number(s.displacement_mm)
        })
    },
    OutputSpec {
        label: ("Contact radius r_c (Eq. 6)", "Top-face radius (Eq. 26)"),
        essential: true,
        diametral: Some((
            "Contact half-width b (Hertz line contact)",
            "contact half-width",
        )),
        spoken: Spoken::Phrase("contact radius", "contact radius"),
        ..row("contact_radius", Unit::Mm, "", |s| {
            Out::Number(s.contact_radius_mm)
        })
    },
    // A cylinder's contact radius is the PDE's (Eq. 26) already: one readout, not two.
    OutputSpec {
        shapes: SPHERE,
        tests: AXIAL,
        ..row(
            "pde_contact_radius",
            Unit::Mm,
            "Contact radius, PDE (Eq. 26)",
            |s| Out::Number(s.pde_contact_radius_mm),
        )
    },
    OutputSpec {
        shapes: SPHERE,
        tests: AXIAL,
        csv: false,
        ..row(
            "mechanical_contact_radius",
            Unit::Mm,
            "Mechanical contact radius √(r_s ω/2)",
            |s| Out::maybe(s.mechanical_contact_radius_mm),
        )
    },
    OutputSpec {
        essential: true,
        diametral: Some(("Loaded diameter D − Δ", "loaded diameter")),
        ..row("height", Unit::Mm, "Height (PDE spine, Eq. 25)", |s| {
            Out::Number(s.height_mm)
        })
    },
    OutputSpec {
        essential: true,
        shapes: SPHERE,
        tests: AXIAL,
        ..row("yield_force", Unit::N, "Yield force F_y", |s| {
            Out::maybe(s.yield_force_n)
        })
    },
    OutputSpec {
        shapes: SPHERE,
        tests: AXIAL,
        ..row(
            "yield_displacement",
            Unit::Mm,
            "Yield displacement ω′",
            |s| Out::maybe(s.yield_displacement_mm),
        )
    },
    OutputSpec {
        shapes: SPHERE,
        tests: AXIAL,
        csv: false,
        ..row("plastic_onset_force", Unit::N, "Eq. 3 starts at", |s| {
            Out::maybe(s.plastic_onset_force_n)
        })
    },
    OutputSpec {
        essential: true,
        spoken: Spoken::Label { unless: None },
        ..row("regime", Unit::None, "Regime", |s| Out::Text {
            id: s.regime.id(),
            label: regime_label(s.regime),
        })
    },
    OutputSpec {
        spoken: Spoken::Label {
            unless: Some("loading"),
        },
        ..row("branch", Unit::None, "Branch (loading / unloading)", |s| {
            Out::same(BRANCHES[usize::from(s.unloading_branch)])
        })
    },
    OutputSpec {
        csv: false,
        ..data("unload_from", Unit::N, "Unloading from F_max", |s| {
            Out::maybe(
                s.unloading
                    .as_ref()
                    .filter(|_| s.unloading_branch)
                    .map(|u| u.max_force_n),
            )
        })
    },
    data("convention", Unit::None, "Yield point convention", |s| {
        Out::same(s.convention.id())
    }),
    OutputSpec {
        csv: false,
        ..data("convention_description", Unit::None, "Yield point", |s| {
            Out::same(s.convention.description())
        })
    },
    OutputSpec {
        shapes: SPHERE,
        tests: AXIAL,
        ..row("law", Unit::None, "Sphere law", |s| match s.law {
            Some(m) => Out::Text {
                id: m.id(),
                label: law_label(m),
            },
            None => Out::Missing,
        })
    },
    OutputSpec {
        shapes: BICONVEX,
        ..row(
            "cup_radius",
            Unit::Mm,
            "Cup radius R_cup (crown's r_s)",
            |s| Out::maybe(s.cup_radius_mm),
        )
    },
    diametral(OutputSpec {
        essential: true,
        ..row(
            "tensile_stress",
            Unit::Mpa,
            "Tensile stress σ_t at the centre",
            |s| Out::maybe(s.tensile_stress_mpa),
        )
    }),
    diametral(OutputSpec {
        essential: true,
        ..row("breaking_force", Unit::N, "Breaking force F_b", |s| {
            Out::maybe(s.breaking_force_n)
        })
    }),
    diametral(row(
        "tablet_strength",
        Unit::Mpa,
        "Strength of this tablet",
        |s| Out::maybe(s.tablet_strength_mpa),
    )),
    diametral(OutputSpec {
        essential: true,
        ..row("broken", Unit::None, "Tablet", |s| Out::Flag {
            value: s.broken,
            label: BROKEN_LABELS[usize::from(s.broken)],
        })
    }),
    // Only when broken: the readout and the sentence say "broken at … N".
    diametral(OutputSpec {
        essential: true,
        csv: false,
        spoken: Spoken::Phrase("broken at", "broken at"),
        ..row("broken_at", Unit::N, "Broken at", |s| {
            Out::maybe(s.breaking_force_n.filter(|_| s.broken))
        })
    }),
    row("volume", Unit::Mm3, "Volume (PDE solid)", |s| {
        Out::Number(s.volume_mm3)
    }),
    data("initial_volume", Unit::Mm3, "Volume before loading", |s| {
        Out::Number(s.initial_volume_mm3)
    }),
    OutputSpec {
        shapes: SPHERE,
        tests: AXIAL,
        ..row(
            "residual_displacement",
            Unit::Mm,
            "Residual ω after unloading",
            |s| Out::maybe(s.unloading.as_ref().map(|u| u.residual_displacement_mm)),
        )
    },
    OutputSpec {
        shapes: SPHERE,
        tests: AXIAL,
        ..row("energy_absorbed", Unit::Nmm, "Energy absorbed", |s| {
            Out::maybe(s.unloading.as_ref().map(|u| u.energy_absorbed_nmm))
        })
    },
    row("cells", Unit::None, "Cells (u × w × v)", |s| {
        Out::count(s.cells)
    }),
    OutputSpec {
        csv: false,
        ..data("triangles", Unit::None, "Triangles drawn", |s| {
            Out::count(s.triangles)
        })
    },
    OutputSpec {
        csv: false,
        ..data("force_max", Unit::N, "Force range of the controls", |s| {
            Out::Number(s.force_max_n)
        })
    },
    OutputSpec {
        csv: false,
        ..data("force_limit", Unit::N, "Largest force accepted", |s| {
            Out::Number(s.force_limit_n)
        })
    },
    coefficient("a_00z", "a₀₀z", |s| {
        Out::Number(s.coefficients.spine_z[0])
    }),
    coefficient("a_01z", "a₀₁z", |s| {
        Out::Number(s.coefficients.spine_z[1])
    }),
    coefficient("a_02z", "a₀₂z", |s| {
        Out::Number(s.coefficients.spine_z[2])
    }),
    coefficient("a_03z", "a₀₃z", |s| {
        Out::Number(s.coefficients.spine_z[3])
    }),
    coefficient("a_1x_at_1", "A₁x(1)", |s| {
        Out::Number(s.coefficients.a_1x_at_1_mm)
    }),
    coefficient("a_1y_at_1", "A₁y(1)", |s| {
        Out::Number(s.coefficients.a_1y_at_1_mm)
    }),
    coefficient("b_1x_at_1", "B₁x(1)", |s| {
        Out::Number(s.coefficients.b_1x_at_1_mm)
    }),
    coefficient("b_1y_at_1", "B₁y(1)", |s| {
        Out::Number(s.coefficients.b_1y_at_1_mm)
    }),
    coefficient("max_higher_mode", "max |n ≥ 2 coefficient|", |s| {
        Out::Number(s.coefficients.max_higher_mode_mm)
    }),
    coefficient("max_remainder", "max |R|", |s| {
        Out::Number(s.coefficients.max_remainder_mm)
    }),
];

impl ValidityWarning {
    /// The API keys of the outputs the warning is about: the page flags their readouts.
    pub fn concerns(&self) -> &'static [&'static str] {
        match self {
            ValidityWarning::SphereLargeStrain { .. } => &["displacement_mm", "contact_radius_mm"],
            ValidityWarning::SphereBeyondDiameter { .. } => &["displacement_mm", "height_mm"],
            ValidityWarning::PaperYieldJump => &["yield_force_n", "plastic_onset_force_n"],
            ValidityWarning::CylinderLargeStroke { .. } => &["displacement_mm"],
            ValidityWarning::CylinderSignChange { .. } => &["displacement_mm"],
            ValidityWarning::DiametralWideContact { .. }
            | ValidityWarning::DiametralPlasticContact { .. } => &[
                "tensile_stress_mpa",
                "breaking_force_n",
                "contact_radius_mm",
            ],
            ValidityWarning::PittOutsideFit { .. } => &["tensile_stress_mpa", "breaking_force_n"],
            ValidityWarning::CrownAsSphere { .. } => &["cup_radius_mm"],
            ValidityWarning::CrownBeyondDome { .. } => &["contact_radius_mm", "displacement_mm"],
        }
    }

    /// The mark beside a flagged readout: most warnings are a law used past its validity; the
    /// paper convention's is a discontinuity of the printed Eq. 5.
    pub fn flag(&self) -> &'static str {
        match self {
            ValidityWarning::PaperYieldJump => "⚠ √2 jump at yield (Eq. 5 as printed)",
            ValidityWarning::CrownAsSphere { .. } => "ⓘ crown loaded as a sphere of R_cup",
            ValidityWarning::PittOutsideFit { .. } => "⚠ outside Pitt's fitted range",
            _ => "⚠ outside validity",
        }
    }

    /// What the spoken sentence adds when the warning concerns a spoken output.
    pub fn spoken(&self) -> &'static str {
        match self {
            ValidityWarning::SphereLargeStrain { .. }
            | ValidityWarning::CylinderLargeStroke { .. } => {
                "outside the small-strain range of the law"
            }
            ValidityWarning::SphereBeyondDiameter { .. } => "beyond the diameter, not physical",
            ValidityWarning::CylinderSignChange { .. } => {
                "past the sign change of Eq. 1, not physical"
            }
            ValidityWarning::PaperYieldJump => "at the √2 jump of Eq. 5 as printed",
            ValidityWarning::DiametralWideContact { .. } => {
                "contact too wide for the tensile-strength formula"
            }
            ValidityWarning::DiametralPlasticContact { .. } => "the contact flattens plastically",
            ValidityWarning::PittOutsideFit { .. } => "outside the range of Pitt's fit",
            ValidityWarning::CrownAsSphere { .. } => "crown loaded as a sphere of the cup radius",
            ValidityWarning::CrownBeyondDome { .. } => "the flat has reached the band's edge",
        }
    }
}

/// One part of the spoken sentence: a number the page formats (`key` of `outputs`, with its
/// phrase before it) or a text said as it is.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(untagged)]
pub enum SpokenPart {
    Number {
        phrase: &'static str,
        key: String,
        unit: &'static str,
    },
    Text {
        text: &'static str,
    },
}

/// A translator: the text of a catalogue id ([`crate::i18n`]), or the English given.
pub type Tr<'a> = &'a dyn Fn(&str, &'static str) -> &'static str;

/// The spoken sentence of a state, as parts (the page formats the numbers and joins them).
pub fn spoken(state: &State) -> Vec<SpokenPart> {
    spoken_in(state, &|_, en| en)
}

/// [`spoken`] in the language of `tr`.
pub fn spoken_in(state: &State, tr: Tr) -> Vec<SpokenPart> {
    use crate::i18n::{output_text, spoken_diametral, spoken_phrase, warning};
    let mut parts = Vec::new();
    let mut spoken_keys = Vec::new();
    for o in OUTPUTS {
        match (o.spoken, (o.value)(state)) {
            (Spoken::Phrase(sphere, cylinder), Out::Number(_)) if o.applies(state) => {
                let (id, phrase) = match (state.test, o.diametral, state.shape) {
                    (LoadTest::Diametral, Some((_, phrase)), _) => {
                        (spoken_diametral(o.name), phrase)
                    }
                    (_, _, Shape::Cylinder) => (
                        spoken_phrase(o.name, (sphere, cylinder), Shape::Cylinder),
                        cylinder,
                    ),
                    _ => (
                        spoken_phrase(o.name, (sphere, cylinder), Shape::Sphere),
                        sphere,
                    ),
                };
                parts.push(SpokenPart::Number {
                    phrase: tr(&id, phrase),
                    key: o.key(),
                    unit: o.unit.symbol(),
                });
                spoken_keys.push(o.key());
            }
            (Spoken::Label { unless }, Out::Text { id, label }) if unless != Some(id) => {
                parts.push(SpokenPart::Text {
                    text: tr(&output_text(o.name, id), label),
                });
            }
            _ => {}
        }
    }
    for w in &state.warnings {
        let text = tr(&warning(w.id(), "spoken"), w.spoken());
        let concerns_spoken = w
            .concerns()
            .iter()
            .any(|k| spoken_keys.iter().any(|s| s == k));
        if concerns_spoken && !parts.contains(&SpokenPart::Text { text }) {
            parts.push(SpokenPart::Text { text });
        }
    }
    parts
}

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
    /// The y-axis label in the diametral test.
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
        y_diametral: "approach Δ (mm)",
        caption: (
            "Displacement against force",
            "Platen approach against force",
        ),
        overlay: "displacement_mm",
        series: &[
            SeriesSpec {
                label: ("ω, Eqs. 2–3 (mm)", "stroke, Eq. 1 (mm)"),
                diametral: Some("approach Δ, Johnson §5.6 (mm)"),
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
        y_diametral: "half-width b (mm)",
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
        y_diametral: "loaded diameter (mm)",
        caption: ("Height against force", "Loaded diameter against force"),
        overlay: "height_mm",
        series: &[SeriesSpec {
            diametral: Some("D − Δ (mm)"),
            ..series("height_mm", "height, Eq. 25 (mm)", Role::Pde)
        }],
    },
];

/// A chart as drawn for one shape and convention: only the series that apply, labels resolved.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ChartView {
    pub id: &'static str,
    pub caption: &'static str,
    pub x_label: &'static str,
    pub y_label: &'static str,
    pub overlay: &'static str,
    pub series: Vec<SeriesView>,
}

#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct SeriesView {
    pub curve: &'static str,
    pub label: &'static str,
    pub role: &'static str,
    pub point: bool,
}

/// The charts for a shape, yield convention and test (spheres: pass [`LoadTest::Axial`]).
pub fn charts(shape: Shape, convention: YieldConvention, test: LoadTest) -> Vec<ChartView> {
    charts_in(shape, convention, test, &|_, en| en)
}

/// [`charts`] in the language of `tr`.
pub fn charts_in(
    shape: Shape,
    convention: YieldConvention,
    test: LoadTest,
    tr: Tr,
) -> Vec<ChartView> {
    use crate::i18n::{chart_caption, chart_series, chart_y, CHART_X};
    let diametral = test == LoadTest::Diametral && shape.is_round_tablet();
    let pick = |pair: (&'static str, &'static str)| match shape {
        Shape::Sphere | Shape::Biconvex => pair.0,
        Shape::Cylinder => pair.1,
    };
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
