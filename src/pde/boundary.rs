//! Boundary curves, boundary conditions and their Fourier decomposition.
//!
//! ```text
//! v_j   = 2πj/M,  j = 0 … M−1 (no duplicate end point)                 science.md §5.2
//! c_k0  = (1/M) Σ_j C_k(v_j)
//! c_kn^c = (2/M) Σ_j C_k(v_j) cos(n v_j),   c_kn^s = (2/M) Σ_j C_k(v_j) sin(n v_j),   n ≤ N < M/2
//! Option A: C_k = χ(u_k, ·) at u_k = 0, 1/3, 2/3, 1                     ("four curves", Fig. 3/4)
//! Option B: P_0 = χ(0, ·), P_1 = χ(1, ·), D_0 = χ_u(0, ·), D_1 = χ_u(1, ·)
//! circle (Eq. 16): (x_0 + r cos v, y_0 + r sin v, z_0)
//! ```
//!
//! Symbols: C_k(v) boundary curve k (mm), M samples per curve, N modes.
//! References: Bloor & Wilson 1989; paper.md Eqs. (9), (16); science.md §5.2.

use glam::DVec3;
use std::f64::consts::TAU;

/// Largest number of samples per curve the solver accepts (bounds the cost of R and the volume).
pub const MAX_SAMPLES: usize = 8192;

/// A closed boundary curve: M unique samples at v_j = 2πj/M (no duplicate end point), in mm.
#[derive(Debug, Clone, PartialEq)]
pub struct BoundaryCurve {
    pub points: Vec<DVec3>,
}

fn clamp_samples(samples: usize) -> usize {
    samples.clamp(3, MAX_SAMPLES)
}

impl BoundaryCurve {
    /// A circle of radius `radius_mm` in the plane z = center.z (Eq. (16)); `samples` is clamped to
    /// 3..=[`MAX_SAMPLES`].
    pub fn circle(center: DVec3, radius_mm: f64, samples: usize) -> Self {
        Self::ellipse(center, radius_mm, radius_mm, samples)
    }

    /// An ellipse (x_0 + a cos v, y_0 + b sin v, z_0): an oval section.
    pub fn ellipse(center: DVec3, semi_x_mm: f64, semi_y_mm: f64, samples: usize) -> Self {
        let m = clamp_samples(samples);
        let points = (0..m)
            .map(|j| {
                let v = TAU * j as f64 / m as f64;
                center + DVec3::new(semi_x_mm * v.cos(), semi_y_mm * v.sin(), 0.0)
            })
            .collect();
        Self { points }
    }

    /// A rectangle `width_mm` (x) × `depth_mm` (y) in the plane z = center.z, sampled at equal arc
    /// length, counter-clockwise from the midpoint of the +x side (v = 0): the paper's Fig. 3 curves.
    pub fn rectangle(center: DVec3, width_mm: f64, depth_mm: f64, samples: usize) -> Self {
        let m = clamp_samples(samples);
        let (hw, hd) = (0.5 * width_mm.abs(), 0.5 * depth_mm.abs());
        // Corners in order after the start point (hw, 0); the last leg returns to the start.
        let legs = [
            (DVec3::new(hw, 0.0, 0.0), DVec3::new(hw, hd, 0.0)),
            (DVec3::new(hw, hd, 0.0), DVec3::new(-hw, hd, 0.0)),
            (DVec3::new(-hw, hd, 0.0), DVec3::new(-hw, -hd, 0.0)),
            (DVec3::new(-hw, -hd, 0.0), DVec3::new(hw, -hd, 0.0)),
            (DVec3::new(hw, -hd, 0.0), DVec3::new(hw, 0.0, 0.0)),
        ];
        let perimeter = 4.0 * (hw + hd);
        let points = (0..m)
            .map(|j| {
                let mut s = perimeter * j as f64 / m as f64;
                for (a, b) in legs {
                    let len = a.distance(b);
                    if s <= len {
                        let t = if len > 0.0 { s / len } else { 0.0 };
                        return center + a.lerp(b, t);
                    }
                    s -= len;
                }
                center + DVec3::new(hw, 0.0, 0.0)
            })
            .collect();
        Self { points }
    }

    /// Number of samples M.
    pub fn samples(&self) -> usize {
        self.points.len()
    }
}

/// The boundary data of one PDE patch.
#[derive(Debug, Clone, PartialEq)]
pub enum BoundaryConditions {
    /// Curves at u = 0, 1/3, 2/3, 1 (science.md §5.2 option A).
    FourCurves([BoundaryCurve; 4]),
    /// Positions at u = 0 and 1 and derivatives ∂χ/∂u there (option B). The derivative "curves"
    /// are vectors per sample, in mm per unit u.
    PositionDerivative {
        p0: BoundaryCurve,
        p1: BoundaryCurve,
        d0: BoundaryCurve,
        d1: BoundaryCurve,
    },
}

/// One boundary condition: χ^{(order)}(u, v) = curve(v), order 0 (position) or 1 (∂/∂u).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Condition {
    pub u: f64,
    pub order: u32,
}

impl BoundaryConditions {
    /// The four conditions and their curves, in the order of the rows of the 4×4 systems.
    pub(crate) fn rows(&self) -> ([Condition; 4], [&BoundaryCurve; 4]) {
        let c = |u, order| Condition { u, order };
        match self {
            BoundaryConditions::FourCurves(curves) => (
                [c(0.0, 0), c(1.0 / 3.0, 0), c(2.0 / 3.0, 0), c(1.0, 0)],
                [&curves[0], &curves[1], &curves[2], &curves[3]],
            ),
            BoundaryConditions::PositionDerivative { p0, p1, d0, d1 } => (
                [c(0.0, 0), c(1.0, 0), c(0.0, 1), c(1.0, 1)],
                [p0, p1, d0, d1],
            ),
        }
    }
}

/// Fourier coefficients of one curve to N modes: `mean` = c_k0, `cos[n−1]` = c_kn^c,
/// `sin[n−1]` = c_kn^s (science.md §5.2, DFT sums over the M samples).
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Fourier {
    pub mean: DVec3,
    pub cos: Vec<DVec3>,
    pub sin: Vec<DVec3>,
}

pub(crate) fn fourier(curve: &BoundaryCurve, modes: usize) -> Fourier {
    let m = curve.points.len();
    let inv = 1.0 / m as f64;
    let mean = curve.points.iter().copied().sum::<DVec3>() * inv;
    let mut cos = vec![DVec3::ZERO; modes];
    let mut sin = vec![DVec3::ZERO; modes];
    for n in 1..=modes {
        let (mut c, mut s) = (DVec3::ZERO, DVec3::ZERO);
        for (j, p) in curve.points.iter().enumerate() {
            // n·j reduced mod M keeps the angle exact for large n·j.
            let angle = TAU * ((n * j) % m) as f64 * inv;
            c += *p * angle.cos();
            s += *p * angle.sin();
        }
        cos[n - 1] = c * (2.0 * inv);
        sin[n - 1] = s * (2.0 * inv);
    }
    Fourier { mean, cos, sin }
}

/// A plausible set of the paper's Fig. 3 boundary curves: four rectangles of varying size, aspect
/// and height, offset sideways so the patch leans. Solve it with N = 5 (as in the paper); the
/// remainder R makes the rectangles' corners exact.
pub fn fig3_rectangles(samples: usize) -> [BoundaryCurve; 4] {
    [
        BoundaryCurve::rectangle(DVec3::new(0.0, 0.0, 0.0), 4.0, 2.0, samples),
        BoundaryCurve::rectangle(DVec3::new(0.3, 0.0, 1.2), 3.0, 3.0, samples),
        BoundaryCurve::rectangle(DVec3::new(0.6, 0.2, 2.4), 2.0, 3.5, samples),
        BoundaryCurve::rectangle(DVec3::new(0.9, 0.2, 3.6), 3.0, 1.5, samples),
    ]
}
