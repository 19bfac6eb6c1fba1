//! The stress fields of `contact::stress` against references computed here, independently:
//!
//! - the disc under two opposite arcs of uniform radial pressure against the Hondros (1959) series,
//!   derived below from Michell's solution and summed directly, and against the published closed
//!   forms on the two diameters (Hondros 1959; Wei & Chau 2013); its centre value against the
//!   series and Fell & Newton's 2F/(πDt); the force carried across each diameter; symmetry;
//!   the boundary tractions; equilibrium and compatibility by finite differences;
//! - the Hertz subsurface field against Huber's (1904) closed form as Johnson (Contact Mechanics,
//!   1985) writes it, its limits on the axis (Johnson eq. 3.45) and at the surface (eq. 3.41),
//!   equilibrium and compatibility by finite differences, and the maximum shear against a dense
//!   search of the axis formulas and the published 0.31 p0 at 0.48 a.
//!
//! Units: lengths in R (disc) or a (Hertz), stresses in p (disc) or p0 (Hertz), tension positive.

use proptest::prelude::*;
mod common;

use common::gauss_legendre;
use std::f64::consts::PI;
use tablet_crushing_lab::contact::stress::{
    arc_half_angle_rad, arc_pressure_mpa, disc_centre_tension_mpa, disc_stress, hertz_max_shear,
    hertz_peak_pressure_mpa, hertz_stress, DiscStress, HertzStress,
};

const ALPHAS_DEG: [f64; 3] = [5.0, 10.0, 20.0];
const NUS: [f64; 3] = [0.2, 0.3, 0.4];

// ---------------------------------------------------------------------------------------------
// Disc references
// ---------------------------------------------------------------------------------------------

/// The Hondros (1959) series, derived here from Michell's solution (Timoshenko & Goodier, Theory of
/// Elasticity, ch. 4: Airy functions in polar coordinates).
///
/// With θ measured counterclockwise from the load axis (+y), the boundary pressure is even and
/// π-periodic: σ_rr(1, θ) = −2α/π − (2/π) Σ_{n≥1} sin(2nα)/n · cos 2nθ, σ_rθ(1, θ) = 0. For each
/// k = 2n the Airy terms A r^k cos kθ + B r^(k+2) cos kθ give σ_rθ(1) = k[(k−1)A + (k+1)B] sin kθ
/// (zero: A = −B(k+1)/(k−1)) and σ_rr(1) = 2(k+1)B cos kθ, so that, with ρ = r/R,
///   σ_rr = −(2/π)[α + Σ (1 − (1 − 1/n)ρ²) ρ^(2n−2) sin 2nα cos 2nθ]
///   σ_θθ = −(2/π)[α − Σ (1 − (1 + 1/n)ρ²) ρ^(2n−2) sin 2nα cos 2nθ]
///   σ_rθ =  (2/π) Σ (1 − ρ²) ρ^(2n−2) sin 2nα sin 2nθ,
/// Hondros's series as Wei & Chau (2013) and Fairhurst (1964) quote it. Summed until ρ^(2n) is
/// below 1e−18, then rotated to x (across the load axis) and y (along it). Units of p.
fn hondros(x: f64, y: f64, alpha: f64) -> [f64; 3] {
    let rho2 = x * x + y * y;
    let phi = y.atan2(x); // from +x, counterclockwise
    let theta = phi - PI / 2.0; // from the load axis
    let terms = if rho2 < 1e-300 {
        1
    } else {
        2 + (41.5 / -rho2.ln()).ceil() as usize
    };
    let (mut sum_r, mut sum_t, mut sum_s) = (0.0, 0.0, 0.0);
    let mut power = 1.0; // ρ^(2n−2)
    for n in 1..=terms {
        let nf = n as f64;
        let s2na = (2.0 * nf * alpha).sin();
        let (s2nt, c2nt) = (2.0 * nf * theta).sin_cos();
        sum_r += (1.0 - (1.0 - 1.0 / nf) * rho2) * power * s2na * c2nt;
        sum_t += (1.0 - (1.0 + 1.0 / nf) * rho2) * power * s2na * c2nt;
        sum_s += (1.0 - rho2) * power * s2na * s2nt;
        power *= rho2;
    }
    let s_rr = -(2.0 / PI) * (alpha + sum_r);
    let s_tt = -(2.0 / PI) * (alpha - sum_t);
    let s_rt = (2.0 / PI) * sum_s;
    let (s, c) = phi.sin_cos();
    [
        s_rr * c * c + s_tt * s * s - 2.0 * s_rt * s * c,
        s_rr * s * s + s_tt * c * c + 2.0 * s_rt * s * c,
        (s_rr - s_tt) * s * c + s_rt * (c * c - s * s),
    ]
}

/// The closed forms on the loaded diameter x = 0 (Hondros 1959; Wei & Chau 2013): (σ_x, σ_y).
/// They agree with `hondros` above to 1e−12 (checked below): no sign or form needed correcting.
fn loaded_diameter(rho: f64, alpha: f64) -> (f64, f64) {
    let r2 = rho * rho;
    let a = (1.0 - r2) * (2.0 * alpha).sin() / (1.0 - 2.0 * r2 * (2.0 * alpha).cos() + r2 * r2);
    let b = ((1.0 + r2) / (1.0 - r2) * alpha.tan()).atan();
    ((2.0 / PI) * (a - b), -(2.0 / PI) * (a + b))
}

/// The closed forms on the horizontal diameter y = 0 (Hondros 1959; Wei & Chau 2013): (σ_x, σ_y).
fn horizontal_diameter(rho: f64, alpha: f64) -> (f64, f64) {
    let r2 = rho * rho;
    let a = (1.0 - r2) * (2.0 * alpha).sin() / (1.0 + 2.0 * r2 * (2.0 * alpha).cos() + r2 * r2);
    let b = ((1.0 - r2) / (1.0 + r2) * alpha.tan()).atan();
    ((2.0 / PI) * (a - b), -(2.0 / PI) * (a + b))
}

fn disc(x: f64, y: f64, alpha: f64) -> [f64; 3] {
    let DiscStress {
        sigma_x,
        sigma_y,
        tau_xy,
    } = disc_stress(x, y, alpha);
    [sigma_x, sigma_y, tau_xy]
}

/// Interior points with ρ ≤ 0.9, at angles that are not all on a symmetry line.
fn interior_points() -> Vec<(f64, f64)> {
    let mut points = vec![(0.0, 0.0)];
    for &rho in &[0.1, 0.3, 0.5, 0.7, 0.8, 0.85, 0.9] {
        for k in 0..24 {
            let phi = (k as f64 * 15.0 + 7.0).to_radians();
            points.push((rho * phi.cos(), rho * phi.sin()));
        }
    }
    points
}

/// ∫_a^b f by composite Gauss–Legendre (`panels` panels of 20 nodes).
fn integrate(f: impl Fn(f64) -> f64, a: f64, b: f64, panels: usize) -> f64 {
    let gl = gauss_legendre(20);
    let h = (b - a) / panels as f64;
    (0..panels)
        .map(|i| {
            let mid = a + (i as f64 + 0.5) * h;
            gl.iter()
                .map(|&(x, w)| w * f(mid + 0.5 * h * x))
                .sum::<f64>()
                * 0.5
                * h
        })
        .sum()
}

/// The first derivative by the fourth-order central difference.
fn d1(f: impl Fn(f64) -> f64, x: f64, h: f64) -> f64 {
    (f(x - 2.0 * h) - 8.0 * f(x - h) + 8.0 * f(x + h) - f(x + 2.0 * h)) / (12.0 * h)
}

/// The second derivative by the fourth-order central difference.
fn d2(f: impl Fn(f64) -> f64, x: f64, h: f64) -> f64 {
    (-f(x - 2.0 * h) + 16.0 * f(x - h) - 30.0 * f(x) + 16.0 * f(x + h) - f(x + 2.0 * h))
        / (12.0 * h * h)
}

// ---------------------------------------------------------------------------------------------
// Disc tests
// ---------------------------------------------------------------------------------------------

/// Hondros (1959) / Wei & Chau (2013): the series above and the published closed forms agree on
/// both diameters (a check of the reference), and the module's field matches both there.
#[test]
fn disc_matches_hondros_closed_forms_on_both_diameters() {
    for &deg in &ALPHAS_DEG {
        let alpha = deg.to_radians();
        for i in 0..=19 {
            let rho = i as f64 * 0.05; // up to 0.95
            for sign in [1.0, -1.0] {
                let (sx, sy) = loaded_diameter(rho, alpha);
                let series = hondros(0.0, sign * rho, alpha);
                assert!(
                    (series[0] - sx).abs() < 1e-12 && (series[1] - sy).abs() < 1e-12,
                    "reference: loaded diameter, α = {deg}°, ρ = {rho}: series {series:?}, closed ({sx}, {sy})"
                );
                let m = disc(0.0, sign * rho, alpha);
                assert!(
                    (m[0] - sx).abs() < 1e-9 && (m[1] - sy).abs() < 1e-9 && m[2].abs() < 1e-9,
                    "loaded diameter, α = {deg}°, y = {}: module {m:?}, Hondros ({sx}, {sy}, 0)",
                    sign * rho
                );

                let (sx, sy) = horizontal_diameter(rho, alpha);
                let series = hondros(sign * rho, 0.0, alpha);
                assert!(
                    (series[0] - sx).abs() < 1e-12 && (series[1] - sy).abs() < 1e-12,
                    "reference: horizontal diameter, α = {deg}°, ρ = {rho}: series {series:?}, closed ({sx}, {sy})"
                );
                let m = disc(sign * rho, 0.0, alpha);
                assert!(
                    (m[0] - sx).abs() < 1e-9 && (m[1] - sy).abs() < 1e-9 && m[2].abs() < 1e-9,
                    "horizontal diameter, α = {deg}°, x = {}: module {m:?}, Hondros ({sx}, {sy}, 0)",
                    sign * rho
                );
            }
        }
    }
}

/// Hondros (1959), the series derived above from Michell's solution: the whole field at interior
/// points off the diameters (ρ ≤ 0.9), for α = 5°, 10°, 20°.
#[test]
fn disc_matches_hondros_series_inside() {
    for &deg in &ALPHAS_DEG {
        let alpha = deg.to_radians();
        for (x, y) in interior_points() {
            let m = disc(x, y, alpha);
            let h = hondros(x, y, alpha);
            for k in 0..3 {
                assert!(
                    (m[k] - h[k]).abs() < 1e-9,
                    "α = {deg}°, (x, y) = ({x:.4}, {y:.4}): module {m:?}, series {h:?}"
                );
            }
        }
    }
}

/// Hondros (1959) at ρ = 0: σ_x(0) = (2p/π)(sin 2α − α), with p = F/(2Rt sin α) from the arcs'
/// resultant; Fell & Newton (1970): 2F/(πDt) as α → 0, the relative difference −(7/6)α² + O(α⁴)
/// (from the Taylor series of (sin 2α − α)/sin α = 1 − 7α²/6 + …).
#[test]
fn disc_centre_tension_is_hondros_and_tends_to_fell_newton() {
    let (force, radius, thickness) = (123.0, 5.0, 3.2);
    for &deg in &[1.0f64, 5.0, 10.0, 20.0, 30.0] {
        let alpha: f64 = deg.to_radians();
        let p = force / (2.0 * radius * thickness * alpha.sin());
        let expected = p * hondros(0.0, 0.0, alpha)[0];
        let got = disc_centre_tension_mpa(force, radius, thickness, alpha);
        assert!(
            ((got - expected) / expected).abs() < 1e-12,
            "α = {deg}°: module {got} MPa, Hondros {expected} MPa"
        );
        // The field's own centre value agrees (units of p).
        let m = disc(0.0, 0.0, alpha);
        let centre = [
            (2.0 / PI) * ((2.0 * alpha).sin() - alpha),
            -(2.0 / PI) * ((2.0 * alpha).sin() + alpha),
        ];
        assert!(
            (m[0] - centre[0]).abs() < 1e-12 && (m[1] - centre[1]).abs() < 1e-12,
            "α = {deg}°: disc_stress(0, 0) = {m:?}, Hondros {centre:?}"
        );
    }
    let fell_newton = 2.0 * force / (PI * 2.0 * radius * thickness);
    let mut previous: Option<f64> = None;
    for &alpha in &[0.04, 0.02, 0.01, 0.005, 0.0025] {
        let rel = disc_centre_tension_mpa(force, radius, thickness, alpha) / fell_newton - 1.0;
        assert!(
            (rel / (alpha * alpha) + 7.0 / 6.0).abs() < 2e-3,
            "α = {alpha}: relative difference {rel:e}, expected ≈ {:e}",
            -7.0 / 6.0 * alpha * alpha
        );
        if let Some(prev) = previous {
            // Halving α quarters the difference.
            assert!(
                (prev / rel - 4.0).abs() < 1e-2,
                "α = {alpha}: ratio {}",
                prev / rel
            );
        }
        previous = Some(rel);
    }
}

/// α = asin(b/R) (the chord of half-width b); p = F/(2Rt sin α) is the pressure whose resultant
/// ∫_{−α}^{α} p cos θ R t dθ (integrated here numerically) is F.
#[test]
fn arc_angle_and_pressure_resolve_to_the_applied_force() {
    for &(b, radius) in &[(0.05, 5.0), (0.5, 5.0), (1.7, 4.0), (2.5, 5.0)] {
        let alpha = arc_half_angle_rad(b, radius);
        assert!(
            (radius * alpha.sin() - b).abs() < 1e-12 * radius && alpha > 0.0 && alpha < PI / 2.0,
            "b = {b}, R = {radius}: α = {alpha}"
        );
        for &(force, thickness) in &[(10.0, 2.0), (250.0, 4.5)] {
            let p = arc_pressure_mpa(force, radius, thickness, alpha);
            let resultant = integrate(|t| p * t.cos() * radius * thickness, -alpha, alpha, 4);
            assert!(
                ((resultant - force) / force).abs() < 1e-12,
                "b = {b}, R = {radius}, F = {force}: p = {p} MPa resolves to {resultant} N"
            );
        }
    }
}

/// Statics of the half disc (free body above y = 0, beside x = 0): ∫σ_y dx over the horizontal
/// diameter is −2 sin α (times pRt: −F), and ∫σ_x dy over the loaded diameter is −2(1 − cos α)
/// (the arcs' horizontal thrust on a half), both in units of pR.
#[test]
fn disc_diameters_carry_the_arcs_resultants() {
    for &deg in &ALPHAS_DEG {
        let alpha: f64 = deg.to_radians();
        let sy = integrate(|x| disc(x, 0.0, alpha)[1], -1.0, 1.0, 16);
        assert!(
            (sy + 2.0 * alpha.sin()).abs() < 1e-10,
            "α = {deg}°: ∫σ_y dx = {sy}, expected {}",
            -2.0 * alpha.sin()
        );
        let sx = integrate(|y| disc(0.0, y, alpha)[0], -1.0, 1.0, 16);
        assert!(
            (sx + 2.0 * (1.0 - alpha.cos())).abs() < 1e-10,
            "α = {deg}°: ∫σ_x dy = {sx}, expected {}",
            -2.0 * (1.0 - alpha.cos())
        );
        // In force units: R t p ∫σ_y dx = −F.
        let (force, radius, thickness) = (80.0, 6.0, 2.5);
        let p = force / (2.0 * radius * thickness * alpha.sin());
        let resultant = p * radius * thickness * sy;
        assert!(
            ((resultant + force) / force).abs() < 1e-9,
            "α = {deg}°: {resultant} N"
        );
    }
}

/// Boundary conditions of the problem (Hondros 1959): at ρ = 0.999, away from the arc ends,
/// σ_rr ≈ −p on the arcs and ≈ 0 off them, and σ_rθ ≈ 0 everywhere.
#[test]
fn disc_boundary_traction_is_the_arc_pressure_and_free_elsewhere() {
    let rho = 0.999;
    for &deg in &ALPHAS_DEG {
        let alpha: f64 = deg.to_radians();
        // θ from the load axis (+y); the arcs are |θ| < α and |θ − π| < α.
        let mut angles: Vec<(f64, f64)> = vec![];
        for f in [-0.5, 0.0, 0.5] {
            angles.push((f * alpha, -1.0));
            angles.push((PI + f * alpha, -1.0));
        }
        let off_start = alpha + 0.1;
        let off_end = PI - alpha - 0.1;
        for k in 0..=8 {
            let t = off_start + (off_end - off_start) * k as f64 / 8.0;
            angles.push((t, 0.0));
            angles.push((-t, 0.0));
        }
        for (theta, expected) in angles {
            let phi = theta + PI / 2.0;
            let (s, c) = phi.sin_cos();
            let [sx, sy, txy] = disc(rho * c, rho * s, alpha);
            let s_rr = sx * c * c + sy * s * s + 2.0 * txy * s * c;
            let s_rt = (sy - sx) * s * c + txy * (c * c - s * s);
            assert!(
                (s_rr - expected).abs() < 2e-3 && s_rt.abs() < 2e-3,
                "α = {deg}°, θ = {:.1}° from the load axis: σ_rr = {s_rr}, σ_rθ = {s_rt}, expected ({expected}, 0)",
                theta.to_degrees()
            );
        }
    }
}

/// Equilibrium without body force, ∂σ_x/∂x + ∂τ_xy/∂y = 0 and ∂τ_xy/∂x + ∂σ_y/∂y = 0, and
/// plane-stress compatibility (Beltrami–Michell), ∇²(σ_x + σ_y) = 0, by finite differences.
#[test]
fn disc_field_is_in_equilibrium_and_compatible() {
    let h = 1e-3;
    for &deg in &ALPHAS_DEG {
        let alpha = deg.to_radians();
        let mut worst = (0.0f64, 0.0f64);
        for (x, y) in interior_points() {
            let fx = d1(|s| disc(s, y, alpha)[0], x, h) + d1(|s| disc(x, s, alpha)[2], y, h);
            let fy = d1(|s| disc(s, y, alpha)[2], x, h) + d1(|s| disc(x, s, alpha)[1], y, h);
            let eq = (fx * fx + fy * fy).sqrt();
            // A scale for the terms, so the check is not satisfied by a field that is zero.
            let scale =
                d1(|s| disc(s, y, alpha)[0], x, h).abs() + d1(|s| disc(x, s, alpha)[1], y, h).abs();
            worst.0 = worst.0.max(eq);
            assert!(
                eq < 1e-6,
                "α = {deg}°, ({x:.4}, {y:.4}): equilibrium residual ({fx:e}, {fy:e}), terms ≈ {scale}"
            );
            if x * x + y * y <= 0.7 * 0.7 + 1e-12 {
                let trace = |a: f64, b: f64| {
                    let m = disc(a, b, alpha);
                    m[0] + m[1]
                };
                let lap = d2(|s| trace(s, y), x, h) + d2(|s| trace(x, s), y, h);
                worst.1 = worst.1.max(lap.abs());
                assert!(
                    lap.abs() < 1e-7,
                    "α = {deg}°, ({x:.4}, {y:.4}): ∇²(σ_x + σ_y) = {lap:e}"
                );
            }
        }
        assert!(worst.0.is_finite() && worst.1.is_finite());
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    /// The problem's symmetry about both axes: σ_x, σ_y even in x and in y, τ_xy odd in each.
    #[test]
    fn disc_field_is_symmetric_about_both_axes(rho in 0.0..0.98f64, phi in 0.0..(PI / 2.0),
                                               deg in 1.0..35.0f64) {
        let alpha = deg.to_radians();
        let (x, y) = (rho * phi.cos(), rho * phi.sin());
        let m = disc(x, y, alpha);
        let tol = 1e-10 * (1.0 + m[0].abs() + m[1].abs() + m[2].abs());
        for (sx, sy, mirror) in [(-1.0, 1.0, disc(-x, y, alpha)), (1.0, -1.0, disc(x, -y, alpha)),
                                 (-1.0, -1.0, disc(-x, -y, alpha))] {
            prop_assert!((mirror[0] - m[0]).abs() < tol, "σ_x {:?} vs {:?}", mirror, m);
            prop_assert!((mirror[1] - m[1]).abs() < tol, "σ_y {:?} vs {:?}", mirror, m);
            prop_assert!((mirror[2] - sx * sy * m[2]).abs() < tol, "τ_xy {:?} vs {:?}", mirror, m);
        }
    }

    /// Hondros's series (above) at random interior points and arcs.
    #[test]
    fn disc_matches_hondros_series_at_random_points(rho in 0.0..0.9f64, phi in 0.0..(2.0 * PI),
                                                    deg in 1.0..35.0f64) {
        let alpha = deg.to_radians();
        let (x, y) = (rho * phi.cos(), rho * phi.sin());
        let m = disc(x, y, alpha);
        let h = hondros(x, y, alpha);
        for k in 0..3 {
            prop_assert!((m[k] - h[k]).abs() < 1e-9, "module {:?}, series {:?}", m, h);
        }
    }
}

// ---------------------------------------------------------------------------------------------
// Hertz references (a = 1, p0 = 1)
// ---------------------------------------------------------------------------------------------

/// Huber (1904) as Johnson (1985) eq. 3.44 writes it, with u the positive root of
/// r²/(1 + u) + z²/u = 1: u = ½{(r² + z² − 1) + [(r² + z² − 1)² + 4z²]^½}. Valid for r ≥ 0,
/// z > 0, and computed without cancellation near the surface and the axis: u by the root of the
/// quadratic that does not cancel, and the (1 − (z/√u)³)/r² of σ_r and σ_θ through
/// w = u − z², the positive root of w² + (1 + z² − r²)w − z²r² = 0, so that
/// 1 − q² = w/u and 1 − q³ = (1 − q²)(1 + q + q²)/(1 + q) with q = z/√u.
/// The σ_θ bracket's sign was fixed here against the axis (3.45) and surface (3.41) limits,
/// which `hertz_reference_is_consistent` checks. τ_rz is in the frame with z the depth (the
/// equilibrium check there fixes its sign). Returns [σ_r, σ_θ, σ_z, τ_rz].
fn huber(r: f64, z: f64, nu: f64) -> [f64; 4] {
    let c = r * r + z * z - 1.0;
    let s = (c * c + 4.0 * z * z).sqrt();
    let u = if c >= 0.0 {
        0.5 * (c + s)
    } else {
        2.0 * z * z / (s - c)
    };
    // w / r² = (u − z²)/r².
    let b = 1.0 + z * z - r * r;
    let d = (b * b + 4.0 * z * z * r * r).sqrt();
    let w_over_r2 = if b > 0.0 {
        2.0 * z * z / (b + d)
    } else {
        0.5 * (d - b) / (r * r)
    };
    let su = u.sqrt();
    let q = z / su;
    let q3 = q * q * q;
    let one_minus_q3_over_r2 = w_over_r2 / u * (1.0 + q + q * q) / (1.0 + q);
    let common = u * (1.0 - nu) / (1.0 + u);
    let at = (1.0 + nu) * su * (1.0 / su).atan();
    let radial = (1.0 - 2.0 * nu) / 3.0 * one_minus_q3_over_r2;
    let sigma_z = -q3 * u / (u * u + z * z);
    [
        radial + q3 * u / (u * u + z * z) + q * (common + at - 2.0),
        -radial - q * (2.0 * nu + common - at),
        sigma_z,
        -r * z * z * su / ((u * u + z * z) * (1.0 + u)),
    ]
}

/// Johnson (1985) eq. 3.45, on the axis r = 0: (σ_r = σ_θ, σ_z).
fn hertz_axis(z: f64, nu: f64) -> (f64, f64) {
    let atan = if z == 0.0 { 0.0 } else { z * (1.0 / z).atan() };
    (
        -(1.0 + nu) * (1.0 - atan) + 0.5 / (1.0 + z * z),
        -1.0 / (1.0 + z * z),
    )
}

/// Johnson (1985) eq. 3.41, at the surface z = 0: (σ_r, σ_θ, σ_z), inside (r < 1) and outside.
fn hertz_surface(r: f64, nu: f64) -> (f64, f64, f64) {
    let k = (1.0 - 2.0 * nu) / 3.0;
    if r < 1.0 {
        let w = (1.0 - r * r).sqrt();
        let edge = if r == 0.0 {
            1.5
        } else {
            (1.0 - w * w * w) / (r * r)
        };
        (k * edge - w, -k * edge - 2.0 * nu * w, -w)
    } else {
        (k / (r * r), -k / (r * r), 0.0)
    }
}

/// Half the spread of the principal stresses: the r–z block's eigenvalues and σ_θ.
fn max_shear_of(s: [f64; 4]) -> f64 {
    let mean = 0.5 * (s[0] + s[2]);
    let radius = (0.25 * (s[0] - s[2]).powi(2) + s[3] * s[3]).sqrt();
    let p = [mean + radius, mean - radius, s[1]];
    let hi = p.iter().cloned().fold(f64::MIN, f64::max);
    let lo = p.iter().cloned().fold(f64::MAX, f64::min);
    0.5 * (hi - lo)
}

fn hertz(r: f64, z: f64, nu: f64) -> [f64; 4] {
    let HertzStress {
        sigma_r,
        sigma_theta,
        sigma_z,
        tau_rz,
    } = hertz_stress(r, z, nu);
    [sigma_r, sigma_theta, sigma_z, tau_rz]
}

/// Residuals of the axisymmetric equilibrium equations with z the depth (Timoshenko & Goodier,
/// Theory of Elasticity): ∂σ_r/∂r + ∂τ_rz/∂z + (σ_r − σ_θ)/r and ∂τ_rz/∂r + ∂σ_z/∂z + τ_rz/r, for τ_rz taken
/// with the sign `tau_sign`.
fn hertz_equilibrium(f: impl Fn(f64, f64) -> [f64; 4], r: f64, z: f64, tau_sign: f64) -> [f64; 2] {
    let h = 1e-4;
    let s = f(r, z);
    let dsr_dr = d1(|t| f(t, z)[0], r, h);
    let dtrz_dz = tau_sign * d1(|t| f(r, t)[3], z, h);
    let dtrz_dr = tau_sign * d1(|t| f(t, z)[3], r, h);
    let dsz_dz = d1(|t| f(r, t)[2], z, h);
    [
        dsr_dr + dtrz_dz + (s[0] - s[1]) / r,
        dtrz_dr + dsz_dz + tau_sign * s[3] / r,
    ]
}

/// ∇² of the first invariant in axisymmetry, f_rr + f_r/r + f_zz (zero: Beltrami–Michell).
fn hertz_trace_laplacian(f: impl Fn(f64, f64) -> [f64; 4], r: f64, z: f64) -> f64 {
    let h = 1e-3;
    let tr = |a: f64, b: f64| {
        let s = f(a, b);
        s[0] + s[1] + s[2]
    };
    d2(|t| tr(t, z), r, h) + d1(|t| tr(t, z), r, h) / r + d2(|t| tr(r, t), z, h)
}

fn hertz_interior_points() -> Vec<(f64, f64)> {
    let mut points = vec![];
    for &r in &[0.1, 0.3, 0.5, 0.8, 0.95, 1.05, 1.3, 2.0, 3.0] {
        for &z in &[0.05, 0.2, 0.48, 0.8, 1.5, 3.0] {
            points.push((r, z));
        }
    }
    points
}

/// The depth and value of the largest |σ_z − σ_r|/2 on the axis (Johnson eq. 3.45), by a dense
/// grid (step 1e−4 on [0, 3]) refined by golden section.
fn axis_max_shear(nu: f64) -> (f64, f64) {
    let tau = |z: f64| {
        let (sr, sz) = hertz_axis(z, nu);
        0.5 * (sr - sz).abs()
    };
    let step = 1e-4;
    let best = (0..=30_000)
        .map(|i| i as f64 * step)
        .max_by(|a, b| tau(*a).total_cmp(&tau(*b)))
        .unwrap();
    let (mut lo, mut hi) = ((best - step).max(0.0), best + step);
    let g = (5f64.sqrt() - 1.0) / 2.0;
    for _ in 0..100 {
        let m1 = hi - g * (hi - lo);
        let m2 = lo + g * (hi - lo);
        if tau(m1) < tau(m2) {
            lo = m1;
        } else {
            hi = m2;
        }
    }
    let z = 0.5 * (lo + hi);
    (tau(z), z)
}

// ---------------------------------------------------------------------------------------------
// Hertz tests
// ---------------------------------------------------------------------------------------------

/// The reference itself: Johnson's eq. 3.44 (as written in `huber`) tends to eq. 3.45 on the axis
/// and eq. 3.41 at the surface, and is in equilibrium with z the depth.
#[test]
fn hertz_reference_is_consistent() {
    for &nu in &NUS {
        for &z in &[0.05, 0.3, 0.48, 1.0, 2.5] {
            let s = huber(1e-4, z, nu);
            let (sr, sz) = hertz_axis(z, nu);
            assert!(
                (s[0] - sr).abs() < 1e-6 && (s[1] - sr).abs() < 1e-6 && (s[2] - sz).abs() < 1e-6,
                "ν = {nu}, z = {z}: {s:?} vs axis ({sr}, {sz})"
            );
        }
        for &z in &[1e-9, 0.3, 2.5] {
            // The stable form holds onto the axis itself.
            for &r in &[0.0, 1e-12, 1e-7] {
                let s = huber(r, z, nu);
                let (sr, sz) = hertz_axis(z, nu);
                assert!(
                    (s[0] - sr).abs() < 1e-12
                        && (s[1] - sr).abs() < 1e-12
                        && (s[2] - sz).abs() < 1e-12,
                    "ν = {nu}, r = {r}, z = {z}: {s:?} vs axis ({sr}, {sz})"
                );
            }
        }
        for &r in &[0.05, 0.2, 0.5, 0.8, 1.2, 2.0] {
            let s = huber(r, 1e-9, nu);
            let (sr, st, sz) = hertz_surface(r, nu);
            assert!(
                (s[0] - sr).abs() < 1e-6 && (s[1] - st).abs() < 1e-6 && (s[2] - sz).abs() < 1e-6,
                "ν = {nu}, r = {r}: {s:?} vs surface ({sr}, {st}, {sz})"
            );
        }
        for (r, z) in hertz_interior_points() {
            let e = hertz_equilibrium(|a, b| huber(a, b, nu), r, z, 1.0);
            assert!(
                e[0].hypot(e[1]) < 1e-8,
                "ν = {nu}, ({r}, {z}): reference residual {e:?}"
            );
            let lap = hertz_trace_laplacian(|a, b| huber(a, b, nu), r, z);
            assert!(lap.abs() < 1e-6, "ν = {nu}, ({r}, {z}): ∇²I₁ = {lap:e}");
        }
    }
}

/// Johnson (1985) eq. 3.45: on the axis σ_z = −1/(1 + z²), σ_r = σ_θ = −(1 + ν)(1 − z atan(1/z))
/// + 1/(2(1 + z²)), τ_rz = 0; at r = 0 exactly and at r = 1e−9.
#[test]
fn hertz_axis_matches_johnson_3_45() {
    for &nu in &[0.2, 0.3, 0.4, 0.5] {
        for &z in &[0.01, 0.1, 0.3, 0.48, 0.7, 1.0, 2.0, 5.0, 20.0] {
            let (sr, sz) = hertz_axis(z, nu);
            for &r in &[0.0, 1e-9] {
                let m = hertz(r, z, nu);
                assert!(
                    (m[0] - sr).abs() < 1e-9
                        && (m[1] - sr).abs() < 1e-9
                        && (m[2] - sz).abs() < 1e-9
                        && m[3].abs() < 1e-9,
                    "ν = {nu}, r = {r}, z = {z}: module {m:?}, Johnson ({sr}, {sr}, {sz}, 0)"
                );
            }
        }
    }
}

/// Johnson (1985) eq. 3.41: at the surface inside the contact σ_z = −√(1 − r²),
/// σ_r = (1 − 2ν)/(3r²)(1 − (1 − r²)^{3/2}) − √(1 − r²), σ_θ = −(1 − 2ν)/(3r²)(1 − (1 − r²)^{3/2})
/// − 2ν√(1 − r²); outside σ_r = −σ_θ = (1 − 2ν)/(3r²), σ_z = 0; τ_rz = 0 throughout.
#[test]
fn hertz_surface_matches_johnson_3_41() {
    for &nu in &[0.2, 0.3, 0.4, 0.5] {
        for &r in &[0.0, 0.1, 0.3, 0.5, 0.7, 0.9, 0.99, 1.01, 1.2, 1.5, 2.0, 5.0] {
            let (sr, st, sz) = hertz_surface(r, nu);
            let m = hertz(r, 0.0, nu);
            assert!(
                (m[0] - sr).abs() < 1e-9
                    && (m[1] - st).abs() < 1e-9
                    && (m[2] - sz).abs() < 1e-9
                    && m[3].abs() < 1e-9,
                "ν = {nu}, r = {r}, z = 0: module {m:?}, Johnson ({sr}, {st}, {sz}, 0)"
            );
        }
    }
}

/// Johnson (1985) eqs. 3.44, 3.45 and 3.41: the field is continuous onto the axis and the
/// surface, with no cancellation in u or in (1 − (z/√u)³)/r² near them. Just off the axis
/// (r = 1e−9 … 1e−4) it is the axis value to O(r²); just below the surface (z = 1e−9 … 1e−4) the
/// surface value to O(z); and it is the stable form of 3.44 (`huber`) to 1e−8 at all of them.
#[test]
fn hertz_is_continuous_onto_the_axis_and_the_surface() {
    let mut failures = vec![];
    for &nu in &NUS {
        for &z in &[0.05, 0.48, 1.0, 3.0] {
            let (sr, sz) = hertz_axis(z, nu);
            for &r in &[1e-9, 1e-8, 1e-7, 1e-6, 1e-5, 1e-4] {
                let m = hertz(r, z, nu);
                let j = huber(r, z, nu);
                let near = 1e-9 + 10.0 * r * r;
                let off_limit = [m[0] - sr, m[1] - sr, m[2] - sz];
                let off_reference = (0..4).map(|k| (m[k] - j[k]).abs()).fold(0.0, f64::max);
                if off_limit.iter().any(|d| d.abs() >= near) || off_reference >= 1e-8 {
                    failures.push(format!(
                        "ν = {nu}, r = {r:e}, z = {z}: module {m:?}, axis ({sr}, {sr}, {sz}), \
                         Johnson {j:?}"
                    ));
                }
            }
        }
        for &r in &[0.1, 0.5, 0.9, 1.1, 2.0] {
            let (sr, st, sz) = hertz_surface(r, nu);
            for &z in &[1e-9, 1e-8, 1e-7, 1e-6, 1e-5, 1e-4] {
                let m = hertz(r, z, nu);
                let j = huber(r, z, nu);
                let near = 1e-9 + 10.0 * z;
                let off_limit = [m[0] - sr, m[1] - st, m[2] - sz];
                let off_reference = (0..4).map(|k| (m[k] - j[k]).abs()).fold(0.0, f64::max);
                if off_limit.iter().any(|d| d.abs() >= near) || off_reference >= 1e-8 {
                    failures.push(format!(
                        "ν = {nu}, r = {r}, z = {z:e}: module {m:?}, surface ({sr}, {st}, {sz}), \
                         Johnson {j:?}"
                    ));
                }
            }
        }
    }
    assert!(
        failures.is_empty(),
        "{} points off the limits or eq. 3.44:\n{}",
        failures.len(),
        failures.join("\n")
    );
}

/// Huber (1904) / Johnson (1985) eq. 3.44 throughout the interior: the normal stresses, |τ_rz|
/// (its sign is a convention, which `hertz_field_is_in_equilibrium_and_compatible` checks
/// separately) and the maximum shear.
#[test]
fn hertz_field_matches_huber_johnson_3_44() {
    for &nu in &[0.2, 0.3, 0.4, 0.5] {
        for (r, z) in hertz_interior_points() {
            let m = hertz(r, z, nu);
            let j = huber(r, z, nu);
            assert!(
                (m[0] - j[0]).abs() < 1e-9
                    && (m[1] - j[1]).abs() < 1e-9
                    && (m[2] - j[2]).abs() < 1e-9
                    && (m[3].abs() - j[3].abs()).abs() < 1e-9,
                "ν = {nu}, (r, z) = ({r}, {z}): module {m:?}, Johnson {j:?}"
            );
            let shear = hertz_stress(r, z, nu).max_shear();
            assert!(
                (shear - max_shear_of(j)).abs() < 1e-9,
                "ν = {nu}, ({r}, {z}): max shear {shear}, Johnson {}",
                max_shear_of(j)
            );
        }
    }
}

/// Axisymmetric equilibrium (Timoshenko & Goodier, Theory of Elasticity) with z the depth, by finite differences:
/// the sum of squares of both residuals is tiny, and with the documented convention (τ_rz in the
/// r–depth frame) the module's τ_rz needs no flip. Also ∇²(σ_r + σ_θ + σ_z) = 0 (Beltrami–Michell).
#[test]
fn hertz_field_is_in_equilibrium_and_compatible() {
    for &nu in &NUS {
        let mut residual = [0.0, 0.0]; // with τ_rz as given, and flipped
        for (r, z) in hertz_interior_points() {
            for (k, sign) in [1.0, -1.0].into_iter().enumerate() {
                let e = hertz_equilibrium(|a, b| hertz(a, b, nu), r, z, sign);
                residual[k] += e[0] * e[0] + e[1] * e[1];
            }
            let lap = hertz_trace_laplacian(|a, b| hertz(a, b, nu), r, z);
            assert!(lap.abs() < 1e-6, "ν = {nu}, ({r}, {z}): ∇²I₁ = {lap:e}");
        }
        let best = residual[0].min(residual[1]);
        assert!(
            best < 1e-14,
            "ν = {nu}: sum of squared residuals {residual:?} (τ as given, flipped)"
        );
        assert!(
            residual[0] < 1e-14,
            "ν = {nu}: equilibrium holds only with τ_rz flipped ({residual:?}): the module's τ_rz \
             is in the r–height frame, not r–depth"
        );
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    /// `max_shear` is half the spread of the three principal stresses (the r–z block's
    /// eigenvalues and σ_θ), for any stress state.
    #[test]
    fn hertz_max_shear_is_half_the_principal_spread(sr in -2.0..2.0f64, st in -2.0..2.0f64,
                                                    sz in -2.0..2.0f64, trz in -2.0..2.0f64) {
        let s = HertzStress { sigma_r: sr, sigma_theta: st, sigma_z: sz, tau_rz: trz };
        let expected = max_shear_of([sr, st, sz, trz]);
        prop_assert!((s.max_shear() - expected).abs() < 1e-12,
                     "{} vs {}", s.max_shear(), expected);
    }

    /// Johnson eq. 3.44 at random interior points.
    #[test]
    fn hertz_matches_johnson_at_random_points(r in 0.01..3.0f64, z in 0.01..3.0f64,
                                              nu in 0.0..0.5f64) {
        let m = hertz(r, z, nu);
        let j = huber(r, z, nu);
        for k in 0..3 {
            prop_assert!((m[k] - j[k]).abs() < 1e-9, "module {:?}, Johnson {:?}", m, j);
        }
        prop_assert!((m[3].abs() - j[3].abs()).abs() < 1e-9, "module {:?}, Johnson {:?}", m, j);
    }
}

/// The maximum shear on the axis against a dense search of Johnson's eq. 3.45 for ν = 0.2, 0.3,
/// 0.4, and for ν = 0.3 against the published 0.31 p0 at 0.48 a (Johnson 1985, ch. 4).
#[test]
fn hertz_max_shear_matches_axis_search_and_johnson() {
    for &nu in &NUS {
        let (tau, depth) = hertz_max_shear(nu);
        let (tau_ref, depth_ref) = axis_max_shear(nu);
        assert!(
            (tau - tau_ref).abs() < 1e-6 && (depth - depth_ref).abs() < 1e-4,
            "ν = {nu}: module ({tau}, {depth}), axis search ({tau_ref}, {depth_ref})"
        );
        // The module's own field at that point gives the same value.
        let at = hertz_stress(0.0, depth, nu).max_shear();
        assert!(
            (at - tau).abs() < 1e-6,
            "ν = {nu}: max_shear at the depth {at}, returned {tau}"
        );
    }
    let (tau, depth) = hertz_max_shear(0.3);
    assert!(
        (tau - 0.31).abs() < 0.005 && (depth - 0.48).abs() < 0.01,
        "ν = 0.3: ({tau}, {depth}), Johnson 0.31 p0 at 0.48 a"
    );
}

/// p0 = 3F/(2πa²): the mean pressure F/(πa²) times 3/2 (Hertz 1882; Johnson 1985, ch. 3–4).
#[test]
fn hertz_peak_pressure_is_three_halves_of_the_mean() {
    for &(force, a) in &[(1.0, 1.0), (50.0, 0.3), (1234.5, 2.2), (0.01, 0.005)] {
        let expected = 3.0 * force / (2.0 * PI * a * a);
        let got = hertz_peak_pressure_mpa(force, a);
        assert!(
            ((got - expected) / expected).abs() < 1e-14,
            "F = {force} N, a = {a} mm: {got} MPa vs {expected} MPa"
        );
        // Its resultant: ∫ p0 √(1 − r²/a²) 2πr dr = F (with r = a sin φ, a smooth integrand).
        let resultant = integrate(
            |phi| got * phi.cos() * 2.0 * PI * a * phi.sin() * a * phi.cos(),
            0.0,
            PI / 2.0,
            4,
        );
        assert!(
            ((resultant - force) / force).abs() < 1e-12,
            "F = {force}: resultant {resultant}"
        );
    }
}
