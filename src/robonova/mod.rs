//! The Robonova-I humanoid and the 2013 thesis whose tables this library reproduces: its
//! leg model ([`model`]), the thesis's own IK algorithms as it describes them
//! ([`thesis_ik`]: PK1 inside the product of exponentials, virtual joints, the recursive
//! orientation fix-point), the leg's closed forms built from the subproblems
//! ([`closed_form`]: every branch), and a walking cycle of both legs ([`gait`]). Everything
//! here assumes the Robonova's joint layout (hip roll, hip pitch, knee, ankle pitch, ankle
//! roll); the generic core ([`crate::chain`], [`crate::ik`]) does not depend on it.
//!
//! Lengths in cm, angles in radians; joints numbered from 0 ([`model::leg`]).
//!
//! ```
//! use screwkin::prelude::*;
//! use screwkin::robonova::{closed_form, model::robonova_right_leg};
//! let leg = robonova_right_leg::<NalgebraF64>();
//! let target = *leg.fk_space(&[0.0, -0.4, 0.8, 0.0, 0.0]).unwrap().translation();
//! // Hip pitch and knee in closed form: both branches (knee forward and backward), exact.
//! let branches = closed_form::sagittal_two_joint(&leg, [target.x, target.y, target.z]).unwrap();
//! assert_eq!(branches.len(), 2);
//! assert!(branches.iter().all(|(_, exact)| *exact));
//! ```

pub mod closed_form;
pub mod gait;
pub mod model;
pub mod thesis_ik;
