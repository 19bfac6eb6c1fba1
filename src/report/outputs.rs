//! The output table: one row per quantity the page reports, with its label, unit, number format
//! and where it appears (readouts, CSV, the spoken sentence). The scripting API's `outputs`, the
//! CSV header, the readouts and the aria-live sentence all follow from these rows. A new output
//! is a field of [`State`] plus one row.

use serde::Serialize;

use crate::contact::{LoadTest, Regime, Shape};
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
            Out::Text { id, .. } => super::Interned(id).serialize(serializer),
            Out::Flag { value, .. } => serializer.serialize_bool(value),
            Out::Missing => serializer.serialize_none(),
        }
    }
}

/// A number of the contact (approach, contact size, loaded diameter): missing for the shapes
/// without a contact law ([`WITH_CONTACT`]).
fn with_contact(s: &State, v: f64) -> Out {
    if WITH_CONTACT.contains(&s.shape) {
        Out::Number(v)
    } else {
        Out::Missing
    }
}

impl Out {
    pub fn maybe(v: Option<f64>) -> Out {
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
    pub fn key(&self) -> &'static str {
        // Made once per row (a state names every output), found by the row's name.
        static KEYS: std::sync::OnceLock<Vec<(&'static str, &'static str)>> =
            std::sync::OnceLock::new();
        let keys = KEYS.get_or_init(|| {
            OUTPUTS
                .iter()
                .map(|o| {
                    let key = format!("{}{}", o.name, o.unit.suffix());
                    (o.name, &*Box::leak(key.into_boxed_str()))
                })
                .collect()
        });
        keys.iter()
            .find(|(name, key)| *name == self.name && self.has_key(key))
            .map(|&(_, key)| key)
            .unwrap_or_else(|| {
                // Every row is one of the table's (its constructors are private to it); a row
                // made elsewhere would get its name, not a new string per call.
                debug_assert!(false, "{} is not a row of OUTPUTS", self.name);
                self.name
            })
    }

    /// Whether `key` is this row's API key ([`Self::key`]), without formatting one.
    pub fn has_key(&self, key: &str) -> bool {
        key.strip_prefix(self.name) == Some(self.unit.suffix())
    }

    pub fn label(&self, shape: Shape) -> &'static str {
        shape.pick(self.label)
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

pub(crate) const BOTH: &[Shape] = &Shape::ALL;
/// The shapes a sphere law loads: the sphere and (axially) the biconvex tablet's crown.
pub(crate) const SPHERE: &[Shape] = &[Shape::Sphere, Shape::Biconvex];
/// The tablets of the diametral test: round and elongated.
const TABLETS: &[Shape] = &[
    Shape::Cylinder,
    Shape::Biconvex,
    Shape::Capsule,
    Shape::Oval,
];
/// The shapes with a law for the platens' approach and the contact: all but the elongated
/// tablets (contact/diametral.rs).
const WITH_CONTACT: &[Shape] = &[Shape::Sphere, Shape::Cylinder, Shape::Biconvex];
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

/// A row of the diametral test only (round and elongated tablets).
const fn diametral(o: OutputSpec) -> OutputSpec {
    OutputSpec {
        shapes: TABLETS,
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

/// How the `batch_meets` value reads: the batch fails or meets its specification.
pub const VERDICT_LABELS: [&str; 2] = ["fails", "meets"];

fn batch_number(s: &State, f: fn(&crate::contact::Batch) -> f64) -> Out {
    Out::maybe(s.batch.as_ref().map(f))
}

fn verdict(s: &State) -> Option<crate::contact::Verdict> {
    s.batch.as_ref().and_then(|b| b.verdict(&s.spec))
}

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
        diametral: Some(("Platen approach Δ", "approach")),
        spoken: Spoken::Phrase("displacement", "stroke"),
        shapes: WITH_CONTACT,
        ..row("displacement", Unit::Mm, "", |s| {
            with_contact(s, s.displacement_mm)
        })
    },
    OutputSpec {
        label: ("Contact radius r_c", "Top-face radius"),
        essential: true,
        diametral: Some(("Contact half-width b", "contact half-width")),
        spoken: Spoken::Phrase("contact radius", "contact radius"),
        shapes: WITH_CONTACT,
        ..row("contact_radius", Unit::Mm, "", |s| {
            with_contact(s, s.contact_radius_mm)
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
        shapes: WITH_CONTACT,
        ..row("height", Unit::Mm, "Height", |s| {
            with_contact(s, s.height_mm)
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
        // No contact law covers an elongated tablet: it has no regime to say (issue 31: a
        // capsule read "Regime: elastic").
        ..row("regime", Unit::None, "Regime", |s| {
            if WITH_CONTACT.contains(&s.shape) {
                Out::Text {
                    id: s.regime.id(),
                    label: regime_label(s.regime),
                }
            } else {
                Out::Missing
            }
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
            "Tensile stress σ_x at the centre",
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
    // The stress map's figures (issue 34, contact/stress.rs): in the API and the CSV; the map
    // shows them beside its field.
    OutputSpec {
        shapes: &[Shape::Cylinder],
        tests: DIAMETRAL,
        ..data(
            "centre_tension",
            Unit::Mpa,
            "Centre tension σ_x with the contact's arcs (Hondros)",
            |s| Out::maybe(s.stress.centre_tension_mpa),
        )
    },
    OutputSpec {
        shapes: &[Shape::Sphere],
        tests: AXIAL,
        ..data(
            "peak_pressure",
            Unit::Mpa,
            "Peak contact pressure p₀ (Hertz)",
            |s| Out::maybe(s.stress.peak_pressure_mpa),
        )
    },
    OutputSpec {
        shapes: &[Shape::Sphere],
        tests: AXIAL,
        ..data(
            "max_shear",
            Unit::Mpa,
            "Largest shear τ_max (Hertz)",
            |s| Out::maybe(s.stress.max_shear_mpa),
        )
    },
    OutputSpec {
        shapes: &[Shape::Sphere],
        tests: AXIAL,
        ..data(
            "max_shear_depth",
            Unit::Mm,
            "Depth of the largest shear below each contact",
            |s| Out::maybe(s.stress.max_shear_depth_mm),
        )
    },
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
    // The batch's summary and its specification's verdict (issues 14, 33), for the API, the CSV
    // and the exercises: `null` without a batch (or a specification with limits).
    diametral(data(
        "batch_mean",
        Unit::N,
        "Batch: mean breaking force",
        |s| batch_number(s, |b| b.mean_n),
    )),
    diametral(data(
        "batch_sd",
        Unit::N,
        "Batch: SD of the breaking force",
        |s| batch_number(s, |b| b.sd_n),
    )),
    diametral(data(
        "batch_rsd",
        Unit::Percent,
        "Batch: RSD of the breaking force",
        |s| batch_number(s, |b| b.rsd_pct),
    )),
    diametral(data(
        "batch_within",
        Unit::None,
        "Batch: tablets within limits",
        |s| Out::maybe(verdict(s).map(|v| v.within as f64)),
    )),
    diametral(data(
        "batch_meets",
        Unit::None,
        "Batch against its limits",
        |s| {
            verdict(s).map_or(Out::Missing, |v| Out::Flag {
                value: v.meets(),
                label: VERDICT_LABELS[usize::from(v.meets())],
            })
        },
    )),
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
