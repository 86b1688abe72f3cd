//! # screwkin
//!
//! Screw-theory kinematics: the Lie groups SO(3) and SE(3), twists, and (in later modules)
//! Paden-Kahan subproblems, product-of-exponentials chains and inverse kinematics, every
//! law property-tested.
//!
//! Data flows one way through the modules:
//! [`backend`] (linear algebra) -> [`lie`] and [`twist`] (groups and their algebra) -> ...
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
pub mod ik;
pub mod lie;
pub mod robots;
pub mod subproblems;
#[cfg(feature = "testing")]
pub mod testing;
pub mod twist;
pub mod validate;

pub use error::{Error, Result};

/// The names most programs need.
pub mod prelude {
    #[cfg(feature = "faer")]
    pub use crate::backend::Faer;
    pub use crate::backend::{Backend, Nalgebra, Real};
    pub use crate::error::{Error, Result};
    pub use crate::lie::{
        LieGroup, Mat3, Mat4, Mat6, SO3Tangent, SquareMatrix, TangentVector, SE3, SO3,
    };
    pub use crate::twist::Twist;
}
