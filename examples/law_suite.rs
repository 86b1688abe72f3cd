//! The generic law suite on your own group (`screwkin::testing`, as Sophus runs its templated
//! tests on every group): a user's rotation group kept as a unit quaternion, with its own
//! compose, inverse, action, exp and log (nalgebra's), and the Jacobians taken from
//! screwkin's SO(3). The suite checks every law (associativity, inverses, exp of log, the
//! adjoint, the Jacobians against central differences, continuity at the branch thresholds,
//! ...) on random and edge cases, and names the first law that fails.
//!
//!     cargo run --example law_suite
//!
//! (As a program of your own, with `screwkin = { ..., features = ["testing"] }`: proptest,
//! nalgebra and rand are re-exported by screwkin, so it needs no other dependency.)
//!
//! A second group, the same but with a log that forgets to double the quaternion's half
//! angle, fails: the suite says which law and on which element.

use screwkin::lie::{LieGroup, Mat3, SO3Tangent};
use screwkin::prelude::*;
use screwkin::testing::proptest::strategy::{BoxedStrategy, Strategy};
use screwkin::testing::{check_laws, LawConfig, TestableGroup};
use std::marker::PhantomData;

type V = screwkin::nalgebra::Vector3<f64>;
type Q = screwkin::nalgebra::UnitQuaternion<f64>;

/// The log to use: the right one, or one with a planted bug.
trait Log: Clone + std::fmt::Debug + Send + Sync + 'static {
    const NAME: &'static str;
    fn log(q: &Q) -> V;
}

#[derive(Clone, Debug)]
struct Right;
impl Log for Right {
    const NAME: &'static str = "quaternion SO(3)";
    fn log(q: &Q) -> V {
        q.scaled_axis()
    }
}

#[derive(Clone, Debug)]
struct HalfAngle;
impl Log for HalfAngle {
    const NAME: &'static str = "quaternion SO(3) with a half-angle log";
    fn log(q: &Q) -> V {
        q.scaled_axis() * 0.5
    }
}

/// A rotation as a unit quaternion.
#[derive(Clone, Debug)]
struct Quat<L: Log>(Q, PhantomData<L>);

impl<L: Log> Quat<L> {
    fn new(q: Q) -> Self {
        Quat(q, PhantomData)
    }
    /// A rotation of screwkin's SO(3) as a quaternion, for the strategies.
    fn from_so3(r: &SO3F64) -> Self {
        Self::new(r.to_unit_quaternion())
    }
}

impl<L: Log> LieGroup for Quat<L> {
    type Scalar = f64;
    type Tangent = SO3TangentF64;
    type Jacobian = Mat3<NalgebraF64>;
    type Matrix = Mat3<NalgebraF64>;
    type Point = V;
    const NAME: &'static str = L::NAME;

    fn identity() -> Self {
        Self::new(Q::identity())
    }
    fn compose(&self, other: &Self) -> Self {
        Self::new(self.0 * other.0)
    }
    fn inverse(&self) -> Self {
        Self::new(self.0.inverse())
    }
    fn act(&self, p: &V) -> V {
        self.0 * p
    }
    fn exp(tau: &SO3TangentF64) -> Self {
        Self::new(Q::from_scaled_axis(tau.0))
    }
    fn log(&self) -> SO3TangentF64 {
        SO3Tangent(L::log(&self.0))
    }
    fn hat(tau: &SO3TangentF64) -> Self::Matrix {
        SO3F64::hat(tau)
    }
    fn vee(m: &Self::Matrix) -> SO3TangentF64 {
        SO3F64::vee(m)
    }
    fn to_matrix(&self) -> Self::Matrix {
        Mat3(*self.0.to_rotation_matrix().matrix())
    }
    fn adjoint(&self) -> Self::Jacobian {
        self.to_matrix()
    }
    fn small_adjoint(tau: &SO3TangentF64) -> Self::Jacobian {
        SO3F64::small_adjoint(tau)
    }
    fn right_jacobian(tau: &SO3TangentF64) -> Self::Jacobian {
        SO3F64::right_jacobian(tau)
    }
    fn right_jacobian_inverse(tau: &SO3TangentF64) -> Self::Jacobian {
        SO3F64::right_jacobian_inverse(tau)
    }
}

impl<L: Log> RandomGroup for Quat<L> {
    fn random<G: screwkin::rand::Rng + ?Sized>(rng: &mut G) -> Self {
        Self::from_so3(&SO3F64::random(rng))
    }
}

impl<L: Log> TestableGroup for Quat<L> {
    fn element_strategy() -> BoxedStrategy<Self> {
        SO3F64::element_strategy()
            .prop_map(|r| Self::from_so3(&r))
            .boxed()
    }
    fn tangent_strategy(max_angle: f64) -> BoxedStrategy<SO3TangentF64> {
        SO3F64::tangent_strategy(max_angle)
    }
    fn tangent_at_angle(angle: f64, direction: [f64; 3], extra: [f64; 3]) -> SO3TangentF64 {
        SO3F64::tangent_at_angle(angle, direction, extra)
    }
    fn branch_thresholds() -> Vec<f64> {
        SO3F64::branch_thresholds()
    }
    fn representation_error(&self) -> f64 {
        (self.0.norm() - 1.0).abs()
    }
    fn point_coords(p: &V) -> [f64; 3] {
        [p.x, p.y, p.z]
    }
    fn point_from(c: [f64; 3]) -> V {
        V::new(c[0], c[1], c[2])
    }
}

fn main() {
    let config = LawConfig {
        cases: 32,
        ..LawConfig::default()
    };
    // Exits non-zero when a verdict is not the expected one (CI runs this example).
    if let Err(failure) = check_laws::<Quat<Right>>(&config) {
        eprintln!("{}: {failure}", Right::NAME);
        std::process::exit(1);
    }
    println!("{}: every law holds", Right::NAME);
    match check_laws::<Quat<HalfAngle>>(&config) {
        Ok(()) => {
            eprintln!("{}: every law holds: the bug was missed", HalfAngle::NAME);
            std::process::exit(1);
        }
        Err(failure) => println!("{}: caught: {failure}", HalfAngle::NAME),
    }
}
