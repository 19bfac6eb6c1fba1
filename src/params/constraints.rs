//! Cross-field rules: values that are valid alone but not together are moved, with a notice.

use crate::contact::Shape;
use crate::text::{round_sig, Arg, NoticeCode};

use super::{Notice, Params};

/// A biconvex tablet's band must be thinner than the tablet: a band as thick as h or thicker is
/// set to 2/3 of h (domes of h/6), with a notice.
pub(super) fn keep_band_inside(params: &mut Params, notices: &mut Vec<Notice>) {
    if params.shape == Shape::Biconvex && params.band_mm >= params.height_mm {
        let used = round_sig(params.height_mm * 2.0 / 3.0, 3);
        let mm = |number: f64| Arg::Quantity { number, unit: "mm" };
        notices.push(Notice::new(
            "band",
            NoticeCode::BandTooThick,
            vec![
                ("given", mm(params.band_mm)),
                ("height", mm(params.height_mm)),
                ("used", mm(used)),
            ],
        ));
        params.band_mm = used;
    }
    // Pitt's bracket (2.84 t/D − 0.126 t/W + 3.15 W/D + 0.01) turns ≤ 0 for a band this thin: the
    // fit gives no stress, and the state could not be computed. The band goes to the thin edge
    // of the fitted range (W/D = 0.06), or past the bracket's root, so the rest of the link holds.
    let geometry = params.tablet_geometry();
    if params.is_diametral() && geometry.pitt_bracket().is_some_and(|k| k <= 0.0) {
        let (d, t) = (geometry.diameter_mm, geometry.thickness_mm);
        // The bracket's root in W: (3.15/D) W² + (2.84 t/D + 0.01) W − 0.126 t = 0.
        let (a, b, c) = (3.15 / d, 2.84 * t / d + 0.01, -0.126 * t);
        let root = (-b + (b * b - 4.0 * a * c).sqrt()) / (2.0 * a);
        let used = round_sig((0.06 * d).max(1.5 * root), 3).min(params.height_mm * 2.0 / 3.0);
        let mm = |number: f64| Arg::Quantity { number, unit: "mm" };
        notices.push(Notice::new(
            "band",
            NoticeCode::BandTooThin,
            vec![("given", mm(params.band_mm)), ("used", mm(used))],
        ));
        params.band_mm = used;
    }
}
