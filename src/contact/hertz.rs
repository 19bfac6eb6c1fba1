//! Hertz law for an elastic sphere between two rigid flat platens (Eq. 2 of the paper).
//!
//! Equations (plain text):
//!
//! - E* = E / (1 − γ²)                                   effective modulus against a rigid flat
//! - F_e(ω) = (E*/3) · √(2 r_s ω³)                       Eq. (2)
//! - ω_e(F) = [3F / (E* √(2 r_s))]^(2/3)                 inverse of Eq. (2)
//! - W_e(ω) = ∫₀^ω F_e dω = (2/5) · F_e(ω) · ω           work of Eq. (2)
//!
//! Symbols and units: r_s sphere radius (mm); E Young's modulus (MPa = N/mm²); γ Poisson ratio (–);
//! ω total displacement between the platens, the sum of both contacts, δ = ω/2 each (mm);
//! F axial force (N); W work (N·mm).
//!
//! Written per contact this is the textbook F = (4/3) E* √R δ^(3/2) with R = r_s, δ = ω/2.
//!
//! Validity: linear elastic, frictionless, small strain (ω/d ≲ 0.1, d = 2 r_s), below yield.
//!
//! References: Hertz (1882); Johnson, *Contact Mechanics*, CUP 1985, ch. 4; Ahmat et al. (≈2011)
//! Eq. (2); reference/science.md §3.1.
//!
//! `effective_modulus_mpa` is public (the diametral test's line contact needs E* too); the other
//! helpers are crate-private and unvalidated: [`crate::contact::SphereLaw`] validates its
//! inputs and calls them only with finite, non-negative arguments.

/// E* = E/(1−γ²), science.md §1 (rigid platen): the one home of E*, for the sphere laws and
/// the diametral test's line contact alike.
pub fn effective_modulus_mpa(youngs_modulus_mpa: f64, poisson_ratio: f64) -> f64 {
    youngs_modulus_mpa / (1.0 - poisson_ratio * poisson_ratio)
}

/// Hertz force at total displacement ω.
pub(crate) fn force_n(effective_modulus_mpa: f64, radius_mm: f64, displacement_mm: f64) -> f64 {
    // Eq. (2), Ahmat et al.: F_e = (E*/3)·√(2 r_s ω³); ω^{3/2} avoids forming ω³ (underflow).
    effective_modulus_mpa / 3.0 * (2.0 * radius_mm).sqrt() * displacement_mm.powf(1.5)
}

/// Hertz work ∫₀^ω F_e dω for the force F_e reached at ω.
pub(crate) fn work_nmm(force_n: f64, displacement_mm: f64) -> f64 {
    // Integral of Eq. (2): ∫ c ω^{3/2} dω = (2/5) c ω^{5/2} = (2/5) F ω.
    0.4 * force_n * displacement_mm
}
