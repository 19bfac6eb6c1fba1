//! `text::parse_number` (lexical's compact parser, the crate's one reader of decimal numbers)
//! against the standard library's `str::parse::<f64>`, which it replaces to keep the power-of-five
//! table out of the wasm: the same strings are numbers, and the same numbers, bit for bit up to 18
//! significant digits. Beyond 18, lexical's compact path can round a number that lies within a
//! hair of halfway between two floats to the wrong one, one ulp off (a reviewer found 0.05–0.1 %
//! of such 19–40-digit numbers; the last test keeps three): no link, field or file of the lab
//! writes so many digits (the page's own links use at most 17), and one ulp is 1e-16 of the value.

use proptest::prelude::*;
use tablet_crushing_lab::text::{decimal_digits, parse_number};

/// The two readers agree on `s`: both refuse it, or both give the same bits (any NaN for NaN).
fn agree(s: &str) -> Result<(), TestCaseError> {
    let ours = parse_number(s);
    let std = s.parse::<f64>().ok();
    match (ours, std) {
        (Some(a), Some(b)) if a.is_nan() && b.is_nan() => Ok(()),
        (Some(a), Some(b)) => {
            prop_assert_eq!(
                a.to_bits(),
                b.to_bits(),
                "{:?}: {} against std's {}",
                s,
                a,
                b
            );
            Ok(())
        }
        (None, None) => Ok(()),
        _ => Err(TestCaseError::fail(format!(
            "{s:?}: ours {ours:?}, std's {std:?}"
        ))),
    }
}

/// 2^-1075, half the least subnormal, written out exactly (752 digits): a tie, so it rounds to
/// even (0); one more digit after it rounds up.
const HALF_LEAST_SUBNORMAL: &str = concat!(
    "2.4703282292062327208828439643411068618252990130716238221279284125033775363510437",
    "59326499181808179961898982823477228588654633283551779698981993873980053909390631",
    "50356595155702263922908583924491051844359318028499365361525003193704576782492193",
    "65623669863658480757001585769269903706311928279558551332927834338409351978015531",
    "24659726357957462276646527282722005637400648549997709659947045402082816622623785",
    "73934507363390079677619305775067401763246736009689513405355374585166611342237666",
    "78604162159680461914467291840300530057530849048765391711386591646239524912623653",
    "88187963623937328042389101867234849766823508986338858792562830275599565752445550",
    "72551893136908362547791869486679949683240497058210285131854513962138377228261454",
    "37693412532098591327667236328125",
    "e-324"
);

#[test]
fn hard_cases_round_as_std_does() {
    // Halfway and near-halfway cases, the limits of the format, subnormals, the grammar's edges.
    let cases = [
        "0",
        "-0",
        "+0",
        "1",
        "2.5",
        ".5",
        "5.",
        "0.1",
        "1e23",
        "1E23",
        "1e+23",
        "8.988465674311579e307",
        "1.7976931348623157e308",
        "1.7976931348623159e308",
        "1e309",
        "4.9e-324",
        "2.4703282292062327e-324",
        "2.4703282292062328e-324",
        "2.2250738585072011e-308",
        "2.2250738585072012e-308",
        "9007199254740993",
        "9007199254740992.5",
        "123456789012345678901234567890",
        "0.000000000000000000000000000001",
        "1e-400",
        "3.0e-5",
        "inf",
        "-inf",
        "Infinity",
        "INF",
        "nan",
        "NaN",
        "-nan",
        "",
        " ",
        "1 ",
        " 1",
        "1e",
        "e5",
        "1e+",
        ".",
        "-",
        "+",
        "--1",
        "1..2",
        "1.2.3",
        "0x10",
        "1_000",
        "١",
        "1e5000000000",
    ];
    for s in cases {
        agree(s).unwrap();
    }
    // Only exact big-number arithmetic decides these two.
    agree(HALF_LEAST_SUBNORMAL).unwrap();
    assert_eq!(parse_number(HALF_LEAST_SUBNORMAL), Some(0.0));
    let above = HALF_LEAST_SUBNORMAL.replace("e-324", "1e-324");
    agree(&above).unwrap();
    assert_eq!(parse_number(&above), Some(f64::from_bits(1)));
}

#[test]
fn rounding_to_decimal_digits_is_as_printed() {
    assert_eq!(decimal_digits(113.0973355, 4), 113.1);
    assert_eq!(decimal_digits(4_294_967_296.0, 4), 4.295e9);
    assert_eq!(decimal_digits(-0.000123456789, 6), -0.000123457);
    // Ties go to even, as `{:.0e}` prints them.
    assert_eq!(decimal_digits(2.5, 1), 2.0);
    assert_eq!(decimal_digits(2.51, 1), 3.0);
    assert!(decimal_digits(f64::NAN, 4).is_nan());
    assert_eq!(decimal_digits(f64::INFINITY, 4), f64::INFINITY);
}

/// A decimal of `digits` significant digits within a hair of the midpoint between the float of
/// `bits` and the next one up (the hardest inputs to round), or None at the format's edges.
fn near_tie(bits: u64, digits: usize) -> Option<String> {
    let x = f64::from_bits(bits & !(1 << 63));
    let y = x.next_up();
    if !x.is_normal() || !y.is_finite() {
        return None;
    }
    // Both to 31 significant digits, exactly rounded, as integers of one decimal exponent.
    let split = |v: f64| {
        let t = format!("{v:.30e}");
        let (m, e) = t.split_once('e')?;
        Some((
            m.replace('.', "").parse::<u128>().ok()?,
            e.parse::<i32>().ok()?,
        ))
    };
    let ((a, ea), (b, eb)) = (split(x)?, split(y)?);
    if ea != eb {
        return None;
    }
    let mid = ((a + b) / 2).to_string();
    let (head, next) = (&mid[..digits], mid.as_bytes()[digits]);
    let rounded = head.parse::<u128>().ok()? + u128::from(next >= b'5');
    let text = rounded.to_string();
    (text.len() == digits).then(|| format!("{}.{}e{ea}", &text[..1], &text[1..]))
}

/// How many floats apart two readings are.
fn ulps(a: f64, b: f64) -> u64 {
    a.to_bits().abs_diff(b.to_bits())
}

#[test]
fn known_one_ulp_differences_beyond_18_digits() {
    for s in [
        "0.011308220729818799049",
        "114262881.39026195559",
        "1.0525458663096950859e98",
    ] {
        let (ours, std) = (parse_number(s).unwrap(), s.parse::<f64>().unwrap());
        assert!(ulps(ours, std) <= 1, "{s}: {ours} against std's {std}");
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(4000))]

    /// Near-halfway numbers of up to 18 significant digits round exactly as std rounds them.
    #[test]
    fn near_ties_up_to_18_digits(bits in any::<u64>(), digits in 15usize..=18) {
        if let Some(s) = near_tie(bits, digits) {
            agree(&s)?;
        }
    }

    /// Longer near-halfway numbers: at most one ulp from std's.
    #[test]
    fn near_ties_beyond_18_digits(bits in any::<u64>(), digits in 19usize..=30) {
        if let Some(s) = near_tie(bits, digits) {
            let (ours, std) = (parse_number(&s).unwrap(), s.parse::<f64>().unwrap());
            prop_assert!(ulps(ours, std) <= 1, "{}: {} against std's {}", s, ours, std);
        }
    }

    /// Numbers as a link, a field or a file writes them, with up to 25 digits on each side.
    #[test]
    fn decimal_numbers(s in "[+-]?[0-9]{0,25}(\\.[0-9]{0,25})?([eE][+-]?[0-9]{1,4})?") {
        agree(&s)?;
    }

    /// Any bits printed as std prints them, shortest and in exponent form.
    #[test]
    fn printed_floats(bits in any::<u64>()) {
        let x = f64::from_bits(bits);
        agree(&format!("{x}"))?;
        agree(&format!("{x:e}"))?;
        agree(&format!("{x:.20e}"))?;
    }

    /// Strings near the grammar: signs, points, exponents, the special words, spaces.
    #[test]
    fn near_misses(s in "[0-9.eE+\\- ainfINFtyNA_x]{0,10}") {
        agree(&s)?;
    }
}
