//! Three revolute joints to a foot position, the first two axes meeting at a point (the
//! quadruped leg: hip abduction, thigh, calf, as on the Unitree A1, Laikago and Mini
//! Cheetah).

use super::{axis, common_point, solve_by_branches, turn_into_limits};
use crate::backend::Backend;
use crate::chain::Chain;
use crate::error::{Error, Result};
use crate::ik::solver::{IkOptions, IkSolver};
use crate::ik::task::Task;
use crate::ik::{reaches, IkSolution, LimitHandling};
use crate::lie::SO3;
use crate::subproblems::{pk2, pk3};
use crate::validate::check_lengths;

/// Every branch of a three-joint leg reaching the foot position `target`: joints 1 and 2
/// (the hip) have axes meeting at a point `h`, joint 3 (the knee) anywhere, and the foot is
/// the chain's tip, at `f` in the home configuration. Then
///
/// 1. the knee by PK3: joints 1 and 2 fix `h`, so `|exp(xi_3 theta_3) f - h| = |target - h|`;
/// 2. the hip by PK2: `exp(xi_1 theta_1) exp(xi_2 theta_2) (exp(xi_3 theta_3) f) = target`
///
/// (Murray, Li & Sastry 1994, Sec. 3.2.2; subscripts count joints from 1, the angles' indices
/// from 0). Up to 2 x 2 branches, each with whether it is exact: its forward kinematics
/// reaches `target` and, when `orientation` is given, that orientation too
/// ([`crate::ik::reaches`]). An angle outside its limits is moved by a turn when that brings
/// it inside. Errors when the chain is not three revolute joints, the hip axes do not meet,
/// or the target is not finite.
///
/// ```
/// use screwkin::ik::closed_form::three_joint_leg;
/// use screwkin::prelude::*;
/// // Hip abduction about x and thigh about y meeting at the origin, the calf 0.2 below.
/// let r = |name, axis, point| JointF64::revolute(name, axis, point, (-3.0, 3.0)).unwrap();
/// let leg = ChainF64::new(
///     vec![
///         r("hip", [1.0, 0.0, 0.0], [0.0, 0.0, 0.0]),
///         r("thigh", [0.0, 1.0, 0.0], [0.0, -0.08, 0.0]),
///         r("calf", [0.0, 1.0, 0.0], [0.0, -0.08, -0.2]),
///     ],
///     SE3F64::from_translation([0.0, -0.08, -0.4]).unwrap(),
/// )
/// .unwrap();
/// let foot = leg.fk_space(&[0.2, 0.7, -1.4]).unwrap();
/// let branches = three_joint_leg(&leg, foot.translation(), None).unwrap();
/// assert_eq!(branches.len(), 4);
/// assert!(branches.iter().all(|(_, exact)| *exact));
/// assert!(branches.iter().any(|(q, _)| (q[2] + 1.4).abs() < 1e-9 && (q[1] - 0.7).abs() < 1e-9));
/// ```
pub fn three_joint_leg<B: Backend<Scalar = f64>>(
    chain: &Chain<B>,
    target: &B::Vec3,
    orientation: Option<&SO3<B>>,
) -> Result<Vec<(Vec<f64>, bool)>> {
    if chain.dof() != 3 {
        return Err(Error::WrongCount {
            what: "revolute joints in a three-joint leg",
            expected: 3,
            got: chain.dof(),
        });
    }
    check_lengths("the target", &B::to_array3(target))?;
    let axes = (0..3).map(|j| axis(chain, j)).collect::<Result<Vec<_>>>()?;
    let hip = common_point(&axes[0..2])?;
    let foot = chain.home().translation().clone();
    let delta = B::norm(&B::sub3(target, &hip));
    let knee = pk3(&axes[2], &foot, &hip, delta)?;
    let mut out = Vec::new();
    for &t3 in knee.solutions.as_slice() {
        let p = chain.joints()[2].twist.exp(t3).act(&foot);
        let pair = pk2(&axes[0], &axes[1], &p, target)?;
        for &(t1, t2) in pair.solutions.as_slice() {
            let mut q = vec![t1, t2, t3];
            turn_into_limits(chain, &mut q);
            let pose = chain.fk_space(&q)?;
            let exact = reaches(&pose, target, orientation).2;
            out.push((q, exact));
        }
    }
    Ok(out)
}

/// [`three_joint_leg`] behind the one IK interface: a position task, or a pose task whose
/// orientation then decides which branch is exact (a three-joint leg reaches only the
/// orientations its position leaves it); the seed is ignored (a closed form needs none); the
/// branch [`super::choose_branch`] picks.
///
/// ```
/// use screwkin::ik::closed_form::ThreeJointLeg;
/// use screwkin::prelude::*;
/// let r = |name, axis, point| JointF64::revolute(name, axis, point, (-3.0, 3.0)).unwrap();
/// let leg = ChainF64::new(
///     vec![
///         r("hip", [1.0, 0.0, 0.0], [0.0, 0.0, 0.0]),
///         r("thigh", [0.0, 1.0, 0.0], [0.0, -0.08, 0.0]),
///         r("calf", [0.0, 1.0, 0.0], [0.0, -0.08, -0.2]),
///     ],
///     SE3F64::from_translation([0.0, -0.08, -0.4]).unwrap(),
/// )
/// .unwrap();
/// let g = leg.fk_space(&[-0.3, 0.5, -1.0]).unwrap();
/// let s = ThreeJointLeg
///     .solve(&leg, &TaskF64::pose(&g, 1.0), &[0.0; 3], &IkOptions::within_limits())
///     .unwrap();
/// assert!(s.solved());
/// assert!((s.angles[0] + 0.3).abs() < 1e-9 && (s.angles[2] + 1.0).abs() < 1e-9);
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ThreeJointLeg;

impl ThreeJointLeg {
    /// The method's name: `"three-joint-leg"`.
    pub const NAME: &'static str = "three-joint-leg";
}

impl<B: Backend<Scalar = f64>> IkSolver<B> for ThreeJointLeg {
    fn name(&self) -> &'static str {
        Self::NAME
    }
    fn limit_handling(&self) -> LimitHandling {
        LimitHandling::ClampedAfter
    }
    fn solve(
        &self,
        chain: &Chain<B>,
        task: &Task<B>,
        seed: &[f64],
        options: &IkOptions,
    ) -> Result<IkSolution<B>> {
        solve_by_branches(chain, task, seed, options, || {
            let orientation = task.orientation.as_ref().map(|(r, _)| r.clone());
            let branches = three_joint_leg(chain, &task.position, orientation.as_ref())?;
            Ok((branches, orientation))
        })
    }
}
