//! Tablet Crushing Lab: a virtual tablet crushed between two platens.
//!
//! Module map (data flows one way: input → params → model → mesh and series → views):
//!
//! - [`units`]: the unit system (mm, N, MPa = N/mm², N·mm) in one place.
//! - [`contact`]: the contact laws (Hertz, Antonyuk elastic–plastic, Ahmat cylinder), Table 1
//!   presets, validity warnings and sampled force–displacement series.
//! - [`params`]: the one parameter table, validation with notices, and the URL query codec.

pub mod contact;
pub mod params;
pub mod units;
