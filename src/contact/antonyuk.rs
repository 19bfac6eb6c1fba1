//! Antonyuk et al. (2010) elastic–plastic law for a sphere between two platens (Eqs. 3–5).
//!
//! Equations (plain text):
//!
//! - Eq. (3)–(4), as printed, give ω(F_ep) through a Cardano root with the auxiliary J. They are
//!   the exact inverse of the explicit law (science.md §3.2, verified symbolically there):
//!
//!   F_ep(ω) = (π/2) · s_y · r_s · [ω − (1/3) · ω'^(1/3) · ω^(2/3)],   ω ≥ ω'
//!
//! - In normalised form, x = (ω/ω')^(1/3) and φ = 2F / (π s_y r_s ω'), the law is
//!   x³ − x²/3 = φ, with φ = 2/3 at the onset ω = ω' (science.md §3.5).
//! - Stable root (science.md §3.6; algebraically identical to Eq. 3, every term positive):
//!   s = √(φ(φ + 4/729)),  u = ∛(((φ + 2/729) + s)/2),  x = 1/9 + u + 1/(81u),  ω = ω' x³,
//!   followed by one Newton step on x³ − x²/3 − φ.
//! - Onset force F_ep(ω') = (π/3) s_y r_s ω' (science.md §3.3).
//! - Work W_ep(ω) = ∫_{ω'}^{ω} F_ep dω = (π/2) s_y r_s ω'² [(t² − 1)/2 − (t^(5/3) − 1)/5], t = ω/ω'.
//! - Eq. (5), yield displacement from the micro-yield strength, in two conventions
//!   (see [`YieldConvention`]):
//!   - paper (as printed): s_y = 2E*/π · √(ω'/r_s)      ⇒ ω' = r_s (π s_y / (2E*))²
//!   - continuous (corrected, option C1 of science.md §3.3): s_y = 2E*/π · √(ω'/(2 r_s))
//!     ⇒ ω' = 2 r_s (π s_y / (2E*))²; s_y is then the Hertz peak pressure at yield.
//!
//! Symbols and units: r_s sphere radius (mm); E* = E/(1−γ²) (MPa); s_y micro-yield strength, a
//! contact pressure (MPa = N/mm²); ω total displacement between platens (mm); ω' its value at
//! yield (mm); F force (N); W work (N·mm).
//!
//! Validity: ω ≥ ω' only (below yield Eq. 3 returns a meaningless extrapolation, root ω'/27 at
//! F = 0); small strain ω/d ≲ 0.1; perfectly plastic micro-contact, no adhesion.
//!
//! References: Antonyuk, Heinrich, Tomas, Deen, van Buijtenen, Kuipers, "Energy absorption
//! during compression and impact of dry elastic-plastic spherical granules", Granular Matter 12
//! (2010) 15–47, doi:10.1007/s10035-009-0161-3 (issue 34: not Powder Technology);
//! Tomas (2001); Ahmat et al. (≈2011) Eqs. (3)–(5); reference/science.md §§3.2–3.6.

use std::f64::consts::PI;

/// Which form of Eq. (5) turns the micro-yield strength s_y into the yield displacement ω'.
///
/// - `Paper`: Eq. (5) as printed, ω' = r_s (π s_y/(2E*))². Reproduces Table 1 (the Kostrolith
///   s_y = 71.007 MPa gives ω' = 0.011 mm) and the published curves, but the elastic–plastic force
///   at yield is √2 times the Hertz force there (science.md §3.3).
/// - `Continuous` (default): corrected Eq. (5), ω' = 2 r_s (π s_y/(2E*))², option C1 of
///   science.md §3.3 (keep s_y, derive ω'). Hertz (Eq. 2) and Eq. (3) meet at yield.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum YieldConvention {
    /// Eq. (5) as printed in the paper.
    Paper,
    /// Eq. (5) corrected for continuity (science.md §3.3, option C1).
    #[default]
    Continuous,
}

impl YieldConvention {
    /// Both conventions, paper first.
    pub const ALL: [YieldConvention; 2] = [YieldConvention::Paper, YieldConvention::Continuous];

    /// Stable id for URLs and the UI: `"paper"` or `"continuous"`.
    pub fn id(self) -> &'static str {
        match self {
            YieldConvention::Paper => "paper",
            YieldConvention::Continuous => "continuous",
        }
    }

    /// Inverse of [`YieldConvention::id`].
    pub fn from_id(s: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|c| c.id() == s)
    }

    /// One sentence for the UI saying which form of Eq. (5) is in use.
    pub fn description(self) -> &'static str {
        match self {
            YieldConvention::Paper => {
                "Paper: Eq. 5 as printed, ω' = r_s(π s_y/2E*)², which reproduces Table 1 and the \
                 published curves but makes the force jump by √2 at the yield point."
            }
            YieldConvention::Continuous => {
                "Continuous: Eq. 5 corrected to ω' = 2 r_s(π s_y/2E*)², so that s_y is the Hertz \
                 peak pressure at yield and the force–displacement curve has no jump."
            }
        }
    }

    /// ω' from Eq. (5) in this convention.
    pub(crate) fn yield_displacement_mm(
        self,
        radius_mm: f64,
        effective_modulus_mpa: f64,
        micro_yield_strength_mpa: f64,
    ) -> f64 {
        let q = PI * micro_yield_strength_mpa / (2.0 * effective_modulus_mpa);
        match self {
            // Eq. (5) as printed, solved for ω'.
            YieldConvention::Paper => radius_mm * q * q,
            // Eq. (5) corrected, science.md §3.3: √(ω'/r_s) → √(ω'/(2 r_s)).
            YieldConvention::Continuous => 2.0 * radius_mm * q * q,
        }
    }
}

/// Onset force of the elastic–plastic branch, F_ep(ω') = (π/3) s_y r_s ω' (science.md §3.3).
pub(crate) fn onset_force_n(
    radius_mm: f64,
    micro_yield_strength_mpa: f64,
    yield_displacement_mm: f64,
) -> f64 {
    PI / 3.0 * micro_yield_strength_mpa * radius_mm * yield_displacement_mm
}

/// F_ep(ω) for ω ≥ ω', written relative to the onset point (ω', F_ep(ω')) so that the branch
/// starts exactly at the cached onset force.
pub(crate) fn force_n(yield_displacement_mm: f64, onset_force_n: f64, displacement_mm: f64) -> f64 {
    let t = displacement_mm / yield_displacement_mm;
    // Explicit law inverted by Eq. (3), Antonyuk et al. 2010 (science.md §3.2):
    // F = (π/2)s_y r_s ω (1 − (1/3)(ω'/ω)^{1/3}) = (3/2) F_ep(ω') t (1 − t^{-1/3}/3).
    let f = 1.5 * onset_force_n * t * (1.0 - 1.0 / (3.0 * t.cbrt()));
    // The branch is increasing from its onset; rounding must not dip below it.
    f.max(onset_force_n)
}

/// ω_ep(F) for F ≥ F_ep(ω'): Eq. (3) in the stable form of science.md §3.6.
pub(crate) fn displacement_mm(yield_displacement_mm: f64, onset_force_n: f64, force_n: f64) -> f64 {
    // φ = 2F/(π s_y r_s ω') = (2/3) F/F_ep(ω'), science.md §3.5.
    let phi = 2.0 / 3.0 * (force_n / onset_force_n);
    // Eq. (3), Antonyuk et al. 2010; stable form, reference/science.md §3.6. √φ·√(φ+4/729)
    // instead of √(φ(φ+4/729)) so that huge φ does not overflow.
    let s = phi.sqrt() * (phi + 4.0 / 729.0).sqrt();
    let u = (0.5 * ((phi + 2.0 / 729.0) + s)).cbrt();
    let mut x = 1.0 / 9.0 + u + 1.0 / (81.0 * u);
    // One Newton polish on g(x) = x³ − x²/3 − φ; g' > 0 for x ≥ 1 (science.md §3.6).
    x -= (x * x * x - x * x / 3.0 - phi) / (3.0 * x * x - 2.0 * x / 3.0);
    // The branch starts at ω'; rounding must not move it backwards.
    (yield_displacement_mm * (x * x * x)).max(yield_displacement_mm)
}

/// W_ep(ω) = ∫_{ω'}^{ω} F_ep dω (closed form, module doc), for ω ≥ ω'.
pub(crate) fn work_nmm(
    yield_displacement_mm: f64,
    onset_force_n: f64,
    displacement_mm: f64,
) -> f64 {
    let t = displacement_mm / yield_displacement_mm;
    // ∫ (π/2)s_y r_s [w − (1/3)ω'^{1/3}w^{2/3}] dw, with (π/2)s_y r_s ω'² = (3/2)F_ep(ω')ω'.
    let bracket = 0.5 * (t * t - 1.0) - 0.2 * (t.powf(5.0 / 3.0) - 1.0);
    1.5 * onset_force_n * yield_displacement_mm * bracket.max(0.0)
}
