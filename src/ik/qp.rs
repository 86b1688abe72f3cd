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
//!
//! One Clarabel solver serves every step of a solve: it is built on the first step's QP and
//! then given each new `P`, `q` and `b` in place (the structure never changes), with
//! Clarabel's default settings but for two (no printing; no presolve, which data updating
//! needs). The model is divided by `|e|^2` so that those defaults stay accurate as the
//! residual shrinks (see `StepSolver::step`).

use super::solver::{IkOptions, IkSolver};
use super::task::{finish_iterative, Task};
use super::{IkSolution, IkStatus, LimitHandling, Limits, SolverReport, STALL_WINDOW};
use crate::backend::Backend;
use crate::chain::Chain;
use crate::error::{Error, Result};
use clarabel::algebra::CscMatrix;
use clarabel::solver::{
    DefaultSettings, DefaultSettingsBuilder, DefaultSolver, IPSolver, SolverStatus, SupportedConeT,
};

/// Sequential QP on the Clarabel conic solver (this module): each step a damped
/// Gauss-Newton QP with the joint limits as hard constraints ([`Limits::Respect`]) and a
/// second-order-cone trust region. Its answer reports Clarabel's work in
/// [`IkSolution::solver`].
///
/// ```
/// use screwkin::prelude::*;
/// let leg = screwkin::robonova::model::robonova_right_leg::<NalgebraF64>();
/// let p = *leg.fk_space(&[0.0, -0.2, 0.5, -0.3, 0.0]).unwrap().translation();
/// let task = TaskF64::position([p.x, p.y, p.z]);
/// let s = ClarabelQp::default().solve(&leg, &task, &[0.0; 5], &IkOptions::within_limits());
/// let s = s.unwrap();
/// assert!(s.solved() && s.limits == LimitHandling::Enforced);
/// assert!(s.solver.unwrap().solves >= 1);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ClarabelQp {
    /// The Levenberg-Marquardt damping `mu` added to `J^T J`.
    pub damping: f64,
    /// The initial trust radius (radians).
    pub trust_radius: f64,
}

impl ClarabelQp {
    /// The method's name: `"qp"`.
    pub const NAME: &'static str = "qp";
}

impl Default for ClarabelQp {
    fn default() -> Self {
        ClarabelQp {
            damping: 1e-9,
            trust_radius: 0.5,
        }
    }
}

impl<B: Backend<Scalar = f64>> IkSolver<B> for ClarabelQp {
    fn name(&self) -> &'static str {
        Self::NAME
    }
    fn limit_handling(&self) -> LimitHandling {
        LimitHandling::Enforced
    }
    fn solve(
        &self,
        chain: &Chain<B>,
        task: &Task<B>,
        seed: &[f64],
        options: &IkOptions,
    ) -> Result<IkSolution<B>> {
        solve(chain, task, seed, self, options)
    }
}

/// The QP of every step of one solve, on one Clarabel solver.
///
/// The problem's structure is the same at every step: `P = J^T J + mu I` is dense (its upper
/// triangle), the constraint matrix `A` holds a `+1` and a `-1` row for each finite upper and
/// lower limit and the `n + 1` rows of the trust region's cone, and only the numbers `P`, `q`
/// and `b` change. So the solver is built once, on the first step's data (its equilibration,
/// its KKT matrix's pattern and symbolic factorisation, its work vectors), and each later step
/// overwrites `P`, `q` and `b` in place (Clarabel's data updating, which needs the presolve
/// off) and solves again. Clarabel starts every solve from its default point, so a step's
/// answer does not depend on the steps before it, only the scaling computed at the first one.
struct StepSolver {
    /// The solver, once the first step has built it.
    solver: Option<DefaultSolver<f64>>,
    /// For each limit row of `A`, in order: the joint and whether it is the upper limit.
    limit_rows: Vec<(usize, bool)>,
    /// The values of `P`'s upper triangle, column by column (rows 0 to the column).
    p: Vec<f64>,
    /// The linear term `q = -J^T e`.
    q: Vec<f64>,
    /// The right-hand side `b`: the limit rows, then the cone's `(radius, 0, ..., 0)`.
    b: Vec<f64>,
    /// `A`, which does not change.
    a: CscMatrix<f64>,
    /// The cones: the limit rows' nonnegative cone (if any) and the trust region's
    /// second-order cone.
    cones: Vec<SupportedConeT<f64>>,
    /// The QPs given to Clarabel so far.
    solves: usize,
    /// Clarabel's interior-point iterations so far, summed over those QPs.
    iterations: usize,
}

impl StepSolver {
    /// The structure for `n` joints with these (absolute) limits.
    fn new(limits: &[(f64, f64)]) -> Self {
        let n = limits.len();
        let mut limit_rows = Vec::new();
        for (i, &(lo, hi)) in limits.iter().enumerate() {
            if hi.is_finite() {
                limit_rows.push((i, true));
            }
            if lo.is_finite() {
                limit_rows.push((i, false));
            }
        }
        let boxes = limit_rows.len();
        // A, column by column: joint i's limit rows (+1 upper, -1 lower), then its row of the
        // cone, -1 at row boxes + 1 + i (row `boxes` is the cone's first, all zero), so that
        // b - A dq = (limit slacks; radius, dq) with (radius, dq) in the second-order cone.
        let (mut colptr, mut rowval, mut nzval) = (vec![0], Vec::new(), Vec::new());
        for i in 0..n {
            for (row, &(joint, upper)) in limit_rows.iter().enumerate() {
                if joint == i {
                    rowval.push(row);
                    nzval.push(if upper { 1.0 } else { -1.0 });
                }
            }
            rowval.push(boxes + 1 + i);
            nzval.push(-1.0);
            colptr.push(rowval.len());
        }
        let a = CscMatrix::new(boxes + 1 + n, n, colptr, rowval, nzval);
        let mut cones = Vec::new();
        if boxes > 0 {
            cones.push(SupportedConeT::NonnegativeConeT(boxes));
        }
        cones.push(SupportedConeT::SecondOrderConeT(n + 1));
        StepSolver {
            solver: None,
            limit_rows,
            p: vec![0.0; n * (n + 1) / 2],
            q: vec![0.0; n],
            b: vec![0.0; boxes + 1 + n],
            a,
            cones,
            solves: 0,
            iterations: 0,
        }
    }

    /// `P`'s pattern: the whole upper triangle, zeros included, so that every step's `P`
    /// fits it.
    fn p_matrix(&self, n: usize) -> CscMatrix<f64> {
        let mut colptr = vec![0];
        let mut rowval = Vec::with_capacity(self.p.len());
        for c in 0..n {
            rowval.extend(0..=c);
            colptr.push(rowval.len());
        }
        CscMatrix::new(n, n, colptr, rowval, self.p.clone())
    }

    /// Writes the step's `P`, `q` and `b` (see [`StepSolver::step`]).
    fn fill(&mut self, j: &[Vec<f64>], e: &[f64], bounds: &[(f64, f64)], radius: f64, mu: f64) {
        let n = bounds.len();
        let m = j.len();
        // P = (J^T J + mu I) / |e|^2 (upper triangle), q = -J^T e / |e|^2: the model divided
        // by |e|^2, which leaves its minimiser alone. Its value at dq = 0 is 0 and its
        // minimum is at least -1/2 (|J dq - e|^2 >= 0), so Clarabel's duality-gap test, an
        // absolute 1e-8 for objectives below 1, asks for 1e-8 |e|^2 of the undivided model
        // whatever the size of e. Measured (Clarabel 0.11 at its defaults):
        // with the division, the comparison's QP within the limits (`screwkin reproduce`)
        // reaches all 422 targets reachable within them; without it, 412, the others
        // stalling on inexact steps; and the free steps of this module's test leave a
        // gradient of at most 2.3e-10 |e| with it, about 8e-9 |e| without.
        let e2: f64 = e.iter().map(|x| x * x).sum();
        let inv = 1.0 / e2;
        // (e = 0, or |e|^2 so small that 1 / |e|^2 overflows: the model as it is; e is
        // finite, the error of a finite pose.)
        let scale = if inv.is_finite() { inv } else { 1.0 };
        let mut k = 0;
        for c in 0..n {
            for r in 0..=c {
                self.p[k] =
                    (0..m).map(|i| j[i][r] * j[i][c]).sum::<f64>() + if r == c { mu } else { 0.0 };
                self.p[k] *= scale;
                k += 1;
            }
        }
        for (a, qa) in self.q.iter_mut().enumerate() {
            *qa = -scale * (0..m).map(|i| j[i][a] * e[i]).sum::<f64>();
        }
        for (row, &(joint, upper)) in self.limit_rows.iter().enumerate() {
            let (lo, hi) = bounds[joint];
            self.b[row] = if upper { hi } else { -lo };
        }
        self.b[self.limit_rows.len()] = radius;
    }

    /// One QP step: the minimiser of the model within the trust region and the bounds
    /// `bounds[i] = (lower - q_i, upper - q_i)` on the step.
    fn step(
        &mut self,
        j: &[Vec<f64>],
        e: &[f64],
        bounds: &[(f64, f64)],
        radius: f64,
        mu: f64,
    ) -> Result<(Vec<f64>, SolverStatus)> {
        self.solves += 1;
        self.fill(j, e, bounds, radius, mu);
        let n = bounds.len();
        let failed = |what: &str, e: &dyn std::fmt::Display| Error::SolverFailed {
            status: format!("{what}: {e}"),
        };
        match self.solver.as_mut() {
            Some(solver) => {
                solver
                    .update_P(&self.p)
                    .map_err(|e| failed("update of P", &e))?;
                solver
                    .update_q(&self.q)
                    .map_err(|e| failed("update of q", &e))?;
                solver
                    .update_b(&self.b)
                    .map_err(|e| failed("update of b", &e))?;
            }
            None => {
                let settings = clarabel_settings()?;
                let pm = self.p_matrix(n);
                let solver =
                    DefaultSolver::new(&pm, &self.q, &self.a, &self.b, &self.cones, settings)
                        .map_err(|e| failed("setup", &e))?;
                self.solver = Some(solver);
            }
        }
        let solver = self.solver.as_mut().expect("built above");
        solver.solve();
        self.iterations += solver.info.iterations as usize;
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
}

/// Clarabel's settings for every QP of the baseline: its defaults (tolerances 1e-8) but for
/// two, no printing and no presolve (which the baseline's data updating, `update_P`,
/// `update_q` and `update_b` on one solver, needs).
pub(crate) fn clarabel_settings() -> Result<DefaultSettings<f64>> {
    DefaultSettingsBuilder::default()
        .verbose(false)
        .presolve_enable(false)
        .build()
        .map_err(|e| Error::SolverFailed {
            status: format!("settings: {e}"),
        })
}

/// The bounds the QP puts on each joint's absolute value: the chain's limits with
/// [`Limits::Respect`], none (infinite) otherwise.
fn qp_limits<B: Backend<Scalar = f64>>(chain: &Chain<B>, options: &IkOptions) -> Vec<(f64, f64)> {
    chain
        .joints()
        .iter()
        .map(|j| match options.limits {
            Limits::Respect => (j.lower, j.upper),
            Limits::Ignore => (f64::NEG_INFINITY, f64::INFINITY),
        })
        .collect()
}

/// Checks the inputs of a solve: the seed, the task, the stopping rule and the method's
/// parameters (finite and positive).
fn check_inputs<B: Backend<Scalar = f64>>(
    chain: &Chain<B>,
    task: &Task<B>,
    q0: &[f64],
    params: &ClarabelQp,
    options: &IkOptions,
) -> Result<()> {
    chain.check_configuration(q0)?;
    task.check()?;
    options.iterations.check()?;
    for (what, x) in [
        ("the damping", params.damping),
        ("the trust radius", params.trust_radius),
    ] {
        if !(x.is_finite() && x > 0.0) {
            return Err(Error::OutOfRange {
                what,
                value: x,
                valid: "a finite number > 0",
            });
        }
    }
    Ok(())
}

/// The QP of the first step of a [`ClarabelQp`] solve from `q0` (after moving `q0` onto the
/// limits, as the solve does): the problem its first call to Clarabel is given, as
/// Clarabel's `P`, `q`, `A`, `b` and cones (for the experiments' floors,
/// `screwkin::internals::first_step_qp`).
#[cfg(feature = "internals")]
pub(crate) struct FirstStep {
    pub p: CscMatrix<f64>,
    pub q: Vec<f64>,
    pub a: CscMatrix<f64>,
    pub b: Vec<f64>,
    pub cones: Vec<SupportedConeT<f64>>,
}

/// Builds [`FirstStep`] (see `screwkin::internals::first_step_qp`).
#[cfg(feature = "internals")]
pub(crate) fn first_step_qp<B: Backend<Scalar = f64>>(
    chain: &Chain<B>,
    task: &Task<B>,
    q0: &[f64],
    params: &ClarabelQp,
    options: &IkOptions,
) -> Result<FirstStep> {
    check_inputs(chain, task, q0, params, options)?;
    let limits = qp_limits(chain, options);
    let q: Vec<f64> = q0
        .iter()
        .zip(&limits)
        .map(|(x, (lo, hi))| x.max(*lo).min(*hi))
        .collect();
    let pose = chain.fk_space(&q)?;
    let (e, j) = (task.error(&pose), task.jacobian(chain, &q, &pose)?);
    let bounds: Vec<(f64, f64)> = limits
        .iter()
        .zip(&q)
        .map(|((lo, hi), x)| (lo - x, hi - x))
        .collect();
    let mut steps = StepSolver::new(&limits);
    steps.fill(&j, &e, &bounds, params.trust_radius, params.damping);
    Ok(FirstStep {
        p: steps.p_matrix(chain.dof()),
        q: steps.q,
        a: steps.a,
        b: steps.b,
        cones: steps.cones,
    })
}

/// The SQP baseline from `q0` towards `task` ([`ClarabelQp`]'s solve).
pub(crate) fn solve<B: Backend<Scalar = f64>>(
    chain: &Chain<B>,
    task: &Task<B>,
    q0: &[f64],
    params: &ClarabelQp,
    options: &IkOptions,
) -> Result<IkSolution<B>> {
    check_inputs(chain, task, q0, params, options)?;
    let limits = qp_limits(chain, options);
    let mut steps = StepSolver::new(&limits);
    let mut q: Vec<f64> = q0
        .iter()
        .zip(&limits)
        .map(|(x, (lo, hi))| x.max(*lo).min(*hi))
        .collect();
    let cost = |pose: &crate::lie::SE3<B>| task.error(pose).iter().map(|x| x * x).sum::<f64>();
    let mut pose = chain.fk_space(&q)?;
    let mut current = cost(&pose);
    let mut radius = params.trust_radius;
    let mut residuals = Vec::new();
    let mut status = String::from("Unsolved");
    let mut iterations = 0;
    let it = options.iterations;
    let damping = params.damping;
    let mut ending = IkStatus::MaxIterations;
    let (mut solved, mut failures) = (0usize, 0usize);
    let (mut best, mut since_best) = (current, 0usize);
    while iterations < it.max_iterations {
        if (task.position_error(&pose) <= it.tolerance
            && task.orientation_error(&pose) <= it.tolerance)
            || (task.tolerance.is_some() && task.met_by(&pose))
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
        let (dq, s) = match steps.step(&j, &e, &bounds, radius, damping) {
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
    let mut solution =
        finish_iterative(chain, task, q, iterations, ending, it.tolerance, residuals)?;
    solution.limits = match options.limits {
        Limits::Respect => LimitHandling::Enforced,
        Limits::Ignore => LimitHandling::Ignored,
    };
    solution.solver = Some(SolverReport {
        status,
        solves: steps.solves,
        iterations: steps.iterations,
    });
    Ok(solution)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `P dq - J^T e` with `P = J^T J + mu I`: the model's gradient at `dq`, for a 2-joint
    /// `J`.
    fn gradient(j: &[Vec<f64>], e: &[f64], mu: f64, dq: &[f64]) -> [f64; 2] {
        let mut g = [0.0; 2];
        for (a, ga) in g.iter_mut().enumerate() {
            let jtj_dq: f64 = (0..2)
                .map(|b| (0..j.len()).map(|k| j[k][a] * j[k][b]).sum::<f64>() * dq[b])
                .sum();
            let jte: f64 = (0..j.len()).map(|k| j[k][a] * e[k]).sum();
            *ga = jtj_dq + mu * dq[a] - jte;
        }
        g
    }

    /// One solver, reused as the solve reuses it, on steps whose optimum is known by its
    /// first-order conditions (computed here, not by Clarabel): the free damped Gauss-Newton
    /// step at residuals from 1 down to 1e-10 (the scaling of the model), then a step held by
    /// the trust region, then one held by a limit, then a free one again.
    #[test]
    fn a_reused_step_solver_meets_each_steps_optimality_conditions() {
        let j = vec![vec![3.0, -1.0], vec![0.5, 2.0], vec![1.0, 1.0]];
        let mu = 1e-9;
        let free = [(-1.0, 1.0), (f64::NEG_INFINITY, f64::INFINITY)];
        let mut solver = StepSolver::new(&free);
        let norm = |v: &[f64]| v.iter().map(|x| x * x).sum::<f64>().sqrt();
        let mut free_steps = Vec::new();
        for k in 0..=10 {
            let s = 10f64.powi(-k);
            free_steps.push([0.3 * s, -0.2 * s, 0.1 * s]);
        }
        for e in &free_steps {
            let (dq, _) = solver.step(&j, e, &free, 0.5, mu).unwrap();
            // Inside the trust region and the limits, so the gradient vanishes. The bound is
            // measured, not derived: with Clarabel 0.11.1 (as locked) at most
            // 2.3e-10 |e|, a margin of 4; without the model's division by |e|^2, about
            // 8e-9 |e| from |e| = 0.1 down, which fails it. Clarabel's stopping rule alone
            // (dual residual below 1e-8 of |q| = |J^T e| / |e|^2, about 2.9 / |e| here)
            // promises only about 3e-8 |e|.
            let g = gradient(&j, e, mu, &dq);
            assert!(norm(&dq) < 0.5 && dq[0].abs() < 1.0);
            assert!(
                norm(&g) <= 1e-9 * norm(e),
                "e {e:?}: gradient {g:?}, step {dq:?}"
            );
        }
        // A long free step (|dq| about 2.5) cut by a radius of 0.1: |dq| = 0.1 and
        // P dq - J^T e = -lambda dq with lambda >= 0.
        let e = [5.0, 4.0, 3.0];
        let (dq, _) = solver.step(&j, &e, &free, 0.1, mu).unwrap();
        let g = gradient(&j, &e, mu, &dq);
        let lambda = -(g[0] * dq[0] + g[1] * dq[1]) / (norm(&dq) * norm(&dq));
        assert!((norm(&dq) - 0.1).abs() < 1e-6, "{dq:?}");
        assert!(lambda > 0.0);
        // To 1e-4 relative: on the cone's boundary the direction of the step is less
        // accurate at Clarabel's default tolerances (measured 3.3e-5 relative here).
        let r = norm(&[g[0] + lambda * dq[0], g[1] + lambda * dq[1]]);
        assert!(r < 1e-4 * norm(&g), "{r} {g:?} {dq:?} {lambda}");
        // The first joint's upper limit 0.01 holds it (free, it would move about +2.1):
        // dq0 = 0.01, the second joint's gradient vanishes and the first's multiplier
        // -g0 is positive.
        let held = [(-1.0, 0.01), (f64::NEG_INFINITY, f64::INFINITY)];
        let (dq, _) = solver.step(&j, &e, &held, 10.0, mu).unwrap();
        let g = gradient(&j, &e, mu, &dq);
        assert!((dq[0] - 0.01).abs() < 1e-6, "{dq:?}");
        assert!(g[1].abs() < 1e-6 * norm(&g) && -g[0] > 0.0, "{g:?}");
        // A zero residual (which the solve stops at before any step) gives the zero step,
        // not a division by |e|^2 = 0.
        // (Clarabel's dual residual bounds |P dq| by about 1e-8, and P's smallest eigenvalue
        // is above 1 here.)
        let (dq, _) = solver.step(&j, &[0.0; 3], &free, 0.5, mu).unwrap();
        assert!(norm(&dq) <= 1e-8, "{dq:?}");
        // And a residual so small that 1 / |e|^2 overflows: a finite step, of the size of e.
        let (dq, _) = solver
            .step(&j, &[1e-160, 0.0, 0.0], &free, 0.5, mu)
            .unwrap();
        assert!(norm(&dq) <= 1e-150, "{dq:?}");
        // And free again, at a small residual.
        let e = free_steps[8];
        let (dq, _) = solver.step(&j, &e, &free, 0.5, mu).unwrap();
        assert!(norm(&gradient(&j, &e, mu, &dq)) <= 1e-6 * norm(&e));
    }
}
