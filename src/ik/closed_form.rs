//! Closed-form sagittal IK of the Robonova leg, every branch, as the ground truth: the knee
//! angle from the hip-to-foot distance by Paden-Kahan subproblem 3, then the hip pitch by
//! subproblem 1 (Murray, Li & Sastry 1994, Sec. 3.3). Three joints: the same on the ankle
//! point, aimed at the target plus the ankle-to-sole offset, with `theta_4 = -(theta_2 +
//! theta_3)` keeping the sole level (thesis eq. \[92\]).

use super::thesis::ankle_target;
use super::{finish, Ending, IkSolution, IkStatus, JointValues, StackSolution};
use crate::backend::Backend;
use crate::chain::Chain;
use crate::error::{Error, Result};
use crate::lie::{LieGroup, SE3};
use crate::robots::leg;
use crate::subproblems::{pk1, pk3, RotationAxis, Solutions};
use crate::validate::check_lengths;

fn axis<B: Backend>(chain: &Chain<B>, j: usize) -> Result<RotationAxis<B>> {
    let joint = chain.joints().get(j).ok_or(Error::WrongCount {
        what: "joints in the chain",
        expected: 5,
        got: chain.dof(),
    })?;
    RotationAxis::from_twist(&joint.twist)
}

/// The branch a closed form answers with: among the branches whose angles are inside the
/// chain's limits, an exact one if there is one (its forward kinematics reaches the whole
/// target, orientation included), and among those the one whose forward kinematics lands
/// nearest `target`; when none is inside, the same rule over all. Position errors within
/// the reach tolerance ([`super::reach_tolerance`] of the target's size) are equal, so that
/// between branches that both reach, the first in the given order is chosen, not the one
/// that rounding happens to favour. `None` only when there is no branch. This is the one rule
/// for picking a branch, used by the command line, the comparison and
/// [`sagittal_two_joint_no_heap`] alike; a branch's angles are a `Vec` or [`JointValues`].
pub fn choose_branch<'a, B: Backend<Scalar = f64>, Q: AsRef<[f64]>>(
    chain: &Chain<B>,
    target: [f64; 3],
    branches: &'a [(Q, bool)],
) -> Option<&'a (Q, bool)> {
    choose_branch_with_pose(chain, target, branches).map(|c| c.branch)
}

/// A branch being considered by [`choose_branch_with_pose`], with its position error and
/// pose once they are needed (the pose `None` when forward kinematics refuses its angles).
struct Candidate<'a, Q, B: Backend> {
    /// The branch.
    branch: &'a (Q, bool),
    /// Its error and pose, computed the first time a comparison needs them.
    judged: Option<(f64, Option<SE3<B>>)>,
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
fn choose_branch_with_pose<'a, B: Backend<Scalar = f64>, Q: AsRef<[f64]>>(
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

/// A two-joint branch: hip pitch, knee (radians) and whether it is exact.
type AnglePair<T> = (T, T, bool);

/// The two-joint problem placing the point `tool` (home position) at `target`, solved as far
/// as the knee: PK3's knee angles, each branch's hip pitch by PK1 to come
/// ([`TwoJoint::branch`]). The one computation behind [`two_joint_point`] and the stack-held
/// branches of [`sagittal_two_joint_no_heap`].
struct TwoJoint<'a, B: Backend> {
    chain: &'a Chain<B>,
    tool: &'a B::Vec3,
    target: &'a B::Vec3,
    /// The hip pitch's axis.
    hip: RotationAxis<B>,
    /// PK3's knee angles, and whether they are least squares.
    knees: Solutions<B::Scalar>,
    knees_least_squares: bool,
}

impl<'a, B: Backend> TwoJoint<'a, B> {
    /// PK3 for the knee.
    fn new(chain: &'a Chain<B>, tool: &'a B::Vec3, target: &'a B::Vec3) -> Result<Self> {
        crate::validate::check_lengths_within(
            "the point's target",
            &B::to_array3(target),
            crate::validate::SUBPROBLEM_MAX_LENGTH,
        )?;
        let (hip, knee) = (axis(chain, leg::HIP_PITCH)?, axis(chain, leg::KNEE)?);
        let r_hip = &chain.joints()[leg::HIP_PITCH].point;
        let delta = B::norm(&B::sub3(target, r_hip));
        let knee_solutions = pk3(&knee, tool, r_hip, delta)?;
        Ok(TwoJoint {
            chain,
            tool,
            target,
            hip,
            knees: knee_solutions.solutions,
            knees_least_squares: knee_solutions.is_least_squares,
        })
    }

    /// The branch of knee angle `t3`: `(hip pitch, knee, exact)`, the hip pitch by PK1.
    /// Out of line: with [`pk1`] inlined into it, and it into the stack-held entry point,
    /// that entry point took 392 to 400 ns against 361 to 364 (by hand, 2026-12-18); out
    /// of line, the same as before PK1 was inlined.
    #[inline(never)]
    fn branch(&self, t3: B::Scalar) -> Result<AnglePair<B::Scalar>> {
        let moved = self.chain.joint_motion(leg::KNEE, t3)?.act(self.tool);
        let s = pk1(&self.hip, &moved, self.target)?;
        Ok((
            s.theta,
            t3,
            !(self.knees_least_squares || s.is_least_squares),
        ))
    }

    /// Every branch (knee forward and backward).
    fn branches(&self) -> Result<Solutions<AnglePair<B::Scalar>>> {
        Ok(match self.knees.as_slice() {
            [a, b] => Solutions::two(self.branch(*a)?, self.branch(*b)?),
            _ => Solutions::one(self.branch(self.knees.first())?),
        })
    }
}

/// Hip pitch and knee placing the point `tool` (home position) at `target`: every branch
/// (knee forward and backward), each as five joint values with the other joints at 0, with
/// whether the branch is exact (false: the target is out of reach and the branch is the
/// closest, least squares).
pub fn two_joint_point<B: Backend>(
    chain: &Chain<B>,
    tool: &B::Vec3,
    target: &B::Vec3,
) -> Result<Vec<(Vec<B::Scalar>, bool)>> {
    let branches = TwoJoint::new(chain, tool, target)?.branches()?;
    Ok(branches
        .as_slice()
        .iter()
        .map(|&branch| as_joint_values(chain, branch))
        .collect())
}

/// Two joints (hip pitch, knee) placing the foot at `target`: every branch. Generic over the
/// scalar, so that dual numbers differentiate it (`tests/dual_jacobians.rs`).
pub fn sagittal_two_joint<B: Backend>(
    chain: &Chain<B>,
    target: [B::Scalar; 3],
) -> Result<Vec<(Vec<B::Scalar>, bool)>> {
    check_lengths("the target", &target)?;
    let t = B::vec3(target[0], target[1], target[2]);
    two_joint_point(chain, chain.home().translation(), &t)
}

/// The first branch of [`sagittal_two_joint`] alone (the knee from PK3's first solution,
/// then PK1), equal to it: the branch [`sagittal_two_joint_no_heap`] computes alone when it
/// is exact, inside the limits and reaches the target. Generic over the scalar, so that the
/// counting scalar of the experiments can count what that entry point computes.
///
/// ```
/// use screwkin::ik::closed_form::{sagittal_two_joint, sagittal_two_joint_first_branch};
/// use screwkin::prelude::*;
/// use screwkin::robots::robonova_right_leg;
/// let leg = robonova_right_leg::<Nalgebra<f64>>();
/// let first = sagittal_two_joint_first_branch(&leg, [2.5, 5.0, -15.0]).unwrap();
/// assert_eq!(first, sagittal_two_joint(&leg, [2.5, 5.0, -15.0]).unwrap()[0]);
/// ```
pub fn sagittal_two_joint_first_branch<B: Backend>(
    chain: &Chain<B>,
    target: [B::Scalar; 3],
) -> Result<(Vec<B::Scalar>, bool)> {
    check_lengths("the target", &target)?;
    let t = B::vec3(target[0], target[1], target[2]);
    let problem = TwoJoint::new(chain, chain.home().translation(), &t)?;
    Ok(as_joint_values(
        chain,
        problem.branch(problem.knees.first())?,
    ))
}

/// A two-joint branch as the chain's joint values (the other joints at 0) with whether it is
/// exact.
fn as_joint_values<B: Backend>(
    chain: &Chain<B>,
    (hip, knee, exact): AnglePair<B::Scalar>,
) -> (Vec<B::Scalar>, bool) {
    let mut q = vec![num_traits::Zero::zero(); chain.dof()];
    q[leg::HIP_PITCH] = hip;
    q[leg::KNEE] = knee;
    (q, exact)
}

/// [`sagittal_two_joint`] and [`choose_branch`] without the heap: the branch the rule
/// picks, judged by forward kinematics of its angles for the position alone (status
/// `Exact`, or `LeastSquares` when the target is out of reach), with the angles on the
/// stack. Equal to that branch of [`sagittal_two_joint`] with its forward kinematics, its
/// position error and [`super::reaches`]'s verdict (`tests/no_heap_ik.rs`); no limits are
/// applied (clamp with [`super::clamp_solution`] on an [`IkSolution`] for that). When the
/// first branch is exact, inside the limits and reaches the target, the rule picks it
/// whatever the second, which is then not computed (nor its PK1).
/// Errors as [`sagittal_two_joint`] does, and for a chain of more than
/// [`super::MAX_STACK_JOINTS`] joints.
///
/// ```
/// use screwkin::ik::closed_form::sagittal_two_joint_no_heap;
/// use screwkin::prelude::*;
/// use screwkin::robots::robonova_right_leg;
/// let leg = robonova_right_leg::<Nalgebra<f64>>();
/// let s = sagittal_two_joint_no_heap(&leg, [2.5, 6.0, -17.0]).unwrap();
/// assert!(s.reached && s.position_error < 1e-12);
/// assert_eq!(s.angles.len(), 5);
/// let far = sagittal_two_joint_no_heap(&leg, [2.5, 60.0, -17.0]).unwrap();
/// assert!(!far.reached && far.status == screwkin::ik::IkStatus::LeastSquares);
/// ```
pub fn sagittal_two_joint_no_heap<B: Backend<Scalar = f64>>(
    chain: &Chain<B>,
    target: [f64; 3],
) -> Result<StackSolution<B>> {
    check_lengths("the target", &target)?;
    let zeros = JointValues::zeros(chain.dof())?;
    let t = B::vec3(target[0], target[1], target[2]);
    let problem = TwoJoint::new(chain, chain.home().translation(), &t)?;
    let as_values = |&(hip, knee, exact): &(f64, f64, bool)| {
        let mut q = zeros;
        q[leg::HIP_PITCH] = hip;
        q[leg::KNEE] = knee;
        (q, exact)
    };
    let judged = |q: JointValues<f64>, exact: bool, end_effector: SE3<B>| {
        let status = if exact {
            IkStatus::Exact
        } else {
            IkStatus::LeastSquares
        };
        StackSolution::judged_pose(q, end_effector, &t, status, 1)
    };
    // The first branch, and its forward kinematics when it is exact and inside the limits:
    // if it reaches the target, the rule picks it whatever the second branch (no later
    // branch replaces an exact branch inside the limits that reaches), which is then not
    // computed.
    let first = as_values(&problem.branch(problem.knees.first())?);
    if let Some(g) = taken_whatever_follows(chain, &first, &t) {
        return Ok(judged(first.0, true, g));
    }
    let branches = match problem.knees.as_slice() {
        [_, b] => [first, as_values(&problem.branch(*b)?)],
        _ => [first; 2],
    };
    let chosen = choose_branch_with_pose(chain, target, &branches[..problem.knees.len()]).ok_or(
        Error::WrongCount {
            what: "closed-form branches",
            expected: 1,
            got: 0,
        },
    )?;
    let (q, exact) = *chosen.branch;
    // The chosen branch's forward kinematics, if the choice computed it.
    let end_effector = match chosen.judged {
        Some((_, Some(g))) => g,
        _ => chain.fk_space(&q)?,
    };
    Ok(judged(q, exact, end_effector))
}

/// The forward kinematics of `branch` when the branch rule picks it whatever branches follow
/// it: it is exact, inside the limits and reaches `target` (no later branch replaces such a
/// branch, [`choose_branch`]); `None` otherwise. [`sagittal_two_joint_no_heap`] asks it of
/// its first branch before computing the second.
///
/// ```
/// use screwkin::ik::closed_form::{sagittal_two_joint_first_branch, taken_whatever_follows};
/// use screwkin::prelude::*;
/// use screwkin::robots::robonova_right_leg;
/// let leg = robonova_right_leg::<Nalgebra<f64>>();
/// let first = sagittal_two_joint_first_branch(&leg, [2.5, 5.0, -15.0]).unwrap();
/// let t = Nalgebra::<f64>::vec3(2.5, 5.0, -15.0);
/// assert!(taken_whatever_follows(&leg, &first, &t).is_some());
/// ```
pub fn taken_whatever_follows<B: Backend<Scalar = f64>, Q: AsRef<[f64]>>(
    chain: &Chain<B>,
    (q, exact): &(Q, bool),
    target: &B::Vec3,
) -> Option<SE3<B>> {
    if !(*exact && chain.within_limits(q.as_ref()).unwrap_or(false)) {
        return None;
    }
    let g = chain.fk_space(q.as_ref()).ok()?;
    (super::position_error(&g, target) <= super::reach_tolerance(B::norm(target))).then_some(g)
}

/// Three joints (hip pitch, knee, ankle pitch) placing the foot at `target` with the sole
/// at its home orientation: every branch. Errors unless the hip pitch, knee and ankle pitch
/// turn about one axis direction (the virtual ankle, [`super::thesis::check_virtual_ankle`]).
pub fn sagittal_three_joint<B: Backend<Scalar = f64>>(
    chain: &Chain<B>,
    target: [f64; 3],
) -> Result<Vec<(Vec<f64>, bool)>> {
    check_lengths("the target", &target)?;
    // ankle_target checks the virtual ankle (thesis::check_virtual_ankle).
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

/// The closed form's answer from its branches: the one [`choose_branch`] picks, evaluated
/// by forward kinematics with `orientation` asked for (status `Exact`, or `LeastSquares`
/// when the branch is not exact), clamped after the fact with `limits`.
fn answer<B: Backend<Scalar = f64>>(
    chain: &Chain<B>,
    target: [f64; 3],
    branches: Vec<(Vec<f64>, bool)>,
    orientation: crate::lie::SO3<B>,
    limits: bool,
) -> Result<ClosedFormSolution<B>> {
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
            orientation: Some(orientation),
        },
    )?;
    Ok(ClosedFormSolution { solution, branches })
}

/// Three joints (hip pitch, knee, ankle pitch) in closed form as an IK solution: the foot
/// at `target` with the sole at its home orientation (which `reached` checks too).
pub fn sagittal_three_joint_ik<B: Backend<Scalar = f64>>(
    chain: &Chain<B>,
    target: [f64; 3],
    limits: bool,
) -> Result<ClosedFormSolution<B>> {
    let branches = sagittal_three_joint(chain, target)?;
    answer(
        chain,
        target,
        branches,
        chain.home().rotation().clone(),
        limits,
    )
}

/// The hip roll that brings the foot's plane into reach: `theta_1` such that
/// `exp(-xi_1 theta_1) target` lies in the plane `w_2 . x = w_2 . p_foot` that the three
/// parallel pitch joints keep the foot in (they rotate about axes parallel to `w_2`, so
/// they preserve `w_2 . x`). With `u = target - r_1` split along and across `w_1`, and
/// `R(phi) u = u_par + cos(phi) u_perp + sin(phi) (w_1 x u_perp)`, this is
/// `A cos(phi) + B sin(phi) = C` for `phi = -theta_1`: both roots, or the nearest angle
/// (least squares) when `|C| > sqrt(A^2 + B^2)`. Whether a root is exact is left to forward
/// kinematics ([`full_leg`]).
fn hip_roll_roots<B: Backend<Scalar = f64>>(
    chain: &Chain<B>,
    target: &B::Vec3,
) -> Result<Vec<f64>> {
    let (a1, w2) = (axis(chain, leg::HIP_ROLL)?, axis(chain, leg::HIP_PITCH)?.w);
    let foot = chain.home().translation();
    let u = B::sub3(target, &a1.r);
    let u_perp = B::sub3(&u, &B::scale3(&a1.w, B::dot(&a1.w, &u)));
    let a = B::dot(&w2, &u_perp);
    let b = B::dot(&w2, &B::cross(&a1.w, &u_perp));
    let c = B::dot(&w2, foot) - B::dot(&w2, &a1.r) - B::dot(&w2, &B::sub3(&u, &u_perp));
    let rho = a.hypot(b);
    if rho <= f64::EPSILON * (1.0 + B::norm(&u)) {
        return Ok(vec![0.0]);
    }
    let base = b.atan2(a);
    let ratio = c / rho;
    if ratio.abs() > 1.0 {
        // Least squares: the angle that brings w_2 . x nearest to C.
        let phi = if ratio > 0.0 {
            base
        } else {
            base + std::f64::consts::PI
        };
        return Ok(vec![-phi]);
    }
    let d = ratio.acos();
    Ok(vec![-(base + d), -(base - d)])
}

/// All five joints of the leg at once in closed form (beyond the thesis, which never solves
/// the lateral and the sagittal motion together): the foot at `target` with the sole at
/// `sole` (the home orientation for a level sole). By subproblem decomposition:
///
/// 1. the hip roll from the plane the pitch joints keep the foot in (`hip_roll_roots`: two
///    roots);
/// 2. the sole orientation left after the hip roll, `R' = R_1(theta_1)^T R_sole`, as
///    `R_2(phi) R_5(theta_5)`: `phi` by PK1 on directions (`R_2(phi) w_5 = R' w_5`), then
///    `theta_5` by PK1 on `w_2` (Murray, Li & Sastry 1994, Sec. 3.2);
/// 3. the ankle point's target, `q - R_2(phi) (p_foot - r_ankle)` with `q` the target
///    brought back by the hip roll, then hip pitch and knee by PK3 and PK1
///    ([`two_joint_point`]), and `theta_4 = phi - theta_2 - theta_3`.
///
/// Every branch (up to two hip rolls times two knees), each with whether it is exact: its
/// forward kinematics reaches the target and the sole ([`super::reaches`]); false when a
/// subproblem returned its least-squares answer for a real gap, for example a sole
/// orientation that the leg's two orientation degrees of freedom cannot give. The
/// subproblems' own flags are not consulted, so a branch that misses is never exact and its
/// solution ([`full_leg_ik`]) is `least_squares`, never `missed`: with the pitch joints
/// checked, the decomposition holds for any hip and ankle roll axes, and a miss with every
/// subproblem exact could only be rounding beyond the reach tolerance. Errors unless
/// the hip pitch, knee and ankle pitch turn about one axis direction
/// ([`super::thesis::check_virtual_ankle`]).
pub fn full_leg<B: Backend<Scalar = f64>>(
    chain: &Chain<B>,
    target: [f64; 3],
    sole: &crate::lie::SO3<B>,
) -> Result<Vec<(Vec<f64>, bool)>> {
    check_lengths("the target", &target)?;
    // The pitch joints keep the foot in a plane, and theta_4 below adds to theirs, only
    // about one axis direction.
    super::thesis::check_virtual_ankle(chain)?;
    let t = B::vec3(target[0], target[1], target[2]);
    let (a2, a5) = (axis(chain, leg::HIP_PITCH)?, axis(chain, leg::ANKLE_ROLL)?);
    let ankle = chain.joint(leg::ANKLE_PITCH)?.point.clone();
    let foot = chain.home().translation().clone();
    let origin = B::vec3(0.0, 0.0, 0.0);
    let on_origin = |w: &B::Vec3| RotationAxis::<B> {
        w: w.clone(),
        r: origin.clone(),
    };
    let rolls = hip_roll_roots(chain, &t)?;
    let mut out = Vec::new();
    for theta1 in rolls {
        let e1 = chain.joint_motion(leg::HIP_ROLL, theta1)?;
        // The orientation the pitch joints and the ankle roll must give (relative to home).
        let rest = e1
            .rotation()
            .inverse()
            .compose(sole)
            .compose(&chain.home().rotation().inverse());
        let s_phi = pk1(&on_origin(&a2.w), &a5.w, &rest.act(&a5.w))?;
        let r2 = crate::lie::SO3::<B>::exp(&crate::lie::SO3Tangent(B::scale3(&a2.w, s_phi.theta)));
        let left = r2.inverse().compose(&rest);
        let s5 = pk1(&on_origin(&a5.w), &a2.w, &left.act(&a2.w))?;
        // The ankle point's target in the frame the hip roll leaves.
        let q = e1.inverse().act(&t);
        let ankle_target = B::sub3(&q, &r2.act(&B::sub3(&foot, &ankle)));
        for (mut angles, _) in two_joint_point(chain, &ankle, &ankle_target)? {
            angles[leg::HIP_ROLL] = theta1;
            // In (-pi, pi]: the same joint position as any angle 2 pi away.
            let theta4 = s_phi.theta - angles[leg::HIP_PITCH] - angles[leg::KNEE];
            angles[leg::ANKLE_PITCH] = theta4.sin().atan2(theta4.cos());
            angles[leg::ANKLE_ROLL] = s5.theta;
            // Whether the branch is exact is what its forward kinematics says (within the
            // reach tolerance), not the subproblems' flags: those are set by gaps above
            // their own 1000-eps tolerances, and say nothing of rounding beyond them.
            let reaches = super::reaches(&chain.fk_space(&angles)?, &t, Some(sole)).2;
            out.push((angles, reaches));
        }
    }
    Ok(out)
}

/// [`full_leg`] as an IK solution: the branch [`choose_branch`] picks (the nearest inside the
/// limits), evaluated by forward kinematics with the sole orientation asked for, clamped after
/// the fact with `limits` (status `clamped` when no branch fits and the clamp misses).
pub fn full_leg_ik<B: Backend<Scalar = f64>>(
    chain: &Chain<B>,
    target: [f64; 3],
    sole: &crate::lie::SO3<B>,
    limits: bool,
) -> Result<ClosedFormSolution<B>> {
    let branches = full_leg(chain, target, sole)?;
    answer(chain, target, branches, sole.clone(), limits)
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
/// (Murray, Li & Sastry 1994, Sec. 3.3.) Every branch (up to 2 x 2 x 2), each with whether it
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
    let hip = intersection(&axes[0], &axes[1])?;
    let on_hip = crate::subproblems::RotationAxis::<B> {
        w: axes[2].w.clone(),
        r: axes[2].r.clone(),
    };
    // Axis 3 must pass through the hip point too.
    let _ = intersection(&axes[0], &on_hip).and_then(|x| {
        let gap = B::norm(&B::sub3(&x, &hip));
        if gap <= 1e-9 * (1.0 + B::norm(&hip)) {
            Ok(x)
        } else {
            Err(Error::AxesDoNotIntersect { distance: gap })
        }
    })?;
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
                // A point off axis 3: the hip point plus a direction across it.
                let w3 = B::to_array3(&axes[2].w);
                let across = if w3[0].abs() < 0.9 {
                    B::cross(&axes[2].w, &B::vec3(1.0, 0.0, 0.0))
                } else {
                    B::cross(&axes[2].w, &B::vec3(0.0, 1.0, 0.0))
                };
                let off = B::add3(&hip, &across);
                let s3 = pk1(&axes[2], &off, &e3.act(&off))?;
                let q = vec![t1, t2, s3.theta, t4, t5, t6];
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
/// `limits`.
pub fn six_joint_leg_ik<B: Backend<Scalar = f64>>(
    chain: &Chain<B>,
    target: &crate::lie::SE3<B>,
    limits: bool,
) -> Result<ClosedFormSolution<B>> {
    let branches = six_joint_leg(chain, target)?;
    let t = B::to_array3(target.translation());
    answer(chain, t, branches, target.rotation().clone(), limits)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::backend::{FieldBackend, Nalgebra};
    use crate::robots::robonova_right_leg;

    type B = Nalgebra<f64>;

    /// A branch is taken whatever follows only when it is exact, inside the limits and
    /// reaches the target: each of the three missing gives `None` (a target off by twice the
    /// reach tolerance; by half of it, the branch still reaches) (the closed form's answers alone could not tell: the rule
    /// then picks the same branch after computing the second).
    #[test]
    fn a_branch_is_taken_whatever_follows_only_when_exact_inside_and_reaching() {
        let leg = robonova_right_leg::<B>();
        let target = [2.5, 5.0, -15.0];
        let first = sagittal_two_joint_first_branch(&leg, target).unwrap();
        let t = B::vec3(target[0], target[1], target[2]);
        let g = taken_whatever_follows(&leg, &first, &t).expect("exact, inside, reaching");
        assert_eq!(g, leg.fk_space(&first.0).unwrap());
        // Not exact (as claimed).
        assert!(taken_whatever_follows(&leg, &(first.0.clone(), false), &t).is_none());
        // Outside the limits: the knee beyond its upper limit, the foot placed there.
        let mut bent = first.0.clone();
        bent[2] = 0.6;
        let at = *leg.fk_space(&bent).unwrap().translation();
        assert!(taken_whatever_follows(&leg, &(bent, true), &at).is_none());
        // Missing the target by twice the tolerance, then by half of it.
        let tolerance = crate::ik::reach_tolerance(B::norm(&t));
        for (off, taken) in [(2.0, false), (0.5, true)] {
            let moved = B::vec3(target[0], target[1] + off * tolerance, target[2]);
            let got = taken_whatever_follows(&leg, &first, &moved).is_some();
            assert_eq!(got, taken, "off by {off} tolerances");
        }
    }
}
