//! Inverse kinematics. [`thesis`]: the thesis's algorithms (Paden-Kahan subproblem 1 inside
//! the product of exponentials, with virtual joints and the recursive orientation
//! fix-point), reproduced as they are described.

pub mod closed_form;
pub mod newton;
#[cfg(feature = "qp")]
pub mod qp;
pub mod task;
pub mod thesis;

use crate::backend::Backend;
use crate::chain::Chain;
use crate::error::Result;
use crate::lie::SE3;
use num_traits::Float;

/// The result of an IK method for a chain.
#[derive(Clone, Debug, PartialEq)]
pub struct IkSolution<B: Backend> {
    /// One value per joint (radians), 0 for the joints the method leaves alone; for a
    /// method run from a configuration `q0`, the increments from it.
    pub angles: Vec<B::Scalar>,
    /// The end effector's pose reached with these angles, by forward kinematics (after
    /// clamping, if asked): for a leg, the foot.
    pub end_effector: SE3<B>,
    /// The distance from the reached foot position to the target (model units).
    pub position_error: B::Scalar,
    /// Iterations used (1 for the non-iterative methods).
    pub iterations: usize,
    /// Whether the method's stopping rule was met (always true for the non-iterative ones).
    pub converged: bool,
    /// The joints whose angles were clamped to their limits, numbered from 1.
    pub clamped: Vec<usize>,
    /// The position error after each iteration (one entry for the non-iterative methods).
    pub residuals: Vec<B::Scalar>,
}

/// The distance from the pose's position to the target (model units): the position error
/// of every IK result, computed from the pose that forward kinematics gives for the
/// returned angles.
pub fn position_error<B: Backend>(pose: &SE3<B>, target: &B::Vec3) -> B::Scalar {
    B::norm(&B::sub3(pose.translation(), target))
}

/// Clamps a solution's angles to the limits after the solve, as the thesis does, and
/// re-evaluates its pose and position error at the clamped angles; the joints clamped are
/// recorded (numbered from 1), the other fields kept.
pub fn clamp_solution<B: Backend>(
    chain: &Chain<B>,
    solution: IkSolution<B>,
    target: &B::Vec3,
) -> Result<IkSolution<B>> {
    let (angles, clamped) = clamp_to_limits(chain, &solution.angles);
    let end_effector = chain.fk_space(&angles)?;
    let position_error = position_error(&end_effector, target);
    Ok(IkSolution {
        angles,
        end_effector,
        position_error,
        clamped,
        ..solution
    })
}

/// Clamps each value to its joint's limits, as the thesis's "Restricciones" do after the
/// solve; returns the clamped values and the joints clamped (numbered from 1).
pub fn clamp_to_limits<B: Backend>(
    chain: &Chain<B>,
    q: &[B::Scalar],
) -> (Vec<B::Scalar>, Vec<usize>) {
    let mut clamped = Vec::new();
    let out = chain
        .joints()
        .iter()
        .zip(q)
        .enumerate()
        .map(|(i, (j, &x))| {
            let y = x.max(j.lower).min(j.upper);
            if y != x {
                clamped.push(i + 1);
            }
            y
        })
        .collect();
    (out, clamped)
}

/// Finishes a solution: clamps if asked, evaluates the pose reached and its error.
pub(crate) fn finish<B: Backend>(
    chain: &Chain<B>,
    angles: Vec<B::Scalar>,
    target: &B::Vec3,
    limits: bool,
    iterations: usize,
    converged: bool,
    mut residuals: Vec<B::Scalar>,
) -> Result<IkSolution<B>> {
    let (angles, clamped) = if limits {
        clamp_to_limits(chain, &angles)
    } else {
        (angles, Vec::new())
    };
    let foot = chain.fk_space(&angles)?;
    let position_error = position_error(&foot, target);
    if residuals.is_empty() || !clamped.is_empty() {
        residuals.push(position_error);
    }
    Ok(IkSolution {
        angles,
        end_effector: foot,
        position_error,
        iterations,
        converged,
        clamped,
        residuals,
    })
}
