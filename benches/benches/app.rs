//! The application layer's jobs as the command line and the Python package
//! call them: the Rust side of the Python overhead measurement
//! (`python/bench/overhead.py` compares its own timing of
//! `tabor.pull_off(lambda_e=1, rf_bar=100)` with this one).

use criterion::{criterion_group, criterion_main, Criterion};
use tabor_models::app::{pull_off, Input};
use tabor_models::tabor::Dimensionless;

fn app_pull_off(c: &mut Criterion) {
    let input = Input::from_dimensionless(Dimensionless {
        lambda_e: 1.0,
        lambda_t: f64::INFINITY,
        lambda_p: f64::INFINITY,
        rf_bar: 100.0,
        nu: 0.165,
    })
    .expect("a valid input");
    let mut group = c.benchmark_group("app");
    group.sample_size(30);
    group.bench_function("pull_off_lambda_e_1_rf_bar_100", |b| {
        b.iter(|| pull_off(&input).expect("a pull-off"))
    });
    group.finish();
}

criterion_group!(benches, app_pull_off);
criterion_main!(benches);
