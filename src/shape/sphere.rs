//! The compressed sphere: a hemisphere by symmetry, mirrored into the whole tablet.
//!
//! ```text
//! u = 0: equator (symmetry plane, z = 0);  u = 1: platen (z = H)            science.md §6.1
//! H   = r_s − ω/2                      half height; Eq. (25) gives H = a_01z exactly
//! z_k = k·H/3,  ρ_3 = r_c              four circles, spine linear (Eq. 17)
//! ρ(z) = √(R_b²(1 − (z/H)²) + r_c²(z/H)²) = R_b √(1 − (1 − r_c²/R_b²)(z/H)²)   bulged profile
//! ρ_k = ρ(z_k)
//! R_b: root of V_PDE(R_b) = (2/3)π r_s³  (half volume of the PDE solid, Eq. 14, isochoric flow)
//!      start: the ideal profile's R_b = √(r_s³/H − r_c²/2) (science.md §6.1)
//! ```
//!
//! Symbols: r_s sphere radius, ω total displacement between the platens, r_c contact (flat)
//! radius from the contact law (Eq. 6 or the geometric √(r_s ω − ω²/4)), all mm.
//!
//! At zero force (ω = 0, r_c = 0) the four circles lie on the sphere (ρ_k = r_s√(1 − k²/9)), but
//! the M_1 interpolant between them is not a sphere: with R_b = r_s its worst radial error is
//! 4.9 % of r_s (near the pole, u ≈ 0.89, where the true profile's slope is unbounded) and its
//! volume is 3.1 % low. The volume rule therefore moves R_b to 1.016 r_s at zero force, and the
//! worst radial error of that (volume-exact) zero-force solid is 4.7 % of r_s. That is what four
//! equally spaced circles allow; tests/shape_sphere.rs checks both figures. The volume is
//! conserved to the root finder's 1e-13 (tested < 1e-8 over ω ∈ [0, 1.6 r_s], < 1 % at 1.98 r_s); R_b is the root of a continuous monotone
//! function, so the shape is continuous in ω.
//!
//! Validity: ω ∈ [0, 2 r_s); H below 0.5 % of r_s (ω > 1.99 r_s) is rejected as a typed error.
//!
//! References: paper.md Fig. 4(c, d), Eqs. (6), (25), (26); science.md §§3.4, 6.1.

use super::{coaxial_circles, coaxial_volume_mm3, illinois, TabletShape};
use crate::pde::{PdeError, PdeSolution};
use std::f64::consts::PI;

/// Contact state of a sphere between two platens.
#[derive(Debug, Clone, PartialEq)]
pub struct SphereShapeInput {
    pub radius_mm: f64,
    /// Total displacement ω between the platens (both contacts), mm.
    pub displacement_mm: f64,
    /// Radius of the flat at each platen, from the contact law, mm.
    pub contact_radius_mm: f64,
}

/// Smallest half height accepted, as a fraction of r_s.
pub const MIN_HALF_HEIGHT_RATIO: f64 = 0.005;

/// The four radii ρ_k for bulge radius R_b.
fn radii(bulge_mm: f64, contact_mm: f64) -> [f64; 4] {
    [0, 1, 2, 3].map(|k| {
        let t = k as f64 / 3.0;
        (bulge_mm * bulge_mm * (1.0 - t * t) + contact_mm * contact_mm * t * t).sqrt()
    })
}

/// The hemisphere for a contact state (science.md §6.1), mirrored into the whole tablet.
pub fn sphere_shape(
    input: &SphereShapeInput,
    modes: usize,
    samples: usize,
) -> Result<TabletShape, PdeError> {
    let bad = |reason: String| Err(PdeError::InvalidShapeInput { reason });
    let (rs, omega, rc) = (
        input.radius_mm,
        input.displacement_mm,
        input.contact_radius_mm,
    );
    if !(rs.is_finite() && rs > 0.0) {
        return bad(format!("sphere radius {rs} mm must be positive"));
    }
    if !(omega.is_finite() && omega >= 0.0) {
        return bad(format!("displacement {omega} mm must be ≥ 0"));
    }
    if !(rc.is_finite() && rc >= 0.0) {
        return bad(format!("contact radius {rc} mm must be ≥ 0"));
    }
    let h = rs - 0.5 * omega; // half height, Eq. (25) for the hemisphere
    if h < MIN_HALF_HEIGHT_RATIO * rs {
        return bad(format!(
            "displacement {omega} mm leaves a half height below {MIN_HALF_HEIGHT_RATIO}·r_s \
             (ω must stay below {} mm)",
            2.0 * rs * (1.0 - MIN_HALF_HEIGHT_RATIO)
        ));
    }
    let target = 2.0 / 3.0 * PI * rs.powi(3);
    let solve = |rb: f64| coaxial_circles(h, radii(rb, rc), modes, samples);
    let g = |rb: f64| -> Result<f64, PdeError> {
        Ok(coaxial_volume_mm3(h, radii(rb, rc)) / target - 1.0)
    };

    // Bracket around the ideal profile's R_b, then refine on the PDE solid's own volume.
    let guess = (rs.powi(3) / h - 0.5 * rc * rc).max(0.25 * rs * rs).sqrt();
    let mut lo = 0.5 * guess;
    let mut hi = 1.5 * guess;
    let mut tries = 0;
    while g(lo)? > 0.0 {
        lo *= 0.5;
        tries += 1;
        if tries > 40 {
            return Err(PdeError::VolumeNotConserved {
                reason: format!(
                    "contact radius {rc} mm is too large for the volume at ω = {omega} mm"
                ),
            });
        }
    }
    while g(hi)? < 0.0 {
        hi *= 2.0;
        tries += 1;
        if tries > 80 {
            return Err(PdeError::VolumeNotConserved {
                reason: "no upper bracket for R_b".into(),
            });
        }
    }
    let rb = illinois(&g, lo, hi, 1e-13 * rs)?;
    let solution: PdeSolution = solve(rb)?;
    Ok(TabletShape::single(solution, true, Some(radii(rb, rc))))
}
