//! Elastic unloading (and reloading) of a sphere from a point on its loading curve.
//!
//! The paper covers neither; this is the Thornton–Ning-style proposal of reference/science.md §3.7,
//! consistent with the contact area of Eq. (3).
//!
//! Equations (plain text), from the maximum state (ω_max, F_max) on the loading curve:
//!
//! - a_p = √(r_s ω_max / 2)                         plastic contact radius per contact
//! - R_p = 4 E* a_p³ / (3 F_max)                    radius of curvature of the flattened cap
//! - ω_p = ω_max − 2 a_p² / R_p = ω_max − 3F_max/(2E* a_p)   residual displacement
//! - F_unl(ω) = (E*/3) √(2 R_p) (ω − ω_p)^(3/2),  ω_p ≤ ω ≤ ω_max   (Eq. 2 with r_s → R_p,
//!   ω → ω − ω_p); reloading retraces F_unl up to F_max, then continues on the loading law.
//! - energy absorbed (loop area) = ∫₀^{ω_max} F_load dω − ∫_{ω_p}^{ω_max} F_unl dω
//!   = W_load(ω_max) − (2/5) F_unl(ω_max) (ω_max − ω_p); W_load in closed form
//!   ([`crate::contact::SphereLaw::loading_work_nmm`]).
//!
//! Special cases (decisions documented here, not in science.md):
//!
//! - F_max ≤ F_y: elastic; unloading retraces Hertz, ω_p = 0, R_p = r_s, a_p = 0 (no plastic
//!   flat), energy 0.
//! - ω_p from the formula is ≥ 0 exactly when F_max ≤ F_e(ω_max), i.e. the loading curve lies on
//!   or below the Hertz curve. The continuous convention always satisfies this. In the paper
//!   convention the loading curve lies *above* Hertz just past yield (it starts √2 higher, and
//!   crosses Hertz near ω ≈ 2.6 ω'), so the formula would give ω_p < 0 and R_p < r_s (a sphere
//!   taller, and a cap sharper, than before loading) and a negative loop area. There we clamp
//!   R_p = r_s, ω_p = 0: the unloading first drops vertically at ω_max from F_max to F_e(ω_max)
//!   (the mirror image of the paper's jump) and then retraces Hertz. This is continuous with the
//!   formula where F_max = F_e(ω_max), keeps the unloading curve on or below the loading curve and
//!   the loop area ≥ 0; on the paper plateau it retraces loading exactly (energy 0).
//!
//! Symbols and units: r_s radius (mm), E* effective modulus (MPa), ω displacement (mm), F force (N),
//! energy (N·mm).
//!
//! Validity: as for the loading laws (small strain), plus the Thornton–Ning assumption that
//! unloading is Hertzian on the flattened cap. References: Thornton & Ning, Powder Technol. 99
//! (1998) 154–162; reference/science.md §3.7.

use super::error::{self, finite_or, ContactError};
use super::hertz;
use super::sphere::SphereLaw;

/// Unloading branch from (ω_max, F_max), science.md §3.7 (equations in the module doc).
///
/// The `force_n`/`displacement_mm` methods are total: inputs are clamped to the branch
/// [ω_p, ω_max] × [0, F_max] (NaN maps to the unloaded end), so they never return NaN. Past
/// ω_max reloading continues on the loading law: use [`SphereLaw`] there.
#[derive(Clone, Debug, PartialEq)]
pub struct SphereUnloading {
    /// F_max (N), where unloading starts.
    pub max_force_n: f64,
    /// ω_max = ω(F_max) on the loading curve (mm).
    pub max_displacement_mm: f64,
    /// ω_p, the displacement left at zero force (mm).
    pub residual_displacement_mm: f64,
    /// R_p = 4E* a_p³/(3F_max), the curvature radius of the unloading cap (mm); r_s if elastic.
    pub unloading_curvature_radius_mm: f64,
    /// a_p = √(r_s ω_max/2), plastic contact radius (mm); 0 for an elastic F_max ≤ F_y.
    pub plastic_contact_radius_mm: f64,
    /// Loop area ∫₀^{ω_max} F_load dω − ∫_{ω_p}^{ω_max} F_unl dω (N·mm), ≥ 0.
    pub energy_absorbed_nmm: f64,
    /// F_unl(ω_max) (N): equals F_max except in the paper-convention clamp, where the branch
    /// drops vertically from F_max to this value first.
    branch_top_force_n: f64,
}

// The unloading branch is built from the sphere law, one way: this module imports the law,
// the law does not import it (the method below is the law's, defined where it is built).
impl SphereLaw {
    /// Unloading from F_max on the loading curve (science.md §3.7, Thornton–Ning style); see
    /// [`SphereUnloading`] for the equations and the paper-convention clamp.
    ///
    /// Errors: F_max non-finite or < 0 (reported as `max_force_n`), or so large that ω or the
    /// work overflows.
    pub fn unloading_from(&self, max_force_n: f64) -> Result<SphereUnloading, ContactError> {
        let f_max = error::non_negative("max_force_n", max_force_n, ">= 0 N")?;
        let w_max = self.displacement_mm(f_max).map_err(|e| ContactError {
            parameter: "max_force_n",
            ..e
        })?;
        build(self, f_max, w_max)
    }
}

fn build(law: &SphereLaw, f_max: f64, w_max: f64) -> Result<SphereUnloading, ContactError> {
    let r = law.material().radius_mm;
    let e_star = law.effective_modulus_mpa();
    let (w_p, r_p, a_p, f_top) = if law.is_elastic_at(f_max) {
        // Elastic: Hertz is reversible.
        (0.0, r, 0.0, f_max)
    } else {
        // science.md §3.7: a_p = √(r_s ω_max/2).
        let a_p = (0.5 * r * w_max).sqrt();
        // ω_p = ω_max − 2a_p²/R_p with R_p = 4E*a_p³/(3F_max), i.e. ω_max − 3F_max/(2E*a_p).
        let w_p = w_max - 1.5 * f_max / (e_star * a_p);
        if w_p > 0.0 {
            let r_p = 4.0 * e_star * a_p.powi(3) / (3.0 * f_max);
            (w_p, r_p, a_p, f_max)
        } else {
            // Paper-convention clamp (module doc): R_p = r_s, ω_p = 0, drop to F_e(ω_max).
            (0.0, r, a_p, hertz::force_n(e_star, r, w_max).min(f_max))
        }
    };
    let energy = if f_max <= law.yield_force_n() {
        0.0
    } else {
        let w_load = law.loading_work_nmm(w_max).map_err(|e| ContactError {
            parameter: "max_force_n",
            value: f_max,
            ..e
        })?;
        // ∫_{ω_p}^{ω_max} F_unl dω = (2/5) F_unl(ω_max)(ω_max − ω_p), Eq. (2) integrated.
        let w_unl = hertz::work_nmm(f_top, w_max - w_p);
        (w_load - w_unl).max(0.0)
    };
    let energy = finite_or(
        "max_force_n",
        f_max,
        energy,
        ">= 0 N and small enough that the work is finite",
    )?;
    Ok(SphereUnloading {
        max_force_n: f_max,
        max_displacement_mm: w_max,
        residual_displacement_mm: w_p,
        unloading_curvature_radius_mm: r_p,
        plastic_contact_radius_mm: a_p,
        energy_absorbed_nmm: energy,
        branch_top_force_n: f_top,
    })
}

impl SphereUnloading {
    /// F_unl(ω) = (E*/3)√(2R_p)(ω − ω_p)^(3/2) (N), science.md §3.7, written relative to the top
    /// of the branch so that F_unl(ω_max) is exact. Clamped to [ω_p, ω_max]; at ω_max returns
    /// F_max.
    pub fn force_n(&self, displacement_mm: f64) -> f64 {
        let span = self.max_displacement_mm - self.residual_displacement_mm;
        if displacement_mm >= self.max_displacement_mm {
            return self.max_force_n;
        }
        // NaN compares false, so it lands at the unloaded end.
        let above_residual = displacement_mm > self.residual_displacement_mm;
        if !above_residual || span <= 0.0 {
            return 0.0;
        }
        let t = (displacement_mm - self.residual_displacement_mm) / span;
        // Eq. (2) with r_s → R_p, ω → ω − ω_p (science.md §3.7).
        self.branch_top_force_n * t.powf(1.5)
    }

    /// Inverse of [`SphereUnloading::force_n`] (mm): ω_p + (ω_max − ω_p)(F/F_unl(ω_max))^(2/3).
    /// Clamped to [0, F_max]; forces on the clamp's vertical drop give ω_max.
    pub fn displacement_mm(&self, force_n: f64) -> f64 {
        let span = self.max_displacement_mm - self.residual_displacement_mm;
        // NaN compares false, so it lands at the unloaded end.
        let loaded = force_n > 0.0;
        if !loaded || self.branch_top_force_n <= 0.0 {
            return self.residual_displacement_mm;
        }
        if force_n >= self.branch_top_force_n {
            return self.max_displacement_mm;
        }
        // Eq. (2) inverted on the unloading cap (science.md §3.7).
        self.residual_displacement_mm + span * (force_n / self.branch_top_force_n).powf(2.0 / 3.0)
    }

    /// Force where the unloading branch leaves ω_max (N): F_max, or F_e(ω_max) in the
    /// paper-convention clamp (module doc).
    pub fn branch_top_force_n(&self) -> f64 {
        self.branch_top_force_n
    }
}
