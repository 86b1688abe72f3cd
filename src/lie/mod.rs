//! Matrix Lie groups: the rotation group SO(3) and the rigid-motion group SE(3), behind one
//! [`LieGroup`] trait.
//!
//! Group and tangent are separate types (as in manif): [`SO3`] with [`SO3Tangent`] (a
//! rotation vector `phi = theta w`), and [`SE3`] with [`Twist`] (the thesis's
//! `xi = (v, w)`, eq. \[2\]). Every formula is written once against the linear-algebra
//! [`crate::backend::Backend`] trait, so `SO3<Nalgebra<f64>>`, `SO3<Faer<f32>>` and so on are
//! all the same code.
//!
//! The conventions are those of Solà, Deray & Atchuthan (2018), "A micro Lie theory for state
//! estimation in robotics" (cited as Solà + equation number):
//! right plus `X ⊕ τ = X exp(τ)`, right minus `Y ⊖ X = log(X⁻¹ Y)`, right Jacobian
//! `exp(τ + δ) ≈ exp(τ) exp(J_r(τ) δ)`, left Jacobian `exp(τ + δ) ≈ exp(J_l(τ) δ) exp(τ)`,
//! adjoint `X exp(τ) X⁻¹ = exp(Ad(X) τ)`.

pub mod coefficients;
pub mod convert;
pub mod matrix;
pub mod se3;
pub mod se3_tangent;
pub mod so3;

pub use matrix::{Mat3, Mat4, Mat6, SquareMatrix, TangentVector};
pub use se3::SE3;
pub use se3_tangent::Twist;
pub use so3::{SO3Tangent, SO3};

/// SO(3) on f64 with the nalgebra backend, the common case (sophus-rs's `Rotation3F64`).
pub type SO3F64 = SO3<crate::backend::NalgebraF64>;
/// The SO(3) tangent (a rotation vector) on f64 with the nalgebra backend.
pub type SO3TangentF64 = SO3Tangent<crate::backend::NalgebraF64>;
/// SE(3) on f64 with the nalgebra backend (sophus-rs's `Isometry3F64`).
pub type SE3F64 = SE3<crate::backend::NalgebraF64>;
/// A twist, the SE(3) tangent `[v; w]`, on f64 with the nalgebra backend.
pub type TwistF64 = Twist<crate::backend::NalgebraF64>;

use crate::backend::Real;
use num_traits::One;
use std::fmt::Debug;

/// A matrix Lie group acting on points of 3-space, with its tangent space in coordinates.
///
/// Implemented by [`SO3`] and [`SE3`]; a user's own group implements it to be checked by the
/// generic law suite (`screwkin::testing::laws`, feature `testing`;
/// `examples/law_suite.rs`).
///
/// ```
/// use screwkin::prelude::*;
/// // exp and log (Solà eqs. 69, 70 for SO(3); 172, 173 for SE(3)).
/// let tau = TwistF64::from_vw_array([0.1, -0.2, 0.3, 0.4, 0.0, -0.5]);
/// let x = SE3F64::exp(&tau);
/// assert!(x.log().max_abs_diff(&tau) < 1e-15);
/// // Right plus and minus: Y = X ⊕ d, Y ⊖ X = d (Solà eqs. 25, 26).
/// let d = TwistF64::from_vw_array([0.01, 0.0, 0.02, 0.0, 0.03, 0.0]);
/// let y = x.plus(&d);
/// assert!(y.minus(&x).max_abs_diff(&d) < 1e-15);
/// // The adjoint: X exp(d) X⁻¹ = exp(Ad(X) d) (Solà eq. 29).
/// let lhs = x.compose(&SE3F64::exp(&d)).compose(&x.inverse());
/// let rhs = SE3F64::exp(&x.adjoint().apply(&d));
/// assert!(lhs.max_abs_diff(&rhs) < 1e-15);
/// ```
pub trait LieGroup: Clone + Debug + Send + Sync + Sized {
    /// The scalar type.
    type Scalar: Real;
    /// The tangent space (Lie algebra) in coordinates.
    type Tangent: TangentVector<Scalar = Self::Scalar>;
    /// Linear maps of the tangent space: adjoints and Jacobians.
    type Jacobian: SquareMatrix<Scalar = Self::Scalar>;
    /// The matrix representation of group elements and of the algebra (3x3 for SO(3), 4x4
    /// homogeneous for SE(3)).
    type Matrix: SquareMatrix<Scalar = Self::Scalar>;
    /// A point of 3-space the group acts on.
    type Point: Clone + Debug;

    /// A short name for reports, for example `"SO(3)"`.
    const NAME: &'static str;

    /// The identity element.
    fn identity() -> Self;
    /// The group product `self other`.
    fn compose(&self, other: &Self) -> Self;
    /// The inverse element.
    fn inverse(&self) -> Self;
    /// The action on a point, `self · p`.
    fn act(&self, p: &Self::Point) -> Self::Point;
    /// The exponential map from tangent coordinates to the group.
    fn exp(tau: &Self::Tangent) -> Self;
    /// The logarithm, the inverse of [`LieGroup::exp`] on its principal branch (rotation
    /// angle in `[0, pi]`).
    fn log(&self) -> Self::Tangent;
    /// The algebra element `tau^` as a matrix.
    fn hat(tau: &Self::Tangent) -> Self::Matrix;
    /// The coordinates of an algebra matrix (the inverse of [`LieGroup::hat`]; the entries
    /// that an algebra element has fixed are not read).
    fn vee(m: &Self::Matrix) -> Self::Tangent;
    /// The element as a matrix.
    fn to_matrix(&self) -> Self::Matrix;
    /// The adjoint `Ad(X)`, with `X exp(tau) X⁻¹ = exp(Ad(X) tau)`.
    fn adjoint(&self) -> Self::Jacobian;
    /// The small adjoint `ad(tau)`, with `ad(a) b = [a^, b^]^∨` (the Lie bracket).
    fn small_adjoint(tau: &Self::Tangent) -> Self::Jacobian;
    /// The right Jacobian `J_r(tau)`.
    fn right_jacobian(tau: &Self::Tangent) -> Self::Jacobian;
    /// The inverse of the right Jacobian.
    fn right_jacobian_inverse(tau: &Self::Tangent) -> Self::Jacobian;

    /// The left Jacobian, `J_l(tau) = J_r(-tau)` (Solà Sec. IV-B).
    fn left_jacobian(tau: &Self::Tangent) -> Self::Jacobian {
        Self::right_jacobian(&tau.scale(-Self::Scalar::one()))
    }
    /// The inverse of the left Jacobian, `J_l⁻¹(tau) = J_r⁻¹(-tau)`.
    fn left_jacobian_inverse(tau: &Self::Tangent) -> Self::Jacobian {
        Self::right_jacobian_inverse(&tau.scale(-Self::Scalar::one()))
    }
    /// Right plus, `X ⊕ tau = X exp(tau)` (Solà eq. 25).
    fn plus(&self, tau: &Self::Tangent) -> Self {
        self.compose(&Self::exp(tau))
    }
    /// Right minus, `self ⊖ x = log(x⁻¹ self)` (Solà eq. 26): the tangent at `x` that
    /// reaches `self`.
    fn minus(&self, x: &Self) -> Self::Tangent {
        x.inverse().compose(self).log()
    }
    /// The geodesic from `self` (at `t = 0`) to `other` (at `t = 1`):
    /// `self ⊕ t (other ⊖ self)`.
    fn interpolate(&self, other: &Self, t: Self::Scalar) -> Self {
        self.plus(&other.minus(self).scale(t))
    }
    /// The largest entry-wise difference of the two elements' matrices.
    fn max_abs_diff(&self, other: &Self) -> Self::Scalar {
        self.to_matrix().max_abs_diff(&other.to_matrix())
    }
}

/// Seeded uniform sampling of a group (feature `rand`): a trait of its own, so that turning the
/// feature on anywhere in a build adds no method that a user's [`LieGroup`] must implement.
///
/// ```
/// use rand::SeedableRng;
/// use screwkin::prelude::*;
/// let mut rng = rand::rngs::StdRng::seed_from_u64(7);
/// let r = SO3F64::random(&mut rng);
/// assert!(r.orthonormality_error() < 1e-14);
/// ```
#[cfg(feature = "rand")]
pub trait RandomGroup: LieGroup {
    /// A uniformly distributed random element (SE(3): translation uniform in a cube of half
    /// side 1).
    fn random<R: rand::Rng + ?Sized>(rng: &mut R) -> Self;
}
