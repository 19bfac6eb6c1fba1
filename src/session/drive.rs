//! The page's animated inputs as the session drives them: a played crush by its position, a
//! tablet of the batch by the fraction of its ramp. The page asks for a position; the forces are
//! the session's, so a locked or hidden force never reaches the page to be driven.
//!
//! ```text
//! crush of S steps to F_max: position p ∈ [0, S]; loading p ≤ S/2: F = F_max·p/(S/2), unload 0;
//!   unloading p > S/2: F = F_max·(S − p)/(S/2), unload = F_max; p ≥ S: F = 0
//! a tablet's ramp: t ∈ [0, 1], F = t·F_b (exactly F_b at t ≥ 1)
//! ```
//! Forces to 8 significant digits: a link of a frame's state stays short.

use crate::params::Notice;
use crate::text::{decimal_digits, read_typed_number, Arg, NoticeCode, Typed};

/// The key Play's maximum force is named by in its notices.
pub const PLAY_MAX_KEY: &str = "F_max";

/// Play's maximum force as typed (`text`, canonical or with a decimal comma), validated as a
/// parameter's field is: empty is the state's `default`; a number within (0, `limit`] is used;
/// anything else gives the default, or the limit, with the notice that says so (what was typed,
/// why, what is used).
pub fn play_max(text: &str, default: f64, limit: f64) -> (f64, Option<Notice>) {
    let t = text.trim();
    if t.is_empty() {
        return (default, None);
    }
    let n = |v: f64| Arg::Quantity {
        number: v,
        unit: "N",
    };
    let given: String = t.chars().take(40).collect();
    match read_typed_number(t) {
        Typed::Number(v) if v.is_finite() && v > 0.0 && v <= limit => (v, None),
        Typed::Number(v) if v.is_finite() => {
            let used = if v > limit { limit } else { default };
            let args = vec![
                ("key", Arg::text(PLAY_MAX_KEY)),
                (
                    "given",
                    Arg::Typed {
                        typed: v,
                        unit: "N",
                    },
                ),
                ("min", n(0.0)),
                ("max", n(limit)),
                ("used", n(used)),
            ];
            (
                used,
                Some(Notice::new(PLAY_MAX_KEY, NoticeCode::OutOfRange, args)),
            )
        }
        _ => {
            let args = vec![
                ("key", Arg::text(PLAY_MAX_KEY)),
                ("given", Arg::text(given)),
                ("used", n(default)),
            ];
            (
                default,
                Some(Notice::new(PLAY_MAX_KEY, NoticeCode::NotNumber, args)),
            )
        }
    }
}

/// The force and the unloading maximum at `position` of a crush of `steps` to `fmax` N.
pub fn crush_forces(position: f64, steps: f64, fmax: f64) -> (f64, f64) {
    let half = steps / 2.0;
    let position = position.clamp(0.0, steps);
    let f = if position <= half {
        fmax * position / half
    } else {
        fmax * (steps - position) / half
    };
    let force = if position >= steps {
        0.0
    } else {
        decimal_digits(f.clamp(0.0, fmax), 8)
    };
    let unload = if position <= half { 0.0 } else { fmax };
    (force, unload)
}

/// The force at fraction `t` of the ramp to `fb` N: exactly `fb` at the end.
pub fn ramp_force(t: f64, fb: f64) -> f64 {
    if t >= 1.0 {
        fb
    } else {
        decimal_digits(fb * t.max(0.0), 8)
    }
}

/// `x` > 0 rounded up to `digits` significant digits (at least `x`).
pub fn round_up(x: f64, digits: i32) -> f64 {
    if !(x.is_finite() && x > 0.0) {
        return x;
    }
    let unit = 10f64.powi(x.log10().floor() as i32 + 1 - digits);
    let up = (x / unit).ceil() * unit;
    let text = decimal_digits(up, digits as usize);
    if text >= x {
        text
    } else {
        up
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_crush_loads_to_its_maximum_and_unloads_to_zero() {
        assert_eq!(crush_forces(0.0, 80.0, 5.0), (0.0, 0.0));
        assert_eq!(crush_forces(20.0, 80.0, 5.0), (2.5, 0.0));
        assert_eq!(crush_forces(40.0, 80.0, 5.0), (5.0, 0.0));
        assert_eq!(crush_forces(60.0, 80.0, 5.0), (2.5, 5.0));
        assert_eq!(crush_forces(80.0, 80.0, 5.0), (0.0, 5.0));
        assert_eq!(crush_forces(-3.0, 80.0, 5.0), (0.0, 0.0));
        assert_eq!(ramp_force(0.5, 30.0), 15.0);
        assert_eq!(ramp_force(1.2, 29.123456789), 29.123456789);
        assert_eq!(ramp_force(-1.0, 30.0), 0.0);
        assert_eq!(round_up(127.75, 2), 130.0);
        assert_eq!(round_up(0.0123, 2), 0.013);
        assert_eq!(round_up(50.0, 2), 50.0);
        // Play's maximum, as a field: the default for none, the notice for a bad one.
        assert_eq!(play_max("", 2.5, 10.0), (2.5, None));
        assert_eq!(play_max("4", 2.5, 10.0), (4.0, None));
        assert_eq!(play_max("1,5", 2.5, 10.0), (1.5, None));
        for (typed, used, code) in [
            ("-3", 2.5, "out_of_range"),
            ("40", 10.0, "out_of_range"),
            ("abc", 2.5, "not_number"),
            ("0", 2.5, "out_of_range"),
        ] {
            let (v, notice) = play_max(typed, 2.5, 10.0);
            assert_eq!(v, used, "{typed}");
            let notice = notice.expect(typed);
            assert_eq!(notice.code.id(), code);
            assert!(notice.message.contains(typed), "{}", notice.message);
        }
    }
}
