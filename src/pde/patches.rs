//! Several Bloor–Wilson patches joined along shared boundary curves: one solid of many patches.
//!
//! ```text
//! patches P_0 … P_{n−1} in order along the axis; patch k's u = 1 end is patch k+1's u = 0 end
//! position continuity (every join):  χ_k(1, v, 1) = χ_{k+1}(0, v, 1)       the shared curve
//!                                    A_0,k(1)    = A_0,{k+1}(0)            the spines meet, so the
//!     w-solids meet too: χ(u, v, w) = A_0 + w·(χ(u, v, 1) − A_0) (Eq. 14) agrees for every w
//! tangent continuity (a smooth join): ∂χ_k/∂u(1, v, w) = ∂χ_{k+1}/∂u(0, v, w)   (G¹, one tangent
//!     plane across the join): the derivative conditions of option B, the same curve on both sides
//! an edge (a crease, as where a tablet's band meets its cup): each side keeps its own tangent
//! height from the spines (Eq. 25 over the chain): A_0z,last(1) − A_0z,first(0)
//! volume: Σ_k V_k, each patch's parametric volume (Eq. 14, [`PdeSolution::volume_mm3`])
//! ```
//!
//! The joins are checked on the solved patches themselves (not only on the curves they were given):
//! a gap above [`JOIN_TOLERANCE`] of the chain's size is a typed error, so a chain that exists is
//! closed across its joins. The mesh shares the join curve's vertices between the two patches
//! ([`crate::mesh`]).
//!
//! References: Bloor & Wilson (1989), blend surfaces from position and derivative conditions;
//! paper.md §2 ("several surface patches can be blended together"), Eqs. (7)–(14), (25);
//! design.md "Shapes made of patches".

use super::bloor_wilson::PdeSolution;
use super::boundary::BoundaryConditions;
use super::PdeError;
use std::f64::consts::TAU;

/// Largest gap at a join, relative to the chain's size (the largest |χ| on its joins, at least
/// 1 mm): far above round-off, far below anything visible.
pub const JOIN_TOLERANCE: f64 = 1e-9;

/// Samples in v at which a join is checked.
const JOIN_CHECK_SAMPLES: usize = 64;

/// How two patches meet along their shared curve.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Join {
    /// Position and tangent continuity: both sides have the same ∂χ/∂u on the join (G¹).
    Smooth,
    /// Position continuity only: an edge, each side with its own tangent (G⁰).
    Edge,
}

/// Patches joined end to start along the axis; a one-patch chain is the paper's single patch.
/// Dereferences to the patches, in order.
#[derive(Debug, Clone, PartialEq)]
pub struct PatchChain {
    patches: Vec<PdeSolution>,
    joins: Vec<Join>,
}

impl std::ops::Deref for PatchChain {
    type Target = [PdeSolution];
    fn deref(&self) -> &[PdeSolution] {
        &self.patches
    }
}

impl From<PdeSolution> for PatchChain {
    fn from(solution: PdeSolution) -> Self {
        Self {
            patches: vec![solution],
            joins: Vec::new(),
        }
    }
}

/// Largest distance between two curves sampled at the same v_j, mm.
fn gap_mm(a: impl Fn(f64) -> glam::DVec3, b: impl Fn(f64) -> glam::DVec3) -> f64 {
    (0..JOIN_CHECK_SAMPLES)
        .map(|j| {
            let v = TAU * j as f64 / JOIN_CHECK_SAMPLES as f64;
            a(v).distance(b(v))
        })
        .fold(0.0, f64::max)
}

impl PatchChain {
    /// Solves each patch (N = `modes`) and joins patch k to k+1 as `joins[k]` says; the joins
    /// are checked on the solutions ([`Self::position_gap_mm`], [`Self::tangent_gap_mm`]).
    pub fn solve(
        conditions: &[BoundaryConditions],
        joins: &[Join],
        modes: usize,
    ) -> Result<Self, PdeError> {
        if conditions.is_empty() || joins.len() + 1 != conditions.len() {
            return Err(PdeError::InvalidShapeInput {
                reason: format!(
                    "{} patches need {} joins, not {}",
                    conditions.len(),
                    conditions.len().saturating_sub(1),
                    joins.len()
                ),
            });
        }
        let patches = conditions
            .iter()
            .map(|bc| PdeSolution::solve(bc, modes))
            .collect::<Result<Vec<_>, _>>()?;
        let chain = Self {
            patches,
            joins: joins.to_vec(),
        };
        let size = chain.size_mm();
        for (k, join) in chain.joins.iter().enumerate() {
            let position = chain.position_gap_mm(k);
            let tangent = match join {
                Join::Smooth => chain.tangent_gap_mm(k),
                Join::Edge => 0.0,
            };
            let gap = position.max(tangent);
            if gap.is_nan() || gap > JOIN_TOLERANCE * size {
                return Err(PdeError::JoinMismatch {
                    join: k,
                    gap_mm: gap,
                    tangent: tangent > position,
                });
            }
        }
        Ok(chain)
    }

    /// How patch k meets patch k+1.
    pub fn joins(&self) -> &[Join] {
        &self.joins
    }

    /// The largest |χ| on the chain's ends and joins (at least 1 mm): the scale of the tolerance.
    fn size_mm(&self) -> f64 {
        self.patches
            .iter()
            .flat_map(|p| [0.0, 1.0].map(|u| gap_mm(|v| p.point(u, v, 1.0), |_| glam::DVec3::ZERO)))
            .fold(1.0, f64::max)
    }

    /// Position gap at join k: the largest distance between patch k's u = 1 curve and patch
    /// k+1's u = 0 curve (w = 1), and between their spine ends (w = 0), mm. 0 for no such join.
    pub fn position_gap_mm(&self, join: usize) -> f64 {
        let (Some(a), Some(b)) = (self.patches.get(join), self.patches.get(join + 1)) else {
            return 0.0;
        };
        gap_mm(|v| a.point(1.0, v, 1.0), |v| b.point(0.0, v, 1.0))
            .max(a.spine(1.0).distance(b.spine(0.0)))
    }

    /// Tangent gap at join k: the largest difference of ∂χ/∂u across it, on the surface (w = 1)
    /// and on the spine (w = 0), mm per unit u. 0 for no such join.
    pub fn tangent_gap_mm(&self, join: usize) -> f64 {
        let (Some(a), Some(b)) = (self.patches.get(join), self.patches.get(join + 1)) else {
            return 0.0;
        };
        [0.0, 1.0]
            .map(|w| gap_mm(|v| a.derivative_u(1.0, v, w), |v| b.derivative_u(0.0, v, w)))
            .into_iter()
            .fold(0.0, f64::max)
    }

    /// Height from the spines, Eq. (25) over the chain: A_0z(1) of the last patch − A_0z(0) of
    /// the first (the spines meet at the joins), mm. For one patch, [`PdeSolution::height_mm`].
    pub fn height_mm(&self) -> f64 {
        match self.patches.as_slice() {
            [one] => one.height_mm(),
            [first, .., last] => last.spine(1.0).z - first.spine(0.0).z,
            [] => 0.0,
        }
    }

    /// Volume of the solid, Σ of each patch's parametric volume (Eq. 14), mm³.
    pub fn volume_mm3(&self) -> f64 {
        self.patches.iter().map(PdeSolution::volume_mm3).sum()
    }

    /// The last patch, at u = 1 of the chain: where the upper platen touches a tablet.
    pub fn last(&self) -> &PdeSolution {
        // A chain always holds at least one patch (constructors above).
        &self.patches[self.patches.len() - 1]
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::pde::BoundaryCurve;
    use glam::DVec3;

    /// The sphere of radius 1 between polar angles θ_a > θ_b (from the pole), with position and
    /// derivative conditions of the parametrisation θ(u) = θ_a + (θ_b − θ_a) u.
    fn zone(theta_a: f64, theta_b: f64) -> BoundaryConditions {
        let m = 32;
        let d = theta_b - theta_a;
        let ring = |t: f64| BoundaryCurve::circle(DVec3::new(0.0, 0.0, t.cos()), t.sin(), m);
        // ∂/∂u (sin θ cos v, sin θ sin v, cos θ) = θ'(cos θ cos v, cos θ sin v, −sin θ).
        let slope =
            |t: f64| BoundaryCurve::circle(DVec3::new(0.0, 0.0, -d * t.sin()), d * t.cos(), m);
        BoundaryConditions::PositionDerivative {
            p0: ring(theta_a),
            p1: ring(theta_b),
            d0: slope(theta_a),
            d1: slope(theta_b),
        }
    }

    #[test]
    fn a_smooth_join_has_one_tangent_plane_and_an_edge_may_not() {
        // Two zones of the sphere with the same θ-speed: equal ∂χ/∂u at the join (G¹).
        let quarter = std::f64::consts::FRAC_PI_2;
        let chain = PatchChain::solve(
            &[zone(quarter, 0.5 * quarter), zone(0.5 * quarter, 0.0)],
            &[Join::Smooth],
            1,
        )
        .expect("joins");
        assert!(
            chain.position_gap_mm(0) < 1e-12,
            "{}",
            chain.position_gap_mm(0)
        );
        assert!(
            chain.tangent_gap_mm(0) < 1e-12,
            "{}",
            chain.tangent_gap_mm(0)
        );
        // The spines meet, so the height is the hemisphere's: 1 − 0.
        assert!((chain.height_mm() - 1.0).abs() < 1e-12);
        // A different speed on one side: the same curve, another tangent length. A smooth join
        // is refused with a typed error, an edge is accepted.
        let other = [zone(quarter, 0.5 * quarter), zone(0.5 * quarter, 0.1)];
        assert!(matches!(
            PatchChain::solve(&other, &[Join::Smooth], 1),
            Err(PdeError::JoinMismatch { tangent: true, .. })
        ));
        let edge = PatchChain::solve(&other, &[Join::Edge], 1).expect("an edge");
        assert!(edge.tangent_gap_mm(0) > 1e-3);
        // Patches that do not share their curve are refused whatever the join.
        let apart = [zone(quarter, 0.5 * quarter), zone(0.4 * quarter, 0.0)];
        assert!(matches!(
            PatchChain::solve(&apart, &[Join::Edge], 1),
            Err(PdeError::JoinMismatch { tangent: false, .. })
        ));
        // The wrong number of joins is an error, not a panic.
        assert!(PatchChain::solve(&other, &[], 1).is_err());
        assert!(PatchChain::solve(&[], &[], 1).is_err());
    }

    #[test]
    fn the_volume_of_a_chain_is_the_sum_of_its_patches() {
        let quarter = std::f64::consts::FRAC_PI_2;
        let parts = [zone(quarter, 0.5 * quarter), zone(0.5 * quarter, 0.0)];
        let chain = PatchChain::solve(&parts, &[Join::Smooth], 1).unwrap();
        let sum: f64 = parts
            .iter()
            .map(|bc| PdeSolution::solve(bc, 1).unwrap().volume_mm3())
            .sum();
        assert!((chain.volume_mm3() - sum).abs() < 1e-12 * sum);
        // The hemisphere 2π/3, to the accuracy of Hermite data in span{e^{±u}, u e^{±u}}: a radius
        // sin θ(u) is met at the ends, not between them (−0.73 % measured with two zones).
        let exact = TAU / 3.0;
        let rel = chain.volume_mm3() / exact - 1.0;
        assert!(rel < 0.0 && rel > -0.01, "{rel}");
    }
}
