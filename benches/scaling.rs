//! Scaling with the number of joints: forward kinematics, the spatial Jacobian, and one solve
//! by Newton (pseudo-inverse), damped least squares and the Clarabel QP (limits off), on
//! revolute chains of 5, 10, 20, 40 and 80 joints, in one run. Each chain's axes are
//! deterministic pseudo-random unit vectors through points 1 unit apart; each solve starts
//! at 0 towards the position that the configuration `0.05 (1, -1, 1, ...)` rad reaches, so
//! every method converges in a few iterations.
//!
//! Also the dense solves inside Newton and DLS on each chain's 6 x n spatial Jacobian (at the
//! configuration above, right-hand side `(1, ..., 1)`), on nalgebra's `DMatrix` and on faer,
//! side by side: groups `scaling pinv nalgebra` / `scaling pinv faer` (SVD pseudo-inverse)
//! and `scaling dls nalgebra` / `scaling dls faer` (Cholesky of `J J^T + lambda^2 I`); and
//! the same solves alone on chains of 160 to 1280 joints (groups `crossover ...`), where
//! faer overtakes nalgebra.
//!
//! Run: `cargo bench --bench scaling`; the medians land in `target/criterion/scaling <what>/
//! n<joints>`, and `python3 benches/scaling.py` fits each exponent (time ~ n^k).

use criterion::{criterion_group, criterion_main, BatchSize, Criterion};
use screwkin::backend::dense::{self, faer_dense};
use screwkin::chain::{Chain, Joint};
use screwkin::ik::task::Task;
use screwkin::prelude::*;
use std::hint::black_box;
use std::time::Duration;

type B = Nalgebra<f64>;

/// The chain of `n` revolute joints described in the module documentation.
fn chain(n: usize) -> Chain<B> {
    let mut seed = 0x2545_f491_4f6c_dd1d_u64;
    let mut next = move || {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        (seed >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
    };
    let joints = (0..n)
        .map(|i| {
            let a = [next(), next(), next()];
            let norm = (a[0] * a[0] + a[1] * a[1] + a[2] * a[2]).sqrt().max(1e-3);
            let axis = a.map(|x| x / norm);
            let point = [0.0, 0.0, -(i as f64)];
            Joint::revolute(&format!("j{i}"), axis, point, (-3.0, 3.0)).unwrap()
        })
        .collect();
    let home = SE3::from_translation([0.0, 0.0, -(n as f64)]).unwrap();
    Chain::new(joints, home).unwrap()
}

/// The configuration every bench evaluates: `0.05 (1, -1, 1, ...)` rad.
fn configuration(n: usize) -> Vec<f64> {
    (0..n)
        .map(|i| if i % 2 == 0 { 0.05 } else { -0.05 })
        .collect()
}

/// The 6 x n spatial Jacobian at `q`, row by row (the dense solves' input).
fn jacobian_rows(ch: &Chain<B>, q: &[f64]) -> Vec<Vec<f64>> {
    let columns: Vec<[f64; 6]> = ch
        .space_jacobian(q)
        .unwrap()
        .iter()
        .map(|t| t.to_vw_array())
        .collect();
    (0..6)
        .map(|r| columns.iter().map(|col| col[r]).collect())
        .collect()
}

/// A dense solve: the Jacobian's rows, the right-hand side, its parameter (rcond or lambda).
type Solve = fn(&[Vec<f64>], &[f64], f64) -> Option<Vec<f64>>;

/// The four dense solves, nalgebra beside faer, in groups `<prefix> pinv nalgebra`,
/// `<prefix> pinv faer`, `<prefix> dls nalgebra`, `<prefix> dls faer`.
fn dense_solves(prefix: &str) -> [(String, Solve, f64); 4] {
    [
        (
            format!("{prefix} pinv nalgebra"),
            dense::pseudo_inverse_solve,
            1e-12,
        ),
        (
            format!("{prefix} pinv faer"),
            faer_dense::pseudo_inverse_solve,
            1e-12,
        ),
        (
            format!("{prefix} dls nalgebra"),
            dense::damped_least_squares,
            1e-3,
        ),
        (
            format!("{prefix} dls faer"),
            faer_dense::damped_least_squares,
            1e-3,
        ),
    ]
}

fn scaling(c: &mut Criterion) {
    for n in [5usize, 10, 20, 40, 80] {
        let ch = chain(n);
        let q = configuration(n);
        let q0 = vec![0.0; n];
        let t = ch.fk_space(&q).unwrap();
        let tp = B::to_array3(t.translation());
        let task = Task::<B>::position(tp);
        let name = format!("n{n:03}");
        c.benchmark_group("scaling fk")
            .bench_function(&name, |b| b.iter(|| ch.fk_space(black_box(&q)).unwrap()));
        c.benchmark_group("scaling space jacobian")
            .bench_function(&name, |b| {
                b.iter(|| ch.space_jacobian(black_box(&q)).unwrap())
            });
        // The dense solves on the 6 x n spatial Jacobian, nalgebra beside faer.
        let jac = jacobian_rows(&ch, &q);
        let rhs = [1.0; 6];
        let solves = dense_solves("scaling");
        // The two libraries agree on every chain (checked once here).
        for pair in solves.chunks(2) {
            let (a, b) = (&pair[0], &pair[1]);
            let (xa, xb) = (a.1(&jac, &rhs, a.2).unwrap(), b.1(&jac, &rhs, b.2).unwrap());
            let scale = xa.iter().fold(1.0f64, |m, x| m.max(x.abs()));
            let gap = xa
                .iter()
                .zip(&xb)
                .fold(0.0f64, |m, (x, y)| m.max((x - y).abs()));
            assert!(
                gap <= 1e-9 * scale,
                "{} and {} differ by {gap} on {n} joints",
                a.0,
                b.0
            );
        }
        for (group, solve, parameter) in solves {
            c.benchmark_group(group).bench_function(&name, |b| {
                b.iter(|| solve(black_box(&jac), &rhs, parameter).unwrap())
            });
        }
        // The limits ignored, as the chains' are not the point here.
        let opts = IkOptions::default();
        let dls = Dls { damping: 1e-3 };
        c.benchmark_group("scaling newton")
            .bench_function(&name, |b| {
                b.iter(|| Newton.solve(&ch, &task, black_box(&q0), &opts).unwrap())
            });
        c.benchmark_group("scaling dls").bench_function(&name, |b| {
            b.iter(|| dls.solve(&ch, &task, black_box(&q0), &opts).unwrap())
        });
        let qp = ClarabelQp::default();
        let mut g = c.benchmark_group("scaling qp");
        g.sample_size(10);
        g.bench_function(&name, |b| {
            b.iter_batched(
                || q0.clone(),
                |q0| qp.solve(&ch, &task, &q0, &opts).unwrap(),
                BatchSize::SmallInput,
            )
        });
        g.finish();
        // Every solve reaches the target (checked once here, by forward kinematics).
        let solvers: [&dyn IkSolver<B>; 3] = [&Newton, &dls, &qp];
        for solver in solvers {
            let what = solver.name();
            let angles = solver.solve(&ch, &task, &q0, &opts).unwrap().angles;
            let reached = B::to_array3(ch.fk_space(&angles).unwrap().translation());
            let e = (0..3)
                .map(|i| (reached[i] - tp[i]).powi(2))
                .sum::<f64>()
                .sqrt();
            assert!(e < 1e-6, "{what} on {n} joints misses by {e}");
        }
    }
    dense_crossover(c);
}

/// The dense solves alone on longer chains (160 to 1280 joints), nalgebra beside faer: where
/// faer's overtake nalgebra's (`backend::dense::FAER_PSEUDO_INVERSE_FROM_COLUMNS`,
/// `FAER_DAMPED_FROM_COLUMNS`). Groups `crossover pinv nalgebra` / `faer` and `crossover dls
/// nalgebra` / `faer`.
fn dense_crossover(c: &mut Criterion) {
    for n in [160usize, 320, 640, 1280] {
        let ch = chain(n);
        let q = configuration(n);
        let jac = jacobian_rows(&ch, &q);
        let rhs = [1.0; 6];
        let solves = dense_solves("crossover");
        let name = format!("n{n:04}");
        for (group, solve, parameter) in solves {
            let mut g = c.benchmark_group(group);
            g.sample_size(20);
            g.bench_function(&name, |b| {
                b.iter(|| solve(black_box(&jac), &rhs, parameter).unwrap())
            });
            g.finish();
        }
    }
}

criterion_group! {
    name = benches;
    config = Criterion::default().warm_up_time(Duration::from_millis(300)).measurement_time(Duration::from_secs(2));
    targets = scaling
}
criterion_main!(benches);
