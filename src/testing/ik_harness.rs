//! Property tests for inverse kinematics, for the users' own IK functions as for screwkin's:
//! proptest strategies for serial chains (random axes, revolute and prismatic joints, and on
//! request the degenerate geometries that break solvers), joint configurations within the
//! limits, and reachable targets; and a harness that runs any IK function on reachable
//! targets and checks it by forward kinematics: the answer has one finite value per joint,
//! stays within the limits (if asked), and claims to reach only when forward kinematics of
//! its angles does reach. A failure is shrunk by proptest to a minimal chain and target.
//!
//! Any [`crate::ik::IkSolver`] is checked with [`check_solver`]; any other function of a
//! chain and a target with [`check_ik`].
//!
//! ```
//! use screwkin::prelude::*;
//! use screwkin::testing::ik_harness::{check_ik, check_solver, IkAnswer, IkHarness};
//! // A (deliberately poor) IK: one damped-least-squares solve from zero, its claim kept.
//! let my_ik = |chain: &ChainF64, target: [f64; 3]| {
//!     let q0 = vec![0.0; chain.dof()];
//!     match Dls::default().solve(chain, &TaskF64::position(target), &q0, &IkOptions::default()) {
//!         Ok(s) => IkAnswer { angles: s.angles, claims_reached: s.reached },
//!         Err(_) => IkAnswer { angles: q0, claims_reached: false },
//!     }
//! };
//! // Damped least squares knows nothing of joint limits, and the harness says so, with the
//! // smallest chain it could shrink the case to:
//! let harness = IkHarness { cases: 16, ..IkHarness::default() };
//! let failure = check_ik(&harness, my_ik).unwrap_err();
//! assert!(failure.reason.contains("outside their limits"));
//! // Its claims are honest all the same (reaching every target is not required here):
//! check_ik(&IkHarness { require_limits: false, ..harness }, my_ik).unwrap();
//! // Through the IK interface, with the limits respected (clamped after the solve):
//! check_solver(&harness, &Dls::default(), &IkOptions::within_limits()).unwrap();
//! ```

use crate::backend::Nalgebra;
use crate::chain::{Chain, Joint};
use crate::ik::{IkOptions, IkSolver, LimitHandling, Limits, Task};
use crate::lie::SE3;
use proptest::prelude::*;
use proptest::test_runner::{Config, TestCaseError, TestError, TestRunner};

type B = Nalgebra<f64>;

/// What the random chains look like.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ChainOptions {
    /// The fewest joints.
    pub min_joints: usize,
    /// The most joints.
    pub max_joints: usize,
    /// Whether prismatic joints are drawn (one in four) besides revolute ones.
    pub prismatic: bool,
    /// Whether degenerate geometries are drawn (one joint in three): an axis parallel to the
    /// previous joint's, an axis through the previous joint's point, an axis through the
    /// origin, a joint at the home position of the tool.
    pub degenerate: bool,
    /// The largest coordinate of a joint's point (model units).
    pub reach: f64,
}

impl Default for ChainOptions {
    /// One to seven joints, revolute and prismatic, no degenerate geometry, points within 1.
    fn default() -> Self {
        ChainOptions {
            min_joints: 1,
            max_joints: 7,
            prismatic: true,
            degenerate: false,
            reach: 1.0,
        }
    }
}

/// One joint of a random chain, before it is built: what proptest shrinks.
#[derive(Clone, Debug, PartialEq)]
pub struct JointSpec {
    /// Revolute (`true`) or prismatic.
    pub revolute: bool,
    /// The unit axis (direction of motion for a prismatic joint).
    pub axis: [f64; 3],
    /// A point on the axis.
    pub point: [f64; 3],
    /// The limits (radians, or length units).
    pub limits: (f64, f64),
    /// Which degenerate geometry to impose, if any.
    pub degenerate: Degeneracy,
}

/// A degenerate geometry imposed on a random joint ([`ChainOptions::degenerate`]): the
/// special cases that break solvers.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Degeneracy {
    /// None: the joint as drawn.
    None,
    /// The axis parallel to the previous joint's.
    ParallelToPrevious,
    /// The axis through the previous joint's point.
    ThroughPreviousPoint,
    /// The axis through the origin.
    ThroughOrigin,
}

fn unit(v: [f64; 3]) -> [f64; 3] {
    let n = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
    if n < 1e-3 {
        [0.0, 0.0, 1.0]
    } else {
        v.map(|x| x / n)
    }
}

/// A strategy for one joint's specification.
pub fn joint_spec(options: ChainOptions) -> impl Strategy<Value = JointSpec> {
    let r = options.reach;
    (
        prop::bool::weighted(if options.prismatic { 0.75 } else { 1.0 }),
        [-1.0..1.0f64, -1.0..1.0f64, -1.0..1.0f64],
        [-r..r, -r..r, -r..r],
        (0.2..3.0f64, 0.2..3.0f64),
        if options.degenerate {
            prop_oneof![
                9 => Just(Degeneracy::None),
                1 => Just(Degeneracy::ParallelToPrevious),
                1 => Just(Degeneracy::ThroughPreviousPoint),
                1 => Just(Degeneracy::ThroughOrigin),
            ]
            .boxed()
        } else {
            Just(Degeneracy::None).boxed()
        },
    )
        .prop_map(|(revolute, axis, point, (lo, hi), degenerate)| JointSpec {
            revolute,
            axis: unit(axis),
            point,
            limits: (-lo, hi),
            degenerate,
        })
}

/// Builds the chain of these specifications (base to tip), the tool at `tool` with the
/// identity rotation. Errors only if a specification is invalid (it never is when it comes
/// from [`joint_spec`]).
pub fn build_chain(specs: &[JointSpec], tool: [f64; 3]) -> crate::Result<Chain<B>> {
    let mut joints: Vec<Joint<B>> = Vec::new();
    let mut previous: Option<&JointSpec> = None;
    let mut built: Vec<JointSpec> = Vec::new();
    for (i, s) in specs.iter().enumerate() {
        let mut s = s.clone();
        if let Some(p) = previous {
            match s.degenerate {
                Degeneracy::ParallelToPrevious => s.axis = p.axis,
                Degeneracy::ThroughPreviousPoint => s.point = p.point,
                Degeneracy::None | Degeneracy::ThroughOrigin => {}
            }
        }
        if s.degenerate == Degeneracy::ThroughOrigin {
            s.point = [0.0; 3];
        }
        let name = format!("joint {i}");
        joints.push(if s.revolute {
            Joint::revolute(&name, s.axis, s.point, s.limits)?
        } else {
            Joint::prismatic(&name, s.axis, s.point, s.limits)?
        });
        built.push(s);
        previous = built.last();
    }
    Chain::new(joints, SE3::from_translation(tool)?)
}

/// A strategy for serial chains on the nalgebra backend (`f64`), tool at a random point.
/// Shrinks towards fewer joints and simpler geometry.
pub fn serial_chain(options: ChainOptions) -> impl Strategy<Value = Chain<B>> {
    chain_case(options).prop_map(|(specs, tool)| build_chain(&specs, tool).expect("valid specs"))
}

/// The specifications behind [`serial_chain`], with the tool point.
pub fn chain_case(options: ChainOptions) -> impl Strategy<Value = (Vec<JointSpec>, [f64; 3])> {
    let r = options.reach;
    (
        prop::collection::vec(joint_spec(options), options.min_joints..=options.max_joints),
        [-r..r, -r..r, -r..r],
    )
}

/// A strategy for joint values within the chain's limits.
pub fn configuration_within_limits(chain: &Chain<B>) -> impl Strategy<Value = Vec<f64>> {
    let ranges: Vec<_> = chain.joints().iter().map(|j| j.lower..=j.upper).collect();
    ranges
}

/// A strategy for reachable targets: a configuration within the limits and the tool position
/// forward kinematics gives for it.
pub fn reachable_target(chain: &Chain<B>) -> impl Strategy<Value = (Vec<f64>, [f64; 3])> {
    let chain = chain.clone();
    configuration_within_limits(&chain).prop_map(move |q| {
        let g = chain
            .fk_space(&q)
            .expect("values within the limits are in the domain");
        let t = g.translation();
        (q, [t.x, t.y, t.z])
    })
}

/// What an IK function under test answers: its joint values and whether it claims to have
/// reached the target.
#[derive(Clone, Debug, PartialEq)]
pub struct IkAnswer {
    /// One value per joint (radians, or length units for prismatic joints).
    pub angles: Vec<f64>,
    /// Whether the function says it reached the target.
    pub claims_reached: bool,
}

/// What [`check_ik`] checks, and on how many cases.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct IkHarness {
    /// Random (chain, target) cases.
    pub cases: u32,
    /// The chains.
    pub chains: ChainOptions,
    /// The position tolerance of "reached" (model units, times `max(1, |target|)`).
    pub tolerance: f64,
    /// Require every answer within the chain's limits.
    pub require_limits: bool,
    /// Require every (reachable) target to be reached, not only honesty.
    pub require_reach: bool,
    /// The seed of the random cases (the same seed, the same cases).
    pub seed: u64,
}

impl Default for IkHarness {
    /// 64 cases, default chains, tolerance 1e-9, limits required, reaching not required.
    fn default() -> Self {
        IkHarness {
            cases: 64,
            chains: ChainOptions::default(),
            tolerance: 1e-9,
            require_limits: true,
            require_reach: false,
            seed: 2013,
        }
    }
}

/// A failing case, shrunk: the chain, the target, the answer and what was wrong.
#[derive(Clone, Debug)]
pub struct IkFailure {
    /// The (shrunk) chain.
    pub chain: Chain<B>,
    /// The target the IK was given.
    pub target: [f64; 3],
    /// A configuration that reaches it (within the limits).
    pub witness: Vec<f64>,
    /// What the IK answered.
    pub answer: IkAnswer,
    /// What was wrong.
    pub reason: String,
}

impl std::fmt::Display for IkFailure {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "{} (chain of {} joints, target {:?}, reachable by {:?}; answer {:?})",
            self.reason,
            self.chain.dof(),
            self.target,
            self.witness,
            self.answer
        )
    }
}

impl std::error::Error for IkFailure {}

/// What is wrong with an answer, if anything.
fn judge(h: &IkHarness, chain: &Chain<B>, target: [f64; 3], answer: &IkAnswer) -> Option<String> {
    if answer.angles.len() != chain.dof() {
        return Some(format!(
            "{} values for a chain of {} joints",
            answer.angles.len(),
            chain.dof()
        ));
    }
    if answer.angles.iter().any(|x| !x.is_finite()) {
        return Some("a non-finite joint value".into());
    }
    let pose = match chain.fk_space(&answer.angles) {
        Ok(g) => g,
        Err(e) => return Some(format!("forward kinematics refused the answer: {e}")),
    };
    let t = nalgebra::Vector3::from(target);
    let error = (pose.translation() - t).norm();
    let reached = error <= h.tolerance * t.norm().max(1.0);
    if h.require_limits {
        match chain.limit_violations(&answer.angles) {
            Ok(v) if !v.is_empty() => {
                return Some(format!("joints {v:?} (from 0) outside their limits"))
            }
            Err(e) => return Some(e.to_string()),
            _ => {}
        }
    }
    if answer.claims_reached && !reached {
        return Some(format!(
            "claims to reach but forward kinematics misses by {error:e}"
        ));
    }
    if h.require_reach && !reached {
        return Some(format!("misses a reachable target by {error:e}"));
    }
    None
}

/// Runs `ik` on `h.cases` random chains and reachable targets and checks every answer
/// ([module docs](self)); on a failure, proptest shrinks the case (fewer joints, simpler
/// geometry, a simpler configuration) and the minimal failing case is returned.
pub fn check_ik<F>(h: &IkHarness, ik: F) -> Result<(), Box<IkFailure>>
where
    F: Fn(&Chain<B>, [f64; 3]) -> IkAnswer,
{
    run(h, |chain, target| (ik(chain, target), None))
}

/// [`check_ik`] with an extra reason to fail a case, from the function under test's side
/// (an error of the solver, fields that forward kinematics or the limits contradict).
fn run<F>(h: &IkHarness, ik: F) -> Result<(), Box<IkFailure>>
where
    F: Fn(&Chain<B>, [f64; 3]) -> (IkAnswer, Option<String>),
{
    let mut runner = TestRunner::new_with_rng(
        Config {
            cases: h.cases,
            failure_persistence: None,
            max_shrink_iters: 4096,
            ..Config::default()
        },
        proptest::test_runner::TestRng::from_seed(
            proptest::test_runner::RngAlgorithm::ChaCha,
            &seed_bytes(h.seed),
        ),
    );
    let strategy = chain_case(h.chains).prop_flat_map(|(specs, tool)| {
        let chain = build_chain(&specs, tool).expect("valid specs");
        let limits: Vec<_> = chain.joints().iter().map(|j| j.lower..=j.upper).collect();
        (Just(specs), Just(tool), limits)
    });
    let result = runner.run(&strategy, |(specs, tool, q)| {
        let chain = build_chain(&specs, tool).expect("valid specs");
        let g = chain.fk_space(&q).expect("in the domain");
        let target = [g.translation().x, g.translation().y, g.translation().z];
        let (answer, extra) = ik(&chain, target);
        match extra.or_else(|| judge(h, &chain, target, &answer)) {
            None => Ok(()),
            Some(reason) => Err(TestCaseError::fail(reason)),
        }
    });
    match result {
        Ok(()) => Ok(()),
        Err(TestError::Fail(reason, (specs, tool, q))) => {
            let chain = build_chain(&specs, tool).expect("valid specs");
            let g = chain.fk_space(&q).expect("in the domain");
            let target = [g.translation().x, g.translation().y, g.translation().z];
            let (answer, _) = ik(&chain, target);
            Err(Box::new(IkFailure {
                chain,
                target,
                witness: q,
                answer,
                reason: reason.to_string(),
            }))
        }
        Err(TestError::Abort(reason)) => Err(Box::new(IkFailure {
            chain: Chain::new(Vec::new(), SE3::identity()).expect("the empty chain"),
            target: [0.0; 3],
            witness: Vec::new(),
            answer: IkAnswer {
                angles: Vec::new(),
                claims_reached: false,
            },
            reason: format!("the harness aborted: {reason}"),
        })),
    }
}

/// [`check_ik`] for a method of the IK interface: `solver` from the seed of zeros (clamped
/// into the limits) with `options`, on every case. Beyond [`check_ik`]'s checks of the
/// angles and of `reached`, the answer's own fields must agree with forward kinematics and
/// the chain: `within_limits` and `limit_violations` with the chain's limits at the returned
/// angles, a status that claims success only with `reached`, and `limits` never `ignored`
/// when the limits were to be respected. An error of the solver on a case (a valid chain, a
/// reachable target, a valid seed) is a failure too.
///
/// [`IkHarness::default`] requires answers within the limits: check a method with
/// [`IkOptions::within_limits`], or set `require_limits: false` to check a method that
/// ignores them for honesty alone.
pub fn check_solver<S: IkSolver<B> + ?Sized>(
    h: &IkHarness,
    solver: &S,
    options: &IkOptions,
) -> Result<(), Box<IkFailure>> {
    run(h, |chain, target| {
        let seed: Vec<f64> = chain
            .joints()
            .iter()
            .map(|j| 0.0f64.clamp(j.lower, j.upper))
            .collect();
        match solver.solve(chain, &Task::position(target), &seed, options) {
            Ok(s) => {
                let mut wrong = Vec::new();
                match chain.limit_violations(&s.angles) {
                    Ok(outside) => {
                        if s.limit_violations != outside {
                            wrong.push(format!(
                                "says joints {:?} are outside their limits, the chain says {outside:?}",
                                s.limit_violations
                            ));
                        }
                        if s.within_limits != outside.is_empty() {
                            wrong.push(format!("says within_limits {}", s.within_limits));
                        }
                    }
                    Err(e) => wrong.push(format!("angles the chain refuses: {e}")),
                }
                if s.status.claims_success() && !s.reached {
                    wrong.push(format!("status {} without reaching", s.status.as_str()));
                }
                if options.limits == Limits::Respect && s.limits == LimitHandling::Ignored {
                    wrong.push("asked to respect the limits, says it ignored them".into());
                }
                let extra = (!wrong.is_empty()).then(|| wrong.join("; "));
                let answer = IkAnswer {
                    angles: s.angles,
                    claims_reached: s.reached,
                };
                (answer, extra)
            }
            Err(e) => (
                IkAnswer {
                    angles: seed,
                    claims_reached: false,
                },
                Some(format!("the solver failed on a valid case: {e}")),
            ),
        }
    })
}

fn seed_bytes(seed: u64) -> [u8; 32] {
    let mut b = [0u8; 32];
    for (i, chunk) in b.chunks_mut(8).enumerate() {
        chunk.copy_from_slice(&(seed.wrapping_add(i as u64)).to_le_bytes());
    }
    b
}
