//! Typed input errors for the contact laws.
//!
//! Every public entry point validates its inputs and returns a [`ContactError`] instead of
//! panicking or producing NaN. The error names the offending parameter (by its public Rust
//! name, unit suffix included) and the allowed range, so the page can show it verbatim.

use std::fmt;

/// An input outside the range where a contact law is defined.
///
/// Displayed as e.g. `radius_mm = -1 is out of range: allowed > 0 mm`.
#[derive(Clone, Debug, PartialEq)]
pub struct ContactError {
    /// Public name of the parameter, with its unit suffix, e.g. `"radius_mm"`.
    pub parameter: &'static str,
    /// The rejected value as given (may be NaN or infinite).
    pub value: f64,
    /// Human-readable allowed range, e.g. `"> 0 mm"`.
    pub allowed: &'static str,
}

impl fmt::Display for ContactError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "{} = {} is out of range: allowed {}",
            self.parameter, self.value, self.allowed
        )
    }
}

impl std::error::Error for ContactError {}

/// Allowed-range text for non-finite input; checked before the range so that `inf` is never
/// reported as violating "> 0".
pub(crate) const FINITE: &str = "a finite number";

pub(crate) fn err(parameter: &'static str, value: f64, allowed: &'static str) -> ContactError {
    ContactError {
        parameter,
        value,
        allowed,
    }
}

/// Finite and strictly positive.
pub(crate) fn positive(
    parameter: &'static str,
    value: f64,
    allowed: &'static str,
) -> Result<f64, ContactError> {
    if !value.is_finite() {
        Err(err(parameter, value, FINITE))
    } else if value > 0.0 {
        Ok(value)
    } else {
        Err(err(parameter, value, allowed))
    }
}

/// Finite and non-negative.
pub(crate) fn non_negative(
    parameter: &'static str,
    value: f64,
    allowed: &'static str,
) -> Result<f64, ContactError> {
    if !value.is_finite() {
        Err(err(parameter, value, FINITE))
    } else if value >= 0.0 {
        Ok(value)
    } else {
        Err(err(parameter, value, allowed))
    }
}

/// Poisson ratio in [0, 0.5): 0.5 (incompressible) makes E* and Eq. (1) degenerate.
pub(crate) fn poisson(value: f64) -> Result<f64, ContactError> {
    if !value.is_finite() {
        Err(err("poisson_ratio", value, FINITE))
    } else if (0.0..0.5).contains(&value) {
        Ok(value)
    } else {
        Err(err("poisson_ratio", value, ">= 0 and < 0.5"))
    }
}

/// A derived quantity must be finite and a normal positive number, or the input that produced
/// it is rejected (extreme but finite inputs can overflow or underflow f64).
pub(crate) fn derived_ok(x: f64) -> bool {
    x.is_finite() && x >= f64::MIN_POSITIVE
}

/// Rejects an overflowed result, blaming the input that produced it.
pub(crate) fn finite_or(
    parameter: &'static str,
    input: f64,
    output: f64,
    allowed: &'static str,
) -> Result<f64, ContactError> {
    if output.is_finite() {
        Ok(output)
    } else {
        Err(err(parameter, input, allowed))
    }
}
