//! The Bloor–Wilson solver: spine, modes and remainder from four boundary conditions.
//!
//! ```text
//! spine (Eq. 10):   V·[a_00..a_03]ᵀ = [c_00..c_30]ᵀ,  row k = d^{o_k}/du^{o_k} [1, u, u², u³] at u_k
//! mode n (Eq. 11–12), scaled basis (science.md §5.3):
//!     φ_1 = e^{n(u−1)}, φ_2 = u e^{n(u−1)}, φ_3 = e^{−nu}, φ_4 = u e^{−nu}     (all ≤ 1 on [0, 1])
//!     A_n(u) = s_1 φ_1 + s_2 φ_2 + s_3 φ_3 + s_4 φ_4
//!     M_n·s = [c_0n^c..c_3n^c]ᵀ  (A_n),   M_n·t = [c_0n^s..c_3n^s]ᵀ  (B_n),  row k = φ^{(o_k)}(u_k)
//!   paper ordering (Eq. 11): a_n1 = s_1 e^{−n}, a_n2 = s_3, a_n3 = s_2 e^{−n}, a_n4 = s_4
//! remainder (Eq. 13), β = N + 1, per sample v_j:
//!     M_β·r(v_j) = ΔC(v_j),  ΔC_k = C_k(v_j) − χ_N^{(o_k)}(u_k, v_j)  (residual of the truncation)
//!     R(u, v) between samples: r(v) linearly interpolated, periodically, between v_j and v_{j+1}
//! PDE per mode: A'''' − 2n²A'' + n⁴A = 0  (double roots ±n), so Eq. (7) holds mode by mode.
//! ```
//!
//! Storage: coefficients are kept in the scaled basis (no overflow for any n, entries ≤ 1); the
//! paper's a_n1..a_n4 are available converted through [`PdeSolution::mode_coefficients`]. Each 4×4
//! matrix is row-equilibrated and LU-factored with partial pivoting once, then back-substituted for
//! each right-hand side (A_n and B_n; R at all M samples share M_β); in the
//! scaled basis the equilibrated matrices stay well conditioned for every n (the raw M_n of the
//! paper basis grow like e^{2n}: cond₂ 329 at n = 1, 2.6e6 at n = 10, science.md §5.3).
//!
//! References: Bloor & Wilson 1989; Ugail 2004 (remainder); paper.md Eqs. (7)–(13), (25), (26);
//! science.md §§5.1–5.4.

use super::boundary::{fourier, BoundaryConditions, Condition, MAX_SAMPLES};
use super::PdeError;
use glam::DVec3;
use std::f64::consts::TAU;

/// Largest number of Fourier modes N accepted (the scaled basis is stable well beyond this).
pub const MAX_MODES: usize = 32;

/// The k-th u-derivative of the scaled basis φ_1..φ_4 for rate `n` (a mode number or β).
/// d^k/du^k [u e^{λu}] = (λ^k u + k λ^{k−1}) e^{λu}.
pub(crate) fn basis(n: f64, u: f64, k: u32) -> [f64; 4] {
    let ep = (n * (u - 1.0)).exp();
    let em = (-n * u).exp();
    let pow = |l: f64, k: u32| if k == 0 { 1.0 } else { l.powi(k as i32) };
    let lead = |l: f64| {
        if k == 0 {
            0.0
        } else {
            k as f64 * pow(l, k - 1)
        }
    };
    [
        pow(n, k) * ep,
        (pow(n, k) * u + lead(n)) * ep,
        pow(-n, k) * em,
        (pow(-n, k) * u + lead(-n)) * em,
    ]
}

/// The k-th derivative of the spine's monomials [1, u, u², u³].
pub(crate) fn poly_row(u: f64, k: u32) -> [f64; 4] {
    match k {
        0 => [1.0, u, u * u, u * u * u],
        1 => [0.0, 1.0, 2.0 * u, 3.0 * u * u],
        2 => [0.0, 0.0, 2.0, 6.0 * u],
        3 => [0.0, 0.0, 0.0, 6.0],
        _ => [0.0; 4],
    }
}

fn dot4(row: &[f64; 4], c: &[DVec3; 4]) -> DVec3 {
    c[0] * row[0] + c[1] * row[1] + c[2] * row[2] + c[3] * row[3]
}

/// A 4×4 matrix factored once (row equilibration, then LU with partial pivoting), to solve for
/// several 3-vector right-hand sides (x, y, z independently) by back-substitution: the spine,
/// A_n and B_n of one mode, and R at every sample v_j share their matrix.
pub(crate) struct Lu4 {
    /// U on and above the diagonal, the multipliers of L below it (rows in pivoted order).
    lu: [[f64; 4]; 4],
    /// Row `i` of the pivoted system is row `perm[i]` of the original.
    perm: [usize; 4],
    /// The equilibration factor of each original row.
    scale: [f64; 4],
}

impl Lu4 {
    /// `None` when singular (a pivot below 1e-13 after equilibration to max 1 per row).
    pub(crate) fn factor(m: [[f64; 4]; 4]) -> Option<Self> {
        let mut a = m;
        let mut scale = [0.0; 4];
        for i in 0..4 {
            let s = a[i].iter().fold(0.0_f64, |acc, x| acc.max(x.abs()));
            if !(s.is_finite() && s > 0.0) {
                return None;
            }
            a[i].iter_mut().for_each(|x| *x /= s);
            scale[i] = s;
        }
        let mut perm = [0, 1, 2, 3];
        for col in 0..4 {
            let piv = (col..4).max_by(|&i, &j| a[i][col].abs().total_cmp(&a[j][col].abs()))?;
            // Rows are equilibrated to max 1, so a pivot this small means rank deficiency.
            if a[piv][col].abs() < 1e-13 {
                return None;
            }
            a.swap(col, piv);
            perm.swap(col, piv);
            for r in col + 1..4 {
                let f = a[r][col] / a[col][col];
                let pivot_row = a[col];
                for (x, p) in a[r].iter_mut().zip(pivot_row).skip(col + 1) {
                    *x -= f * p;
                }
                a[r][col] = f;
            }
        }
        Some(Self { lu: a, perm, scale })
    }

    /// The solution for one right-hand side; `None` when not finite.
    pub(crate) fn solve(&self, rhs: [DVec3; 4]) -> Option<[DVec3; 4]> {
        let mut b = self.perm.map(|i| rhs[i] / self.scale[i]);
        for r in 1..4 {
            for c in 0..r {
                b[r] -= b[c] * self.lu[r][c];
            }
        }
        let mut x = [DVec3::ZERO; 4];
        for r in (0..4).rev() {
            let mut acc = b[r];
            for (xc, l) in x.iter().zip(self.lu[r]).skip(r + 1) {
                acc -= *xc * l;
            }
            x[r] = acc / self.lu[r][r];
        }
        x.iter().all(|v| v.is_finite()).then_some(x)
    }
}

/// One mode's scaled coefficients (see the module doc): `a` for A_n, `b` for B_n.
#[derive(Debug, Clone, PartialEq)]
struct Mode {
    a: [DVec3; 4],
    b: [DVec3; 4],
}

/// One mode's coefficients for display, in both bases.
#[derive(Debug, Clone, PartialEq)]
pub struct ModeCoefficients {
    pub n: usize,
    /// a_n1..a_n4 in the paper's ordering of Eq. (11) (mm).
    pub a_paper_mm: [DVec3; 4],
    /// b_n1..b_n4 in the paper's ordering of Eq. (12) (mm).
    pub b_paper_mm: [DVec3; 4],
    /// The stored coefficients s_1..s_4 of the scaled basis (mm); |A_n(u)| ≤ Σ|s_i|.
    pub a_scaled_mm: [DVec3; 4],
    pub b_scaled_mm: [DVec3; 4],
}

/// Scaled [s_1, s_2, s_3, s_4] → paper [a_n1, a_n2, a_n3, a_n4] (Eq. (11) ordering).
fn to_paper(n: f64, s: &[DVec3; 4]) -> [DVec3; 4] {
    let e = (-n).exp();
    [s[0] * e, s[2], s[1] * e, s[3]]
}

/// Read-outs for display (mm). Scaled-basis magnitudes bound each term's size on [0, 1].
#[derive(Debug, Clone, PartialEq)]
pub struct Coefficients {
    /// a_00z..a_03z of the spine, Eq. (10).
    pub spine_z: [f64; 4],
    pub a_1x_at_1_mm: f64,
    pub a_1y_at_1_mm: f64,
    pub b_1x_at_1_mm: f64,
    pub b_1y_at_1_mm: f64,
    /// Largest |scaled coefficient| over modes n ≥ 2 (≈ 0 for circles, science.md §5.6).
    pub max_higher_mode_mm: f64,
    /// Largest |scaled remainder coefficient| over all samples (≈ 0 for circles).
    pub max_remainder_mm: f64,
}

/// The analytic solution χ(u, v, w) of Eq. (7) for one set of boundary conditions.
#[derive(Debug, Clone, PartialEq)]
pub struct PdeSolution {
    conditions: [Condition; 4],
    spine: [DVec3; 4],
    modes: Vec<Mode>,
    /// Scaled remainder coefficients r(v_j) per sample, rate β = N + 1.
    remainder: Vec<[DVec3; 4]>,
    beta: f64,
}

/// χ on a u × v product grid: [`PdeSolution::point_grid`].
pub(crate) struct PointGrid {
    nv: usize,
    spine: Vec<DVec3>,
    radial: Vec<DVec3>,
}

impl PointGrid {
    /// χ(u_i, v_k, w), w clamped to [0, 1] like [`PdeSolution::point`].
    pub(crate) fn point(&self, i: usize, k: usize, w: f64) -> DVec3 {
        self.spine[i] + self.radial[i * self.nv + k] * unit(w)
    }
}

fn max_abs(c: &[DVec3; 4]) -> f64 {
    c.iter().map(|v| v.abs().max_element()).fold(0.0, f64::max)
}

/// Clamp a parameter into [0, 1]; NaN → 0, so outputs stay finite for any input.
pub(crate) fn unit(x: f64) -> f64 {
    if x.is_nan() {
        0.0
    } else {
        x.clamp(0.0, 1.0)
    }
}

/// Wrap v into [0, 2π); NaN or ±∞ → 0.
pub(crate) fn wrap_v(v: f64) -> f64 {
    if v.is_finite() {
        let w = v.rem_euclid(TAU);
        if w >= TAU {
            0.0
        } else {
            w
        }
    } else {
        0.0
    }
}

impl PdeSolution {
    /// Solve Eq. (7) for the boundary conditions with N = `modes` Fourier modes (1..=[`MAX_MODES`],
    /// and N < M/2 for M samples per curve).
    pub fn solve(bc: &BoundaryConditions, modes: usize) -> Result<Self, PdeError> {
        if modes == 0 || modes > MAX_MODES {
            return Err(PdeError::InvalidModes { modes });
        }
        let (conditions, curves) = bc.rows();
        let m = curves[0].points.len();
        for (k, c) in curves.iter().enumerate() {
            if c.points.len() != m {
                return Err(PdeError::SampleCountMismatch {
                    curve: k,
                    samples: c.points.len(),
                    expected: m,
                });
            }
            if let Some(j) = c.points.iter().position(|p| !p.is_finite()) {
                return Err(PdeError::NonFinite {
                    curve: k,
                    sample: j,
                });
            }
        }
        if m < 3 || m <= 2 * modes || m > MAX_SAMPLES {
            return Err(PdeError::InvalidSamples { samples: m, modes });
        }
        let fs: Vec<_> = curves.iter().map(|c| fourier(c, modes)).collect();

        // Spine, Eq. (10): Vandermonde rows (option A) or the option-B rows (science.md §5.3).
        let rows = conditions.map(|c| poly_row(c.u, c.order));
        let spine = Lu4::factor(rows)
            .and_then(|lu| lu.solve([0, 1, 2, 3].map(|k| fs[k].mean)))
            .ok_or(PdeError::Singular { what: "spine" })?;

        // Modes, Eq. (11)–(12), in the scaled basis (science.md §5.3).
        let mut mode_list = Vec::with_capacity(modes);
        for n in 1..=modes {
            let rows = conditions.map(|c| basis(n as f64, c.u, c.order));
            let singular = PdeError::Singular { what: "mode" };
            let lu = Lu4::factor(rows).ok_or(singular.clone())?;
            let a = lu
                .solve([0, 1, 2, 3].map(|k| fs[k].cos[n - 1]))
                .ok_or(singular.clone())?;
            let b = lu
                .solve([0, 1, 2, 3].map(|k| fs[k].sin[n - 1]))
                .ok_or(singular)?;
            mode_list.push(Mode { a, b });
        }

        let beta = (modes + 1) as f64;
        let mut sol = PdeSolution {
            conditions,
            spine,
            modes: mode_list,
            remainder: Vec::new(),
            beta,
        };

        // Remainder, Eq. (13) with β = N + 1: the residual of the truncated series at each sample.
        // The truncated series at each condition's (u_k, order_k), from its u factors (once per
        // condition) and sin nv, cos nv (once per sample): the same sums as `modes_d`.
        // M_β is the same for every sample: factored once, back-substituted M times.
        let singular = PdeError::Singular { what: "remainder" };
        let m_beta =
            Lu4::factor(conditions.map(|c| basis(beta, c.u, c.order))).ok_or(singular.clone())?;
        let spine_k = conditions.map(|c| sol.spine_d(c.u, c.order));
        let profiles_k = conditions.map(|c| sol.mode_factors(c.u, c.order));
        let mut trig = Vec::with_capacity(modes);
        let mut remainder = Vec::with_capacity(m);
        for j in 0..m {
            let v = TAU * j as f64 / m as f64;
            trig.clear();
            trig.extend((1..=modes).map(|n| (n as f64 * v).sin_cos()));
            let delta = [0, 1, 2, 3].map(|k| {
                let mut acc = DVec3::ZERO;
                for (&(a, b), &(s, c)) in profiles_k[k].iter().zip(&trig) {
                    acc += a * c + b * s;
                }
                curves[k].points[j] - spine_k[k] - acc
            });
            let r = m_beta.solve(delta).ok_or(singular.clone())?;
            remainder.push(r);
        }
        sol.remainder = remainder;
        Ok(sol)
    }

    /// Number of Fourier modes N.
    pub fn modes(&self) -> usize {
        self.modes.len()
    }

    /// Number of samples M per boundary curve.
    pub fn samples(&self) -> usize {
        self.remainder.len()
    }

    /// β = N + 1 of Eq. (13).
    pub fn beta(&self) -> f64 {
        self.beta
    }

    /// Spine coefficients a_00..a_03 (mm), Eq. (10).
    pub fn spine_coefficients(&self) -> [DVec3; 4] {
        self.spine
    }

    pub(crate) fn spine_d(&self, u: f64, order: u32) -> DVec3 {
        dot4(&poly_row(u, order), &self.spine)
    }

    /// A_0(u), Eq. (10); u is clamped to [0, 1].
    pub fn spine(&self, u: f64) -> DVec3 {
        self.spine_d(unit(u), 0)
    }

    /// Σ_n [A_n^{(order)}(u) cos nv + B_n^{(order)}(u) sin nv].
    pub(crate) fn modes_d(&self, u: f64, v: f64, order: u32) -> DVec3 {
        let mut acc = DVec3::ZERO;
        for (i, m) in self.modes.iter().enumerate() {
            let n = (i + 1) as f64;
            let phi = basis(n, u, order);
            let (s, c) = (n * v).sin_cos();
            acc += dot4(&phi, &m.a) * c + dot4(&phi, &m.b) * s;
        }
        acc
    }

    /// (A_n^{(order)}(u), B_n^{(order)}(u)) for n = 1..=N: the u factors of [`Self::modes_d`].
    fn mode_factors(&self, u: f64, order: u32) -> Vec<(DVec3, DVec3)> {
        self.modes
            .iter()
            .enumerate()
            .map(|(i, m)| {
                let phi = basis((i + 1) as f64, u, order);
                (dot4(&phi, &m.a), dot4(&phi, &m.b))
            })
            .collect()
    }

    /// ∂/∂v of the mode sum, u-derivative of order `order`.
    pub(crate) fn modes_dv(&self, u: f64, v: f64, order: u32) -> DVec3 {
        let mut acc = DVec3::ZERO;
        for (i, m) in self.modes.iter().enumerate() {
            let n = (i + 1) as f64;
            let phi = basis(n, u, order);
            let (s, c) = (n * v).sin_cos();
            acc += (dot4(&phi, &m.b) * c - dot4(&phi, &m.a) * s) * n;
        }
        acc
    }

    /// The scaled basis for β at u and its first u-derivative.
    pub(crate) fn remainder_basis(&self, u: f64) -> ([f64; 4], [f64; 4]) {
        (basis(self.beta, u, 0), basis(self.beta, u, 1))
    }

    /// The interpolated (scaled) remainder coefficients at v and their v-slope.
    pub(crate) fn remainder_at(&self, v: f64) -> ([DVec3; 4], [DVec3; 4]) {
        let m = self.remainder.len();
        if m == 0 {
            return ([DVec3::ZERO; 4], [DVec3::ZERO; 4]);
        }
        let t = wrap_v(v) / TAU * m as f64;
        let j = (t.floor() as usize).min(m - 1);
        let f = (t - j as f64).clamp(0.0, 1.0);
        let (r0, r1) = (&self.remainder[j], &self.remainder[(j + 1) % m]);
        let slope = m as f64 / TAU;
        (
            [0, 1, 2, 3].map(|i| r0[i].lerp(r1[i], f)),
            [0, 1, 2, 3].map(|i| (r1[i] - r0[i]) * slope),
        )
    }

    /// R^{(order)}(u, v), Eq. (13), and its ∂/∂v.
    pub(crate) fn remainder_d(&self, u: f64, v: f64, order: u32) -> (DVec3, DVec3) {
        let (r, dr) = self.remainder_at(v);
        let phi = basis(self.beta, u, order);
        (dot4(&phi, &r), dot4(&phi, &dr))
    }

    /// The radial part S(u, v) = Σ_n [A_n cos nv + B_n sin nv] + R at u-derivative `order`, and
    /// its ∂/∂v; χ(u, v, w) = A_0(u) + w·S(u, v).
    pub(crate) fn radial_d(&self, u: f64, v: f64, order: u32) -> (DVec3, DVec3) {
        let (r, rv) = self.remainder_d(u, v, order);
        (
            self.modes_d(u, v, order) + r,
            self.modes_dv(u, v, order) + rv,
        )
    }

    /// [`Self::point`] on the product grid `us` × `vs` (any w), for meshes: the u-only factors
    /// (spine, mode profiles, remainder basis) are evaluated once per u and the v-only ones
    /// (sin nv, cos nv, the interpolated remainder) once per v, instead of once per node. The same
    /// operations in the same order, so every point equals [`Self::point`] bit for bit (tested).
    pub(crate) fn point_grid(&self, us: &[f64], vs: &[f64]) -> PointGrid {
        let vs: Vec<f64> = vs.iter().map(|&v| wrap_v(v)).collect();
        let trig: Vec<(f64, f64)> = vs
            .iter()
            .flat_map(|&v| (1..=self.modes.len()).map(move |n| (n as f64 * v).sin_cos()))
            .collect();
        let rem: Vec<[DVec3; 4]> = vs.iter().map(|&v| self.remainder_at(v).0).collect();
        let mut spine = Vec::with_capacity(us.len());
        let mut radial = Vec::with_capacity(us.len() * vs.len());
        for &u in us {
            let u = unit(u);
            spine.push(self.spine_d(u, 0));
            let profiles = self.mode_factors(u, 0);
            let phi_beta = basis(self.beta, u, 0);
            for (k, r) in rem.iter().enumerate() {
                let mut acc = DVec3::ZERO;
                let t = &trig[k * profiles.len()..(k + 1) * profiles.len()];
                for (&(a, b), &(s, c)) in profiles.iter().zip(t) {
                    acc += a * c + b * s;
                }
                radial.push(acc + dot4(&phi_beta, r));
            }
        }
        PointGrid {
            nv: vs.len(),
            spine,
            radial,
        }
    }

    /// χ(u, v, w), Eq. (14)/(15), with the remainder multiplied by w (science.md §5.5 note) so that
    /// w = 0 is the spine and w = 1 the surface. u, w are clamped to [0, 1], v wrapped to [0, 2π).
    pub fn point(&self, u: f64, v: f64, w: f64) -> DVec3 {
        let (u, v, w) = (unit(u), wrap_v(v), unit(w));
        let (s, _) = self.radial_d(u, v, 0);
        self.spine_d(u, 0) + s * w
    }

    /// ∂χ/∂u (u, v, w) = A_0'(u) + w·S_u(u, v), for option-B checks and normals; clamped like
    /// [`Self::point`].
    pub fn derivative_u(&self, u: f64, v: f64, w: f64) -> DVec3 {
        let (u, v, w) = (unit(u), wrap_v(v), unit(w));
        let (su, _) = self.radial_d(u, v, 1);
        self.spine_d(u, 1) + su * w
    }

    /// A_n^{(order)}(u) and B_n^{(order)}(u) for mode n (1..=N), order 0..=4 derivatives in u,
    /// from the closed form. `None` for n outside 1..=N.
    pub fn mode_profile(&self, n: usize, u: f64, order: u32) -> Option<(DVec3, DVec3)> {
        let m = self.modes.get(n.checked_sub(1)?)?;
        let phi = basis(n as f64, u, order.min(4));
        Some((dot4(&phi, &m.a), dot4(&phi, &m.b)))
    }

    /// Mode n's coefficients in the paper's ordering and in the stored scaled basis.
    pub fn mode_coefficients(&self, n: usize) -> Option<ModeCoefficients> {
        let m = self.modes.get(n.checked_sub(1)?)?;
        let nf = n as f64;
        Some(ModeCoefficients {
            n,
            a_paper_mm: to_paper(nf, &m.a),
            b_paper_mm: to_paper(nf, &m.b),
            a_scaled_mm: m.a,
            b_scaled_mm: m.b,
        })
    }

    /// Height from the spine, Eq. (25) general form: A_0z(1) − A_0z(0) = a_01z + a_02z + a_03z.
    pub fn height_mm(&self) -> f64 {
        self.spine[1].z + self.spine[2].z + self.spine[3].z
    }

    /// A_1(1) and B_1(1) (mm).
    fn first_mode_at_1(&self) -> (DVec3, DVec3) {
        self.mode_profile(1, 1.0, 0)
            .unwrap_or((DVec3::ZERO, DVec3::ZERO))
    }

    /// Contact radius, Eq. (26): √(A_1x(1)² + A_1y(1)²).
    pub fn contact_radius_mm(&self) -> f64 {
        let (a1, _) = self.first_mode_at_1();
        a1.x.hypot(a1.y)
    }

    /// Coefficient read-outs for display.
    pub fn coefficients(&self) -> Coefficients {
        let (a1, b1) = self.first_mode_at_1();
        let max_higher_mode_mm = self
            .modes
            .iter()
            .skip(1)
            .map(|m| max_abs(&m.a).max(max_abs(&m.b)))
            .fold(0.0, f64::max);
        let max_remainder_mm = self.remainder.iter().map(max_abs).fold(0.0, f64::max);
        Coefficients {
            spine_z: self.spine.map(|c| c.z),
            a_1x_at_1_mm: a1.x,
            a_1y_at_1_mm: a1.y,
            b_1x_at_1_mm: b1.x,
            b_1y_at_1_mm: b1.y,
            max_higher_mode_mm,
            max_remainder_mm,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::pde::boundary::fig3_rectangles;

    #[test]
    fn lu4_factored_once_solves_every_right_hand_side() {
        // M_β of option A (rows φ(u_k), β = 6) and of option B (values and derivatives).
        for rows in [
            [0.0, 1.0 / 3.0, 2.0 / 3.0, 1.0].map(|u| basis(6.0, u, 0)),
            [(0.0, 0), (1.0, 0), (0.0, 1), (1.0, 1)].map(|(u, k)| basis(3.0, u, k)),
        ] {
            let lu = Lu4::factor(rows).expect("regular");
            for j in 0..5 {
                let rhs =
                    [0, 1, 2, 3].map(|k| DVec3::new(k as f64 - j as f64, 0.5 * j as f64, 1e3));
                let x = lu.solve(rhs).unwrap();
                for k in 0..4 {
                    let mx = dot4(&rows[k], &x);
                    assert!(
                        (mx - rhs[k]).abs().max_element() < 1e-9,
                        "{mx} vs {}",
                        rhs[k]
                    );
                }
            }
        }
        let mut singular = [[1.0, 2.0, 3.0, 4.0]; 4];
        singular[1] = [0.0, 1.0, 0.0, 1.0];
        assert!(Lu4::factor(singular).is_none());
        assert!(Lu4::factor([[0.0; 4]; 4]).is_none());
    }

    #[test]
    fn point_grid_equals_point_bit_for_bit() {
        // Rectangles: five modes and a non-zero remainder; v past 2π and u, w outside [0, 1] too.
        let sol = PdeSolution::solve(&BoundaryConditions::FourCurves(fig3_rectangles(64)), 5)
            .expect("solves");
        let us: Vec<f64> = (0..=13).map(|i| i as f64 / 12.0 - 0.01).collect();
        let vs: Vec<f64> = (0..=17)
            .map(|k| 0.5 * std::f64::consts::PI + k as f64 * 1.5 * std::f64::consts::PI / 16.0)
            .collect();
        let grid = sol.point_grid(&us, &vs);
        for (i, &u) in us.iter().enumerate() {
            for (k, &v) in vs.iter().enumerate() {
                for w in [-0.5, 0.0, 0.3, 1.0, 1.5] {
                    assert_eq!(grid.point(i, k, w), sol.point(u, v, w), "u {u} v {v} w {w}");
                }
            }
        }
    }
}
