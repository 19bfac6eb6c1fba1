//! The compressed cylinder: uniform (frictionless platens) or barrelled (friction).
//!
//! ```text
//! H = h − Δ                            Δ = stroke (positive = shortening)   science.md §6.2
//! u = 0 bottom (z = 0), u = 1 top (z = H); z_k = k·H/3; Eq. (25): a_01z = H
//! c' = c √(h/H)                        isochoric uniform radius (frictionless, the paper's case)
//! c_e = (1 − κ) c' + κ c               end radius: κ = 0 frictionless, κ = 1 ends held at c
//! ρ(ζ) = c_e + δ_b·4ζ(1 − ζ)           parabolic barrel → ρ_k = (c_e, c_e + 8δ_b/9, c_e + 8δ_b/9, c_e)
//! δ_b: root of V_PDE(δ_b) = π c² h     (the PDE solid's own volume, Eq. 14)
//! ```
//!
//! For the ideal profile δ_b solves (8/15)δ_b² + (4/3)c_e δ_b + c_e² − c²h/H = 0; here it is found
//! on the M_1-interpolated profile instead. Even at κ = 0 the interpolant of four equal radii is
//! not exactly constant (a constant is not in span{e^u, u e^u, e^{−u}, u e^{−u}}), so δ_b is a small
//! correction there too (|δ_b| < 1e-3 c', see tests/shape_cylinder.rs); this keeps the shape
//! continuous in κ and the volume conserved to 1e-9 relative.
//!
//! Validity: 0.02 h ≤ H ≤ 4 h, κ ∈ [0, 1]; outside these a typed error.
//!
//! References: paper.md Fig. 4(a, b), Eqs. (1), (25), (26); science.md §6.2.

use super::{coaxial_circles, coaxial_volume_mm3, illinois, TabletShape};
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
    let solve = |d: f64| coaxial_circles(h, radii(c_end, d), modes, samples);
    let g = |d: f64| -> Result<f64, PdeError> {
        Ok(coaxial_volume_mm3(h, radii(c_end, d)) / target - 1.0)
    };

    // Bracket δ_b from 0 outwards; the middle radius must stay positive.
    let floor = -9.0 / 8.0 * c_end * 0.999;
    let (mut lo, mut hi) = (0.0, 0.0);
    let g0 = g(0.0)?;
    if g0 < 0.0 {
        hi = 0.05 * c_end;
        let mut tries = 0;
        while g(hi)? < 0.0 {
            lo = hi;
            hi *= 2.0;
            tries += 1;
            if tries > 60 {
                return Err(PdeError::VolumeNotConserved {
                    reason: "no bracket for δ_b".into(),
                });
            }
        }
    } else if g0 > 0.0 {
        lo = -0.05 * c_end;
        while g(lo)? > 0.0 {
            hi = lo;
            if lo <= floor {
                return Err(PdeError::VolumeNotConserved {
                    reason: format!("the ends at {c_end} mm hold more than the tablet's volume"),
                });
            }
            lo = (2.0 * lo).max(floor);
        }
    }
    let d = if g0 == 0.0 {
        0.0
    } else {
        illinois(&g, lo, hi, 1e-13 * c)?
    };
    Ok(TabletShape {
        solution: solve(d)?,
        mirrored: false,
        coaxial_radii_mm: Some(radii(c_end, d)),
    })
}
