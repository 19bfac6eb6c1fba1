//! Tablet Crushing Lab: a virtual tablet crushed between two platens.
//!
//! Module map (data flows one way: input → params → model → mesh and series → views):
//!
//! - [`units`]: the unit system (mm, N, MPa = N/mm², N·mm) in one place.
//! - [`contact`]: the contact laws (Hertz, Antonyuk elastic–plastic, Ahmat cylinder), Table 1
//!   presets, validity warnings and sampled force–displacement series.
//! - [`pde`]: the Bloor–Wilson biharmonic solver (Eqs. 7–15), boundary curves, OBJ polylines, the solid.
//! - [`shape`]: contact state → boundary curves → PDE solution (sphere, cylinder; science.md §6).
//! - [`mesh`]: a render-agnostic triangle mesh of the solid, with closedness and volume checks.
//! - [`params`]: the one parameter table, validation with notices, and the URL query codec.
//! - [`model`]: `compute(&Params) -> Output`, the one pure function the page calls.
//! - [`i18n`]: the English catalogue of the tables' strings by id; notice templates and arguments.
//! - [`outputs`]: the one output table (labels, units, formats, places) and the chart table.
//! - [`session`]: the page's state machine (current params, caches, notices), natively tested.
//! - `web` (wasm32 only): the wasm handle and the three-d renderer; the only module that names
//!   web crates.

pub mod contact;
pub mod export;
pub mod i18n;
pub mod mesh;
pub mod model;
pub mod params;
pub mod pde;
pub mod report;
pub mod session;
pub mod shape;
pub mod text;
pub mod units;
pub mod views;

#[cfg(target_arch = "wasm32")]
pub mod web;
