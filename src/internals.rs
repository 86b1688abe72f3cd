//! Items for screwkin's own experiments and benches, not part of the library's API (feature
//! `internals`, which the experiments crate turns on; a user's program does not need it).
//! They let the performance report's floors reuse the library's own code instead of a copy
//! of it: the QP that the Clarabel baseline builds for its first step, the baseline's
//! Clarabel settings, and the sagittal closed form's first branch on any scalar (the
//! counting scalar counts what the stack-held closed form computes). Their names and
//! signatures may change with the experiments. The feature also makes `backend::dense`
//! public, the Jacobian methods' dense solves on nalgebra and faer, for the scaling bench.

use crate::backend::Backend;
use crate::chain::Chain;
use crate::error::Result;
use crate::ik::{ClarabelQp, IkOptions, Task};
use clarabel::algebra::CscMatrix;
use clarabel::solver::{DefaultSettings, SupportedConeT};

/// The conic problem of one step of the Clarabel baseline, as it hands it to Clarabel:
/// minimise `1/2 x^T P x + q^T x` subject to `A x + s = b`, `s` in `cones` (Clarabel's
/// standard form), `x` the joint step. `P` holds the upper triangle of
/// `(J^T J + mu I) / |e|^2`; `A`'s rows are each finite limit's (`+1` for an upper, `-1` for a
/// lower limit, joint by joint), then the trust region's second-order cone `(radius, dq)`.
#[derive(Clone, Debug)]
pub struct StepQp {
    /// `P`, upper triangle (n x n).
    pub p: CscMatrix<f64>,
    /// The linear term `q = -J^T e / |e|^2`.
    pub q: Vec<f64>,
    /// The constraint matrix `A`.
    pub a: CscMatrix<f64>,
    /// The right-hand side `b`.
    pub b: Vec<f64>,
    /// The cones: the limit rows' nonnegative cone (if any), then the trust region's.
    pub cones: Vec<SupportedConeT<f64>>,
}

/// The QP of the first step of a [`ClarabelQp`] solve from `q0` (after moving `q0` onto the
/// limits, as the solve does): the problem its first call to Clarabel is given.
///
/// ```
/// use screwkin::prelude::*;
/// let leg = screwkin::robonova::model::robonova_right_leg::<NalgebraF64>();
/// let task = TaskF64::position([2.5, 4.0, -16.0]);
/// let qp = screwkin::internals::first_step_qp(
///     &leg, &task, &[0.0; 5], &ClarabelQp::default(), &IkOptions::within_limits(),
/// )
/// .unwrap();
/// // Two limit rows per joint and the cone's 1 + 5 rows.
/// assert_eq!((qp.a.m, qp.a.n, qp.b.len()), (16, 5, 16));
/// ```
pub fn first_step_qp<B: Backend<Scalar = f64>>(
    chain: &Chain<B>,
    task: &Task<B>,
    q0: &[f64],
    params: &ClarabelQp,
    options: &IkOptions,
) -> Result<StepQp> {
    let step = crate::ik::qp::first_step_qp(chain, task, q0, params, options)?;
    Ok(StepQp {
        p: step.p,
        q: step.q,
        a: step.a,
        b: step.b,
        cones: step.cones,
    })
}

/// Clarabel's settings for every QP of the baseline: its defaults (tolerances 1e-8) but for
/// two, no printing and no presolve (which the baseline's data updating needs).
///
/// ```
/// let s = screwkin::internals::clarabel_settings().unwrap();
/// assert!(!s.verbose && !s.presolve_enable && s.tol_gap_abs == 1e-8);
/// ```
pub fn clarabel_settings() -> Result<DefaultSettings<f64>> {
    crate::ik::qp::clarabel_settings()
}

/// The first branch of the Robonova's sagittal closed form alone
/// (`robonova::closed_form::sagittal_two_joint`'s first), on any scalar: what
/// `sagittal_two_joint_no_heap` computes when that branch is exact, inside the limits and
/// reaches the target.
///
/// ```
/// use screwkin::prelude::*;
/// use screwkin::robonova::closed_form::sagittal_two_joint;
/// let leg = screwkin::robonova::model::robonova_right_leg::<NalgebraF64>();
/// let first = screwkin::internals::sagittal_two_joint_first_branch(&leg, [2.5, 4.0, -16.0]);
/// assert_eq!(first.unwrap(), sagittal_two_joint(&leg, [2.5, 4.0, -16.0]).unwrap()[0]);
/// ```
pub fn sagittal_two_joint_first_branch<B: Backend>(
    chain: &Chain<B>,
    target: [B::Scalar; 3],
) -> Result<(Vec<B::Scalar>, bool)> {
    crate::robonova::closed_form::sagittal_two_joint_first_branch(chain, target)
}

/// Whether the stack-held closed form answers with `branch` alone: it is exact, inside the
/// limits and reaches `target` (so no later branch replaces it), with its pose.
pub fn taken_whatever_follows<B: Backend<Scalar = f64>>(
    chain: &Chain<B>,
    branch: &(Vec<f64>, bool),
    target: &B::Vec3,
) -> Option<crate::lie::SE3<B>> {
    crate::robonova::closed_form::taken_whatever_follows(chain, branch, target)
}
