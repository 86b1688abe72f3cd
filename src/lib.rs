//! # screwkin
//!
//! Screw-theory kinematics: the Lie groups SO(3) and SE(3), twists, Paden-Kahan
//! subproblems, product-of-exponentials chains and inverse kinematics, every law
//! property-tested.
//!
//! Data flows one way through the modules; each uses only those before it (checked by
//! `tests/architecture.rs`). The generic core:
//!
//! 1. [`error`] (the one error type) and [`backend`] (3-vectors, 3x3 and 4x4 matrices, the
//!    scalar traits; nalgebra by default, faer, plain arrays over dual and exact numbers);
//! 2. [`validate`] (finite values, unit axes, tolerances: every input is checked here);
//! 3. [`lie`]: the series coefficients (a leaf), the matrix types, the [`lie::LieGroup`]
//!    trait, SO(3) with its tangent, the twist (the tangent of SE(3)), SE(3), and the
//!    conversions to nalgebra's types;
//! 4. [`twist`]: the screws of joints (revolute \[15\], prismatic), their exponential \[7\]
//!    (prepared once per joint, `src/twist/exp.rs`) and logarithm \[8\];
//! 5. [`subproblems`]: Paden-Kahan 1 to 3, each with its least-squares flag;
//! 6. [`chain`]: serial chains by the product of exponentials \[12\], their Jacobians and
//!    limits; `urdf` (feature `urdf`): chains from URDF files;
//! 7. [`ik`]: the one IK interface ([`ik::IkSolver`], [`ik::IkOptions`], [`ik::Task`], the one
//!    answer [`ik::IkSolution`]), Newton, DLS, the Clarabel QP (feature `qp`), closed forms
//!    of robot families, batches (feature `parallel`);
//! 8. `testing` (feature `testing`): the law suite, the IK harness and proptest strategies,
//!    for users' own checks.
//!
//! Beside it, downstream of all of it, [`robonova`]: the Robonova-I leg of the thesis, the
//! thesis's own IK algorithms, the leg's closed forms and a walking gait. The experiments,
//! figures and the `screwkin` command line are a separate crate (`experiments/`).
//!
//! Units: lengths in the model's unit (cm for the Robonova, m for a URDF), angles in
//! radians; joints numbered from 0; the SE(3) tangent ordered `[v; w]`. The common case is
//! spelled without a backend parameter: [`prelude`] brings f64 names such as
//! [`lie::SE3F64`], [`chain::ChainF64`] and [`ik::TaskF64`].
//!
//! ```
//! use screwkin::prelude::*;
//! let knee = TwistF64::revolute([1.0, 0.0, 0.0], [2.5, 2.9, -10.0]).unwrap();
//! let g = knee.exp(0.3);
//! let (xi, theta) = TwistF64::log(&g);
//! assert!((theta - 0.3).abs() < 1e-15);
//! assert!(xi.max_abs_diff(&knee) < 1e-14);
//! ```

#![deny(missing_docs)]
#![cfg_attr(docsrs, feature(doc_cfg))]

pub mod backend;
pub mod chain;
pub mod error;
pub mod ik;
#[cfg(feature = "internals")]
pub mod internals;
pub mod lie;
pub mod robonova;
pub mod subproblems;
#[cfg(feature = "testing")]
pub mod testing;
pub mod twist;
#[cfg(feature = "urdf")]
pub mod urdf;
pub mod validate;

pub use error::{Error, Result};

/// The nalgebra crate the default backend is built on, re-exported so that a program uses
/// the same version as the library (its vectors are the points and translations of
/// `Nalgebra` chains).
pub use nalgebra;
/// The rand crate that seeded sampling takes its generators from (feature `rand`),
/// re-exported so that a program uses the same version.
#[cfg(feature = "rand")]
pub use rand;

/// The names most programs need: the groups and their traits, chains and joints, the IK
/// interface with its methods, options, task and answer, and the f64 names of all of them
/// (so that a program never spells a backend parameter unless it wants another backend or
/// scalar).
///
/// ```
/// use screwkin::prelude::*;
/// let g = SE3F64::exp(&TwistF64::from_vw_array([0.1, 0.2, 0.3, 0.0, 0.0, 0.5]));
/// assert!((g.log().to_vw_array()[5] - 0.5).abs() < 1e-15);
/// ```
pub mod prelude {
    #[cfg(feature = "faer")]
    pub use crate::backend::Faer;
    pub use crate::backend::{Backend, Field, FieldBackend, Nalgebra, NalgebraF64, Real};
    pub use crate::chain::{Chain, ChainF64, Joint, JointF64, JointKind};
    pub use crate::error::Error;
    #[cfg(feature = "qp")]
    pub use crate::ik::ClarabelQp;
    pub use crate::ik::{
        Dls, IkOptions, IkSolution, IkSolutionF64, IkSolver, IkStatus, IterationOptions,
        LimitHandling, Limits, Method, Newton, Task, TaskF64,
    };
    #[cfg(feature = "rand")]
    pub use crate::lie::RandomGroup;
    pub use crate::lie::{
        LieGroup, Mat3, Mat4, Mat6, SO3Tangent, SO3TangentF64, SquareMatrix, TangentVector,
        TwistF64, SE3, SE3F64, SO3, SO3F64,
    };
    pub use crate::twist::Twist;
}
