//! Newton-Raphson IK in the style of Modern Robotics' `IKinSpace` (Lynch & Park 2017,
//! Sec. 6.2.2): `q <- q + J⁺ e` with the SVD pseudo-inverse, and its damped-least-squares
//! variant `q <- q + J^T (J J^T + lambda^2 I)⁻¹ e` (Wampler 1986). Neither knows the joint
//! limits. Unlike `IKinSpace`, each step is backtracked (halved until the task error
//! decreases): without it, a full Newton step from the home pose overshoots to a wrong
//! solution branch or diverges on part of the workspace. When no halving decreases the
//! error the iteration has stalled and stops there. The revolute joints' angles are
//! returned in `(-pi, pi]` (the same pose).

use super::task::{finish_iterative, Task};
use super::{IkSolution, IkStatus, STALL_WINDOW};
use crate::backend::dense::{damped_step, least_squares_step};
use crate::backend::Backend;
use crate::chain::{Chain, JointKind};
use crate::error::{Error, Result};

/// The stopping rule of the iterative methods.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct IterationOptions {
    /// Stop when the position error is below this (model units) and the orientation error
    /// (if asked) below `tolerance` radians.
    pub tolerance: f64,
    /// Stop when a step is shorter than this (radians).
    pub step_tolerance: f64,
    /// The most iterations.
    pub max_iterations: usize,
}

impl IterationOptions {
    /// Checks the options: tolerances finite and non-negative, at least one iteration.
    pub fn check(&self) -> Result<()> {
        for (what, x) in [
            ("the tolerance", self.tolerance),
            ("the step tolerance", self.step_tolerance),
        ] {
            if !(x.is_finite() && x >= 0.0) {
                return Err(Error::OutOfRange {
                    what,
                    value: x,
                    valid: "a finite number >= 0",
                });
            }
        }
        if self.max_iterations == 0 {
            return Err(Error::OutOfRange {
                what: "the iteration cap",
                value: 0.0,
                valid: "at least 1",
            });
        }
        Ok(())
    }
}

impl Default for IterationOptions {
    fn default() -> Self {
        IterationOptions {
            tolerance: 1e-10,
            step_tolerance: 1e-14,
            max_iterations: 200,
        }
    }
}

/// The damping `lambda` of the damped-least-squares baseline (model units): the command
/// line, the comparison and the benches use this one value.
pub(crate) const DEFAULT_DLS_DAMPING: f64 = 0.05;

/// Which linear solve a Newton step uses.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum NewtonStep {
    /// The SVD pseudo-inverse.
    PseudoInverse,
    /// Damped least squares with this damping `lambda`.
    Damped(f64),
}

/// The angle in `(-pi, pi]` equal to `x` modulo `2 pi`.
fn wrap_angle(x: f64) -> f64 {
    use std::f64::consts::{PI, TAU};
    let y = x.rem_euclid(TAU);
    if y > PI {
        y - TAU
    } else {
        y
    }
}

/// The squared norm of a task error.
fn norm(e: &[f64]) -> f64 {
    e.iter().map(|x| x * x).sum::<f64>()
}

/// Newton-Raphson (or damped least squares) from `q0` towards `task`.
pub(crate) fn solve<B: Backend<Scalar = f64>>(
    chain: &Chain<B>,
    task: &Task<B>,
    q0: &[f64],
    step: NewtonStep,
    options: IterationOptions,
) -> Result<IkSolution<B>> {
    solve_projected(chain, task, q0, step, options, false)
}

/// [`solve`], and with `project` every trial iterate clamped into the joint limits before
/// the line search judges it (as KDL's joint-limited Newton solver does), so that every
/// iterate and the answer stay within them (a start outside is first moved onto them).
pub(crate) fn solve_projected<B: Backend<Scalar = f64>>(
    chain: &Chain<B>,
    task: &Task<B>,
    q0: &[f64],
    step: NewtonStep,
    options: IterationOptions,
    project: bool,
) -> Result<IkSolution<B>> {
    chain.check_configuration(q0)?;
    task.check()?;
    options.check()?;
    if let NewtonStep::Damped(lambda) = step {
        if !(lambda.is_finite() && lambda >= 0.0) {
            return Err(Error::OutOfRange {
                what: "the damping",
                value: lambda,
                valid: "a finite number >= 0",
            });
        }
    }
    let into_limits = |q: Vec<f64>| -> Vec<f64> {
        if project {
            q.iter()
                .zip(chain.joints())
                .map(|(x, j)| x.max(j.lower).min(j.upper))
                .collect()
        } else {
            q
        }
    };
    let mut q = into_limits(q0.to_vec());
    let mut residuals = Vec::new();
    let mut status = IkStatus::MaxIterations;
    let mut iterations = 0;
    let (mut best, mut since_best) = (f64::INFINITY, 0usize);
    // The pose of the iterate: computed once here, then taken from the accepted trial of
    // each line search (the same forward kinematics of the same angles).
    let mut pose = chain.fk_space(&q)?;
    for _ in 0..options.max_iterations {
        let (ep, eo) = (task.position_error(&pose), task.orientation_error(&pose));
        if (ep <= options.tolerance && eo <= options.tolerance)
            || (task.tolerance.is_some() && task.met_by(&pose))
        {
            status = IkStatus::Converged;
            break;
        }
        iterations += 1;
        let e = task.error(&pose);
        let j = task.jacobian(chain, &q, &pose)?;
        let dq = match step {
            NewtonStep::PseudoInverse => least_squares_step(&j, &e, 1e-12),
            NewtonStep::Damped(lambda) => damped_step(&j, &e, lambda),
        }
        .ok_or_else(|| Error::SolverFailed {
            status: "the linear solve of a Newton step failed".into(),
        })?;
        // Backtracking: halve the step until the task error decreases (at most 30 times). A
        // trial outside the joints' domain counts as no decrease; when no trial decreases
        // the error, the iterate stays and the method has stalled.
        let current = norm(&e);
        let mut scale = 1.0;
        let mut accepted = None;
        for _ in 0..30 {
            let next = into_limits(q.iter().zip(&dq).map(|(x, d)| x + scale * d).collect());
            if let Ok(trial) = chain.fk_space(&next) {
                let cost = norm(&task.error(&trial));
                if cost < current {
                    accepted = Some((next, trial, cost));
                    break;
                }
            }
            scale *= 0.5;
        }
        let Some((next, trial, cost)) = accepted else {
            residuals.push(ep);
            status = IkStatus::Stalled;
            break;
        };
        let step_norm = scale * dq.iter().map(|d| d * d).sum::<f64>().sqrt();
        q = next;
        pose = trial;
        residuals.push(task.position_error(&pose));
        if step_norm <= options.step_tolerance {
            status = IkStatus::Stalled;
            break;
        }
        // No improvement of the task error on its best (by at least a relative 1e-9) for
        // STALL_WINDOW iterations.
        if cost < best * (1.0 - 1e-9) {
            (best, since_best) = (cost, 0);
        } else {
            since_best += 1;
            if since_best >= STALL_WINDOW {
                status = IkStatus::Stalled;
                break;
            }
        }
    }
    // Revolute joints without limits in the loop: report each angle in (-pi, pi], the same
    // pose (the iterate may have wound round many turns), unless that would take an angle
    // within its limits out of them (limits such as [0, 2 pi]).
    let q = chain
        .joints()
        .iter()
        .zip(q)
        .map(|(j, x)| match j.kind {
            JointKind::Revolute => {
                let within = |a: f64| a >= j.lower && a <= j.upper;
                let w = wrap_angle(x);
                if within(w) || !within(x) {
                    w
                } else {
                    x
                }
            }
            JointKind::Prismatic => x,
        })
        .collect();
    finish_iterative(
        chain,
        task,
        q,
        iterations,
        status,
        options.tolerance,
        residuals,
    )
}
