//! The task every IK method is given: the end effector's position, and optionally its
//! orientation with a weight; and the judgement of an answer against it.

use super::{judgement, Goal, IkSolution, IkStatus, JointList, LimitHandling};
use crate::backend::Backend;
use crate::chain::Chain;
use crate::error::{Error, Result};
use crate::lie::{LieGroup, SE3, SO3};
use crate::validate::check_lengths;

/// A target for the end effector: a position, and optionally an orientation with a weight
/// (in the chain's length unit per radian: how much position error one radian of
/// orientation error is worth; cm per radian for the Robonova, m per radian for a URDF).
///
/// ```
/// use screwkin::prelude::*;
/// let g = SE3F64::from_translation([0.1, 0.2, 0.3]).unwrap();
/// let t = TaskF64::pose(&g, 0.5);
/// assert_eq!(t.error(&g), vec![0.0; 6]);
/// assert_eq!(TaskF64::position([0.1, 0.2, 0.3]).error(&g), vec![0.0; 3]);
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct Task<B: Backend<Scalar = f64>> {
    /// The target position.
    pub position: B::Vec3,
    /// The target orientation and its weight, if the orientation is asked for.
    pub orientation: Option<(SO3<B>, f64)>,
    /// When the task counts as reached. `None`: the library's reach tolerance
    /// ([`super::REACH_TOLERANCE`], relative to the target's size; the thesis's
    /// reproduction is judged so). `Some(eps)`: TRAC-IK's rule (Beeson & Ames 2015), every
    /// component of the pose error twist `[p_d - p; log(R_d R^T)]` (length units and
    /// radians, unweighted) at most `eps` in absolute value; [`TRAC_IK_EPSILON`] is its
    /// default.
    pub tolerance: Option<f64>,
}

/// TRAC-IK's default tolerance on each component of the pose error twist (`1e-5`, in the
/// chain's length unit and in radians): see [`Task::tolerance`].
pub const TRAC_IK_EPSILON: f64 = 1e-5;

impl<B: Backend<Scalar = f64>> Task<B> {
    /// A position-only task.
    pub fn position(p: [f64; 3]) -> Self {
        Task {
            position: B::vec3(p[0], p[1], p[2]),
            orientation: None,
            tolerance: None,
        }
    }

    /// The same task judged by TRAC-IK's rule at `eps` on each component of the pose error
    /// twist ([`Task::tolerance`]).
    pub fn with_tolerance(self, eps: f64) -> Self {
        Task {
            tolerance: Some(eps),
            ..self
        }
    }

    /// A full pose task: the position and orientation of `target`, the orientation weighted
    /// by `weight` (length units per radian).
    pub fn pose(target: &SE3<B>, weight: f64) -> Self {
        Task {
            position: target.translation().clone(),
            orientation: Some((target.rotation().clone(), weight)),
            tolerance: None,
        }
    }

    /// Checks the task: its position a length in the domain ([`crate::validate`]), its
    /// orientation weight finite and non-negative, its tolerance finite and positive.
    pub fn check(&self) -> Result<()> {
        if let Some(eps) = self.tolerance {
            if !(eps.is_finite() && eps > 0.0) {
                return Err(Error::OutOfRange {
                    what: "the task's tolerance",
                    value: eps,
                    valid: "a finite number > 0",
                });
            }
        }
        check_lengths("the target position", &B::to_array3(&self.position))?;
        if let Some((_, w)) = &self.orientation {
            check_lengths("the orientation weight", &[*w])?;
            if *w < 0.0 {
                return Err(Error::OutOfRange {
                    what: "the orientation weight",
                    value: *w,
                    valid: "a finite number >= 0",
                });
            }
        }
        Ok(())
    }

    /// The task error at `pose`: `[p_d - p; w log(R_d R^T)]` (the orientation part only when
    /// asked for; spatial frame).
    pub fn error(&self, pose: &SE3<B>) -> Vec<f64> {
        let mut e: Vec<f64> = B::to_array3(&B::sub3(&self.position, pose.translation())).to_vec();
        if let Some((r, w)) = &self.orientation {
            let log = r.compose(&pose.rotation().inverse()).log();
            e.extend(B::to_array3(&log.0).iter().map(|x| x * w));
        }
        e
    }

    /// The task Jacobian at `q`: rows of `d(error)/dq` up to sign, i.e. the rows of
    /// `[J_p; w J_w]` with `J_p` column `i` = `v_i + w_i x p` and `J_w` column `i` = `w_i`
    /// from the spatial Jacobian (Lynch & Park 2017, Sec. 5.1.1).
    pub(crate) fn jacobian(
        &self,
        chain: &Chain<B>,
        q: &[f64],
        pose: &SE3<B>,
    ) -> Result<Vec<Vec<f64>>> {
        let js = chain.space_jacobian(q)?;
        let p = pose.translation();
        let cols: Vec<[f64; 3]> = js
            .iter()
            .map(|t| B::to_array3(&B::add3(&t.v, &B::cross(&t.w, p))))
            .collect();
        let mut rows: Vec<Vec<f64>> = (0..3)
            .map(|r| cols.iter().map(|c| c[r]).collect())
            .collect();
        if let Some((_, w)) = &self.orientation {
            for r in 0..3 {
                rows.push(js.iter().map(|t| B::to_array3(&t.w)[r] * w).collect());
            }
        }
        Ok(rows)
    }

    /// The position error's norm at `pose`.
    pub fn position_error(&self, pose: &SE3<B>) -> f64 {
        super::position_error(pose, &self.position)
    }

    /// Whether `pose` meets the task: within [`Task::tolerance`] on every component of the
    /// pose error twist when it is set, else within the library's reach tolerance
    /// ([`super::reaches`]).
    pub fn met_by(&self, pose: &SE3<B>) -> bool {
        self.goal().met_by(pose)
    }

    /// The task as the judgement reads it.
    pub(crate) fn goal(&self) -> Goal<'_, B> {
        Goal {
            position: &self.position,
            orientation: self.orientation.as_ref().map(|(r, _)| r),
            tolerance: self.tolerance,
        }
    }

    /// The orientation error's angle at `pose` (0 when no orientation is asked for).
    pub fn orientation_error(&self, pose: &SE3<B>) -> f64 {
        self.orientation.as_ref().map_or(0.0, |(r, _)| {
            r.compose(&pose.rotation().inverse()).log().angle()
        })
    }

    /// Judges `angles` against this task: forward kinematics of the angles, the position and
    /// orientation errors, whether the task is reached ([`Task::met_by`]), whether the
    /// angles are within the chain's limits, and the final status (a claim of success that
    /// misses is [`IkStatus::Missed`]; a least-squares flag that reaches all the same is
    /// exact or converged), with `limits` saying what the method did with the limits. The
    /// judgement every answer of the library's methods goes through, for a user's own
    /// method too ([`super::IkSolver`]). Errors for a bad task or angles that do not fit the
    /// chain.
    pub fn judge(
        &self,
        chain: &Chain<B>,
        angles: Vec<f64>,
        status: IkStatus,
        iterations: usize,
        limits: LimitHandling,
    ) -> Result<IkSolution<B>> {
        self.check()?;
        let pose = chain.fk_space(&angles)?;
        let residuals = vec![self.position_error(&pose)];
        Ok(judgement(
            chain,
            angles,
            pose,
            self.goal(),
            status,
            iterations,
            limits,
            JointList::new(),
            residuals,
        ))
    }
}

/// The solution an iterative method ends with at `q`: the pose and its errors, with the
/// status the loop ended on; a loop that ended otherwise but whose last iterate meets the
/// tolerance counts as converged, and a convergence that does not reach the target is
/// [`IkStatus::Missed`] ([`IkStatus::judged`]).
pub(crate) fn finish_iterative<B: Backend<Scalar = f64>>(
    chain: &Chain<B>,
    task: &Task<B>,
    q: Vec<f64>,
    iterations: usize,
    status: IkStatus,
    tolerance: f64,
    residuals: Vec<f64>,
) -> Result<IkSolution<B>> {
    let pose = chain.fk_space(&q)?;
    // The last iterate meets the stopping tolerance, or reaches the task: converged.
    let met = (task.position_error(&pose) <= tolerance
        && task.orientation_error(&pose) <= tolerance)
        || task.met_by(&pose);
    // Met a tolerance looser than the reach tolerance, and missed: not a success (judge).
    let status = if met { IkStatus::Converged } else { status };
    let mut s = task.judge(chain, q, status, iterations, LimitHandling::Ignored)?;
    if !residuals.is_empty() {
        s.residuals = residuals;
    }
    Ok(s)
}
