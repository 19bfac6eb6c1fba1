//! Table 1's presets as parameters, and the defaults of the settings that are no material's.

use super::key;
use crate::contact::{preset, LoadTest, Preset, Shape, SphereModel, YieldConvention, PRESETS};

use super::limits::default_force_n;
use super::table::{
    DEFAULT_BAND_MM, DEFAULT_LENGTH_MM, DEFAULT_SEED, DEFAULT_WEIBULL_MODULUS, PARAMS,
};
use super::Params;

/// The default preset: the paper's Kostrolith sphere, the one whose Table 1 entry is consistent.
pub const DEFAULT_PRESET: &str = "kostrolith-sphere";
const DEFAULT_MODES: usize = 1;
const DEFAULT_RESOLUTION: usize = 10;
const DEFAULT_AZIMUTH_DEG: f64 = 35.0;
const DEFAULT_ELEVATION_DEG: f64 = 20.0;

impl Default for Params {
    fn default() -> Self {
        let p = preset(DEFAULT_PRESET).expect("default preset exists");
        let mut params = Params::from_preset(p);
        params.force_n = default_force_n(&params);
        params
    }
}

impl Params {
    /// The material of a Table 1 preset (its rows' preset fields) with the other settings at
    /// their defaults (force 0).
    pub fn from_preset(p: &'static Preset) -> Self {
        let mut params = Params {
            shape: p.shape,
            preset: Some(p.id),
            // The material values follow from the rows' preset fields below.
            youngs_modulus_mpa: 0.0,
            poisson_ratio: 0.0,
            micro_yield_strength_mpa: 0.0,
            radius_mm: 0.0,
            height_mm: 0.0,
            force_n: 0.0,
            yield_convention: YieldConvention::default(),
            modes: DEFAULT_MODES,
            resolution: DEFAULT_RESOLUTION,
            cutaway: true,
            friction: 0.0,
            view_azimuth_deg: DEFAULT_AZIMUTH_DEG,
            view_elevation_deg: DEFAULT_ELEVATION_DEG,
            view_zoom: 1.0,
            unload_from_n: 0.0,
            test: LoadTest::Axial,
            tensile_strength_mpa: 0.0,
            sphere_model: SphereModel::Antonyuk,
            band_mm: DEFAULT_BAND_MM,
            length_mm: DEFAULT_LENGTH_MM,
            batch: 0,
            weibull_modulus: DEFAULT_WEIBULL_MODULUS,
            seed: DEFAULT_SEED,
            tablet: 0,
            spec_nominal_n: 0.0,
            spec_lower_n: 0.0,
            spec_upper_n: 0.0,
        };
        for s in PARAMS {
            if let Some(value) = s.preset {
                s.set(&mut params, value(p));
            }
        }
        params
    }

    pub(super) fn matches_preset(&self, p: &Preset) -> bool {
        PARAMS.iter().all(|s| {
            // A cylinder's preset describes the biconvex tablet's material too.
            if s.key == key::SHAPE {
                return p.shape.shares_material_with(self.shape);
            }
            s.preset.is_none_or(|value| s.get(self) == value(p))
        })
    }
}

/// The default preset, or for another shape the first preset of that shape.
pub(super) fn default_preset_for(shape: Option<Shape>) -> &'static Preset {
    let default = preset(DEFAULT_PRESET).unwrap_or(&PRESETS[0]);
    match shape {
        Some(s) if !default.shape.shares_material_with(s) => PRESETS
            .iter()
            .find(|p| p.shape.shares_material_with(s))
            .unwrap_or(default),
        _ => default,
    }
}
