//! The stress map's module (issue 34): built alone with `--features stress` into www/pkg-stress/
//! and loaded when the map is switched on (www/teach/stress.js), so the page's first frame does
//! not carry it. It evaluates the fields of [`crate::contact::stress`] on a grid and at a point,
//! dimensionless (units of the arc pressure p or of p0): the page scales them by the state's own
//! figures, so a value the link hides stays hidden here too.

use wasm_bindgen::prelude::*;

use crate::contact::stress::{self, Arcs, DiscStress, HertzStress};

/// The most cells a grid may have (256 × 256): the work is bounded before it starts, and the
/// grids are written into one static buffer, so the module needs no allocator (half its bytes).
const MAX_CELLS: usize = 256 * 256;
const MAX_VALUES: usize = 5 * MAX_CELLS;

struct Buffer(std::cell::UnsafeCell<[f32; MAX_VALUES]>);
// One thread: wasm32 without atomics.
unsafe impl Sync for Buffer {}
static GRID: Buffer = Buffer(std::cell::UnsafeCell::new([0.0; MAX_VALUES]));

/// Fills the buffer from `values`, as many as fit; returns where it starts (JS reads
/// `values.len()` floats from there: `new Float32Array(memory.buffer, ptr, n)`).
fn fill(values: impl Iterator<Item = f32>) -> *const f32 {
    // SAFETY: one thread, and no other reference to the buffer lives across this call (JS reads
    // it after the call returns, before the next one).
    let grid = unsafe { &mut *GRID.0.get() };
    for (slot, v) in grid.iter_mut().zip(values) {
        *slot = v;
    }
    grid.as_ptr()
}

/// Sides within the buffer: at least 2 cells, at most 256 a side.
fn sides(cols: usize, rows: usize) -> (usize, usize) {
    (cols.clamp(2, 256), rows.clamp(2, 256))
}

/// The in-plane largest shear of the disc's plane stress.
fn disc_shear(s: &DiscStress) -> f64 {
    (0.25 * (s.sigma_x - s.sigma_y).powi(2) + s.tau_xy.powi(2)).sqrt()
}

fn disc_values(s: &DiscStress) -> [f64; 4] {
    [s.sigma_x, s.sigma_y, s.tau_xy, disc_shear(s)]
}

/// α = arcsin(b/R) ([`Arcs::from_half_width`]), in radians.
#[wasm_bindgen(js_name = arcHalfAngle)]
pub fn arc_half_angle(half_width_mm: f64, radius_mm: f64) -> f64 {
    Arcs::from_half_width(half_width_mm, radius_mm).half_angle_rad
}

/// The disc's field for contact half-width b on radius R, on an n × n grid over [−R, R]² (rows
/// from the top, y = +R, down), four values a cell: σ_x, σ_y, τ_xy and the in-plane largest
/// shear, in units of p; NaN outside the disc. Returns where the 4n² floats start in the module's
/// memory (n clamped to 2…256).
#[wasm_bindgen(js_name = discGrid)]
pub fn disc_grid(half_width_mm: f64, radius_mm: f64, n: usize) -> *const f32 {
    let arcs = Arcs::from_half_width(half_width_mm, radius_mm);
    let (n, _) = sides(n, n);
    let step = 2.0 / (n - 1) as f64;
    fill((0..n * n).flat_map(|cell| {
        let (x, y) = (
            -1.0 + (cell % n) as f64 * step,
            1.0 - (cell / n) as f64 * step,
        );
        let values = if x * x + y * y > 1.0 {
            [f64::NAN; 4]
        } else {
            disc_values(&arcs.stress(x, y))
        };
        values.map(|v| v as f32)
    }))
}

/// One value of the disc's field at (x, y) in units of R: `component` 0 σ_x, 1 σ_y, 2 τ_xy,
/// 3 the largest shear (units of p); NaN for another.
#[wasm_bindgen(js_name = discAt)]
pub fn disc_at(x: f64, y: f64, half_width_mm: f64, radius_mm: f64, component: usize) -> f64 {
    let arcs = Arcs::from_half_width(half_width_mm, radius_mm);
    let values = disc_values(&arcs.stress(x, y));
    values.get(component).copied().unwrap_or(f64::NAN)
}

fn hertz_values(s: &HertzStress) -> [f64; 5] {
    [s.sigma_r, s.sigma_theta, s.sigma_z, s.tau_rz, s.max_shear()]
}

/// The Hertz field on the meridian section below a contact, `cols` × `rows` cells over
/// r ∈ [−r_max, r_max], z ∈ [0, z_max] (units of a; rows from the surface down), five values a
/// cell: σ_r, σ_θ, σ_z, τ_rz and the largest shear, in units of p0. Returns where the floats start.
#[wasm_bindgen(js_name = hertzGrid)]
pub fn hertz_grid(nu: f64, cols: usize, rows: usize, r_max: f64, z_max: f64) -> *const f32 {
    let (cols, rows) = sides(cols, rows);
    fill((0..cols * rows).flat_map(|cell| {
        let r = -r_max + 2.0 * r_max * (cell % cols) as f64 / (cols - 1) as f64;
        let z = z_max * (cell / cols) as f64 / (rows - 1) as f64;
        hertz_values(&stress::hertz_stress(r, z, nu)).map(|v| v as f32)
    }))
}

/// One value of the Hertz field at radius r and depth z (units of a): `component` 0 σ_r, 1 σ_θ,
/// 2 σ_z, 3 τ_rz, 4 the largest shear (units of p0); NaN for another.
#[wasm_bindgen(js_name = hertzAt)]
pub fn hertz_at(r: f64, z: f64, nu: f64, component: usize) -> f64 {
    let values = hertz_values(&stress::hertz_stress(r, z, nu));
    values.get(component).copied().unwrap_or(f64::NAN)
}

/// The largest shear on the axis ([`stress::hertz_max_shear`]): τ_max / p0.
#[wasm_bindgen(js_name = hertzMaxShear)]
pub fn hertz_max_shear(nu: f64) -> f64 {
    stress::hertz_max_shear(nu).0
}

/// Its depth below the contact, in units of a.
#[wasm_bindgen(js_name = hertzMaxShearDepth)]
pub fn hertz_max_shear_depth(nu: f64) -> f64 {
    stress::hertz_max_shear(nu).1
}
