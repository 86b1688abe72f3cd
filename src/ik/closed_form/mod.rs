//! Closed-form IK from Paden-Kahan subproblems, every branch (IK-Geo's habit: each branch
//! with whether it is exact), and the one rule that picks a branch. The general robot
//! families live here ([`six_joint_leg`]: six revolute joints with intersecting hip and
//! ankle axes); the Robonova leg's closed forms are in `crate::robonova::closed_form`.

use super::solver::{IkOptions, IkSolver};
use super::task::Task;
use super::{finish, Ending, IkSolution, IkStatus, LimitHandling, Limits};
use crate::backend::Backend;
use crate::chain::Chain;
use crate::error::{Error, Result};
use crate::lie::SE3;
use crate::subproblems::{pk1, pk3, RotationAxis};
use crate::validate::check_lengths;

mod srs;
mod three_joint;
pub use srs::{srs_arm, SrsArm};
pub use three_joint::{three_joint_leg, ThreeJointLeg};

/// The rotation axis of joint `j` (an error naming the count when the chain is shorter).
pub(crate) fn axis<B: Backend>(chain: &Chain<B>, j: usize) -> Result<RotationAxis<B>> {
    let joint = chain.joints().get(j).ok_or(Error::WrongCount {
        what: "joints in the chain",
        expected: j + 1,
        got: chain.dof(),
    })?;
    RotationAxis::from_twist(&joint.twist)
}

/// The point where the axes meet: the intersection of the first two, through which every
/// further axis must pass (to `1e-9 (1 + |point|)`); errors [`Error::ParallelAxes`] or
/// [`Error::AxesDoNotIntersect`] (the distance by which an axis misses) otherwise. A
/// shoulder, hip or wrist of concurrent axes, the geometry the closed forms rest on.
pub(crate) fn common_point<B: Backend<Scalar = f64>>(axes: &[RotationAxis<B>]) -> Result<B::Vec3> {
    let (Some(a), Some(b)) = (axes.first(), axes.get(1)) else {
        return Err(Error::WrongCount {
            what: "axes meeting at a point",
            expected: 2,
            got: axes.len(),
        });
    };
    let x = crate::subproblems::intersection(a, b)?;
    for c in &axes[2..] {
        // The distance from x to the line through c.r along the unit c.w.
        let gap = B::norm(&B::cross(&B::sub3(&x, &c.r), &c.w));
        if gap.is_nan() || gap > 1e-9 * (1.0 + B::norm(&x)) {
            return Err(Error::AxesDoNotIntersect { distance: gap });
        }
    }
    Ok(x)
}

/// A point off `axis` for PK1: `at` (a point of the axis) plus a unit-size direction
/// across it.
pub(crate) fn off_axis<B: Backend<Scalar = f64>>(axis: &RotationAxis<B>, at: &B::Vec3) -> B::Vec3 {
    let w = B::to_array3(&axis.w);
    let across = if w[0].abs() < 0.9 {
        B::cross(&axis.w, &B::vec3(1.0, 0.0, 0.0))
    } else {
        B::cross(&axis.w, &B::vec3(0.0, 1.0, 0.0))
    };
    B::add3(at, &across)
}

/// A closed form behind the one IK interface: the call's checks
/// ([`IkOptions::check_call`]), then the branches `branches` computes for the task with the
/// orientation to judge them by (`None` for a position task), then the branch
/// [`choose_branch`] picks, evaluated by forward kinematics ([`branch_solution`]). The
/// `solve` of every closed form but the sweeping [`SrsArm`].
pub(crate) fn solve_by_branches<B: Backend<Scalar = f64>>(
    chain: &Chain<B>,
    task: &Task<B>,
    seed: &[f64],
    options: &IkOptions,
    branches: impl FnOnce() -> Result<(Vec<(Vec<f64>, bool)>, Option<crate::lie::SO3<B>>)>,
) -> Result<IkSolution<B>> {
    options.check_call(chain, task, seed)?;
    let (branches, orientation) = branches()?;
    branch_solution(
        chain,
        B::to_array3(&task.position),
        branches,
        orientation,
        options.limits,
        task.tolerance,
    )
}

/// The target pose of a pose task, or the error that a closed form of a full pose needs
/// one (a position task gives 3 of the 6 components).
pub(crate) fn required_pose<B: Backend<Scalar = f64>>(task: &Task<B>) -> Result<SE3<B>> {
    let Some((r, _)) = &task.orientation else {
        return Err(Error::OutOfRange {
            what: "the number of pose components the task asks for",
            value: 3.0,
            valid: "6, a pose task (Task::pose): this closed form needs the orientation",
        });
    };
    Ok(SE3::from_parts(r.clone(), task.position.clone()))
}

/// Each revolute angle of `q` outside its joint's limits moved by one turn (2 pi) when that
/// brings it inside: the subproblems answer in `(-pi, pi]`, a joint may range beyond it (the
/// A1's thigh, -60 to 240 degrees).
pub(crate) fn turn_into_limits<B: Backend<Scalar = f64>>(chain: &Chain<B>, q: &mut [f64]) {
    use std::f64::consts::TAU;
    for (j, x) in chain.joints().iter().zip(q.iter_mut()) {
        if j.kind != crate::chain::JointKind::Revolute {
            continue;
        }
        if *x < j.lower && *x + TAU <= j.upper {
            *x += TAU;
        } else if *x > j.upper && *x - TAU >= j.lower {
            *x -= TAU;
        }
    }
}

/// The branch a closed form answers with: among the branches whose angles are inside the
/// chain's limits, an exact one if there is one (its forward kinematics reaches the whole
/// target, orientation included), and among those the one whose forward kinematics lands
/// nearest `target`; when none is inside, the same rule over all. Position errors within
/// the reach tolerance ([`super::reach_tolerance`] of the target's size) are equal, so that
/// between branches that both reach, the first in the given order is chosen, not the one
/// that rounding happens to favour. `None` only when there is no branch. This is the one rule
/// for picking a branch, used by the command line, the comparison and
/// [`crate::robonova::closed_form::sagittal_two_joint_no_heap`] alike; a branch's angles
/// are a `Vec` or [`super::JointValues`].
pub fn choose_branch<'a, B: Backend<Scalar = f64>, Q: AsRef<[f64]>>(
    chain: &Chain<B>,
    target: [f64; 3],
    branches: &'a [(Q, bool)],
) -> Option<&'a (Q, bool)> {
    choose_branch_with_pose(chain, target, branches).map(|c| c.branch)
}

/// A branch being considered by [`choose_branch_with_pose`], with its position error and
/// pose once they are needed (the pose `None` when forward kinematics refuses its angles).
pub(crate) struct Candidate<'a, Q, B: Backend> {
    /// The branch.
    pub(crate) branch: &'a (Q, bool),
    /// Its error and pose, computed the first time a comparison needs them.
    pub(crate) judged: Option<(f64, Option<SE3<B>>)>,
}

impl<Q: AsRef<[f64]>, B: Backend<Scalar = f64>> Candidate<'_, Q, B> {
    fn error(&mut self, chain: &Chain<B>, t: &B::Vec3) -> f64 {
        let q = self.branch.0.as_ref();
        self.judged
            .get_or_insert_with(|| {
                let pose = chain.fk_space(q).ok();
                let error = pose
                    .as_ref()
                    .map_or(f64::MAX, |g| super::position_error(g, t));
                (error, pose)
            })
            .0
    }
}

/// [`choose_branch`] with the chosen branch's forward kinematics when the choice computed it:
/// a branch's forward kinematics is computed only when it is compared with another of the
/// same exactness (the newcomer's only when the best so far misses the target), and at most
/// once; without the heap.
pub(crate) fn choose_branch_with_pose<'a, B: Backend<Scalar = f64>, Q: AsRef<[f64]>>(
    chain: &Chain<B>,
    target: [f64; 3],
    branches: &'a [(Q, bool)],
) -> Option<Candidate<'a, Q, B>> {
    let t = B::vec3(target[0], target[1], target[2]);
    let tolerance = super::reach_tolerance(B::norm(&t));
    // Exact first, then the smaller error, errors within the tolerance being equal (a total
    // preorder); the best so far is replaced only by a strictly better branch, so that the
    // first of equals is kept (as `Iterator::min_by` does).
    let nearest = |candidates: &mut dyn Iterator<Item = &'a (Q, bool)>| {
        let mut best: Option<Candidate<'a, Q, B>> = None;
        for branch in candidates {
            let mut new = Candidate {
                branch,
                judged: None,
            };
            let replace = match best.as_mut() {
                None => true,
                Some(old) if old.branch.1 != branch.1 => branch.1,
                // A best that reaches (error within the tolerance) is never replaced: a
                // strictly smaller error would reach too (errors are norms, or f64::MAX when
                // forward kinematics refuses the angles; NaN only for a NaN target, whose
                // tolerance no error is within), and reaching errors are equal. So
                // the newcomer's forward kinematics is computed only against a best that
                // does not reach (`!(b <= tolerance)`, so that a NaN error, of a NaN target,
                // is compared by `total_cmp` as before).
                Some(old) => {
                    let b = old.error(chain, &t);
                    let old_reaches = b <= tolerance;
                    !old_reaches && new.error(chain, &t).total_cmp(&b).is_lt()
                }
            };
            if replace {
                best = Some(new);
            }
        }
        best
    };
    let inside = |(q, _): &&(Q, bool)| chain.within_limits(q.as_ref()).unwrap_or(false);
    nearest(&mut branches.iter().filter(inside)).or_else(|| nearest(&mut branches.iter()))
}

/// A closed form's answer from its branches: the one [`choose_branch`] picks, evaluated
/// by forward kinematics with `orientation` asked for when given (status `Exact`, or `LeastSquares`
/// when the branch is not exact), clamped after the fact with [`Limits::Respect`].
pub(crate) fn branch_solution<B: Backend<Scalar = f64>>(
    chain: &Chain<B>,
    target: [f64; 3],
    branches: Vec<(Vec<f64>, bool)>,
    orientation: Option<crate::lie::SO3<B>>,
    limits: Limits,
    tolerance: Option<f64>,
) -> Result<IkSolution<B>> {
    let (q, exact) = choose_branch(chain, target, &branches)
        .cloned()
        .ok_or(Error::WrongCount {
            what: "closed-form branches",
            expected: 1,
            got: 0,
        })?;
    let t = B::vec3(target[0], target[1], target[2]);
    finish(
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
            orientation,
            tolerance,
        },
    )
}

/// Six revolute joints whose first three axes meet at one point (the hip) and whose last two
/// meet at another (the ankle), the fourth (the knee) anywhere: the usual humanoid leg, in
/// closed form for a full foot pose `target` (beyond the thesis's five-joint Robonova leg).
/// With `g = target g(0)⁻¹ = exp(xi_1 theta_1) ... exp(xi_6 theta_6)`, the hip point `h` and the
/// ankle point `a` (home):
///
/// 1. the knee by PK3: joints 5 and 6 fix `a` and joints 1 to 3 fix `h`, so
///    `|exp(xi_4 theta_4) a - h| = |g a - h|`;
/// 2. the ankle by PK2 on the reversed product: joints 1 to 3 fix `h`, so
///    `exp(-xi_6 theta_6) exp(-xi_5 theta_5) exp(-xi_4 theta_4) h = g⁻¹ h`;
/// 3. the hip by PK2 then PK1: `M = g exp(-xi_6 theta_6) exp(-xi_5 theta_5) exp(-xi_4
///    theta_4) = exp(xi_1 theta_1) exp(xi_2 theta_2) exp(xi_3 theta_3)`; a point `p` on axis
///    3 (fixed by joint 3) gives `exp(xi_1 theta_1) exp(xi_2 theta_2) p = M p` (PK2), and a
///    point off axis 3 gives `theta_3` (PK1).
///
/// (Murray, Li & Sastry 1994, Sec. 3.3; the subscripts count joints from 1 as they do there,
/// the angles' indices from 0: `theta_1` is `q[0]`.) Every branch (up to 2 x 2 x 2; an angle
/// outside its limits moved by a turn when that brings it inside), each with whether it
/// is exact: its forward kinematics reaches the target position and orientation
/// ([`super::reaches`]). Errors when the chain is not six revolute joints, or the axes do not
/// meet as required ([`Error::AxesDoNotIntersect`], [`Error::ParallelAxes`]).
pub fn six_joint_leg<B: Backend<Scalar = f64>>(
    chain: &Chain<B>,
    target: &crate::lie::SE3<B>,
) -> Result<Vec<(Vec<f64>, bool)>> {
    use crate::subproblems::{intersection, pk2};
    if chain.dof() != 6 {
        return Err(Error::WrongCount {
            what: "revolute joints in a six-joint leg",
            expected: 6,
            got: chain.dof(),
        });
    }
    check_lengths("the target", &B::to_array3(target.translation()))?;
    let axes = (0..6).map(|j| axis(chain, j)).collect::<Result<Vec<_>>>()?;
    let twist = |j: usize| chain.joints()[j].twist.clone();
    let hip = common_point(&axes[0..3])?;
    let ankle = intersection(&axes[4], &axes[5])?;
    let g = target.compose(&chain.home().inverse());
    let g_inv = g.inverse();
    let reversed = |a: &RotationAxis<B>| RotationAxis::<B> {
        w: B::scale3(&a.w, -1.0),
        r: a.r.clone(),
    };
    let delta = B::norm(&B::sub3(&g.act(&ankle), &hip));
    let knee = pk3(&axes[3], &ankle, &hip, delta)?;
    let mut out = Vec::new();
    for &t4 in knee.solutions.as_slice() {
        let e4_inv = twist(3).exp(-t4);
        let y = e4_inv.act(&hip);
        let ankle_pair = pk2(
            &reversed(&axes[5]),
            &reversed(&axes[4]),
            &y,
            &g_inv.act(&hip),
        )?;
        for &(t6, t5) in ankle_pair.solutions.as_slice() {
            let m = g
                .compose(&twist(5).exp(-t6))
                .compose(&twist(4).exp(-t5))
                .compose(&e4_inv);
            let p = B::add3(&hip, &axes[2].w);
            let hip_pair = pk2(&axes[0], &axes[1], &p, &m.act(&p))?;
            for &(t1, t2) in hip_pair.solutions.as_slice() {
                let e3 = twist(1).exp(-t2).compose(&twist(0).exp(-t1)).compose(&m);
                let off = off_axis(&axes[2], &hip);
                let s3 = pk1(&axes[2], &off, &e3.act(&off))?;
                let mut q = vec![t1, t2, s3.theta, t4, t5, t6];
                turn_into_limits(chain, &mut q);
                let pose = chain.fk_space(&q)?;
                let exact = super::reaches(&pose, target.translation(), Some(target.rotation())).2;
                out.push((q, exact));
            }
        }
    }
    Ok(out)
}

/// [`six_joint_leg`] as an IK solution: the branch [`choose_branch`] picks, evaluated by
/// forward kinematics with the target's orientation asked for, clamped after the fact with
/// [`Limits::Respect`]. Every branch is [`six_joint_leg`]'s.
pub fn six_joint_leg_ik<B: Backend<Scalar = f64>>(
    chain: &Chain<B>,
    target: &crate::lie::SE3<B>,
    limits: Limits,
) -> Result<IkSolution<B>> {
    let branches = six_joint_leg(chain, target)?;
    let t = B::to_array3(target.translation());
    branch_solution(
        chain,
        t,
        branches,
        Some(target.rotation().clone()),
        limits,
        None,
    )
}

/// [`six_joint_leg`] behind the one IK interface: a full pose task (its orientation is
/// required; the weight plays no part), the seed ignored (a closed form needs none), the
/// branch [`choose_branch`] picks.
///
/// ```
/// use screwkin::ik::closed_form::SixJointLeg;
/// use screwkin::prelude::*;
/// // Hip axes z, x, y meeting at the origin, the knee 0.3 m below, ankle axes x, y at 0.6 m.
/// let r = |name, axis, point| JointF64::revolute(name, axis, point, (-2.5, 2.5)).unwrap();
/// let leg = ChainF64::new(
///     vec![
///         r("hip yaw", [0.0, 0.0, 1.0], [0.0, 0.0, 0.0]),
///         r("hip roll", [0.0, 1.0, 0.0], [0.0, 0.0, 0.0]),
///         r("hip pitch", [1.0, 0.0, 0.0], [0.0, 0.0, 0.0]),
///         r("knee", [1.0, 0.0, 0.0], [0.0, 0.0, -0.3]),
///         r("ankle pitch", [1.0, 0.0, 0.0], [0.0, 0.0, -0.6]),
///         r("ankle roll", [0.0, 1.0, 0.0], [0.0, 0.0, -0.6]),
///     ],
///     SE3F64::from_translation([0.0, 0.0, -0.65]).unwrap(),
/// )
/// .unwrap();
/// let g = leg.fk_space(&[0.1, -0.2, 0.3, 0.8, -0.4, 0.1]).unwrap();
/// let s = SixJointLeg.solve(&leg, &TaskF64::pose(&g, 1.0), &[0.0; 6], &IkOptions::default());
/// assert!(s.unwrap().reached);
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct SixJointLeg;

impl SixJointLeg {
    /// The method's name: `"six-joint-leg"`.
    pub const NAME: &'static str = "six-joint-leg";
}

impl<B: Backend<Scalar = f64>> IkSolver<B> for SixJointLeg {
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
            let target = required_pose(task)?;
            Ok((
                six_joint_leg(chain, &target)?,
                Some(target.rotation().clone()),
            ))
        })
    }
}
