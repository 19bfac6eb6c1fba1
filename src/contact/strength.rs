//! A batch of tablets whose strengths scatter (issue 14 §3): Weibull strengths from a seeded
//! generator, their breaking forces, and the pharmacopoeia summary (Ph. Eur. 2.9.8: 10 tablets
//! in the same orientation, mean, minimum and maximum of the breaking force; the tensile strength
//! mean ± SD, after USP <1217>).
//!
//! - σ_i = σ_0 · (−ln U_i)^(1/m): Weibull with scale σ_0 = `ts` (the characteristic strength) and
//!   modulus m; its mean is σ_0 Γ(1 + 1/m) (0.951 σ_0 at m = 10).
//! - U_i ∈ (0, 1]: the i-th draw (i = 1, 2, …) of ChaCha8 seeded by `seed` (rand_chacha, whose
//!   output is fixed by its algorithm on every platform), through rand_distr's `OpenClosed01`
//!   (integer arithmetic). The inverse CDF is written here with the `libm` crate's ln and pow
//!   rather than rand_distr's `Weibull`, whose `f64::ln`/`powf` are the platform's: glibc natively
//!   and a different libm in wasm, which differed in the last bit for 5 of 50 draws (found by
//!   tests/web.rs against tests/data/batch-seed1.txt). With libm both give the same bits.
//!   Tablet i is always the i-th draw, so a batch of 10 is the first 10 tablets of a batch of 50.
//! - F_i = σ_i / (σ_t per newton) (the same formula as the nominal tablet, [`super::Tablet`]).

use rand_chacha::rand_core::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, OpenClosed01};

use super::diametral::Tablet;

/// The largest batch the page tests.
pub const MAX_BATCH: usize = 50;
/// The tablets of a batch the page tests when none is set: Ph. Eur. 2.9.8's 10 (USP <1217> asks
/// at least 6).
pub const PHARMACOPOEIA_BATCH: usize = 10;

/// Strength of tablet `i` (1-based; 0 = the nominal tablet, σ_0 itself), in MPa. `None` when the
/// Weibull parameters are not positive and finite.
pub fn tablet_strength_mpa(scale_mpa: f64, modulus: f64, seed: u64, i: usize) -> Option<f64> {
    if i == 0 {
        return Some(scale_mpa);
    }
    strengths_mpa(scale_mpa, modulus, seed, i).and_then(|s| s.last().copied())
}

// libm's pure-Rust ln and pow natively (the platform's own differ in the last bit); in wasm, std's
// are compiler-builtins' copies of the same libm code, so the page need not ship a second copy.
#[cfg(not(target_arch = "wasm32"))]
use libm::{log as ln, pow};
#[cfg(target_arch = "wasm32")]
fn ln(x: f64) -> f64 {
    x.ln()
}
#[cfg(target_arch = "wasm32")]
fn pow(x: f64, y: f64) -> f64 {
    x.powf(y)
}

/// The first `n` strengths of the seeded batch (MPa).
pub fn strengths_mpa(scale_mpa: f64, modulus: f64, seed: u64, n: usize) -> Option<Vec<f64>> {
    if !(scale_mpa > 0.0 && scale_mpa.is_finite() && modulus > 0.0 && modulus.is_finite()) {
        return None;
    }
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let inverse_modulus = 1.0 / modulus;
    Some(
        (0..n)
            .map(|_| {
                let u: f64 = OpenClosed01.sample(&mut rng);
                // Weibull inverse CDF, σ = σ_0 (−ln U)^{1/m} (the form rand_distr's Weibull uses).
                scale_mpa * pow(-ln(u), inverse_modulus)
            })
            .collect(),
    )
}

/// A tested batch: per tablet its breaking force and tensile strength, and the summary.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct Batch {
    pub forces_n: Vec<f64>,
    pub tensile_mpa: Vec<f64>,
    pub mean_n: f64,
    pub min_n: f64,
    pub max_n: f64,
    pub tensile_mean_mpa: f64,
    /// Sample standard deviation (n − 1), 0 for one tablet.
    pub tensile_sd_mpa: f64,
}

impl Batch {
    /// `n` tablets of `tablet`'s geometry with Weibull(σ_0, m) strengths from `seed`; `None` for
    /// n = 0 or parameters the formulas refuse.
    pub fn test(
        tablet: &Tablet,
        scale_mpa: f64,
        modulus: f64,
        seed: u64,
        n: usize,
    ) -> Option<Self> {
        if n == 0 {
            return None;
        }
        let tensile_mpa = strengths_mpa(scale_mpa, modulus, seed, n)?;
        let forces_n: Vec<f64> = tensile_mpa
            .iter()
            .map(|&s| tablet.breaking_force_n(s))
            .collect::<Option<_>>()?;
        let mean = |v: &[f64]| v.iter().sum::<f64>() / v.len() as f64;
        let tensile_mean_mpa = mean(&tensile_mpa);
        let tensile_sd_mpa = if n > 1 {
            let ss: f64 = tensile_mpa
                .iter()
                .map(|s| (s - tensile_mean_mpa).powi(2))
                .sum();
            (ss / (n - 1) as f64).sqrt()
        } else {
            0.0
        };
        Some(Batch {
            mean_n: mean(&forces_n),
            min_n: forces_n.iter().copied().fold(f64::INFINITY, f64::min),
            max_n: forces_n.iter().copied().fold(f64::NEG_INFINITY, f64::max),
            tensile_mean_mpa,
            tensile_sd_mpa,
            forces_n,
            tensile_mpa,
        })
    }
}
