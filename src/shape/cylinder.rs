//! The compressed cylinder: uniform (frictionless platens) or barrelled (friction).
//!
//! ```text
//! H = h − Δ                            Δ = stroke (positive = shortening)   science.md §6.2
//! u = 0 bottom (z = 0), u = 1 top (z = H); z_k = k·H/3; Eq. (25): a_01z = H
//! c' = c √(h/H)                        isochoric uniform radius (frictionless, the paper's case)
//! c_e = (1 − κ) c' + κ c               end radius: κ = 0 frictionless, κ = 1 ends held at c
//! ρ(ζ) = c_e + δ_b·4ζ(1 − ζ)           parabolic barrel → ρ_k = (c_e, c_e + 8δ_b/9, c_e + 8δ_b/9, c_e)
//! δ_b: root of V_PDE(δ_b) = π c² h     (the PDE solid's own volume, Eq. 14): quadratic in δ_b
//! ```
//!
//! For the ideal profile δ_b solves (8/15)δ_b² + (4/3)c_e δ_b + c_e² − c²h/H = 0; here it is solved
//! on the M_1-interpolated profile instead, where V is also exactly quadratic in δ_b (the radii are
//! affine in δ_b and V = π H ρᵀGρ, `coaxial_volume_mm3`), in closed form. Even at κ = 0 the
//! interpolant of four equal radii is not exactly constant (a constant is not in
//! span{e^u, u e^u, e^{−u}, u e^{−u}}), so δ_b is a small correction there too (|δ_b| < 1e-3 c',
//! see tests/shape_cylinder.rs); this keeps the shape continuous in κ and the volume conserved to
//! round-off.
//!
//! Validity: 0.02 h ≤ H ≤ 4 h, κ ∈ [0, 1]; outside these a typed error.
//!
//! References: paper.md Fig. 4(a, b), Eqs. (1), (25), (26); science.md §6.2.

use super::{coaxial_circles, coaxial_gram, TabletShape};
use crate::pde::PdeError;
use std::f64::consts::PI;

/// Geometry of a cylindrical tablet under a stroke.
#[derive(Debug, Clone, PartialEq)]
pub struct CylinderShapeInput {
    pub radius_mm: f64,
    /// Undeformed height h, mm.
    pub height_mm: f64,
    /// Platen stroke Δ, positive = shortening, mm.
    pub stroke_mm: f64,
    /// Friction κ: 0 = frictionless uniform radius, 1 = fully barrelled with the ends held at c.
    pub friction: f64,
}

/// Height ratio limits H/h.
pub const MIN_HEIGHT_RATIO: f64 = 0.02;
pub const MAX_HEIGHT_RATIO: f64 = 4.0;

fn radii(end_mm: f64, bulge_mm: f64) -> [f64; 4] {
    let mid = end_mm + bulge_mm * 8.0 / 9.0; // 4ζ(1−ζ) at ζ = 1/3, 2/3
    [end_mm, mid, mid, end_mm]
}

/// The cylinder for a stroke (science.md §6.2).
pub fn cylinder_shape(
    input: &CylinderShapeInput,
    modes: usize,
    samples: usize,
) -> Result<TabletShape, PdeError> {
    let bad = |reason: String| Err(PdeError::InvalidShapeInput { reason });
    let (c, h0, stroke, kappa) = (
        input.radius_mm,
        input.height_mm,
        input.stroke_mm,
        input.friction,
    );
    if !(c.is_finite() && c > 0.0 && h0.is_finite() && h0 > 0.0) {
        return bad(format!("radius {c} mm and height {h0} mm must be positive"));
    }
    if !(kappa.is_finite() && (0.0..=1.0).contains(&kappa)) {
        return bad(format!("friction {kappa} must be in [0, 1]"));
    }
    if !stroke.is_finite() {
        return bad("stroke must be finite".into());
    }
    let h = h0 - stroke;
    if !(MIN_HEIGHT_RATIO * h0..=MAX_HEIGHT_RATIO * h0).contains(&h) {
        return bad(format!(
            "stroke {stroke} mm gives height {h} mm outside [{MIN_HEIGHT_RATIO}, {MAX_HEIGHT_RATIO}]·h"
        ));
    }
    let c_uniform = c * (h0 / h).sqrt(); // isochoric, frictionless
    let c_end = (1.0 - kappa) * c_uniform + kappa * c;
    let target = PI * c * c * h0;

    // V(δ_b) = π H ρᵀGρ exactly for coaxial circles (`coaxial_volume_mm3`: the solid is one of
    // revolution and the radius profile is linear in the radii ρ_k), and ρ = c_e·e + δ_b·f is
    // affine in δ_b (e = (1, 1, 1, 1), f = (0, 8/9, 8/9, 0)). So V(δ_b) = π c² h is the quadratic
    // A δ_b² + B δ_b + C = 0, solved in closed form instead of by a root find.
    let g = coaxial_gram();
    let form = |x: &[f64; 4], y: &[f64; 4]| -> f64 {
        (0..4)
            .map(|i| (0..4).map(|j| x[i] * g[i][j] * y[j]).sum::<f64>())
            .sum()
    };
    let (e, f) = ([1.0; 4], radii(0.0, 1.0));
    let qa = form(&f, &f);
    let qb = 2.0 * c_end * form(&e, &f);
    let qc = c_end * c_end * form(&e, &e) - target / (PI * h);
    let disc = qb * qb - 4.0 * qa * qc;
    if disc.is_nan() || disc < 0.0 {
        return Err(PdeError::VolumeNotConserved {
            reason: format!("no barrel δ_b gives the volume with ends at {c_end} mm"),
        });
    }
    // The root through δ_b = 0 at C = 0, without cancellation: q = −(B + sgn(B)√disc)/2, δ_b = C/q
    // (B > 0: c_e > 0 and the cardinal functions' e·G·f > 0).
    let q = -0.5 * (qb + qb.signum() * disc.sqrt());
    let d = if qc == 0.0 { 0.0 } else { qc / q };
    // The middle radius c_e + 8δ_b/9 must stay positive.
    if !(d.is_finite() && d > -9.0 / 8.0 * c_end * 0.999) {
        return Err(PdeError::VolumeNotConserved {
            reason: format!("the ends at {c_end} mm hold more than the tablet's volume"),
        });
    }
    Ok(TabletShape::single(
        coaxial_circles(h, radii(c_end, d), modes, samples)?,
        false,
        Some(radii(c_end, d)),
    ))
}
