//! The general IK methods by name ([`Method`]): the one dispatch of the command line
//! (`--method`), the comparison and the benches, through the one interface
//! ([`IkSolver`]).

#[cfg(feature = "qp")]
use super::qp::ClarabelQp;
use super::restarts::RandomRestarts;
use super::solver::{Dls, IkOptions, IkSolver, Newton};
use super::task::Task;
use super::{IkSolution, LimitHandling};
use crate::backend::Backend;
use crate::chain::Chain;
use crate::error::{Error, Result};

/// The general IK methods by name, with their default parameters: the one dispatch of the
/// command line (`--method`), the comparison and the benches.
///
/// ```
/// use screwkin::ik::Method;
/// let m: Method = "dls".parse().unwrap();
/// assert_eq!(m, Method::Dls);
/// assert_eq!(m.name(), "dls");
/// assert!("simplex".parse::<Method>().is_err());
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Method {
    /// [`Newton`].
    Newton,
    /// [`Dls`] with its default damping.
    Dls,
    /// [`ClarabelQp`](super::ClarabelQp) with its default parameters.
    #[cfg(feature = "qp")]
    Qp,
    /// [`RandomRestarts`] with its default parameters (TRAC-IK's 5 ms budget).
    Restarts,
}

impl Method {
    /// Every general method, in the order of the tables.
    #[cfg(feature = "qp")]
    pub const ALL: &'static [Method] = &[Method::Newton, Method::Dls, Method::Qp, Method::Restarts];
    /// Every general method, in the order of the tables.
    #[cfg(not(feature = "qp"))]
    pub const ALL: &'static [Method] = &[Method::Newton, Method::Dls, Method::Restarts];

    /// The method's name (`"newton"`, `"dls"`, `"qp"`, `"restarts"`): its solver's
    /// ([`IkSolver::name`]).
    pub fn name(&self) -> &'static str {
        match self {
            Method::Newton => Newton::NAME,
            Method::Dls => Dls::NAME,
            #[cfg(feature = "qp")]
            Method::Qp => ClarabelQp::NAME,
            Method::Restarts => RandomRestarts::NAME,
        }
    }

    /// What the method does, in one line (for help texts and tables).
    pub fn description(&self) -> &'static str {
        match self {
            Method::Newton => "Newton-Raphson with the SVD pseudo-inverse and a line search",
            Method::Dls => "damped least squares with a line search",
            #[cfg(feature = "qp")]
            Method::Qp => "sequential QP on Clarabel, the limits as hard constraints with --limits",
            Method::Restarts => {
                "Newton steps projected into the limits, restarted from random configurations"
            }
        }
    }

    /// The method as a solver value with its default parameters.
    pub fn solver<B: Backend<Scalar = f64>>(&self) -> Box<dyn IkSolver<B>> {
        match self {
            Method::Newton => Box::new(Newton),
            Method::Dls => Box::new(Dls::default()),
            #[cfg(feature = "qp")]
            Method::Qp => Box::new(ClarabelQp::default()),
            Method::Restarts => Box::new(RandomRestarts::default()),
        }
    }
}

impl std::fmt::Display for Method {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

impl std::str::FromStr for Method {
    type Err = Error;
    fn from_str(s: &str) -> Result<Self> {
        Method::ALL
            .iter()
            .find(|m| m.name() == s)
            .copied()
            .ok_or(Error::UnknownName {
                what: "IK method",
                name: s.to_string(),
                valid: Method::ALL
                    .iter()
                    .map(|m| m.name())
                    .collect::<Vec<_>>()
                    .join(", "),
            })
    }
}

impl<B: Backend<Scalar = f64>> IkSolver<B> for Method {
    fn name(&self) -> &'static str {
        Method::name(self)
    }
    fn limit_handling(&self) -> LimitHandling {
        self.solver::<B>().limit_handling()
    }
    fn solve(
        &self,
        chain: &Chain<B>,
        task: &Task<B>,
        seed: &[f64],
        options: &IkOptions,
    ) -> Result<IkSolution<B>> {
        self.solver::<B>().solve(chain, task, seed, options)
    }
}
