//! The parameters' link keys, each named once (issue 31: keys as typed names, not string
//! literals across modules): the table's rows ([`super::PARAMS`]) are declared with them, and
//! every module that asks for a parameter by its key names it here, so that a misspelt key is a
//! compile error rather than a lookup that silently finds nothing. `tests/params.rs` holds
//! [`ALL`] to the table.

pub const SHAPE: &str = "shape";
pub const PRESET: &str = "preset";
pub const E: &str = "E";
pub const NU: &str = "nu";
pub const SY: &str = "sy";
pub const R: &str = "r";
pub const H: &str = "h";
pub const BAND: &str = "band";
pub const L: &str = "L";
pub const TS: &str = "ts";
pub const F: &str = "F";
pub const TEST: &str = "test";
pub const ORIENT: &str = "orient";
pub const YIELD: &str = "yield";
pub const LAW: &str = "law";
pub const MODES: &str = "modes";
pub const RES: &str = "res";
pub const FRIC: &str = "fric";
pub const CUT: &str = "cut";
pub const AZ: &str = "az";
pub const EL: &str = "el";
pub const ZOOM: &str = "zoom";
pub const UNLOAD: &str = "unload";
pub const BATCH: &str = "batch";
pub const M: &str = "m";
pub const SEED: &str = "seed";
pub const TABLET: &str = "tablet";
pub const NOM: &str = "nom";
pub const LO: &str = "lo";
pub const HI: &str = "hi";

/// Every key, in the table's order.
pub const ALL: [&str; 30] = [
    SHAPE, PRESET, E, NU, SY, R, H, BAND, L, TS, F, TEST, ORIENT, YIELD, LAW, MODES, RES, FRIC,
    CUT, AZ, EL, ZOOM, UNLOAD, BATCH, M, SEED, TABLET, NOM, LO, HI,
];
