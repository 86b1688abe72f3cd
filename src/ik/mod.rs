//! Inverse kinematics. [`thesis`]: the thesis's algorithms (Paden-Kahan subproblem 1 inside
//! the product of exponentials, with virtual joints and the recursive orientation
//! fix-point), reproduced as they are described.

#[cfg(feature = "parallel")]
pub mod batch;
pub mod closed_form;
pub mod newton;
#[cfg(feature = "qp")]
pub mod qp;
pub mod task;
pub mod thesis;

use crate::backend::{Backend, Field, Real};
use crate::chain::Chain;
use crate::error::Result;
use crate::lie::{SE3, SO3};
use num_traits::Float;

/// How an IK method ended. Whether the target was reached is answered by
/// [`IkSolution::reached`] from forward kinematics of the returned angles, and the status of
/// an [`IkSolution`] or a [`StackSolution`] agrees with it where it claims success: `Exact`
/// and `Converged` are reported only with `reached`, a claim that forward kinematics
/// contradicts being [`IkStatus::Missed`] ([`IkStatus::judged`]). The other statuses claim
/// nothing (a single pass can happen to land on the target). `Missed` and `LeastSquares`
/// describe the method's answer: when clamping to the limits changes it and the clamped
/// angles happen to reach, they are kept, beside `reached`; when the clamped angles miss,
/// the status is `Clamped`, whatever the method's was. (The intermediate results of the
/// thesis's fix-point, [`thesis::two_joint_fixpoint`] and its kin, report the iteration's own
/// ending, `Converged` when it met its tolerance: they have no forward kinematics of a final
/// answer to judge.)
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "snake_case"))]
pub enum IkStatus {
    /// A closed form or a subproblem whose solution meets the target exactly (to rounding),
    /// as forward kinematics confirms.
    Exact,
    /// No angles meet the target: the method's subproblems returned their least-squares
    /// answer (the closest reachable point; PK1's and PK3's flag carried through), and for an
    /// iterative method the iteration settled there. Reported only for a result that does
    /// not reach the target (a flag set by a gap below [`reach_tolerance`] counts as exact).
    LeastSquares,
    /// The iteration met its stopping tolerance, and forward kinematics of its answer
    /// reaches the target.
    Converged,
    /// The iteration stopped at its cap before meeting its tolerance.
    MaxIterations,
    /// The iteration stopped making progress before meeting its tolerance: its error did
    /// not improve for [`STALL_WINDOW`] iterations, or its step fell below the step
    /// tolerance.
    Stalled,
    /// One pass of a method that is exact only at a fix-point (the thesis's non-recursive
    /// sagittal method, 4.2.3): the pass ran to its end and claims nothing; a reachable
    /// target is in general missed ([`IkSolution::reached`] says whether).
    SinglePass,
    /// The method's answer was clamped to the joint limits after it ended (as the thesis
    /// does, `limits`), and misses the target there. (A clamp that still reaches the target
    /// keeps the method's status.)
    Clamped,
    /// The method would have said `Exact` or `Converged` (each of its subproblems was exact,
    /// or its iteration met its tolerance), but forward kinematics of its answer misses the
    /// target: the chain breaks an assumption of the method (a foot off the axis its
    /// subproblems take it on, say), or a subproblem's own tolerance (1000 eps of its
    /// vectors' sizes) let through a gap above [`reach_tolerance`]. Never a success
    /// ([`IkStatus::judged`]).
    Missed,
}

impl IkStatus {
    /// The word used in JSON and tables: `"exact"`, `"least_squares"`, `"converged"`,
    /// `"max_iterations"`, `"stalled"`, `"single_pass"`, `"clamped"` or `"missed"`.
    pub fn as_str(&self) -> &'static str {
        match self {
            IkStatus::Exact => "exact",
            IkStatus::LeastSquares => "least_squares",
            IkStatus::Converged => "converged",
            IkStatus::MaxIterations => "max_iterations",
            IkStatus::Stalled => "stalled",
            IkStatus::SinglePass => "single_pass",
            IkStatus::Clamped => "clamped",
            IkStatus::Missed => "missed",
        }
    }

    /// Every status, in the order of the documentation.
    pub const ALL: [IkStatus; 8] = [
        IkStatus::Exact,
        IkStatus::LeastSquares,
        IkStatus::Converged,
        IkStatus::MaxIterations,
        IkStatus::Stalled,
        IkStatus::SinglePass,
        IkStatus::Clamped,
        IkStatus::Missed,
    ];

    /// Whether the status claims that the target was met (`exact` or `converged`).
    pub fn claims_success(&self) -> bool {
        matches!(self, IkStatus::Exact | IkStatus::Converged)
    }

    /// The status once forward kinematics has judged the answer: a claim of success
    /// (`Exact`, `Converged`) that does not reach the target is [`IkStatus::Missed`]; every
    /// other status is kept. So a miss is never reported as a success, whatever the method
    /// believed.
    ///
    /// ```
    /// use screwkin::ik::IkStatus;
    /// assert_eq!(IkStatus::Exact.judged(false), IkStatus::Missed);
    /// assert_eq!(IkStatus::Converged.judged(true), IkStatus::Converged);
    /// assert_eq!(IkStatus::LeastSquares.judged(false), IkStatus::LeastSquares);
    /// ```
    pub fn judged(self, reached: bool) -> Self {
        if self.claims_success() && !reached {
            IkStatus::Missed
        } else {
            self
        }
    }

    /// The status after clamping to the limits: [`IkStatus::Clamped`] when joints were
    /// clamped and the result misses the target, the status [`IkStatus::judged`] otherwise.
    pub fn after_clamping(self, clamped: &[usize], reached: bool) -> Self {
        if !clamped.is_empty() && !reached {
            IkStatus::Clamped
        } else {
            self.judged(reached)
        }
    }
}

/// The iterations without improvement after which an iterative method reports
/// [`IkStatus::Stalled`].
pub const STALL_WINDOW: usize = 10;

/// The relative tolerance of [`IkSolution::reached`]: the position error must be at most
/// `REACH_TOLERANCE * max(1, |target|)` (model units) and, where an orientation is asked
/// for, the orientation error at most `REACH_TOLERANCE` radians. For `f32`, `1000 eps`
/// where that is larger.
pub const REACH_TOLERANCE: f64 = 1e-9;

/// The position tolerance of [`IkSolution::reached`] for a target at distance `scale` from
/// the origin (see [`REACH_TOLERANCE`]).
pub fn reach_tolerance<T: Real>(scale: T) -> T {
    let relative = T::lit(REACH_TOLERANCE).max(T::lit(1000.0) * T::EPSILON);
    relative * scale.max(T::one())
}

/// The result of an IK method for a chain. Every field is computed from forward kinematics
/// of the returned `angles` (after clamping, if asked), never from the method's own belief.
#[derive(Clone, Debug, PartialEq)]
pub struct IkSolution<B: Backend> {
    /// One value per joint (radians), 0 for the joints the method leaves alone; for a
    /// method run from a configuration `q0`, the increments from it.
    pub angles: Vec<B::Scalar>,
    /// The end effector's pose reached with these angles, by forward kinematics (after
    /// clamping, if asked): for a leg, the foot.
    pub end_effector: SE3<B>,
    /// The distance from the reached position to the target (model units).
    pub position_error: B::Scalar,
    /// The angle (radians) between the reached and the asked orientation, for the methods
    /// that ask for one (the level sole of `lateral`, the three-joint methods, the task of
    /// the numerical methods); `None` for position-only methods.
    pub orientation_error: Option<B::Scalar>,
    /// Whether the target was reached: `position_error` within [`reach_tolerance`] and, if
    /// asked, `orientation_error` within [`REACH_TOLERANCE`].
    pub reached: bool,
    /// How the method ended.
    pub status: IkStatus,
    /// Iterations used (1 for the non-iterative methods).
    pub iterations: usize,
    /// The joints whose angles were clamped to their limits after the method ended (as the
    /// thesis does), numbered from 1; `reached` and the errors are those after clamping.
    pub clamped: Vec<usize>,
    /// The position error after each iteration (one entry for the non-iterative methods).
    pub residuals: Vec<B::Scalar>,
}

/// Whether a pose reaches `target` (and `orientation`, if asked) within the tolerances of
/// [`IkSolution::reached`]; returns the position error, the orientation error and the
/// verdict.
pub fn reaches<B: Backend>(
    pose: &SE3<B>,
    target: &B::Vec3,
    orientation: Option<&SO3<B>>,
) -> (B::Scalar, Option<B::Scalar>, bool) {
    let e = position_error(pose, target);
    let o = orientation.map(|r| r.inverse().compose(pose.rotation()).angle());
    let tol = reach_tolerance(B::norm(target));
    let rot_tol = B::Scalar::lit(REACH_TOLERANCE).max(B::Scalar::lit(1000.0) * B::Scalar::EPSILON);
    let reached = e <= tol && o.is_none_or(|o| o <= rot_tol);
    (e, o, reached)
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
///
/// `orientation` is the orientation the method was asked for (`None` for a position-only
/// method), so that `reached` is judged as the method's was.
pub fn clamp_solution<B: Backend>(
    chain: &Chain<B>,
    solution: IkSolution<B>,
    target: &B::Vec3,
    orientation: Option<&SO3<B>>,
) -> Result<IkSolution<B>> {
    let (angles, clamped) = clamp_to_limits(chain, &solution.angles);
    let end_effector = chain.fk_space(&angles)?;
    let (position_error, orientation_error, reached) = reaches(&end_effector, target, orientation);
    let mut residuals = solution.residuals;
    if !clamped.is_empty() {
        residuals.push(position_error);
    }
    let status = solution.status.after_clamping(&clamped, reached);
    Ok(IkSolution {
        angles,
        end_effector,
        position_error,
        orientation_error,
        reached,
        status,
        clamped,
        residuals,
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

/// The status a method reports once forward kinematics has judged its answer. A subproblem's
/// least-squares flag is set when its point misses its circle by more than its own tolerance
/// (1000 eps); a result that reaches the target within `reach_tolerance` all the same is
/// exact (one pass) or converged (an iteration). A claim of success that misses is
/// [`IkStatus::Missed`] ([`IkStatus::judged`]). Every other status is kept.
fn final_status(status: IkStatus, reached: bool, iterations: usize) -> IkStatus {
    match status {
        IkStatus::LeastSquares if reached && iterations > 1 => IkStatus::Converged,
        IkStatus::LeastSquares if reached => IkStatus::Exact,
        other => other.judged(reached),
    }
}

/// The most joints that [`JointValues`] holds: the IK entry points that do not touch the
/// heap (`*_no_heap`) take chains of at most this many joints (the Robonova leg has 5).
pub const MAX_STACK_JOINTS: usize = 8;

/// One value per joint of a chain (radians for a revolute joint), on the stack: at most
/// [`MAX_STACK_JOINTS`] of them. It dereferences to the slice of its values, so that
/// [`Chain::fk_space`] and the other slice-taking functions take it as it is.
///
/// ```
/// use screwkin::ik::JointValues;
/// let mut q = JointValues::<f64>::zeros(5).unwrap();
/// q[2] = 0.5;
/// assert_eq!(q.as_slice(), &[0.0, 0.0, 0.5, 0.0, 0.0]);
/// assert!(JointValues::<f64>::zeros(9).is_err());
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct JointValues<T> {
    values: [T; MAX_STACK_JOINTS],
    len: usize,
}

impl<T: Field> JointValues<T> {
    /// `len` zeros; an error when `len` exceeds [`MAX_STACK_JOINTS`].
    pub fn zeros(len: usize) -> Result<Self> {
        if len > MAX_STACK_JOINTS {
            return Err(crate::error::Error::OutOfRange {
                what: "the number of joints of a stack-held configuration",
                value: len as f64,
                valid: "at most screwkin::ik::MAX_STACK_JOINTS",
            });
        }
        Ok(JointValues {
            values: [T::zero(); MAX_STACK_JOINTS],
            len,
        })
    }

    /// The values, one per joint.
    pub fn as_slice(&self) -> &[T] {
        &self.values[..self.len]
    }

    /// The values, one per joint, to change in place.
    pub fn as_mut_slice(&mut self) -> &mut [T] {
        &mut self.values[..self.len]
    }
}

impl<T> std::ops::Deref for JointValues<T> {
    type Target = [T];
    fn deref(&self) -> &[T] {
        &self.values[..self.len]
    }
}

impl<T> std::ops::DerefMut for JointValues<T> {
    fn deref_mut(&mut self) -> &mut [T] {
        &mut self.values[..self.len]
    }
}

impl<T> AsRef<[T]> for JointValues<T> {
    fn as_ref(&self) -> &[T] {
        &self.values[..self.len]
    }
}

/// An IK result that does not touch the heap: the fields of [`IkSolution`] that a single
/// solve needs, with the angles in [`JointValues`]. As there, every field is computed from
/// forward kinematics of the returned `angles`, never from the method's own belief. Returned
/// by the `*_no_heap` entry points ([`closed_form::sagittal_two_joint_no_heap`],
/// [`thesis::sagittal_two_joint_fixpoint_no_heap`]), which do not clamp to the limits; their
/// results equal the corresponding [`IkSolution`]'s fields (tests/no_heap_ik.rs).
#[derive(Clone, Debug, PartialEq)]
pub struct StackSolution<B: Backend> {
    /// One value per joint (radians), 0 for the joints the method leaves alone.
    pub angles: JointValues<B::Scalar>,
    /// The end effector's pose reached with these angles, by forward kinematics.
    pub end_effector: SE3<B>,
    /// The distance from the reached position to the target (model units).
    pub position_error: B::Scalar,
    /// Whether the target was reached: `position_error` within [`reach_tolerance`].
    pub reached: bool,
    /// How the method ended.
    pub status: IkStatus,
    /// Iterations used (1 for the non-iterative methods).
    pub iterations: usize,
}

impl<B: Backend> StackSolution<B> {
    /// Judges the `angles` a position-only method returned: forward kinematics, the position
    /// error, whether `target` is reached and the final status (as [`finish`] does, without
    /// clamping).
    pub(crate) fn judged(
        chain: &Chain<B>,
        angles: JointValues<B::Scalar>,
        target: &B::Vec3,
        status: IkStatus,
        iterations: usize,
    ) -> Result<Self> {
        let end_effector = chain.fk_space(&angles)?;
        Ok(Self::judged_pose(
            angles,
            end_effector,
            target,
            status,
            iterations,
        ))
    }

    /// [`StackSolution::judged`] with `end_effector` the forward kinematics of `angles`,
    /// already computed.
    pub(crate) fn judged_pose(
        angles: JointValues<B::Scalar>,
        end_effector: SE3<B>,
        target: &B::Vec3,
        status: IkStatus,
        iterations: usize,
    ) -> Self {
        let (position_error, _, reached) = reaches(&end_effector, target, None);
        StackSolution {
            angles,
            end_effector,
            position_error,
            reached,
            status: final_status(status, reached, iterations),
            iterations: iterations.max(1),
        }
    }
}

/// How a method ended, for [`finish`].
pub(crate) struct Ending<B: Backend> {
    /// Iterations used.
    pub iterations: usize,
    /// The status.
    pub status: IkStatus,
    /// The position error per iteration (empty: one entry is added).
    pub residuals: Vec<B::Scalar>,
    /// The orientation asked for, if any.
    pub orientation: Option<SO3<B>>,
}

/// Finishes a solution: evaluates the pose reached, its errors, and whether it reaches the
/// target; then, if asked, clamps to the limits ([`clamp_solution`]).
pub(crate) fn finish<B: Backend>(
    chain: &Chain<B>,
    angles: Vec<B::Scalar>,
    target: &B::Vec3,
    limits: bool,
    ending: Ending<B>,
) -> Result<IkSolution<B>> {
    let end_effector = chain.fk_space(&angles)?;
    let orientation = ending.orientation.as_ref();
    let (position_error, orientation_error, reached) = reaches(&end_effector, target, orientation);
    let mut residuals = ending.residuals;
    if residuals.is_empty() {
        residuals.push(position_error);
    }
    let status = final_status(ending.status, reached, ending.iterations);
    let solution = IkSolution {
        angles,
        end_effector,
        position_error,
        orientation_error,
        reached,
        status,
        iterations: ending.iterations.max(1),
        clamped: Vec::new(),
        residuals,
    };
    if limits {
        clamp_solution(chain, solution, target, orientation)
    } else {
        Ok(solution)
    }
}
