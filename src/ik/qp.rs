//! A constrained IK baseline on the Clarabel conic solver: sequential quadratic
//! programming, each step a QP in the joint step `dq`,
//!
//! ```text
//! minimise   1/2 |J dq - e|^2 + mu/2 |dq|^2        (Gauss-Newton / Levenberg-Marquardt)
//! subject to lower <= q + dq <= upper              (the joint limits, hard)
//!            |dq| <= Delta                         (a trust region, Clarabel's second-order cone)
//! ```
//!
//! with a trust radius that grows on a successful step and shrinks on a failed one. It stops
//! on the error tolerance, the step tolerance or the iteration cap, and reports Clarabel's
//! status. Unlike the thesis's clamping after the solve, with limits every iterate (and the
//! answer) stays inside them.
//!
//! Guards: a QP that Clarabel fails on (its status, e.g. `MaxIterations`, typically on a
//! degenerate tiny trust region at a limit) shrinks the trust region and is retried from the
//! same iterate; only when no QP at all succeeds is it an error; a limit that is not finite gives no constraint row (Clarabel has no infinite
//! bounds); the objective gets `mu > 0`, so that even a one-joint QP is strictly convex; a
//! start outside the limits is first moved onto them.

use super::newton::IterationOptions;
use super::task::{finish_iterative, Task};
use super::{IkSolution, IkStatus, STALL_WINDOW};
use crate::backend::Backend;
use crate::chain::Chain;
use crate::error::{Error, Result};
use clarabel::algebra::CscMatrix;
use clarabel::solver::{
    DefaultSettingsBuilder, DefaultSolver, IPSolver, SolverStatus, SupportedConeT,
};

/// The QP baseline's options.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct QpOptions {
    /// The stopping rule.
    pub iterations: IterationOptions,
    /// Respect the joint limits as hard constraints.
    pub limits: bool,
    /// The Levenberg-Marquardt damping `mu` (added to `J^T J`).
    pub damping: f64,
    /// The initial trust radius (radians).
    pub trust_radius: f64,
}

impl Default for QpOptions {
    fn default() -> Self {
        QpOptions {
            iterations: IterationOptions::default(),
            limits: true,
            damping: 1e-9,
            trust_radius: 0.5,
        }
    }
}

/// The QP baseline's answer: the solution and the status of Clarabel's last solve.
#[derive(Clone, Debug, PartialEq)]
pub struct QpSolution<B: Backend<Scalar = f64>> {
    /// The IK solution (angles inside the limits when asked).
    pub solution: IkSolution<B>,
    /// Clarabel's status on the last QP, e.g. `"Solved"` (how the IK ended is
    /// `solution.status`).
    pub solver_status: String,
}

/// One QP step: the minimiser of the model within the trust region and the limits.
fn qp_step(
    j: &[Vec<f64>],
    e: &[f64],
    bounds: &[(f64, f64)],
    radius: f64,
    mu: f64,
) -> Result<(Vec<f64>, SolverStatus)> {
    let n = bounds.len();
    let m = j.len();
    // P = J^T J + mu I (upper triangle), q = -J^T e.
    let mut p = vec![vec![0.0; n]; n];
    for (a, row) in p.iter_mut().enumerate() {
        for (b, entry) in row.iter_mut().enumerate().skip(a) {
            *entry = (0..m).map(|k| j[k][a] * j[k][b]).sum::<f64>() + if a == b { mu } else { 0.0 };
        }
    }
    let q: Vec<f64> = (0..n)
        .map(|a| -(0..m).map(|k| j[k][a] * e[k]).sum::<f64>())
        .collect();
    let mut rows: Vec<Vec<f64>> = Vec::new();
    let mut b = Vec::new();
    for (i, &(lo, hi)) in bounds.iter().enumerate() {
        if hi.is_finite() {
            let mut r = vec![0.0; n];
            r[i] = 1.0;
            rows.push(r);
            b.push(hi);
        }
        if lo.is_finite() {
            let mut r = vec![0.0; n];
            r[i] = -1.0;
            rows.push(r);
            b.push(-lo);
        }
    }
    let boxes = rows.len();
    rows.push(vec![0.0; n]);
    b.push(radius);
    for i in 0..n {
        let mut r = vec![0.0; n];
        r[i] = -1.0;
        rows.push(r);
        b.push(0.0);
    }
    let mut cones = Vec::new();
    if boxes > 0 {
        cones.push(SupportedConeT::NonnegativeConeT(boxes));
    }
    cones.push(SupportedConeT::SecondOrderConeT(n + 1));
    let settings = DefaultSettingsBuilder::default()
        .verbose(false)
        .max_iter(200)
        .tol_gap_abs(1e-12)
        .tol_gap_rel(1e-12)
        .tol_feas(1e-12)
        .build()
        .map_err(|e| Error::SolverFailed {
            status: format!("settings: {e}"),
        })?;
    let pm = CscMatrix::from(&p);
    let am = CscMatrix::from(&rows);
    let mut solver = DefaultSolver::new(&pm, &q, &am, &b, &cones, settings).map_err(|e| {
        Error::SolverFailed {
            status: format!("setup: {e}"),
        }
    })?;
    solver.solve();
    let status = solver.solution.status;
    match status {
        SolverStatus::Solved | SolverStatus::AlmostSolved => {
            let x = solver.solution.x.clone();
            if x.iter().all(|v| v.is_finite()) {
                Ok((x, status))
            } else {
                Err(Error::SolverFailed {
                    status: format!("{status:?} with a non-finite step"),
                })
            }
        }
        other => Err(Error::SolverFailed {
            status: format!("{other:?}"),
        }),
    }
}

/// The SQP baseline from `q0` towards `task`.
pub fn solve<B: Backend<Scalar = f64>>(
    chain: &Chain<B>,
    task: &Task<B>,
    q0: &[f64],
    options: QpOptions,
) -> Result<QpSolution<B>> {
    chain.check_configuration(q0)?;
    task.check()?;
    options.iterations.check()?;
    for (what, x) in [
        ("the damping", options.damping),
        ("the trust radius", options.trust_radius),
    ] {
        if !(x.is_finite() && x > 0.0) {
            return Err(Error::OutOfRange {
                what,
                value: x,
                valid: "a finite number > 0",
            });
        }
    }
    let limits: Vec<(f64, f64)> = chain
        .joints()
        .iter()
        .map(|j| {
            if options.limits {
                (j.lower, j.upper)
            } else {
                (f64::NEG_INFINITY, f64::INFINITY)
            }
        })
        .collect();
    let mut q: Vec<f64> = q0
        .iter()
        .zip(&limits)
        .map(|(x, (lo, hi))| x.max(*lo).min(*hi))
        .collect();
    let cost = |pose: &crate::lie::SE3<B>| task.error(pose).iter().map(|x| x * x).sum::<f64>();
    let mut pose = chain.fk_space(&q)?;
    let mut current = cost(&pose);
    let mut radius = options.trust_radius;
    let mut residuals = Vec::new();
    let mut status = String::from("Unsolved");
    let mut iterations = 0;
    let it = options.iterations;
    let mut ending = IkStatus::MaxIterations;
    let (mut solved, mut failures) = (0usize, 0usize);
    let (mut best, mut since_best) = (current, 0usize);
    while iterations < it.max_iterations {
        if task.position_error(&pose) <= it.tolerance
            && task.orientation_error(&pose) <= it.tolerance
        {
            ending = IkStatus::Converged;
            break;
        }
        iterations += 1;
        let e = task.error(&pose);
        let j = task.jacobian(chain, &q, &pose)?;
        let bounds: Vec<(f64, f64)> = limits
            .iter()
            .zip(&q)
            .map(|((lo, hi), x)| (lo - x, hi - x))
            .collect();
        let (dq, s) = match qp_step(&j, &e, &bounds, radius, options.damping) {
            Ok(step) => step,
            Err(Error::SolverFailed { status: failure }) => {
                // A QP Clarabel cannot solve (typically a degenerate, tiny trust region at a
                // limit): shrink the region and try again from the same iterate.
                status = failure;
                failures += 1;
                radius /= 4.0;
                residuals.push(task.position_error(&pose));
                if radius <= it.step_tolerance.max(1e-12) {
                    ending = IkStatus::Stalled;
                    break;
                }
                continue;
            }
            Err(other) => return Err(other),
        };
        status = format!("{s:?}");
        solved += 1;
        // Clarabel meets the bounds to its own tolerance (about 1e-8); the projection makes
        // them exact, so that no returned angle is outside its limits.
        let trial: Vec<f64> = q
            .iter()
            .zip(&dq)
            .zip(&limits)
            .map(|((a, d), (lo, hi))| (a + d).max(*lo).min(*hi))
            .collect();
        // A trial outside the joints' domain is a failed step.
        let Ok(trial_pose) = chain.fk_space(&trial) else {
            radius /= 4.0;
            residuals.push(task.position_error(&pose));
            if radius <= it.step_tolerance.max(1e-12) {
                ending = IkStatus::Stalled;
                break;
            }
            continue;
        };
        let trial_cost = cost(&trial_pose);
        let step = dq.iter().map(|d| d * d).sum::<f64>().sqrt();
        if trial_cost < current {
            q = trial;
            pose = trial_pose;
            current = trial_cost;
            if step >= 0.9 * radius {
                radius = (radius * 2.0).min(2.0);
            }
        } else {
            radius /= 4.0;
        }
        residuals.push(task.position_error(&pose));
        if step <= it.step_tolerance || radius <= it.step_tolerance.max(1e-12) {
            ending = IkStatus::Stalled;
            break;
        }
        // No improvement of the cost on its best (by at least a relative 1e-9) for
        // STALL_WINDOW iterations.
        if current < best * (1.0 - 1e-9) {
            (best, since_best) = (current, 0);
        } else {
            since_best += 1;
            if since_best >= STALL_WINDOW {
                ending = IkStatus::Stalled;
                break;
            }
        }
    }
    if solved == 0 && failures > 0 {
        return Err(Error::SolverFailed { status });
    }
    let solution = finish_iterative(chain, task, q, iterations, ending, it.tolerance, residuals)?;
    Ok(QpSolution {
        solution,
        solver_status: status,
    })
}
