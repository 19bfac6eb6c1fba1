//! What crosses to JS: plain serialisable views of params, outputs and curves.
//!
//! Field names are the scripting API's (`window.tabletSim.getState()`), documented in the README.

use serde::Serialize;

use crate::model::State;
use crate::params::{Kind, Notice, Params, PARAMS};

#[derive(Serialize)]
pub struct ParamRow {
    pub key: &'static str,
    pub label: &'static str,
    pub unit: &'static str,
    pub kind: &'static str,
    pub group: &'static str,
    pub essential: bool,
    pub help: &'static str,
    pub min: Option<f64>,
    pub max: Option<f64>,
    pub step: Option<f64>,
    pub log: bool,
    pub integer: bool,
    pub choices: Vec<Choice>,
}

#[derive(Serialize)]
pub struct Choice {
    pub id: &'static str,
    pub label: &'static str,
}

pub fn param_table() -> Vec<ParamRow> {
    PARAMS
        .iter()
        .map(|s| {
            let (kind, min, max, step, log, integer, choices) = match s.kind {
                Kind::Number {
                    min,
                    max,
                    step,
                    log,
                    integer,
                } => (
                    "number",
                    Some(min),
                    Some(max),
                    Some(step),
                    log,
                    integer,
                    Vec::new(),
                ),
                Kind::Choice(c) => (
                    "choice",
                    None,
                    None,
                    None,
                    false,
                    false,
                    c.iter().map(|&(id, label)| Choice { id, label }).collect(),
                ),
                Kind::Toggle => ("toggle", None, None, None, false, false, Vec::new()),
            };
            ParamRow {
                key: s.key,
                label: s.label,
                unit: s.unit,
                kind,
                group: s.group.id(),
                essential: s.essential,
                help: s.help,
                min,
                max,
                step,
                log,
                integer,
                choices,
            }
        })
        .collect()
}

/// Params under their URL keys, typed (numbers as numbers).
#[derive(Serialize)]
pub struct ParamsView {
    pub shape: &'static str,
    pub preset: &'static str,
    #[serde(rename = "E")]
    pub e: f64,
    pub nu: f64,
    pub sy: f64,
    pub r: f64,
    pub h: f64,
    #[serde(rename = "F")]
    pub f: f64,
    #[serde(rename = "yield")]
    pub yield_convention: &'static str,
    pub modes: usize,
    pub res: usize,
    pub fric: f64,
    pub cut: bool,
    pub az: f64,
    pub el: f64,
    pub zoom: f64,
    pub unload: f64,
}

impl From<&Params> for ParamsView {
    fn from(p: &Params) -> Self {
        ParamsView {
            shape: p.shape.id(),
            preset: p.preset.unwrap_or("custom"),
            e: p.youngs_modulus_mpa,
            nu: p.poisson_ratio,
            sy: p.micro_yield_strength_mpa,
            r: p.radius_mm,
            h: p.height_mm,
            f: p.force_n,
            yield_convention: p.yield_convention.id(),
            modes: p.modes,
            res: p.resolution,
            fric: p.friction,
            cut: p.cutaway,
            az: p.view_azimuth_deg,
            el: p.view_elevation_deg,
            zoom: p.view_zoom,
            unload: p.unload_from_n,
        }
    }
}

#[derive(Serialize)]
pub struct WarningView {
    pub id: &'static str,
    pub message: String,
}

#[derive(Serialize)]
pub struct NoticeView {
    pub key: String,
    pub message: String,
}

impl From<&Notice> for NoticeView {
    fn from(n: &Notice) -> Self {
        NoticeView {
            key: n.key.clone(),
            message: n.message.clone(),
        }
    }
}

#[derive(Serialize)]
pub struct CoefficientsView {
    pub a_00z_mm: f64,
    pub a_01z_mm: f64,
    pub a_02z_mm: f64,
    pub a_03z_mm: f64,
    pub a_1x_at_1_mm: f64,
    pub a_1y_at_1_mm: f64,
    pub b_1x_at_1_mm: f64,
    pub b_1y_at_1_mm: f64,
    pub max_higher_mode_mm: f64,
    pub max_remainder_mm: f64,
}

#[derive(Serialize)]
pub struct OutputsView {
    pub shape: &'static str,
    pub force_n: f64,
    /// `"loading"` or `"unloading"` (the sphere's elastic recovery from `unload`, science.md §3.7).
    pub branch: &'static str,
    /// F_max of the unloading branch (N), or `null` on the loading curve.
    pub unload_from_n: Option<f64>,
    pub displacement_mm: f64,
    pub contact_radius_mm: f64,
    pub mechanical_contact_radius_mm: Option<f64>,
    pub pde_contact_radius_mm: f64,
    pub height_mm: f64,
    pub yield_force_n: Option<f64>,
    pub yield_displacement_mm: Option<f64>,
    pub plastic_onset_force_n: Option<f64>,
    pub regime: &'static str,
    pub convention: &'static str,
    pub convention_description: &'static str,
    pub volume_mm3: f64,
    pub initial_volume_mm3: f64,
    pub cells: usize,
    pub triangles: usize,
    pub residual_displacement_mm: Option<f64>,
    pub energy_absorbed_nmm: Option<f64>,
    pub force_max_n: f64,
    pub coefficients: CoefficientsView,
    pub warnings: Vec<WarningView>,
}

impl OutputsView {
    pub fn new(s: &State, triangles: usize) -> Self {
        let c = &s.coefficients;
        OutputsView {
            shape: s.shape.id(),
            force_n: s.force_n,
            branch: if s.unloading_branch {
                "unloading"
            } else {
                "loading"
            },
            unload_from_n: if s.unloading_branch {
                s.unloading.as_ref().map(|u| u.max_force_n)
            } else {
                None
            },
            displacement_mm: s.displacement_mm,
            contact_radius_mm: s.contact_radius_mm,
            mechanical_contact_radius_mm: s.mechanical_contact_radius_mm,
            pde_contact_radius_mm: s.pde_contact_radius_mm,
            height_mm: s.height_mm,
            yield_force_n: s.yield_force_n,
            yield_displacement_mm: s.yield_displacement_mm,
            plastic_onset_force_n: s.plastic_onset_force_n,
            regime: s.regime.id(),
            convention: s.convention.id(),
            convention_description: s.convention.description(),
            volume_mm3: s.volume_mm3,
            initial_volume_mm3: s.initial_volume_mm3,
            cells: s.cells,
            triangles,
            residual_displacement_mm: s.unloading.as_ref().map(|u| u.residual_displacement_mm),
            energy_absorbed_nmm: s.unloading.as_ref().map(|u| u.energy_absorbed_nmm),
            force_max_n: s.force_max_n,
            coefficients: CoefficientsView {
                a_00z_mm: c.spine_z[0],
                a_01z_mm: c.spine_z[1],
                a_02z_mm: c.spine_z[2],
                a_03z_mm: c.spine_z[3],
                a_1x_at_1_mm: c.a_1x_at_1_mm,
                a_1y_at_1_mm: c.a_1y_at_1_mm,
                b_1x_at_1_mm: c.b_1x_at_1_mm,
                b_1y_at_1_mm: c.b_1y_at_1_mm,
                max_higher_mode_mm: c.max_higher_mode_mm,
                max_remainder_mm: c.max_remainder_mm,
            },
            warnings: s
                .warnings
                .iter()
                .map(|w| WarningView {
                    id: w.id(),
                    message: w.message(),
                })
                .collect(),
        }
    }
}
