//! The batch API's throughput (`ik::batch`, feature `parallel`): 4096 sagittal targets solved
//! by the closed form and by the thesis's fix-point, on one thread (`serial`, the reference)
//! and on every core (`parallel`), in one run. The ratio serial / parallel of the medians is
//! the speed-up; on this machine's 2 cores the goal is at least 1.8.
//!
//! Run: `cargo bench --bench ik_batch`, then `python3 benches/ratios.py serial`.

use criterion::{criterion_group, criterion_main, Criterion};
use screwkin::ik::batch::{solve_batch, solve_batch_serial, threads};
use screwkin::ik::closed_form::sagittal_two_joint;
use screwkin::ik::thesis::{sagittal_two_joint_fixpoint, FixPointOptions};
use screwkin::prelude::*;
use std::hint::black_box;
use std::time::Duration;

type B = Nalgebra<f64>;

/// 4096 targets on a grid of the sagittal plane (x = 2.5 cm), most of them reachable.
fn targets() -> Vec<[f64; 3]> {
    (0..64)
        .flat_map(|i| (0..64).map(move |j| [2.5, -8.0 + 0.25 * i as f64, -18.0 + 0.15 * j as f64]))
        .collect()
}

fn batches(c: &mut Criterion) {
    let leg = screwkin::robots::robonova_right_leg::<B>();
    let t = targets();
    eprintln!("ik_batch: {} targets, {} threads", t.len(), threads());
    let closed = |x: &[f64; 3]| sagittal_two_joint(&leg, *x).map(|b| b.len()).unwrap_or(0);
    let fixpoint = |x: &[f64; 3]| {
        sagittal_two_joint_fixpoint(&leg, *x, FixPointOptions::default(), false)
            .map(|s| s.iterations)
            .unwrap_or(0)
    };
    let mut g = c.benchmark_group("batch closed form");
    g.bench_function("serial", |b| {
        b.iter(|| solve_batch_serial(black_box(&t), closed))
    });
    g.bench_function("parallel", |b| {
        b.iter(|| solve_batch(black_box(&t), closed))
    });
    g.finish();
    let mut g = c.benchmark_group("batch fix-point");
    g.sample_size(10);
    g.bench_function("serial", |b| {
        b.iter(|| solve_batch_serial(black_box(&t), fixpoint))
    });
    g.bench_function("parallel", |b| {
        b.iter(|| solve_batch(black_box(&t), fixpoint))
    });
    g.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default().warm_up_time(Duration::from_millis(500)).measurement_time(Duration::from_secs(3));
    targets = batches
}
criterion_main!(benches);
