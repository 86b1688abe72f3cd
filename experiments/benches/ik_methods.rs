//! One solve by each IK method on the thesis's forward sagittal target (that of 4.2.3), in
//! one run. Ratios: `python3 benches/ratios.py fixpoint` (group "IK solve").

use clarabel::solver::IPSolver;
use criterion::{criterion_group, criterion_main, Criterion};
use screwkin::ik::closed_form;
use screwkin::ik::newton::{self, IterationOptions, NewtonStep, DEFAULT_DLS_DAMPING};
use screwkin::ik::qp::{self, QpOptions};
use screwkin::ik::task::Task;
use screwkin::ik::thesis::{self, FixPointOptions};
use screwkin::prelude::*;
use screwkin::robots::robonova_right_leg;
use screwkin_experiments::floors::{
    closed_form_libm_calls, first_step_qp, first_step_qp_with, fixpoint_libm_calls,
    loosest_settings,
};
use std::hint::black_box;
use std::time::Duration;

type B = Nalgebra<f64>;

fn all(c: &mut Criterion) {
    let leg = robonova_right_leg::<B>();
    let two = leg.subchain(&[1, 2]).unwrap();
    let t = screwkin_experiments::thesis_data::thesis()
        .unwrap()
        .target("4.2.3")
        .unwrap();
    let task = Task::<B>::position(t);
    let it = IterationOptions::default();
    let mut g = c.benchmark_group("IK solve");
    g.bench_function("fixpoint", |b| {
        b.iter(|| {
            thesis::sagittal_two_joint_fixpoint(
                &leg,
                black_box(t),
                FixPointOptions::default(),
                false,
            )
            .unwrap()
        })
    });
    g.bench_function("non-recursive", |b| {
        b.iter(|| thesis::sagittal_two_joint(&leg, black_box(t), false).unwrap())
    });
    // The closed form as a method: its branches, the branch it answers with, and the
    // forward kinematics of the answer (as the fix-point's solution carries its own).
    g.bench_function("closed", |b| {
        b.iter(|| {
            let branches = closed_form::sagittal_two_joint(&leg, black_box(t)).unwrap();
            let (q, _) = closed_form::choose_branch(&leg, t, &branches).unwrap();
            leg.fk_space(q).unwrap()
        })
    });
    // The same two through their stack-held entry points (no heap).
    g.bench_function("fixpoint-no-heap", |b| {
        b.iter(|| {
            thesis::sagittal_two_joint_fixpoint_no_heap(
                &leg,
                black_box(t),
                FixPointOptions::default(),
            )
            .unwrap()
        })
    });
    g.bench_function("closed-no-heap", |b| {
        b.iter(|| closed_form::sagittal_two_joint_no_heap(&leg, black_box(t)).unwrap())
    });
    // Floors: the calls to libm's sin_cos, atan2, acos and asin that each of the two stack-held
    // methods makes on this target (recorded on the counting scalar,
    // `screwkin_experiments::floors`), made again alone.
    let closed_calls =
        closed_form_libm_calls(t).expect("the closed form takes its first branch alone");
    let fixpoint_calls = fixpoint_libm_calls(t);
    g.bench_function("closed-no-heap-libm-alone", |b| {
        b.iter(|| closed_calls.replay())
    });
    g.bench_function("fixpoint-no-heap-libm-alone", |b| {
        b.iter(|| fixpoint_calls.replay())
    });
    g.bench_function("newton", |b| {
        b.iter(|| {
            newton::solve(
                &two,
                black_box(&task),
                &[0.0, 0.0],
                NewtonStep::PseudoInverse,
                it,
            )
            .unwrap()
        })
    });
    g.bench_function("dls", |b| {
        b.iter(|| {
            newton::solve(
                &two,
                black_box(&task),
                &[0.0, 0.0],
                NewtonStep::Damped(DEFAULT_DLS_DAMPING),
                it,
            )
            .unwrap()
        })
    });
    g.bench_function("qp", |b| {
        b.iter(|| {
            qp::solve(
                &two,
                black_box(&task),
                &[0.0, 0.0],
                QpOptions {
                    limits: false,
                    ..QpOptions::default()
                },
            )
            .unwrap()
        })
    });
    g.bench_function("qp-limits", |b| {
        b.iter(|| qp::solve(&two, black_box(&task), &[0.0, 0.0], QpOptions::default()).unwrap())
    });
    // A floor under the QP baseline's time: Clarabel alone, set up once, solving again and
    // again the QP of the first step of the solve with limits (built here as src/ik/qp.rs
    // builds it). benches/performance.py multiplies its time per interior-point iteration by
    // the iterations of the whole solve (`QpSolution::interior_point_iterations`).
    let mut first = first_step_qp(&two, &task).unwrap();
    eprintln!(
        "ik_methods: clarabel-first-qp-alone takes {} interior-point iterations; the solve \
         with limits {} over {} QPs",
        first.1,
        qp::solve(&two, &task, &[0.0, 0.0], QpOptions::default())
            .unwrap()
            .interior_point_iterations,
        qp::solve(&two, &task, &[0.0, 0.0], QpOptions::default())
            .unwrap()
            .qp_solves
    );
    g.bench_function("clarabel-first-qp-alone", |b| {
        b.iter(|| {
            first.0.solve();
            black_box(first.0.solution.status)
        })
    });
    // The same QP at the report's loosest settings (floors::loosest_settings), for an estimate
    // of how far Clarabel's settings alone bring its time down: benches/performance.py
    // multiplies it by the QPs of the solve.
    let mut loosest = first_step_qp_with(&two, &task, loosest_settings().unwrap()).unwrap();
    eprintln!(
        "ik_methods: clarabel-first-qp-alone-loosest takes {} interior-point iterations",
        loosest.1
    );
    g.bench_function("clarabel-first-qp-alone-loosest", |b| {
        b.iter(|| {
            loosest.0.solve();
            black_box(loosest.0.solution.status)
        })
    });
    g.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default()
        .warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(2))
        .sample_size(30);
    targets = all
}
criterion_main!(benches);
