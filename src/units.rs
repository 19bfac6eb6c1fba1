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
//!
//! The set is coherent: N / mm² = MPa and N · mm = mJ, so no formula needs a conversion factor.
//! Every equation of the source paper except Eq. (1) is dimensionally homogeneous in it
//! (reference/science.md, preamble); Eq. (1) carries a fit factor, see `contact::ahmat`.
