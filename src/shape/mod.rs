//! Contact state → boundary curves → PDE solution: the tablet shapes of science.md §6.
//!
//! ```text
//! general rule (science.md §6): four circles at u_k = k/3 with equal height spacing
//!   z_k = z_0 + k·H/3, so the spine is exactly linear: a_00z = z_0, a_01z = H (Eqs. 17, 25)
//! the physics goes into the radii ρ_k; isochoric flow fixes one free radius parameter so that
//!   the PDE solid's own volume (Gauss quadrature of Eq. 14, not the ideal profile) is conserved
//! full height = Eq. (25) (× 2 for the mirrored hemisphere), contact radius = Eq. (26)
//! ```
//!
//! Files: [`sphere`] (§6.1, hemisphere mirrored), [`cylinder`] (§6.2, uniform or barrelled).
//! The volume root find is the Illinois variant of regula falsi on a sign-changing bracket.
//!
//! References: paper.md §3 (Fig. 4–6, Eqs. 16–26); science.md §§5.6, 6.

pub mod cylinder;
pub mod sphere;

pub use cylinder::{cylinder_shape, CylinderShapeInput};
pub use sphere::{sphere_shape, SphereShapeInput};

use crate::mesh::{solid_mesh, TriangleMesh};
use crate::pde::{BoundaryConditions, BoundaryCurve, PdeError, PdeSolution, SolidGrid};
use glam::DVec3;

/// A tablet's PDE solid; `mirrored` when the solution is the sphere's upper hemisphere.
#[derive(Debug, Clone, PartialEq)]
pub struct TabletShape {
    pub solution: PdeSolution,
    pub mirrored: bool,
}

impl TabletShape {
    /// Eq. (25) height of the whole tablet (× 2 when mirrored), mm.
    pub fn full_height_mm(&self) -> f64 {
        self.solution.height_mm() * if self.mirrored { 2.0 } else { 1.0 }
    }

    /// Eq. (26) contact radius (the platen flat), mm.
    pub fn contact_radius_mm(&self) -> f64 {
        self.solution.contact_radius_mm()
    }

    /// Volume of the whole tablet from the parametric solid (× 2 when mirrored), mm³.
    pub fn volume_mm3(&self) -> f64 {
        self.solution.volume_mm3() * if self.mirrored { 2.0 } else { 1.0 }
    }

    /// Triangle mesh of the whole tablet on `grid`.
    pub fn mesh(&self, grid: &SolidGrid) -> TriangleMesh {
        solid_mesh(&self.solution, grid, self.mirrored)
    }
}

/// Four coaxial circles on the z axis at z_k = k·H/3 with radii ρ_k, solved.
pub(crate) fn coaxial_circles(
    height_mm: f64,
    radii_mm: [f64; 4],
    modes: usize,
    samples: usize,
) -> Result<PdeSolution, PdeError> {
    let curves = [0, 1, 2, 3].map(|k| {
        let z = height_mm * k as f64 / 3.0;
        BoundaryCurve::circle(DVec3::new(0.0, 0.0, z), radii_mm[k], samples)
    });
    PdeSolution::solve(&BoundaryConditions::FourCurves(curves), modes)
}

/// Root of g on [lo, hi] where g(lo) ≤ 0 ≤ g(hi) (Illinois regula falsi), to `xtol`.
pub(crate) fn illinois(
    g: &dyn Fn(f64) -> Result<f64, PdeError>,
    mut lo: f64,
    mut hi: f64,
    xtol: f64,
) -> Result<f64, PdeError> {
    let (mut glo, mut ghi) = (g(lo)?, g(hi)?);
    if glo == 0.0 {
        return Ok(lo);
    }
    if ghi == 0.0 {
        return Ok(hi);
    }
    if !(glo < 0.0 && ghi > 0.0) {
        return Err(PdeError::VolumeNotConserved {
            reason: "no sign change in the bracket".into(),
        });
    }
    let mut side = 0i8;
    for _ in 0..200 {
        let mut x = (lo * ghi - hi * glo) / (ghi - glo);
        if !(x > lo && x < hi) {
            x = 0.5 * (lo + hi);
        }
        let gx = g(x)?;
        if gx == 0.0 || (hi - lo) < xtol {
            return Ok(x);
        }
        if gx < 0.0 {
            lo = x;
            glo = gx;
            if side == -1 {
                ghi *= 0.5;
            }
            side = -1;
        } else {
            hi = x;
            ghi = gx;
            if side == 1 {
                glo *= 0.5;
            }
            side = 1;
        }
        if (hi - lo) < xtol {
            return Ok(0.5 * (lo + hi));
        }
    }
    Ok(0.5 * (lo + hi))
}

/// An oval (elliptical) flat-faced tablet, beyond the paper: four coaxial ellipses of semi-axes
/// (a, b) scaled by [0.85, 1, 1, 0.85] (a rounded band) at z_k = k·H/3. Only n = 1 survives, as for
/// circles, with A_1x = a·s(u) and B_1y = b·s(u).
pub fn oval_shape(
    semi_x_mm: f64,
    semi_y_mm: f64,
    height_mm: f64,
    modes: usize,
    samples: usize,
) -> Result<TabletShape, PdeError> {
    let ok = |x: f64| x.is_finite() && x > 0.0;
    if !(ok(semi_x_mm) && ok(semi_y_mm) && ok(height_mm)) {
        return Err(PdeError::InvalidShapeInput {
            reason: "oval semi-axes and height must be positive and finite".into(),
        });
    }
    let scale = [0.85, 1.0, 1.0, 0.85];
    let curves = [0, 1, 2, 3].map(|k| {
        let z = height_mm * k as f64 / 3.0;
        BoundaryCurve::ellipse(
            DVec3::new(0.0, 0.0, z),
            semi_x_mm * scale[k],
            semi_y_mm * scale[k],
            samples,
        )
    });
    let solution = PdeSolution::solve(&BoundaryConditions::FourCurves(curves), modes)?;
    Ok(TabletShape {
        solution,
        mirrored: false,
    })
}
