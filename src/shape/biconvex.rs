//! The biconvex tablet: a cylindrical band of thickness W between two spherical domes (issue 14),
//! as a hemi-solid mirrored at the band's mid-plane, like the sphere (science.md §6.1).
//!
//! ```text
//! c = D/2,  d = (t − W)/2 cup depth,  R_cup = (c² + d²)/(2d)      cup radius (chord c, sagitta d)
//! profile: ρ₀(z) = c for z ≤ W/2,  √(R_cup² − (z − z_c)²) above,  z_c = t/2 − R_cup
//! axial load: H = t/2 − ω/2 half height;  z_k = k·H/3;  ρ_k = ρ₀(z_k) (k < 3),  ρ_3 = r_c
//! ```
//!
//! The crown flattens as a sphere of radius R_cup does (the sphere law's r_c and ω); the band and
//! the dome below the flat keep their shape, so the solid's volume is not conserved (the cap cut
//! off, ≈ π r_c⁴/(4 R_cup) per face, is small while r_c ≪ c). Four equally spaced circles
//! interpolated by the M_1 solution round the band's edge off: what four boundary curves allow.
//! The solid's exact undeformed volume is [`biconvex_volume_mm3`].
//!
//! Validity: 0 < W < t, ω < t − W (the flat stays on the dome), r_c ≤ c.
//!
//! References: the cup geometry is the intersecting-chords relation; Pitt, Newton & Becker (1988)
//! for the tablet's parameters; science.md §6.1 for the mirrored hemi-solid.

use super::{coaxial_circles, TabletShape};
use crate::pde::PdeError;
use std::f64::consts::PI;

/// A biconvex tablet under an axial displacement.
#[derive(Debug, Clone, PartialEq)]
pub struct BiconvexShapeInput {
    /// Tablet radius c = D/2, mm.
    pub radius_mm: f64,
    /// Overall thickness t, mm.
    pub thickness_mm: f64,
    /// Band (land) thickness W < t, mm.
    pub band_mm: f64,
    /// Total axial displacement ω of the platens (both crowns), mm.
    pub displacement_mm: f64,
    /// Radius of the flat on each crown, mm.
    pub contact_radius_mm: f64,
}

/// Cup radius R_cup = (c² + d²)/(2d) of a dome of chord radius c and depth d (mm).
pub fn cup_radius_mm(radius_mm: f64, cup_depth_mm: f64) -> f64 {
    (radius_mm * radius_mm + cup_depth_mm * cup_depth_mm) / (2.0 * cup_depth_mm)
}

/// Volume of the undeformed tablet: band π c² W plus two caps π d² (3R − d)/3 (mm³).
pub fn biconvex_volume_mm3(radius_mm: f64, thickness_mm: f64, band_mm: f64) -> f64 {
    let d = 0.5 * (thickness_mm - band_mm);
    let r = cup_radius_mm(radius_mm, d);
    PI * radius_mm * radius_mm * band_mm + 2.0 * PI * d * d * (3.0 * r - d) / 3.0
}

/// The undeformed profile ρ₀(z), z ≥ 0 from the mid-plane (mm).
fn profile_mm(c: f64, t: f64, w: f64, z: f64) -> f64 {
    if z <= 0.5 * w {
        return c;
    }
    let r = cup_radius_mm(c, 0.5 * (t - w));
    let zc = 0.5 * t - r;
    (r * r - (z - zc) * (z - zc)).max(0.0).sqrt()
}

/// The biconvex hemi-solid for an axial state, mirrored into the whole tablet.
pub fn biconvex_shape(
    input: &BiconvexShapeInput,
    modes: usize,
    samples: usize,
) -> Result<TabletShape, PdeError> {
    let bad = |reason: String| Err(PdeError::InvalidShapeInput { reason });
    let (c, t, w, omega, rc) = (
        input.radius_mm,
        input.thickness_mm,
        input.band_mm,
        input.displacement_mm,
        input.contact_radius_mm,
    );
    if !(c.is_finite() && c > 0.0 && t.is_finite() && t > 0.0) {
        return bad(format!(
            "radius {c} mm and thickness {t} mm must be positive"
        ));
    }
    if !(w.is_finite() && w > 0.0 && w < t) {
        return bad(format!(
            "band {w} mm must be positive and thinner than the tablet ({t} mm)"
        ));
    }
    if !(omega.is_finite() && (0.0..t - w).contains(&omega)) {
        return bad(format!(
            "displacement {omega} mm must be ≥ 0 and below the two cup depths ({} mm)",
            t - w
        ));
    }
    if !(rc.is_finite() && (0.0..=c).contains(&rc)) {
        return bad(format!("contact radius {rc} mm must be in [0, {c}] mm"));
    }
    let h = 0.5 * (t - omega);
    let radii = [0, 1, 2, 3].map(|k| {
        if k == 3 {
            rc
        } else {
            profile_mm(c, t, w, h * k as f64 / 3.0)
        }
    });
    Ok(TabletShape::single(
        coaxial_circles(h, radii, modes, samples)?,
        true,
        Some(radii),
    ))
}
