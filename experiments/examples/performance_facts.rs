//! The facts of the performance report that are not timings (`benches/performance.sh` runs
//! this and `benches/performance.py` reads its output): the rounding drift of long products
//! of rotations under three policies, the floating-point operations of PK1, of the leg's
//! forward kinematics and of the thesis's walk (counted by running the library's code on a
//! counting scalar, `screwkin_experiments::flops`), the floors' counts (libm calls, QPs and
//! Clarabel's iterations), and the heap allocations per call of the hot paths (counted by a
//! counting global allocator).
//!
//! Output: CSV on standard output, `fact,value,unit,note`.
//! Run: `cargo run --release -p screwkin-experiments --example performance_facts`.

use screwkin::backend::{Arrays, Faer};
use screwkin::ik::task::Task;
use screwkin::lie::so3::reorthonormalize;
use screwkin::lie::{LieGroup, SO3Tangent, SE3, SO3};
use screwkin::prelude::*;
use screwkin::robonova::closed_form;
use screwkin::robonova::model::robonova_right_leg;
use screwkin::robonova::thesis_ik::{self, FixPointOptions};
use screwkin::subproblems::{pk1, pk2, pk3, RotationAxis};
use screwkin::testing::allocations::{allocations_per_call, CountingAllocator};
use screwkin_experiments::floors::{
    closed_form_libm_calls, first_step_qp, first_step_qp_with, fixpoint_libm_calls,
    loosest_settings, walk_libm_calls,
};
use screwkin_experiments::flops::{count, Counted, LibmCalls, Tally};
use std::hint::black_box;

#[global_allocator]
static GLOBAL: CountingAllocator = CountingAllocator;

type B = Nalgebra<f64>;
type C = Arrays<Counted>;

/// The same problems as the benches (`peers/benches/subproblems_and_fk.rs`).
const PK1_AXIS: [f64; 3] = [0.0, 0.6, 0.8];
const PK1_P: [f64; 3] = [1.0, -2.0, 0.5];
const PK1_ANGLE: f64 = 0.7;
const LEG_ANGLES: [f64; 5] = [-0.3, 0.4, -0.8, 0.5, 0.2];

fn row(fact: &str, value: impl std::fmt::Display, unit: &str, note: &str) {
    println!("{fact},{value},{unit},{note}");
}

fn tally_rows(what: &str, t: Tally) {
    row(
        &format!("{what} flops"),
        t.basic(),
        "operations",
        "+ - * / and sqrt",
    );
    row(
        &format!("{what} add"),
        t.add,
        "operations",
        "additions and subtractions",
    );
    row(
        &format!("{what} mul"),
        t.mul,
        "operations",
        "multiplications",
    );
    row(&format!("{what} div"), t.div, "operations", "divisions");
    row(
        &format!("{what} sqrt"),
        t.sqrt,
        "operations",
        "square roots",
    );
    row(
        &format!("{what} elementary"),
        t.elementary,
        "calls",
        "sin cos atan2 asin acos",
    );
    row(
        &format!("{what} compare"),
        t.compare,
        "operations",
        "comparisons and tests",
    );
}

/// The same 1000 random rotations (Shoemake's uniform samples, a fixed seed).
fn factors() -> Vec<SO3<B>> {
    let mut seed = 0x5eed_u64;
    let mut uniform = move || {
        seed = seed
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (seed >> 11) as f64 / (1u64 << 53) as f64
    };
    (0..1000)
        .map(|_| SO3::from_uniform_samples(uniform(), uniform(), uniform()).unwrap())
        .collect()
}

/// `max |M^T M - I|`.
fn departure(m: &nalgebra::Matrix3<f64>) -> f64 {
    (m.transpose() * m - nalgebra::Matrix3::identity())
        .abs()
        .max()
}

/// The largest `max |R^T R - I|` over `n` products of [`factors`], each step
/// `m <- step(m, factor)` (the largest along the chain, not only at its end).
fn drift(
    n: usize,
    step: impl Fn(&nalgebra::Matrix3<f64>, &SO3<B>) -> nalgebra::Matrix3<f64>,
) -> f64 {
    let fs = factors();
    let mut m = nalgebra::Matrix3::identity();
    let mut worst = 0.0f64;
    for i in 0..n {
        m = step(&m, &fs[i % fs.len()]);
        worst = worst.max(departure(&m));
    }
    worst
}

fn main() {
    println!("fact,value,unit,note");
    let n = 1_000_000;
    let fs = factors();
    let mut r = SO3::<B>::identity();
    let mut worst = 0.0f64;
    for i in 0..n {
        r = r.compose(&fs[i % fs.len()]);
        worst = worst.max(r.orthonormality_error());
    }
    row(
        "drift compose",
        format!("{worst:.3e}"),
        "max |R^T R - I|",
        "largest over 10^6 products by SO3::compose (re-orthonormalised every 32 products)",
    );
    // The bare matrix product, never corrected (as nalgebra's Rotation3 does).
    row(
        "drift plain",
        format!("{:.3e}", drift(n, |m, f| m * f.matrix())),
        "max |R^T R - I|",
        "largest over 10^6 bare matrix products",
    );
    row(
        "drift every",
        format!(
            "{:.3e}",
            drift(n, |m, f| reorthonormalize::<B>(&(m * f.matrix())))
        ),
        "max |R^T R - I|",
        "largest over 10^6 products each re-orthonormalised",
    );

    // Operation counts of the library's own code.
    let c = |x: [f64; 3]| C::vec3(x[0].into(), x[1].into(), x[2].into());
    let axis = RotationAxis::<C>::new(PK1_AXIS.map(Counted::new), [Counted::new(0.0); 3]).unwrap();
    let x = Twist::<B>::revolute(PK1_AXIS, [0.0; 3]).unwrap();
    let k: [f64; 3] = x.exp(PK1_ANGLE).act(&nalgebra::Vector3::from(PK1_P)).into();
    let (solution, t) = count(|| pk1(&axis, &c(PK1_P), &c(k)).unwrap());
    assert!((solution.theta.value() - PK1_ANGLE).abs() < 1e-12);
    tally_rows("PK1", t);
    // PK2 on two axes through the origin (the bench's problem).
    let (w1, w2) = ([1.0, 0.0, 0.0], [0.0, 0.6, 0.8]);
    let (x1, x2) = (
        Twist::<B>::revolute(w1, [0.0; 3]).unwrap(),
        Twist::<B>::revolute(w2, [0.0; 3]).unwrap(),
    );
    let k2: [f64; 3] = x1
        .exp(0.4)
        .act(&x2.exp(-1.1).act(&nalgebra::Vector3::from(PK1_P)))
        .into();
    let a1 = RotationAxis::<C>::new(w1.map(Counted::new), [Counted::new(0.0); 3]).unwrap();
    let a2 = RotationAxis::<C>::new(w2.map(Counted::new), [Counted::new(0.0); 3]).unwrap();
    let (_, t) = count(|| pk2(&a1, &a2, &c(PK1_P), &c(k2)).unwrap());
    tally_rows("PK2", t);
    let leg = robonova_right_leg::<C>();
    let q = LEG_ANGLES.map(Counted::new);
    let (foot, t) = count(|| leg.fk_space(&q).unwrap());
    let expected = robonova_right_leg::<B>().fk_space(&LEG_ANGLES).unwrap();
    assert!((foot.translation()[0].value() - expected.translation()[0]).abs() < 1e-12);
    tally_rows("leg FK", t);

    // The passes of the thesis's walk (the fix-point per position).
    let data = screwkin_experiments::thesis_data::thesis().unwrap();
    let walk = thesis_ik::step_sequence(
        &robonova_right_leg::<B>(),
        &data.walk,
        FixPointOptions::default(),
        Limits::Ignore,
    )
    .unwrap();
    let passes: Vec<usize> = walk.iter().map(|s| s.solution.iterations).collect();
    row(
        "walk passes",
        passes.iter().sum::<usize>(),
        "passes",
        &format!(
            "fix-point passes over the {} positions: {}",
            passes.len(),
            passes
                .iter()
                .map(|p| p.to_string())
                .collect::<Vec<_>>()
                .join(" ")
        ),
    );

    // The floors' counts (screwkin_experiments::floors): the libm calls of the walk and of
    // the two stack-held methods on the IK benches' target (that of 4.2.3), and the QPs and
    // Clarabel iterations of the QP baseline there.
    let libm_row = |what: &str, calls: &LibmCalls| {
        row(
            &format!("{what} libm calls"),
            calls.replayed(),
            "calls",
            &format!(
                "{} sin_cos {} atan2 {} acos {} asin replayed; {} other calls not replayed",
                calls.sin_cos.len(),
                calls.atan2.len(),
                calls.acos.len(),
                calls.asin.len(),
                calls.other.len()
            ),
        )
    };
    libm_row("walk", &walk_libm_calls(&data.walk));
    // The operations of the walk by the thesis's method, counted as PK1's and the FK's are.
    let counted_walk: Vec<[Counted; 3]> = data.walk.iter().map(|h| h.map(Counted::new)).collect();
    let counted_leg = robonova_right_leg::<C>();
    let (counted, t) = count(|| {
        thesis_ik::step_sequence(
            &counted_leg,
            &counted_walk,
            FixPointOptions::default(),
            Limits::Ignore,
        )
        .unwrap()
    });
    assert_eq!(
        counted
            .iter()
            .map(|s| s.solution.iterations)
            .collect::<Vec<_>>(),
        passes,
        "the walk on the counting scalar makes the same passes"
    );
    tally_rows("walk", t);
    let bench_target = data.target("4.2.3").unwrap();
    libm_row(
        "closed-no-heap",
        &closed_form_libm_calls(bench_target)
            .expect("the closed form takes its first branch alone"),
    );
    libm_row("fixpoint-no-heap", &fixpoint_libm_calls(bench_target));
    let two = robonova_right_leg::<B>().subchain(&[1, 2]).unwrap();
    let task = Task::<B>::position(bench_target);
    let solved = ClarabelQp::default()
        .solve(&two, &task, &[0.0, 0.0], &IkOptions::within_limits())
        .unwrap()
        .solver
        .unwrap();
    row("qp-limits QPs", solved.solves, "QPs", "one per step");
    row(
        "qp-limits interior-point iterations",
        solved.iterations,
        "iterations",
        "Clarabel's, over the solve's QPs",
    );
    let (first_solver, first) = first_step_qp(&two, &task).unwrap();
    row(
        "first QP interior-point iterations",
        first,
        "iterations",
        "Clarabel's, on the first step's QP (benches/ik_methods.rs times it alone)",
    );
    let (loose_solver, loose) = first_step_qp_with(&two, &task, loosest_settings().unwrap())
        .expect("Clarabel solves the first QP at its loosest settings");
    let step = |x: &[f64]| {
        x.iter()
            .map(|v| format!("{v:.4}"))
            .collect::<Vec<_>>()
            .join(" ")
    };
    let (dq, dq_loose) = (&first_solver.solution.x, &loose_solver.solution.x);
    let norm = |x: &[f64]| x.iter().map(|v| v * v).sum::<f64>().sqrt();
    let turn = (dq.iter().zip(dq_loose).map(|(a, b)| a * b).sum::<f64>()
        / (norm(dq) * norm(dq_loose)))
    .clamp(-1.0, 1.0)
    .acos()
    .to_degrees();
    row(
        "first QP interior-point iterations at the loosest settings",
        loose,
        "iterations",
        &format!(
            "on the first step's QP at floors::loosest_settings (tolerances 1e-1; no \
             equilibration or refinement); its step (rad) {} against {} at the baseline's \
             settings: {:.3} of its length; turned by {turn:.1} deg",
            step(dq_loose),
            step(dq),
            norm(dq_loose) / norm(dq)
        ),
    );

    // Heap allocations per call.
    let v = |x: f64, y: f64, z: f64| nalgebra::Vector3::new(x, y, z);
    let phi = SO3Tangent::<B>::new(0.3, -1.1, 0.8);
    let r = SO3::<B>::exp(&phi);
    let s = SO3::<B>::exp(&SO3Tangent::new(-0.4, 0.2, 2.9));
    let xi = Twist::<B>::from_vw_array([2.5, 0.4, -19.0, 0.3, -1.1, 0.8]);
    let g = SE3::<B>::exp(&xi);
    let a1 = RotationAxis::<B>::new([0.0, 0.0, 1.0], [0.0; 3]).unwrap();
    let a2 = RotationAxis::<B>::new([1.0, 0.0, 0.0], [0.0; 3]).unwrap();
    let leg = robonova_right_leg::<B>();
    let target = [2.5, 6.0, -17.0];
    type F = Faer<f64>;
    let phi_f = SO3Tangent::<F>::new(0.3, -1.1, 0.8);
    let r_f = SO3::<F>::exp(&phi_f);
    let s_f = SO3::<F>::exp(&SO3Tangent::new(-0.4, 0.2, 2.9));
    let leg_f = robonova_right_leg::<F>();
    let cases: [(&str, f64); 17] = [
        (
            "SO3 exp",
            allocations_per_call(|| SO3::<B>::exp(black_box(&phi))),
        ),
        ("SO3 log", allocations_per_call(|| black_box(&s).log())),
        (
            "SO3 exp (faer backend)",
            allocations_per_call(|| SO3::<F>::exp(black_box(&phi_f))),
        ),
        (
            "SO3 log (faer backend)",
            allocations_per_call(|| black_box(&s_f).log()),
        ),
        (
            "SO3 compose (faer backend)",
            allocations_per_call(|| black_box(&r_f).compose(&s_f)),
        ),
        (
            "leg FK (faer backend)",
            allocations_per_call(|| leg_f.fk_space(black_box(&LEG_ANGLES))),
        ),
        (
            "SO3 compose",
            allocations_per_call(|| black_box(&r).compose(&s)),
        ),
        (
            "SE3 exp",
            allocations_per_call(|| SE3::<B>::exp(black_box(&xi))),
        ),
        ("SE3 log", allocations_per_call(|| black_box(&g).log())),
        (
            "PK1",
            allocations_per_call(|| pk1(&a1, black_box(&v(1.0, 0.0, 0.0)), &v(0.0, 1.0, 0.0))),
        ),
        (
            "PK2",
            allocations_per_call(|| pk2(&a1, &a2, black_box(&v(1.0, 0.0, 0.0)), &v(0.0, 0.6, 0.8))),
        ),
        (
            "PK3",
            allocations_per_call(|| pk3(&a1, black_box(&v(1.0, 0.0, 0.0)), &v(0.0, 2.0, 0.0), 2.0)),
        ),
        (
            "leg FK",
            allocations_per_call(|| leg.fk_space(black_box(&LEG_ANGLES))),
        ),
        (
            "closed form",
            allocations_per_call(|| closed_form::sagittal_two_joint(&leg, black_box(target))),
        ),
        (
            "closed form (no heap)",
            allocations_per_call(|| {
                closed_form::sagittal_two_joint_no_heap(&leg, black_box(target))
            }),
        ),
        (
            "fix-point (no heap)",
            allocations_per_call(|| {
                thesis_ik::sagittal_two_joint_fixpoint_no_heap(
                    &leg,
                    black_box(target),
                    FixPointOptions::default(),
                )
            }),
        ),
        (
            "fix-point",
            allocations_per_call(|| {
                thesis_ik::sagittal_two_joint_fixpoint(
                    &leg,
                    black_box(target),
                    FixPointOptions::default(),
                    Limits::Ignore,
                )
            }),
        ),
    ];
    for (what, n) in cases {
        row(
            &format!("{what} allocations"),
            n,
            "per call",
            "counting global allocator",
        );
    }
}
