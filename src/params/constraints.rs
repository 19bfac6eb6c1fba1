//! Cross-field rules: values that are valid alone but not together are moved, with a notice.

use super::key;
use crate::contact::{LoadTest, Orientation, Shape, Tablet, ELONGATED_MIN_ASPECT};
use crate::text::{round_sig, Arg, NoticeCode};

use super::{Notice, Params};

/// A notice of `code` for `key`, whose given value (as typed, mm) was replaced: `given` and
/// the template's other arguments.
fn given_mm_notice(
    key: &'static str,
    code: NoticeCode,
    given_mm: f64,
    mut args: Vec<(&'static str, Arg)>,
) -> Notice {
    args.insert(
        0,
        (
            "given",
            Arg::Typed {
                typed: given_mm,
                unit: "mm",
            },
        ),
    );
    Notice::new(key, code, args)
}

/// A biconvex tablet's band must be thinner than the tablet, and in the diametral test thick
/// enough for Pitt's fit to give a stress. Each rule moves only the key that breaks it, with a
/// notice: the band, or the height where no band thinner than the tablet would do.
pub(super) fn keep_band_inside(params: &mut Params, notices: &mut Vec<Notice>) {
    let mm = |number: f64| Arg::Quantity { number, unit: "mm" };
    if params.shape.is_elongated() && params.band_mm > params.height_mm {
        // A capsule or oval may be flat-faced (W = h), not thicker than itself.
        notices.push(given_mm_notice(
            key::BAND,
            NoticeCode::BandOverThickness,
            params.band_mm,
            vec![
                ("height", mm(params.height_mm)),
                ("used", mm(params.height_mm)),
            ],
        ));
        params.band_mm = params.height_mm;
    }
    let domed = params.shape == Shape::Biconvex
        || (params.shape.is_elongated() && params.band_mm < params.height_mm);
    if !domed {
        return;
    }
    // A band too thick is set to 2/3 of h (domes of h/6).
    const BAND_FRACTION: f64 = 2.0 / 3.0;
    let diameter_mm = 2.0 * params.radius_mm;
    // Pitt's bracket (2.84 t/D − 0.126 t/W + 3.15 W/D + 0.01) needs W above its root W₀(D, t).
    // Where even W = 0.9 h is not enough, the tablet is too thin for the fit whatever its band:
    // h rises to where W = 2/3 h is enough, with 5 % to spare (3 digits round by ≤ 0.5 %).
    if params.is_diametral() && params.height_mm <= Tablet::pitt_min_thickness_mm(diameter_mm, 0.9)
    {
        let target = Tablet::pitt_min_thickness_mm(diameter_mm, BAND_FRACTION) * 1.05;
        let used = round_sig(target, 3);
        notices.push(given_mm_notice(
            key::H,
            NoticeCode::HeightTooThin,
            params.height_mm,
            vec![("diameter", mm(diameter_mm)), ("used", mm(used))],
        ));
        params.height_mm = used;
    }
    let (given, h) = (params.band_mm, params.height_mm);
    let mut code = None;
    if params.shape == Shape::Biconvex && params.band_mm >= h {
        params.band_mm = round_sig(h * BAND_FRACTION, 3);
        code = Some(NoticeCode::BandTooThick);
    }
    // A band too thin for the fit goes to the thin edge of the fitted range (W/D = 0.06), or past
    // the bracket's root, below 2/3 h; or, where the root is above 2/3 h, halfway from it to h.
    let geometry = params.tablet_geometry();
    if params.is_diametral() && geometry.pitt_bracket().is_some_and(|k| k <= 0.0) {
        let root = geometry.pitt_band_root_mm();
        let cap = if root < 0.95 * BAND_FRACTION * h {
            BAND_FRACTION * h
        } else {
            0.5 * (root + h)
        };
        let wanted = round_sig((0.06 * diameter_mm).max(1.5 * root), 3);
        let rounded_cap = round_sig(cap, 3);
        params.band_mm = if wanted < cap {
            wanted
        } else if rounded_cap > root && rounded_cap < h {
            rounded_cap
        } else {
            cap
        };
        code = code.or(Some(NoticeCode::BandTooThin));
    }
    let used = params.band_mm;
    match code {
        Some(NoticeCode::BandTooThick) => notices.push(given_mm_notice(
            key::BAND,
            NoticeCode::BandTooThick,
            given,
            vec![("height", mm(h)), ("used", mm(used))],
        )),
        Some(code) => notices.push(given_mm_notice(
            key::BAND,
            code,
            given,
            vec![("used", mm(used))],
        )),
        None => {}
    }
}

/// The tablet under the platens is the nominal one (0) or one of the batch: `tablet ≤ batch`,
/// else it is set to the batch's last, with a notice (the batch's range, not the row's).
pub(super) fn keep_tablet_in_batch(params: &mut Params, notices: &mut Vec<Notice>) {
    if params.tablet <= params.batch {
        return;
    }
    notices.push(out_of_range(
        key::TABLET,
        "",
        params.tablet as f64,
        (0.0, params.batch as f64),
        params.batch as f64,
    ));
    params.tablet = params.batch;
}

/// The out-of-range notice of `key`, whose `given` value (in `unit`) is outside the `(min, max)`
/// that other fields leave it, and `used` in its place.
fn out_of_range(
    key: &'static str,
    unit: &'static str,
    given: f64,
    range: (f64, f64),
    used: f64,
) -> Notice {
    let quantity = |number: f64| Arg::Quantity { number, unit };
    Notice::new(
        key,
        NoticeCode::OutOfRange,
        vec![
            ("key", Arg::text(key)),
            ("given", Arg::Typed { typed: given, unit }),
            ("min", quantity(range.0)),
            ("max", quantity(range.1)),
            ("used", quantity(used)),
        ],
    )
}

/// A specification's upper limit is not below its lower one: a lower `hi` is raised to `lo`,
/// with a notice on `hi` (the range the lower limit leaves, as for the tablet in the batch).
pub(super) fn keep_limits_ordered(params: &mut Params, notices: &mut Vec<Notice>) {
    let spec = params.specification();
    let (Some(lower), Some(upper)) = (spec.lower_n, spec.upper_n) else {
        return;
    };
    if upper >= lower {
        return;
    }
    notices.push(out_of_range(
        key::HI,
        "N",
        upper,
        (lower, super::SPEC_MAX_N),
        lower,
    ));
    params.spec_upper_n = lower;
}

/// What a link asked of an elongated tablet's test, as given: `test=` and `orient=`.
#[derive(Clone, Copy, Default)]
pub(super) struct Asked<'a> {
    pub test: Option<&'a str>,
    pub orient: Option<&'a str>,
}

/// An elongated tablet (capsule, oval) is at least [`ELONGATED_MIN_ASPECT`] times as long as it
/// is wide: Pitt & Heasley's (2013) formula holds from there, and no published form is known
/// for shorter ones. A shorter `L` is raised to 1.7·D (3 digits, rounded up), with a notice.
/// And it is tested across its short axis only ([`Shape::has_axial_law`]): the test becomes
/// the diametral one, with a notice when `test=axial` was asked for (`asked.test`); across
/// its width, with a notice when `orient=length` was asked for (`asked.orient`).
pub(super) fn keep_elongated(params: &mut Params, asked: Asked, notices: &mut Vec<Notice>) {
    if !params.shape.is_elongated() {
        return;
    }
    if asked.orient.and_then(Orientation::from_id) == Some(Orientation::AlongLength) {
        notices.push(Notice::new(
            key::ORIENT,
            NoticeCode::LengthwiseNoLaw,
            vec![("shape", Arg::text(params.shape.id()))],
        ));
    }
    if !params.shape.has_axial_law() && params.test != LoadTest::Diametral {
        if asked.test == Some(LoadTest::Axial.id()) {
            notices.push(Notice::new(
                key::TEST,
                NoticeCode::AxialNotForElongated,
                vec![("shape", Arg::text(params.shape.id()))],
            ));
        }
        params.test = LoadTest::Diametral;
    }
    let width = 2.0 * params.radius_mm;
    let shortest = ELONGATED_MIN_ASPECT * width;
    if params.length_mm < shortest * (1.0 - 1e-12) {
        let mm = |number: f64| Arg::Quantity { number, unit: "mm" };
        // Three digits, rounded up so the ratio stays at or above 1.7.
        let rounded = round_sig(shortest, 3);
        let used = if rounded < shortest {
            rounded + 10f64.powi(shortest.log10().floor() as i32 - 2)
        } else {
            rounded
        };
        notices.push(given_mm_notice(
            key::L,
            NoticeCode::LengthTooShort,
            params.length_mm,
            vec![("width", mm(width)), ("used", mm(used))],
        ));
        params.length_mm = used;
    }
}
