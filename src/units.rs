//! The unit system, in one place.
//!
//! Every public physical quantity in this crate carries its unit as a suffix on its name:
//!
//! | quantity        | unit             | suffix   |
//! |-----------------|------------------|----------|
//! | length          | millimetre       | `_mm`    |
//! | area            | square mm        | `_mm2`   |
//! | volume          | cubic mm         | `_mm3`   |
//! | force           | newton           | `_n`     |
//! | stress, modulus | MPa = N/mm²      | `_mpa`   |
//! | energy          | N·mm = mJ        | `_nmm`   |
//! | compliance      | mm per N         | `_mm_per_n` |
//! | share           | per cent         | `_pct`   |
//!
//! The set is coherent: N / mm² = MPa and N · mm = mJ, so no formula needs a conversion factor.
//! Every equation of the source paper except Eq. (1) is dimensionally homogeneous in it
//! (reference/science.md, preamble); Eq. (1) carries a fit factor, see `contact::ahmat`.

/// A unit as the page, the CSV and the scripting API name it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Unit {
    /// A count, a ratio or a word.
    None,
    Mm,
    Mm3,
    N,
    Nmm,
    Mpa,
    Percent,
}

impl Unit {
    /// The suffix of a quantity's name in this unit (the table above).
    pub fn suffix(self) -> &'static str {
        match self {
            Unit::None => "",
            Unit::Mm => "_mm",
            Unit::Mm3 => "_mm3",
            Unit::N => "_n",
            Unit::Nmm => "_nmm",
            Unit::Mpa => "_mpa",
            Unit::Percent => "_pct",
        }
    }

    /// As a reader sees it.
    pub fn symbol(self) -> &'static str {
        match self {
            Unit::None => "",
            Unit::Mm => "mm",
            Unit::Mm3 => "mm³",
            Unit::N => "N",
            Unit::Nmm => "N·mm",
            Unit::Mpa => "MPa",
            Unit::Percent => "%",
        }
    }

    /// In plain ASCII, for CSV headers.
    pub fn ascii(self) -> &'static str {
        match self {
            Unit::None => "",
            Unit::Mm => "mm",
            Unit::Mm3 => "mm^3",
            Unit::N => "N",
            Unit::Nmm => "N*mm",
            Unit::Mpa => "MPa",
            Unit::Percent => "%",
        }
    }
}
