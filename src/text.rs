//! The leaf of message text: template arguments ([`Arg`], [`Args`]), the one-pass template
//! filler ([`render`]), the number formats of notices ([`notice_number`], [`round_sig`]), the
//! one reader of decimal numbers ([`parse_number`]) and the notice codes ([`NoticeCode`]) with
//! their English templates.
//!
//! It imports nothing of the crate, so every layer may use it: the laws build their warnings'
//! arguments here, the parameter parser its notices, the catalogue (`crate::i18n`, on top)
//! lists the templates by the ids derived here.

use serde::Serialize;

/// An argument of a template: the page formats numbers in its language.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(untagged)]
pub enum Arg {
    /// Said as it is (an id, a key, echoed input, an error of a law).
    Text(String),
    /// A number, to 4 significant digits (`0.05806`, `1e-7`).
    Number(f64),
    /// A number with a fixed count of decimals (`20.2` %).
    Fixed { number: f64, decimals: u8 },
    /// A number with its unit (`1.5 MPa`).
    Quantity { number: f64, unit: &'static str },
    /// A number the user typed, echoed as typed (not rounded as the other numbers), with its
    /// unit (`""` for none).
    Typed { typed: f64, unit: &'static str },
}

impl Arg {
    pub fn text(s: impl Into<String>) -> Arg {
        Arg::Text(s.into())
    }

    /// A value echoed back from the input or the state (`kept`, `used`): a number as a number
    /// given (at most 6 significant digits), anything else as text.
    pub fn echo(s: &str) -> Arg {
        match parse_number(s.trim()) {
            Some(v) if v.is_finite() => Arg::Typed { typed: v, unit: "" },
            _ => Arg::Text(s.to_string()),
        }
    }

    /// The argument in English (the canonical text of notices and exports).
    pub fn english(&self) -> String {
        match self {
            Arg::Text(s) => s.clone(),
            Arg::Number(v) => notice_number(*v),
            Arg::Fixed { number, decimals } => format_fixed(*number, *decimals),
            Arg::Quantity { number, unit: "" } => notice_number(*number),
            Arg::Quantity { number, unit } => format!("{} {unit}", notice_number(*number)),
            Arg::Typed { typed, unit: "" } => typed_number(*typed),
            Arg::Typed { typed, unit } => format!("{} {unit}", typed_number(*typed)),
        }
    }
}

/// Named arguments of a template, in order; they cross to the page as `{ name: value }`.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Args(pub Vec<(&'static str, Arg)>);

impl Args {
    pub fn iter(&self) -> std::slice::Iter<'_, (&'static str, Arg)> {
        self.0.iter()
    }
}

impl From<Vec<(&'static str, Arg)>> for Args {
    fn from(v: Vec<(&'static str, Arg)>) -> Args {
        Args(v)
    }
}

impl Serialize for Args {
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        use serde::ser::SerializeMap;
        let mut map = serializer.serialize_map(Some(self.0.len()))?;
        for (k, v) in &self.0 {
            map.serialize_entry(k, v)?;
        }
        map.end()
    }
}

/// Fills `{name}` placeholders of `template` with the arguments in English; an unknown
/// placeholder stays as written. One pass, as the page's `fill`: an argument that echoes input
/// such as `{used}` is not filled in again.
pub fn render(template: &str, args: &Args) -> String {
    let mut out = String::with_capacity(template.len());
    let mut rest = template;
    while let Some(open) = rest.find('{') {
        out.push_str(&rest[..open]);
        let after = &rest[open + 1..];
        let arg = after.find('}').and_then(|close| {
            let name = &after[..close];
            let (_, arg) = args.iter().find(|(n, _)| *n == name)?;
            Some((arg.english(), close))
        });
        match arg {
            Some((text, close)) => {
                out.push_str(&text);
                rest = &after[close + 1..];
            }
            None => {
                out.push('{');
                rest = after;
            }
        }
    }
    out.push_str(rest);
    out
}

/// `x` rounded to `digits` significant digits (0 and non-finite values as given).
pub fn round_sig(x: f64, digits: i32) -> f64 {
    if x == 0.0 || !x.is_finite() {
        return x;
    }
    let p = 10f64.powi(digits - 1 - x.abs().log10().floor() as i32);
    (x * p).round() / p
}

/// A decimal number in Rust's `f64` syntax (`2.5`, `.5`, `1e-3`, `-4E+2`, `inf`); `None` for
/// anything else. Every number the crate reads from text (a link's value, an OBJ coordinate, an
/// exercise file) comes through here.
///
/// lexical's `compact` parser instead of `str::parse`: the standard library's carries a 10 KB
/// table of powers of five for speed (Eisel–Lemire), incompressible, a twentieth of the page's
/// gzipped wasm, to read a handful of numbers. The two accept the same strings and agree bit for
/// bit up to 18 significant digits, ties included; beyond that a number within a hair of halfway
/// between two floats can come out one ulp off (tests/number_parse.rs, against `str::parse`).
/// The lab's own links write at most 17 digits.
pub fn parse_number(text: &str) -> Option<f64> {
    lexical_parse_float::FromLexical::from_lexical(text.as_bytes()).ok()
}

/// A number as a person types it (a field, a link's value): what [`read_typed_number`] makes of it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Typed {
    Number(f64),
    /// A comma that could be a decimal mark or a thousands separator (`1,500`).
    Ambiguous {
        decimal: f64,
        grouped: f64,
    },
    NotNumber,
}

/// A typed number: [`parse_number`]'s syntax, or with a decimal comma in place of the point
/// where the comma cannot mean anything else (`1,5`, `0,25`, `,5`, `-2,75e3`: a thousands
/// separator is followed by three digits, and never follows a lone 0). One comma and three
/// digits after it, after a non-zero integer part (`1,500`), could be either: ambiguous.
pub fn read_typed_number(text: &str) -> Typed {
    if let Some(v) = parse_number(text) {
        return Typed::Number(v);
    }
    let t = text.trim();
    let Some(comma) = t.find(',') else {
        return Typed::NotNumber;
    };
    let (int, frac) = (&t[..comma], &t[comma + 1..]);
    // One comma and no point: the text with a point for it.
    let with = |mark: &str| parse_number(&[int, mark, frac].concat());
    let Some(decimal) = with(".").filter(|_| !frac.contains([',', '.']) && !int.contains('.'))
    else {
        return Typed::NotNumber;
    };
    let int_digits = int.trim_start_matches(['+', '-']);
    let grouping = frac.len() == 3
        && frac.bytes().all(|b| b.is_ascii_digit())
        && (1..=3).contains(&int_digits.len())
        && int_digits.bytes().all(|b| b.is_ascii_digit())
        && int_digits != "0";
    match with("") {
        Some(grouped) if grouping => Typed::Ambiguous { decimal, grouped },
        _ => Typed::Number(decimal),
    }
}

/// `x` rounded to `digits` (≥ 1) significant decimal digits, as `{:.*e}` prints it: the value
/// whose shortest text has at most those digits (`round_sig` computes in binary instead).
pub fn decimal_digits(x: f64, digits: usize) -> f64 {
    parse_number(&format!("{x:.*e}", digits.max(1) - 1)).unwrap_or(x)
}

/// The one rule by which every number a user reads is written, on the page as in the API and
/// the notices (issue 31; the page's `formatNumber` is this function): `digits` significant
/// digits (1 to 6), shortest form unless `keep_zeros` (a table's column, whose numbers then all
/// show one precision: 4.170 under 3.962); plain digits from 1e-4 up to 1e6 after rounding,
/// exponent form outside (`1.5e-7`, `4.295e9`: written out, 4295000000 reads as 10 digits and
/// 0.00000015 as 8 decimals); `0` for zero, `–` for no number. The mark is '.': the page puts
/// its language's.
pub fn format_number(v: f64, digits: u8, keep_zeros: bool) -> String {
    if !v.is_finite() {
        return "–".to_string();
    }
    if v == 0.0 {
        return "0".to_string();
    }
    let digits = usize::from(digits.clamp(1, 6));
    let rounded = round_half_up(v, digits);
    let plain = (1e-4..1e6).contains(&rounded.abs());
    match (plain, keep_zeros) {
        (true, false) => format!("{rounded}"),
        (true, true) => {
            // The decimals that show `digits` figures: none from 10^(digits-1) on (12350).
            let exponent = decimal_exponent(rounded);
            let decimals = (digits as i32 - 1 - exponent).max(0) as usize;
            format!("{rounded:.decimals$}")
        }
        (false, false) => format!("{rounded:e}"),
        (false, true) => format!("{rounded:.*e}", digits - 1),
    }
}

/// `x` to `digits` significant decimal digits, a half rounded away from zero as one rounds by
/// hand (the mean 103.25 N reads 103.3 N; `{:.3e}` would print 1.032e2). The digits after the
/// kept ones are read to 20 places, exactly rounded: no double lies that close to a half
/// without being one.
fn round_half_up(x: f64, digits: usize) -> f64 {
    let long = format!("{:.*e}", digits - 1 + 20, x.abs());
    let Some((mantissa, exponent)) = long.split_once('e') else {
        return x;
    };
    let Ok(mut exponent) = exponent.parse::<i32>() else {
        return x;
    };
    let all: Vec<u8> = mantissa.bytes().filter(u8::is_ascii_digit).collect();
    let mut kept = all[..digits].to_vec();
    if all[digits] >= b'5' {
        // Carry from the last kept digit; 9.99 → 10.0 moves the exponent.
        let mut i = digits;
        loop {
            if i == 0 {
                kept.insert(0, b'1');
                kept.pop();
                exponent += 1;
                break;
            }
            i -= 1;
            if kept[i] == b'9' {
                kept[i] = b'0';
            } else {
                kept[i] += 1;
                break;
            }
        }
    }
    let text = format!(
        "{}.{}e{exponent}",
        kept[0] as char,
        std::str::from_utf8(&kept[1..]).unwrap_or("0")
    );
    parse_number(&text).map_or(x, |v| v.copysign(x))
}

/// The power of ten of `x`'s first digit, read from its decimal text (`log10` is off by one
/// next to the powers of ten).
fn decimal_exponent(x: f64) -> i32 {
    let text = format!("{x:e}");
    text.rsplit('e')
        .next()
        .and_then(|e| e.parse().ok())
        .unwrap_or(0)
}

/// `decimals` digits after the mark (`20.2` %), by the same rule for every reader; `–` for no
/// number, and no minus on a zero.
pub fn format_fixed(v: f64, decimals: u8) -> String {
    if !v.is_finite() {
        return "–".to_string();
    }
    let decimals = usize::from(decimals.min(12));
    // Read to 20 more places, then a half rounded away from zero (as round_half_up).
    let long = format!("{:.*}", decimals + 20, v.abs());
    let cut = long.len() - 20 - usize::from(decimals == 0);
    let mut kept: Vec<u8> = long.as_bytes()[..cut].to_vec();
    if long.as_bytes()[long.len() - 20] >= b'5' {
        let mut i = kept.len();
        loop {
            if i == 0 {
                kept.insert(0, b'1');
                break;
            }
            i -= 1;
            match kept[i] {
                b'.' => {}
                b'9' => kept[i] = b'0',
                _ => {
                    kept[i] += 1;
                    break;
                }
            }
        }
    }
    let text = String::from_utf8(kept).unwrap_or_default();
    let zero = text.bytes().all(|b| b == b'0' || b == b'.');
    if v < 0.0 && !zero {
        format!("-{text}")
    } else {
        text
    }
}

/// A number as a notice shows it: 4 significant digits (`113.1`, `4.295e9`), so that no
/// sentence carries a limit's 17 digits; the params keep the exact value.
pub fn notice_number(v: f64) -> String {
    format_number(v, 4, false)
}

/// A number the user gave, echoed as given up to 6 significant digits (a link's 17-digit value
/// would bury the sentence; `1.5` stays `1.5`), never 300 digits long.
pub fn typed_number(v: f64) -> String {
    format_number(v, 6, false)
}

/// A key made of values (a cache key, what Play's default is derived from) as the page gets it:
/// opaque, a 64-bit FNV-1a hash, so that no value in it reaches the page; equal keys, equal hashes.
pub fn opaque_key(text: &str) -> String {
    let hash = text.bytes().fold(0xcbf2_9ce4_8422_2325_u64, |h, b| {
        (h ^ u64::from(b)).wrapping_mul(0x0000_0100_0000_01b3)
    });
    format!("{hash:016x}")
}

/// Declares [`NoticeCode`] from one list of (variant, code, English template).
macro_rules! notice_codes {
    ($($variant:ident => $code:literal, $template:expr;)*) => {
        /// What a notice says, as a template the page renders in its language. The string
        /// [`NoticeCode::id`] is what crosses to the page and the API (`out_of_range`); the
        /// catalogue id is `notice.<id>`.
        #[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
        pub enum NoticeCode {
            $($variant,)*
        }

        impl NoticeCode {
            /// Every code, in the catalogue's order.
            pub const ALL: &'static [NoticeCode] = &[$(NoticeCode::$variant,)*];

            /// The stable string code (`out_of_range`).
            pub fn id(self) -> &'static str {
                match self {
                    $(NoticeCode::$variant => $code,)*
                }
            }

            /// The English template, with `{name}` placeholders for the notice's arguments.
            pub fn template(self) -> &'static str {
                match self {
                    $(NoticeCode::$variant => $template,)*
                }
            }
        }
    };
}

notice_codes! {
    MalformedKept => "malformed_kept",
        "{key} = \"{given}\" is not a valid value; kept {kept}";
    MalformedReplaced => "malformed_replaced",
        "{key} = \"{given}\" is not a valid value; used the later {key} = {used}";
    UnknownKeys => "unknown_keys", "ignored unknown parameter(s): {keys}";
    PresetShape => "preset_shape",
        "preset {preset} is a {preset_shape}; shape={shape} was asked for, so its material is used for a {shape}";
    WholeNumber => "whole_number", "{key} = {given} must be a whole number; used {used}";
    NotChoice => "not_choice", "{key} = \"{given}\" is not one of {allowed}; used {used}";
    NotToggle => "not_toggle", "{key} = \"{given}\" is not 0 or 1; used {used}";
    OutOfRange => "out_of_range", "{key} = {given} is outside {min} … {max}; used {used}";
    NotNumber => "not_number", "{key} = \"{given}\" is not a finite number; used {used}";
    AmbiguousComma => "ambiguous_comma",
        "{key} = \"{given}\" could be {decimal} or {grouped}: write it with a point or without the comma; kept {used}";
    OpenFailed => "open_failed", "{error}; opened with the default tablet instead";
    CurvesFailed => "curves_failed", "{error}; the charts are empty";
    UpdateFailed => "update_failed", "{error}; kept the previous state";
    UpdateNotObject => "update_not_object",
        "setParams expects an object such as { F: 2.5 }; nothing changed";
    ValueType => "value_type", "{key} must be a number or a string; ignored";
    UpdateUnreadable => "update_unreadable",
        "setParams could not read its argument ({error}); nothing changed";
    BandTooThick => "band_too_thick",
        "band = {given} must be thinner than the tablet (h = {height}); used {used}";
    BandTooThin => "band_too_thin",
        "band = {given} is too thin for Pitt's fit in the diametral test; used {used}";
    HeightTooThin => "height_too_thin",
        "h = {given} is too thin for Pitt's fit across D = {diameter} in the diametral test; used {used}";
    ImportRecognised => "import_recognised",
        "Opened {file}: the boundary curves of one of the lab's tablets, unloaded, {values}; set to these";
    ImportShapeOnly => "import_shape_only",
        "Opened {file}: {curves} boundary curves in {patches} patches, shown as a shape only";
    ImportTooBig => "import_too_big",
        "{file} is {size} MB, over the limit of {limit} MB; kept the current tablet";
    ImportNotObj => "import_not_obj",
        "{file}, line {line}: \"{given}\" is not a statement of an OBJ file of curves (v, l); kept the current tablet";
    ImportBadNumber => "import_bad_number",
        "{file}, line {line}: \"{given}\" is not a finite number; kept the current tablet";
    ImportHugeCoordinate => "import_huge_coordinate",
        "{file}, line {line}: the coordinate {given} lies beyond ±{limit} mm; kept the current tablet";
    ImportTooManyVertices => "import_too_many_vertices",
        "{file}, line {line}: more than {limit} vertices; kept the current tablet";
    ImportTooManyCurves => "import_too_many_curves",
        "{file}, line {line}: more than {limit} curves; kept the current tablet";
    ImportTooManyPoints => "import_too_many_points",
        "{file}, line {line}: a curve of more than {limit} points, or more than {total} points in all; kept the current tablet";
    ImportMeshTooBig => "import_mesh_too_big",
        "{file}: its solid would be a mesh of {nodes} nodes at this mesh resolution, over the limit of {limit}; kept the current tablet";
    ImportDegenerate => "import_degenerate",
        "{file}, line {line}: the curve's points lie in one place or on one line, so it bounds no solid; kept the current tablet";
    ImportNoVolume => "import_no_volume",
        "{file}: its curves enclose no volume (are they all the same curve?); kept the current tablet";
    ImportNoCurves => "import_no_curves",
        "{file}, line {line}: no curve (no 'l' element) in the file; kept the current tablet";
    ImportTooFewCurves => "import_too_few_curves",
        "{file}, line {line}: {found} curves, but a solid needs 4 per patch (4, 8, 12, …); kept the current tablet";
    ImportOpenCurve => "import_open_curve",
        "{file}, line {line}: the curve is open (its last vertex is not its first), a boundary curve must be closed; kept the current tablet";
    ImportSampling => "import_sampling",
        "{file}, line {line}: the curve has {found} points, the first of its patch {expected}; kept the current tablet";
    ImportMalformed => "import_malformed",
        "{file}, line {line}: {reason}; kept the current tablet";
    ImportSolveFailed => "import_solve_failed",
        "{file}: the curves give no solid ({error}); kept the current tablet";
    BandOverThickness => "band_over_thickness",
        "band = {given} must not exceed the tablet's thickness (h = {height}); used {used}, flat-faced";
    LengthTooShort => "length_too_short",
        "L = {given} is below 1.7 × the width D = {width}: Pitt & Heasley's (2013) tensile strength holds from L/D = 1.7, and no published form is known for shorter elongated tablets; used {used}";
    AxialNotForElongated => "axial_not_for_elongated",
        "test = axial is not offered for a {shape} tablet: no exact or published law covers its axial contact (Hertz's elliptical contact, Johnson 1985, ch. 4, is not built); it is tested across its short axis";
    LengthwiseNoLaw => "lengthwise_no_law",
        "orient = length is not offered: the lab has no formula for the stress that breaks a {shape} tablet loaded end to end (Pitt & Heasley's, 2013, is for the load across its width), so it could not say at what force the tablet breaks; it is tested across its width";
    KeepMalformed => "keep_malformed",
        "keep = \"{given}\" is not a valid kept batch ({key} is not valid there); no batch is kept";
    KeepNoBatch => "keep_no_batch",
        "keep = \"{given}\" holds no batch of the diametral test; no batch is kept";
    HideUnknown => "hide_unknown", "hide: unknown output or parameter \"{name}\" ignored";
    Locked => "locked", "{key} is set by the course author";
    LockedBy => "locked_by", "{key} is set by the course author (it would change {by})";
    LockUnknown => "lock_unknown", "lock: unknown parameter \"{name}\" ignored";
    LockedChange => "locked_change",
        "{key} was not changed: the change would also change {by}, which the course author set";
    ImportLocked => "import_locked",
        "{file} was not opened: it would change {key}, which the course author set; kept the current tablet";
    OriginEmpty => "origin_empty",
        "origin= names no origin: no course page may script this lab by messages";
    OriginNotOrigin => "origin_not_origin",
        "origin: \"{given}\" is not an origin such as https://example.org; ignored";
    BatchCleared => "batch_cleared",
        "the batch of {n} tablets was cleared: {key} changed, and its results were of the tablets before";
    ListCut => "list_cut",
        "{key}: a list of at most {names} names of at most {chars} characters is read; the rest was ignored";
}

impl NoticeCode {
    /// The code of a string id, `None` for an unknown one.
    pub fn from_id(id: &str) -> Option<NoticeCode> {
        NoticeCode::ALL.iter().copied().find(|c| c.id() == id)
    }
}

impl PartialEq<&str> for NoticeCode {
    fn eq(&self, other: &&str) -> bool {
        self.id() == *other
    }
}

impl Serialize for NoticeCode {
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        serializer.serialize_str(self.id())
    }
}

/// The English template of a notice code ("" for an unknown code).
pub fn notice_template(code: &str) -> &'static str {
    NoticeCode::from_id(code).map_or("", NoticeCode::template)
}

impl std::fmt::Display for NoticeCode {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.id())
    }
}
