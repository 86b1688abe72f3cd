//! The one IK interface: [`IkSolver`], which every general method implements ([`Newton`],
//! [`Dls`], `ClarabelQp` with feature `qp`, and the closed forms of [`super::closed_form`]
//! and [`crate::robonova::closed_form`]), taking a chain, a [`Task`], a seed configuration
//! and [`IkOptions`], and returning the one solution type [`IkSolution`]. The general
//! methods by name are [`super::Method`].

use super::newton::{self, IterationOptions, NewtonStep, DEFAULT_DLS_DAMPING};
use super::task::Task;
use super::{clamp_to_goal, IkSolution, LimitHandling, Limits};
use crate::backend::Backend;
use crate::chain::Chain;
use crate::error::Result;

/// The options every [`IkSolver`] takes: the stopping rule of the iterative methods and what
/// to do with the joint limits. (A method's own parameters, such as the damping of [`Dls`],
/// are fields of the method's value.)
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct IkOptions {
    /// The stopping rule (tolerance, step tolerance, iteration cap); the closed forms do not
    /// iterate and ignore it.
    pub iterations: IterationOptions,
    /// What to do with the chain's joint limits ([`Limits::Ignore`] by default). Whatever
    /// is asked, every answer says whether it is within them.
    pub limits: Limits,
}

impl IkOptions {
    /// Checks a call of an [`IkSolver`]: the seed fits the chain, the task and these
    /// options are valid. The checks every method makes before it solves.
    pub fn check_call<B: Backend<Scalar = f64>>(
        &self,
        chain: &Chain<B>,
        task: &Task<B>,
        seed: &[f64],
    ) -> Result<()> {
        chain.check_configuration(seed)?;
        task.check()?;
        self.iterations.check()
    }

    /// The default options with the limits respected ([`Limits::Respect`]).
    pub fn within_limits() -> Self {
        IkOptions {
            limits: Limits::Respect,
            ..IkOptions::default()
        }
    }
}

/// An IK method: from a seed configuration towards a [`Task`] on any chain, answering with
/// an [`IkSolution`] that forward kinematics and the limits have judged.
///
/// ```
/// use screwkin::prelude::*;
/// // A user's own method, usable wherever the library's are (here: it returns the seed).
/// struct Seed;
/// impl IkSolver<NalgebraF64> for Seed {
///     fn name(&self) -> &'static str {
///         "seed"
///     }
///     fn limit_handling(&self) -> LimitHandling {
///         LimitHandling::Ignored
///     }
///     fn solve(
///         &self,
///         chain: &ChainF64,
///         task: &TaskF64,
///         seed: &[f64],
///         _options: &IkOptions,
///     ) -> screwkin::Result<IkSolutionF64> {
///         task.judge(chain, seed.to_vec(), IkStatus::SinglePass, 1, LimitHandling::Ignored)
///     }
/// }
/// let leg = screwkin::robonova::model::robonova_right_leg::<NalgebraF64>();
/// let home = *leg.home().translation();
/// let s = Seed.solve(&leg, &TaskF64::position([home.x, home.y, home.z]), &[0.0; 5],
///                    &IkOptions::default()).unwrap();
/// assert!(s.reached && s.within_limits);
/// ```
pub trait IkSolver<B: Backend<Scalar = f64>> {
    /// The method's name as the command line and the tables spell it (`"newton"`, `"dls"`,
    /// `"qp"`, ...).
    fn name(&self) -> &'static str;

    /// What the method does with the limits when asked to respect them
    /// ([`Limits::Respect`]): [`LimitHandling::Enforced`] for a method that keeps every
    /// iterate inside them, [`LimitHandling::ClampedAfter`] for one that clamps its answer.
    fn limit_handling(&self) -> LimitHandling;

    /// Solves `task` on `chain` from `seed` (one value per joint). Errors for a bad chain,
    /// task, seed or options (wrong count, not finite, out of range); an answer that misses
    /// is not an error but an [`IkSolution`] whose `reached` is false.
    fn solve(
        &self,
        chain: &Chain<B>,
        task: &Task<B>,
        seed: &[f64],
        options: &IkOptions,
    ) -> Result<IkSolution<B>>;
}

/// Newton-Raphson with the SVD pseudo-inverse and a backtracking line search (Lynch & Park
/// 2017, Sec. 6.2.2, `IKinSpace`; [`super::newton`]). With [`Limits::Respect`] its answer is
/// clamped to the limits after the solve.
///
/// ```
/// use screwkin::prelude::*;
/// let leg = screwkin::robonova::model::robonova_right_leg::<NalgebraF64>();
/// let g = leg.fk_space(&[0.1, -0.4, 0.9, -0.5, 0.2]).unwrap();
/// let task = TaskF64::pose(&g, 1.0);
/// let s = Newton.solve(&leg, &task, &[0.0; 5], &IkOptions::default()).unwrap();
/// assert!(s.reached && s.orientation_error.unwrap() < 1e-9);
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Newton;

impl Newton {
    /// The method's name: `"newton"`.
    pub const NAME: &'static str = "newton";
}

/// Damped least squares, `dq = J^T (J J^T + lambda^2 I)^-1 e` (Wampler 1986; Lynch & Park
/// 2017, Sec. 6.2.2), with the same line search as [`Newton`]; clamped after the solve with
/// [`Limits::Respect`].
///
/// ```
/// use screwkin::prelude::*;
/// let leg = screwkin::robonova::model::robonova_right_leg::<NalgebraF64>();
/// let p = *leg.fk_space(&[0.0, -0.2, 0.5, -0.3, 0.0]).unwrap().translation();
/// let s = Dls::default()
///     .solve(&leg, &TaskF64::position([p.x, p.y, p.z]), &[0.0; 5], &IkOptions::default())
///     .unwrap();
/// assert!(s.reached && s.iterations > 1);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Dls {
    /// The damping `lambda` (model units).
    pub damping: f64,
}

impl Dls {
    /// The method's name: `"dls"`.
    pub const NAME: &'static str = "dls";
}

impl Default for Dls {
    fn default() -> Self {
        Dls {
            damping: DEFAULT_DLS_DAMPING,
        }
    }
}

/// Newton or DLS, clamped after the solve when the limits are to be respected.
fn newton_like<B: Backend<Scalar = f64>>(
    chain: &Chain<B>,
    task: &Task<B>,
    seed: &[f64],
    step: NewtonStep,
    options: &IkOptions,
) -> Result<IkSolution<B>> {
    let s = newton::solve(chain, task, seed, step, options.iterations)?;
    match options.limits {
        Limits::Ignore => Ok(s),
        Limits::Respect => clamp_to_goal(chain, s, task.goal()),
    }
}

impl<B: Backend<Scalar = f64>> IkSolver<B> for Newton {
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
        newton_like(chain, task, seed, NewtonStep::PseudoInverse, options)
    }
}

impl<B: Backend<Scalar = f64>> IkSolver<B> for Dls {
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
        newton_like(chain, task, seed, NewtonStep::Damped(self.damping), options)
    }
}
