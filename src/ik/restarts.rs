//! A general IK method that a user can pick without knowing the robot: Newton-Raphson steps
//! projected into the joint limits, restarted from seeded random configurations within the
//! limits whenever a solve ends without meeting the task, until one does or a time budget
//! (or a count of restarts) runs out. The first answer that meets the task within the
//! limits wins. This is the strategy of TRAC-IK's joint-limited KDL solver with random
//! restarts (Beeson & Ames 2015), run on one thread.

use super::newton::{solve_projected, NewtonStep};
use super::solver::{IkOptions, IkSolver};
use super::task::Task;
use super::{IkSolution, LimitHandling, Limits};
use crate::backend::Backend;
use crate::chain::{Chain, JointKind};
use crate::error::{Error, Result};
use std::time::{Duration, Instant};

/// Projected Newton-Raphson with random restarts ([module docs](self)): a local solve from
/// the seed, then from random configurations uniform within the limits (a joint whose
/// range is wider than a turn is drawn over one turn about 0, inside its limits), each
/// local solve capped by the options' iteration cap, until an answer meets the task
/// ([`Task::met_by`]) within the limits, `timeout` has passed (checked between solves) or
/// `max_restarts` restarts were made. The random configurations come from `seed` alone, so
/// that the same call makes the same restarts (how many fit in the time budget depends on
/// the machine). With [`Limits::Ignore`] the iterates are not projected and an answer
/// outside the limits may win. The answer's `iterations` are those of every local solve,
/// its `residuals` those of the answer's own.
///
/// ```
/// use screwkin::ik::RandomRestarts;
/// use screwkin::prelude::*;
/// let arm = ChainF64::from_urdf_file("examples/robots/arm6.urdf", "base", "tool").unwrap();
/// let q = [0.5, -0.8, 1.2, 0.4, -0.9, 0.3];
/// let task = TaskF64::pose(&arm.fk_space(&q).unwrap(), 1.0).with_tolerance(1e-5);
/// let s = RandomRestarts::default()
///     .solve(&arm, &task, &[0.0; 6], &IkOptions::within_limits())
///     .unwrap();
/// assert!(s.solved() && s.limits == LimitHandling::Enforced);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RandomRestarts {
    /// The time budget of the whole solve (checked between local solves).
    pub timeout: Duration,
    /// The most restarts after the first solve.
    pub max_restarts: usize,
    /// The seed of the random restarts.
    pub seed: u64,
    /// The damping of the local steps (0: the pseudo-inverse, Newton-Raphson; above 0,
    /// damped least squares), in the chain's length unit.
    pub damping: f64,
}

impl RandomRestarts {
    /// The method's name: `"restarts"`.
    pub const NAME: &'static str = "restarts";
}

impl Default for RandomRestarts {
    /// TRAC-IK's default budget of 5 ms, up to 1000 restarts, seed 0, Newton steps.
    fn default() -> Self {
        RandomRestarts {
            timeout: Duration::from_millis(5),
            max_restarts: 1000,
            seed: 0,
            damping: 0.0,
        }
    }
}

/// SplitMix64 (Steele, Lea & Flood 2014): a small generator of the library's own, so that the
/// restarts (and a benchmark's targets) are the same from one build to the next whatever
/// crate versions are in it.
///
/// ```
/// use screwkin::ik::restarts::SplitMix64;
/// let (mut a, mut b) = (SplitMix64::new(7), SplitMix64::new(7));
/// let x = a.next_f64();
/// assert!((0.0..1.0).contains(&x) && x == b.next_f64());
/// ```
#[derive(Clone, Debug)]
pub struct SplitMix64(u64);

impl SplitMix64 {
    /// The generator of this seed.
    pub fn new(seed: u64) -> Self {
        SplitMix64(seed)
    }

    /// The next number, uniform in `[0, 1)` (53 random bits).
    pub fn next_f64(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^= z >> 31;
        // The top 53 bits: uniform in [0, 1).
        (z >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// A configuration uniform within the chain's limits: the restarts' and the IK benchmark's
/// draws (TRAC-IK's protocol draws its targets so). A revolute joint whose range is wider
/// than a turn is drawn over one turn inside it, centred as near 0 as the limits allow (its
/// angles a turn apart are the same pose); a prismatic joint over its whole range.
///
/// ```
/// use screwkin::ik::restarts::{random_configuration, SplitMix64};
/// use screwkin::prelude::*;
/// let wheel = JointF64::revolute("wheel", [0.0, 0.0, 1.0], [0.0; 3], (0.0, 10.0)).unwrap();
/// let chain = ChainF64::new(vec![wheel], SE3F64::identity()).unwrap();
/// let mut rng = SplitMix64::new(1);
/// let draws: Vec<f64> = (0..1000).map(|_| random_configuration(&chain, &mut rng)[0]).collect();
/// // One turn inside [0, 10]: [0, 2 pi], both halves drawn.
/// assert!(draws.iter().all(|&x| (0.0..=std::f64::consts::TAU).contains(&x)));
/// assert!(draws.iter().any(|&x| x > 4.0) && draws.iter().any(|&x| x < 2.0));
/// ```
pub fn random_configuration<B: Backend<Scalar = f64>>(
    chain: &Chain<B>,
    rng: &mut SplitMix64,
) -> Vec<f64> {
    use std::f64::consts::PI;
    chain
        .joints()
        .iter()
        .map(|j| {
            let (lo, hi) = if j.kind == JointKind::Revolute && j.upper - j.lower > 2.0 * PI {
                let centre = 0.0f64.clamp(j.lower + PI, j.upper - PI);
                (centre - PI, centre + PI)
            } else {
                (j.lower, j.upper)
            };
            (lo + (hi - lo) * rng.next_f64()).clamp(j.lower, j.upper)
        })
        .collect()
}

impl<B: Backend<Scalar = f64>> IkSolver<B> for RandomRestarts {
    fn name(&self) -> &'static str {
        Self::NAME
    }
    fn limit_handling(&self) -> LimitHandling {
        LimitHandling::Enforced
    }
    fn solve(
        &self,
        chain: &Chain<B>,
        task: &Task<B>,
        seed: &[f64],
        options: &IkOptions,
    ) -> Result<IkSolution<B>> {
        if !(self.damping.is_finite() && self.damping >= 0.0) {
            return Err(Error::OutOfRange {
                what: "the damping",
                value: self.damping,
                valid: "a finite number >= 0",
            });
        }
        options.check_call(chain, task, seed)?;
        let start = Instant::now();
        let step = if self.damping == 0.0 {
            NewtonStep::PseudoInverse
        } else {
            NewtonStep::Damped(self.damping)
        };
        let project = options.limits == Limits::Respect;
        let mut rng = SplitMix64::new(self.seed);
        let mut q0 = seed.to_vec();
        let mut best: Option<IkSolution<B>> = None;
        let mut failure = None;
        let mut iterations = 0;
        let error = |s: &IkSolution<B>| s.position_error + s.orientation_error.unwrap_or(0.0);
        for attempt in 0..=self.max_restarts {
            // A local solve whose linear algebra fails is a failed attempt: restart.
            let wins = match solve_projected(chain, task, &q0, step, options.iterations, project) {
                Ok(s) => {
                    iterations += s.iterations;
                    let wins = s.reached && (s.within_limits || !project);
                    if wins || best.as_ref().is_none_or(|b| error(&s) < error(b)) {
                        best = Some(s);
                    }
                    wins
                }
                Err(e @ Error::SolverFailed { .. }) => {
                    failure = Some(e);
                    false
                }
                Err(e) => return Err(e),
            };
            if wins || attempt == self.max_restarts || start.elapsed() >= self.timeout {
                break;
            }
            q0 = random_configuration(chain, &mut rng);
        }
        let Some(mut s) = best else {
            return Err(failure.unwrap_or(Error::SolverFailed {
                status: "no local solve ran".into(),
            }));
        };
        s.iterations = iterations;
        s.limits = if project {
            LimitHandling::Enforced
        } else {
            LimitHandling::Ignored
        };
        Ok(s)
    }
}
