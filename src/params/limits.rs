//! The force-range policy: the slider's readable range, the largest force a value may have, and
//! the default force of a material.

use crate::contact::{CylinderLaw, Shape};
use crate::text::round_sig;

use super::row::Value;
use super::table::PARAMS;
use super::Params;

/// Default force as a multiple of the plastic-onset force: past yield, so the page opens on the
/// paper's elastic–plastic subject.
const DEFAULT_FORCE_FACTOR: f64 = 3.0;

/// The breaking test's slider and chart range as a multiple of F_b before rounding: just past
/// it (1.1 to 1.65 times it), so the tablet breaks on the slider and the curves fill the chart.
const RANGE_OVER_BREAKING: f64 = 1.1;

/// A sphere's slider and chart range as a multiple of the plastic-onset force: a few times the
/// yield, so the yield is not a few pixels of the chart (issue 23: 0–20 N for a 1.145 N yield
/// left half of each chart beyond validity), and past the opening force.
const RANGE_OVER_ONSET: f64 = 4.0;

/// The two force bounds of a material, in N: the slider's readable range and the largest force a
/// typed, linked or scripted value may have (where the law stops describing a tablet).
///
/// Spheres: the range is [`RANGE_OVER_ONSET`] times the plastic-onset force, rounded up for a
/// readable slider (4 to 6 times it: the crush's task, yield and the plastic branch past it, with
/// the opening force of 3 times it inside); the limit is the force that flattens the sphere by its
/// radius (ω = r_s), the end of the range the law is defined on, and the range never passes it.
/// Cylinders: the range is the force whose Eq. 1 stroke is a quarter of the height (past the
/// 0.2·h validity limit, so the warning can be seen), rounded up; the limit is a stroke of three
/// quarters of the height, above any rounded range (at most 2.5 × a quarter).
fn force_bounds_n(params: &Params) -> (f64, f64) {
    let fallback = 100.0;
    if params.is_diametral() {
        // Diametral: past the breaking force of the tablet under the platens, so it can break;
        // the limit twice it, rounded up as the range is, so that neither says F_b to more
        // than two digits (a page may hide it: issue 31).
        return match params.breaking_force_n() {
            Some(f_b) if f_b.is_finite() && f_b > 0.0 => (
                nice_ceiling(RANGE_OVER_BREAKING * f_b),
                nice_ceiling(2.0 * f_b),
            ),
            _ => (fallback, fallback),
        };
    }
    match params.shape {
        Shape::Sphere | Shape::Biconvex => match params.sphere_law() {
            Ok(law) => {
                let readable = nice_ceiling(RANGE_OVER_ONSET * law.plastic_onset_force_n());
                // A sphere ends at ω = r_s; a crown where the flat reaches the band, ω = h − W.
                let end = match params.shape {
                    Shape::Biconvex => 0.99 * (params.height_mm - params.band_mm),
                    _ => params.radius_mm,
                };
                match law.force_n(end) {
                    Ok(limit) => (readable.min(limit), limit),
                    Err(_) => (readable, readable),
                }
            }
            Err(_) => (fallback, fallback),
        },
        // An elongated tablet is never loaded axially (Shape::has_axial_law).
        Shape::Cylinder | Shape::Capsule | Shape::Oval => {
            match CylinderLaw::new(params.cylinder_material()).and_then(|law| law.stroke_mm(1.0)) {
                Ok(per_newton) if per_newton.abs() > 0.0 => {
                    let full_height_n = params.height_mm / per_newton.abs();
                    (nice_ceiling(0.25 * full_height_n), 0.75 * full_height_n)
                }
                _ => (fallback, fallback),
            }
        }
    }
}

/// The largest force a typed, linked or scripted value may have for this material, in N
/// (`force_bounds_n`).
pub fn force_limit_n(params: &Params) -> f64 {
    force_bounds_n(params).1
}

/// The slider's range of a material, whatever its forces (`force_bounds_n`).
pub fn force_range_n(params: &Params) -> f64 {
    force_bounds_n(params).0
}

/// The force range the slider and the charts offer, in N: the material's readable range, grown
/// to include the forces of the state (the force, and a sphere's unloading F_max) when one was
/// set past it, so that the charts hold the current point and the whole loop.
pub fn force_max_n(params: &Params) -> f64 {
    let (range, limit) = force_bounds_n(params);
    let reached = PARAMS
        .iter()
        .filter(|s| s.force && s.shapes.contains(&params.shape))
        .filter_map(|s| match s.get(params) {
            Value::Number(f) => Some(f),
            _ => None,
        })
        .fold(0.0, f64::max);
    if reached > range {
        // Past the force, so the slider's thumb stands inside its track (3 N: 0-4 N, not 0-3 N).
        nice_ceiling(1.1 * reached).min(limit).max(reached)
    } else {
        range
    }
}

/// The force a material opens with, within its slider range.
pub(super) fn default_force_n(params: &Params) -> f64 {
    let max = force_range_n(params);
    let f = if params.is_diametral() {
        params.breaking_force_n().map_or(0.3 * max, |f_b| 0.5 * f_b)
    } else {
        match params.shape {
            Shape::Sphere => params
                .sphere_law()
                .map(|law| DEFAULT_FORCE_FACTOR * law.plastic_onset_force_n())
                .unwrap_or(0.3 * max),
            // A crown opens with a flat well inside the dome: ω a quarter of the two cup depths.
            Shape::Biconvex => match params.sphere_law() {
                Ok(law) => law
                    .force_n(0.25 * (params.height_mm - params.band_mm))
                    .unwrap_or(0.3 * max)
                    .min(DEFAULT_FORCE_FACTOR * law.plastic_onset_force_n()),
                Err(_) => 0.3 * max,
            },
            Shape::Cylinder | Shape::Capsule | Shape::Oval => 0.3 * max,
        }
    };
    // Rounded for a readable slider, but never up past the range (E = 8: 2.01 > 2.005 N).
    let rounded = round_sig(f.min(max), 3);
    if rounded > max {
        max
    } else {
        rounded
    }
}

/// Rounds up to a readable multiple of a power of ten (1, 1.5, 2, 2.5, 3, 4, 5, 6, 8), so slider
/// ranges read well and exceed `x` by at most half of it.
fn nice_ceiling(x: f64) -> f64 {
    if !(x.is_finite() && x > 0.0) {
        return 1.0;
    }
    let p = 10f64.powf(x.log10().floor());
    for m in [1.0, 1.5, 2.0, 2.5, 3.0, 4.0, 5.0, 6.0, 8.0, 10.0] {
        if m * p >= x * (1.0 - 1e-12) {
            return m * p;
        }
    }
    10.0 * p
}
