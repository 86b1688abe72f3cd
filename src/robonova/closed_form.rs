//! Closed-form IK of the Robonova leg, every branch, as the ground truth. Sagittal: the knee
//! angle from the hip-to-foot distance by Paden-Kahan subproblem 3, then the hip pitch by
//! subproblem 1 (Murray, Li & Sastry 1994, Sec. 3.3). Three joints: the same on the ankle
//! point, aimed at the target plus the ankle-to-sole offset, with `theta_4 = -(theta_2 +
//! theta_3)` keeping the sole level (thesis eq. \[92\]).

use super::model::leg;
use super::thesis_ik::ankle_target;
use crate::backend::Backend;
use crate::chain::Chain;
use crate::error::{Error, Result};
use crate::ik::closed_form::{axis, branch_solution, choose_branch_with_pose, solve_by_branches};
use crate::ik::{
    IkOptions, IkSolution, IkSolver, IkStatus, JointValues, LimitHandling, Limits, StackSolution,
    Task,
};
use crate::lie::{LieGroup, SE3};
use crate::subproblems::{pk1, pk3, RotationAxis, Solutions};
use crate::validate::check_lengths;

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
    /// that entry point was slower (`closed-no-heap` of the `ik_methods` bench).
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
/// counting scalar of the experiments counts what that entry point computes
/// (`screwkin::internals`).
#[cfg(feature = "internals")]
pub(crate) fn sagittal_two_joint_first_branch<B: Backend>(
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

/// [`sagittal_two_joint`] and [`crate::ik::closed_form::choose_branch`] without the heap: the branch the rule
/// picks, judged by forward kinematics of its angles for the position alone (status
/// `Exact`, or `LeastSquares` when the target is out of reach), with the angles on the
/// stack. Equal to that branch of [`sagittal_two_joint`] with its forward kinematics, its
/// position error and [`crate::ik::reaches`]'s verdict (`tests/no_heap_ik.rs`); no limits are
/// applied (clamp with [`crate::ik::clamp_solution`] on an [`IkSolution`] for that). When the
/// first branch is exact, inside the limits and reaches the target, the rule picks it
/// whatever the second, which is then not computed (nor its PK1).
/// Errors as [`sagittal_two_joint`] does, and for a chain of more than
/// [`crate::ik::MAX_STACK_JOINTS`] joints.
///
/// ```
/// use screwkin::robonova::closed_form::sagittal_two_joint_no_heap;
/// use screwkin::prelude::*;
/// use screwkin::robonova::model::robonova_right_leg;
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
        StackSolution::judged_pose(chain, q, end_effector, &t, status, 1)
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
/// branch, [`crate::ik::closed_form::choose_branch`]); `None` otherwise. [`sagittal_two_joint_no_heap`] asks it of
/// its first branch before computing the second.
pub(crate) fn taken_whatever_follows<B: Backend<Scalar = f64>, Q: AsRef<[f64]>>(
    chain: &Chain<B>,
    (q, exact): &(Q, bool),
    target: &B::Vec3,
) -> Option<SE3<B>> {
    if !(*exact && chain.within_limits(q.as_ref()).unwrap_or(false)) {
        return None;
    }
    let g = chain.fk_space(q.as_ref()).ok()?;
    (crate::ik::position_error(&g, target) <= crate::ik::reach_tolerance(B::norm(target)))
        .then_some(g)
}

/// Three joints (hip pitch, knee, ankle pitch) placing the foot at `target` with the sole
/// at its home orientation: every branch. Errors unless the hip pitch, knee and ankle pitch
/// turn about one axis direction (the virtual ankle, [`super::thesis_ik::check_virtual_ankle`]).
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

/// Three joints (hip pitch, knee, ankle pitch) in closed form as an IK solution: the foot
/// at `target` with the sole at its home orientation (which `reached` checks too), the
/// branch [`crate::ik::closed_form::choose_branch`] picks (every branch is
/// [`sagittal_three_joint`]'s), clamped after the fact with [`Limits::Respect`].
pub fn sagittal_three_joint_ik<B: Backend<Scalar = f64>>(
    chain: &Chain<B>,
    target: [f64; 3],
    limits: Limits,
) -> Result<IkSolution<B>> {
    let branches = sagittal_three_joint(chain, target)?;
    branch_solution(
        chain,
        target,
        branches,
        Some(chain.home().rotation().clone()),
        limits,
        None,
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
/// forward kinematics reaches the target and the sole ([`crate::ik::reaches`]); false when a
/// subproblem returned its least-squares answer for a real gap, for example a sole
/// orientation that the leg's two orientation degrees of freedom cannot give. The
/// subproblems' own flags are not consulted, so a branch that misses is never exact and its
/// solution ([`full_leg_ik`]) is `least_squares`, never `missed`: with the pitch joints
/// checked, the decomposition holds for any hip and ankle roll axes, and a miss with every
/// subproblem exact could only be rounding beyond the reach tolerance. Errors unless
/// the hip pitch, knee and ankle pitch turn about one axis direction
/// ([`super::thesis_ik::check_virtual_ankle`]).
pub fn full_leg<B: Backend<Scalar = f64>>(
    chain: &Chain<B>,
    target: [f64; 3],
    sole: &crate::lie::SO3<B>,
) -> Result<Vec<(Vec<f64>, bool)>> {
    check_lengths("the target", &target)?;
    if chain.dof() != 5 {
        return Err(Error::WrongCount {
            what: "revolute joints in the Robonova leg",
            expected: 5,
            got: chain.dof(),
        });
    }
    // The pitch joints keep the foot in a plane, and theta_4 below adds to theirs, only
    // about one axis direction.
    super::thesis_ik::check_virtual_ankle(chain)?;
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
            let reaches = crate::ik::reaches(&chain.fk_space(&angles)?, &t, Some(sole)).2;
            out.push((angles, reaches));
        }
    }
    Ok(out)
}

/// [`full_leg`] as an IK solution: the branch [`crate::ik::closed_form::choose_branch`]
/// picks (the nearest inside the limits), evaluated by forward kinematics with the sole
/// orientation asked for, clamped after the fact with [`Limits::Respect`] (status `clamped`
/// when no branch fits and the clamp misses). Every branch is [`full_leg`]'s.
pub fn full_leg_ik<B: Backend<Scalar = f64>>(
    chain: &Chain<B>,
    target: [f64; 3],
    sole: &crate::lie::SO3<B>,
    limits: Limits,
) -> Result<IkSolution<B>> {
    let branches = full_leg(chain, target, sole)?;
    branch_solution(chain, target, branches, Some(sole.clone()), limits, None)
}

/// [`full_leg_ik`] behind the one IK interface: the task's position, and its orientation as
/// the sole's (the home orientation, a level sole, when the task has none); the seed is
/// ignored (a closed form needs none).
///
/// ```
/// use screwkin::prelude::*;
/// use screwkin::robonova::closed_form::FullLeg;
/// let leg = screwkin::robonova::model::robonova_right_leg::<NalgebraF64>();
/// let p = *leg.fk_space(&[0.1, 0.3, -0.6, 0.3, -0.1]).unwrap().translation();
/// let s = FullLeg.solve(&leg, &TaskF64::position([p.x, p.y, p.z]), &[0.0; 5],
///                       &IkOptions::within_limits()).unwrap();
/// assert!(s.solved() && s.orientation_error.unwrap() < 1e-9);
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct FullLeg;

impl FullLeg {
    /// The method's name: `"full5"` (the command line's).
    pub const NAME: &'static str = "full5";
}

impl<B: Backend<Scalar = f64>> IkSolver<B> for FullLeg {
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
            let sole = match &task.orientation {
                Some((r, _)) => r.clone(),
                None => chain.home().rotation().clone(),
            };
            Ok((
                full_leg(chain, B::to_array3(&task.position), &sole)?,
                Some(sole),
            ))
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::backend::{FieldBackend, Nalgebra};
    use crate::robonova::model::robonova_right_leg;

    type B = Nalgebra<f64>;

    /// A branch is taken whatever follows only when it is exact, inside the limits and
    /// reaches the target: each of the three missing gives `None` (a target off by twice the
    /// reach tolerance; by half of it, the branch still reaches) (the closed form's answers alone could not tell: the rule
    /// then picks the same branch after computing the second).
    #[test]
    fn a_branch_is_taken_whatever_follows_only_when_exact_inside_and_reaching() {
        let leg = robonova_right_leg::<B>();
        let target = [2.5, 4.0, -16.0];
        let first = sagittal_two_joint(&leg, target).unwrap()[0].clone();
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
