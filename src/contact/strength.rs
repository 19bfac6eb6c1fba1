//! A batch of tablets whose strengths scatter (issue 14 §3): Weibull strengths from a seeded
//! generator, their breaking forces, and the pharmacopoeia summary (Ph. Eur. 2.9.8: 10 tablets
//! in the same orientation, mean, minimum and maximum of the breaking force; the tensile strength
//! mean ± SD, after USP <1217>), with the force's SD and RSD, a verdict against a product's
//! specification and the Weibull plot's fit of the strengths (issue 33).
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
#[derive(Clone, Debug, PartialEq)]
pub struct Batch {
    pub forces_n: Vec<f64>,
    pub tensile_mpa: Vec<f64>,
    pub mean_n: f64,
    pub min_n: f64,
    pub max_n: f64,
    /// Sample standard deviation of the breaking forces (n − 1), 0 for one tablet.
    pub sd_n: f64,
    /// Relative standard deviation of the breaking forces, 100 · SD / mean (%).
    pub rsd_pct: f64,
    pub tensile_mean_mpa: f64,
    /// Sample standard deviation (n − 1), 0 for one tablet.
    pub tensile_sd_mpa: f64,
    /// The Weibull scale σ_0 and modulus m the strengths were drawn from, which the plot's fit
    /// estimates ([`WeibullFit`]).
    pub scale_mpa: f64,
    pub modulus: f64,
}

/// Mean and sample standard deviation (n − 1; 0 for one value) of `v`, not empty.
fn mean_sd(v: &[f64]) -> (f64, f64) {
    let n = v.len() as f64;
    let mean = v.iter().sum::<f64>() / n;
    let sd = if v.len() > 1 {
        (v.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1.0)).sqrt()
    } else {
        0.0
    };
    (mean, sd)
}

/// Where a breaking force lies against a [`Specification`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Standing {
    Below,
    Within,
    Above,
}

impl Standing {
    pub fn id(self) -> &'static str {
        match self {
            Standing::Below => "below",
            Standing::Within => "within",
            Standing::Above => "above",
        }
    }
}

/// A breaking-force specification, as its author writes one for a product: a nominal value and
/// lower and upper limits (N), each optional. Neither Ph. Eur. 2.9.8 nor USP <1217> sets
/// limits (they say how to test and report); the limits are the product's, and the rule here is
/// the one testers print limits for (Schleuniger, Copley): every tablet within them.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Specification {
    pub nominal_n: Option<f64>,
    pub lower_n: Option<f64>,
    pub upper_n: Option<f64>,
}

impl Specification {
    /// From the link's values, where 0 (or anything not positive and finite) is "none".
    pub fn from_values(nominal_n: f64, lower_n: f64, upper_n: f64) -> Self {
        let set = |v: f64| (v > 0.0 && v.is_finite()).then_some(v);
        Specification {
            nominal_n: set(nominal_n),
            lower_n: set(lower_n),
            upper_n: set(upper_n),
        }
    }

    /// Whether there is a limit to judge by (a nominal value alone is no limit).
    pub fn has_limits(&self) -> bool {
        self.lower_n.is_some() || self.upper_n.is_some()
    }

    /// Where `force_n` lies; a limit itself is within.
    pub fn standing(&self, force_n: f64) -> Standing {
        if self.lower_n.is_some_and(|lo| force_n < lo) {
            Standing::Below
        } else if self.upper_n.is_some_and(|hi| force_n > hi) {
            Standing::Above
        } else {
            Standing::Within
        }
    }
}

/// A batch judged against a specification with limits.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Verdict {
    pub within: usize,
    pub below: usize,
    pub above: usize,
}

impl Verdict {
    /// The batch meets the specification: every tablet within its limits.
    pub fn meets(&self) -> bool {
        self.below == 0 && self.above == 0
    }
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
        let (tensile_mean_mpa, tensile_sd_mpa) = mean_sd(&tensile_mpa);
        let (mean_n, sd_n) = mean_sd(&forces_n);
        Some(Batch {
            mean_n,
            min_n: forces_n.iter().copied().fold(f64::INFINITY, f64::min),
            max_n: forces_n.iter().copied().fold(f64::NEG_INFINITY, f64::max),
            sd_n,
            rsd_pct: 100.0 * sd_n / mean_n,
            tensile_mean_mpa,
            tensile_sd_mpa,
            forces_n,
            tensile_mpa,
            scale_mpa,
            modulus,
        })
    }

    /// Each tablet's standing against `spec`, in tablet order.
    pub fn standings(&self, spec: &Specification) -> Vec<Standing> {
        self.forces_n.iter().map(|&f| spec.standing(f)).collect()
    }

    /// The batch against `spec`: `None` where it sets no limit.
    pub fn verdict(&self, spec: &Specification) -> Option<Verdict> {
        if !spec.has_limits() {
            return None;
        }
        let mut v = Verdict {
            within: 0,
            below: 0,
            above: 0,
        };
        for s in self.standings(spec) {
            *match s {
                Standing::Below => &mut v.below,
                Standing::Within => &mut v.within,
                Standing::Above => &mut v.above,
            } += 1;
        }
        Some(v)
    }
}

/// A Weibull plot of a batch's strengths (issue 33 §7): each tablet at x = ln σ_(i) and
/// y = ln ln(1/(1 − P_i)), the strengths in rising order and P_i = (i − 0.3)/(n + 0.4) the median
/// rank in Benard's approximation (Benard & Bos-Levenbach 1953), and the least-squares line
/// y = m x − m ln σ_0 through them: its slope the fitted modulus, its crossing of y = 0 the fitted
/// scale.
#[derive(Clone, Debug, PartialEq)]
pub struct WeibullFit {
    pub ln_strength: Vec<f64>,
    pub ln_ln: Vec<f64>,
    pub modulus: f64,
    pub scale_mpa: f64,
}

/// Fewer tablets than this give no fit: two points always lie on a line.
pub const WEIBULL_MIN_TABLETS: usize = 3;

impl WeibullFit {
    /// The plot of `strengths_mpa` (any order, each positive); `None` for fewer than
    /// [`WEIBULL_MIN_TABLETS`] or strengths all equal.
    pub fn of(strengths_mpa: &[f64]) -> Option<WeibullFit> {
        let n = strengths_mpa.len();
        if n < WEIBULL_MIN_TABLETS || strengths_mpa.iter().any(|s| !(*s > 0.0 && s.is_finite())) {
            return None;
        }
        // In rising order by counting, for n ≤ MAX_BATCH: a sort would be 7 KB more wasm. Equal
        // strengths take their tablets' order.
        let mut x = vec![0.0; n];
        for (i, &s) in strengths_mpa.iter().enumerate() {
            let rank = strengths_mpa
                .iter()
                .enumerate()
                .filter(|&(j, &t)| t < s || (t == s && j < i))
                .count();
            x[rank] = ln(s);
        }
        let y: Vec<f64> = (1..=n)
            .map(|i| {
                let p = (i as f64 - 0.3) / (n as f64 + 0.4);
                ln(-ln(1.0 - p))
            })
            .collect();
        let (x_mean, y_mean) = (mean_sd(&x).0, mean_sd(&y).0);
        let sxx: f64 = x.iter().map(|xi| (xi - x_mean).powi(2)).sum();
        let sxy: f64 = x
            .iter()
            .zip(&y)
            .map(|(xi, yi)| (xi - x_mean) * (yi - y_mean))
            .sum();
        // Strengths all equal: no slope (sxx is a sum of squares, never negative).
        if sxx == 0.0 {
            return None;
        }
        let modulus = sxy / sxx;
        // y = m (x − ln σ_0): at y = 0, x = ln σ_0 = x̄ − ȳ/m.
        let scale_mpa = (x_mean - y_mean / modulus).exp();
        Some(WeibullFit {
            ln_strength: x,
            ln_ln: y,
            modulus,
            scale_mpa,
        })
    }
}
