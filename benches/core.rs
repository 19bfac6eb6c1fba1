//! Native timings of the core for `./build.sh bench` (tests/bench/run.mjs reads the estimates
//! criterion writes under target/criterion and prints them beside the wasm figures).
//!
//! - `compute/res{10,22,46}`: `model::compute` at ≈ 2 000, 20 000 and 200 000 cells.
//! - `update/*`: what one step of a force drag costs the page at the default resolution:
//!   `compute_state` + `TabletShape::mesh` (the curves are recomputed only when the material
//!   changes), and the two halves apart. The force cycles through 16 values of the slider's range,
//!   as in a drag; src/web/bench.rs runs the same workloads in the browser.

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use std::hint::black_box;
use std::time::Duration;
use tablet_crushing_lab::model;
use tablet_crushing_lab::params::{self, Params};

/// The resolutions of the compute series: cells = res · res · 2 res.
const RESOLUTIONS: [usize; 3] = [10, 22, 46];
/// Forces of the drag workload: fractions of the material's maximum force.
const DRAG_STEPS: usize = 16;

fn params_at(res: usize) -> Params {
    params::parse_query(&format!("res={res}")).0
}

fn drag_params(base: &Params) -> Vec<Params> {
    let fmax = params::force_max_n(base);
    (0..DRAG_STEPS)
        .map(|i| Params {
            force_n: fmax * (0.05 + 0.9 * i as f64 / (DRAG_STEPS - 1) as f64),
            ..base.clone()
        })
        .collect()
}

fn compute(c: &mut Criterion) {
    let mut g = c.benchmark_group("compute");
    g.warm_up_time(Duration::from_secs(1))
        .measurement_time(Duration::from_secs(4))
        .sample_size(30);
    for res in RESOLUTIONS {
        let p = params_at(res);
        let cells = model::grid(&p).cell_count();
        g.bench_with_input(
            BenchmarkId::new("res", format!("{res}-{cells}")),
            &p,
            |b, p| b.iter(|| model::compute(black_box(p)).expect("computes")),
        );
    }
    g.finish();
}

fn update(c: &mut Criterion) {
    let base = params_at(params::Params::default().resolution);
    let steps = drag_params(&base);
    let grid = model::grid(&base);
    let mut g = c.benchmark_group("update");
    g.warm_up_time(Duration::from_secs(1))
        .measurement_time(Duration::from_secs(3))
        .sample_size(60);
    let mut i = 0;
    g.bench_function("state+mesh", |b| {
        b.iter(|| {
            i = (i + 1) % DRAG_STEPS;
            let (state, shape) = model::compute_state(black_box(&steps[i])).expect("computes");
            (state, shape.mesh(&grid))
        })
    });
    g.bench_function("state", |b| {
        b.iter(|| {
            i = (i + 1) % DRAG_STEPS;
            model::compute_state(black_box(&steps[i])).expect("computes")
        })
    });
    let shapes: Vec<_> = steps
        .iter()
        .map(|p| model::compute_state(p).expect("computes").1)
        .collect();
    g.bench_function("mesh", |b| {
        b.iter(|| {
            i = (i + 1) % DRAG_STEPS;
            black_box(&shapes[i]).mesh(&grid)
        })
    });
    g.finish();
}

criterion_group!(benches, compute, update);
criterion_main!(benches);
