//! The generic Lie-group law suite and its proptest strategies (feature `testing`).
//!
//! Written once, generic over the group, the backend and the scalar, the way Sophus's
//! `LieGroupTests<G>` is. screwkin runs it for SO(3) and SE(3) on both backends in `f64` and
//! `f32`; a user checks a group or backend of their own with one call:
//!
//! ```
//! use screwkin::prelude::*;
//! use screwkin::testing::{check_laws, LawConfig};
//! check_laws::<SO3<Nalgebra<f64>>>(&LawConfig { cases: 8, ..LawConfig::default() }).unwrap();
//! ```
//!
//! A group takes part by implementing [`TestableGroup`] (and [`crate::lie::RandomGroup`]):
//! strategies for its elements and tangents, a tangent at a given rotation angle, and the
//! angles at which its formulas switch branch (`examples/law_suite.rs` is a whole program;
//! [`proptest`] is re-exported here, so that its strategies are the suite's version). The edge cases are listed explicitly ([`edge_angles`]) and always run
//! before the random cases: `theta = 0`, `1e-12`, each branch threshold and one ulp either
//! side of it, just below pi (`pi - 1e-9`, four ulps of pi in f32) and `pi`.

pub mod allocations;
pub mod ik_harness;
pub mod laws;
pub mod strategies;

pub use laws::{check_laws, LawConfig, LawFailure, CENTRAL_DIFFERENCE_LAWS, LAWS};
pub use strategies::TestableGroup;

/// The proptest crate the strategies are built with, re-exported so that a user's
/// strategies (for [`TestableGroup`]) are of the same version.
pub use proptest;

use crate::backend::Field;
use crate::backend::Real;
use num_traits::{Float, FloatConst, Zero};

/// The tangent angles every law is checked at, whatever the random cases: 0, 1e-12, each
/// branch threshold of `G` and one ulp either side, just below pi (`pi - 1e-9`, or four ulps
/// of pi where 1e-9 is below the spacing: f32) and `pi`.
pub fn edge_angles<G: TestableGroup>() -> Vec<G::Scalar> {
    let mut angles = vec![G::Scalar::zero(), G::Scalar::lit(1e-12)];
    for t in G::branch_thresholds() {
        angles.extend([t.next_down_ulp(), t, t.next_up_ulp()]);
    }
    let pi = G::Scalar::PI();
    // Just below pi: 1e-9 in f64; in f32, where pi - 1e-9 rounds to pi, four ulps of pi.
    let below = G::Scalar::lit(1e-9).max(G::Scalar::lit(4.0) * G::Scalar::EPSILON * pi);
    angles.extend([pi - below, pi]);
    angles
}
