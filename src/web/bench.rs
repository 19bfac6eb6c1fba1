//! Entry points for `./build.sh bench` (tests/bench/run.mjs): the workloads of benches/core.rs,
//! run inside the browser, timed from JS with performance.now() around each call. Each returns a
//! checksum of its outputs so that no work can be optimised away. Not used by the page, and
//! compiled only with the cargo feature `bench` (which `./build.sh bench` turns on).

use wasm_bindgen::prelude::*;

use crate::model;
use crate::params::{self, Params};

/// Forces of the drag workload, as in benches/core.rs: 16 fractions of the maximum force.
const DRAG_STEPS: usize = 16;

/// `iterations` × `model::compute` on the params of a URL query.
#[wasm_bindgen(js_name = benchCompute)]
pub fn bench_compute(query: &str, iterations: u32) -> f64 {
    let (p, _) = params::parse_query(query);
    let mut sum = 0.0;
    for _ in 0..iterations {
        if let Ok(out) = model::compute(&p) {
            sum += out.state.volume_mm3 + out.mesh.indices.len() as f64;
        }
    }
    sum
}

/// `iterations` drag steps: `compute_state` + `TabletShape::mesh`, the force cycling as in a drag.
#[wasm_bindgen(js_name = benchUpdate)]
pub fn bench_update(query: &str, iterations: u32) -> f64 {
    let (base, _) = params::parse_query(query);
    let fmax = params::force_max_n(&base);
    let steps: Vec<Params> = (0..DRAG_STEPS)
        .map(|i| Params {
            force_n: fmax * (0.05 + 0.9 * i as f64 / (DRAG_STEPS - 1) as f64),
            ..base.clone()
        })
        .collect();
    let grid = model::grid(&base);
    let mut sum = 0.0;
    for i in 0..iterations as usize {
        if let Ok((state, shape)) = model::compute_state(&steps[(i + 1) % DRAG_STEPS]) {
            sum += state.volume_mm3 + shape.mesh(&grid).indices.len() as f64;
        }
    }
    sum
}

/// Bytes of the module's linear memory.
#[wasm_bindgen(js_name = wasmMemoryBytes)]
pub fn wasm_memory_bytes() -> f64 {
    wasm_bindgen::memory()
        .dyn_into::<js_sys::WebAssembly::Memory>()
        .map(|m| {
            m.buffer()
                .dyn_into::<js_sys::ArrayBuffer>()
                .map_or(0.0, |b| b.byte_length() as f64)
        })
        .unwrap_or(0.0)
}

/// `iterations` × the state's view built in Rust (readouts, spoken parts, what applies; not
/// converted to JS) on the params of a URL query: the part of a change between the core's
/// update and the conversion.
#[wasm_bindgen(js_name = benchStateView)]
pub fn bench_state_view(query: &str, iterations: u32) -> f64 {
    let session = crate::session::Session::open(query);
    let catalogue = crate::i18n::Catalogue::empty();
    let mut sum = 0.0;
    for _ in 0..iterations {
        let view = session.view(&catalogue);
        sum += (view.readouts.len() + view.spoken.len() + view.query.len()) as f64
            + view.ui.now.topics.len() as f64;
    }
    sum
}
