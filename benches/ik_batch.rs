//! The batch API's throughput (`ik::batch`, feature `parallel`): 4096 sagittal targets solved
//! by the closed form and by the thesis's fix-point (their stack-held entry points, and their
//! Vec-returning ones), on one thread (`serial`, the reference) and on every core
//! (`parallel`), in one run. The ratio serial / parallel of the medians is
//! the speed-up; on this machine's 2 cores the goal is at least 1.8. Beside them, the
//! speed-up of the same API on pure arithmetic (group `batch ceiling`, a reference for what
//! two threads of this machine gave in the same run, not an upper bound).
//!
//! Run: `cargo bench --bench ik_batch`, then `python3 benches/ratios.py serial`.

use criterion::{criterion_group, criterion_main, Criterion};
use screwkin::ik::batch::{map_batch, threads};
use screwkin::prelude::*;
use screwkin::robonova::closed_form::{sagittal_two_joint, sagittal_two_joint_no_heap};
use screwkin::robonova::thesis_ik::{
    sagittal_two_joint_fixpoint, sagittal_two_joint_fixpoint_no_heap, FixPointOptions,
};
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
    let leg = screwkin::robonova::model::robonova_right_leg::<B>();
    let t = targets();
    eprintln!("ik_batch: {} targets, {} threads", t.len(), threads());
    let closed = |x: &[f64; 3]| sagittal_two_joint(&leg, *x).map(|b| b.len()).unwrap_or(0);
    let fixpoint = |x: &[f64; 3]| {
        sagittal_two_joint_fixpoint(&leg, *x, FixPointOptions::default(), Limits::Ignore)
            .map(|s| s.iterations)
            .unwrap_or(0)
    };
    // The stack-held entry points (no allocation per target): the goal's rows. The
    // Vec-returning ones allocate per target (every branch, every pass), and on two threads
    // the allocator's locks take part of the speed-up (1.46 and 1.52 for the fix-point by
    // hand, 2026-12-18, against 1.89 and 1.89 stack-held): they are reported beside.
    let closed_no_heap = |x: &[f64; 3]| {
        sagittal_two_joint_no_heap(&leg, *x)
            .map(|s| s.position_error)
            .unwrap_or(f64::MAX)
    };
    let fixpoint_no_heap = |x: &[f64; 3]| {
        sagittal_two_joint_fixpoint_no_heap(&leg, *x, FixPointOptions::default())
            .map(|s| s.iterations)
            .unwrap_or(0)
    };
    pair(c, "batch closed form (no heap)", &t, closed_no_heap, None);
    pair(
        c,
        "batch fix-point (no heap)",
        &t,
        fixpoint_no_heap,
        Some(10),
    );
    pair(c, "batch closed form", &t, closed, None);
    pair(c, "batch fix-point", &t, fixpoint, Some(10));
    // A reference for the machine in this run: the same batch API on work that shares
    // nothing (no memory but the thread's own stack, no allocation): a chain of 400
    // dependent multiply-adds per target (about 2 us, between a closed-form solve and a
    // fix-point one). Its speed-up is what two threads gave this work in the run; on a
    // shared machine, with another job on a core, it is below 2. Not an upper bound for the
    // other groups (each measures its serial and parallel runs at its own moments).
    let arithmetic = |x: &[f64; 3]| {
        let mut y = x[1];
        for _ in 0..400 {
            y = black_box(y) * 0.999_999 + x[2] * 1e-9;
        }
        y
    };
    pair(c, "batch ceiling", &t, arithmetic, None);
}

/// The group `name`: `solve` over the targets on one thread (`serial`) and on every core
/// (`parallel`), one after the other.
fn pair<R: Send>(
    c: &mut Criterion,
    name: &str,
    t: &[[f64; 3]],
    solve: impl Fn(&[f64; 3]) -> R + Sync + Send + Copy,
    samples: Option<usize>,
) {
    let mut g = c.benchmark_group(name);
    if let Some(n) = samples {
        g.sample_size(n);
    }
    g.bench_function("serial", |b| {
        b.iter(|| black_box(t).iter().map(solve).collect::<Vec<_>>())
    });
    g.bench_function("parallel", |b| b.iter(|| map_batch(black_box(t), solve)));
    g.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default().warm_up_time(Duration::from_millis(500)).measurement_time(Duration::from_secs(3));
    targets = batches
}
criterion_main!(benches);
