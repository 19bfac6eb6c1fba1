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
//! - `materials`: Table 1 as [`PRESETS`].
//! - `validity`: [`Regime`] and [`ValidityWarning`].
//!
//! Units: mm, N, MPa = N/mm², N·mm ([`crate::units`]). Displacements are totals between the two
//! platens; positive = compression.

mod ahmat;
mod antonyuk;
mod error;
mod hertz;
mod materials;
mod series;
mod sphere;
mod unloading;
mod validity;

pub use ahmat::{CylinderLaw, CylinderMaterial, CylinderState, AHMAT_FIT_FACTOR};
pub use antonyuk::YieldConvention;
pub use error::ContactError;
pub use materials::{preset, Preset, Shape, DEFAULT_CYLINDER_HEIGHT_MM, PRESETS};
pub use series::Series;
pub use sphere::{SphereLaw, SphereMaterial, SphereState};
pub use unloading::SphereUnloading;
pub use validity::{Regime, ValidityWarning, CYLINDER_STROKE_LIMIT, SPHERE_STRAIN_LIMIT};
