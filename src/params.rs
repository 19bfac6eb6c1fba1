//! The parameter table, presets, validation and the URL query codec.
//!
//! One table ([`PARAMS`]) holds, per key: label, unit, range, step, help, group, the shapes it
//! applies to, what a change of it recomputes, its Table 1 preset field and its accessor on
//! [`Params`]. Everything else follows from the rows: the URL codec, the JSON view the page
//! reads, the material keys a preset replaces, the curves' cache key, the view-only shortcut and
//! the page's controls. A new parameter is a field of [`Params`] plus one row.
//!
//! Every input path (URL query, slider, typed field, scripting API) ends in [`parse`]: untrusted
//! text is parsed once into a typed [`Params`]; a value that is malformed or out of range is
//! replaced (clamped, or the default) and reported as a [`Notice`] the page shows. Nothing here
//! fails: the worst input yields the default state and a list of notices.

use std::collections::BTreeMap;
use std::fmt::Write as _;

use crate::contact::{
    preset, tablet_strength_mpa, CylinderLaw, CylinderMaterial, LoadTest, Preset, Shape, SphereLaw,
    SphereMaterial, SphereModel, Tablet, YieldConvention, DEFAULT_CYLINDER_HEIGHT_MM, MAX_BATCH,
    PRESETS, TABLE1_TENSILE_STRENGTH_MPA,
};
use crate::i18n::{Arg, Args};
use crate::shape::cup_radius_mm;

/// The validated state of the simulation: everything the model needs and the share link holds.
#[derive(Clone, Debug, PartialEq)]
pub struct Params {
    pub shape: Shape,
    /// The Table 1 preset whose values are in use, or `None` once any material value differs.
    pub preset: Option<&'static str>,
    pub youngs_modulus_mpa: f64,
    pub poisson_ratio: f64,
    pub micro_yield_strength_mpa: f64,
    /// Sphere radius r_s, or tablet radius c for a cylinder (Table 1's "Radius" column).
    pub radius_mm: f64,
    /// Initial cylinder height h (unused for spheres).
    pub height_mm: f64,
    pub force_n: f64,
    pub yield_convention: YieldConvention,
    /// Fourier modes N of the Bloor–Wilson solution (Eq. 9).
    pub modes: usize,
    /// Cells per unit of u and w; v gets twice as many (the paper's 10 → 10 × 10 × 20 = 2000 cells).
    pub resolution: usize,
    /// Show the cut-away v ∈ [π/2, 2π] of the paper's Fig. 5 instead of the whole solid.
    pub cutaway: bool,
    /// Platen friction κ ∈ [0, 1] for the cylinder's barrelling (0 = frictionless, the paper's case).
    pub friction: f64,
    /// Camera: azimuth and elevation in degrees, and a zoom factor. View state only: it never
    /// changes an output, but the share link carries it so a link shows the same picture.
    pub view_azimuth_deg: f64,
    pub view_elevation_deg: f64,
    pub view_zoom: f64,
    /// The largest force reached before unloading began (N), for the sphere's unloading branch
    /// (science.md §3.7); 0 = on the loading curve. Effective only while 0 < F < this value:
    /// the state then follows [`crate::contact::SphereUnloading`] from it. Cylinders retrace
    /// Eq. 1, so it changes nothing there. Set by the "Play a crush" animation.
    pub unload_from_n: f64,
    /// How a round tablet is loaded: along its axis, or across a diameter to fracture (issue 14).
    pub test: LoadTest,
    /// Tensile strength σ_0 (MPa): the nominal tablet breaks when its centre stress reaches it;
    /// the characteristic value of the batch's Weibull strengths.
    pub tensile_strength_mpa: f64,
    /// The law past yield of a sphere, and of a biconvex crown loaded axially.
    pub sphere_model: SphereModel,
    /// Band (land) thickness W of a biconvex tablet (mm), W < h.
    pub band_mm: f64,
    /// Tablets in the batch (0 = no batch).
    pub batch: usize,
    /// Weibull modulus m of the strengths.
    pub weibull_modulus: f64,
    /// Seed of the batch's generator.
    pub seed: u64,
    /// Which tablet is loaded: 0 = the nominal one (strength σ_0), i ≥ 1 = tablet i of the
    /// seeded batch (its Weibull strength), so the page crushes the batch in turn.
    pub tablet: usize,
}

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
    /// A force whose upper limit depends on the material ([`force_limit_n`]): parsed after the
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
    /// so decoding the query gives back exactly the same `f64`.
    pub fn text(&self, p: &Params) -> String {
        match self.get(p) {
            Value::Number(x) => x.to_string(),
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
const AXIAL: &[LoadTest] = &[LoadTest::Axial];
const DIAMETRAL: &[LoadTest] = &[LoadTest::Diametral];
const BICONVEX: &[Shape] = &[Shape::Biconvex];
const ONLY_SPHERE: &[Shape] = &[Shape::Sphere];

/// Band thickness a link without `band` gets (mm): with the 3 mm default height, 0.5 mm domes.
pub const DEFAULT_BAND_MM: f64 = 2.0;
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

/// The parameter table. The force rows' upper limit is per material ([`force_limit_n`]); their
/// row's range is the widest allowed.
pub const PARAMS: &[Spec] = &[
    Spec {
        group: Group::Material,
        essential: true,
        help: "Spherical tablet (Hertz / Antonyuk law), flat-faced cylinder (Ahmat law, Eq. 1) or \
               biconvex tablet (domed faces on a band)",
        preset: Some(|p| Value::Choice(p.shape.id())),
        ..row(
            "shape",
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
            "preset",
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
            "E",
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
            "nu",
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
            "sy",
            "Micro-yield strength s_y",
            "MPa",
            number(0.1, 10_000.0, 0.001, true),
            field!(micro_yield_strength_mpa),
        )
    },
    Spec {
        group: Group::Material,
        help: "Sphere radius r_s, or tablet radius c = D/2 of a round tablet",
        preset: Some(|p| Value::Number(p.radius_mm)),
        ..row(
            "r",
            "Radius",
            "mm",
            number(0.01, 50.0, 0.001, true),
            field!(radius_mm),
        )
    },
    Spec {
        group: Group::Material,
        help:
            "Initial height (overall thickness t) of a round tablet; Table 1 gives none, 3 mm is \
               assumed",
        shapes: ROUND,
        preset: Some(|p| Value::Number(p.height_mm.unwrap_or(DEFAULT_CYLINDER_HEIGHT_MM))),
        ..row(
            "h",
            "Height h (thickness t)",
            "mm",
            number(0.1, 50.0, 0.01, true),
            field!(height_mm),
        )
    },
    Spec {
        group: Group::Material,
        help: "Thickness W of the cylindrical band (land) of a biconvex tablet, W < h; the domes \
               are (h − W)/2 deep",
        shapes: BICONVEX,
        omit: Some(Value::Number(DEFAULT_BAND_MM)),
        ..row(
            "band",
            "Band thickness W",
            "mm",
            number(0.01, 50.0, 0.01, true),
            field!(band_mm),
        )
    },
    Spec {
        group: Group::Material,
        help: "Tensile strength σ_t of the compact: the diametral test breaks the tablet when \
               the stress at its centre reaches it (Table 1 gives none: 1.5 MPa assumed)",
        shapes: ROUND,
        tests: DIAMETRAL,
        preset: Some(|p| Value::Number(p.tensile_strength_mpa)),
        omit: Some(Value::Number(TABLE1_TENSILE_STRENGTH_MPA)),
        ..row(
            "ts",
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
            "F",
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
               diameter until it splits (Ph. Eur. 2.9.8, USP <1217>)",
        shapes: ROUND,
        omit: Some(Value::Choice("axial")),
        ..row(
            "test",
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
            "yield",
            "Yield point (Eq. 5)",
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
            "law",
            "Sphere law",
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
            "modes",
            "Fourier modes N",
            "",
            whole(1.0, 16.0),
            field!(modes as usize),
        )
    },
    Spec {
        help: "Divisions of u and w (v gets twice as many); 10 gives the paper's 2000 cells",
        effect: Effect::State,
        ..row(
            "res",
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
            "fric",
            "Platen friction κ (cylinder)",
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
            "cut",
            "Cut-away (Fig. 5)",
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
            "az",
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
            "el",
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
            "zoom",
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
            "unload",
            "Unloading from F_max",
            "N",
            number(0.0, 1.0e6, 0.0, false),
            field!(unload_from_n),
        )
    },
    Spec {
        group: Group::Batch,
        help:
            "Tablets in the batch the breaking-force test crushes in turn (Ph. Eur.: 10); 0: none",
        shapes: ROUND,
        tests: DIAMETRAL,
        effect: Effect::State,
        omit: Some(Value::Number(0.0)),
        ..row(
            "batch",
            "Tablets in the batch",
            "",
            whole(0.0, MAX_BATCH as f64),
            field!(batch as usize),
        )
    },
    Spec {
        group: Group::Batch,
        help: "Weibull modulus of the strengths: larger is less scatter (compacts: about 5–20)",
        shapes: ROUND,
        tests: DIAMETRAL,
        omit: Some(Value::Number(DEFAULT_WEIBULL_MODULUS)),
        ..row(
            "m",
            "Weibull modulus m",
            "",
            number(1.0, 100.0, 0.1, true),
            field!(weibull_modulus),
        )
    },
    Spec {
        group: Group::Batch,
        help: "Seed of the batch's strengths: the same seed gives the same batch",
        shapes: ROUND,
        tests: DIAMETRAL,
        omit: Some(Value::Number(DEFAULT_SEED as f64)),
        ..row(
            "seed",
            "Seed",
            "",
            whole(0.0, u32::MAX as f64),
            Access::Number(|p| p.seed as f64, |p, v| p.seed = v as u64),
        )
    },
    Spec {
        group: Group::Batch,
        help: "The tablet under the platens: 0 the nominal one (strength σ_t), i the batch's i-th",
        shapes: ROUND,
        tests: DIAMETRAL,
        omit: Some(Value::Number(0.0)),
        ..row(
            "tablet",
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

/// Keys the page itself uses that are not simulation state (the shell's own link keys): the
/// parser passes them over without a notice, and the shell reads them from this list.
pub const SHELL_KEYS: &[ShellKey] = &[
    ShellKey {
        key: "embed",
        help: "1: the page as a component of course material (fewer controls)",
    },
    ShellKey {
        key: "explain",
        help: "1: the explanation panel opens",
    },
    ShellKey {
        key: "pin",
        help: "a share-link query whose curves are drawn dotted for comparison",
    },
    ShellKey {
        key: "contrast",
        help: "1: high contrast (projector); 0: off even when the system asks for more contrast",
    },
    ShellKey {
        key: "origin",
        help: "a comma list of the origins whose pages may script the embedded lab by messages",
    },
    ShellKey {
        key: "show",
        help: "a comma list of the panels shown in embed mode (play, compare, export, explain, …)",
    },
    ShellKey {
        key: "lock",
        help: "a comma list of parameter keys the student cannot change (the host page still can)",
    },
    ShellKey {
        key: "lang",
        help: "the page's language (en, de, es, fr); without it the browser's preferred one",
    },
];

/// A key of the page's own (not simulation state) that a link may carry.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ShellKey {
    pub key: &'static str,
    pub help: &'static str,
}

/// A value from the input that was not used as given.
#[derive(Clone, Debug, PartialEq)]
pub struct Notice {
    /// The query key, as the user wrote it.
    pub key: String,
    /// The sentence in English (the scripting API's), from the template of `code`.
    pub message: String,
    /// Its template in [`crate::i18n::NOTICES`]: the page says it in its own language.
    pub code: &'static str,
    pub args: Args,
}

impl Notice {
    /// The notice of template `code` with `args`, its English sentence rendered.
    pub fn new(
        key: impl Into<String>,
        code: &'static str,
        args: Vec<(&'static str, Arg)>,
    ) -> Notice {
        let args = Args(args);
        Notice {
            key: key.into(),
            message: crate::i18n::render(crate::i18n::notice_template(code), &args),
            code,
            args,
        }
    }
}

/// The default preset: the paper's Kostrolith sphere, the one whose Table 1 entry is consistent.
pub const DEFAULT_PRESET: &str = "kostrolith-sphere";
/// Default force as a multiple of the plastic-onset force: past yield, so the page opens on the
/// paper's elastic–plastic subject.
const DEFAULT_FORCE_FACTOR: f64 = 3.0;
const DEFAULT_MODES: usize = 1;
const DEFAULT_RESOLUTION: usize = 10;
const DEFAULT_AZIMUTH_DEG: f64 = 35.0;
const DEFAULT_ELEVATION_DEG: f64 = 20.0;

impl Default for Params {
    fn default() -> Self {
        let p = preset(DEFAULT_PRESET).expect("default preset exists");
        let mut params = Params::from_preset(p);
        params.force_n = default_force_n(&params);
        params
    }
}

impl Params {
    /// The material of a Table 1 preset (its rows' preset fields) with the other settings at
    /// their defaults (force 0).
    pub fn from_preset(p: &'static Preset) -> Self {
        let mut params = Params {
            shape: p.shape,
            preset: Some(p.id),
            // The material values follow from the rows' preset fields below.
            youngs_modulus_mpa: 0.0,
            poisson_ratio: 0.0,
            micro_yield_strength_mpa: 0.0,
            radius_mm: 0.0,
            height_mm: 0.0,
            force_n: 0.0,
            yield_convention: YieldConvention::default(),
            modes: DEFAULT_MODES,
            resolution: DEFAULT_RESOLUTION,
            cutaway: true,
            friction: 0.0,
            view_azimuth_deg: DEFAULT_AZIMUTH_DEG,
            view_elevation_deg: DEFAULT_ELEVATION_DEG,
            view_zoom: 1.0,
            unload_from_n: 0.0,
            test: LoadTest::Axial,
            tensile_strength_mpa: 0.0,
            sphere_model: SphereModel::Antonyuk,
            band_mm: DEFAULT_BAND_MM,
            batch: 0,
            weibull_modulus: DEFAULT_WEIBULL_MODULUS,
            seed: DEFAULT_SEED,
            tablet: 0,
        };
        for s in PARAMS {
            if let Some(value) = s.preset {
                s.set(&mut params, value(p));
            }
        }
        params
    }

    /// The sphere law's material: the sphere, or for a biconvex tablet its crown, a sphere of
    /// the cup radius (issue 14).
    pub fn sphere_material(&self) -> SphereMaterial {
        SphereMaterial {
            radius_mm: self.sphere_radius_mm(),
            youngs_modulus_mpa: self.youngs_modulus_mpa,
            poisson_ratio: self.poisson_ratio,
            micro_yield_strength_mpa: self.micro_yield_strength_mpa,
        }
    }

    /// r_s of the sphere law: the sphere's radius, or a biconvex tablet's cup radius
    /// R_cup = (c² + d²)/(2d), d = (h − W)/2.
    pub fn sphere_radius_mm(&self) -> f64 {
        match self.shape {
            Shape::Biconvex => self.cup_radius_mm(),
            _ => self.radius_mm,
        }
    }

    /// A biconvex tablet's cup radius (mm), from c and the cup depth (h − W)/2.
    pub fn cup_radius_mm(&self) -> f64 {
        cup_radius_mm(self.radius_mm, 0.5 * (self.height_mm - self.band_mm))
    }

    /// The sphere law in the chosen yield convention and model.
    pub fn sphere_law(&self) -> Result<SphereLaw, crate::contact::ContactError> {
        SphereLaw::with_model(
            self.sphere_material(),
            self.yield_convention,
            self.sphere_model,
        )
    }

    /// The test that applies: spheres are always loaded axially.
    pub fn effective_test(&self) -> LoadTest {
        if self.shape.is_round_tablet() {
            self.test
        } else {
            LoadTest::Axial
        }
    }

    /// True for a round tablet in the diametral test.
    pub fn is_diametral(&self) -> bool {
        self.effective_test() == LoadTest::Diametral
    }

    /// The round tablet's geometry for the diametral formulas (biconvex: with its band).
    pub fn tablet_geometry(&self) -> Tablet {
        Tablet {
            diameter_mm: 2.0 * self.radius_mm,
            thickness_mm: self.height_mm,
            band_mm: (self.shape == Shape::Biconvex).then_some(self.band_mm),
        }
    }

    /// Strength of the tablet under the platens (MPa): σ_0, or tablet i's Weibull strength.
    pub fn tablet_strength_mpa(&self) -> f64 {
        tablet_strength_mpa(
            self.tensile_strength_mpa,
            self.weibull_modulus,
            self.seed,
            self.tablet,
        )
        .unwrap_or(self.tensile_strength_mpa)
    }

    /// The breaking force of the tablet under the platens (N), if its formula applies.
    pub fn breaking_force_n(&self) -> Option<f64> {
        self.tablet_geometry()
            .breaking_force_n(self.tablet_strength_mpa())
    }

    pub fn cylinder_material(&self) -> CylinderMaterial {
        CylinderMaterial {
            radius_mm: self.radius_mm,
            height_mm: self.height_mm,
            youngs_modulus_mpa: self.youngs_modulus_mpa,
            poisson_ratio: self.poisson_ratio,
        }
    }

    /// True when the state is on the sphere's unloading branch (science.md §3.7).
    pub fn is_unloading(&self) -> bool {
        self.shape == Shape::Sphere && self.unload_from_n > self.force_n
    }

    /// The canonical share-link query: every key of the table, in table order.
    pub fn to_query(&self) -> String {
        let mut out = form_urlencoded::Serializer::new(String::new());
        for (k, v) in self.to_pairs() {
            let omit = spec(&k).is_some_and(|s| s.omit == Some(s.get(self)));
            if !omit {
                out.append_pair(&k, &v);
            }
        }
        out.finish()
    }

    /// The key/value pairs of the canonical state, for merging a partial update over it.
    pub fn to_pairs(&self) -> Vec<(String, String)> {
        PARAMS
            .iter()
            .map(|s| (s.key.to_string(), s.text(self)))
            .collect()
    }

    /// The values of the rows of one effect, as text: equal texts, equal values.
    pub fn texts_of(&self, effect: Effect) -> Vec<String> {
        PARAMS
            .iter()
            .filter(|s| s.effect == effect)
            .map(|s| s.text(self))
            .collect()
    }

    /// True when `other` differs from `self` in the camera at most: nothing to recompute.
    pub fn same_but_view(&self, other: &Params) -> bool {
        PARAMS
            .iter()
            .filter(|s| s.effect != Effect::View)
            .all(|s| s.get(self) == s.get(other))
    }

    fn matches_preset(&self, p: &Preset) -> bool {
        PARAMS.iter().all(|s| {
            // A cylinder's preset describes the biconvex tablet's material too.
            if s.key == "shape" {
                return p.shape.shares_material_with(self.shape);
            }
            s.preset.is_none_or(|value| s.get(self) == value(p))
        })
    }
}

/// The two force bounds of a material, in N: the slider's readable range and the largest force a
/// typed, linked or scripted value may have (where the law stops describing a tablet).
///
/// Spheres: the range is ten times the plastic-onset force (the range of the paper's Fig. 7),
/// rounded up for a readable slider; the limit is the force that flattens the sphere by its
/// radius (ω = r_s), the end of the range the law is defined on, and the range never passes it.
/// Cylinders: the range is the force whose Eq. 1 stroke is a quarter of the height (past the
/// 0.2·h validity limit, so the warning can be seen), rounded up; the limit is a stroke of three
/// quarters of the height, above any rounded range (at most 2.5 × a quarter).
fn force_bounds_n(params: &Params) -> (f64, f64) {
    let fallback = 100.0;
    if params.is_diametral() {
        // Diametral: past the breaking force of the tablet under the platens, so it can break.
        return match params.breaking_force_n() {
            Some(f_b) if f_b.is_finite() && f_b > 0.0 => (nice_ceiling(1.25 * f_b), 2.0 * f_b),
            _ => (fallback, fallback),
        };
    }
    match params.shape {
        Shape::Sphere | Shape::Biconvex => match params.sphere_law() {
            Ok(law) => {
                let readable = nice_ceiling(10.0 * law.plastic_onset_force_n());
                // A sphere ends at ω = r_s; a crown where the flat reaches the band, ω = h − W.
                let end = match params.shape {
                    Shape::Biconvex => 0.99 * (params.height_mm - params.band_mm),
                    _ => params.radius_mm,
                };
                match law.force_n(end) {
                    Ok(limit) => (readable.min(limit), limit),
                    Err(_) => (readable, readable),
                }
            }
            Err(_) => (fallback, fallback),
        },
        Shape::Cylinder => {
            match CylinderLaw::new(params.cylinder_material()).and_then(|law| law.stroke_mm(1.0)) {
                Ok(per_newton) if per_newton.abs() > 0.0 => {
                    let full_height_n = params.height_mm / per_newton.abs();
                    (nice_ceiling(0.25 * full_height_n), 0.75 * full_height_n)
                }
                _ => (fallback, fallback),
            }
        }
    }
}

/// The largest force a typed, linked or scripted value may have for this material, in N
/// ([`force_bounds_n`]).
pub fn force_limit_n(params: &Params) -> f64 {
    force_bounds_n(params).1
}

/// The slider's range of a material, whatever its forces ([`force_bounds_n`]).
pub fn force_range_n(params: &Params) -> f64 {
    force_bounds_n(params).0
}

/// The force range the slider and the charts offer, in N: the material's readable range, grown
/// to include the forces of the state (the force, and a sphere's unloading F_max) when one was
/// set past it, so that the charts hold the current point and the whole loop.
pub fn force_max_n(params: &Params) -> f64 {
    let (range, limit) = force_bounds_n(params);
    let reached = PARAMS
        .iter()
        .filter(|s| s.force && s.shapes.contains(&params.shape))
        .filter_map(|s| match s.get(params) {
            Value::Number(f) => Some(f),
            _ => None,
        })
        .fold(0.0, f64::max);
    if reached > range {
        nice_ceiling(reached).min(limit).max(reached)
    } else {
        range
    }
}

/// The force a material opens with, within its slider range.
fn default_force_n(params: &Params) -> f64 {
    let max = force_range_n(params);
    let f = if params.is_diametral() {
        params.breaking_force_n().map_or(0.3 * max, |f_b| 0.5 * f_b)
    } else {
        match params.shape {
            Shape::Sphere => params
                .sphere_law()
                .map(|law| DEFAULT_FORCE_FACTOR * law.plastic_onset_force_n())
                .unwrap_or(0.3 * max),
            // A crown opens with a flat well inside the dome: ω a quarter of the two cup depths.
            Shape::Biconvex => match params.sphere_law() {
                Ok(law) => law
                    .force_n(0.25 * (params.height_mm - params.band_mm))
                    .unwrap_or(0.3 * max)
                    .min(DEFAULT_FORCE_FACTOR * law.plastic_onset_force_n()),
                Err(_) => 0.3 * max,
            },
            Shape::Cylinder => 0.3 * max,
        }
    };
    // Rounded for a readable slider, but never up past the range (E = 8: 2.01 > 2.005 N).
    let rounded = round_sig(f.min(max), 3);
    if rounded > max {
        max
    } else {
        rounded
    }
}

/// Rounds up to 1, 2 or 5 times a power of ten, so slider ranges read well.
fn nice_ceiling(x: f64) -> f64 {
    if !(x.is_finite() && x > 0.0) {
        return 1.0;
    }
    let p = 10f64.powf(x.log10().floor());
    for m in [1.0, 2.0, 5.0, 10.0] {
        if m * p >= x * (1.0 - 1e-12) {
            return m * p;
        }
    }
    10.0 * p
}

fn round_sig(x: f64, digits: i32) -> f64 {
    if x == 0.0 || !x.is_finite() {
        return x;
    }
    let p = 10f64.powi(digits - 1 - x.abs().log10().floor() as i32);
    (x * p).round() / p
}

/// A number as a notice shows it: 4 significant digits (`113.1`, `4.295e9`), so that no
/// sentence carries a limit's 17 digits; the params keep the exact value.
pub fn notice_number(v: f64) -> String {
    // `{:.3e}` rounds to 4 significant digits in decimal; parsing back gives the shortest text.
    let rounded = format!("{v:.3e}").parse::<f64>().unwrap_or(v);
    // Exponent form from 1e6 on: written out, 4295000000 would read as 10 digits.
    if rounded.abs() >= 1e6 {
        format!("{rounded:e}")
    } else {
        typed_number(rounded)
    }
}

/// A number the user typed, echoed as typed (the shortest text that reads back the same), never
/// 300 digits long.
pub fn typed_number(v: f64) -> String {
    let a = v.abs();
    if a != 0.0 && !(1e-6..1e15).contains(&a) {
        format!("{v:e}")
    } else {
        format!("{v}")
    }
}

/// Parses a URL query string (with or without the leading `?`).
pub fn parse_query(query: &str) -> (Params, Vec<Notice>) {
    let q = query.strip_prefix('?').unwrap_or(query);
    let pairs: Vec<(String, String)> = form_urlencoded::parse(q.as_bytes())
        .map(|(k, v)| (k.into_owned(), v.into_owned()))
        .collect();
    parse(&pairs)
}

/// Parses key/value pairs into validated params. Later pairs win over earlier ones; a preset
/// supplies the material, explicit values override it; every value not used as given is noticed.
pub fn parse(pairs: &[(String, String)]) -> (Params, Vec<Notice>) {
    let mut notices = Vec::new();
    let mut values: BTreeMap<&str, &str> = BTreeMap::new();
    let mut unknown: Vec<&str> = Vec::new();
    for (k, v) in pairs {
        match spec(k) {
            Some(s) => {
                let v = v.trim();
                match values.get(s.key) {
                    // A malformed value falls back to the key's earlier one (in an update: the
                    // current state), so nothing already entered is lost.
                    Some(previous) if !well_formed(s, v) => notices.push(Notice::new(
                        s.key,
                        "malformed_kept",
                        vec![
                            ("key", Arg::text(s.key)),
                            ("given", Arg::text(shorten(v))),
                            ("kept", Arg::text(*previous)),
                        ],
                    )),
                    _ => {
                        // A malformed value a later one replaces is named too (found by
                        // tests/e2e/fuzz.test.mjs, seed 13 in WebKit: `h=--1&h=0.35` said nothing).
                        if let Some(previous) =
                            values.get(s.key).copied().filter(|p| !well_formed(s, p))
                        {
                            notices.push(Notice::new(
                                s.key,
                                "malformed_replaced",
                                vec![
                                    ("key", Arg::text(s.key)),
                                    ("given", Arg::text(shorten(previous))),
                                    ("used", Arg::text(shorten(v))),
                                ],
                            ));
                        }
                        values.insert(s.key, v);
                    }
                }
            }
            None if SHELL_KEYS.iter().any(|s| s.key == k) => {}
            None if unknown.contains(&k.as_str()) => {}
            None => unknown.push(k),
        }
    }
    if !unknown.is_empty() {
        let names: Vec<String> = unknown.iter().map(|k| shorten(k)).collect();
        notices.push(Notice::new(
            names.join(", "),
            "unknown_keys",
            vec![("keys", Arg::text(names.join(", ")))],
        ));
    }

    // Shape and preset first: they decide the defaults of everything else.
    let shape = match values.get("shape") {
        Some(v) => match Shape::from_id(v) {
            Some(s) => Some(s),
            None => {
                notices.push(choice_notice("shape", v, "sphere"));
                None
            }
        },
        None => None,
    };
    let custom = values.get("preset") == Some(&CUSTOM);
    let chosen_preset = match values.get("preset") {
        Some(&CUSTOM) | None => None,
        Some(v) => match preset(v) {
            Some(p) => Some(p),
            None => {
                let fallback = default_preset_for(shape);
                notices.push(choice_notice("preset", v, fallback.id));
                Some(fallback)
            }
        },
    };
    if let (Some(s), Some(p)) = (shape, chosen_preset) {
        // The explicit shape wins; the preset's material still fills in what is not given.
        if !p.shape.shares_material_with(s) && values.contains_key("preset") {
            notices.push(Notice::new(
                "preset",
                "preset_shape",
                vec![
                    ("preset", Arg::text(p.id)),
                    ("preset_shape", Arg::text(p.shape.id())),
                    ("shape", Arg::text(s.id())),
                ],
            ));
        }
    }
    let base = chosen_preset.unwrap_or_else(|| default_preset_for(shape));
    let mut params = Params::from_preset(base);
    if let Some(s) = shape {
        params.shape = s;
    }

    // The rest in table order; the forces last, since their limit depends on all the others.
    let later = |s: &&Spec| s.key != "shape" && s.key != "preset";
    for s in PARAMS.iter().filter(later).filter(|s| !s.force) {
        if let Some(text) = values.get(s.key) {
            parse_value(s, text, None, &mut params, &mut notices);
        }
    }
    keep_band_inside(&mut params, &mut notices);
    keep_tablet_in_batch(&mut params, &mut notices);
    let limit = force_limit_n(&params);
    params.force_n = default_force_n(&params);
    for s in PARAMS.iter().filter(later).filter(|s| s.force) {
        if let Some(text) = values.get(s.key) {
            parse_value(s, text, Some(limit), &mut params, &mut notices);
        }
    }

    let chosen_preset = chosen_preset.filter(|p| params.matches_preset(p));
    // An explicit "custom" stays custom, even when the values are those of a preset.
    params.preset = match (chosen_preset, custom) {
        (Some(p), _) => Some(p.id),
        (None, true) => None,
        (None, false) => PRESETS
            .iter()
            .find(|p| params.matches_preset(p))
            .map(|p| p.id),
    };
    (params, notices)
}

/// A biconvex tablet's band must be thinner than the tablet, and in the diametral test thick
/// enough for Pitt's fit to give a stress. Each rule moves only the key that breaks it, with a
/// notice: the band, or the height where no band thinner than the tablet would do.
fn keep_band_inside(params: &mut Params, notices: &mut Vec<Notice>) {
    if params.shape != Shape::Biconvex {
        return;
    }
    let mm = |number: f64| Arg::Quantity { number, unit: "mm" };
    // A band too thick is set to 2/3 of h (domes of h/6).
    const BAND_FRACTION: f64 = 2.0 / 3.0;
    let diameter_mm = 2.0 * params.radius_mm;
    // Pitt's bracket (2.84 t/D − 0.126 t/W + 3.15 W/D + 0.01) needs W above its root W₀(D, t).
    // Where even W = 0.9 h is not enough, the tablet is too thin for the fit whatever its band:
    // h rises to where W = 2/3 h is enough, with 5 % to spare (3 digits round by ≤ 0.5 %).
    if params.is_diametral() && params.height_mm <= Tablet::pitt_min_thickness_mm(diameter_mm, 0.9)
    {
        let target = Tablet::pitt_min_thickness_mm(diameter_mm, BAND_FRACTION) * 1.05;
        let used = round_sig(target, 3);
        notices.push(Notice::new(
            "h",
            "height_too_thin",
            vec![
                (
                    "given",
                    Arg::Typed {
                        typed: params.height_mm,
                        unit: "mm",
                    },
                ),
                ("diameter", mm(diameter_mm)),
                ("used", mm(used)),
            ],
        ));
        params.height_mm = used;
    }
    let (given, h) = (params.band_mm, params.height_mm);
    let mut code = None;
    if params.band_mm >= h {
        params.band_mm = round_sig(h * BAND_FRACTION, 3);
        code = Some("band_too_thick");
    }
    // A band too thin for the fit goes to the thin edge of the fitted range (W/D = 0.06), or past
    // the bracket's root, below 2/3 h; or, where the root is above 2/3 h, halfway from it to h.
    let geometry = params.tablet_geometry();
    if params.is_diametral() && geometry.pitt_bracket().is_some_and(|k| k <= 0.0) {
        let root = geometry.pitt_band_root_mm();
        let cap = if root < 0.95 * BAND_FRACTION * h {
            BAND_FRACTION * h
        } else {
            0.5 * (root + h)
        };
        let wanted = round_sig((0.06 * diameter_mm).max(1.5 * root), 3);
        let rounded_cap = round_sig(cap, 3);
        params.band_mm = if wanted < cap {
            wanted
        } else if rounded_cap > root && rounded_cap < h {
            rounded_cap
        } else {
            cap
        };
        code = code.or(Some("band_too_thin"));
    }
    let used = params.band_mm;
    match code {
        Some("band_too_thick") => notices.push(Notice::new(
            "band",
            "band_too_thick",
            vec![
                (
                    "given",
                    Arg::Typed {
                        typed: given,
                        unit: "mm",
                    },
                ),
                ("height", mm(h)),
                ("used", mm(used)),
            ],
        )),
        Some(code) => notices.push(Notice::new(
            "band",
            code,
            vec![
                (
                    "given",
                    Arg::Typed {
                        typed: given,
                        unit: "mm",
                    },
                ),
                ("used", mm(used)),
            ],
        )),
        None => {}
    }
}

/// The tablet under the platens is the nominal one (0) or one of the batch: `tablet ≤ batch`,
/// else it is set to the batch's last, with a notice (the batch's range, not the row's).
fn keep_tablet_in_batch(params: &mut Params, notices: &mut Vec<Notice>) {
    if params.tablet <= params.batch {
        return;
    }
    let number = |v: usize| Arg::Quantity {
        number: v as f64,
        unit: "",
    };
    notices.push(Notice::new(
        "tablet",
        "out_of_range",
        vec![
            ("key", Arg::text("tablet")),
            (
                "given",
                Arg::Typed {
                    typed: params.tablet as f64,
                    unit: "",
                },
            ),
            ("min", number(0)),
            ("max", number(params.batch)),
            ("used", number(params.batch)),
        ],
    ));
    params.tablet = params.batch;
}

/// Parses one row's text into `params`, or keeps its value with a notice. `max`: the upper
/// limit of a force row, in place of the row's own.
fn parse_value(
    s: &Spec,
    text: &str,
    max: Option<f64>,
    params: &mut Params,
    notices: &mut Vec<Notice>,
) {
    match s.kind {
        Kind::Number {
            min,
            max: row_max,
            integer,
            ..
        } => {
            let current = match s.get(params) {
                Value::Number(v) => v,
                _ => return,
            };
            let mut v = parse_number_in(s, text, current, min, max.unwrap_or(row_max), notices);
            if integer && v.fract() != 0.0 {
                let r = v.round();
                notices.push(Notice::new(
                    s.key,
                    "whole_number",
                    vec![
                        ("key", Arg::text(s.key)),
                        ("given", Arg::Typed { typed: v, unit: "" }),
                        ("used", Arg::Number(r)),
                    ],
                ));
                v = r;
            }
            s.set(params, Value::Number(v));
        }
        Kind::Choice(choices) => match choices.iter().find(|(id, _)| *id == text) {
            Some((id, _)) => s.set(params, Value::Choice(id)),
            None => notices.push(choice_notice(s.key, text, &s.text(params))),
        },
        Kind::Toggle => match parse_toggle(text) {
            Some(b) => s.set(params, Value::Toggle(b)),
            None => notices.push(Notice::new(
                s.key,
                "not_toggle",
                vec![
                    ("key", Arg::text(s.key)),
                    ("given", Arg::text(shorten(text))),
                    ("used", Arg::text(s.text(params))),
                ],
            )),
        },
    }
}

fn parse_toggle(text: &str) -> Option<bool> {
    match text {
        "1" | "true" | "on" | "yes" => Some(true),
        "0" | "false" | "off" | "no" => Some(false),
        _ => None,
    }
}

/// The default preset, or for another shape the first preset of that shape.
fn default_preset_for(shape: Option<Shape>) -> &'static Preset {
    let default = preset(DEFAULT_PRESET).unwrap_or(&PRESETS[0]);
    match shape {
        Some(s) if !default.shape.shares_material_with(s) => PRESETS
            .iter()
            .find(|p| p.shape.shares_material_with(s))
            .unwrap_or(default),
        _ => default,
    }
}

/// Whether `text` is a value of the right kind for `spec` (in range or not).
fn well_formed(spec: &Spec, text: &str) -> bool {
    match spec.kind {
        Kind::Number { .. } => text.parse::<f64>().is_ok_and(f64::is_finite),
        Kind::Choice(choices) => choices.iter().any(|(id, _)| *id == text),
        Kind::Toggle => parse_toggle(text).is_some(),
    }
}

fn choice_notice(key: &str, given: &str, used: &str) -> Notice {
    let allowed: Vec<&str> = match spec(key).map(|s| s.kind) {
        Some(Kind::Choice(c)) => c.iter().map(|(id, _)| *id).collect(),
        _ => Vec::new(),
    };
    Notice::new(
        key,
        "not_choice",
        vec![
            ("key", Arg::text(key)),
            ("given", Arg::text(shorten(given))),
            ("allowed", Arg::text(allowed.join(", "))),
            ("used", Arg::text(used)),
        ],
    )
}

/// Parses one number and clamps it to [min, max]; a malformed value gives `fallback`.
fn parse_number_in(
    s: &Spec,
    text: &str,
    fallback: f64,
    min: f64,
    max: f64,
    notices: &mut Vec<Notice>,
) -> f64 {
    let key = s.key;
    let with_unit = |number: f64| Arg::Quantity {
        number,
        unit: s.unit,
    };
    match text.parse::<f64>() {
        Ok(v) if v.is_finite() => {
            if v < min || v > max {
                let c = v.clamp(min, max);
                notices.push(Notice::new(
                    key,
                    "out_of_range",
                    vec![
                        ("key", Arg::text(key)),
                        (
                            "given",
                            Arg::Typed {
                                typed: v,
                                unit: s.unit,
                            },
                        ),
                        ("min", with_unit(min)),
                        ("max", with_unit(max)),
                        ("used", with_unit(c)),
                    ],
                ));
                c
            } else {
                v
            }
        }
        _ => {
            notices.push(Notice::new(
                key,
                "not_number",
                vec![
                    ("key", Arg::text(key)),
                    ("given", Arg::text(shorten(text))),
                    ("used", with_unit(fallback)),
                ],
            ));
            fallback
        }
    }
}

/// Keeps echoed input short in messages (it is shown as text, never as HTML).
fn shorten(s: &str) -> String {
    let mut out = String::new();
    for (i, c) in s.chars().enumerate() {
        if i == 40 {
            let _ = write!(out, "…");
            break;
        }
        out.push(c);
    }
    out
}

/// Applies a partial update (from a control or the scripting API) over the current state, through
/// the same [`parse`] as a URL. Choosing a preset or another shape loads that material and resets
/// the force to its default for it; changing one material value keeps the rest.
pub fn update(current: &Params, partial: &[(String, String)]) -> (Params, Vec<Notice>) {
    let given = |k: &str| partial.iter().any(|(key, _)| key == k);
    let material_given = PARAMS.iter().any(|s| s.is_material() && given(s.key));
    let new_preset = partial
        .iter()
        .rev()
        .find(|(k, _)| k == "preset")
        .map(|(_, v)| v.as_str())
        .filter(|v| preset(v).is_some() && Some(*v) != current.preset);
    let new_shape = partial
        .iter()
        .rev()
        .find(|(k, _)| k == "shape")
        .and_then(|(_, v)| Shape::from_id(v))
        .filter(|s| *s != current.shape);
    let reload_material = new_preset.is_some() || new_shape.is_some();

    let mut pairs: Vec<(String, String)> = PARAMS
        .iter()
        .filter(|s| {
            // A new material replaces the old one, its forces and its preset.
            if reload_material && (s.is_material() || s.force || s.key == "preset") {
                return false;
            }
            // A force set on its own (slider, chart, API) is a force on the loading curve.
            if s.key == "unload" && given("F") && !given("unload") {
                return false;
            }
            // A material value given alone turns the preset into a custom material.
            !(s.key == "preset" && material_given)
        })
        .map(|s| (s.key.to_string(), s.text(current)))
        .collect();
    if let (Some(s), None) = (new_shape, new_preset) {
        if !given("preset") {
            // A cylinder's preset stays for the biconvex tablet (and back): same material.
            let kept = current
                .preset
                .and_then(preset)
                .filter(|p| p.shape.shares_material_with(s));
            let p = kept.unwrap_or_else(|| default_preset_for(Some(s)));
            pairs.push(("preset".into(), p.id.into()));
        }
    }
    pairs.extend(partial.iter().cloned());
    let (mut params, notices) = parse(&pairs);
    if !given("F") && !reload_material {
        // Keep the force, inside the new material's limit (the limit itself moved).
        params.force_n = current.force_n.clamp(0.0, force_limit_n(&params));
    }
    (params, notices)
}
