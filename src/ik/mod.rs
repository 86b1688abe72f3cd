//! Inverse kinematics on any chain: the one interface ([`IkSolver`], with [`IkOptions`]
//! and a [`task::Task`], returning the one solution type [`IkSolution`]), its general
//! methods ([`Newton`], [`Dls`], [`ClarabelQp`] with feature `qp`), the closed forms of
//! robot families built from the subproblems ([`closed_form`]), and the judgement every
//! answer goes through: forward kinematics of the returned angles decides `reached`, the
//! chain's limits decide `within_limits`. The Robonova's and the thesis's own methods are
//! in [`crate::robonova`].
//!
//! ```
//! use screwkin::prelude::*;
//! // A planar arm of two revolute joints about z, links of 1 m.
//! let arm = ChainF64::new(
//!     vec![
//!         JointF64::revolute("shoulder", [0.0, 0.0, 1.0], [0.0, 0.0, 0.0], (-3.0, 3.0)).unwrap(),
//!         JointF64::revolute("elbow", [0.0, 0.0, 1.0], [1.0, 0.0, 0.0], (-3.0, 3.0)).unwrap(),
//!     ],
//!     SE3F64::from_translation([2.0, 0.0, 0.0]).unwrap(),
//! )
//! .unwrap();
//! let task = TaskF64::position([1.0, 1.0, 0.0]);
//! for method in Method::ALL {
//!     let s = method.solve(&arm, &task, &[0.3, 0.3], &IkOptions::default()).unwrap();
//!     assert!(s.reached, "{}: {:?}", method.name(), s.status);
//! }
//! ```

#[cfg(feature = "parallel")]
pub mod batch;
pub mod closed_form;
mod method;
pub mod newton;
#[cfg(feature = "qp")]
pub mod qp;
pub mod restarts;
pub mod solver;
pub mod task;

pub use method::Method;
pub use newton::IterationOptions;
#[cfg(feature = "qp")]
pub use qp::ClarabelQp;
pub use restarts::RandomRestarts;
pub use solver::{Dls, IkOptions, IkSolver, Newton};
pub use task::Task;

use crate::backend::{Backend, Field, FieldBackend, Real};
use crate::chain::Chain;
use crate::error::Result;
use crate::lie::{LieGroup, SE3, SO3};
use num_traits::Float;

/// A task on f64 with the nalgebra backend, the common case.
pub type TaskF64 = Task<crate::backend::NalgebraF64>;

/// An IK answer on f64 with the nalgebra backend, the common case.
pub type IkSolutionF64 = IkSolution<crate::backend::NalgebraF64>;

/// How an IK method ended. Whether the target was reached is answered by
/// [`IkSolution::reached`] from forward kinematics of the returned angles, and the status of
/// an [`IkSolution`] or a [`StackSolution`] agrees with it where it claims success: `Exact`
/// and `Converged` are reported only with `reached`, a claim that forward kinematics
/// contradicts being [`IkStatus::Missed`] ([`IkStatus::judged`]). The other statuses claim
/// nothing (a single pass can happen to land on the target). A least-squares flag whose
/// answer reaches all the same is reported `Exact` or `Converged` ([`IkStatus::settled`]);
/// when clamping to the limits changes an answer and the clamped angles miss, the status is
/// `Clamped`, whatever the method's was. (The intermediate results of the
/// thesis's fix-point, [`crate::robonova::thesis_ik::two_joint_fixpoint`] and its kin,
/// report the iteration's own ending, `Converged` when it met its tolerance: they have no
/// forward kinematics of a final answer to judge.)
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
    /// The iteration met its stopping tolerance, or its last iterate reaches the task, and
    /// forward kinematics of its answer reaches the target.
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

    /// The status once forward kinematics has judged the answer of a method that took
    /// `iterations`: [`IkStatus::judged`], and a least-squares flag whose answer reaches all
    /// the same (a subproblem's gap above its own tolerance, below the reach tolerance) is
    /// [`IkStatus::Exact`] for one pass, [`IkStatus::Converged`] for an iteration. The rule
    /// of every answer of the library ([`IkSolution::status`]).
    ///
    /// ```
    /// use screwkin::ik::IkStatus;
    /// assert_eq!(IkStatus::LeastSquares.settled(true, 1), IkStatus::Exact);
    /// assert_eq!(IkStatus::LeastSquares.settled(true, 7), IkStatus::Converged);
    /// assert_eq!(IkStatus::LeastSquares.settled(false, 1), IkStatus::LeastSquares);
    /// assert_eq!(IkStatus::Exact.settled(false, 1), IkStatus::Missed);
    /// ```
    pub fn settled(self, reached: bool, iterations: usize) -> Self {
        match self {
            IkStatus::LeastSquares if reached && iterations > 1 => IkStatus::Converged,
            IkStatus::LeastSquares if reached => IkStatus::Exact,
            other => other.judged(reached),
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

/// What an IK call is asked to do with the chain's joint limits: the option of every IK
/// entry point (a named value, not a positional `bool`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "snake_case"))]
pub enum Limits {
    /// Solve as if the joints had no limits; the answer still says whether it is within
    /// them ([`IkSolution::within_limits`]).
    #[default]
    Ignore,
    /// Keep the answer within the limits as the method can: hard constraints inside the
    /// solve where the method has them (the Clarabel QP), otherwise a branch inside the
    /// limits where there is a choice (the closed forms) and a clamp after the solve (as
    /// the thesis does). What was done is reported in [`IkSolution::limits`].
    Respect,
}

/// What a method did with the joint limits, reported in every answer
/// ([`IkSolution::limits`]), so that a method that ignores them says so.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "snake_case"))]
pub enum LimitHandling {
    /// The limits were neither constraints of the solve nor a clamp after it (asked
    /// [`Limits::Ignore`]). A closed form still prefers a branch within them when it has a
    /// choice ([`closed_form::choose_branch`]); whatever it answers,
    /// [`IkSolution::within_limits`] says whether the answer is within them.
    Ignored,
    /// The method's answer was clamped to the limits after it ended (the thesis's
    /// "Restricciones"; a closed form first picks a branch inside them when there is one).
    ClampedAfter,
    /// The limits were hard constraints of the solve: every iterate stayed within them.
    Enforced,
}

impl LimitHandling {
    /// The word used in JSON and tables: `"ignored"`, `"clamped_after"` or `"enforced"`.
    pub fn as_str(&self) -> &'static str {
        match self {
            LimitHandling::Ignored => "ignored",
            LimitHandling::ClampedAfter => "clamped_after",
            LimitHandling::Enforced => "enforced",
        }
    }
}

/// The report of an inner numerical solver that a method calls at each step (the Clarabel
/// QP's conic solver): its status on the last call and its work.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SolverReport {
    /// The inner solver's status on its last call, e.g. Clarabel's `"Solved"` (how the IK
    /// ended is [`IkSolution::status`]).
    pub status: String,
    /// The inner problems solved (one per step, and one per retry after a failed one).
    pub solves: usize,
    /// The inner solver's iterations, summed over those problems (Clarabel's interior-point
    /// iterations).
    pub iterations: usize,
}

/// The answer of every IK method of the library: the one solution type, returned by the
/// [`IkSolver`] interface, the thesis's methods and the closed forms alike. Every field is
/// computed from forward kinematics of the returned `angles` (after clamping, if any) and
/// from the chain's limits, never from the method's own belief. Joints are numbered from 0
/// everywhere (indices into `angles` and [`Chain::joints`]).
///
/// `A` is the angles' storage: a `Vec` (the default), or [`JointValues`] for the entry
/// points that do not touch the heap ([`StackSolution`]).
///
/// ```
/// use screwkin::prelude::*;
/// let leg = screwkin::robonova::model::robonova_right_leg::<Nalgebra<f64>>();
/// // A target the knee reaches bent backwards only: beyond its 30 deg upper limit.
/// let target = *leg.fk_space(&[0.0, -0.3, 0.9, -0.3, 0.0]).unwrap().translation();
/// let task = TaskF64::position([target.x, target.y, target.z]);
/// let free = Dls::default().solve(&leg, &task, &[0.0; 5], &IkOptions::default()).unwrap();
/// // Reached, but not within the limits: the answer says so, and is not `solved`.
/// assert!(free.reached && free.status == IkStatus::Converged);
/// assert_eq!(free.limits, LimitHandling::Ignored);
/// assert!(!free.within_limits && !free.solved());
/// assert_eq!(free.limit_violations, leg.limit_violations(&free.angles).unwrap());
/// // With the limits respected, DLS clamps after the solve and says that it did.
/// let held = Dls::default().solve(&leg, &task, &[0.0; 5], &IkOptions::within_limits());
/// let held = held.unwrap();
/// assert!(held.within_limits && held.limits == LimitHandling::ClampedAfter);
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct IkSolution<B: Backend, A = Vec<<B as FieldBackend>::Scalar>> {
    /// One value per joint (radians for a revolute joint), 0 for the joints the method
    /// leaves alone; for a method run from a configuration `q0`, the increments from it.
    pub angles: A,
    /// The end effector's pose reached with these angles, by forward kinematics (after
    /// clamping, if any): for a leg, the foot.
    pub end_effector: SE3<B>,
    /// The distance from the reached position to the target (model units).
    pub position_error: B::Scalar,
    /// The angle (radians) between the reached and the asked orientation, for the methods
    /// that ask for one (the level sole of `lateral`, the three-joint methods, a pose task);
    /// `None` for position-only methods.
    pub orientation_error: Option<B::Scalar>,
    /// Whether the target was reached: for a task with its own tolerance
    /// ([`task::Task::tolerance`]), every component of the pose error twist within it; else
    /// `position_error` within [`reach_tolerance`] and, if asked, `orientation_error` within
    /// [`REACH_TOLERANCE`]. Says nothing of the limits: see [`IkSolution::within_limits`]
    /// and [`IkSolution::solved`].
    pub reached: bool,
    /// How the method ended.
    pub status: IkStatus,
    /// Iterations used (1 for the non-iterative methods).
    pub iterations: usize,
    /// Whether every returned angle lies within its joint's limits ([`Chain::within_limits`]),
    /// whatever the method did with them.
    pub within_limits: bool,
    /// The joints whose returned angles lie outside their limits, numbered from 0 (empty
    /// exactly when `within_limits`).
    pub limit_violations: JointList,
    /// What the method did with the limits.
    pub limits: LimitHandling,
    /// The joints whose angles were clamped to their limits after the method ended (as the
    /// thesis does), numbered from 0; `reached` and the errors are those after clamping.
    pub clamped: JointList,
    /// The position error after each iteration (one entry for the non-iterative methods;
    /// empty for the entry points that do not touch the heap).
    pub residuals: Vec<B::Scalar>,
    /// The inner solver's report, for the methods that call one at each step (the Clarabel
    /// QP); `None` otherwise.
    pub solver: Option<SolverReport>,
}

/// An [`IkSolution`] with its angles on the stack ([`JointValues`]), returned by the entry
/// points that do not touch the heap (`*_no_heap`): the same type, the same fields, computed
/// the same way; `residuals` is left empty.
pub type StackSolution<B> = IkSolution<B, JointValues<<B as FieldBackend>::Scalar>>;

impl<B: Backend, A> IkSolution<B, A> {
    /// Whether the answer is a success a robot can execute: the target `reached` (by forward
    /// kinematics) and every angle `within_limits`.
    pub fn solved(&self) -> bool {
        self.reached && self.within_limits
    }
}

/// Whether `q` lies within the chain's limits, and the joints outside them (numbered from 0),
/// without allocating (for up to [`MAX_STACK_JOINTS`] joints outside). A configuration that
/// the chain refuses (wrong count, not finite) counts as outside at every joint.
pub(crate) fn limits_of<B: Backend>(chain: &Chain<B>, q: &[B::Scalar]) -> (bool, JointList) {
    if chain.check_configuration(q).is_err() {
        return (false, (0..chain.dof()).collect());
    }
    let outside: JointList = chain
        .joints()
        .iter()
        .zip(q)
        .enumerate()
        .filter(|(_, (j, &x))| x < j.lower || x > j.upper)
        .map(|(i, _)| i)
        .collect();
    (outside.is_empty(), outside)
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

/// What an answer is judged against: the position, the orientation if asked, and when the
/// task counts as reached ([`task::Task::tolerance`]).
pub(crate) struct Goal<'a, B: Backend> {
    pub position: &'a B::Vec3,
    pub orientation: Option<&'a SO3<B>>,
    pub tolerance: Option<f64>,
}

impl<B: Backend> Clone for Goal<'_, B> {
    fn clone(&self) -> Self {
        *self
    }
}

impl<B: Backend> Copy for Goal<'_, B> {}

impl<B: Backend> Goal<'_, B> {
    /// Whether `pose` meets the goal: within `tolerance` on every component of the pose error
    /// twist `[p_d - p; log(R_d R^T)]` when it is set (TRAC-IK's rule), else within the
    /// library's reach tolerance ([`reaches`]).
    pub(crate) fn met_by(&self, pose: &SE3<B>) -> bool {
        match self.tolerance {
            Some(eps) => {
                let eps = B::Scalar::lit(eps);
                let within = |v: [B::Scalar; 3]| v.iter().all(|x| x.abs() <= eps);
                within(B::to_array3(&B::sub3(self.position, pose.translation())))
                    && self.orientation.is_none_or(|r| {
                        within(B::to_array3(&r.compose(&pose.rotation().inverse()).log().0))
                    })
            }
            None => reaches(pose, self.position, self.orientation).2,
        }
    }
}

/// The one judgement of an answer, which every method's answer goes through: forward
/// kinematics' `pose` of `angles` against the goal (the errors, `reached`), the chain's
/// limits (`within_limits`, `limit_violations`), and the final status ([`final_status`]:
/// a claim of success that misses is [`IkStatus::Missed`], a least-squares flag that
/// reaches all the same is exact or converged, a clamp that misses is
/// [`IkStatus::Clamped`]).
#[allow(clippy::too_many_arguments)]
pub(crate) fn judgement<B: Backend, A: AsRef<[B::Scalar]>>(
    chain: &Chain<B>,
    angles: A,
    pose: SE3<B>,
    goal: Goal<'_, B>,
    status: IkStatus,
    iterations: usize,
    limits: LimitHandling,
    clamped: JointList,
    residuals: Vec<B::Scalar>,
) -> IkSolution<B, A> {
    let position_error = position_error(&pose, goal.position);
    let orientation_error = goal
        .orientation
        .map(|r| r.inverse().compose(pose.rotation()).angle());
    let reached = goal.met_by(&pose);
    let (within_limits, limit_violations) = limits_of(chain, angles.as_ref());
    IkSolution {
        status: final_status(status, reached, iterations, &clamped),
        angles,
        end_effector: pose,
        position_error,
        orientation_error,
        reached,
        iterations: iterations.max(1),
        within_limits,
        limit_violations,
        limits,
        clamped,
        residuals,
        solver: None,
    }
}

/// Clamps a solution's angles to the limits after the solve, as the thesis does, and
/// re-evaluates its pose, errors and limits at the clamped angles; the joints clamped are
/// recorded (numbered from 0) and [`IkSolution::limits`] is [`LimitHandling::ClampedAfter`],
/// the other fields kept. Errors when the angles do not fit the chain.
///
/// `orientation` is the orientation the method was asked for (`None` for a position-only
/// method), so that `reached` is judged as the method's was.
pub fn clamp_solution<B: Backend>(
    chain: &Chain<B>,
    solution: IkSolution<B>,
    target: &B::Vec3,
    orientation: Option<&SO3<B>>,
) -> Result<IkSolution<B>> {
    let goal = Goal {
        position: target,
        orientation,
        tolerance: None,
    };
    clamp_to_goal(chain, solution, goal)
}

/// [`clamp_solution`] against a goal.
pub(crate) fn clamp_to_goal<B: Backend>(
    chain: &Chain<B>,
    solution: IkSolution<B>,
    goal: Goal<'_, B>,
) -> Result<IkSolution<B>> {
    let (angles, clamped) = clamp_to_limits(chain, &solution.angles)?;
    let pose = chain.fk_space(&angles)?;
    let mut residuals = solution.residuals;
    if !clamped.is_empty() {
        residuals.push(position_error(&pose, goal.position));
    }
    let judged = judgement(
        chain,
        angles,
        pose,
        goal,
        solution.status,
        solution.iterations,
        LimitHandling::ClampedAfter,
        clamped,
        residuals,
    );
    Ok(IkSolution {
        solver: solution.solver,
        ..judged
    })
}

/// Clamps each value to its joint's limits, as the thesis's "Restricciones" do after the
/// solve; returns the clamped values and the joints clamped (numbered from 0). Errors when
/// `q` does not fit the chain (its count, or a value that is not finite).
///
/// ```
/// use screwkin::prelude::*;
/// let leg = screwkin::robonova::model::robonova_right_leg::<NalgebraF64>();
/// // The knee (joint 2) bent 40 deg forward, beyond its 30 deg limit.
/// let (q, clamped) = screwkin::ik::clamp_to_limits(&leg, &[0.0, 0.0, 0.7, 0.0, 0.0]).unwrap();
/// assert_eq!(clamped, [2]);
/// assert!((q[2] - 30f64.to_radians()).abs() < 1e-15);
/// assert!(screwkin::ik::clamp_to_limits(&leg, &[0.0, f64::NAN, 0.0, 0.0, 0.0]).is_err());
/// ```
pub fn clamp_to_limits<B: Backend>(
    chain: &Chain<B>,
    q: &[B::Scalar],
) -> Result<(Vec<B::Scalar>, JointList)> {
    chain.check_configuration(q)?;
    let mut clamped = JointList::new();
    let out = chain
        .joints()
        .iter()
        .zip(q)
        .enumerate()
        .map(|(i, (j, &x))| {
            let y = x.max(j.lower).min(j.upper);
            if y != x {
                clamped.push(i);
            }
            y
        })
        .collect();
    Ok((out, clamped))
}

/// The status a method reports once forward kinematics has judged its answer. A clamp to
/// the limits that misses is [`IkStatus::Clamped`]. A subproblem's least-squares flag is set
/// when its point misses its circle by more than its own tolerance (1000 eps); a result that
/// reaches the target all the same is exact (one pass) or converged (an iteration). A claim
/// of success that misses is [`IkStatus::Missed`] ([`IkStatus::judged`]). Every other status
/// is kept.
pub(crate) fn final_status(
    status: IkStatus,
    reached: bool,
    iterations: usize,
    clamped: &[usize],
) -> IkStatus {
    if !clamped.is_empty() && !reached {
        return IkStatus::Clamped;
    }
    status.settled(reached, iterations)
}

/// The most joints that [`JointValues`] holds: the IK entry points that do not touch the
/// heap (`*_no_heap`) take chains of at most this many joints (the Robonova leg has 5).
pub const MAX_STACK_JOINTS: usize = 8;

/// A list of joints by index (from 0, in increasing order): the joints outside their limits
/// and the joints clamped of an [`IkSolution`]. Up to [`MAX_STACK_JOINTS`] indices are held
/// inline, so that a stack-held answer ([`StackSolution`]) does not touch the heap; a longer
/// list moves to the heap. It dereferences to a slice of indices and compares with slices,
/// arrays and `Vec`s of them.
///
/// ```
/// use screwkin::ik::JointList;
/// let mut joints = JointList::new();
/// joints.push(1);
/// joints.push(4);
/// assert_eq!(joints, [1, 4]);
/// assert_eq!(joints.as_slice(), &[1, 4]);
/// let many: JointList = (0..20).collect();
/// assert_eq!(many.len(), 20);
/// ```
#[derive(Clone, Default)]
pub struct JointList {
    inline: [usize; MAX_STACK_JOINTS],
    len: usize,
    spilled: Vec<usize>,
}

impl JointList {
    /// The empty list (no allocation).
    pub fn new() -> Self {
        Self::default()
    }

    /// Appends joint `j`.
    pub fn push(&mut self, j: usize) {
        if self.spilled.is_empty() && self.len < MAX_STACK_JOINTS {
            self.inline[self.len] = j;
            self.len += 1;
        } else {
            if self.spilled.is_empty() {
                self.spilled.extend_from_slice(&self.inline[..self.len]);
            }
            self.spilled.push(j);
        }
    }

    /// The indices.
    pub fn as_slice(&self) -> &[usize] {
        if self.spilled.is_empty() {
            &self.inline[..self.len]
        } else {
            &self.spilled
        }
    }

    /// The indices as a `Vec`.
    pub fn to_vec(&self) -> Vec<usize> {
        self.as_slice().to_vec()
    }
}

impl std::ops::Deref for JointList {
    type Target = [usize];
    fn deref(&self) -> &[usize] {
        self.as_slice()
    }
}

impl std::fmt::Debug for JointList {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_list().entries(self.as_slice()).finish()
    }
}

impl PartialEq for JointList {
    fn eq(&self, other: &Self) -> bool {
        self.as_slice() == other.as_slice()
    }
}

impl Eq for JointList {}

impl PartialEq<[usize]> for JointList {
    fn eq(&self, other: &[usize]) -> bool {
        self.as_slice() == other
    }
}

impl<const N: usize> PartialEq<[usize; N]> for JointList {
    fn eq(&self, other: &[usize; N]) -> bool {
        self.as_slice() == other
    }
}

impl PartialEq<Vec<usize>> for JointList {
    fn eq(&self, other: &Vec<usize>) -> bool {
        self.as_slice() == other.as_slice()
    }
}

impl FromIterator<usize> for JointList {
    fn from_iter<I: IntoIterator<Item = usize>>(iter: I) -> Self {
        let mut out = JointList::new();
        for j in iter {
            out.push(j);
        }
        out
    }
}

impl<'a> IntoIterator for &'a JointList {
    type Item = &'a usize;
    type IntoIter = std::slice::Iter<'a, usize>;
    fn into_iter(self) -> Self::IntoIter {
        self.as_slice().iter()
    }
}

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

impl<B: Backend> StackSolution<B> {
    /// Judges the `angles` a position-only method returned: forward kinematics, the position
    /// error, whether `target` is reached, the limits and the final status (as [`finish`]
    /// does, without clamping).
    pub(crate) fn judged(
        chain: &Chain<B>,
        angles: JointValues<B::Scalar>,
        target: &B::Vec3,
        status: IkStatus,
        iterations: usize,
    ) -> Result<Self> {
        let end_effector = chain.fk_space(&angles)?;
        Ok(Self::judged_pose(
            chain,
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
        chain: &Chain<B>,
        angles: JointValues<B::Scalar>,
        end_effector: SE3<B>,
        target: &B::Vec3,
        status: IkStatus,
        iterations: usize,
    ) -> Self {
        let goal = Goal {
            position: target,
            orientation: None,
            tolerance: None,
        };
        judgement(
            chain,
            angles,
            end_effector,
            goal,
            status,
            iterations,
            LimitHandling::Ignored,
            JointList::new(),
            Vec::new(),
        )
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
    /// When the task counts as reached ([`task::Task::tolerance`]; `None`: the library's).
    pub tolerance: Option<f64>,
}

/// Finishes a solution: evaluates the pose reached, its errors, whether it reaches the
/// target and whether it is within the limits; then, with [`Limits::Respect`], clamps to the
/// limits ([`clamp_solution`]).
pub(crate) fn finish<B: Backend>(
    chain: &Chain<B>,
    angles: Vec<B::Scalar>,
    target: &B::Vec3,
    limits: Limits,
    ending: Ending<B>,
) -> Result<IkSolution<B>> {
    let pose = chain.fk_space(&angles)?;
    let goal = Goal {
        position: target,
        orientation: ending.orientation.as_ref(),
        tolerance: ending.tolerance,
    };
    let mut residuals = ending.residuals;
    if residuals.is_empty() {
        residuals.push(position_error(&pose, target));
    }
    let solution = judgement(
        chain,
        angles,
        pose,
        goal,
        ending.status,
        ending.iterations,
        LimitHandling::Ignored,
        JointList::new(),
        residuals,
    );
    match limits {
        Limits::Respect => clamp_to_goal(chain, solution, goal),
        Limits::Ignore => Ok(solution),
    }
}
