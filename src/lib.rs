//! Tablet Crushing Lab: a virtual tablet crushed between two platens.
//!
//! Module map (data flows one way: input → params → model → mesh and series → views):
//!
//! - [`units`]: the unit system (mm, N, MPa = N/mm², N·mm) in one place.
//! - [`pde`]: the Bloor–Wilson biharmonic solver (Eqs. 7–15), boundary curves, OBJ polylines, the solid.
//! - [`shape`]: contact state → boundary curves → PDE solution (sphere, cylinder, oval; science.md §6).
//! - [`mesh`]: a render-agnostic triangle mesh of the solid, with closedness and volume checks.

pub mod mesh;
pub mod pde;
pub mod shape;
pub mod units;
