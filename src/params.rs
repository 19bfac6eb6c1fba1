//! The parameter table, presets, validation and the URL query codec.
//!
//! One table ([`PARAMS`]) holds key, label, unit, range, step and help of every parameter. The page
//! builds its controls from it and the URL codec its keys, so nothing is restated in JS.
//!
//! Every input path (URL query, slider, typed field, scripting API) ends in [`parse`]: untrusted
//! text is parsed once into a typed [`Params`]; a value that is malformed or out of range is
//! replaced (clamped, or the default) and reported as a [`Notice`] the page shows. Nothing here
//! fails: the worst input yields the default state and a list of notices.

use std::collections::BTreeMap;
use std::fmt::Write as _;

use crate::contact::{
    preset, CylinderLaw, CylinderMaterial, Preset, Shape, SphereLaw, SphereMaterial,
    YieldConvention, DEFAULT_CYLINDER_HEIGHT_MM, PRESETS,
};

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
}

impl Group {
    pub fn id(self) -> &'static str {
        match self {
            Group::Material => "material",
            Group::Load => "load",
            Group::Model => "model",
            Group::View => "view",
            Group::Play => "play",
        }
    }
}

/// One row of the parameter table.
#[derive(Clone, Copy, Debug, PartialEq)]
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
}

const SHAPES: &[(&str, &str)] = &[("sphere", "Sphere"), ("cylinder", "Cylinder")];
const PRESET_CHOICES: &[(&str, &str)] = &[
    ("kostrolith-sphere", "Kostrolith sphere (r 0.7 mm)"),
    ("lactose-sphere", "Lactose sphere (r 0.1 mm)"),
    ("lactose-cylinder-4mm", "Lactose cylinder (c 4 mm)"),
    ("lactose-cylinder-5mm", "Lactose cylinder (c 5 mm)"),
    ("custom", "Custom material"),
];
const CONVENTIONS: &[(&str, &str)] = &[
    ("continuous", "Corrected Eq. 5 (continuous)"),
    ("paper", "Eq. 5 as printed (paper)"),
];

/// The parameter table. Force limits are per material (see [`force_max_n`]); the row's range is
/// the widest allowed.
pub const PARAMS: &[Spec] = &[
    Spec {
        key: "shape",
        label: "Shape",
        unit: "",
        kind: Kind::Choice(SHAPES),
        group: Group::Material,
        essential: true,
        help: "Spherical tablet (Hertz / Antonyuk law) or flat-faced cylinder (Ahmat law, Eq. 1)",
    },
    Spec {
        key: "preset",
        label: "Material",
        unit: "",
        kind: Kind::Choice(PRESET_CHOICES),
        group: Group::Material,
        essential: true,
        help: "A material of the paper's Table 1; explicit values below override it",
    },
    Spec {
        key: "E",
        label: "Young's modulus E",
        unit: "MPa",
        kind: Kind::Number {
            min: 1.0,
            max: 100_000.0,
            step: 1.0,
            log: true,
            integer: false,
        },
        group: Group::Material,
        essential: false,
        help: "Elastic modulus of the tablet material (N/mm²)",
    },
    Spec {
        key: "nu",
        label: "Poisson ratio γ",
        unit: "",
        kind: Kind::Number {
            min: 0.0,
            max: 0.49,
            step: 0.01,
            log: false,
            integer: false,
        },
        group: Group::Material,
        essential: false,
        help: "Lateral contraction ratio, 0 ≤ γ < 0.5",
    },
    Spec {
        key: "sy",
        label: "Micro-yield strength s_y",
        unit: "MPa",
        kind: Kind::Number {
            min: 0.1,
            max: 10_000.0,
            step: 0.001,
            log: true,
            integer: false,
        },
        group: Group::Material,
        essential: false,
        help: "Contact pressure at which plastic flow starts (spheres; unused by the cylinder law)",
    },
    Spec {
        key: "r",
        label: "Radius",
        unit: "mm",
        kind: Kind::Number {
            min: 0.01,
            max: 50.0,
            step: 0.001,
            log: true,
            integer: false,
        },
        group: Group::Material,
        essential: false,
        help: "Sphere radius r_s, or tablet radius c of a cylinder",
    },
    Spec {
        key: "h",
        label: "Height h (cylinder)",
        unit: "mm",
        kind: Kind::Number {
            min: 0.1,
            max: 50.0,
            step: 0.01,
            log: true,
            integer: false,
        },
        group: Group::Material,
        essential: false,
        help: "Initial height of the cylindrical tablet; Table 1 gives none, 3 mm is assumed",
    },
    Spec {
        key: "F",
        label: "Axial force F",
        unit: "N",
        kind: Kind::Number {
            min: 0.0,
            max: 1.0e6,
            step: 0.0,
            log: false,
            integer: false,
        },
        group: Group::Load,
        essential: true,
        help: "Force of the platens on the tablet",
    },
    Spec {
        key: "yield",
        label: "Yield point (Eq. 5)",
        unit: "",
        kind: Kind::Choice(CONVENTIONS),
        group: Group::Model,
        essential: true,
        help: "Eq. 5 as printed breaks continuity at yield by √2; the corrected form is continuous",
    },
    Spec {
        key: "modes",
        label: "Fourier modes N",
        unit: "",
        kind: Kind::Number {
            min: 1.0,
            max: 16.0,
            step: 1.0,
            log: false,
            integer: true,
        },
        group: Group::Model,
        essential: false,
        help: "Modes of the Bloor–Wilson series (Eq. 9); circles need only n = 1",
    },
    Spec {
        key: "res",
        label: "Mesh resolution",
        unit: "cells",
        kind: Kind::Number {
            min: 4.0,
            max: 64.0,
            step: 1.0,
            log: false,
            integer: true,
        },
        group: Group::Model,
        essential: false,
        help: "Divisions of u and w (v gets twice as many); 10 gives the paper's 2000 cells",
    },
    Spec {
        key: "fric",
        label: "Platen friction κ (cylinder)",
        unit: "",
        kind: Kind::Number {
            min: 0.0,
            max: 1.0,
            step: 0.01,
            log: false,
            integer: false,
        },
        group: Group::Model,
        essential: false,
        help: "0: frictionless platens, uniform radius (the paper); 1: ends held, barrelled",
    },
    Spec {
        key: "cut",
        label: "Cut-away (Fig. 5)",
        unit: "",
        kind: Kind::Toggle,
        group: Group::View,
        essential: true,
        help: "Show v ∈ [π/2, 2π] so the interior cells of the solid are visible",
    },
    Spec {
        key: "az",
        label: "View azimuth",
        unit: "°",
        kind: Kind::Number {
            min: -180.0,
            max: 180.0,
            step: 1.0,
            log: false,
            integer: false,
        },
        group: Group::View,
        essential: false,
        help: "Camera angle around the tablet's axis",
    },
    Spec {
        key: "el",
        label: "View elevation",
        unit: "°",
        kind: Kind::Number {
            min: -85.0,
            max: 85.0,
            step: 1.0,
            log: false,
            integer: false,
        },
        group: Group::View,
        essential: false,
        help: "Camera angle above the platen plane",
    },
    Spec {
        key: "zoom",
        label: "Zoom",
        unit: "×",
        kind: Kind::Number {
            min: 0.25,
            max: 8.0,
            step: 0.01,
            log: true,
            integer: false,
        },
        group: Group::View,
        essential: false,
        help: "Magnification of the 3D view",
    },
    Spec {
        key: "unload",
        label: "Unloading from F_max",
        unit: "N",
        kind: Kind::Number {
            min: 0.0,
            max: 1.0e6,
            step: 0.0,
            log: false,
            integer: false,
        },
        group: Group::Play,
        essential: false,
        help: "Largest force reached before unloading (0: loading); set by Play a crush",
    },
];

/// Looks up a row of [`PARAMS`].
pub fn spec(key: &str) -> Option<&'static Spec> {
    PARAMS.iter().find(|s| s.key == key)
}

/// A value from the input that was not used as given.
#[derive(Clone, Debug, PartialEq)]
pub struct Notice {
    /// The query key, as the user wrote it.
    pub key: String,
    pub message: String,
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
        params.force_n = default_force_n(&params, force_max_n(&params));
        params
    }
}

impl Params {
    /// The material of a Table 1 preset with the other settings at their defaults (force 0).
    pub fn from_preset(p: &'static Preset) -> Self {
        Params {
            shape: p.shape,
            preset: Some(p.id),
            youngs_modulus_mpa: p.youngs_modulus_mpa,
            poisson_ratio: p.poisson_ratio,
            micro_yield_strength_mpa: p.micro_yield_strength_mpa,
            radius_mm: p.radius_mm,
            height_mm: p.height_mm.unwrap_or(DEFAULT_CYLINDER_HEIGHT_MM),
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
        }
    }

    pub fn sphere_material(&self) -> SphereMaterial {
        SphereMaterial {
            radius_mm: self.radius_mm,
            youngs_modulus_mpa: self.youngs_modulus_mpa,
            poisson_ratio: self.poisson_ratio,
            micro_yield_strength_mpa: self.micro_yield_strength_mpa,
        }
    }

    pub fn cylinder_material(&self) -> CylinderMaterial {
        CylinderMaterial {
            radius_mm: self.radius_mm,
            height_mm: self.height_mm,
            youngs_modulus_mpa: self.youngs_modulus_mpa,
            poisson_ratio: self.poisson_ratio,
        }
    }

    /// The value of one key as the query encodes it. Numbers use Rust's shortest round-trip
    /// formatting, so decoding the query gives back exactly the same `f64`.
    pub fn value_text(&self, key: &str) -> Option<String> {
        let b = |v: bool| if v { "1" } else { "0" }.to_string();
        Some(match key {
            "shape" => self.shape.id().to_string(),
            "preset" => self.preset.unwrap_or("custom").to_string(),
            "E" => self.youngs_modulus_mpa.to_string(),
            "nu" => self.poisson_ratio.to_string(),
            "sy" => self.micro_yield_strength_mpa.to_string(),
            "r" => self.radius_mm.to_string(),
            "h" => self.height_mm.to_string(),
            "F" => self.force_n.to_string(),
            "yield" => self.yield_convention.id().to_string(),
            "modes" => self.modes.to_string(),
            "res" => self.resolution.to_string(),
            "fric" => self.friction.to_string(),
            "cut" => b(self.cutaway),
            "az" => self.view_azimuth_deg.to_string(),
            "el" => self.view_elevation_deg.to_string(),
            "zoom" => self.view_zoom.to_string(),
            "unload" => self.unload_from_n.to_string(),
            _ => return None,
        })
    }

    /// True when the state is on the sphere's unloading branch (science.md §3.7).
    pub fn is_unloading(&self) -> bool {
        self.shape == Shape::Sphere && self.unload_from_n > self.force_n
    }

    /// The canonical share-link query: every key of the table, in table order (`unload` only
    /// while it is set, so links on the loading curve stay as they were).
    pub fn to_query(&self) -> String {
        let mut out = form_urlencoded::Serializer::new(String::new());
        for s in PARAMS {
            if s.key == "unload" && self.unload_from_n == 0.0 {
                continue;
            }
            if let Some(v) = self.value_text(s.key) {
                out.append_pair(s.key, &v);
            }
        }
        out.finish()
    }

    /// The key/value pairs of the canonical state, for merging a partial update over it.
    pub fn to_pairs(&self) -> Vec<(String, String)> {
        PARAMS
            .iter()
            .filter_map(|s| self.value_text(s.key).map(|v| (s.key.to_string(), v)))
            .collect()
    }

    fn matches_preset(&self, p: &Preset) -> bool {
        self.shape == p.shape
            && self.youngs_modulus_mpa == p.youngs_modulus_mpa
            && self.poisson_ratio == p.poisson_ratio
            && self.micro_yield_strength_mpa == p.micro_yield_strength_mpa
            && self.radius_mm == p.radius_mm
            && self.height_mm == p.height_mm.unwrap_or(DEFAULT_CYLINDER_HEIGHT_MM)
    }
}

/// The largest force the controls offer for this material, in N.
///
/// Spheres: ten times the plastic-onset force (the range of the paper's Fig. 7), but never past the
/// force that flattens the sphere by its radius (ω = r_s), where the drawn shape stops being a
/// tablet. Cylinders: the force whose Eq. 1 stroke is a quarter of the height, past the law's
/// 0.2·h validity limit so the warning can be seen.
pub fn force_max_n(params: &Params) -> f64 {
    let fallback = 100.0;
    match params.shape {
        Shape::Sphere => match SphereLaw::new(params.sphere_material(), params.yield_convention) {
            Ok(law) => {
                let by_yield = 10.0 * law.plastic_onset_force_n();
                match law.force_n(params.radius_mm) {
                    // Rounded up for a readable slider, but never past ω = r_s.
                    Ok(by_geometry) => nice_ceiling(by_yield).min(by_geometry),
                    Err(_) => nice_ceiling(by_yield),
                }
            }
            Err(_) => fallback,
        },
        Shape::Cylinder => match CylinderLaw::new(params.cylinder_material()) {
            Ok(law) => match law.stroke_mm(1.0) {
                Ok(per_newton) if per_newton.abs() > 0.0 => {
                    nice_ceiling(0.25 * params.height_mm / per_newton.abs())
                }
                _ => fallback,
            },
            Err(_) => fallback,
        },
    }
}

/// The force a material opens with, within its range `max` (= [`force_max_n`]).
fn default_force_n(params: &Params, max: f64) -> f64 {
    let f = match params.shape {
        Shape::Sphere => SphereLaw::new(params.sphere_material(), params.yield_convention)
            .map(|law| DEFAULT_FORCE_FACTOR * law.plastic_onset_force_n())
            .unwrap_or(0.3 * max),
        Shape::Cylinder => 0.3 * max,
    };
    round_sig(f.min(max), 3)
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

/// Parses a URL query string (with or without the leading `?`).
pub fn parse_query(query: &str) -> (Params, Vec<Notice>) {
    let q = query.strip_prefix('?').unwrap_or(query);
    let pairs: Vec<(String, String)> = form_urlencoded::parse(q.as_bytes())
        .map(|(k, v)| (k.into_owned(), v.into_owned()))
        .collect();
    parse(&pairs)
}

/// Keys the page itself uses that are not simulation state.
const SHELL_KEYS: &[&str] = &["embed", "explain", "pin", "contrast"];

/// Parses key/value pairs into validated params. Later pairs win over earlier ones; a preset
/// supplies the material, explicit values override it; every value not used as given is noticed.
pub fn parse(pairs: &[(String, String)]) -> (Params, Vec<Notice>) {
    let mut notices = Vec::new();
    let mut values: BTreeMap<&str, &str> = BTreeMap::new();
    let mut unknown = Vec::new();
    for (k, v) in pairs {
        match spec(k) {
            Some(s) => {
                let v = v.trim();
                match values.get(s.key) {
                    // A malformed value falls back to the key's earlier one (in an update: the
                    // current state), so nothing already entered is lost.
                    Some(previous) if !well_formed(s, v) => notices.push(Notice {
                        key: s.key.into(),
                        message: format!(
                            "{} = \"{}\" is not a valid value; kept {previous}",
                            s.key,
                            shorten(v)
                        ),
                    }),
                    _ => {
                        values.insert(s.key, v);
                    }
                }
            }
            None if SHELL_KEYS.contains(&k.as_str()) => {}
            None => unknown.push(k.clone()),
        }
    }
    if !unknown.is_empty() {
        unknown.dedup();
        notices.push(Notice {
            key: unknown.join(", "),
            message: format!("ignored unknown parameter(s): {}", unknown.join(", ")),
        });
    }

    // Shape and preset first: they decide the defaults of everything else.
    let mut shape = match values.get("shape") {
        Some(v) => match Shape::from_id(v) {
            Some(s) => Some(s),
            None => {
                notices.push(choice_notice("shape", v, "sphere"));
                None
            }
        },
        None => None,
    };
    let mut chosen_preset = match values.get("preset") {
        Some(&"custom") => None,
        Some(v) => match preset(v) {
            Some(p) => Some(p),
            None => {
                let fallback = default_preset_for(shape);
                notices.push(choice_notice("preset", v, fallback.id));
                Some(fallback)
            }
        },
        None => None,
    };
    if let (Some(s), Some(p)) = (shape, chosen_preset) {
        if p.shape != s {
            // The explicit shape wins; the preset's material still fills in what is not given.
            if values.contains_key("preset") {
                notices.push(Notice {
                    key: "preset".into(),
                    message: format!(
                        "preset {} is a {}; shape={} was asked for, so its material is used for a {}",
                        p.id,
                        p.shape.id(),
                        s.id(),
                        s.id()
                    ),
                });
            }
        }
    }
    let base = chosen_preset.unwrap_or_else(|| default_preset_for(shape));
    let mut params = Params::from_preset(base);
    if let Some(s) = shape.take() {
        params.shape = s;
    }

    let number = |key: &'static str, current: f64, notices: &mut Vec<Notice>| -> f64 {
        match values.get(key) {
            Some(text) => parse_number(key, text, current, notices),
            None => current,
        }
    };
    params.youngs_modulus_mpa = number("E", params.youngs_modulus_mpa, &mut notices);
    params.poisson_ratio = number("nu", params.poisson_ratio, &mut notices);
    params.micro_yield_strength_mpa = number("sy", params.micro_yield_strength_mpa, &mut notices);
    params.radius_mm = number("r", params.radius_mm, &mut notices);
    params.height_mm = number("h", params.height_mm, &mut notices);
    params.friction = number("fric", params.friction, &mut notices);
    params.view_azimuth_deg = number("az", params.view_azimuth_deg, &mut notices);
    params.view_elevation_deg = number("el", params.view_elevation_deg, &mut notices);
    params.view_zoom = number("zoom", params.view_zoom, &mut notices);
    params.modes = number("modes", params.modes as f64, &mut notices) as usize;
    params.resolution = number("res", params.resolution as f64, &mut notices) as usize;
    if let Some(v) = values.get("yield") {
        match YieldConvention::from_id(v) {
            Some(c) => params.yield_convention = c,
            None => notices.push(choice_notice("yield", v, params.yield_convention.id())),
        }
    }
    if let Some(v) = values.get("cut") {
        match *v {
            "1" | "true" | "on" | "yes" => params.cutaway = true,
            "0" | "false" | "off" | "no" => params.cutaway = false,
            _ => notices.push(Notice {
                key: "cut".into(),
                message: format!(
                    "cut = \"{}\" is not 0 or 1; used {}",
                    shorten(v),
                    u8::from(params.cutaway)
                ),
            }),
        }
    }

    // The force range depends on the material, so the force is read last.
    let max = force_max_n(&params);
    let default_force = default_force_n(&params, max);
    params.force_n = match values.get("F") {
        Some(text) => parse_number_in("F", text, default_force, 0.0, max, &mut notices),
        None => default_force,
    };
    params.unload_from_n = match values.get("unload") {
        Some(text) => parse_number_in("unload", text, 0.0, 0.0, max.min(1.0e6), &mut notices),
        None => 0.0,
    };

    chosen_preset = chosen_preset.filter(|p| params.matches_preset(p));
    params.preset = chosen_preset.map(|p| p.id).or_else(|| {
        PRESETS
            .iter()
            .find(|p| params.matches_preset(p))
            .map(|p| p.id)
    });
    (params, notices)
}

/// The default preset, or for another shape the first preset of that shape.
fn default_preset_for(shape: Option<Shape>) -> &'static Preset {
    let default = preset(DEFAULT_PRESET).unwrap_or(&PRESETS[0]);
    match shape {
        Some(s) if s != default.shape => PRESETS.iter().find(|p| p.shape == s).unwrap_or(default),
        _ => default,
    }
}

/// Whether `text` is a value of the right kind for `spec` (in range or not).
fn well_formed(spec: &Spec, text: &str) -> bool {
    match spec.kind {
        Kind::Number { .. } => text.parse::<f64>().is_ok_and(f64::is_finite),
        Kind::Choice(choices) => choices.iter().any(|(id, _)| *id == text),
        Kind::Toggle => matches!(
            text,
            "1" | "0" | "true" | "false" | "on" | "off" | "yes" | "no"
        ),
    }
}

fn choice_notice(key: &str, given: &str, used: &str) -> Notice {
    let allowed: Vec<&str> = match spec(key).map(|s| s.kind) {
        Some(Kind::Choice(c)) => c.iter().map(|(id, _)| *id).collect(),
        _ => Vec::new(),
    };
    Notice {
        key: key.into(),
        message: format!(
            "{key} = \"{}\" is not one of {}; used {used}",
            shorten(given),
            allowed.join(", ")
        ),
    }
}

fn parse_number(key: &'static str, text: &str, current: f64, notices: &mut Vec<Notice>) -> f64 {
    let Some(Kind::Number {
        min, max, integer, ..
    }) = spec(key).map(|s| s.kind)
    else {
        return current;
    };
    let v = parse_number_in(key, text, current, min, max, notices);
    if integer && v.fract() != 0.0 {
        let r = v.round();
        notices.push(Notice {
            key: key.into(),
            message: format!("{key} = {v} must be a whole number; used {r}"),
        });
        r
    } else {
        v
    }
}

/// Parses one number and clamps it to [min, max]; a malformed value gives `fallback`.
fn parse_number_in(
    key: &str,
    text: &str,
    fallback: f64,
    min: f64,
    max: f64,
    notices: &mut Vec<Notice>,
) -> f64 {
    let unit = spec(key).map(|s| s.unit).unwrap_or("");
    let with_unit = |v: f64| {
        if unit.is_empty() {
            format!("{v}")
        } else {
            format!("{v} {unit}")
        }
    };
    match text.parse::<f64>() {
        Ok(v) if v.is_finite() => {
            if v < min || v > max {
                let c = v.clamp(min, max);
                notices.push(Notice {
                    key: key.into(),
                    message: format!(
                        "{key} = {} is outside {} … {}; used {}",
                        with_unit(v),
                        with_unit(min),
                        with_unit(max),
                        with_unit(c)
                    ),
                });
                c
            } else {
                v
            }
        }
        _ => {
            notices.push(Notice {
                key: key.into(),
                message: format!(
                    "{key} = \"{}\" is not a finite number; used {}",
                    shorten(text),
                    with_unit(fallback)
                ),
            });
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

/// Material keys: a new preset or shape replaces them unless the same update gives them.
const MATERIAL_KEYS: &[&str] = &["shape", "E", "nu", "sy", "r", "h"];

/// Applies a partial update (from a control or the scripting API) over the current state, through
/// the same [`parse`] as a URL. Choosing a preset or another shape loads that material and resets
/// the force to its default for it; changing one material value keeps the rest.
pub fn update(current: &Params, partial: &[(String, String)]) -> (Params, Vec<Notice>) {
    let given = |k: &str| partial.iter().any(|(key, _)| key == k);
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

    let mut pairs: Vec<(String, String)> = current
        .to_pairs()
        .into_iter()
        .filter(|(k, _)| {
            let k = k.as_str();
            if reload_material
                && (MATERIAL_KEYS.contains(&k) || k == "F" || k == "preset" || k == "unload")
            {
                return false;
            }
            // A force set on its own (slider, chart, API) is a force on the loading curve.
            if k == "unload" && given("F") && !given("unload") {
                return false;
            }
            // A material value given alone turns the preset into a custom material.
            !(k == "preset" && MATERIAL_KEYS.iter().any(|m| given(m)))
        })
        .collect();
    if let (Some(s), None) = (new_shape, new_preset) {
        if !given("preset") {
            pairs.push(("preset".into(), default_preset_for(Some(s)).id.into()));
        }
    }
    pairs.extend(partial.iter().cloned());
    let (mut params, notices) = parse(&pairs);
    if !given("F") && !reload_material {
        // Keep the force, inside the new material's range (the range itself moved).
        params.force_n = current.force_n.clamp(0.0, force_max_n(&params));
    }
    (params, notices)
}
