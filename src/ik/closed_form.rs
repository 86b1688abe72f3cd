//! Closed-form sagittal IK of the Robonova leg, every branch, as the ground truth: the knee
//! angle from the hip-to-foot distance by Paden-Kahan subproblem 3, then the hip pitch by
//! subproblem 1 (Murray, Li & Sastry 1994, Sec. 3.3). Three joints: the same on the ankle
//! point, aimed at the target plus the ankle-to-sole offset, with `theta_4 = -(theta_2 +
//! theta_3)` keeping the sole level (thesis eq. \[92\]).

use super::thesis::ankle_target;
use super::{finish, Ending, IkSolution, IkStatus};
use crate::backend::Backend;
use crate::chain::Chain;
use crate::error::{Error, Result};
use crate::lie::LieGroup;
use crate::robots::leg;
use crate::subproblems::{pk1, pk3, RotationAxis};
use crate::validate::check_lengths;

fn axis<B: Backend<Scalar = f64>>(chain: &Chain<B>, j: usize) -> Result<RotationAxis<B>> {
    let joint = chain.joints().get(j).ok_or(Error::WrongCount {
        what: "joints in the chain",
        expected: 5,
        got: chain.dof(),
    })?;
    RotationAxis::from_twist(&joint.twist)
}

/// The branch a closed form answers with: among the branches whose angles are inside the
/// chain's limits, the one whose forward kinematics lands nearest `target`; when none is
/// inside, the nearest of all. `None` only when there is no branch. This is the one rule
/// for picking a branch, used by the command line and the comparison alike.
pub fn choose_branch<'a, B: Backend<Scalar = f64>>(
    chain: &Chain<B>,
    target: [f64; 3],
    branches: &'a [(Vec<f64>, bool)],
) -> Option<&'a (Vec<f64>, bool)> {
    let t = B::vec3(target[0], target[1], target[2]);
    let error = |q: &Vec<f64>| {
        chain
            .fk_space(q)
            .map(|g| super::position_error(&g, &t))
            .unwrap_or(f64::MAX)
    };
    let inside = |q: &Vec<f64>| chain.limit_violations(q).is_ok_and(|v| v.is_empty());
    let nearest = |it: &mut dyn Iterator<Item = &'a (Vec<f64>, bool)>| {
        it.min_by(|a, b| error(&a.0).total_cmp(&error(&b.0)))
    };
    nearest(&mut branches.iter().filter(|(q, _)| inside(q)))
        .or_else(|| nearest(&mut branches.iter()))
}

/// Hip pitch and knee placing the point `tool` (home position) at `target`: every branch
/// (knee forward and backward), each as five joint values with the other joints at 0, with
/// whether the branch is exact (false: the target is out of reach and the branch is the
/// closest, least squares).
pub fn two_joint_point<B: Backend<Scalar = f64>>(
    chain: &Chain<B>,
    tool: &B::Vec3,
    target: &B::Vec3,
) -> Result<Vec<(Vec<f64>, bool)>> {
    crate::validate::check_lengths_within(
        "the point's target",
        &B::to_array3(target),
        crate::validate::SUBPROBLEM_MAX_LENGTH,
    )?;
    let (hip, knee) = (axis(chain, leg::HIP_PITCH)?, axis(chain, leg::KNEE)?);
    let r_hip = chain.joints()[leg::HIP_PITCH].point.clone();
    let delta = B::norm(&B::sub3(target, &r_hip));
    let knee_solutions = pk3(&knee, tool, &r_hip, delta)?;
    let mut out = Vec::new();
    for &t3 in knee_solutions.solutions.as_slice() {
        let moved = chain.joints()[leg::KNEE].twist.exp(t3).act(tool);
        let s = pk1(&hip, &moved, target)?;
        let mut q = vec![0.0; chain.dof()];
        q[leg::HIP_PITCH] = s.theta;
        q[leg::KNEE] = t3;
        out.push((q, !(knee_solutions.is_least_squares || s.is_least_squares)));
    }
    Ok(out)
}

/// Two joints (hip pitch, knee) placing the foot at `target`: every branch.
pub fn sagittal_two_joint<B: Backend<Scalar = f64>>(
    chain: &Chain<B>,
    target: [f64; 3],
) -> Result<Vec<(Vec<f64>, bool)>> {
    check_lengths("the target", &target)?;
    let t = B::vec3(target[0], target[1], target[2]);
    two_joint_point(chain, chain.home().translation(), &t)
}

/// Three joints (hip pitch, knee, ankle pitch) placing the foot at `target` with the sole
/// at its home orientation: every branch.
pub fn sagittal_three_joint<B: Backend<Scalar = f64>>(
    chain: &Chain<B>,
    target: [f64; 3],
) -> Result<Vec<(Vec<f64>, bool)>> {
    check_lengths("the target", &target)?;
    let (ankle, t) = ankle_target(chain, &B::vec3(target[0], target[1], target[2]))?;
    let mut out = two_joint_point(chain, &ankle, &t)?;
    for (q, _) in out.iter_mut() {
        q[leg::ANKLE_PITCH] = -(q[leg::HIP_PITCH] + q[leg::KNEE]);
    }
    Ok(out)
}

/// The closed form's answer: the chosen branch as a solution, and every branch.
#[derive(Clone, Debug, PartialEq)]
pub struct ClosedFormSolution<B: Backend<Scalar = f64>> {
    /// The branch [`choose_branch`] picks, evaluated by forward kinematics (status `Exact`,
    /// or `LeastSquares` when the target is out of reach), clamped after the fact with
    /// `limits`.
    pub solution: IkSolution<B>,
    /// Every branch: five joint values and whether it is exact.
    pub branches: Vec<(Vec<f64>, bool)>,
}

/// Three joints (hip pitch, knee, ankle pitch) in closed form as an IK solution: the foot
/// at `target` with the sole at its home orientation (which `reached` checks too).
pub fn sagittal_three_joint_ik<B: Backend<Scalar = f64>>(
    chain: &Chain<B>,
    target: [f64; 3],
    limits: bool,
) -> Result<ClosedFormSolution<B>> {
    let branches = sagittal_three_joint(chain, target)?;
    let (q, exact) = choose_branch(chain, target, &branches)
        .cloned()
        .ok_or(Error::WrongCount {
            what: "closed-form branches",
            expected: 1,
            got: 0,
        })?;
    let t = B::vec3(target[0], target[1], target[2]);
    let solution = finish(
        chain,
        q,
        &t,
        limits,
        Ending {
            iterations: 1,
            status: if exact {
                IkStatus::Exact
            } else {
                IkStatus::LeastSquares
            },
            residuals: vec![],
            orientation: Some(chain.home().rotation().clone()),
        },
    )?;
    Ok(ClosedFormSolution { solution, branches })
}
