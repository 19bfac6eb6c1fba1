//! Numbers a student can read: a readout that is zero to the scale of its quantity reads 0.
//! Float noise (4.4e-16 mm of PDE contact radius at F = 0, a 9.9e-32 mm coefficient) is no
//! reading; the API's `outputs` keep the exact values.

use crate::model::State;
use crate::report::Out;
use crate::units::Unit;

/// A value within this fraction of its quantity's scale is zero: far above the round-off of
/// the laws and the PDE solve (≲ 1e-13 of the tablet's size), far below the 4 digits a readout
/// shows of any reading the model gives at a force above 0.
pub const ZERO_TO_SCALE: f64 = 1e-12;

/// The scale of a quantity in `unit` in this state: the tablet's size (the cube root of its
/// initial volume) for lengths, its volume, the slider's force range, their product for
/// energies; `None` for a ratio, a count or a stress (no zero snapping).
fn scale_of(unit: Unit, state: &State) -> Option<f64> {
    let length_mm = state.initial_volume_mm3.cbrt();
    let scale = match unit {
        Unit::Mm => length_mm,
        Unit::Mm3 => state.initial_volume_mm3,
        Unit::N => state.force_max_n,
        Unit::Nmm => state.force_max_n * length_mm,
        Unit::None | Unit::Mpa | Unit::Percent => return None,
    };
    (scale.is_finite() && scale > 0.0).then_some(scale)
}

/// `value` as a readout shows it: 0 where it is zero to the scale of its quantity.
pub fn readable(value: Out, unit: Unit, state: &State) -> Out {
    match (value, scale_of(unit, state)) {
        (Out::Number(v), Some(scale)) if v.abs() <= ZERO_TO_SCALE * scale => Out::Number(0.0),
        (value, _) => value,
    }
}
