//! The linear-algebra backend: the small set of 3-vector, 3x3 and 4x4 operations that
//! kinematics needs, behind one trait.
//!
//! Every algorithm in screwkin (the Lie groups, the twists, the subproblems) is written once
//! against [`Backend`]. Three implementations ship:
//!
//! - [`Nalgebra`]: fixed-size, stack-allocated `nalgebra` types (the default).
//! - `Faer` (feature `faer`): stack-stored vectors and matrices, operated on by `faer` through views.
//! - [`Arrays`]: plain arrays over any [`Field`] scalar (for dual numbers, exact numbers and
//!   other scalars no linear-algebra crate knows).
//!
//! The operations are split in two traits, as the scalars are ([`scalar`]):
//! [`FieldBackend`] has the polynomial ones over a [`Field`], and [`Backend`] adds the norm
//! and the checked solve over a [`Real`]. Every `Backend` is a `FieldBackend`.
//!
//! The algorithms (the Lie groups, the twists, the subproblems, the chains and the IK
//! methods) name no `nalgebra` or `faer` type. Those types appear only in the backends
//! themselves, in [`dense`] (the dynamic-size solves of the Jacobian IK methods, on
//! nalgebra's `DMatrix`), and in [`crate::lie::convert`] (the conversions between
//! `SO3<Nalgebra<T>>`/`SE3<Nalgebra<T>>` and nalgebra's `Rotation3`, `UnitQuaternion` and
//! `Isometry3` at the public boundary).
//!
//! A backend is a zero-sized marker type carrying its scalar: `Nalgebra<f64>`,
//! `Faer<f32>`, and so on.
//!
//! # Example
//! ```
//! use screwkin::backend::{FieldBackend, Nalgebra};
//! type B = Nalgebra<f64>;
//! let x = B::vec3(1.0, 0.0, 0.0);
//! let y = B::vec3(0.0, 1.0, 0.0);
//! assert_eq!(B::to_array3(&B::cross(&x, &y)), [0.0, 0.0, 1.0]);
//! ```

pub mod arrays;
// The Jacobian methods' dense solves: the library's own, public only for its scaling bench
// (feature `internals`), which compares nalgebra's and faer's on the same chains.
#[cfg(feature = "internals")]
pub mod dense;
#[cfg(not(feature = "internals"))]
pub(crate) mod dense;
#[cfg(feature = "dual")]
pub mod dual;
#[cfg(feature = "exact")]
pub mod exact;
#[cfg(feature = "faer")]
pub mod faer_backend;
pub mod nalgebra_backend;
pub mod scalar;

pub use arrays::Arrays;
#[cfg(feature = "faer")]
pub use faer_backend::Faer;
pub use nalgebra_backend::Nalgebra;
/// The default backend: nalgebra on f64, the one the iterative IK methods run on.
pub type NalgebraF64 = Nalgebra<f64>;
pub use scalar::{Field, Real};

use num_traits::{Float, One, Zero};
use std::fmt::Debug;

/// The polynomial operations on 3-vectors and 3x3 / 4x4 matrices over a [`Field`] scalar
/// [`FieldBackend::Scalar`]: sums, products, transposes, cross products, determinants.
/// Everything the library's polynomial code needs, so that it runs on exact scalars too
/// (see [`scalar`]).
///
/// Matrices are exchanged with the outside world as row-major arrays
/// (`[[T; 3]; 3]`, `[[T; 4]; 4]`), so that generic code never depends on a backend's storage
/// order. Implementations must be exact to the scalar's rounding for products, sums and
/// transposes.
pub trait FieldBackend: Copy + Clone + Debug + Default + Send + Sync + 'static {
    /// The scalar type: `f64` or `f32`, a dual number, an exact number.
    type Scalar: Field;
    /// A column 3-vector.
    type Vec3: Clone + Debug + PartialEq + Send + Sync;
    /// A 3x3 matrix.
    type Mat3: Clone + Debug + PartialEq + Send + Sync;
    /// A 4x4 matrix.
    type Mat4: Clone + Debug + PartialEq + Send + Sync;

    /// The backend's name for reports and benchmark labels, for example `"nalgebra"`.
    const NAME: &'static str;

    /// The vector `(x, y, z)`.
    fn vec3(x: Self::Scalar, y: Self::Scalar, z: Self::Scalar) -> Self::Vec3;
    /// The components of `v` as an array.
    fn to_array3(v: &Self::Vec3) -> [Self::Scalar; 3];
    /// `a + b`.
    fn add3(a: &Self::Vec3, b: &Self::Vec3) -> Self::Vec3;
    /// `a - b`.
    fn sub3(a: &Self::Vec3, b: &Self::Vec3) -> Self::Vec3;
    /// `s a`.
    fn scale3(a: &Self::Vec3, s: Self::Scalar) -> Self::Vec3;
    /// The dot product `a . b`.
    fn dot(a: &Self::Vec3, b: &Self::Vec3) -> Self::Scalar;
    /// The cross product `a x b`.
    fn cross(a: &Self::Vec3, b: &Self::Vec3) -> Self::Vec3;

    /// The matrix with the given rows.
    fn mat3_from_rows(rows: [[Self::Scalar; 3]; 3]) -> Self::Mat3;
    /// The rows of `m`.
    fn mat3_to_rows(m: &Self::Mat3) -> [[Self::Scalar; 3]; 3];
    /// The 3x3 identity.
    fn mat3_identity() -> Self::Mat3 {
        let (o, z) = (Self::Scalar::one(), Self::Scalar::zero());
        Self::mat3_from_rows([[o, z, z], [z, o, z], [z, z, o]])
    }
    /// `a b`.
    fn mat3_mul(a: &Self::Mat3, b: &Self::Mat3) -> Self::Mat3;
    /// `m v`.
    fn mat3_mul_vec(m: &Self::Mat3, v: &Self::Vec3) -> Self::Vec3;
    /// `m^T`.
    fn mat3_transpose(m: &Self::Mat3) -> Self::Mat3;
    /// `a + b`.
    fn mat3_add(a: &Self::Mat3, b: &Self::Mat3) -> Self::Mat3;
    /// `a - b`.
    fn mat3_sub(a: &Self::Mat3, b: &Self::Mat3) -> Self::Mat3;
    /// `s m`.
    fn mat3_scale(m: &Self::Mat3, s: Self::Scalar) -> Self::Mat3;
    /// The outer product `a b^T`.
    fn outer(a: &Self::Vec3, b: &Self::Vec3) -> Self::Mat3 {
        let (a, b) = (Self::to_array3(a), Self::to_array3(b));
        Self::mat3_from_rows([
            [a[0] * b[0], a[0] * b[1], a[0] * b[2]],
            [a[1] * b[0], a[1] * b[1], a[1] * b[2]],
            [a[2] * b[0], a[2] * b[1], a[2] * b[2]],
        ])
    }
    /// The determinant of `m`.
    fn determinant3(m: &Self::Mat3) -> Self::Scalar;

    /// The matrix with the given rows.
    fn mat4_from_rows(rows: [[Self::Scalar; 4]; 4]) -> Self::Mat4;
    /// The rows of `m`.
    fn mat4_to_rows(m: &Self::Mat4) -> [[Self::Scalar; 4]; 4];
    /// `a b`.
    fn mat4_mul(a: &Self::Mat4, b: &Self::Mat4) -> Self::Mat4;
}

/// A [`FieldBackend`] over a [`Real`] scalar, with the operations that need one: the norm
/// and a checked linear solve. Every algorithm that is not polynomial (the exponentials and
/// logarithms, the subproblems, the IK methods, every input check) is written against it.
///
/// [`Backend::solve3`] returns `None` for a matrix that is singular to working precision
/// instead of dividing by zero.
pub trait Backend: FieldBackend<Scalar: Real> {
    /// The Euclidean norm `|a|`.
    fn norm(a: &Self::Vec3) -> Self::Scalar {
        Self::dot(a, a).sqrt()
    }
    /// Solves `m x = b`; `None` when `m` is singular to working precision (its smallest
    /// pivot is below `Scalar::EPSILON` times its largest entry) or the result is not finite.
    fn solve3(m: &Self::Mat3, b: &Self::Vec3) -> Option<Self::Vec3>;
}

/// Whether a 3x3 matrix with this determinant and these rows is singular to working
/// precision: `|det| <= eps * max|m_ij|^3` (the determinant scales with the cube of the
/// entries, so the test is independent of units).
pub(crate) fn singular3<T: Real>(rows: &[[T; 3]; 3], det: T) -> bool {
    let mut big = T::zero();
    for r in rows {
        for x in r {
            big = big.max(x.abs());
        }
    }
    !(det.is_finite() && det.abs() > T::EPSILON * big * big * big)
}
