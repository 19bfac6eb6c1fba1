//! `compute(&Params) -> Output`: the one pure function the page calls.
//!
//! Contact law → displacement, contact radius, regime → boundary curves → Bloor–Wilson solution →
//! solid mesh and read-outs; and, per material, the theory curves the charts draw. No I/O, no
//! clock, no globals. The curves depend on the material only, so [`Curves::key`] tells a caller
//! when it may keep the ones it has (the page does, while a force is dragged).

use crate::contact::{ContactError, CylinderLaw};
use crate::contact::{
    Regime, Series, Shape, SphereLaw, SphereUnloading, ValidityWarning, YieldConvention,
};
use crate::mesh::TriangleMesh;
use crate::params::{force_limit_n, force_max_n, Effect, Params};
use crate::pde::{Coefficients, PdeError, SolidGrid};
use crate::shape::{
    cylinder_shape, sphere_shape, CylinderShapeInput, SphereShapeInput, TabletShape,
};

/// Samples of each boundary curve (M in reference/science.md §5.2); N < M/2 for every allowed N.
pub const CURVE_SAMPLES: usize = 64;
/// Force samples of the theory curves.
pub const CURVE_POINTS: usize = 241;

/// The state at the current force.
#[derive(Clone, Debug)]
pub struct State {
    pub shape: Shape,
    pub force_n: f64,
    /// On the sphere's unloading branch (science.md §3.7) rather than the loading curve.
    pub unloading_branch: bool,
    /// Sphere: total approach ω of the platens. Cylinder: platen stroke (positive = shortening).
    pub displacement_mm: f64,
    /// Sphere: Eq. 6, r_c = √(r_s ω). Cylinder: the radius of the top face from the PDE (Eq. 26).
    pub contact_radius_mm: f64,
    /// Sphere: the contact radius implied by the force law, √(r_s ω / 2) (science.md §3.4).
    pub mechanical_contact_radius_mm: Option<f64>,
    /// The contact radius the PDE solution gives back, Eq. 26.
    pub pde_contact_radius_mm: f64,
    /// Deformed full height from the PDE spine, Eq. 25 (twice the hemisphere's for a sphere).
    pub height_mm: f64,
    pub yield_force_n: Option<f64>,
    pub yield_displacement_mm: Option<f64>,
    /// Force at which Eq. 3 starts (√2 · F_y in the `paper` convention).
    pub plastic_onset_force_n: Option<f64>,
    pub regime: Regime,
    pub convention: YieldConvention,
    /// Volume of the PDE solid (whole tablet), integrated from its parametric form.
    pub volume_mm3: f64,
    /// Volume before loading (true sphere or cylinder), for the conservation read-out.
    pub initial_volume_mm3: f64,
    /// Cells of the PDE solid on its u × w × v grid (for the sphere: the mirrored hemisphere's).
    pub cells: usize,
    pub coefficients: Coefficients,
    /// Unloading (spheres) from the current force, or on the unloading branch from
    /// [`Params::unload_from_n`]: residual displacement, energy.
    pub unloading: Option<SphereUnloading>,
    pub warnings: Vec<ValidityWarning>,
    /// The force range of the slider and the charts ([`force_max_n`]).
    pub force_max_n: f64,
    /// The largest force accepted for this material ([`force_limit_n`]).
    pub force_limit_n: f64,
    /// Triangles of the drawn mesh: 0 until the state is meshed ([`crate::session`] does).
    pub triangles: usize,
}

/// The theory curves of the current material, sampled at common forces.
#[derive(Clone, Debug, Default)]
pub struct Curves {
    pub key: String,
    pub force_n: Vec<f64>,
    pub displacement_mm: Vec<f64>,
    /// Eq. 6 for spheres; the tablet's top radius for cylinders.
    pub contact_radius_mm: Vec<f64>,
    /// The PDE read-outs at each force: Eq. 26 and Eq. 25.
    pub pde_contact_radius_mm: Vec<f64>,
    pub height_mm: Vec<f64>,
    /// Pure Hertz continued past yield (spheres), so the `paper` jump is visible.
    pub hertz_displacement_mm: Vec<f64>,
}

impl Curves {
    /// The columns under the names the page and the chart table ([`crate::outputs::CHARTS`])
    /// use; a column a branch does not have is empty.
    pub fn columns(&self) -> [(&'static str, &[f64]); 6] {
        [
            ("force_n", &self.force_n),
            ("displacement_mm", &self.displacement_mm),
            ("contact_radius_mm", &self.contact_radius_mm),
            ("pde_contact_radius_mm", &self.pde_contact_radius_mm),
            ("height_mm", &self.height_mm),
            ("hertz_displacement_mm", &self.hertz_displacement_mm),
        ]
    }

    /// What the curves depend on: the rows that recompute them ([`Effect::Curves`]) and the
    /// force range they span.
    pub fn key_of(params: &Params) -> String {
        let mut key = params.texts_of(Effect::Curves).join("|");
        key.push_str(&format!("|0..{}", force_max_n(params)));
        key
    }
}

/// Everything the page shows.
#[derive(Clone, Debug)]
pub struct Output {
    pub state: State,
    pub mesh: TriangleMesh,
    pub curves: Curves,
}

/// An input the laws or the PDE engine refused; the page shows it and keeps the last good state.
#[derive(Clone, Debug, PartialEq)]
pub enum ModelError {
    Contact(ContactError),
    Pde(PdeError),
}

impl std::fmt::Display for ModelError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            ModelError::Contact(e) => write!(f, "{e}"),
            ModelError::Pde(e) => write!(f, "{e}"),
        }
    }
}

impl std::error::Error for ModelError {}

impl From<ContactError> for ModelError {
    fn from(e: ContactError) -> Self {
        ModelError::Contact(e)
    }
}

impl From<PdeError> for ModelError {
    fn from(e: PdeError) -> Self {
        ModelError::Pde(e)
    }
}

/// The whole output: state, mesh and curves.
pub fn compute(params: &Params) -> Result<Output, ModelError> {
    let (state, shape) = compute_state(params)?;
    let mesh = shape.mesh(&grid(params));
    let curves = compute_curves(params)?;
    Ok(Output {
        state,
        mesh,
        curves,
    })
}

/// The solid's grid: `res` divisions of u and w, twice as many of v, and the cut-away of Fig. 5.
pub fn grid(params: &Params) -> SolidGrid {
    let (v_start, v_end) = if params.cutaway {
        (std::f64::consts::FRAC_PI_2, std::f64::consts::TAU)
    } else {
        (0.0, std::f64::consts::TAU)
    };
    SolidGrid {
        u_divisions: params.resolution,
        w_divisions: params.resolution,
        v_divisions: 2 * params.resolution,
        v_start,
        v_end,
    }
}

/// The contact state and the PDE shape at the current force.
pub fn compute_state(params: &Params) -> Result<(State, TabletShape), ModelError> {
    let grid = grid(params);
    let cells = grid.u_divisions * grid.w_divisions * grid.v_divisions;
    let force_max_n = force_max_n(params);
    let force_limit_n = force_limit_n(params);
    match params.shape {
        Shape::Sphere => {
            let law = SphereLaw::new(params.sphere_material(), params.yield_convention)?;
            let mut contact = law.state(params.force_n)?;
            let unloading_branch = params.is_unloading();
            let unloading = if unloading_branch {
                // On the unloading branch from F_max = `unload` (science.md §3.7).
                let unl = law.unloading_from(params.unload_from_n)?;
                let point = unloading_point(&unl, params.force_n);
                contact.displacement_mm = point.displacement_mm;
                contact.contact_radius_mm = point.contact_radius_mm;
                contact.mechanical_contact_radius_mm = point.mechanical_contact_radius_mm;
                // Unloading is elastic recovery (Hertz on the flattened cap); the validity
                // warnings are those of the displacement shown, not of the loading curve.
                contact.regime = Regime::Elastic;
                contact.warnings = law.strain_warnings(point.displacement_mm);
                Some(unl)
            } else {
                law.unloading_from(params.force_n).ok()
            };
            let shape = sphere_shape(
                &SphereShapeInput {
                    radius_mm: params.radius_mm,
                    displacement_mm: contact.displacement_mm,
                    contact_radius_mm: contact.contact_radius_mm,
                },
                params.modes,
                CURVE_SAMPLES,
            )?;
            let r = params.radius_mm;
            let state = State {
                shape: params.shape,
                force_n: params.force_n,
                unloading_branch,
                displacement_mm: contact.displacement_mm,
                contact_radius_mm: contact.contact_radius_mm,
                mechanical_contact_radius_mm: Some(contact.mechanical_contact_radius_mm),
                pde_contact_radius_mm: shape.contact_radius_mm(),
                height_mm: shape.full_height_mm(),
                yield_force_n: Some(law.yield_force_n()),
                yield_displacement_mm: Some(law.yield_displacement_mm()),
                plastic_onset_force_n: Some(law.plastic_onset_force_n()),
                regime: contact.regime,
                convention: params.yield_convention,
                volume_mm3: shape.volume_mm3(),
                initial_volume_mm3: 4.0 / 3.0 * std::f64::consts::PI * r * r * r,
                cells,
                coefficients: shape.solution.coefficients(),
                unloading,
                warnings: contact.warnings,
                force_max_n,
                force_limit_n,
                triangles: 0,
            };
            Ok((state, shape))
        }
        Shape::Cylinder => {
            let law = CylinderLaw::new(params.cylinder_material())?;
            let contact = law.state(params.force_n)?;
            let shape = cylinder_shape(
                &CylinderShapeInput {
                    radius_mm: params.radius_mm,
                    height_mm: params.height_mm,
                    stroke_mm: contact.stroke_mm,
                    friction: params.friction,
                },
                params.modes,
                CURVE_SAMPLES,
            )?;
            let c = params.radius_mm;
            let state = State {
                shape: params.shape,
                force_n: params.force_n,
                // Eq. 1 is linear and reversible: unloading retraces loading.
                unloading_branch: false,
                displacement_mm: contact.stroke_mm,
                contact_radius_mm: shape.contact_radius_mm(),
                mechanical_contact_radius_mm: None,
                pde_contact_radius_mm: shape.contact_radius_mm(),
                height_mm: shape.full_height_mm(),
                yield_force_n: None,
                yield_displacement_mm: None,
                plastic_onset_force_n: None,
                regime: contact.regime,
                convention: params.yield_convention,
                volume_mm3: shape.volume_mm3(),
                initial_volume_mm3: std::f64::consts::PI * c * c * params.height_mm,
                cells,
                coefficients: shape.solution.coefficients(),
                unloading: None,
                warnings: contact.warnings,
                force_max_n,
                force_limit_n,
                triangles: 0,
            };
            Ok((state, shape))
        }
    }
}

/// The theory curves over [0, force_max_n] and the PDE read-outs along them.
pub fn compute_curves(params: &Params) -> Result<Curves, ModelError> {
    let max = force_max_n(params);
    let key = Curves::key_of(params);
    match params.shape {
        Shape::Sphere => {
            let law = SphereLaw::new(params.sphere_material(), params.yield_convention)?;
            let Series {
                force_n,
                displacement_mm,
                contact_radius_mm,
            } = law.loading_curve(max, CURVE_POINTS);
            let mut pde_contact_radius_mm = Vec::with_capacity(force_n.len());
            let mut height_mm = Vec::with_capacity(force_n.len());
            for (&omega, &rc) in displacement_mm.iter().zip(&contact_radius_mm) {
                let shape = sphere_shape(
                    &SphereShapeInput {
                        radius_mm: params.radius_mm,
                        displacement_mm: omega,
                        contact_radius_mm: rc,
                    },
                    params.modes,
                    CURVE_SAMPLES,
                )?;
                pde_contact_radius_mm.push(shape.contact_radius_mm());
                height_mm.push(shape.full_height_mm());
            }
            let hertz_displacement_mm = force_n
                .iter()
                .map(|&f| law.hertz_displacement_mm(f))
                .collect::<Result<_, _>>()?;
            Ok(Curves {
                key,
                force_n,
                displacement_mm,
                contact_radius_mm,
                pde_contact_radius_mm,
                height_mm,
                hertz_displacement_mm,
            })
        }
        Shape::Cylinder => {
            let law = CylinderLaw::new(params.cylinder_material())?;
            let Series {
                force_n,
                displacement_mm,
                ..
            } = law.loading_curve(max, CURVE_POINTS);
            let mut pde_contact_radius_mm = Vec::with_capacity(force_n.len());
            let mut height_mm = Vec::with_capacity(force_n.len());
            for &stroke in &displacement_mm {
                let shape = cylinder_shape(
                    &CylinderShapeInput {
                        radius_mm: params.radius_mm,
                        height_mm: params.height_mm,
                        stroke_mm: stroke,
                        friction: params.friction,
                    },
                    params.modes,
                    CURVE_SAMPLES,
                )?;
                pde_contact_radius_mm.push(shape.contact_radius_mm());
                height_mm.push(shape.full_height_mm());
            }
            Ok(Curves {
                key,
                contact_radius_mm: pde_contact_radius_mm.clone(),
                force_n,
                displacement_mm,
                pde_contact_radius_mm,
                height_mm,
                hertz_displacement_mm: Vec::new(),
            })
        }
    }
}

/// A point of the sphere's unloading branch (science.md §3.7).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct UnloadingPoint {
    /// ω on the unloading branch, ω_p + (ω_max − ω_p)(F/F_unl(ω_max))^(2/3) (mm).
    pub displacement_mm: f64,
    /// The Eq. (6) analogue on the unloading cap, √(R_p (ω − ω_p)) (mm): equal to Eq. (6) at ω_max,
    /// 0 when the platens leave the tablet.
    pub contact_radius_mm: f64,
    /// Per contact, √(R_p (ω − ω_p) / 2) (mm), the analogue of science.md §3.4.
    pub mechanical_contact_radius_mm: f64,
}

/// The unloading branch at force F (N).
pub fn unloading_point(unl: &SphereUnloading, force_n: f64) -> UnloadingPoint {
    let w = unl.displacement_mm(force_n);
    let cap = (unl.unloading_curvature_radius_mm * (w - unl.residual_displacement_mm)).max(0.0);
    UnloadingPoint {
        displacement_mm: w,
        contact_radius_mm: cap.sqrt(),
        mechanical_contact_radius_mm: (0.5 * cap).sqrt(),
    }
}

/// The key of the unloading branch from `f_max` over the loading curves keyed `loading_key`.
pub fn unloading_key(loading_key: &str, f_max: f64) -> String {
    format!("{loading_key}|unload={f_max}")
}

/// The hysteresis branch the charts draw: the unloading branch from `params.unload_from_n`
/// sampled at the loading curves' forces below F_max and at F_max itself, with
/// the PDE read-outs (Eqs. 25–26) along it. Spheres only; `None` for a cylinder (Eq. 1 retraces
/// loading) or when nothing has been loaded.
pub fn compute_unloading_curves(
    params: &Params,
    loading: &Curves,
) -> Result<Option<Curves>, ModelError> {
    let f_max = params.unload_from_n;
    if params.shape != Shape::Sphere || f_max <= 0.0 {
        return Ok(None);
    }
    let law = SphereLaw::new(params.sphere_material(), params.yield_convention)?;
    let unl = law.unloading_from(f_max)?;
    let mut forces: Vec<f64> = loading
        .force_n
        .iter()
        .copied()
        .filter(|&f| f < f_max)
        .collect();
    forces.push(f_max);
    let mut out = Curves {
        key: unloading_key(&loading.key, f_max),
        ..Curves::default()
    };
    for &f in &forces {
        let p = unloading_point(&unl, f);
        let shape = sphere_shape(
            &SphereShapeInput {
                radius_mm: params.radius_mm,
                displacement_mm: p.displacement_mm,
                contact_radius_mm: p.contact_radius_mm,
            },
            params.modes,
            CURVE_SAMPLES,
        )?;
        out.force_n.push(f);
        out.displacement_mm.push(p.displacement_mm);
        out.contact_radius_mm.push(p.contact_radius_mm);
        out.pde_contact_radius_mm.push(shape.contact_radius_mm());
        out.height_mm.push(shape.full_height_mm());
    }
    Ok(Some(out))
}

/// The force above which the core flags the law as used outside its small-strain range, read off
/// the loading curves: ω/d > [`crate::contact::SPHERE_STRAIN_LIMIT`] (d = 2 r_s) for spheres,
/// |stroke|/h > [`crate::contact::CYLINDER_STROKE_LIMIT`] for cylinders (science.md §6.3), by
/// linear interpolation between samples. `None` when the curves stay inside.
pub fn validity_limit_force_n(params: &Params, curves: &Curves) -> Option<f64> {
    let (scale, limit) = match params.shape {
        Shape::Sphere => (2.0 * params.radius_mm, crate::contact::SPHERE_STRAIN_LIMIT),
        Shape::Cylinder => (params.height_mm, crate::contact::CYLINDER_STROKE_LIMIT),
    };
    let ratio = |w: f64| w.abs() / scale;
    let (f, w) = (&curves.force_n, &curves.displacement_mm);
    let i = w.iter().position(|&x| ratio(x) > limit)?;
    if i == 0 {
        return f.first().copied();
    }
    let (r0, r1) = (ratio(w[i - 1]), ratio(w[i]));
    let t = if r1 > r0 {
        (limit - r0) / (r1 - r0)
    } else {
        1.0
    };
    Some(f[i - 1] + t.clamp(0.0, 1.0) * (f[i] - f[i - 1]))
}
