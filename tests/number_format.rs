//! The one number rule (src/text.rs `format_number`, issue 31): the page's `formatNumber` is
//! this function (www/format.js installs the wasm export), so these are the page's numbers too.

use proptest::prelude::*;
use tablet_crushing_lab::text::{format_fixed, format_number, notice_number, parse_number};

#[test]
fn plain_digits_from_1e_minus_4_to_1e6_exponent_form_outside() {
    assert_eq!(format_number(100_000.0, 4, false), "100000");
    assert_eq!(format_number(123_456.0, 4, false), "123500");
    assert_eq!(
        format_number(999_999.0, 4, false),
        "1e6",
        "rounds up to the threshold"
    );
    assert_eq!(format_number(4.295e9, 4, false), "4.295e9");
    assert_eq!(format_number(0.000_123_456, 4, false), "0.0001235");
    assert_eq!(format_number(0.000_012_345_6, 4, false), "1.235e-5");
    assert_eq!(format_number(-2e-7, 2, false), "-2e-7");
    assert_eq!(format_number(0.058_061, 4, false), "0.05806");
    assert_eq!(format_number(-0.0, 4, false), "0");
    for v in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        assert_eq!(format_number(v, 4, false), "–");
    }
}

#[test]
fn a_half_rounds_away_from_zero_as_by_hand() {
    // A batch's mean of 98.25, 101.5 and 110 N.
    assert_eq!(format_number(103.25, 4, false), "103.3");
    assert_eq!(format_number(-103.25, 4, false), "-103.3");
    assert_eq!(format_number(2.5, 1, false), "3");
    assert_eq!(format_number(0.125, 2, false), "0.13");
    assert_eq!(
        format_number(9.995, 3, false),
        "9.99",
        "9.995 is below the half in binary"
    );
    assert_eq!(
        format_number(99.95, 3, false),
        "100",
        "the carry reaches a new digit"
    );
}

#[test]
fn a_table_column_keeps_its_zeros() {
    assert_eq!(format_number(4.17, 4, true), "4.170");
    assert_eq!(format_number(200.0, 4, true), "200.0");
    assert_eq!(format_number(0.05, 3, true), "0.0500");
    assert_eq!(format_number(12_345.6, 4, true), "12350");
    assert_eq!(format_number(9_999.7, 4, true), "10000");
    assert_eq!(
        format_number(1_000.0, 4, true),
        "1000",
        "next to a power of ten"
    );
    assert_eq!(format_number(0.001, 2, true), "0.0010");
    assert_eq!(format_number(2e-7, 3, true), "2.00e-7");
    assert_eq!(format_number(1_234_567.0, 4, true), "1.235e6");
}

#[test]
fn fixed_decimals_and_no_minus_on_zero() {
    assert_eq!(format_fixed(20.24, 1), "20.2");
    assert_eq!(format_fixed(-0.01, 1), "0.0");
    assert_eq!(format_fixed(-0.0, 0), "0");
    assert_eq!(format_fixed(-1.25, 1).len(), 4);
    assert_eq!(format_fixed(f64::NAN, 1), "–");
    assert_eq!(format_fixed(0.125, 2), "0.13", "a half away from zero");
    assert_eq!(format_fixed(-2.5, 0), "-3");
    assert_eq!(format_fixed(9.96, 1), "10.0");
    assert_eq!(format_fixed(99.5, 0), "100");
    assert_eq!(format_fixed(1234.5678, 2), "1234.57");
}

#[test]
fn the_api_and_the_page_say_the_issues_example_alike() {
    // issue 31: "100000 MPa" in the API and the CSV, "1.000e+5 MPa" on the English page.
    assert_eq!(notice_number(100_000.0), format_number(100_000.0, 4, false));
}

proptest! {
    /// Any finite number: at most `digits` (≤ 6) significant digits, read back within half a
    /// unit of its last digit, never longer than a 6-digit exponent form.
    #[test]
    fn every_number_reads_back_within_its_digits(
        v in prop_oneof![any::<f64>(), -1e7..1e7f64, -1e-3..1e-3f64],
        digits in 1u8..=9,
        keep in any::<bool>(),
    ) {
        prop_assume!(v.is_finite());
        let text = format_number(v, digits, keep);
        let d = digits.min(6) as i32;
        prop_assert!(text.len() <= 14, "{v} → {text}");
        let back = parse_number(&text).expect("the page reads its own numbers");
        // Half a unit of the last digit is at most 0.5·10^(1−d) of the value.
        prop_assert!((back - v).abs() <= 0.51 * 10f64.powi(1 - d) * v.abs(), "{v} → {text}");
        let mantissa = text.split('e').next().unwrap();
        let figures = mantissa.trim_start_matches('-').trim_start_matches(['0', '.']).replace('.', "");
        let figures = if keep { figures.len() } else { figures.trim_end_matches('0').len() };
        prop_assert!(figures <= 6 || !text.contains('e') && !mantissa.contains('.'), "{v} → {text}");
    }
}
