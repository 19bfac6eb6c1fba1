//! Capsule and oval tablets (issue 22 §3): elongated tablets from non-circular boundary curves,
//! solved with the general Bloor–Wilson solver (N modes plus the remainder R, as the paper's
//! Fig. 3), as a band between two domes joined along the band's edge curves (as biconvex.rs),
//! or one band patch for a flat-faced tablet (W = t). Centred on the mid-plane z = 0; the long
//! axis is y and the short axis x, so the diametral test loads it across the short axis along x
//! and it splits on the plane y = 0 ([`crate::mesh::split_halves`]).
//!
//! ```text
//! L overall length, r = D/2 half the width, t overall thickness, W ≤ t band, d = (t − W)/2
//! R_cup = (r² + d²)/(2d)                          the cup of a round tablet of radius r, depth d
//! (ρ_k, z_k), k = 0…3                             that cup's arc at u_k = k/3 (biconvex.rs)
//! capsule (stadium: two semicircles of radius r joined by straight sides of length L − 2r):
//!   a = L/2 − r, the curve at offset ρ is the core segment x = 0, |y| ≤ a, offset by ρ along
//!   its normal: C(v) = s(v) + ρ n(v), v ∈ [0, 2π) spread in proportion to the band's arc length
//!   (right side, upper semicircle, left side, lower semicircle), so every curve's point v lies
//!   on the same normal and the dome is the swept cup: a cylindrical face along the sides,
//!   spherical quarter caps at the ends
//! oval (ellipse of semi-axes r along x and L/2 along y): C(v) = (ρ cos v, (L/2r) ρ sin v),
//!   the round tablet's cup stretched by L/2r along y
//! band: four equal outline curves (ρ = r) at z_k = −W/2 + k·W/3 (option A)
//! dome: four curves (ρ_k, z_k) (option A); the lower dome is the upper reflected in z = 0
//! joins: edges (position continuity), as the biconvex tablet's band and cups meet
//! the capsule's crown: a crest of half-width 0.001·r on the ridge ([`CREST_FRACTION`])
//! ```
//!
//! The oval's curves are ellipses: mode 1 only, R ≡ 0 (exact for any N). The stadium has every
//! mode (its curvature jumps where the sides meet the ends); the remainder R makes each curve
//! exact at its M samples. The solid's volume is the quadrature of its parametric form
//! ([`crate::pde::PatchChain::volume_mm3`]), tested within 0.5 % of the exact volumes
//! ([`capsule_volume_mm3`], [`oval_volume_mm3`]) in tests/shape_elongated.rs.
//!
//! The solid is the tablet at rest: in the diametral test (the only test these shapes offer) the
//! approach is elastic and microscopic, as for the round tablets.
//!
//! Validity: L ≥ 2r (L = 2r is round), 0 < W ≤ t.
//!
//! References: Bloor & Wilson (1989) and paper.md §3, Eqs. (9)–(13), Fig. 3 (N modes and the
//! remainder); Pitt & Heasley, Powder Technol. 238 (2013) 169 for the shapes (capsule-shaped
//! and oval-shaped convex-faced tablets); design.md "Shapes made of patches".

use super::biconvex::dome_profile;
use super::TabletShape;
use crate::pde::{BoundaryConditions, BoundaryCurve, Join, PatchChain, PdeError};
use glam::DVec3;
use std::f64::consts::{PI, TAU};

/// Half-width of the capsule's crest, as a fraction of r. The crown of a capsule at rest is a
/// ridge (the segment x = 0, |y| ≤ L/2 − r), where the solid's end face u = 1 would lie on a
/// line and could not close the mesh along it; a crest of half-width 0.001·r keeps it a thin
/// surface (the cup's arc then ends on the crest's edge: the profile moves by less than
/// 0.001·r, far below a pixel, and the volume by 1.6e-4 relative for the capsule of
/// tests/shape_elongated.rs, measured).
pub const CREST_FRACTION: f64 = 1e-3;

/// The outline of an elongated tablet.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Outline {
    /// Two semicircles joined by straight sides (a stadium).
    Capsule,
    /// An ellipse.
    Oval,
}

/// An elongated tablet at rest.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ElongatedShapeInput {
    pub outline: Outline,
    /// Overall length L (long axis, y), mm.
    pub length_mm: f64,
    /// Half the width, r = D/2 (short axis, x), mm.
    pub radius_mm: f64,
    /// Overall thickness t, mm.
    pub thickness_mm: f64,
    /// Band (wall) thickness W ≤ t, mm; W = t is flat-faced.
    pub band_mm: f64,
}

/// Exact volume of a capsule tablet (mm³): the band W·(πr² + 2r(L − 2r)) plus two domes, each
/// the circular segment of the cup (R² acos((R − d)/R) − r(R − d): acos, not asin(r/R), which
/// is the same only while d ≤ R, and cut a cup deeper than its half-width short, −6.75 % at
/// r 4, L 16, h 10, band 1: issue 34's audit) swept along the sides (L − 2r) and the two
/// quarter-spherical ends, which make one cap πd²(3R − d)/3.
pub fn capsule_volume_mm3(length_mm: f64, radius_mm: f64, thickness_mm: f64, band_mm: f64) -> f64 {
    let (r, sides) = (radius_mm, length_mm - 2.0 * radius_mm);
    let band = band_mm * (PI * r * r + 2.0 * r * sides);
    let d = 0.5 * (thickness_mm - band_mm);
    if d <= 0.0 {
        return band;
    }
    let cup = super::cup_radius_mm(r, d);
    let segment = cup * cup * ((cup - d) / cup).clamp(-1.0, 1.0).acos() - r * (cup - d);
    band + 2.0 * (segment * sides + PI * d * d * (3.0 * cup - d) / 3.0)
}

/// Exact volume of an oval tablet (mm³): the round tablet of radius r stretched by L/(2r).
pub fn oval_volume_mm3(length_mm: f64, radius_mm: f64, thickness_mm: f64, band_mm: f64) -> f64 {
    let stretch = length_mm / (2.0 * radius_mm);
    let round = if band_mm >= thickness_mm {
        PI * radius_mm * radius_mm * thickness_mm
    } else {
        super::biconvex_volume_mm3(radius_mm, thickness_mm, band_mm)
    };
    stretch * round
}

/// The point at v of the outline at offset ρ (mm), in the plane: the module doc's C(v).
fn outline_point(input: &ElongatedShapeInput, rho: f64, v: f64) -> (f64, f64) {
    let r = input.radius_mm;
    match input.outline {
        Outline::Oval => {
            let stretch = 0.5 * input.length_mm / r;
            (rho * v.cos(), stretch * rho * v.sin())
        }
        Outline::Capsule => {
            let a = (0.5 * input.length_mm - r).max(0.0);
            // Arc length along the band's outline from (r, 0), counter-clockwise.
            let mut s = v / TAU * (4.0 * a + TAU * r);
            // Right side (upward), upper end, left side (downward), lower end, right side.
            if s < a {
                return (rho, s);
            }
            s -= a;
            if s < PI * r {
                let theta = s / r;
                return (rho * theta.cos(), a + rho * theta.sin());
            }
            s -= PI * r;
            if s < 2.0 * a {
                return (-rho, a - s);
            }
            s -= 2.0 * a;
            if s < PI * r {
                let theta = PI + s / r;
                return (rho * theta.cos(), -a + rho * theta.sin());
            }
            s -= PI * r;
            (rho, -a + s)
        }
    }
}

/// The outline at offset ρ in the plane z, sampled at v_j = 2πj/M.
fn outline_curve(input: &ElongatedShapeInput, rho: f64, z: f64, samples: usize) -> BoundaryCurve {
    let m = samples.clamp(3, crate::pde::MAX_SAMPLES);
    BoundaryCurve {
        points: (0..m)
            .map(|j| {
                let (x, y) = outline_point(input, rho, TAU * j as f64 / m as f64);
                DVec3::new(x, y, z)
            })
            .collect(),
    }
}

/// The elongated tablet at rest: lower dome, band and upper dome joined at the band's edges, or
/// the band alone for a flat-faced tablet (module doc).
pub fn elongated_shape(
    input: &ElongatedShapeInput,
    modes: usize,
    samples: usize,
) -> Result<TabletShape, PdeError> {
    let bad = |reason: String| Err(PdeError::InvalidShapeInput { reason });
    let (l, r, t, w) = (
        input.length_mm,
        input.radius_mm,
        input.thickness_mm,
        input.band_mm,
    );
    if !(r.is_finite() && r > 0.0 && t.is_finite() && t > 0.0) {
        return bad(format!(
            "half width {r} mm and thickness {t} mm must be positive"
        ));
    }
    if !(l.is_finite() && l >= 2.0 * r) {
        return bad(format!(
            "length {l} mm must be at least the width {} mm",
            2.0 * r
        ));
    }
    if !(w.is_finite() && w > 0.0 && w <= t) {
        return bad(format!(
            "band {w} mm must be positive and at most the thickness ({t} mm)"
        ));
    }
    let four = |profile: [(f64, f64); 4]| {
        BoundaryConditions::FourCurves(
            profile.map(|(rho, z)| outline_curve(input, rho, z, samples)),
        )
    };
    let band = [0, 1, 2, 3].map(|k| (r, -0.5 * w + w * k as f64 / 3.0));
    let patches = if w >= t {
        PatchChain::solve(&[four(band)], &[], modes)?
    } else {
        let crest = match input.outline {
            Outline::Capsule => CREST_FRACTION * r,
            Outline::Oval => 0.0,
        };
        let upper = [0, 1, 2, 3].map(|k| dome_profile(r, 0.5 * w, 0.5 * t, crest, k as f64 / 3.0));
        let lower = [3, 2, 1, 0].map(|k| (upper[k].0, -upper[k].1));
        PatchChain::solve(
            &[four(lower), four(band), four(upper)],
            &[Join::Edge, Join::Edge],
            modes,
        )?
    };
    Ok(TabletShape {
        patches,
        mirrored: false,
        coaxial_radii_mm: None,
        of_revolution: false,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn input(outline: Outline, w: f64) -> ElongatedShapeInput {
        ElongatedShapeInput {
            outline,
            length_mm: 16.0,
            radius_mm: 4.0,
            thickness_mm: 5.0,
            band_mm: w,
        }
    }

    #[test]
    fn the_outline_is_symmetric_about_both_axes_and_starts_on_the_short_axis() {
        for outline in [Outline::Capsule, Outline::Oval] {
            let i = input(outline, 3.0);
            let (x0, y0) = outline_point(&i, 4.0, 0.0);
            assert!((x0 - 4.0).abs() < 1e-12 && y0.abs() < 1e-12);
            for v in [0.3, 1.0, 2.0] {
                let (x, y) = outline_point(&i, 4.0, v);
                let (xm, ym) = outline_point(&i, 4.0, TAU - v);
                let (xp, yp) = outline_point(&i, 4.0, PI - v);
                assert!((x - xm).abs() < 1e-12 && (y + ym).abs() < 1e-12, "{v}");
                assert!((x + xp).abs() < 1e-12 && (y - yp).abs() < 1e-12, "{v}");
            }
            // The long axis is y: the end of the outline is at L/2.
            let (_, top) = outline_point(&i, 4.0, 0.5 * PI);
            assert!((top - 8.0).abs() < 1e-12, "{top}");
        }
    }

    #[test]
    fn shapes_are_refused_with_an_error_not_a_panic() {
        let mut i = input(Outline::Capsule, 3.0);
        i.length_mm = 7.0;
        assert!(elongated_shape(&i, 1, 64).is_err());
        let mut i = input(Outline::Oval, 6.0);
        assert!(elongated_shape(&i, 1, 64).is_err());
        i.band_mm = f64::NAN;
        assert!(elongated_shape(&i, 1, 64).is_err());
    }
}
