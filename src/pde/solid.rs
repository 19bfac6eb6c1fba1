//! The solid χ(u, v, w) (Eq. 14): its cell grid and its volume from the parametric form.
//!
//! ```text
//! χ(u, v, w) = A_0(u) + w·S(u, v),   S = Σ_n [A_n cos nv + B_n sin nv] + R      Eq. (14)/(15)
//! ∂χ/∂u = A_0'(u) + w S_u,   ∂χ/∂v = w S_v,   ∂χ/∂w = S
//! det J = (A_0' + w S_u)·(w S_v × S) = w A_0'·(S_v × S) + w² S_u·(S_v × S)
//! V = ∫_0^1 ∫_0^{2π} ∫_0^1 |det J| dw dv du
//! cells: u_i = i/n_u, w_j = j/n_w, v_k = v_0 + k (v_1 − v_0)/n_v;  n_u·n_w·n_v hexahedra
//! paper (Fig. 5/6, science.md §5.5): n_u = n_w = 10, n_v = 20, v ∈ [0, 2π] → 2000 cells
//! ```
//!
//! Quadrature: Gauss–Legendre, 8 panels × 6 points in u; 3 points per panel in v with the panels
//! on the curve samples v_j (R is piecewise linear in v there); 3 points in w (det J is quadratic
//! in w, so w is exact). For circles the error is at round-off; in general it is far below the 1 %
//! the shapes need.
//!
//! References: paper.md Eq. (14) and Fig. 5; science.md §5.5.

use super::bloor_wilson::PdeSolution;
use super::PdeError;
use glam::DVec3;
use std::f64::consts::TAU;

/// The u × w × v cell grid of the solid, with an optional cut-away range of v.
#[derive(Debug, Clone, PartialEq)]
pub struct SolidGrid {
    pub u_divisions: usize,
    pub w_divisions: usize,
    pub v_divisions: usize,
    /// Start of the v range (rad), in [0, 2π].
    pub v_start: f64,
    /// End of the v range (rad), in [0, 2π], > `v_start`. [0, 2π] is the whole solid; the paper's
    /// Fig. 5 cut-away is [π/2, 2π].
    pub v_end: f64,
}

/// Supported grid limits (the issue asks for at least 64 × 64 × 256).
pub const MAX_UW_DIVISIONS: usize = 128;
pub const MIN_V_DIVISIONS: usize = 3;
pub const MAX_V_DIVISIONS: usize = 512;

impl SolidGrid {
    /// The paper's grid: 10 × 10 × 20 = 2000 cells over v ∈ [0, 2π] (science.md §5.5).
    pub fn paper() -> Self {
        Self {
            u_divisions: 10,
            w_divisions: 10,
            v_divisions: 20,
            v_start: 0.0,
            v_end: TAU,
        }
    }

    /// Number of hexahedral cells n_u·n_w·n_v.
    pub fn cell_count(&self) -> usize {
        self.u_divisions
            .saturating_mul(self.w_divisions)
            .saturating_mul(self.v_divisions)
    }

    /// Whether the v range is the whole turn (no cut planes).
    pub fn is_full_turn(&self) -> bool {
        self.v_end - self.v_start >= TAU - 1e-9
    }

    /// Check the ranges: u, w divisions 1..=128, v divisions 3..=512, 0 ≤ v_start < v_end ≤ 2π.
    pub fn validate(&self) -> Result<(), PdeError> {
        let bad = |reason: String| Err(PdeError::InvalidGrid { reason });
        if !(1..=MAX_UW_DIVISIONS).contains(&self.u_divisions) {
            return bad(format!(
                "u divisions {} outside 1..={MAX_UW_DIVISIONS}",
                self.u_divisions
            ));
        }
        if !(1..=MAX_UW_DIVISIONS).contains(&self.w_divisions) {
            return bad(format!(
                "w divisions {} outside 1..={MAX_UW_DIVISIONS}",
                self.w_divisions
            ));
        }
        if !(MIN_V_DIVISIONS..=MAX_V_DIVISIONS).contains(&self.v_divisions) {
            return bad(format!(
                "v divisions {} outside {MIN_V_DIVISIONS}..={MAX_V_DIVISIONS}",
                self.v_divisions
            ));
        }
        if !(self.v_start.is_finite() && self.v_end.is_finite()) {
            return bad("v range is not finite".into());
        }
        if self.v_start < 0.0 || self.v_end > TAU + 1e-12 || self.v_start >= self.v_end {
            return bad(format!(
                "v range [{}, {}] must satisfy 0 ≤ start < end ≤ 2π",
                self.v_start, self.v_end
            ));
        }
        Ok(())
    }

    /// The nearest valid grid: counts clamped into range, a bad v range replaced by [0, 2π].
    pub fn sanitized(&self) -> Self {
        let mut g = Self {
            u_divisions: self.u_divisions.clamp(1, MAX_UW_DIVISIONS),
            w_divisions: self.w_divisions.clamp(1, MAX_UW_DIVISIONS),
            v_divisions: self.v_divisions.clamp(MIN_V_DIVISIONS, MAX_V_DIVISIONS),
            v_start: self.v_start,
            v_end: self.v_end.min(TAU),
        };
        if g.validate().is_err() {
            g.v_start = 0.0;
            g.v_end = TAU;
        }
        g
    }

    /// Parameter values of grid node (i, j, k): (u_i, v_k, w_j).
    pub fn node(&self, i: usize, j: usize, k: usize) -> (f64, f64, f64) {
        let u = i as f64 / self.u_divisions.max(1) as f64;
        let w = j as f64 / self.w_divisions.max(1) as f64;
        let v =
            self.v_start + (self.v_end - self.v_start) * k as f64 / self.v_divisions.max(1) as f64;
        (u, v, w)
    }
}

impl Default for SolidGrid {
    fn default() -> Self {
        Self::paper()
    }
}

/// Gauss–Legendre nodes and weights on [−1, 1] (Newton on P_n; n ≤ 16 here): the crate's one
/// quadrature rule, used composite through [`composite`].
pub(crate) fn gauss_legendre(n: usize) -> Vec<(f64, f64)> {
    let n = n.max(1);
    let mut out = Vec::with_capacity(n);
    for i in 0..n {
        let mut x = (std::f64::consts::PI * (i as f64 + 0.75) / (n as f64 + 0.5)).cos();
        let mut dp = 1.0;
        for _ in 0..100 {
            let (mut p0, mut p1) = (1.0, x);
            for k in 2..=n {
                let kf = k as f64;
                let p2 = ((2.0 * kf - 1.0) * x * p1 - (kf - 1.0) * p0) / kf;
                p0 = p1;
                p1 = p2;
            }
            let pn = if n == 1 { x } else { p1 };
            let pm = if n == 1 { 1.0 } else { p0 };
            dp = n as f64 * (x * pn - pm) / (x * x - 1.0);
            let dx = pn / dp;
            x -= dx;
            if dx.abs() < 1e-16 {
                break;
            }
        }
        out.push((x, 2.0 / ((1.0 - x * x) * dp * dp)));
    }
    out
}

/// Composite rule on [a, b]: `rule` (nodes and weights on [−1, 1]) on each of `panels` equal
/// panels, as (node, weight) pairs.
pub(crate) fn composite(a: f64, b: f64, panels: usize, rule: &[(f64, f64)]) -> Vec<(f64, f64)> {
    let h = (b - a) / panels as f64;
    let mut out = Vec::with_capacity(panels * rule.len());
    for p in 0..panels {
        let mid = a + h * (p as f64 + 0.5);
        for &(x, wt) in rule {
            out.push((mid + 0.5 * h * x, 0.5 * h * wt));
        }
    }
    out
}

impl PdeSolution {
    /// Volume of the solid χ(u, v, w) (mm³), integrated from its parametric form: the Gauss
    /// quadrature of |det ∂χ/∂(u, v, w)| (see the module doc), not from a mesh.
    pub fn volume_mm3(&self) -> f64 {
        let g6 = gauss_legendre(6);
        let g3 = gauss_legendre(3);
        let us = composite(0.0, 1.0, 8, &g6);
        // Panels on the sample points v_j, where R's linear interpolation has its kinks.
        let m = self.samples().max(1);
        let vs = composite(0.0, TAU, m * 16usize.div_ceil(m), &g3);
        let ws = composite(0.0, 1.0, 1, &g3);
        let n_modes = self.modes();
        // cos(nv), sin(nv) for every quadrature v, computed once.
        let trig: Vec<Vec<(f64, f64)>> = vs
            .iter()
            .map(|&(v, _)| (1..=n_modes).map(|n| (n as f64 * v).sin_cos()).collect())
            .collect();
        let rem: Vec<_> = vs.iter().map(|&(v, _)| self.remainder_at(v)).collect();
        let mut total = 0.0;
        for &(u, wu) in &us {
            let a0u = self.spine_d(u, 1);
            // Mode profiles A_n, B_n and their u-derivatives at this u (closed form, Eq. 11–12).
            let prof: Vec<[DVec3; 4]> = (1..=n_modes)
                .map(|n| {
                    let (a, b) = self.mode_profile(n, u, 0).unwrap_or_default();
                    let (au, bu) = self.mode_profile(n, u, 1).unwrap_or_default();
                    [a, b, au, bu]
                })
                .collect();
            let (pb0, pb1) = self.remainder_basis(u);
            for (q, &(_, wv)) in vs.iter().enumerate() {
                let (mut s, mut sv, mut su) = (DVec3::ZERO, DVec3::ZERO, DVec3::ZERO);
                for (n, (p, &(sn, cn))) in prof.iter().zip(&trig[q]).enumerate() {
                    let nf = (n + 1) as f64;
                    s += p[0] * cn + p[1] * sn;
                    sv += (p[1] * cn - p[0] * sn) * nf;
                    su += p[2] * cn + p[3] * sn;
                }
                let (r, dr) = &rem[q];
                for i in 0..4 {
                    s += r[i] * pb0[i];
                    su += r[i] * pb1[i];
                    sv += dr[i] * pb0[i];
                }
                let cross = sv.cross(s);
                let (c1, c2) = (a0u.dot(cross), su.dot(cross));
                let mut inner = 0.0;
                for &(w, ww) in &ws {
                    inner += ww * (w * c1 + w * w * c2).abs();
                }
                total += wu * wv * inner;
            }
        }
        if total.is_finite() {
            total
        } else {
            0.0
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn gauss_legendre_is_exact_to_degree_2n_minus_1() {
        for n in 1..=16 {
            let rule = gauss_legendre(n);
            for k in 0..2 * n {
                let q: f64 = rule.iter().map(|&(x, w)| w * x.powi(k as i32)).sum();
                let exact = if k % 2 == 0 {
                    2.0 / (k + 1) as f64
                } else {
                    0.0
                };
                assert!((q - exact).abs() < 1e-14, "n {n} k {k}: {q} vs {exact}");
            }
        }
        // The tabulated 4-point rule (Abramowitz & Stegun 25.4.30).
        let g4 = gauss_legendre(4);
        let (x, w) = g4
            .iter()
            .copied()
            .fold((0.0_f64, 0.0_f64), |(x, w), (xi, wi)| {
                (x.max(xi.abs()), if xi.abs() > 0.5 { wi } else { w })
            });
        assert!((x - 0.861_136_311_594_052_6).abs() < 1e-15);
        assert!((w - 0.347_854_845_137_453_9).abs() < 1e-15);
    }
}
