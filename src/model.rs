//! `compute(&Params) -> Output`: the one pure function the page calls.
//!
//! Contact law → displacement, contact radius, regime → boundary curves → Bloor–Wilson solution →
//! solid mesh and read-outs; and, per material, the theory curves the charts draw. No I/O, no
//! clock, no globals. The curves depend on the material only, so [`Curves::key`] tells a caller
//! when it may keep the ones it has (the page does, while a force is dragged).

use crate::contact::stress::StressFigures;
use crate::contact::{Batch, ContactError, CylinderLaw, LoadTest, Specification, SphereModel};
use crate::contact::{Regime, Series, Shape, SphereUnloading, ValidityWarning, YieldConvention};
use crate::mesh::TriangleMesh;
use crate::params::{force_limit_n, force_max_n, Effect, Params};
use crate::pde::{Coefficients, PdeError, SolidGrid};
use crate::shape::{
    biconvex_shape, biconvex_volume_mm3, capsule_volume_mm3, cylinder_shape, elongated_shape,
    oval_volume_mm3, sphere_shape, BiconvexShapeInput, CylinderShapeInput, ElongatedShapeInput,
    Outline, SphereShapeInput, TabletShape,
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
    /// Diametral: the Hertz line-contact half-width b at min(F, F_b) (its one output).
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
    /// Cells of the PDE solid on its u × w × v grid, for each patch (for the sphere: the mirrored
    /// hemisphere's).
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
    /// The test that applies (spheres: always axial).
    pub test: LoadTest,
    /// The sphere law in use (spheres, biconvex crowns axially); `None` for the cylinder law
    /// and the diametral test.
    pub law: Option<SphereModel>,
    /// Biconvex: the cup radius R_cup, the crown's r_s (mm).
    pub cup_radius_mm: Option<f64>,
    /// Diametral: σ_t at the centre at the current force, capped at the breaking force once
    /// broken (MPa): Fell–Newton, or Pitt for biconvex.
    pub tensile_stress_mpa: Option<f64>,
    /// Diametral: the force at which the tablet under the platens breaks (N).
    pub breaking_force_n: Option<f64>,
    /// Diametral: the strength of the tablet under the platens (σ_0 or its Weibull draw, MPa).
    pub tablet_strength_mpa: Option<f64>,
    /// Diametral and F ≥ F_b.
    pub broken: bool,
    /// The stress map's figures (issue 34): the disc's or the Hertz field's.
    pub stress: StressFigures,
    /// The batch's breaking forces and summary, when `batch` > 0 (the diametral test).
    pub batch: Option<Batch>,
    /// The batch's specification (issue 33): its verdict and each tablet's standing.
    pub spec: Specification,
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
    /// Diametral: where the curves end, the breaking force F_b (N), for the chart's marker.
    pub breaking_force_n: Option<f64>,
}

impl Curves {
    /// The columns under the names the page and the chart table ([`crate::report::CHARTS`])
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
    let (mut state, shape) = if params.is_diametral() {
        diametral_state(params)?
    } else {
        match params.shape {
            Shape::Sphere | Shape::Biconvex => sphere_state(params)?,
            // An elongated tablet is never loaded axially (Shape::has_axial_law).
            Shape::Cylinder | Shape::Capsule | Shape::Oval => cylinder_state(params)?,
        }
    };
    // The batch is the breaking-force test's (a sphere is always loaded axially): an axial
    // state has none, so it offers no batch CSV either.
    state.batch = batch_of(params);
    Ok((state, shape))
}

/// The batch of the breaking-force test of `params` (its own, or a kept one's: issue 23): `None`
/// in an axial test or for `batch` = 0.
pub fn batch_of(params: &Params) -> Option<Batch> {
    if !params.is_diametral() {
        return None;
    }
    Batch::test(
        &params.tablet_geometry(),
        params.tensile_strength_mpa,
        params.weibull_modulus,
        params.seed,
        params.batch,
    )
}

/// A state with the fields every branch shares; the branch fills in the rest.
fn base_state(params: &Params, shape: &TabletShape) -> State {
    let grid = grid(params);
    State {
        shape: params.shape,
        force_n: params.force_n,
        unloading_branch: false,
        displacement_mm: 0.0,
        contact_radius_mm: shape.contact_radius_mm(),
        mechanical_contact_radius_mm: None,
        pde_contact_radius_mm: shape.contact_radius_mm(),
        height_mm: shape.full_height_mm(),
        yield_force_n: None,
        yield_displacement_mm: None,
        plastic_onset_force_n: None,
        regime: Regime::Linear,
        convention: params.yield_convention,
        volume_mm3: shape.volume_mm3(),
        initial_volume_mm3: initial_volume_mm3(params),
        cells: shape.patches.len() * grid.u_divisions * grid.w_divisions * grid.v_divisions,
        coefficients: shape.solution().coefficients(),
        unloading: None,
        warnings: Vec::new(),
        force_max_n: force_max_n(params),
        force_limit_n: force_limit_n(params),
        triangles: 0,
        test: params.effective_test(),
        law: None,
        cup_radius_mm: (params.shape == Shape::Biconvex).then(|| params.cup_radius_mm()),
        tensile_stress_mpa: None,
        breaking_force_n: None,
        tablet_strength_mpa: None,
        broken: false,
        batch: None,
        spec: params.specification(),
        stress: StressFigures::default(),
    }
}

/// The volume before loading: sphere, cylinder, band plus two caps, capsule or oval.
fn initial_volume_mm3(params: &Params) -> f64 {
    let (r, h) = (params.radius_mm, params.height_mm);
    match params.shape {
        Shape::Sphere => 4.0 / 3.0 * std::f64::consts::PI * r * r * r,
        Shape::Cylinder => std::f64::consts::PI * r * r * h,
        Shape::Biconvex => biconvex_volume_mm3(r, h, params.band_mm),
        Shape::Capsule => capsule_volume_mm3(params.length_mm, r, h, params.band_mm),
        Shape::Oval => oval_volume_mm3(params.length_mm, r, h, params.band_mm),
    }
}

/// The PDE solid of a biconvex tablet at axial displacement ω with flat radius r_c.
fn biconvex_solid(params: &Params, omega: f64, rc: f64) -> Result<TabletShape, PdeError> {
    biconvex_shape(
        &BiconvexShapeInput {
            radius_mm: params.radius_mm,
            thickness_mm: params.height_mm,
            band_mm: params.band_mm,
            displacement_mm: omega,
            contact_radius_mm: rc.min(params.radius_mm),
        },
        params.modes,
        CURVE_SAMPLES,
    )
}

/// The solid of a sphere law's state: the sphere, or the biconvex tablet's crowns.
fn sphere_law_solid(params: &Params, omega: f64, rc: f64) -> Result<TabletShape, PdeError> {
    match params.shape {
        Shape::Biconvex => biconvex_solid(params, omega, rc),
        _ => sphere_shape(
            &SphereShapeInput {
                radius_mm: params.radius_mm,
                displacement_mm: omega,
                contact_radius_mm: rc,
            },
            params.modes,
            CURVE_SAMPLES,
        ),
    }
}

/// A sphere, or a biconvex tablet loaded axially: its crown as a sphere of the cup radius.
fn sphere_state(params: &Params) -> Result<(State, TabletShape), ModelError> {
    let law = params.sphere_law()?;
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
    let shape = sphere_law_solid(params, contact.displacement_mm, contact.contact_radius_mm)?;
    let mut state = base_state(params, &shape);
    if params.shape == Shape::Biconvex {
        contact.warnings.push(ValidityWarning::CrownAsSphere {
            cup_radius_mm: params.cup_radius_mm(),
        });
        // The dome ends at the band: r_c = c (or ω = h − W, the two cup depths).
        let ratio = contact.contact_radius_mm / params.radius_mm;
        let depths = params.height_mm - params.band_mm;
        if ratio >= 1.0 || contact.displacement_mm >= depths {
            contact
                .warnings
                .push(ValidityWarning::CrownBeyondDome { ratio });
        }
    }
    state.unloading_branch = unloading_branch;
    state.displacement_mm = contact.displacement_mm;
    state.contact_radius_mm = contact.contact_radius_mm;
    state.mechanical_contact_radius_mm = Some(contact.mechanical_contact_radius_mm);
    state.yield_force_n = Some(law.yield_force_n());
    state.yield_displacement_mm = Some(law.yield_displacement_mm());
    state.plastic_onset_force_n = Some(law.plastic_onset_force_n());
    state.regime = contact.regime;
    state.convention = law.convention();
    state.unloading = unloading;
    state.warnings = contact.warnings;
    state.law = Some(law.model());
    if params.shape == Shape::Sphere && !unloading_branch {
        let (f, r, nu) = (params.force_n, params.radius_mm, params.poisson_ratio);
        state.stress = StressFigures::hertz(f, r, law.hertz_displacement_mm(f)?, nu);
    }
    Ok((state, shape))
}

/// A flat-faced cylinder loaded axially: Eq. 1.
fn cylinder_state(params: &Params) -> Result<(State, TabletShape), ModelError> {
    let law = CylinderLaw::new(params.cylinder_material())?;
    let contact = law.state(params.force_n)?;
    let shape = cylinder_solid(params, contact.stroke_mm)?;
    let mut state = base_state(params, &shape);
    // Eq. 1 is linear and reversible: unloading retraces loading.
    state.displacement_mm = contact.stroke_mm;
    state.regime = contact.regime;
    state.warnings = contact.warnings;
    Ok((state, shape))
}

/// The PDE solid of a capsule or oval tablet at rest (its diametral approach is microscopic).
fn elongated_solid(params: &Params, outline: Outline) -> Result<TabletShape, PdeError> {
    elongated_shape(
        &ElongatedShapeInput {
            outline,
            length_mm: params.length_mm,
            radius_mm: params.radius_mm,
            thickness_mm: params.height_mm,
            band_mm: params.band_mm.min(params.height_mm),
        },
        params.modes,
        CURVE_SAMPLES,
    )
}

fn cylinder_solid(params: &Params, stroke_mm: f64) -> Result<TabletShape, PdeError> {
    cylinder_shape(
        &CylinderShapeInput {
            radius_mm: params.radius_mm,
            height_mm: params.height_mm,
            stroke_mm,
            friction: params.friction,
        },
        params.modes,
        CURVE_SAMPLES,
    )
}

/// The diametral test at one force: line contact, approach, centre stress; broken at F ≥ F_b.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DiametralPoint {
    pub approach_mm: f64,
    pub half_width_mm: f64,
    pub tensile_stress_mpa: f64,
}

/// The diametral test's numbers at force F (mm, MPa), for a tablet of `params`' geometry. An
/// elongated tablet has no law for its approach and contact width (contact/diametral.rs): they
/// are 0, and its state's readouts leave them out.
pub fn diametral_point(params: &Params, force_n: f64) -> Option<DiametralPoint> {
    let tablet = params.tablet_geometry();
    if tablet.is_elongated() {
        return Some(DiametralPoint {
            approach_mm: 0.0,
            half_width_mm: 0.0,
            tensile_stress_mpa: tablet.tensile_stress_mpa(force_n)?,
        });
    }
    let e_star =
        crate::contact::effective_modulus_mpa(params.youngs_modulus_mpa, params.poisson_ratio);
    Some(DiametralPoint {
        approach_mm: tablet.approach_mm(params.youngs_modulus_mpa, params.poisson_ratio, force_n),
        half_width_mm: tablet.contact_half_width_mm(e_star, force_n),
        tensile_stress_mpa: tablet.tensile_stress_mpa(force_n)?,
    })
}

/// A round tablet on its edge (issue 14). The solid is the unloaded tablet (the approach is
/// elastic and microscopic); past F_b the tablet is broken and its numbers stay those at F_b.
fn diametral_state(params: &Params) -> Result<(State, TabletShape), ModelError> {
    let shape = match params.shape {
        Shape::Biconvex => biconvex_solid(params, 0.0, 0.0)?,
        Shape::Capsule => elongated_solid(params, Outline::Capsule)?,
        Shape::Oval => elongated_solid(params, Outline::Oval)?,
        _ => cylinder_solid(params, 0.0)?,
    };
    let mut state = base_state(params, &shape);
    let tablet = params.tablet_geometry();
    let f_b = params.breaking_force_n().ok_or(ContactError {
        parameter: "band_mm",
        value: params.band_mm,
        allowed: "a band thick enough that Pitt's formula is positive",
    })?;
    let f = params.force_n.min(f_b);
    let point = diametral_point(params, f).ok_or(ContactError {
        parameter: "force_n",
        value: params.force_n,
        allowed: "a force the diametral formulas take",
    })?;
    state.displacement_mm = point.approach_mm;
    state.contact_radius_mm = point.half_width_mm;
    state.height_mm = tablet.diameter_mm - point.approach_mm;
    // The contact's regime and its plastic-flattening warning follow one rule; an elongated
    // tablet has no contact law, and the fit it is tested by assumes an elastic tablet.
    state.regime = if tablet.is_elongated() {
        Regime::Elastic
    } else {
        tablet.contact_regime(f, point.half_width_mm, params.micro_yield_strength_mpa)
    };
    state.tensile_stress_mpa = Some(point.tensile_stress_mpa);
    state.breaking_force_n = Some(f_b);
    state.tablet_strength_mpa = Some(params.tablet_strength_mpa());
    state.broken = params.force_n >= f_b;
    state.stress = StressFigures::disc(f, &tablet, point.half_width_mm);
    state.warnings = tablet.warnings(f, point.half_width_mm, params.micro_yield_strength_mpa);
    Ok((state, shape))
}

/// The theory curves over [0, force_max_n] and the PDE read-outs along them; diametral: over
/// [0, F_b], where the tablet breaks.
pub fn compute_curves(params: &Params) -> Result<Curves, ModelError> {
    compute_curves_sampled(params, Sampling::default())
}

/// How the curves are sampled where a page hides a point they would mark (issue 31): their
/// samples, as a chart's data table lists them, would say it.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Sampling {
    /// A diametral test's curves run past the break to the charts' range (the breaking force is
    /// hidden): the intact contact's curves, no end at F_b.
    pub past_break: bool,
    /// A sphere law's curves are uniform in ω, with no points at the yield nor a cluster
    /// around it (the yield point is hidden).
    pub no_yield_points: bool,
}

/// The theory curves, sampled as `sampling` says.
pub fn compute_curves_sampled(params: &Params, sampling: Sampling) -> Result<Curves, ModelError> {
    let max = force_max_n(params);
    let key = Curves::key_of(params);
    if params.is_diametral() {
        return Ok(diametral_curves(params, key, sampling.past_break));
    }
    match params.shape {
        Shape::Sphere | Shape::Biconvex => {
            let law = params.sphere_law()?;
            let Series {
                force_n,
                displacement_mm,
                contact_radius_mm,
            } = law.loading_curve_sampled(max, CURVE_POINTS, !sampling.no_yield_points);
            let mut pde_contact_radius_mm = Vec::with_capacity(force_n.len());
            let mut height_mm = Vec::with_capacity(force_n.len());
            for (&omega, &rc) in displacement_mm.iter().zip(&contact_radius_mm) {
                let shape = sphere_law_solid(params, omega, rc)?;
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
                breaking_force_n: None,
            })
        }
        // An elongated tablet is never loaded axially (Shape::has_axial_law).
        Shape::Cylinder | Shape::Capsule | Shape::Oval => {
            let law = CylinderLaw::new(params.cylinder_material())?;
            let Series {
                force_n,
                displacement_mm,
                ..
            } = law.loading_curve(max, CURVE_POINTS);
            let mut pde_contact_radius_mm = Vec::with_capacity(force_n.len());
            let mut height_mm = Vec::with_capacity(force_n.len());
            for &stroke in &displacement_mm {
                let shape = cylinder_solid(params, stroke)?;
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
                breaking_force_n: None,
            })
        }
    }
}

/// The diametral test from F = 0 to F_b: the approach, the contact half-width (in the contact
/// radius column, which the "radius" chart draws) and the loaded diameter D − Δ (in the height
/// column). The force samples end at F_b exactly.
fn diametral_curves(params: &Params, key: String, past_break: bool) -> Curves {
    let mut c = Curves {
        key,
        ..Curves::default()
    };
    let Some(f_b) = params
        .breaking_force_n()
        .filter(|f| f.is_finite() && *f > 0.0)
    else {
        return c;
    };
    let last = if past_break {
        force_max_n(params)
    } else {
        c.breaking_force_n = Some(f_b);
        f_b
    };
    if params.shape.is_elongated() {
        // No law for an elongated tablet's approach or contact width: no curves to draw.
        return c;
    }
    let d = 2.0 * params.radius_mm;
    for i in 0..CURVE_POINTS {
        let f = last * i as f64 / (CURVE_POINTS - 1) as f64;
        if let Some(p) = diametral_point(params, f) {
            c.force_n.push(f);
            c.displacement_mm.push(p.approach_mm);
            c.contact_radius_mm.push(p.half_width_mm);
            c.height_mm.push(d - p.approach_mm);
        }
    }
    c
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
    let law = params.sphere_law()?;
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
    if params.is_diametral() {
        return None;
    }
    let (scale, limit) = match params.shape {
        Shape::Sphere | Shape::Biconvex => (
            2.0 * params.sphere_radius_mm(),
            crate::contact::SPHERE_STRAIN_LIMIT,
        ),
        Shape::Cylinder | Shape::Capsule | Shape::Oval => {
            (params.height_mm, crate::contact::CYLINDER_STROKE_LIMIT)
        }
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
