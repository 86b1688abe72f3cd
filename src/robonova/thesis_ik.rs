//! The thesis's inverse-kinematics algorithms, as it describes them (sections 4 and 5):
//! Paden-Kahan subproblem 1 inside the product of exponentials, "virtual" joints that keep
//! the sole level, and the recursive orientation fix-point.
//!
//! All of them follow one pattern (thesis eqs. \[42\]-\[45\], \[50\]-\[56\], \[64\]-\[70\]): with the
//! desired pose `g_d` and the home pose `g(0)`, `g_d g(0)⁻¹ = exp(xi_a theta_a) exp(xi_b
//! theta_b)`. A point `p_a` on the axis of `b` is not moved by `b` (thesis 2.3), so
//! `k_a = g_d g(0)⁻¹ p_a = exp(xi_a theta_a) p_a` gives `theta_a` by PK1; then for a point
//! `p_b` off that axis, `k_b = exp(-xi_a theta_a) g_d g(0)⁻¹ p_b = exp(xi_b theta_b) p_b`
//! gives `theta_b` ([`two_joint_pass`]).
//!
//! The desired orientation is not known in advance (the leg has no joint that orients the
//! foot freely in the sagittal plane); the non-recursive method takes the initial one, and
//! the recursive one ([`sagittal_two_joint_fixpoint`], the thesis's `POE2Recursivo`,
//! eqs. \[84\], \[85\]) iterates with the orientation reached by the previous pass.
//!
//! Every function works from the chain's home configuration; to solve from another
//! configuration, re-base the chain there ([`Chain::rebased`]) and read the angles as
//! increments, as [`step_sequence`] does.

use super::model::leg;
use crate::backend::{Backend, Real};
use crate::chain::{Chain, ChainState};
use crate::error::{Error, Result};
use crate::ik::{
    finish, Ending, IkSolution, IkStatus, JointValues, Limits, StackSolution, STALL_WINDOW,
};
use crate::lie::{LieGroup, TangentVector, SE3, SO3};
use crate::subproblems::{pk1, RotationAxis};
use crate::validate::check_lengths;
use num_traits::{Float, One, Zero};

/// What the fix-point compares with its tolerance after each pass to decide that it has
/// converged. The thesis does not print its rule (its MATLAB caps the recursion with a
/// counter, eq. \[85\]); the reproduction compares these candidates.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum StopOn {
    /// The change of the orientation reached, `|log(R_{i-1}^T R_i)|` (radians): the default.
    OrientationChange,
    /// The largest change of the two joint angles between passes (radians; never met on the
    /// first pass).
    AngleChange,
    /// The largest change of an entry of the orientation matrix between passes.
    MatrixChange,
    /// The position error of the pass (model units).
    PositionError,
}

/// The stopping rule of the fix-point: stop when the quantity `stop_on` is at most
/// `tolerance` after a pass, or after `max_iterations` passes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FixPointOptions<T> {
    /// The tolerance on `stop_on` (radians, matrix entries or model units).
    pub tolerance: T,
    /// The most passes it makes.
    pub max_iterations: usize,
    /// What is compared with the tolerance.
    pub stop_on: StopOn,
}

impl<T: Real> Default for FixPointOptions<T> {
    /// The orientation change, `1e-12` rad in `f64` (`1e-5` in `f32`: `100 sqrt(eps)` at
    /// most), and 1000 passes (near the workspace's boundaries the recursion contracts by a
    /// factor close to 1 per pass, and 100 passes leave reachable targets unreached there).
    fn default() -> Self {
        FixPointOptions {
            tolerance: T::lit(1e-12).max(T::lit(100.0) * T::EPSILON.sqrt() * T::EPSILON.sqrt()),
            max_iterations: 1000,
            stop_on: StopOn::OrientationChange,
        }
    }
}

impl<T: Real> FixPointOptions<T> {
    /// Exactly `n` passes (a tolerance of zero on the orientation change is met only by an
    /// exact fix-point).
    pub fn passes(n: usize) -> Self {
        FixPointOptions {
            tolerance: T::zero(),
            max_iterations: n,
            stop_on: StopOn::OrientationChange,
        }
    }
}

/// The intermediate values of one two-joint pass, as the thesis prints them.
#[derive(Clone, Debug, PartialEq)]
pub struct TwoJointPass<B: Backend> {
    /// `theta_a` (radians).
    pub theta_a: B::Scalar,
    /// `theta_b` (radians).
    pub theta_b: B::Scalar,
    /// The point `p_a` (on the axis of `b`) and its target `k_a` (eqs. \[50\]-\[51\], \[66\]-\[67\]).
    pub p_a: B::Vec3,
    /// `k_a = g_d g(0)⁻¹ p_a`.
    pub k_a: B::Vec3,
    /// The point `p_b` and its target `k_b` (eqs. \[53\]-\[55\], \[69\]).
    pub p_b: B::Vec3,
    /// `k_b = exp(-xi_a theta_a) g_d g(0)⁻¹ p_b`.
    pub k_b: B::Vec3,
    /// `exp(xi_a^ theta_a)` (eq. \[62'\], \[79\]).
    pub exp_a: SE3<B>,
    /// `exp(xi_b^ theta_b)`.
    pub exp_b: SE3<B>,
    /// The pose reached, `exp(xi_a theta_a) exp(xi_b theta_b) g(0)` (eqs. \[57\], \[71\]).
    pub reached: SE3<B>,
    /// Whether either PK1 of the pass returned its least-squares answer (its point out of
    /// reach of its joint).
    pub is_least_squares: bool,
}

use crate::ik::closed_form::axis;

fn vec3<B: Backend>(a: [B::Scalar; 3], what: &'static str) -> Result<B::Vec3> {
    check_lengths(what, &a)?;
    Ok(B::vec3(a[0], a[1], a[2]))
}

/// One pass of the thesis's two-joint method: joints `a` then `b` of `chain` move the tool
/// whose home pose is `tool_home` to `desired`; `p_b` is a point of the tool off the axis of
/// `b` (eqs. \[48\]-\[56\], \[64\]-\[70\]).
pub fn two_joint_pass<B: Backend>(
    chain: &Chain<B>,
    a: usize,
    b: usize,
    tool_home: &SE3<B>,
    p_b: &B::Vec3,
    desired: &SE3<B>,
) -> Result<TwoJointPass<B>> {
    PassGeometry::new(chain, a, b, tool_home)?.pass(chain, p_b, desired)
}

/// What every pass of [`two_joint_pass`] on the same joints and tool shares, computed once
/// for a whole fix-point: the two rotation axes (checked) and `g(0)⁻¹`.
struct PassGeometry<'a, B: Backend> {
    /// The first and second joint's indices.
    a: usize,
    b: usize,
    /// Their rotation axes.
    axis_a: RotationAxis<B>,
    axis_b: RotationAxis<B>,
    /// The tool's home pose `g(0)` and its inverse.
    tool_home: &'a SE3<B>,
    home_inverse: SE3<B>,
}

impl<'a, B: Backend> PassGeometry<'a, B> {
    fn new(chain: &Chain<B>, a: usize, b: usize, tool_home: &'a SE3<B>) -> Result<Self> {
        Ok(PassGeometry {
            a,
            b,
            axis_a: axis(chain, a)?,
            axis_b: axis(chain, b)?,
            tool_home,
            home_inverse: tool_home.inverse(),
        })
    }

    /// One pass towards `desired` (the body of [`two_joint_pass`]).
    #[inline(always)]
    fn pass(&self, chain: &Chain<B>, p_b: &B::Vec3, desired: &SE3<B>) -> Result<TwoJointPass<B>> {
        let (a, b) = (self.a, self.b);
        let motion = desired.compose(&self.home_inverse);
        let p_a = chain.joints()[b].point.clone();
        let k_a = motion.act(&p_a);
        let first = pk1(&self.axis_a, &p_a, &k_a)?;
        let theta_a = first.theta;
        let exp_a = chain.joint_motion(a, theta_a)?;
        let k_b = exp_a.inverse().act(&motion.act(p_b));
        let second = pk1(&self.axis_b, p_b, &k_b)?;
        let theta_b = second.theta;
        let exp_b = chain.joint_motion(b, theta_b)?;
        let reached = exp_a.compose(&exp_b).compose(self.tool_home);
        Ok(TwoJointPass {
            theta_a,
            theta_b,
            p_a,
            k_a,
            p_b: p_b.clone(),
            k_b,
            exp_a,
            exp_b,
            reached,
            is_least_squares: first.is_least_squares || second.is_least_squares,
        })
    }
}

/// The ending of a closed-form pass: exact, or least squares when a subproblem was.
fn one_pass<B: Backend>(is_least_squares: bool, orientation: Option<SO3<B>>) -> Ending<B> {
    Ending {
        iterations: 1,
        status: if is_least_squares {
            IkStatus::LeastSquares
        } else {
            IkStatus::Exact
        },
        residuals: vec![],
        orientation,
        tolerance: None,
    }
}

fn angles_with<B: Backend>(chain: &Chain<B>, values: &[(usize, B::Scalar)]) -> Vec<B::Scalar> {
    let mut q = vec![B::Scalar::zero(); chain.dof()];
    for &(j, x) in values {
        q[j] = x;
    }
    q
}

/// One joint by PK1 alone (thesis 4.1.1 and 4.1.2, MATLAB `PK1`): the angle of `joint`
/// that takes the foot's home position to `target`, or as close to it as it can
/// (eqs. \[27\]-\[36\]).
pub fn pk1_single_joint<B: Backend>(
    chain: &Chain<B>,
    joint: usize,
    target: [B::Scalar; 3],
    limits: Limits,
) -> Result<IkSolution<B>> {
    let k = vec3::<B>(target, "the target")?;
    let p = chain.home().translation().clone();
    let s = pk1(&axis(chain, joint)?, &p, &k)?;
    finish(
        chain,
        angles_with(chain, &[(joint, s.theta)]),
        &k,
        limits,
        one_pass(s.is_least_squares, None),
    )
}

/// One joint by PK1 inside the product of exponentials (thesis 4.1.3 and 4.1.4, MATLAB
/// `PK1conPOE`): `k = g_d g(0)⁻¹ p` with `p` the foot's home position (eqs. \[37\]-\[45\]).
pub fn pk1_in_poe<B: Backend>(
    chain: &Chain<B>,
    joint: usize,
    desired: &SE3<B>,
    limits: Limits,
) -> Result<IkSolution<B>> {
    let p = chain.home().translation().clone();
    let k = desired.compose(&chain.home().inverse()).act(&p);
    let s = pk1(&axis(chain, joint)?, &p, &k)?;
    let target = desired.translation().clone();
    finish(
        chain,
        angles_with(chain, &[(joint, s.theta)]),
        &target,
        limits,
        one_pass(s.is_least_squares, None),
    )
}

/// The desired pose of the thesis's examples: the home orientation at `target`.
fn at_home_orientation<B: Backend>(chain: &Chain<B>, target: &B::Vec3) -> SE3<B> {
    SE3::from_parts(chain.home().rotation().clone(), target.clone())
}

/// The lateral plane, hip roll and ankle roll (thesis 4.2.1 and 4.2.2, MATLAB `PK1POE2`
/// with joints 1 and 5): the hip roll moves the foot by PK1 (eqs. \[50\]-\[52\]); the ankle
/// roll is the "virtual" joint that keeps the sole parallel to the ground, found by a
/// second PK1 on a point 1 cm above the sole (eqs. \[53\]-\[56\]), which for these parallel
/// axes is `theta_5 = -theta_1`. With [`Limits::Respect`], the ankle roll's 90 deg becomes its 45 deg
/// limit (eq. \[58\]).
pub fn lateral<B: Backend>(
    chain: &Chain<B>,
    target: [B::Scalar; 3],
    limits: Limits,
) -> Result<IkSolution<B>> {
    lateral_pass(chain, target).and_then(|pass| {
        let q = angles_with(
            chain,
            &[
                (leg::HIP_ROLL, pass.theta_a),
                (leg::ANKLE_ROLL, pass.theta_b),
            ],
        );
        finish(
            chain,
            q,
            &vec3::<B>(target, "the target")?,
            limits,
            one_pass(pass.is_least_squares, Some(chain.home().rotation().clone())),
        )
    })
}

/// The intermediate values of [`lateral`].
pub fn lateral_pass<B: Backend>(
    chain: &Chain<B>,
    target: [B::Scalar; 3],
) -> Result<TwoJointPass<B>> {
    let target = vec3::<B>(target, "the target")?;
    let desired = at_home_orientation(chain, &target);
    let z = B::Scalar::zero();
    let above_sole = chain.home().act(&B::vec3(z, z, B::Scalar::one()));
    two_joint_pass(
        chain,
        leg::HIP_ROLL,
        leg::ANKLE_ROLL,
        chain.home(),
        &above_sole,
        &desired,
    )
}

/// The sagittal plane, hip pitch and knee, not recursive (thesis 4.2.3 and 4.2.4, MATLAB
/// `PK1POE2` with joints 2 and 3): the desired orientation is the initial one, which the
/// leg cannot keep, so the foot misses the target (eqs. \[62\]-\[72\], \[73\]-\[83\]).
pub fn sagittal_two_joint<B: Backend>(
    chain: &Chain<B>,
    target: [B::Scalar; 3],
    limits: Limits,
) -> Result<IkSolution<B>> {
    let t = vec3::<B>(target, "the target")?;
    let pass = sagittal_pass(chain, &t, chain.home().rotation().clone())?;
    let q = angles_with(
        chain,
        &[(leg::HIP_PITCH, pass.theta_a), (leg::KNEE, pass.theta_b)],
    );
    finish(
        chain,
        q,
        &t,
        limits,
        Ending {
            iterations: 1,
            status: IkStatus::SinglePass,
            residuals: vec![],
            orientation: None,
            tolerance: None,
        },
    )
}

/// One sagittal pass (hip pitch, knee) with the desired orientation `rotation`.
pub fn sagittal_pass<B: Backend>(
    chain: &Chain<B>,
    target: &B::Vec3,
    rotation: crate::lie::SO3<B>,
) -> Result<TwoJointPass<B>> {
    let desired = SE3::from_parts(rotation, target.clone());
    let foot = chain.home().translation().clone();
    two_joint_pass(
        chain,
        leg::HIP_PITCH,
        leg::KNEE,
        chain.home(),
        &foot,
        &desired,
    )
}

/// How [`two_joint_fixpoint_visit`] ended: the last pass's angles, the passes run, and the
/// status.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FixPointEnd<T> {
    /// `theta_a` of the last pass (radians).
    pub theta_a: T,
    /// `theta_b` of the last pass (radians).
    pub theta_b: T,
    /// The passes run (at least 1).
    pub passes: usize,
    /// Converged, least squares, stalled or at the pass cap (see [`two_joint_fixpoint`]).
    pub status: IkStatus,
}

/// The recursive orientation fix-point (thesis 4.2.5 / 4.2.6, MATLAB `POE2Recursivo`,
/// eqs. \[84\], \[85\]): pass `i` takes as desired pose the target position with the
/// orientation reached by pass `i - 1` (`g(theta)_i = [R_{i-1}, T]`), the first pass the
/// initial orientation. Returns the passes and how the iteration ended: converged (the
/// orientation changed by at most the tolerance; least squares when the last pass's PK1s
/// were), stalled (the error, above the reach tolerance, did not improve for
/// [`STALL_WINDOW`] passes), or at the pass cap.
pub fn two_joint_fixpoint<B: Backend>(
    chain: &Chain<B>,
    a: usize,
    b: usize,
    tool_home: &SE3<B>,
    p_b: &B::Vec3,
    target: &B::Vec3,
    options: FixPointOptions<B::Scalar>,
) -> Result<(Vec<TwoJointPass<B>>, IkStatus)> {
    let mut passes = Vec::new();
    let end = two_joint_fixpoint_visit(chain, a, b, tool_home, p_b, target, options, |pass| {
        passes.push(pass)
    })?;
    Ok((passes, end.status))
}

/// [`two_joint_fixpoint`] with each pass handed to `visit` as it is made, in order, rather
/// than collected: the iteration itself does not touch the heap. The one implementation of
/// the fix-point; returns the last pass's angles, the number of passes and the status.
#[allow(clippy::too_many_arguments)]
pub fn two_joint_fixpoint_visit<B: Backend>(
    chain: &Chain<B>,
    a: usize,
    b: usize,
    tool_home: &SE3<B>,
    p_b: &B::Vec3,
    target: &B::Vec3,
    options: FixPointOptions<B::Scalar>,
    mut visit: impl FnMut(TwoJointPass<B>),
) -> Result<FixPointEnd<B::Scalar>> {
    crate::validate::check_lengths_within(
        "the fix-point's target",
        &B::to_array3(target),
        crate::validate::SUBPROBLEM_MAX_LENGTH,
    )?;
    if !(options.tolerance.is_finite() && options.tolerance >= B::Scalar::zero()) {
        return Err(Error::OutOfRange {
            what: "the fix-point's tolerance",
            value: options.tolerance.to_f64_lossless(),
            valid: "a finite number >= 0",
        });
    }
    let geometry = PassGeometry::new(chain, a, b, tool_home)?;
    let mut rotation = tool_home.rotation().clone();
    let mut last: Option<(B::Scalar, B::Scalar)> = None;
    let mut passes = 0usize;
    let tolerance = crate::ik::reach_tolerance(B::norm(target));
    let (mut best, mut since_best) = (B::Scalar::infinity(), 0usize);
    let mut status = IkStatus::MaxIterations;
    for _ in 0..options.max_iterations.max(1) {
        let desired = SE3::from_parts(rotation.clone(), target.clone());
        let pass = geometry.pass(chain, p_b, &desired)?;
        let reached = pass.reached.rotation().clone();
        let error = crate::ik::position_error(&pass.reached, target);
        let change = match (options.stop_on, last) {
            (StopOn::OrientationChange, _) => reached.minus(&rotation).norm(),
            (StopOn::AngleChange, Some((theta_a, theta_b))) => (pass.theta_a - theta_a)
                .abs()
                .max((pass.theta_b - theta_b).abs()),
            (StopOn::AngleChange, None) => B::Scalar::infinity(),
            (StopOn::MatrixChange, _) => reached.max_abs_diff(&rotation),
            (StopOn::PositionError, _) => error,
        };
        rotation = reached;
        let least_squares = pass.is_least_squares;
        last = Some((pass.theta_a, pass.theta_b));
        passes += 1;
        visit(pass);
        if change <= options.tolerance {
            status = if least_squares {
                IkStatus::LeastSquares
            } else {
                IkStatus::Converged
            };
            break;
        }
        // A stall: the error, still above the reach tolerance, has not improved on its best
        // for STALL_WINDOW passes.
        if error < best {
            (best, since_best) = (error, 0);
        } else {
            since_best += 1;
            if since_best >= STALL_WINDOW && error > tolerance {
                status = IkStatus::Stalled;
                break;
            }
        }
    }
    // At least one pass ran (`max(1)` above), so `last` is set.
    let (theta_a, theta_b) = last.ok_or(Error::WrongCount {
        what: "passes",
        expected: 1,
        got: 0,
    })?;
    Ok(FixPointEnd {
        theta_a,
        theta_b,
        passes,
        status,
    })
}

fn residuals<B: Backend>(passes: &[TwoJointPass<B>], target: &B::Vec3) -> Vec<B::Scalar> {
    passes
        .iter()
        .map(|p| crate::ik::position_error(&p.reached, target))
        .collect()
}

/// Hip pitch and knee with the recursive fix-point (thesis 4.2.5 and 4.2.6): reaches a
/// reachable target exactly, the orientation being whatever the two joints leave
/// (eqs. \[86\]-\[91\]).
pub fn sagittal_two_joint_fixpoint<B: Backend>(
    chain: &Chain<B>,
    target: [B::Scalar; 3],
    options: FixPointOptions<B::Scalar>,
    limits: Limits,
) -> Result<IkSolution<B>> {
    let t = vec3::<B>(target, "the target")?;
    let foot = chain.home().translation().clone();
    let (passes, status) = two_joint_fixpoint(
        chain,
        leg::HIP_PITCH,
        leg::KNEE,
        chain.home(),
        &foot,
        &t,
        options,
    )?;
    let last = passes.last().ok_or(Error::WrongCount {
        what: "passes",
        expected: 1,
        got: 0,
    })?;
    let q = angles_with(
        chain,
        &[(leg::HIP_PITCH, last.theta_a), (leg::KNEE, last.theta_b)],
    );
    finish(
        chain,
        q,
        &t,
        limits,
        Ending {
            iterations: passes.len(),
            status,
            residuals: residuals(&passes, &t),
            orientation: None,
            tolerance: None,
        },
    )
}

/// [`sagittal_two_joint_fixpoint`] without the heap: the same iteration
/// ([`two_joint_fixpoint_visit`]) with the passes not kept, judged by forward kinematics of
/// the last pass's angles, which are held on the stack. Equal, field for field, to the
/// [`IkSolution`] of [`sagittal_two_joint_fixpoint`] without limits (`tests/no_heap_ik.rs`),
/// less its per-pass residuals. Errors as it does, and for a chain of more than
/// [`crate::ik::MAX_STACK_JOINTS`] joints.
///
/// ```
/// use screwkin::robonova::thesis_ik::{sagittal_two_joint_fixpoint_no_heap, FixPointOptions};
/// use screwkin::prelude::*;
/// use screwkin::robonova::model::robonova_right_leg;
/// let leg = robonova_right_leg::<Nalgebra<f64>>();
/// let s = sagittal_two_joint_fixpoint_no_heap(&leg, [2.5, 6.0, -17.0], FixPointOptions::default())
///     .unwrap();
/// assert!(s.reached && s.iterations > 1);
/// ```
pub fn sagittal_two_joint_fixpoint_no_heap<B: Backend>(
    chain: &Chain<B>,
    target: [B::Scalar; 3],
    options: FixPointOptions<B::Scalar>,
) -> Result<StackSolution<B>> {
    let t = vec3::<B>(target, "the target")?;
    let mut q = JointValues::zeros(chain.dof())?;
    let foot = chain.home().translation().clone();
    let end = two_joint_fixpoint_visit(
        chain,
        leg::HIP_PITCH,
        leg::KNEE,
        chain.home(),
        &foot,
        &t,
        options,
        |_| {},
    )?;
    q[leg::HIP_PITCH] = end.theta_a;
    q[leg::KNEE] = end.theta_b;
    StackSolution::judged(chain, q, &t, end.status, end.passes)
}

/// Checks that the chain has the virtual ankle the three-joint methods rely on (thesis 4.3,
/// eq. \[92\]): the hip pitch, the knee and the ankle pitch are revolute joints about one
/// unit axis direction `w` (their points may differ). Rotations about one direction add, so
/// only then does `theta_4 = -(theta_2 + theta_3)` give the sole back its home orientation;
/// the Robonova legs have `w = (1, 0, 0)`. An axis direction that differs by more than
/// [`crate::validate::default_tolerance`] (an antiparallel one too) is an
/// [`Error::OutOfRange`] naming the joint. A prismatic joint is [`Error::NotRevolute`], and a
/// twist whose axis [`RotationAxis::from_twist`] refuses is its error. A chain that ends before
/// a joint asked for is [`Error::WrongCount`]; the joints are read in the order hip pitch,
/// knee, ankle pitch, so the first of these errors met is the one returned.
///
/// ```
/// use screwkin::prelude::*;
/// use screwkin::chain::{Chain, Joint};
/// use screwkin::robonova::thesis_ik::check_virtual_ankle;
/// let leg = screwkin::robonova::model::robonova_right_leg::<Nalgebra<f64>>();
/// assert!(check_virtual_ankle(&leg).is_ok());
/// let mut joints = leg.joints().to_vec();
/// // The knee turned about -x: theta_4 = -(theta_2 + theta_3) would no longer undo it.
/// joints[2] = Joint::revolute("knee", [-1.0, 0.0, 0.0], [2.5, 2.9, -10.0], (-1.0, 1.0)).unwrap();
/// let flipped = Chain::new(joints, leg.home().clone()).unwrap();
/// assert!(matches!(check_virtual_ankle(&flipped), Err(Error::OutOfRange { .. })));
/// ```
pub fn check_virtual_ankle<B: Backend>(chain: &Chain<B>) -> Result<()> {
    let hip = axis(chain, leg::HIP_PITCH)?.w;
    for (j, what) in [
        (
            leg::KNEE,
            "the distance between the knee's unit axis and the hip pitch's",
        ),
        (
            leg::ANKLE_PITCH,
            "the distance between the ankle pitch's unit axis and the hip pitch's",
        ),
    ] {
        let distance = B::norm(&B::sub3(&axis(chain, j)?.w, &hip));
        if distance.is_nan() || distance > crate::validate::default_tolerance() {
            return Err(Error::OutOfRange {
                what,
                value: distance.to_f64_lossless(),
                valid: "0 (one axis direction, as the virtual ankle of thesis eq. [92] needs)",
            });
        }
    }
    Ok(())
}

/// The virtual ankle pitch's target (thesis 4.3, eqs. \[92\]-\[94\]): with the sole kept at
/// its home orientation, the ankle point keeps its home offset from the foot, so a foot
/// target `t` is an ankle target `t + (r_ankle - foot_home)`. Returns the ankle's home point
/// and that target; an error when the chain has no virtual ankle ([`check_virtual_ankle`]),
/// since the offset is kept only by one.
pub fn ankle_target<B: Backend>(chain: &Chain<B>, target: &B::Vec3) -> Result<(B::Vec3, B::Vec3)> {
    check_virtual_ankle(chain)?;
    let ankle = chain.joint(leg::ANKLE_PITCH)?.point.clone();
    let offset = B::sub3(&ankle, chain.home().translation());
    let t = B::add3(target, &offset);
    Ok((ankle, t))
}

/// The passes of the three-joint method's fix-point on the ankle (see
/// [`sagittal_three_joint_fixpoint`]).
pub fn sagittal_three_joint_passes<B: Backend>(
    chain: &Chain<B>,
    target: [B::Scalar; 3],
    options: FixPointOptions<B::Scalar>,
) -> Result<(Vec<TwoJointPass<B>>, IkStatus, B::Vec3)> {
    let t = vec3::<B>(target, "the target")?;
    let (ankle, ankle_target) = ankle_target(chain, &t)?;
    let ankle_home = SE3::from_parts(chain.home().rotation().clone(), ankle.clone());
    let (passes, status) = two_joint_fixpoint(
        chain,
        leg::HIP_PITCH,
        leg::KNEE,
        &ankle_home,
        &ankle,
        &ankle_target,
        options,
    )?;
    Ok((passes, status, ankle_target))
}

/// Hip pitch, knee and the virtual ankle pitch (thesis 4.3, MATLAB `PK1POE3`,
/// eqs. \[92\]-\[100\]): the ankle (4 cm above the sole) is solved as if it were the foot,
/// aimed 4 cm above the target, by the fix-point; then the ankle pitch undoes the other two,
/// `theta_4 = -(theta_2 + theta_3)` (eq. \[92\]), so the sole keeps its orientation and the
/// foot lands on the target.
pub fn sagittal_three_joint_fixpoint<B: Backend>(
    chain: &Chain<B>,
    target: [B::Scalar; 3],
    options: FixPointOptions<B::Scalar>,
    limits: Limits,
) -> Result<IkSolution<B>> {
    let (passes, status, ankle_target) = sagittal_three_joint_passes(chain, target, options)?;
    let last = passes.last().ok_or(Error::WrongCount {
        what: "passes",
        expected: 1,
        got: 0,
    })?;
    let ankle = -(last.theta_a + last.theta_b);
    let q = angles_with(
        chain,
        &[
            (leg::HIP_PITCH, last.theta_a),
            (leg::KNEE, last.theta_b),
            (leg::ANKLE_PITCH, ankle),
        ],
    );
    // The residual per pass is that of the ankle; the foot follows it by the fixed offset.
    let res = residuals(&passes, &ankle_target);
    finish(
        chain,
        q,
        &vec3::<B>(target, "the target")?,
        limits,
        Ending {
            iterations: passes.len(),
            status,
            residuals: res,
            orientation: Some(chain.home().rotation().clone()),
            tolerance: None,
        },
    )
}

/// One position of a walk (thesis section 5).
#[derive(Clone, Debug, PartialEq)]
pub struct WalkStep<B: Backend> {
    /// The solution for this position; its `angles` are the increments from the previous
    /// state (as the thesis prints them, eqs. \[106\]-\[120\]).
    pub solution: IkSolution<B>,
    /// The joint angles after the step (radians).
    pub absolute_angles: Vec<B::Scalar>,
    /// The state the step leaves ("Estado", eq. \[104\]): axis points and foot pose.
    pub state: ChainState<B>,
}

/// A sequence of foot positions solved one after another, each from the state the
/// previous one left (thesis section 5, MATLAB `POE3Iterativo` / `PK1POE3Iterativo`,
/// eqs. \[101\]-\[121\]), with [`sagittal_three_joint_fixpoint`], starting at the home pose.
/// With [`Limits::Respect`], the absolute angles are clamped to the joints' ranges after each step.
pub fn step_sequence<B: Backend>(
    chain: &Chain<B>,
    positions: &[[B::Scalar; 3]],
    options: FixPointOptions<B::Scalar>,
    limits: Limits,
) -> Result<Vec<WalkStep<B>>> {
    let mut q = vec![B::Scalar::zero(); chain.dof()];
    let mut steps = Vec::with_capacity(positions.len());
    for &target in positions {
        let local = chain.rebased(&q)?;
        let mut solution = sagittal_three_joint_fixpoint(&local, target, options, Limits::Ignore)?;
        let mut next: Vec<B::Scalar> = q
            .iter()
            .zip(&solution.angles)
            .map(|(a, d)| *a + *d)
            .collect();
        if limits == Limits::Respect {
            let (clamped_q, clamped) = crate::ik::clamp_to_limits(chain, &next)?;
            next = clamped_q;
            solution.clamped = clamped;
            solution.limits = crate::ik::LimitHandling::ClampedAfter;
        }
        // The limits are of the absolute angles, not of the step's increments.
        (solution.within_limits, solution.limit_violations) = crate::ik::limits_of(chain, &next);
        let state = chain.state(&next)?;
        solution.angles = next.iter().zip(&q).map(|(a, b)| *a - *b).collect();
        solution.end_effector = state.end_effector.clone();
        let t = vec3::<B>(target, "the target")?;
        // The sole keeps the orientation it had at the previous state (the rebased home).
        let (e, o, reached) =
            crate::ik::reaches(&solution.end_effector, &t, Some(local.home().rotation()));
        solution.position_error = e;
        solution.orientation_error = o;
        solution.reached = reached;
        solution.status = crate::ik::final_status(
            solution.status,
            reached,
            solution.iterations,
            &solution.clamped,
        );
        if limits == Limits::Respect && !solution.clamped.is_empty() {
            solution.residuals.push(e);
        }
        steps.push(WalkStep {
            solution,
            absolute_angles: next.clone(),
            state,
        });
        q = next;
    }
    Ok(steps)
}
