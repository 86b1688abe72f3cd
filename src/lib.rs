//! # screwkin
//!
//! Screw-theory kinematics: the Lie groups SO(3) and SE(3), twists, Paden-Kahan
//! subproblems, product-of-exponentials chains and inverse kinematics, every law
//! property-tested.
//!
//! Data flows one way through the modules; each uses only those before it (checked by
//! `tests/architecture.rs`):
//!
//! 1. [`error`] (the one error type) and [`backend`] (3-vectors, 3x3 and 4x4 matrices, the
//!    scalar trait; `dense` for the Jacobian methods' solves);
//! 2. [`validate`] (finite values, unit axes, tolerances: every input is checked here);
//! 3. [`lie`]: the series coefficients (a leaf), the matrix types, the [`lie::LieGroup`]
//!    trait, SO(3) with its tangent, the twist (the tangent of SE(3)), SE(3), and the
//!    conversions to nalgebra's types;
//! 4. [`twist`]: the screws of joints (revolute \[15\], prismatic), their exponential \[7\]
//!    and logarithm \[8\];
//! 5. [`subproblems`]: Paden-Kahan 1 to 3;
//! 6. [`chain`]: serial chains by the product of exponentials \[12\];
//! 7. [`robots`]: the Robonova-I legs;
//! 8. [`ik`]: the result type, the task, the thesis's methods, the closed form, Newton and
//!    damped least squares, the QP baseline (feature `qp`);
//! 9. `testing` (feature `testing`): the law suite and strategies, for users' own checks.
//!
//! The experiments, the figures and the `screwkin` command line are a separate crate
//! (`experiments/`), downstream of all of these.
//!
//! Units: lengths in the model's unit, angles in radians.
//!
//! ```
//! use screwkin::prelude::*;
//! type B = Nalgebra<f64>;
//! let knee = Twist::<B>::revolute([1.0, 0.0, 0.0], [2.5, 2.9, -10.0]).unwrap();
//! let g = knee.exp(0.3);
//! let (xi, theta) = Twist::log(&g);
//! assert!((theta - 0.3).abs() < 1e-15);
//! assert!(xi.max_abs_diff(&knee) < 1e-14);
//! ```

#![deny(missing_docs)]

pub mod backend;
pub mod chain;
pub mod error;
pub mod gait;
pub mod ik;
pub mod lie;
pub mod robots;
pub mod subproblems;
#[cfg(feature = "testing")]
pub mod testing;
pub mod twist;
#[cfg(feature = "urdf")]
pub mod urdf;
pub mod validate;

pub use error::{Error, Result};

/// The names most programs need.
pub mod prelude {
    #[cfg(feature = "faer")]
    pub use crate::backend::Faer;
    pub use crate::backend::{Backend, Field, FieldBackend, Nalgebra, Real};
    pub use crate::error::{Error, Result};
    pub use crate::lie::{
        LieGroup, Mat3, Mat4, Mat6, SO3Tangent, SquareMatrix, TangentVector, SE3, SO3,
    };
    pub use crate::twist::Twist;
}
