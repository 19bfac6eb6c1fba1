//! What a change of the params does to what depends on them besides the state: a shape from a
//! file (kept, or left for the params' tablet) and a batch (kept, or cleared: it belongs to the
//! tablets it tested).

use crate::import::Imported;
use crate::model::{self, State};
use crate::params::key;
use crate::params::{self, Notice, Params};
use crate::text::{Arg, NoticeCode};

/// The keys whose change leaves an imported shape for the params' own tablet.
pub(super) fn shape_changed(a: &Params, b: &Params) -> bool {
    a.shape != b.shape
        || a.radius_mm != b.radius_mm
        || a.height_mm != b.height_mm
        || a.band_mm != b.band_mm
        || a.length_mm != b.length_mm
}

/// The keys whose values make the tablets of a batch what they are: its shape, size, material,
/// test and strengths. A change of one of them leaves the batch another tablet's.
fn makes_tablets(key: &str) -> bool {
    params::spec(key).is_some_and(|s| s.is_material())
        || [
            key::SHAPE,
            key::PRESET,
            key::BAND,
            key::L,
            key::TEST,
            key::M,
            key::SEED,
        ]
        .contains(&key)
}

/// A batch belongs to the tablets it tested (issue 31): a change of what makes them, by a change
/// that does not set the batch itself, clears it (and the tablet under the platens), saying so,
/// rather than recomputing it for tablets never tested. The notice, where `new` would.
pub(super) fn stale_batch(old: &Params, new: &Params, asked: &[String]) -> Option<Notice> {
    if old.batch == 0 || asked.iter().any(|k| k == key::BATCH || k == key::TABLET) {
        return None;
    }
    let changed = params::PARAMS
        .iter()
        .find(|s| makes_tablets(s.key) && s.get(old) != s.get(new))?;
    Some(Notice::new(
        changed.key,
        NoticeCode::BatchCleared,
        vec![
            ("n", Arg::text(old.batch.to_string())),
            ("key", Arg::text(changed.key)),
        ],
    ))
}

/// The state of an imported shape: the params' state (its material, its force) with the
/// solid's own read-outs, no contact law's warnings, nothing broken, no batch.
pub(super) fn imported_state(base: &State, imported: &Imported, params: &Params) -> State {
    let grid = model::grid(params);
    let (shape, volume_mm3) = (&imported.shape, imported.volume_mm3);
    State {
        height_mm: shape.full_height_mm(),
        volume_mm3,
        initial_volume_mm3: volume_mm3,
        coefficients: shape.solution().coefficients(),
        cells: shape.patches.len() * grid.u_divisions * grid.w_divisions * grid.v_divisions,
        warnings: Vec::new(),
        broken: false,
        batch: None,
        ..base.clone()
    }
}
