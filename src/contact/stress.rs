//! The stress inside the tablet (issue 34): why it breaks where it breaks.
//!
//! Two classical elastic fields, each from the lab's own contact size, so they follow the
//! material and the force:
//! - the diametral test's disc, loaded by a uniform radial pressure over two opposite arcs
//!   (Hondros 1959; summarised by Wei & Chau 2013): plane stress on the section in the plane of
//!   the loads. Hondros gives the field as a Fourier series; its closed form at every point is
//!   derived here from that series (the sums of `x^m sin mβ`, `x^m cos mβ` and `x^m sin mβ / m`),
//!   and on the two diameters it is Hondros' own closed form;
//! - a sphere's Hertz contact: the subsurface field below a circular contact (Huber 1904; Johnson,
//!   Contact Mechanics 1985, ch. 3), whose largest shear lies below the surface on the axis.
//!
//! Tension is positive. The fields are dimensionless (units of the arc pressure p, or of the peak
//! pressure p0); the `_mpa` functions scale them.

use std::f64::consts::PI;

use super::diametral::Tablet;

/// The figures the page states beside the map (issue 34), `None` where no field applies.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct StressFigures {
    /// The diametral test of a flat round tablet: σ_x at the centre with the contact's arcs (MPa).
    pub centre_tension_mpa: Option<f64>,
    /// A sphere loaded axially: the Hertz field at this force, the elastic one also where the law
    /// has yielded (the plastic zone replaces it): p0 (MPa), the largest shear (MPa) and its depth
    /// below each contact, on the axis (mm).
    pub peak_pressure_mpa: Option<f64>,
    pub max_shear_mpa: Option<f64>,
    pub max_shear_depth_mm: Option<f64>,
}

impl StressFigures {
    /// A tablet of the diametral test at force F with contact half-width b: Hondros' plane disc is
    /// a flat round one (a biconvex or elongated tablet has no closed-form field: none).
    pub fn disc(force_n: f64, tablet: &Tablet, half_width_mm: f64) -> StressFigures {
        if tablet.band_mm.is_some() || tablet.length_mm.is_some() {
            return StressFigures::default();
        }
        let r = 0.5 * tablet.diameter_mm;
        let alpha = arc_half_angle_rad(half_width_mm, r);
        StressFigures {
            centre_tension_mpa: Some(disc_centre_tension_mpa(
                force_n,
                r,
                tablet.thickness_mm,
                alpha,
            )),
            ..StressFigures::default()
        }
    }

    /// A sphere of radius r_s at force F whose Hertz approach (both contacts) is ω_H: each contact
    /// is Hertz's sphere on a flat at δ = ω_H/2, a = √(r_s δ) (science.md §3.4).
    pub fn hertz(
        force_n: f64,
        radius_mm: f64,
        hertz_displacement_mm: f64,
        nu: f64,
    ) -> StressFigures {
        let a_mm = (0.5 * radius_mm * hertz_displacement_mm).sqrt();
        if a_mm.is_nan() || a_mm <= 0.0 {
            return StressFigures::default();
        }
        let p0 = hertz_peak_pressure_mpa(force_n, a_mm);
        let (tau, depth) = hertz_max_shear(nu);
        StressFigures {
            centre_tension_mpa: None,
            peak_pressure_mpa: Some(p0),
            max_shear_mpa: Some(tau * p0),
            max_shear_depth_mm: Some(depth * a_mm),
        }
    }
}

/// Plane stress at a point of the disc, in units of the arc pressure p; x across the loaded
/// diameter, y along it (the load axis).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DiscStress {
    pub sigma_x: f64,
    pub sigma_y: f64,
    pub tau_xy: f64,
}

/// The arcs' half-angle α from the contact half-width b (α = arcsin(b/R), issue 34).
pub fn arc_half_angle_rad(half_width_mm: f64, radius_mm: f64) -> f64 {
    Arcs::from_half_width(half_width_mm, radius_mm).half_angle_rad
}

/// The uniform radial pressure on each arc whose resultant is exactly F: F = 2pRt·sin α.
pub fn arc_pressure_mpa(
    force_n: f64,
    radius_mm: f64,
    thickness_mm: f64,
    half_angle_rad: f64,
) -> f64 {
    force_n / (2.0 * radius_mm * thickness_mm * half_angle_rad.sin())
}

/// σ_x at the centre (MPa): (2p/π)(sin 2α − α) from Hondros' series with the exact resultant,
/// F/(πRt)·(sin 2α − α)/sin α, which tends to Fell & Newton's 2F/(πDt) as α → 0.
pub fn disc_centre_tension_mpa(
    force_n: f64,
    radius_mm: f64,
    thickness_mm: f64,
    half_angle_rad: f64,
) -> f64 {
    let a = half_angle_rad;
    if a <= 0.0 {
        return force_n / (PI * radius_mm * thickness_mm);
    }
    force_n / (PI * radius_mm * thickness_mm) * ((2.0 * a).sin() - a) / a.sin()
}

/// The two arcs of the diametral test: α with sin 2α and cos 2α, so the field needs no other
/// trigonometry (the stress map's module links no sine or cosine: half its bytes).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Arcs {
    pub half_angle_rad: f64,
    sin_2a: f64,
    cos_2a: f64,
}

impl Arcs {
    pub fn from_angle(half_angle_rad: f64) -> Arcs {
        let (s, c) = half_angle_rad.sin_cos();
        Arcs::from_sin_cos(s, c)
    }

    /// The arcs from the contact half-width b: sin α = b/R ([`arc_half_angle_rad`]).
    pub fn from_half_width(half_width_mm: f64, radius_mm: f64) -> Arcs {
        let s = (half_width_mm / radius_mm).clamp(0.0, 1.0);
        Arcs::from_sin_cos(s, (1.0 - s * s).sqrt())
    }

    fn from_sin_cos(s: f64, c: f64) -> Arcs {
        Arcs {
            half_angle_rad: s.atan2(c),
            sin_2a: 2.0 * s * c,
            cos_2a: c * c - s * s,
        }
    }

    /// The field at (x, y) in units of R (inside the disc).
    ///
    /// Hondros' series, with θ from the load axis and ρ = r/R (derived from his Fourier expansion
    /// of the boundary pressure, a_0 = −2pα/π, a_2m = −(2p/mπ)·sin 2mα, through Michell's
    /// solution): σ_r = a_0 − (2p/π)[(1/ρ² − 1)·S₁ + T], σ_θ = a_0 + (2p/π)[(1/ρ² − 1)·S₁ − T],
    /// τ_rθ = (2p/π)(1/ρ² − 1)·S₂, with S₁ = Σ ρ^2m sin 2mα cos 2mθ, S₂ = Σ ρ^2m sin 2mα sin 2mθ,
    /// T = Σ ρ^2m sin 2mα cos 2mθ / m, each summed in closed form below.
    pub fn stress(&self, x: f64, y: f64) -> DiscStress {
        let r2 = x * x + y * y;
        let rho2 = r2.min(1.0);
        // sin θ = x/ρ, cos θ = y/ρ (θ = 0 at the centre); 2θ and 2α ± 2θ by their sums.
        let (s, c) = if r2 > 0.0 {
            let r = r2.sqrt();
            (x / r, y / r)
        } else {
            (0.0, 1.0)
        };
        let (sin_2t, cos_2t) = (2.0 * s * c, c * c - s * s);
        let (sa, ca) = (self.sin_2a, self.cos_2a);
        // (sin β, cos β) for β = 2α + 2θ and 2α − 2θ.
        let plus = (sa * cos_2t + ca * sin_2t, ca * cos_2t - sa * sin_2t);
        let minus = (sa * cos_2t - ca * sin_2t, ca * cos_2t + sa * sin_2t);
        // Σ_{m≥1} q^m sin mβ = q sin β / D, Σ q^m cos mβ = (q cos β − q²)/D, D = 1 − 2q cos β + q²,
        // and Σ q^m sin mβ / m = atan2(q sin β, 1 − q cos β); the first two divided by q (S/ρ²
        // stays finite at the centre).
        let denom = |(_, cb): (f64, f64)| 1.0 - 2.0 * rho2 * cb + rho2 * rho2;
        let sin_over_q = |b: (f64, f64)| b.0 / denom(b);
        let cos_over_q = |b: (f64, f64)| (b.1 - rho2) / denom(b);
        let arc = |(sb, cb): (f64, f64)| (rho2 * sb).atan2(1.0 - rho2 * cb);
        let s1 = 0.5 * (sin_over_q(plus) + sin_over_q(minus)) * (1.0 - rho2);
        let s2 = 0.5 * (cos_over_q(minus) - cos_over_q(plus)) * (1.0 - rho2);
        let t = 0.5 * (arc(plus) + arc(minus));
        let a0 = -2.0 * self.half_angle_rad / PI;
        let k = 2.0 / PI;
        let (sr, st, srt) = (a0 - k * (s1 + t), a0 + k * (s1 - t), k * s2);
        // e_r = (sin θ, cos θ), e_θ = (cos θ, −sin θ).
        DiscStress {
            sigma_x: sr * s * s + st * c * c + 2.0 * srt * s * c,
            sigma_y: sr * c * c + st * s * s - 2.0 * srt * s * c,
            tau_xy: (sr - st) * s * c + srt * (c * c - s * s),
        }
    }
}

/// The disc's field at (x, y) in units of R (inside the disc), for arcs of half-angle α
/// ([`Arcs::stress`]).
pub fn disc_stress(x: f64, y: f64, half_angle_rad: f64) -> DiscStress {
    Arcs::from_angle(half_angle_rad).stress(x, y)
}

/// The Hertz field at a point, in units of p0: σ_r, σ_θ (hoop), σ_z and τ_rz.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HertzStress {
    pub sigma_r: f64,
    pub sigma_theta: f64,
    pub sigma_z: f64,
    pub tau_rz: f64,
}

impl HertzStress {
    /// The largest shear stress at the point: half the spread of its principal stresses (the
    /// meridian plane's two and the hoop stress, a principal stress by symmetry).
    pub fn max_shear(&self) -> f64 {
        let mean = 0.5 * (self.sigma_r + self.sigma_z);
        let radius = (0.25 * (self.sigma_r - self.sigma_z).powi(2) + self.tau_rz.powi(2)).sqrt();
        let (hi, lo) = (mean + radius, mean - radius);
        0.5 * (hi.max(self.sigma_theta) - lo.min(self.sigma_theta))
    }
}

/// p0 = 3F/(2πa²) (Johnson 1985, ch. 4, the Hertz pressure's peak), MPa from N and mm.
pub fn hertz_peak_pressure_mpa(force_n: f64, contact_radius_mm: f64) -> f64 {
    3.0 * force_n / (2.0 * PI * contact_radius_mm * contact_radius_mm)
}

/// Huber's (1904) closed form of the Hertz field (Johnson 1985, ch. 3) at radius r and depth
/// z ≥ 0, both in units of a; u is the root of r²/(a² + u) + z²/u = 1.
pub fn hertz_stress(r: f64, z: f64, nu: f64) -> HertzStress {
    let (r, z) = (r.abs(), z.max(0.0));
    let p = r * r + z * z - 1.0;
    // The positive root of u² − pu − z² = 0, without cancellation inside the contact (p < 0).
    let root = (p * p + 4.0 * z * z).sqrt();
    let u = if p < 0.0 {
        2.0 * z * z / (root - p)
    } else {
        0.5 * (p + root)
    };
    let su = u.sqrt();
    // Inside the contact at the surface u = 0: z/√u is the limit √(1 − r²).
    let zu = if su > 0.0 {
        z / su
    } else {
        (1.0 - r * r).max(0.0).sqrt()
    };
    let at = if su > 0.0 {
        su * (1.0 / su).atan()
    } else {
        0.0
    };
    let q = u * u + z * z;
    // σ_z = −(z/√u)³·u/(u² + z²); on the contact itself (z = 0, r < 1) its limit is −√(1 − r²).
    let zz = if q > 0.0 { zu.powi(3) * u / q } else { zu };
    // (1 − 2ν)/3 · (1/r²)(1 − (z/√u)³): its limit on the axis is (1 − 2ν)/2 · 1/(1 + z²).
    let hoop = if r > 1e-4 {
        (1.0 - 2.0 * nu) / 3.0 / (r * r) * (1.0 - zu.powi(3))
    } else {
        (1.0 - 2.0 * nu) / (2.0 * (1.0 + z * z))
    };
    let sigma_r = hoop + zz + zu * ((1.0 - nu) * u / (1.0 + u) + (1.0 + nu) * at - 2.0);
    let sigma_theta = -hoop + zu * (-2.0 * nu - (1.0 - nu) * u / (1.0 + u) + (1.0 + nu) * at);
    let tau_rz = if q > 0.0 {
        -r * z * z / q * su / (1.0 + u)
    } else {
        0.0
    };
    HertzStress {
        sigma_r,
        sigma_theta,
        sigma_z: -zz,
        tau_rz,
    }
}

/// The largest shear below a Hertz contact, on its axis (Johnson 1985, ch. 3: 0.31 p0 at
/// 0.48 a for ν = 0.3): (τ_max / p0, depth / a), by golden-section search over the depth.
pub fn hertz_max_shear(nu: f64) -> (f64, f64) {
    let shear = |z: f64| hertz_stress(0.0, z, nu).max_shear();
    let g = 0.5 * (5f64.sqrt() - 1.0);
    let (mut lo, mut hi) = (0.05, 2.0);
    for _ in 0..60 {
        let (m1, m2) = (hi - g * (hi - lo), lo + g * (hi - lo));
        if shear(m1) > shear(m2) {
            hi = m2;
        } else {
            lo = m1;
        }
    }
    let z = 0.5 * (lo + hi);
    (shear(z), z)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_centre_of_the_field_is_the_centre_formula() {
        for deg in [2.0_f64, 10.0, 25.0] {
            let a = deg.to_radians();
            let s = disc_stress(0.0, 0.0, a);
            let p = arc_pressure_mpa(1000.0, 5.0, 3.0, a);
            let centre = disc_centre_tension_mpa(1000.0, 5.0, 3.0, a);
            assert!((s.sigma_x * p - centre).abs() < 1e-9 * centre, "{deg}°");
            assert!(s.tau_xy.abs() < 1e-12);
        }
    }

    #[test]
    fn the_hertz_axis_has_the_published_maximum_shear() {
        let (tau, z) = hertz_max_shear(0.3);
        assert!((tau - 0.31).abs() < 0.005, "{tau}");
        assert!((z - 0.48).abs() < 0.01, "{z}");
    }
}
