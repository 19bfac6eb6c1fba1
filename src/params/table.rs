//! The parameter table: one row per URL key, with its kind, range, unit, texts, group, the
//! shapes and tests it applies to, what a change recomputes, its Table 1 preset field and its
//! accessor on [`Params`].

use crate::contact::{
    preset, LoadTest, Preset, Shape, SphereModel, YieldConvention, DEFAULT_CYLINDER_HEIGHT_MM,
    MAX_BATCH, TABLE1_TENSILE_STRENGTH_MPA,
};

use super::{key, Params};

/// What kind of control a parameter gets.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Kind {
    /// A number with a slider and a typed field. `log`: the slider moves on a log scale;
    /// `integer`: only whole numbers are valid.
    Number {
        min: f64,
        max: f64,
        step: f64,
        log: bool,
        integer: bool,
    },
    /// One of a few named choices: `(id, label)`.
    Choice(&'static [(&'static str, &'static str)]),
    /// On or off, encoded as `1` / `0`.
    Toggle,
}

/// Which part of the page a control belongs to.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Group {
    Material,
    Load,
    Model,
    View,
    /// State of the load–unload animation: in the share link, not a control of its own.
    Play,
    /// The breaking-force test of a batch of tablets (issue 14).
    Batch,
}

impl Group {
    pub const ALL: [Group; 6] = [
        Group::Material,
        Group::Load,
        Group::Model,
        Group::View,
        Group::Play,
        Group::Batch,
    ];

    pub fn id(self) -> &'static str {
        match self {
            Group::Material => "material",
            Group::Load => "load",
            Group::Model => "model",
            Group::View => "view",
            Group::Play => "play",
            Group::Batch => "batch",
        }
    }

    /// The legend of the group's fieldset.
    pub fn title(self) -> &'static str {
        match self {
            Group::Material => "Material",
            Group::Load => "Load",
            Group::Model => "Model",
            Group::View => "View",
            Group::Play => "Play a crush",
            Group::Batch => "Test a batch",
        }
    }

    /// Whether the page builds controls for the group's rows (the play state has its own).
    pub fn has_controls(self) -> bool {
        self != Group::Play
    }
}

/// What a change of a parameter makes stale.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Effect {
    /// The theory curves (and so the state): the material and the model.
    Curves,
    /// The state at the current force and the mesh, not the curves.
    State,
    /// The camera only: nothing is recomputed, the view is redrawn.
    View,
}

/// A parameter's value, typed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Value {
    Number(f64),
    /// The id of a choice.
    Choice(&'static str),
    Toggle(bool),
}

/// How a row reads and writes its field of [`Params`]. A choice's setter ignores an id that is
/// not one of the row's choices (the parser has refused it already, with a notice).
#[derive(Clone, Copy, Debug)]
pub enum Access {
    Number(fn(&Params) -> f64, fn(&mut Params, f64)),
    Choice(fn(&Params) -> &'static str, fn(&mut Params, &str)),
    Toggle(fn(&Params) -> bool, fn(&mut Params, bool)),
}

/// One row of the parameter table.
#[derive(Clone, Copy, Debug)]
pub struct Spec {
    /// URL query key, also the scripting API key.
    pub key: &'static str,
    pub label: &'static str,
    pub unit: &'static str,
    pub kind: Kind,
    pub group: Group,
    /// Shown in embed mode too.
    pub essential: bool,
    pub help: &'static str,
    /// The shapes whose model reads it (the page greys it out for the others).
    pub shapes: &'static [Shape],
    /// The tests whose model reads it (for round tablets; spheres are always axial).
    pub tests: &'static [LoadTest],
    pub effect: Effect,
    /// Its value in a Table 1 preset: set for the material rows, which a newly chosen preset or
    /// shape replaces.
    pub preset: Option<fn(&Preset) -> Value>,
    /// A force whose upper limit depends on the material ([`super::force_limit_n`]): parsed after the
    /// material and the model, within `0 ..= force_limit_n`.
    pub force: bool,
    /// Left out of the share link while at this value: the value a link without the key
    /// gets, so links written before the key existed stay as they were.
    pub omit: Option<Value>,
    pub access: Access,
}

impl Spec {
    pub fn get(&self, p: &Params) -> Value {
        match self.access {
            Access::Number(get, _) => Value::Number(get(p)),
            Access::Choice(get, _) => Value::Choice(get(p)),
            Access::Toggle(get, _) => Value::Toggle(get(p)),
        }
    }

    /// Writes a value of the row's own kind (others are ignored).
    pub fn set(&self, p: &mut Params, v: Value) {
        match (self.access, v) {
            (Access::Number(_, set), Value::Number(x)) => set(p, x),
            (Access::Choice(_, set), Value::Choice(id)) => set(p, id),
            (Access::Toggle(_, set), Value::Toggle(b)) => set(p, b),
            _ => {}
        }
    }

    /// The value as the query encodes it. Numbers use Rust's shortest round-trip formatting,
    /// so decoding the query gives back exactly the same `f64`; in exponent form where the plain
    /// one would be long (`1e-320`, not 322 characters).
    pub fn text(&self, p: &Params) -> String {
        match self.get(p) {
            Value::Number(x) => {
                let plain = x.to_string();
                let exp = format!("{x:e}");
                if plain.len() > 20 && exp.len() < plain.len() {
                    exp
                } else {
                    plain
                }
            }
            Value::Choice(id) => id.to_string(),
            Value::Toggle(b) => if b { "1" } else { "0" }.to_string(),
        }
    }

    /// Whether the row is a material value (a preset supplies it).
    pub fn is_material(&self) -> bool {
        self.preset.is_some()
    }
}

const SHAPES: &[(&str, &str)] = &[
    ("sphere", "Sphere"),
    ("cylinder", "Cylinder"),
    ("biconvex", "Biconvex tablet"),
    ("capsule", "Capsule tablet"),
    ("oval", "Oval tablet"),
];
const PRESET_CHOICES: &[(&str, &str)] = &[
    ("kostrolith-sphere", "Kostrolith sphere (r 0.7 mm)"),
    ("lactose-sphere", "Lactose sphere (r 0.1 mm)"),
    ("lactose-cylinder-4mm", "Lactose cylinder (c 4 mm)"),
    ("lactose-cylinder-5mm", "Lactose cylinder (c 5 mm)"),
    // Short: the select is as wide as its longest label (embed mode fits 640 px).
    ("mcc-typical", "MCC tablet (typical)"),
    ("lactose-typical", "Lactose tablet (typical)"),
    ("dcp-typical", "DCP tablet (typical)"),
    (CUSTOM, "Custom material"),
];
/// The preset id of a material that is no Table 1 entry.
pub const CUSTOM: &str = "custom";
const CONVENTIONS: &[(&str, &str)] = &[
    ("continuous", "Corrected Eq. 5 (continuous)"),
    ("paper", "Eq. 5 as printed (paper)"),
];

const TESTS: &[(&str, &str)] = &[
    ("axial", "Axial (along the axis)"),
    ("diametral", "Diametral (breaking force)"),
];
const LAWS: &[(&str, &str)] = &[
    ("antonyuk", "Antonyuk (the paper, Eq. 3)"),
    ("thornton-ning", "Thornton–Ning (DEM codes)"),
    ("hertz", "Hertz only (no yield)"),
];

const ALL_SHAPES: &[Shape] = &Shape::ALL;
/// The shapes a sphere law loads: the sphere, and a biconvex crown axially.
const SPHERE: &[Shape] = &[Shape::Sphere, Shape::Biconvex];
const CYLINDER: &[Shape] = &[Shape::Cylinder];
const ROUND: &[Shape] = &[Shape::Cylinder, Shape::Biconvex];
/// The tablets that stand on their edge: round and elongated ([`Shape::stands_on_edge`]).
const TABLETS: &[Shape] = &[
    Shape::Cylinder,
    Shape::Biconvex,
    Shape::Capsule,
    Shape::Oval,
];
const ELONGATED: &[Shape] = &[Shape::Capsule, Shape::Oval];
/// The shapes with a band W: the biconvex tablet (W < t) and the elongated ones (W ≤ t).
const BANDED: &[Shape] = &[Shape::Biconvex, Shape::Capsule, Shape::Oval];
const AXIAL: &[LoadTest] = &[LoadTest::Axial];
const DIAMETRAL: &[LoadTest] = &[LoadTest::Diametral];
const ONLY_SPHERE: &[Shape] = &[Shape::Sphere];

/// Band thickness a link without `band` gets (mm): with the 3 mm default height, 0.5 mm domes.
pub const DEFAULT_BAND_MM: f64 = 2.0;
/// Length a link without `L` gets (mm): twice the 10 mm width of the typical tablets, past the
/// L/D = 1.7 from which Pitt & Heasley's formula holds.
pub const DEFAULT_LENGTH_MM: f64 = 20.0;
/// Weibull modulus a link without `m` gets: a typical value for pharmaceutical compacts.
pub const DEFAULT_WEIBULL_MODULUS: f64 = 10.0;
pub const DEFAULT_SEED: u64 = 1;

const fn number(min: f64, max: f64, step: f64, log: bool) -> Kind {
    Kind::Number {
        min,
        max,
        step,
        log,
        integer: false,
    }
}

const fn whole(min: f64, max: f64) -> Kind {
    Kind::Number {
        min,
        max,
        step: 1.0,
        log: false,
        integer: true,
    }
}

/// A row with the common defaults: both shapes, recomputes the curves, no preset field.
const fn row(
    key: &'static str,
    label: &'static str,
    unit: &'static str,
    kind: Kind,
    access: Access,
) -> Spec {
    Spec {
        key,
        label,
        unit,
        kind,
        group: Group::Model,
        essential: false,
        help: "",
        shapes: ALL_SHAPES,
        tests: &LoadTest::ALL,
        effect: Effect::Curves,
        preset: None,
        force: false,
        omit: None,
        access,
    }
}

/// The accessor of a number field (`as usize` for whole-number fields).
macro_rules! field {
    ($f:ident) => {
        Access::Number(|p| p.$f, |p, v| p.$f = v)
    };
    ($f:ident as usize) => {
        Access::Number(|p| p.$f as f64, |p, v| p.$f = v as usize)
    };
}

/// The parameter table. The force rows' upper limit is per material ([`super::force_limit_n`]); their
/// row's range is the widest allowed.
pub const PARAMS: &[Spec] = &[
    Spec {
        group: Group::Material,
        essential: true,
        help: "Spherical tablet (Hertz / Antonyuk law), flat-faced cylinder (Ahmat law, Eq. 1), \
               biconvex tablet (domed faces on a band), or capsule and oval tablets (the \
               breaking-force test only)",
        preset: Some(|p| Value::Choice(p.shape.id())),
        ..row(
            key::SHAPE,
            "Shape",
            "",
            Kind::Choice(SHAPES),
            Access::Choice(
                |p| p.shape.id(),
                |p, id| {
                    if let Some(s) = Shape::from_id(id) {
                        p.shape = s;
                    }
                },
            ),
        )
    },
    Spec {
        group: Group::Material,
        essential: true,
        help: "A material of the paper's Table 1; explicit values below override it",
        effect: Effect::State,
        ..row(
            key::PRESET,
            "Material",
            "",
            Kind::Choice(PRESET_CHOICES),
            Access::Choice(
                |p| p.preset.unwrap_or(CUSTOM),
                |p, id| p.preset = preset(id).map(|x| x.id),
            ),
        )
    },
    Spec {
        group: Group::Material,
        help: "Elastic modulus of the tablet material (N/mm²)",
        preset: Some(|p| Value::Number(p.youngs_modulus_mpa)),
        ..row(
            key::E,
            "Young's modulus E",
            "MPa",
            number(1.0, 100_000.0, 1.0, true),
            field!(youngs_modulus_mpa),
        )
    },
    Spec {
        group: Group::Material,
        help: "Lateral contraction ratio, 0 ≤ γ < 0.5",
        preset: Some(|p| Value::Number(p.poisson_ratio)),
        ..row(
            key::NU,
            "Poisson ratio γ",
            "",
            number(0.0, 0.49, 0.01, false),
            field!(poisson_ratio),
        )
    },
    Spec {
        group: Group::Material,
        help: "Contact pressure at which plastic flow starts (spheres, biconvex crowns, and the \
               platen contacts of the diametral test; unused by the axial cylinder law)",
        preset: Some(|p| Value::Number(p.micro_yield_strength_mpa)),
        ..row(
            key::SY,
            "Yield strength s_y",
            "MPa",
            number(0.1, 10_000.0, 0.001, true),
            field!(micro_yield_strength_mpa),
        )
    },
    Spec {
        group: Group::Material,
        help: "Sphere radius r_s, tablet radius c = D/2 of a round tablet, or half the width \
               D/2 of a capsule or oval",
        preset: Some(|p| Value::Number(p.radius_mm)),
        ..row(
            key::R,
            "Radius",
            "mm",
            number(0.01, 50.0, 0.001, true),
            field!(radius_mm),
        )
    },
    Spec {
        group: Group::Material,
        help:
            "Initial height (overall thickness t) of a round, capsule or oval tablet; Table 1 gives \
               none, 3 mm is assumed",
        shapes: TABLETS,
        preset: Some(|p| Value::Number(p.height_mm.unwrap_or(DEFAULT_CYLINDER_HEIGHT_MM))),
        ..row(
            key::H,
            "Height h (thickness t)",
            "mm",
            number(0.1, 50.0, 0.01, true),
            field!(height_mm),
        )
    },
    Spec {
        group: Group::Material,
        help: "Thickness W of the band (land, wall) of a domed tablet, W < h; the domes are \
               (h − W)/2 deep; a capsule or oval with W = h is flat-faced",
        shapes: BANDED,
        omit: Some(Value::Number(DEFAULT_BAND_MM)),
        ..row(
            key::BAND,
            "Band thickness W",
            "mm",
            number(0.01, 50.0, 0.01, true),
            field!(band_mm),
        )
    },
    Spec {
        group: Group::Material,
        help: "Overall length L of a capsule or oval tablet, along its long axis; from 1.7 × the \
               width D = 2r, where Pitt & Heasley's (2013) tensile-strength formula holds",
        shapes: ELONGATED,
        omit: Some(Value::Number(DEFAULT_LENGTH_MM)),
        ..row(
            key::L,
            "Length L",
            "mm",
            number(0.02, 200.0, 0.01, true),
            field!(length_mm),
        )
    },
    Spec {
        group: Group::Material,
        // In a batch the Weibull scale σ_0 of contact/strength.rs: its mean σ_0·Γ(1 + 1/m).
        help: "Tensile strength σ_t of the compact: the diametral test breaks the tablet when \
               the stress at its centre reaches it (Table 1 gives none: 1.5 MPa assumed). In a \
               batch it is the Weibull characteristic (scale) strength: 63 % of the tablets \
               break below it, and their mean is ts·Γ(1 + 1/m), 0.951·ts at m = 10",
        shapes: TABLETS,
        tests: DIAMETRAL,
        preset: Some(|p| Value::Number(p.tensile_strength_mpa)),
        omit: Some(Value::Number(TABLE1_TENSILE_STRENGTH_MPA)),
        ..row(
            key::TS,
            "Tensile strength σ_t",
            "MPa",
            number(0.01, 100.0, 0.01, true),
            field!(tensile_strength_mpa),
        )
    },
    Spec {
        group: Group::Load,
        essential: true,
        help: "Force of the platens on the tablet",
        effect: Effect::State,
        force: true,
        ..row(
            key::F,
            "Platen force F",
            "N",
            number(0.0, 1.0e6, 0.0, false),
            field!(force_n),
        )
    },
    Spec {
        group: Group::Load,
        essential: true,
        help: "Axial: platens on the faces. Diametral: the tablet on its edge, loaded across a \
               diameter until it splits (USP <1217>)",
        // A choice for the shapes with both tests: round tablets. A sphere is always loaded
        // axially, an elongated tablet always across its short axis (Shape::has_axial_law).
        shapes: ROUND,
        omit: Some(Value::Choice("axial")),
        ..row(
            key::TEST,
            "Test",
            "",
            Kind::Choice(TESTS),
            Access::Choice(
                |p| p.test.id(),
                |p, id| {
                    if let Some(t) = LoadTest::from_id(id) {
                        p.test = t;
                    }
                },
            ),
        )
    },
    Spec {
        essential: true,
        help: "Eq. 5 as printed breaks continuity at yield by √2; the corrected form is continuous",
        shapes: SPHERE,
        tests: AXIAL,
        ..row(
            key::YIELD,
            "Yield point formula",
            "",
            Kind::Choice(CONVENTIONS),
            Access::Choice(
                |p| p.yield_convention.id(),
                |p, id| {
                    if let Some(c) = YieldConvention::from_id(id) {
                        p.yield_convention = c;
                    }
                },
            ),
        )
    },
    Spec {
        essential: true,
        help: "Past yield: Antonyuk (the paper; slope drops to 7/9 of Hertz's at yield), \
               Thornton–Ning (DEM codes; slope continuous), or Hertz (never yields); the last two \
               use the continuous yield point",
        shapes: SPHERE,
        tests: AXIAL,
        omit: Some(Value::Choice("antonyuk")),
        ..row(
            key::LAW,
            "Law past yield",
            "",
            Kind::Choice(LAWS),
            Access::Choice(
                |p| p.sphere_model.id(),
                |p, id| {
                    if let Some(m) = SphereModel::from_id(id) {
                        p.sphere_model = m;
                    }
                },
            ),
        )
    },
    Spec {
        help: "Modes of the Bloor–Wilson series (Eq. 9); circles need only n = 1",
        ..row(
            key::MODES,
            "Shape detail (Fourier modes N)",
            "",
            whole(1.0, 16.0),
            field!(modes as usize),
        )
    },
    Spec {
        help: "Divisions of u and w (v gets twice as many); 10 gives the paper's 2000 cells",
        effect: Effect::State,
        ..row(
            key::RES,
            "Mesh resolution",
            "cells",
            whole(4.0, 64.0),
            field!(resolution as usize),
        )
    },
    Spec {
        help: "0: frictionless platens, uniform radius (the paper); 1: ends held, barrelled",
        shapes: CYLINDER,
        tests: AXIAL,
        ..row(
            key::FRIC,
            "Platen friction κ",
            "",
            number(0.0, 1.0, 0.01, false),
            field!(friction),
        )
    },
    Spec {
        group: Group::View,
        essential: true,
        help: "Show v ∈ [π/2, 2π] so the interior cells of the solid are visible",
        effect: Effect::State,
        ..row(
            key::CUT,
            "Cut away a quarter",
            "",
            Kind::Toggle,
            Access::Toggle(|p| p.cutaway, |p, v| p.cutaway = v),
        )
    },
    Spec {
        group: Group::View,
        help: "Camera angle around the tablet's axis",
        effect: Effect::View,
        ..row(
            key::AZ,
            "View azimuth",
            "°",
            number(-180.0, 180.0, 1.0, false),
            field!(view_azimuth_deg),
        )
    },
    Spec {
        group: Group::View,
        help: "Camera angle above the platen plane",
        effect: Effect::View,
        ..row(
            key::EL,
            "View elevation",
            "°",
            number(-85.0, 85.0, 1.0, false),
            field!(view_elevation_deg),
        )
    },
    Spec {
        group: Group::View,
        help: "Magnification of the 3D view",
        effect: Effect::View,
        ..row(
            key::ZOOM,
            "Zoom",
            "×",
            number(0.25, 8.0, 0.01, true),
            field!(view_zoom),
        )
    },
    Spec {
        group: Group::Play,
        help: "Largest force reached before unloading (0: loading); set by Play a crush",
        shapes: ONLY_SPHERE,
        tests: AXIAL,
        effect: Effect::State,
        force: true,
        omit: Some(Value::Number(0.0)),
        ..row(
            key::UNLOAD,
            "Unloading from F_max",
            "N",
            number(0.0, 1.0e6, 0.0, false),
            field!(unload_from_n),
        )
    },
    Spec {
        group: Group::Batch,
        help:
            "Tablets in the batch the breaking-force test crushes in turn (Ph. Eur. 2.9.8: 10, each in the same orientation); 0: none",
        shapes: TABLETS,
        tests: DIAMETRAL,
        effect: Effect::State,
        omit: Some(Value::Number(0.0)),
        ..row(
            key::BATCH,
            "Tablets in the batch",
            "",
            whole(0.0, MAX_BATCH as f64),
            field!(batch as usize),
        )
    },
    Spec {
        group: Group::Batch,
        help: "Weibull modulus of the strengths: larger is less scatter (compacts: about 5–20)",
        shapes: TABLETS,
        tests: DIAMETRAL,
        omit: Some(Value::Number(DEFAULT_WEIBULL_MODULUS)),
        ..row(
            key::M,
            "Weibull modulus m",
            "",
            number(1.0, 100.0, 0.1, true),
            field!(weibull_modulus),
        )
    },
    Spec {
        group: Group::Batch,
        help: "Seed of the batch's strengths: the same seed gives the same batch",
        shapes: TABLETS,
        tests: DIAMETRAL,
        omit: Some(Value::Number(DEFAULT_SEED as f64)),
        ..row(
            key::SEED,
            "Seed",
            "",
            whole(0.0, u32::MAX as f64),
            Access::Number(|p| p.seed as f64, |p, v| p.seed = v as u64),
        )
    },
    Spec {
        group: Group::Batch,
        help: "The tablet under the platens: 0 the nominal one (strength σ_t), i the batch's i-th",
        shapes: TABLETS,
        tests: DIAMETRAL,
        omit: Some(Value::Number(0.0)),
        ..row(
            key::TABLET,
            "Tablet loaded",
            "",
            whole(0.0, MAX_BATCH as f64),
            field!(tablet as usize),
        )
    },
];

/// Looks up a row of [`PARAMS`].
pub fn spec(key: &str) -> Option<&'static Spec> {
    PARAMS.iter().find(|s| s.key == key)
}
