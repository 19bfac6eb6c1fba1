//! The parameter table: one row per URL key, with its kind, range, unit, texts, group, the
//! shapes and tests it applies to, what a change recomputes, its Table 1 preset field and its
//! accessor on [`Params`].

use crate::contact::{
    preset, LoadTest, Orientation, Shape, SphereModel, YieldConvention, DEFAULT_CYLINDER_HEIGHT_MM,
    MAX_BATCH, TABLE1_TENSILE_STRENGTH_MPA,
};

use super::key;
use super::row::{Access, Effect, Group, Kind, Spec, Value};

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
const ORIENTATIONS: &[(&str, &str)] = &[
    ("width", "Across its width (short axis)"),
    ("length", "Along its length (end to end)"),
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
/// The largest nominal value or limit of a specification (N): the limits' controls span a
/// tablet tester's range.
pub const SPEC_MAX_N: f64 = 1000.0;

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
        group: Group::Load,
        help: "How a capsule or oval tablet lies between the platens: on its edge, its length \
               along them, loaded across its width D (Pitt & Heasley's formula), or end to end \
               along its length, for which the lab has no formula of the breaking stress",
        shapes: ELONGATED,
        tests: DIAMETRAL,
        effect: Effect::State,
        omit: Some(Value::Choice("width")),
        ..row(
            key::ORIENT,
            "Orientation",
            "",
            Kind::Choice(ORIENTATIONS),
            // One orientation has a law, so the parameters hold none: `orient=length` is read
            // only to be refused (constraints.rs `keep_elongated`).
            Access::Choice(|_| Orientation::AcrossWidth.id(), |_, _| {}),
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
    Spec {
        group: Group::Batch,
        help: "The force the product is made to, drawn on the batch's chart (0: none)",
        shapes: TABLETS,
        tests: DIAMETRAL,
        effect: Effect::State,
        omit: Some(Value::Number(0.0)),
        ..row(
            key::NOM,
            "Nominal breaking force",
            "N",
            number(0.0, SPEC_MAX_N, 0.5, false),
            field!(spec_nominal_n),
        )
    },
    Spec {
        group: Group::Batch,
        help: "A tablet that breaks below it is out of specification (0: none)",
        shapes: TABLETS,
        tests: DIAMETRAL,
        effect: Effect::State,
        omit: Some(Value::Number(0.0)),
        ..row(
            key::LO,
            "Lower limit",
            "N",
            number(0.0, SPEC_MAX_N, 0.5, false),
            field!(spec_lower_n),
        )
    },
    Spec {
        group: Group::Batch,
        help: "A tablet that breaks above it is out of specification (0: none)",
        shapes: TABLETS,
        tests: DIAMETRAL,
        effect: Effect::State,
        omit: Some(Value::Number(0.0)),
        ..row(
            key::HI,
            "Upper limit",
            "N",
            number(0.0, SPEC_MAX_N, 0.5, false),
            field!(spec_upper_n),
        )
    },
];

/// Looks up a row of [`PARAMS`].
pub fn spec(key: &str) -> Option<&'static Spec> {
    PARAMS.iter().find(|s| s.key == key)
}
