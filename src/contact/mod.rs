//! Contact laws: how far a tablet compresses under a platen force, and where each number comes
//! from. Pure Rust (std only), no web dependency.
//!
//! Laws (each file opens with its equations, symbols, units, validity and references):
//!
//! - `hertz` (crate-private helpers): Hertz, Eq. (2) of Ahmat et al. (≈2011), a sphere
//!   between two rigid platens below yield.
//! - `antonyuk`: the elastic–plastic law of Antonyuk et al. (2010), Eqs. (3)–(4), evaluated in the
//!   stable form of reference/science.md §3.6, its explicit inverse (§3.2), and the two
//!   conventions of Eq. (5), [`YieldConvention`].
//! - `sphere`: [`SphereLaw`], the two joined at yield, with the contact radii of Eq. (6) and
//!   science.md §3.4.
//! - `unloading`: [`SphereUnloading`], elastic recovery and the hysteresis loop (science.md §3.7).
//! - `ahmat`: [`CylinderLaw`], Eq. (1) of Ahmat et al. (2010) at the top rim of a flat-faced
//!   cylinder.
//! - `thornton_ning`: [`SphereModel`], the law past yield, and Thornton–Ning (1998).
//! - `diametral`: [`LoadTest`] and [`Tablet`], the breaking-force test (line contact, approach,
//!   Fell–Newton and Pitt tensile stress, breaking force).
//! - `strength`: [`Batch`], Weibull-scattered strengths of a seeded batch.
//! - `materials`: Table 1 as [`PRESETS`], and "typical" excipient tablets.
//! - `validity`: [`Regime`] and [`ValidityWarning`].
//!
//! Units: mm, N, MPa = N/mm², N·mm ([`crate::units`]). Displacements are totals between the two
//! platens; positive = compression.

mod ahmat;
mod antonyuk;
mod diametral;
mod error;
mod hertz;
mod materials;
mod series;
mod sphere;
mod strength;
pub mod stress;
mod thornton_ning;
mod unloading;
mod validity;

pub use ahmat::{CylinderLaw, CylinderMaterial, CylinderState, AHMAT_FIT_FACTOR};
pub use antonyuk::YieldConvention;
pub use diametral::{
    LoadTest, Orientation, Tablet, ELONGATED_MIN_ASPECT, ELONGATED_STRESS_FACTOR, PITT_BAND_RANGE,
    PITT_THICKNESS_RANGE, WIDE_CONTACT_LIMIT,
};
pub use error::ContactError;
pub use hertz::effective_modulus_mpa;
pub use materials::{
    preset, Preset, Shape, DEFAULT_CYLINDER_HEIGHT_MM, PRESETS, TABLE1_TENSILE_STRENGTH_MPA,
    TYPICAL_TABLET_HEIGHT_MM,
};
pub use series::Series;
pub use sphere::{SphereLaw, SphereMaterial, SphereState};
pub use strength::{
    strengths_mpa, tablet_strength_mpa, Batch, Specification, Standing, Verdict, WeibullFit,
    MAX_BATCH, PHARMACOPOEIA_BATCH,
};
pub use thornton_ning::SphereModel;
pub use unloading::SphereUnloading;
pub use validity::{Regime, ValidityWarning, CYLINDER_STROKE_LIMIT, SPHERE_STRAIN_LIMIT};
