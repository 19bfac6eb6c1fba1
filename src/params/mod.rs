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
//!
//! The folder, bottom up: `table.rs` (the rows and their types), `presets.rs` (Table 1's materials
//! and the defaults), `limits.rs` (the force-range policy), `constraints.rs` (cross-field rules),
//! `parse.rs` (text → values with notices), `update.rs` (a partial change merged over the current
//! state) and `query.rs` (the URL codec and the shell's own link keys).

mod constraints;
mod keep;
pub mod key;
mod limits;
mod parse;
mod presets;
mod query;
mod row;
mod shell_keys;
mod table;
mod update;

pub use crate::text::notice_number;
pub use keep::{kept_query, no_batch_notice, parse_keep};
pub use limits::{force_limit_n, force_max_n, force_range_n};
pub use parse::parse;
pub use presets::DEFAULT_PRESET;
pub use query::parse_query;
pub use row::{Access, Effect, Group, Kind, Spec, Value};
pub use shell_keys::{ShellKey, KEEP_KEY, SHELL_KEYS};
pub use table::{
    spec, CUSTOM, DEFAULT_BAND_MM, DEFAULT_LENGTH_MM, DEFAULT_SEED, DEFAULT_WEIBULL_MODULUS,
    PARAMS, SPEC_MAX_N,
};
pub use update::update;

use crate::contact::{
    tablet_strength_mpa, CylinderMaterial, LoadTest, Shape, Specification, SphereLaw,
    SphereMaterial, SphereModel, Tablet, YieldConvention,
};
use crate::shape::cup_radius_mm;
use crate::text::{render, Arg, Args, NoticeCode};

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
    /// Band (land) thickness W of a biconvex tablet (mm), W < h; of a capsule or oval, W ≤ h.
    pub band_mm: f64,
    /// Overall length L of a capsule or oval tablet (mm), L ≥ 1.7 · 2r.
    pub length_mm: f64,
    /// Tablets in the batch (0 = no batch).
    pub batch: usize,
    /// Weibull modulus m of the strengths.
    pub weibull_modulus: f64,
    /// Seed of the batch's generator.
    pub seed: u64,
    /// Which tablet is loaded: 0 = the nominal one (strength σ_0), i ≥ 1 = tablet i of the
    /// seeded batch (its Weibull strength), so the page crushes the batch in turn.
    pub tablet: usize,
    /// The batch's specification (issue 33), breaking forces in N, 0 where the author sets
    /// none: the nominal value and the lower and upper limits.
    pub spec_nominal_n: f64,
    pub spec_lower_n: f64,
    pub spec_upper_n: f64,
}

/// A value from the input that was not used as given.
#[derive(Clone, Debug, PartialEq)]
pub struct Notice {
    /// The query key, as the user wrote it.
    pub key: String,
    /// The sentence in English (the scripting API's), from the template of `code`.
    pub message: String,
    /// Its template ([`NoticeCode::template`]): the page says it in its own language.
    pub code: NoticeCode,
    pub args: Args,
}

impl Notice {
    /// The notice of template `code` with `args`, its English sentence rendered.
    pub fn new(key: impl Into<String>, code: NoticeCode, args: Vec<(&'static str, Arg)>) -> Notice {
        let args = Args(args);
        Notice {
            key: key.into(),
            message: render(code.template(), &args),
            code,
            args,
        }
    }
}

impl Params {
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

    /// The test that applies: spheres are always loaded axially, elongated tablets always
    /// across their short axis (no axial law for them, [`Shape::has_axial_law`]).
    pub fn effective_test(&self) -> LoadTest {
        if !self.shape.stands_on_edge() {
            LoadTest::Axial
        } else if !self.shape.has_axial_law() {
            LoadTest::Diametral
        } else {
            self.test
        }
    }

    /// True for a round tablet in the diametral test.
    pub fn is_diametral(&self) -> bool {
        self.effective_test() == LoadTest::Diametral
    }

    /// The tablet's geometry for the diametral formulas (biconvex: with its band; capsule and
    /// oval: with their length, and their band when domed, W < h).
    pub fn tablet_geometry(&self) -> Tablet {
        let domed = match self.shape {
            Shape::Biconvex => true,
            Shape::Capsule | Shape::Oval => self.band_mm < self.height_mm,
            _ => false,
        };
        Tablet {
            diameter_mm: 2.0 * self.radius_mm,
            thickness_mm: self.height_mm,
            band_mm: domed.then_some(self.band_mm),
            length_mm: self.shape.is_elongated().then_some(self.length_mm),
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

    /// The batch's specification: the link's nominal value and limits, 0 for none.
    pub fn specification(&self) -> Specification {
        Specification::from_values(self.spec_nominal_n, self.spec_lower_n, self.spec_upper_n)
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
}
