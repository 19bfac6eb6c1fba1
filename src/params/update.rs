//! A partial change merged over the current state, through the same parser.

use super::key;
use crate::contact::{preset, Shape};

use super::limits::force_limit_n;
use super::parse::parse;
use super::presets::default_preset_for;
use super::table::PARAMS;
use super::{Notice, Params};

/// Applies a partial update (from a control or the scripting API) over the current state, through
/// the same [`parse`] as a URL. Choosing a preset or another shape loads that material and resets
/// the force to its default for it; changing one material value keeps the rest.
pub fn update(current: &Params, partial: &[(String, String)]) -> (Params, Vec<Notice>) {
    let given = |k: &str| partial.iter().any(|(key, _)| key == k);
    let material_given = PARAMS.iter().any(|s| s.is_material() && given(s.key));
    let new_preset = partial
        .iter()
        .rev()
        .find(|(k, _)| k == key::PRESET)
        .map(|(_, v)| v.as_str())
        .filter(|v| preset(v).is_some() && Some(*v) != current.preset);
    let new_shape = partial
        .iter()
        .rev()
        .find(|(k, _)| k == key::SHAPE)
        .and_then(|(_, v)| Shape::from_id(v))
        .filter(|s| *s != current.shape);
    let reload_material = new_preset.is_some() || new_shape.is_some();

    let mut pairs: Vec<(String, String)> = PARAMS
        .iter()
        .filter(|s| {
            // A new material replaces the old one, its forces and its preset.
            if reload_material && (s.is_material() || s.force || s.key == key::PRESET) {
                return false;
            }
            // A force set on its own (slider, chart, API) is a force on the loading curve.
            if s.key == key::UNLOAD && given(key::F) && !given(key::UNLOAD) {
                return false;
            }
            // A material value given alone turns the preset into a custom material.
            !(s.key == key::PRESET && material_given)
        })
        .map(|s| (s.key.to_string(), s.text(current)))
        .collect();
    if let (Some(s), None) = (new_shape, new_preset) {
        if !given(key::PRESET) {
            // A cylinder's preset stays for the biconvex tablet (and back): same material.
            let kept = current
                .preset
                .and_then(preset)
                .filter(|p| p.shape.shares_material_with(s));
            let p = kept.unwrap_or_else(|| default_preset_for(Some(s)));
            pairs.push((key::PRESET.into(), p.id.into()));
        }
    }
    pairs.extend(partial.iter().cloned());
    let (mut params, notices) = parse(&pairs);
    if !given(key::F) && !reload_material {
        // Keep the force, inside the new material's limit (the limit itself moved).
        params.force_n = current.force_n.clamp(0.0, force_limit_n(&params));
    }
    (params, notices)
}
