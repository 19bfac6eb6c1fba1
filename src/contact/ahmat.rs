//! Ahmat et al. (2010) law for an axially compressed flat-faced cylindrical tablet (Eq. 1).
//!
//! Equation (plain text), Eq. (1) of the paper:
//!
//!   ω_z(z, r) = ω_z0 + k F z² (1+γ)/(A h E) · [γ z²/r² − (1−γ)/2 + γ²/(γ−1) (1 − c²/r²)],  r > 0
//!
//! evaluated at the top rim z = h, r = c, where the c²/r² term vanishes, with ω_z0 = 0 (bottom face
//! fixed), as recommended in reference/science.md §4:
//!
//!   ω(h, c) = k F h (1+γ)/(A E) · [γ h²/c² − (1−γ)/2],   A = π c²,   k = 100
//!   stroke Δ = −ω(h, c)  (positive = shortening),   deformed height H = h − Δ
//!
//! The bracket changes sign at h/c = √((1−γ)/(2γ)) (1.915 for γ = 0.12, 1.371 for γ = 0.21):
//! taller tablets get a negative stroke, i.e. the law predicts lengthening (flagged).
//!
//! Symbols and units: F axial force (N); c tablet radius (mm); h initial height (mm); A face area
//! (mm²); E Young's modulus (MPa); γ Poisson ratio (–); ω, Δ displacements (mm); k fit factor (–).
//!
//! Validity: an empirical fit, not an exact elasticity solution (science.md §4): linear and
//! reversible in F (no yield, no hysteresis, unloading retraces loading); small strain,
//! |Δ|/h ≲ 0.2 (flagged); only meaningful for h/c below the sign-change ratio.
//!
//! References: Ahmat, Ugail, González Castro (2010); Ahmat et al. (≈2011) Eq. (1);
//! reference/science.md §4.

use std::f64::consts::PI;

use super::error::{self, finite_or, ContactError};
use super::series::Series;
use super::validity::{Regime, ValidityWarning, CYLINDER_STROKE_LIMIT};

/// The factor 100 printed in Eq. (1). It is not derivable from elasticity: without it the rim
/// displacement is about −0.39 times the Hooke value F h/(A E), with it about 39–42 times, which
/// mimics a soft powder compact (science.md §4). Kept as a named fit constant.
pub const AHMAT_FIT_FACTOR: f64 = 100.0;

/// A flat-faced cylindrical tablet (one row of Table 1 plus a height).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CylinderMaterial {
    /// Tablet radius c (mm), > 0.
    pub radius_mm: f64,
    /// Initial height h (mm), > 0; Table 1 gives none (see `DEFAULT_CYLINDER_HEIGHT_MM`).
    pub height_mm: f64,
    /// Young's modulus E (MPa), > 0.
    pub youngs_modulus_mpa: f64,
    /// Poisson ratio γ (–), in [0, 0.5).
    pub poisson_ratio: f64,
}

/// The validated cylinder law, Eq. (1) at z = h, r = c, with its compliance cached.
#[derive(Clone, Debug, PartialEq)]
pub struct CylinderLaw {
    material: CylinderMaterial,
    /// Δ/F = k h (1+γ)/(A E) · [(1−γ)/2 − γ h²/c²] (mm/N); may be ≤ 0 for tall tablets.
    compliance_mm_per_n: f64,
}

/// The state of the cylinder at one force.
#[derive(Clone, Debug, PartialEq)]
pub struct CylinderState {
    /// Axial force F (N).
    pub force_n: f64,
    /// Platen stroke Δ = −ω(h, c) (mm), positive = shortening.
    pub stroke_mm: f64,
    /// H = h − Δ (mm).
    pub deformed_height_mm: f64,
    /// Always [`Regime::Linear`].
    pub regime: Regime,
    /// Validity flags for this state.
    pub warnings: Vec<ValidityWarning>,
}

impl CylinderLaw {
    /// Validates the material and caches the compliance of Eq. (1) at z = h, r = c.
    ///
    /// Errors: non-finite values; radius ≤ 0; h ≤ 0; E ≤ 0; γ outside [0, 0.5); a combination so
    /// extreme that the compliance overflows.
    pub fn new(material: CylinderMaterial) -> Result<Self, ContactError> {
        let c = error::positive("radius_mm", material.radius_mm, "> 0 mm")?;
        let h = error::positive("height_mm", material.height_mm, "> 0 mm")?;
        let e = error::positive("youngs_modulus_mpa", material.youngs_modulus_mpa, "> 0 MPa")?;
        let nu = error::poisson(material.poisson_ratio)?;
        let area_mm2 = PI * c * c;
        let aspect = h / c;
        // Eq. (1), Ahmat et al., at z = h, r = c, ω_z0 = 0 (science.md §4), sign flipped to a
        // stroke: Δ/F = k h (1+γ)/(A E) · [(1−γ)/2 − γ h²/c²].
        let bracket = 0.5 * (1.0 - nu) - nu * aspect * aspect;
        let compliance = AHMAT_FIT_FACTOR * h * (1.0 + nu) / (area_mm2 * e) * bracket;
        if !compliance.is_finite() {
            return Err(error::err(
                "youngs_modulus_mpa",
                e,
                "> 0 MPa, with radius and height such that Eq. 1's compliance is finite",
            ));
        }
        Ok(Self {
            material,
            compliance_mm_per_n: compliance,
        })
    }

    /// The validated material.
    pub fn material(&self) -> CylinderMaterial {
        self.material
    }

    /// Δ/F (mm/N) of Eq. (1) at the rim: k h (1+γ)/(πc² E) · [(1−γ)/2 − γh²/c²]. Negative past
    /// the sign-change aspect ratio, zero at it.
    pub fn compliance_mm_per_n(&self) -> f64 {
        self.compliance_mm_per_n
    }

    /// Platen stroke Δ(F) = −ω(h, c) (mm), Eq. (1) at z = h, r = c, ω_z0 = 0; positive =
    /// shortening, negative for tablets taller than the sign-change ratio.
    ///
    /// Errors: F non-finite or < 0, or so large that Δ overflows.
    pub fn stroke_mm(&self, force_n: f64) -> Result<f64, ContactError> {
        let f = error::non_negative("force_n", force_n, ">= 0 N")?;
        // Eq. (1), Ahmat et al., at z = h, r = c (science.md §4).
        finite_or(
            "force_n",
            force_n,
            self.compliance_mm_per_n * f,
            ">= 0 N and small enough that the stroke is finite",
        )
    }

    /// Force for a given stroke (N), Eq. (1) inverted: F = Δ / (Δ/F).
    ///
    /// Errors: Δ non-finite; Δ of the wrong sign for this tablet (< 0 normally, > 0 for a tablet
    /// past the sign change); Δ ≠ 0 when the compliance is exactly zero; overflow.
    pub fn force_n(&self, stroke_mm: f64) -> Result<f64, ContactError> {
        let c = self.compliance_mm_per_n;
        let d = if c > 0.0 {
            error::non_negative("stroke_mm", stroke_mm, ">= 0 mm")?
        } else if c < 0.0 {
            let d = error::non_negative(
                "stroke_mm",
                -stroke_mm,
                "<= 0 mm (this tablet is past Eq. 1's sign change, so the law only lengthens it)",
            )
            .map_err(|e| ContactError {
                value: stroke_mm,
                ..e
            })?;
            -d
        } else {
            error::non_negative(
                "stroke_mm",
                stroke_mm,
                "= 0 mm (Eq. 1's compliance is zero here)",
            )?;
            if stroke_mm != 0.0 {
                return Err(error::err(
                    "stroke_mm",
                    stroke_mm,
                    "= 0 mm (Eq. 1's compliance is zero at this aspect ratio)",
                ));
            }
            return Ok(0.0);
        };
        // Eq. (1) inverted; linear in F.
        finite_or(
            "stroke_mm",
            stroke_mm,
            d / c,
            "small enough that the force is finite",
        )
    }

    /// The state at force F: stroke (Eq. 1), deformed height h − Δ, regime Linear, warnings
    /// (|Δ|/h > 0.2; h/c at or above the sign-change ratio).
    pub fn state(&self, force_n: f64) -> Result<CylinderState, ContactError> {
        let stroke = self.stroke_mm(force_n)?;
        let h = self.material.height_mm;
        let mut warnings = Vec::new();
        let ratio = stroke.abs() / h;
        if ratio > CYLINDER_STROKE_LIMIT {
            warnings.push(ValidityWarning::CylinderLargeStroke { ratio });
        }
        let aspect_ratio = h / self.material.radius_mm;
        let limit = self.sign_change_aspect_ratio();
        if aspect_ratio >= limit {
            warnings.push(ValidityWarning::CylinderSignChange {
                aspect_ratio,
                limit,
            });
        }
        Ok(CylinderState {
            force_n,
            stroke_mm: stroke,
            deformed_height_mm: h - stroke,
            regime: Regime::Linear,
            warnings,
        })
    }

    /// Eq. (1) sampled uniformly in F from 0 to `max_force_n`, `samples` points (at least 2);
    /// displacement column = stroke Δ, contact radius = c. Unloading retraces it (Eq. 1 is
    /// reversible). Invalid `max_force_n` gives an empty series.
    pub fn loading_curve(&self, max_force_n: f64, samples: usize) -> Series {
        if self.stroke_mm(max_force_n).is_err() {
            return Series::default();
        }
        let n = samples.max(2);
        let mut s = Series::default();
        for i in 0..n {
            let f = if i + 1 == n {
                max_force_n
            } else {
                max_force_n * i as f64 / (n - 1) as f64
            };
            // Cannot fail: 0 ≤ f ≤ max_force_n, which passed.
            let stroke = self.compliance_mm_per_n * f;
            s.push(f, stroke, self.material.radius_mm);
        }
        s
    }

    /// h/c = √((1−γ)/(2γ)) at which the bracket of Eq. (1) at the rim changes sign
    /// (science.md §4); +∞ for γ = 0 (no sign change).
    pub fn sign_change_aspect_ratio(&self) -> f64 {
        let nu = self.material.poisson_ratio;
        if nu > 0.0 {
            ((1.0 - nu) / (2.0 * nu)).sqrt()
        } else {
            f64::INFINITY
        }
    }
}
