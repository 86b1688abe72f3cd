//! One solve by each IK method on the thesis's forward sagittal target (that of 4.2.3), in
//! one run. Ratios: `python3 benches/ratios.py fixpoint` (group "IK solve").

use clarabel::solver::IPSolver;
use criterion::{criterion_group, criterion_main, Criterion};
use screwkin::prelude::*;
use screwkin::robonova::closed_form;
use screwkin::robonova::model::robonova_right_leg;
use screwkin::robonova::thesis_ik::{self, FixPointOptions};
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
    let mut g = c.benchmark_group("IK solve");
    g.bench_function("fixpoint", |b| {
        b.iter(|| {
            thesis_ik::sagittal_two_joint_fixpoint(
                &leg,
                black_box(t),
                FixPointOptions::default(),
                Limits::Ignore,
            )
            .unwrap()
        })
    });
    g.bench_function("non-recursive", |b| {
        b.iter(|| thesis_ik::sagittal_two_joint(&leg, black_box(t), Limits::Ignore).unwrap())
    });
    // The closed form as a method: its branches, the branch it answers with, and the
    // forward kinematics of the answer (as the fix-point's solution carries its own).
    g.bench_function("closed", |b| {
        b.iter(|| {
            let branches = closed_form::sagittal_two_joint(&leg, black_box(t)).unwrap();
            let (q, _) = screwkin::ik::closed_form::choose_branch(&leg, t, &branches).unwrap();
            leg.fk_space(q).unwrap()
        })
    });
    // The same two through their stack-held entry points (no heap).
    g.bench_function("fixpoint-no-heap", |b| {
        b.iter(|| {
            thesis_ik::sagittal_two_joint_fixpoint_no_heap(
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
    // The general methods through the library's one IK interface (`ik::Method`), the QP once
    // more with the limits as hard constraints.
    for (method, limits, name) in screwkin_experiments::ik_comparison::general_runs() {
        let options = IkOptions {
            limits,
            ..IkOptions::default()
        };
        g.bench_function(name, |b| {
            b.iter(|| {
                method
                    .solve(&two, black_box(&task), &[0.0, 0.0], &options)
                    .unwrap()
            })
        });
    }
    // A floor under the QP baseline's time: Clarabel alone, set up once, solving again and
    // again the QP of the first step of the solve with limits (as the library builds it,
    // `screwkin::internals::first_step_qp`). benches/performance.py multiplies its time per interior-point
    // iteration by the iterations of the whole solve (`SolverReport::iterations`).
    let mut first = first_step_qp(&two, &task).unwrap();
    let report = ClarabelQp::default()
        .solve(&two, &task, &[0.0, 0.0], &IkOptions::within_limits())
        .unwrap()
        .solver
        .unwrap();
    eprintln!(
        "ik_methods: clarabel-first-qp-alone takes {} interior-point iterations; the solve \
         with limits {} over {} QPs",
        first.1, report.iterations, report.solves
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
