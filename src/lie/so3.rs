//! The rotation group SO(3), stored as a rotation matrix, with its tangent [`SO3Tangent`]
//! (the rotation vector `phi = theta w`, `w` a unit axis).

use super::coefficients::{
    angle_from_sine_or_cosine, asin_over_sin_series, exp_coefficients_from_sq,
    inverse_jacobian_coefficient_from_sq, sin_and_one_minus_cos, AngleAndInvSin,
};
use super::matrix::{Mat3, SquareMatrix, TangentVector};
use super::LieGroup;
use crate::backend::{Backend, Field, FieldBackend, Real};
use crate::error::{Error, Result};
use crate::validate::{check_angles, check_finite, default_tolerance, unit_axis};
use num_traits::{Float, FloatConst, One, Zero};

/// The skew-symmetric matrix `[v]x` with `[v]x u = v x u`: the hat of so(3)
/// (Murray, Li & Sastry 1994, Sec. 2.2; Solà Example 3).
///
/// ```
/// use screwkin::backend::{FieldBackend, Nalgebra};
/// use screwkin::lie::so3::skew;
/// type B = Nalgebra<f64>;
/// let (v, u) = (B::vec3(1.0, 2.0, 3.0), B::vec3(-1.0, 0.5, 2.0));
/// assert_eq!(B::mat3_mul_vec(&skew::<B>(&v), &u), B::cross(&v, &u));
/// ```
pub fn skew<B: FieldBackend>(v: &B::Vec3) -> B::Mat3 {
    let [x, y, z] = B::to_array3(v);
    let o = B::Scalar::zero();
    B::mat3_from_rows([[o, -z, y], [z, o, -x], [-y, x, o]])
}

/// The vector of a skew-symmetric matrix, the inverse of [`skew`] (reads the entries
/// `(2,1)`, `(0,2)` and `(1,0)`; the other entries are not checked).
pub fn unskew<B: FieldBackend>(m: &B::Mat3) -> B::Vec3 {
    let r = B::mat3_to_rows(m);
    B::vec3(r[2][1], r[0][2], r[1][0])
}

/// Rodrigues' formula for a unit axis `w` and angle `theta`:
/// `e^{[w]x theta} = I + [w]x sin(theta) + [w]x^2 (1 - cos(theta))`
/// (thesis eq. \[9\]; Murray, Li & Sastry 1994, eq. 2.14; Lynch & Park 2017, eq. 3.51).
///
/// The thesis prints the second term as `w w^ sin(theta)`; the formula of its sources, used
/// here, has `w^ sin(theta)`. `sin(theta)` and `1 - cos(theta)` are formed by
/// [`sin_and_one_minus_cos`]. The axis is assumed to be of unit length (use
/// [`SO3::from_axis_angle`] for a checked version).
pub fn rodrigues<B: Backend>(w: &B::Vec3, theta: B::Scalar) -> B::Mat3 {
    let k = skew::<B>(w);
    let k2 = B::mat3_mul(&k, &k);
    let (sin, one_minus_cos) = sin_and_one_minus_cos(theta);
    B::mat3_add(
        &B::mat3_identity(),
        &B::mat3_add(&B::mat3_scale(&k, sin), &B::mat3_scale(&k2, one_minus_cos)),
    )
}

/// A tangent vector of SO(3): the rotation vector `phi = theta w`, an element of so(3) in
/// coordinates.
#[derive(Clone, Debug, PartialEq)]
pub struct SO3Tangent<B: FieldBackend>(pub B::Vec3);

impl<B: FieldBackend> SO3Tangent<B> {
    /// The rotation vector with these components (not checked; see
    /// [`SO3::from_rotation_vector`] for the checked route to a rotation).
    pub fn new(x: B::Scalar, y: B::Scalar, z: B::Scalar) -> Self {
        SO3Tangent(B::vec3(x, y, z))
    }
    /// The components.
    pub fn to_array(&self) -> [B::Scalar; 3] {
        B::to_array3(&self.0)
    }
}

impl<B: Backend> SO3Tangent<B> {
    /// The rotation angle `|phi|`.
    pub fn angle(&self) -> B::Scalar {
        B::norm(&self.0)
    }
}

impl<B: FieldBackend> TangentVector for SO3Tangent<B> {
    type Scalar = B::Scalar;
    const DIM: usize = 3;
    fn from_fn(mut f: impl FnMut(usize) -> B::Scalar) -> Self {
        SO3Tangent(B::vec3(f(0), f(1), f(2)))
    }
    fn coord(&self, i: usize) -> B::Scalar {
        B::to_array3(&self.0)
            .get(i)
            .copied()
            .unwrap_or_else(B::Scalar::invalid)
    }
    fn add(&self, o: &Self) -> Self {
        SO3Tangent(B::add3(&self.0, &o.0))
    }
    fn sub(&self, o: &Self) -> Self {
        SO3Tangent(B::sub3(&self.0, &o.0))
    }
    fn scale(&self, s: B::Scalar) -> Self {
        SO3Tangent(B::scale3(&self.0, s))
    }
}

/// A rotation of 3-space, stored as its orthonormal matrix.
///
/// A rotation also carries the number of matrix products it has accumulated since its matrix
/// was last re-orthonormalised (0 for one made by `exp`, from a matrix or by
/// re-orthonormalisation); [`SO3::compose`] uses it to correct the rounding drift of long
/// products every [`REORTHONORMALIZE_AFTER_PRODUCTS`] products instead of after every one.
/// Equality compares the matrices only (the count is bookkeeping, not part of the rotation),
/// so two equal rotations may hold different counts: their products with a third then
/// differ in the last bits when only one of them is corrected, and `Debug` prints the
/// counts. A rotation rebuilt from its rows ([`SO3::from_matrix_exact`]) holds 0.
///
/// ```
/// use screwkin::backend::Nalgebra;
/// use screwkin::lie::{LieGroup, SO3, SO3Tangent, TangentVector};
/// type R = SO3<Nalgebra<f64>>;
/// let quarter = R::from_axis_angle([0.0, 0.0, 1.0], std::f64::consts::FRAC_PI_2).unwrap();
/// let p = quarter.act(&nalgebra::Vector3::new(1.0, 0.0, 0.0));
/// assert!((p - nalgebra::Vector3::new(0.0, 1.0, 0.0)).norm() < 1e-15);
/// assert!((quarter.log().angle() - std::f64::consts::FRAC_PI_2).abs() < 1e-15);
/// ```
#[derive(Clone, Debug)]
pub struct SO3<B: FieldBackend> {
    r: B::Mat3,
    products: u32,
}

impl<B: FieldBackend> PartialEq for SO3<B> {
    fn eq(&self, other: &Self) -> bool {
        self.r == other.r
    }
}

/// [`SO3::compose`] re-orthonormalises a product (see [`reorthonormalize`]) when it holds
/// this many matrix products since the last re-orthonormalisation of its factors. Each
/// product of two rotations adds a few ulp to the departure `max |R^T R - I|` of its factors,
/// so a rotation's departure stays below about this many times a few ulp however long the
/// chain of products, while the cost of the correction is shared by this many products.
/// `benches/performance.sh` measures the largest departure over `10^6` products of
/// uniformly random rotations (`experiments/out/performance.md`): tens of ulp at most, where
/// never correcting drifts by orders of magnitude more.
pub const REORTHONORMALIZE_AFTER_PRODUCTS: u32 = 32;

/// [`SO3::log`] treats a rotation as a rotation by exactly pi when its `sin(theta)` is at
/// most this many machine epsilons (`8.9e-16` in `f64`).
pub const LOG_PI_SIN_TOLERANCE_EPS: f64 = 4.0;

/// The cosine below which [`SO3::log`] reads the axis from the symmetric part of the matrix
/// instead of its skew part: `cos(theta) < -1/2`, i.e. `theta > 2 pi / 3`.
pub const LOG_SYMMETRIC_BRANCH_COS: f64 = -0.5;

/// The polynomial operations of SO(3), for any [`FieldBackend`] (exact scalars included):
/// the group product, inverse and action, hat and vee, the adjoints, and the exact check of a
/// matrix. [`LieGroup`] forwards to them for a [`Backend`].
impl<B: FieldBackend> SO3<B> {
    /// Wraps a matrix known to be a rotation (not checked: for matrices produced by this
    /// library's own operations).
    pub(crate) fn from_matrix_unchecked(r: B::Mat3) -> Self {
        SO3 { r, products: 0 }
    }

    /// The rotation with this matrix (rows), checked with no projection: every entry a
    /// number, `R^T R = I` and `det R = 1` to the scalar's rounding
    /// ([`Field::is_negligible`]: exactly, for an exact scalar; within `64 eps` for a float).
    /// For a floating-point matrix that carries more than rounding, use [`SO3::from_matrix`],
    /// which allows a tolerance and re-orthonormalises.
    ///
    /// ```
    /// use screwkin::backend::Arrays;
    /// use screwkin::lie::SO3;
    /// // A Pythagorean rotation about x: orthonormal to rounding in f64.
    /// let r = SO3::<Arrays<f64>>::from_matrix_exact([[1.0, 0.0, 0.0], [0.0, 0.6, -0.8], [0.0, 0.8, 0.6]]);
    /// assert!(r.is_ok());
    /// assert!(SO3::<Arrays<f64>>::from_matrix_exact([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]]).is_err());
    /// ```
    pub fn from_matrix_exact(rows: [[B::Scalar; 3]; 3]) -> Result<Self> {
        if let Some(x) = rows.as_flattened().iter().find(|x| !x.is_number()) {
            return Err(Error::NonFinite {
                what: "the rotation matrix",
                value: x.to_f64_approx(),
            });
        }
        let r = B::mat3_from_rows(rows);
        let rtr = B::mat3_to_rows(&B::mat3_mul(&B::mat3_transpose(&r), &r));
        let one = B::Scalar::one();
        for (i, row) in rtr.iter().enumerate() {
            for (j, x) in row.iter().enumerate() {
                let d = if i == j { *x - one } else { *x };
                if !d.is_negligible() {
                    return Err(Error::NotOrthonormal {
                        deviation: d.to_f64_approx(),
                        tolerance: 0.0,
                    });
                }
            }
        }
        let det = B::determinant3(&r);
        if !(det - one).is_negligible() {
            return Err(Error::Reflection {
                determinant: det.to_f64_approx(),
            });
        }
        Ok(SO3 { r, products: 0 })
    }

    /// The rotation matrix.
    pub fn matrix(&self) -> &B::Mat3 {
        &self.r
    }

    /// The rows of the rotation matrix.
    pub fn rows(&self) -> [[B::Scalar; 3]; 3] {
        B::mat3_to_rows(&self.r)
    }

    /// The identity rotation.
    pub fn identity() -> Self {
        SO3 {
            r: B::mat3_identity(),
            products: 0,
        }
    }

    /// The matrix product, re-orthonormalised (see [`reorthonormalize`]) once it holds
    /// [`REORTHONORMALIZE_AFTER_PRODUCTS`] products, so that a long chain of compositions
    /// stays on SO(3) to working precision instead of drifting by about one ulp per product.
    /// On exact rotations the re-orthonormalisation is the identity.
    #[inline]
    pub fn compose(&self, other: &Self) -> Self {
        self.with_product(B::mat3_mul(&self.r, &other.r), other.products)
    }

    /// The rotation whose matrix `r` is this one's times that of a rotation holding
    /// `other_products` products, counted and corrected as [`SO3::compose`] counts and
    /// corrects its product (for a product computed another way, as
    /// `twist::TwistExp::compose_after` does for a rotation about a coordinate axis).
    #[inline]
    pub(crate) fn with_product(&self, r: B::Mat3, other_products: u32) -> Self {
        // Every stored count is below REORTHONORMALIZE_AFTER_PRODUCTS (reset here, 0 or copied
        // elsewhere; tests/so3_constructors.rs), so a plain sum cannot overflow: one product
        // a little faster than with two saturating additions.
        let products = self.products + other_products + 1;
        if products >= REORTHONORMALIZE_AFTER_PRODUCTS {
            Self::reorthonormalized_from(&r)
        } else {
            SO3 { r, products }
        }
    }

    /// The rare branch of [`SO3::compose`]. Inlined: kept out of line (`#[cold]`,
    /// `#[inline(never)]`) it made a run of successive products about twice as slow
    /// (`benches/lie_groups.rs`, the group of 32 products).
    #[inline]
    fn reorthonormalized_from(r: &B::Mat3) -> Self {
        SO3 {
            r: reorthonormalize::<B>(r),
            products: 0,
        }
    }

    /// This rotation with its matrix re-orthonormalised now (see [`reorthonormalize`]),
    /// whatever the number of products it holds.
    pub fn reorthonormalized(&self) -> Self {
        Self::reorthonormalized_from(&self.r)
    }

    /// The number of matrix products this rotation holds since its matrix was last
    /// re-orthonormalised (see [`REORTHONORMALIZE_AFTER_PRODUCTS`]).
    pub fn products_since_reorthonormalization(&self) -> u32 {
        self.products
    }

    /// The inverse, `R^T`.
    pub fn inverse(&self) -> Self {
        SO3 {
            r: B::mat3_transpose(&self.r),
            products: self.products,
        }
    }

    /// The action `R p`.
    pub fn act(&self, p: &B::Vec3) -> B::Vec3 {
        B::mat3_mul_vec(&self.r, p)
    }

    /// The hat `[phi]x` of so(3).
    pub fn hat(tau: &SO3Tangent<B>) -> Mat3<B> {
        Mat3(skew::<B>(&tau.0))
    }

    /// The vee of so(3), the inverse of [`SO3::hat`].
    pub fn vee(m: &Mat3<B>) -> SO3Tangent<B> {
        SO3Tangent(unskew::<B>(&m.0))
    }

    /// The rotation matrix as a [`Mat3`].
    pub fn to_matrix(&self) -> Mat3<B> {
        Mat3(self.r.clone())
    }

    /// `Ad(R) = R` (Solà Appendix B).
    pub fn adjoint(&self) -> Mat3<B> {
        Mat3(self.r.clone())
    }

    /// `ad(phi) = [phi]x`.
    pub fn small_adjoint(tau: &SO3Tangent<B>) -> Mat3<B> {
        Mat3(skew::<B>(&tau.0))
    }
}

impl<B: Backend> SO3<B> {
    /// The rotation with this matrix (rows), checked: every entry finite, orthonormal within
    /// [`default_tolerance`], determinant +1. The stored matrix is re-orthonormalised.
    pub fn from_matrix(rows: [[B::Scalar; 3]; 3]) -> Result<Self> {
        Self::from_matrix_with_tolerance(rows, default_tolerance())
    }

    /// [`SO3::from_matrix`] with an explicit tolerance on `max |R^T R - I|`; the matrix is
    /// then projected onto SO(3) by Newton-Schulz iterations `R <- R (3I - R^T R) / 2`.
    pub fn from_matrix_with_tolerance(
        rows: [[B::Scalar; 3]; 3],
        tolerance: B::Scalar,
    ) -> Result<Self> {
        check_finite("the rotation matrix", rows.as_flattened())?;
        let mut r = B::mat3_from_rows(rows);
        let deviation = orthonormality_error::<B>(&r);
        // NaN-safe: a NaN deviation (or tolerance) is rejected too.
        if deviation.is_nan() || tolerance.is_nan() || deviation > tolerance {
            return Err(Error::NotOrthonormal {
                deviation: deviation.to_f64_lossless(),
                tolerance: tolerance.to_f64_lossless(),
            });
        }
        // A rotation has determinant +1; a determinant at most 0 (a reflection, or a singular
        // matrix that only a very loose tolerance let through) has no rotation to project to.
        let det = B::determinant3(&r);
        if det.is_nan() || det <= B::Scalar::zero() {
            return Err(Error::Reflection {
                determinant: det.to_f64_lossless(),
            });
        }
        let three = B::mat3_scale(&B::mat3_identity(), B::Scalar::lit(3.0));
        for _ in 0..8 {
            if orthonormality_error::<B>(&r) <= B::Scalar::lit(2.0) * B::Scalar::EPSILON {
                break;
            }
            let rtr = B::mat3_mul(&B::mat3_transpose(&r), &r);
            r = B::mat3_scale(
                &B::mat3_mul(&r, &B::mat3_sub(&three, &rtr)),
                B::Scalar::lit(0.5),
            );
        }
        Ok(SO3 { r, products: 0 })
    }

    /// The rotation by `angle` radians about the unit `axis` (checked: finite, unit within
    /// [`default_tolerance`]), by Rodrigues' formula \[9\].
    pub fn from_axis_angle(axis: [B::Scalar; 3], angle: B::Scalar) -> Result<Self> {
        let w = unit_axis::<B>("the rotation axis", axis, default_tolerance())?;
        check_angles("the rotation angle", &[angle])?;
        Ok(SO3 {
            r: rodrigues::<B>(&w, angle),
            products: 0,
        })
    }

    /// The rotation `exp(phi)` for a rotation vector of any length (checked: finite).
    pub fn from_rotation_vector(phi: [B::Scalar; 3]) -> Result<Self> {
        check_angles("the rotation vector", &phi)?;
        Ok(Self::exp(&SO3Tangent::new(phi[0], phi[1], phi[2])))
    }

    /// The rotation of the unit quaternion `(w, x, y, z)` (checked: finite, unit within
    /// [`default_tolerance`]).
    pub fn from_quaternion_wxyz(q: [B::Scalar; 4]) -> Result<Self> {
        check_finite("the quaternion", &q)?;
        let n = q.iter().map(|x| *x * *x).sum::<B::Scalar>().sqrt();
        if n <= B::Scalar::EPSILON {
            return Err(Error::ZeroAxis {
                what: "the quaternion",
            });
        }
        if (n - B::Scalar::one()).abs() > default_tolerance() {
            return Err(Error::NonUnitAxis {
                what: "the quaternion",
                norm: n.to_f64_lossless(),
                tolerance: default_tolerance::<B::Scalar>().to_f64_lossless(),
            });
        }
        let [w, x, y, z] = q.map(|c| c / n);
        let (one, two) = (B::Scalar::one(), B::Scalar::lit(2.0));
        Ok(SO3 {
            r: B::mat3_from_rows([
                [
                    one - two * (y * y + z * z),
                    two * (x * y - w * z),
                    two * (x * z + w * y),
                ],
                [
                    two * (x * y + w * z),
                    one - two * (x * x + z * z),
                    two * (y * z - w * x),
                ],
                [
                    two * (x * z - w * y),
                    two * (y * z + w * x),
                    one - two * (x * x + y * y),
                ],
            ]),
            products: 0,
        })
    }

    /// The rotation for three numbers uniform in `[0, 1]`, by Shoemake's method (Graphics
    /// Gems III, 1992): uniform samples give a rotation uniform in the Haar measure.
    /// A sample outside `[0, 1]` (or not finite) is an [`Error::OutOfRange`].
    pub fn from_uniform_samples(u1: B::Scalar, u2: B::Scalar, u3: B::Scalar) -> Result<Self> {
        let (zero, one) = (B::Scalar::zero(), B::Scalar::one());
        for u in [u1, u2, u3] {
            if !(u >= zero && u <= one) {
                return Err(Error::OutOfRange {
                    what: "a uniform sample",
                    value: u.to_f64_lossless(),
                    valid: "a number in [0, 1]",
                });
            }
        }
        let tau = B::Scalar::TAU();
        let (a, b) = ((one - u1).sqrt(), u1.sqrt());
        let q = [
            b * (tau * u3).cos(),
            a * (tau * u2).sin(),
            a * (tau * u2).cos(),
            b * (tau * u3).sin(),
        ];
        Self::from_quaternion_wxyz(q)
    }

    /// `max |R^T R - I|`, the departure from orthonormality (0 up to rounding).
    pub fn orthonormality_error(&self) -> B::Scalar {
        orthonormality_error::<B>(&self.r)
    }

    /// The rotation angle in `[0, pi]`.
    pub fn angle(&self) -> B::Scalar {
        self.log().angle()
    }
}

/// Projects a matrix that is orthonormal up to rounding (as a product of rotations is) back
/// onto SO(3): the first two rows `x`, `y` share their error of orthogonality `e = x . y`
/// (`x <- x - e y / 2`, `y <- y - e x / 2`), the third row is `x x y`, and every row `r` is
/// normalised by the first-order factor `(3 - r . r) / 2`, which equals `1 / |r|` to within
/// `(|r| - 1)^2`. The change is of the size of the input's departure from orthonormality
/// (a few ulp after a product); for a matrix far from a rotation use
/// [`SO3::from_matrix_with_tolerance`], which iterates.
pub fn reorthonormalize<B: FieldBackend>(m: &B::Mat3) -> B::Mat3 {
    let [x, y, _] = B::mat3_to_rows(m);
    let (x, y) = (B::vec3(x[0], x[1], x[2]), B::vec3(y[0], y[1], y[2]));
    let half = B::Scalar::lit(0.5);
    let half_e = B::dot(&x, &y) * half;
    let x1 = B::sub3(&x, &B::scale3(&y, half_e));
    let y1 = B::sub3(&y, &B::scale3(&x, half_e));
    let z1 = B::cross(&x1, &y1);
    let three = B::Scalar::lit(3.0);
    let unit = |v: &B::Vec3| B::to_array3(&B::scale3(v, (three - B::dot(v, v)) * half));
    B::mat3_from_rows([unit(&x1), unit(&y1), unit(&z1)])
}

fn orthonormality_error<B: Backend>(r: &B::Mat3) -> B::Scalar {
    let rtr = Mat3::<B>(B::mat3_mul(&B::mat3_transpose(r), r));
    rtr.max_abs_diff(&Mat3::identity())
}

/// `I + a [phi]x + b [phi]x^2`, entry by entry (see [`skew_quadratic`]).
pub(crate) fn quadratic_in_skew<B: FieldBackend>(
    phi: &B::Vec3,
    a: B::Scalar,
    b: B::Scalar,
) -> B::Mat3 {
    skew_quadratic::<B>(phi, B::Scalar::one(), a, b)
}

/// `(I + a [phi]x + b [phi]x^2) x = x + a (phi x x) + b (phi x (phi x x))`, by two cross
/// products, without forming the matrix (12 products and 6 differences, then 6 products and
/// 6 sums, against 15 + 9 products for the matrix and its product with `x`).
pub(crate) fn apply_quadratic_in_skew<B: FieldBackend>(
    phi: &B::Vec3,
    a: B::Scalar,
    b: B::Scalar,
    x: &B::Vec3,
) -> B::Vec3 {
    let [p0, p1, p2] = B::to_array3(phi);
    let [x0, x1, x2] = B::to_array3(x);
    let (c0, c1, c2) = (p1 * x2 - p2 * x1, p2 * x0 - p0 * x2, p0 * x1 - p1 * x0);
    let (d0, d1, d2) = (p1 * c2 - p2 * c1, p2 * c0 - p0 * c2, p0 * c1 - p1 * c0);
    B::vec3(
        x0 + a * c0 + b * d0,
        x1 + a * c1 + b * d1,
        x2 + a * c2 + b * d2,
    )
}

/// `d I + a [phi]x + b [phi]x^2`, entry by entry, with `[phi]x^2 = phi phi^T - |phi|^2 I`
/// (Murray, Li & Sastry 1994, eq. 2.12's identity `[w]x^2 = w w^T - I` for a unit `w`,
/// scaled): 15 multiplications instead of a matrix product and two scalings.
pub(crate) fn skew_quadratic<B: FieldBackend>(
    phi: &B::Vec3,
    d: B::Scalar,
    a: B::Scalar,
    b: B::Scalar,
) -> B::Mat3 {
    let [x, y, z] = B::to_array3(phi);
    let (bx, by, bz) = (b * x, b * y, b * z);
    let (ax, ay, az) = (a * x, a * y, a * z);
    let (bxy, bxz, byz) = (bx * y, bx * z, by * z);
    B::mat3_from_rows([
        [d - by * y - bz * z, bxy - az, bxz + ay],
        [bxy + az, d - bx * x - bz * z, byz - ax],
        [bxz - ay, byz + ax, d - bx * x - by * y],
    ])
}

/// The SO(3) left Jacobian `J_l(phi) = I + (1 - cos)/theta^2 [phi]x + (theta - sin)/theta^3
/// [phi]x^2` (Solà eq. 145); it is also the `V` of the SE(3) exponential (Solà eq. 174).
pub fn left_jacobian<B: Backend>(phi: &B::Vec3) -> B::Mat3 {
    let [_, b, c] = exp_coefficients_from_sq(B::dot(phi, phi));
    quadratic_in_skew::<B>(phi, b, c)
}

/// The inverse SO(3) left Jacobian `J_l⁻¹(phi) = I - [phi]x / 2 + (1/theta^2 - (1 + cos) /
/// (2 theta sin)) [phi]x^2` (Solà eq. 146).
pub fn left_jacobian_inverse<B: Backend>(phi: &B::Vec3) -> B::Mat3 {
    quadratic_in_skew::<B>(
        phi,
        -B::Scalar::lit(0.5),
        inverse_jacobian_coefficient_from_sq(B::dot(phi, phi)),
    )
}

/// The logarithm of a rotation with what it learnt on the way, for the SE(3) logarithm
/// ([`SO3::log_parts`]).
pub(crate) enum LogParts<B: FieldBackend> {
    /// An angle `theta` with `cos(theta) >= -1/2` outside the series' branch: the unit axis
    /// (the skew part over `sin(theta)`), `theta`, `cos(theta)` and `1 / sin(theta)`; the
    /// rotation vector is `theta axis`.
    Axis {
        axis: B::Vec3,
        theta: B::Scalar,
        cos: B::Scalar,
        inv_sin: B::Scalar,
    },
    /// The rotation vector (the series' branch near the identity, and angles above
    /// `2 pi / 3`).
    Vector(SO3Tangent<B>),
}

impl<B: Backend> SO3<B> {
    /// [`LieGroup::log`] with what it learnt on the way ([`LogParts`]): the axis and the
    /// angle apart where the axis comes from the skew part outside the series' branch, with
    /// `cos(theta)` and `1 / sin(theta)`, from which the SE(3) logarithm's inverse Jacobian
    /// needs no trigonometric function and no division; elsewhere the rotation vector.
    #[inline(always)]
    pub(crate) fn log_parts(&self) -> LogParts<B> {
        let r = B::mat3_to_rows(&self.r);
        let (one, half) = (B::Scalar::one(), B::Scalar::lit(0.5));
        // The cosine as computed, and clamped to [-1, 1] against rounding. Where the angle
        // comes from the skew part (c >= -1/2) the unclamped one gives the same angle (it is
        // compared with 0 and LOG_ASIN_COS, and its acos taken only below LOG_ASIN_COS, where
        // the two are equal) without the clamp's latency before the call.
        let c_unclamped = (r[0][0] + r[1][1] + r[2][2] - one) * half;
        let c = c_unclamped.max(-one).min(one);
        let skew_part = skew_part_of_rows::<B>(&r);
        if c >= B::Scalar::lit(LOG_SYMMETRIC_BRANCH_COS) {
            // skew_part = sin(theta) w, so phi = theta (skew_part / sin(theta)); dividing by s
            // is accurate for every angle of this branch (theta <= 2 pi / 3).
            let s_sq = B::dot(&skew_part, &skew_part);
            return match angle_from_sine_or_cosine(s_sq, c_unclamped) {
                // phi = theta w, the axis w = skew_part / s formed while the angle is.
                Some(AngleAndInvSin { theta, inv_sin }) => LogParts::Axis {
                    axis: B::scale3(&skew_part, inv_sin),
                    theta,
                    cos: c,
                    inv_sin,
                },
                None => {
                    let theta_over_sin = asin_over_sin_series(s_sq);
                    let phi = SO3Tangent(B::scale3(&skew_part, theta_over_sin));
                    LogParts::Vector(phi)
                }
            };
        }
        LogParts::Vector(log_from_symmetric_part::<B>(&self.r, c))
    }
}

/// The skew part `(R - R^T)^∨ / 2 = sin(theta) w` of the rotation with rows `r`, for the
/// logarithm's two branches ([`SO3::log_parts`], [`log_from_symmetric_part`]).
#[inline(always)]
fn skew_part_of_rows<B: Backend>(r: &[[B::Scalar; 3]; 3]) -> B::Vec3 {
    B::scale3(
        &B::vec3(r[2][1] - r[1][2], r[0][2] - r[2][0], r[1][0] - r[0][1]),
        B::Scalar::lit(0.5),
    )
}

/// The rotation vector of a rotation above `2 pi / 3` ([`LOG_SYMMETRIC_BRANCH_COS`]), for
/// [`SO3::log_parts`]: the axis from the column of largest diagonal of the symmetric part
/// `(R + R^T)/2 - cos I = (1 - cos) w w^T`, its sign from the skew part `sin(theta) w`, and
/// the angle `atan2(|sin|, cos)`; `m` is `R` and `c` its clamped cosine.
///
/// Out of line (`#[inline(never)]`, reading `R` again), so that [`SO3::log_parts`], which
/// is `#[inline(always)]`, brings only the branch of the angles up to `2 pi / 3` into its
/// caller, with the matrix in registers (the common branch no longer spills the matrix to
/// the stack).
#[inline(never)]
fn log_from_symmetric_part<B: Backend>(m: &B::Mat3, c: B::Scalar) -> SO3Tangent<B> {
    let r = B::mat3_to_rows(m);
    let (one, half) = (B::Scalar::one(), B::Scalar::lit(0.5));
    let skew_part = skew_part_of_rows::<B>(&r);
    let sym = |i: usize, j: usize| {
        let d = if i == j { c } else { B::Scalar::zero() };
        (r[i][j] + r[j][i]) * half - d
    };
    // The first column of largest diagonal (a later one only when strictly larger), each
    // read with constant indices so that the entries stay in registers: chosen by the
    // column's number, they went through the stack.
    let (d0, d1, d2) = (sym(0, 0), sym(1, 1), sym(2, 2));
    let column = |k: usize| B::vec3(sym(0, k), sym(1, k), sym(2, k));
    let col = if d1 > d0 {
        if d2 > d1 {
            column(2)
        } else {
            column(1)
        }
    } else if d2 > d0 {
        column(2)
    } else {
        column(0)
    };
    let mut w = B::scale3(&col, one / B::norm(&col));
    let s = B::dot(&w, &skew_part);
    // Within rounding of pi the sign of s is noise: keep the canonical axis.
    if s < -B::Scalar::lit(LOG_PI_SIN_TOLERANCE_EPS) * B::Scalar::EPSILON {
        w = B::scale3(&w, -one);
    }
    let theta = s.abs().atan2(c);
    SO3Tangent(B::scale3(&w, theta))
}

impl<B: Backend> LieGroup for SO3<B> {
    type Scalar = B::Scalar;
    type Tangent = SO3Tangent<B>;
    type Jacobian = Mat3<B>;
    type Matrix = Mat3<B>;
    type Point = B::Vec3;
    const NAME: &'static str = "SO(3)";

    fn identity() -> Self {
        SO3::identity()
    }

    /// [`SO3::compose`]: the product, re-orthonormalised.
    fn compose(&self, other: &Self) -> Self {
        SO3::compose(self, other)
    }

    fn inverse(&self) -> Self {
        SO3::inverse(self)
    }

    fn act(&self, p: &B::Vec3) -> B::Vec3 {
        SO3::act(self, p)
    }

    /// `exp(phi) = I + sin(theta)/theta [phi]x + (1 - cos(theta))/theta^2 [phi]x^2`
    /// (Solà eq. 132, Rodrigues' formula \[9\] with `phi = theta w`), series near 0.
    fn exp(tau: &SO3Tangent<B>) -> Self {
        // The coefficients as functions of theta^2, so that the exponential is smooth (and
        // differentiable by dual numbers) at phi = 0.
        let [a, b, _] = exp_coefficients_from_sq(B::dot(&tau.0, &tau.0));
        SO3 {
            r: quadratic_in_skew::<B>(&tau.0, a, b),
            products: 0,
        }
    }

    /// The rotation vector `theta w` with `theta` in `[0, pi]` (Solà Appendix B; Lynch & Park
    /// 2017, Sec. 3.2.3.3).
    ///
    /// With `cos = (tr R - 1)/2`: for `cos >= -1/2` the rotation vector is the skew part
    /// `(R - R^T)^∨ / 2 = sin(theta) w`, scaled by `theta / sin(theta)`: near the identity by
    /// the series of [`super::coefficients::theta_over_sin_from_sq`], else as the axis `w` (the skew part over
    /// `sin(theta)`) times the angle, from `asin` below `pi / 4` and from `acos` above, each
    /// where it is accurate (the same branches as [`super::coefficients::theta_over_sin_from_sq`]). Above `2 pi / 3` ([`LOG_SYMMETRIC_BRANCH_COS`])
    /// it is read from the symmetric part `(R + R^T)/2 - cos I = (1 - cos) w w^T`, whose
    /// column of largest diagonal is accurate up to `theta = pi`; the skew part then only
    /// gives the sign, and the angle is `atan2(|sin|, cos)`. **At `theta = pi`**, where `w` and `-w` are the same rotation, the
    /// returned axis is the one whose component of largest magnitude is positive (the first
    /// such component on a tie). "At pi" means to working precision: `sin(theta)` at most
    /// [`LOG_PI_SIN_TOLERANCE_EPS`] ulp of 1, where the sign of the skew part is decided by
    /// the rounding of the matrix entries rather than by the rotation (for example a matrix
    /// built from the `f64` constant `PI`, whose sine is `1.2e-16`).
    #[inline(always)]
    fn log(&self) -> SO3Tangent<B> {
        match self.log_parts() {
            LogParts::Axis { axis, theta, .. } => SO3Tangent(B::scale3(&axis, theta)),
            LogParts::Vector(phi) => phi,
        }
    }

    fn hat(tau: &SO3Tangent<B>) -> Mat3<B> {
        SO3::hat(tau)
    }

    fn vee(m: &Mat3<B>) -> SO3Tangent<B> {
        SO3::vee(m)
    }

    fn to_matrix(&self) -> Mat3<B> {
        SO3::to_matrix(self)
    }

    /// [`SO3::adjoint`]: `Ad(R) = R`.
    fn adjoint(&self) -> Mat3<B> {
        SO3::adjoint(self)
    }

    /// [`SO3::small_adjoint`]: `ad(phi) = [phi]x`.
    fn small_adjoint(tau: &SO3Tangent<B>) -> Mat3<B> {
        SO3::small_adjoint(tau)
    }

    /// `J_r(phi) = I - (1 - cos)/theta^2 [phi]x + (theta - sin)/theta^3 [phi]x^2`
    /// (Solà eq. 143).
    fn right_jacobian(tau: &SO3Tangent<B>) -> Mat3<B> {
        let [_, b, c] = exp_coefficients_from_sq(B::dot(&tau.0, &tau.0));
        Mat3(quadratic_in_skew::<B>(&tau.0, -b, c))
    }

    /// `J_r⁻¹(phi) = I + [phi]x / 2 + (1/theta^2 - (1 + cos)/(2 theta sin)) [phi]x^2`
    /// (Solà eq. 144).
    fn right_jacobian_inverse(tau: &SO3Tangent<B>) -> Mat3<B> {
        Mat3(quadratic_in_skew::<B>(
            &tau.0,
            B::Scalar::lit(0.5),
            inverse_jacobian_coefficient_from_sq(B::dot(&tau.0, &tau.0)),
        ))
    }

    /// Solà eq. 145, computed directly (not as `J_r(-phi)`), so that the law
    /// `J_l(tau) = J_r(-tau)` is a check.
    fn left_jacobian(tau: &SO3Tangent<B>) -> Mat3<B> {
        Mat3(left_jacobian::<B>(&tau.0))
    }

    /// Solà eq. 146, computed directly.
    fn left_jacobian_inverse(tau: &SO3Tangent<B>) -> Mat3<B> {
        Mat3(left_jacobian_inverse::<B>(&tau.0))
    }
}

#[cfg(feature = "rand")]
impl<B: Backend> super::RandomGroup for SO3<B> {
    fn random<R: rand::Rng + ?Sized>(rng: &mut R) -> Self {
        let mut u = || B::Scalar::lit(rng.random::<f64>());
        let (u1, u2, u3) = (u(), u(), u());
        // rng.random::<f64>() lies in [0, 1): the samples are always valid.
        Self::from_uniform_samples(u1, u2, u3).unwrap_or_else(|_| Self::identity())
    }
}
