//! Newton-Raphson IK in the style of Modern Robotics' `IKinSpace` (Lynch & Park 2017,
//! Sec. 6.2.2): `q <- q + J⁺ e` with the SVD pseudo-inverse, and its damped-least-squares
//! variant `q <- q + J^T (J J^T + lambda^2 I)⁻¹ e` (Wampler 1986). Neither knows the joint
//! limits. Unlike `IKinSpace`, each step is backtracked (halved until the task error
//! decreases): without it, a full Newton step from the home pose overshoots to a wrong
//! solution branch or diverges on part of the workspace.

use super::task::{finish_iterative, Task};
use super::IkSolution;
use crate::backend::dense::{damped_least_squares, pseudo_inverse_solve};
use crate::backend::Backend;
use crate::chain::Chain;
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
pub const DEFAULT_DLS_DAMPING: f64 = 0.05;

/// Which linear solve a Newton step uses.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum NewtonStep {
    /// The SVD pseudo-inverse.
    PseudoInverse,
    /// Damped least squares with this damping `lambda`.
    Damped(f64),
}

/// Newton-Raphson (or damped least squares) from `q0` towards `task`.
pub fn solve<B: Backend<Scalar = f64>>(
    chain: &Chain<B>,
    task: &Task<B>,
    q0: &[f64],
    step: NewtonStep,
    options: IterationOptions,
) -> Result<IkSolution<B>> {
    chain.check_configuration(q0)?;
    let mut q = q0.to_vec();
    let mut residuals = Vec::new();
    let mut converged = false;
    let mut iterations = 0;
    for _ in 0..options.max_iterations {
        let pose = chain.fk_space(&q)?;
        let (ep, eo) = (task.position_error(&pose), task.orientation_error(&pose));
        if ep <= options.tolerance && eo <= options.tolerance {
            converged = true;
            break;
        }
        iterations += 1;
        let e = task.error(&pose);
        let j = task.jacobian(chain, &q, &pose)?;
        let dq = match step {
            NewtonStep::PseudoInverse => pseudo_inverse_solve(&j, &e, 1e-12),
            NewtonStep::Damped(lambda) => damped_least_squares(&j, &e, lambda),
        }
        .ok_or(Error::SolverFailed {
            status: "the linear solve of a Newton step failed".into(),
        })?;
        // Backtracking: halve the step until the task error decreases (at most 30 times).
        let norm = |e: &[f64]| e.iter().map(|x| x * x).sum::<f64>();
        let current = norm(&e);
        let mut scale = 1.0;
        let mut next = q.clone();
        for _ in 0..30 {
            next = q.iter().zip(&dq).map(|(x, d)| x + scale * d).collect();
            if norm(&task.error(&chain.fk_space(&next)?)) < current {
                break;
            }
            scale *= 0.5;
        }
        let step_norm = scale * dq.iter().map(|d| d * d).sum::<f64>().sqrt();
        q = next;
        let pose = chain.fk_space(&q)?;
        residuals.push(task.position_error(&pose));
        if step_norm <= options.step_tolerance {
            break;
        }
    }
    finish_iterative(
        chain,
        task,
        q,
        iterations,
        converged,
        options.tolerance,
        residuals,
    )
}
