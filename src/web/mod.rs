//! The wasm boundary: one handle, [`Lab`], with a handful of methods that each delegate in a few
//! lines; the state machine behind it is [`crate::session::Session`], natively tested. Big data (mesh, curves)
//! stays in Rust; params cross as key/value text through the same
//! [`crate::params::parse`] path whatever their source (URL, control, scripting API). No panic crosses
//! into JS unannounced: a hook reports it to the page before the module traps.

#[cfg(feature = "bench")]
mod bench;
#[cfg(feature = "exercise")]
mod exercise;
// The stress map's module alone (www/pkg-stress/): its build has nothing else.
#[cfg(feature = "stress")]
mod stress;
// The page's handle and what it draws with; the exercise player's and the stress map's builds
// have neither.
#[cfg(not(any(feature = "exercise", feature = "stress")))]
mod lab;
#[cfg(not(any(feature = "exercise", feature = "stress")))]
mod renderer;
#[cfg(not(any(feature = "exercise", feature = "stress")))]
mod scene_material;

#[cfg(not(any(feature = "exercise", feature = "stress")))]
pub use lab::Lab;
#[cfg(not(feature = "stress"))]
use wasm_bindgen::prelude::*;

/// A value as JS sees it; a failure is an exception in JS, never a silent `null`.
#[cfg(not(feature = "stress"))]
fn to_js<T: serde::Serialize>(value: &T) -> Result<JsValue, JsError> {
    value
        .serialize(&serde_wasm_bindgen::Serializer::json_compatible())
        .map_err(|e| JsError::new(&format!("the state could not be passed to the page: {e}")))
}

/// A number as every reader sees it ([`crate::text::format_number`]): the page's one rule
/// (www/format.js installs it when the core has loaded), with '.' as the mark.
#[cfg(not(feature = "stress"))]
#[wasm_bindgen(js_name = formatNumber)]
pub fn format_number(value: f64, digits: u8, keep_zeros: bool) -> String {
    crate::text::format_number(value, digits, keep_zeros)
}

/// `decimals` digits after the mark ([`crate::text::format_fixed`]).
#[cfg(not(feature = "stress"))]
#[wasm_bindgen(js_name = formatFixed)]
pub fn format_fixed(value: f64, decimals: u8) -> String {
    crate::text::format_fixed(value, decimals)
}

// Talc, not Rust's default dlmalloc: the same GlobalAlloc, 5 KB less of the page's wasm.
#[global_allocator]
static ALLOCATOR: talc::wasm::WasmDynamicTalc = talc::wasm::new_wasm_dynamic_allocator();
