//! The rigid-motion group SE(3), stored as a rotation and a translation, with the twist
//! [`Twist`] as its tangent in the order `[v; w]` of the thesis (eq. \[2\]).
//!
//! Tangent order: screwkin, the thesis, Pinocchio, Sophus and manif write a twist as
//! `(v, w)`, linear part first; Modern Robotics (Lynch & Park) and pytransform3d write
//! `(w, v)`. [`Twist::to_wv_array`] and [`Twist::from_wv_array`] convert; the 6x6 matrices
//! of this module ([`Mat6`]) are in the `[v; w]` order.

use super::matrix::{Mat4, Mat6, TangentVector};
use super::se3_tangent::Twist;
use super::so3::{self, skew, SO3Tangent, SO3};
use super::LieGroup;
use crate::backend::{Backend, Field, FieldBackend, Real};
use crate::error::{Error, Result};
use crate::lie::coefficients::{
    exp_coefficients_from_sq, in_series_branch, inverse_jacobian_coefficient_from_sq,
    se3_q_coefficient_4_from_sq, se3_q_coefficient_5_from_sq,
    theta_minus_sin_over_theta_cubed_from_sq,
};
use crate::validate;
use num_traits::{One, Zero};

/// A rigid motion `g = (R, p)`: `g · x = R x + p`, the homogeneous matrix `[[R, p], [0, 1]]`
/// (thesis eq. \[1\]).
///
/// ```
/// use screwkin::backend::Nalgebra;
/// use screwkin::lie::{LieGroup, SE3, SO3};
/// type G = SE3<Nalgebra<f64>>;
/// let g = G::from_rotation_translation(SO3::identity(), [2.5, 0.0, -19.0]).unwrap();
/// let foot = g.act(&nalgebra::Vector3::zeros());
/// assert_eq!(foot, nalgebra::Vector3::new(2.5, 0.0, -19.0));
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct SE3<B: FieldBackend> {
    rotation: SO3<B>,
    translation: B::Vec3,
}

/// The polynomial operations of SE(3), for any [`FieldBackend`] (exact scalars included):
/// the parts, the group product, inverse and action, hat and vee, the adjoints, and the exact
/// check of a matrix. [`LieGroup`] forwards to them for a [`Backend`].
impl<B: FieldBackend> SE3<B> {
    /// The motion with this rotation and translation vector (not checked).
    pub fn from_parts(rotation: SO3<B>, translation: B::Vec3) -> Self {
        SE3 {
            rotation,
            translation,
        }
    }

    /// The rotation part `R`.
    pub fn rotation(&self) -> &SO3<B> {
        &self.rotation
    }

    /// The translation part `p`.
    pub fn translation(&self) -> &B::Vec3 {
        &self.translation
    }

    /// The homogeneous matrix, row-major.
    pub fn rows(&self) -> [[B::Scalar; 4]; 4] {
        let r = self.rotation.rows();
        let p = B::to_array3(&self.translation);
        let (z, o) = (B::Scalar::zero(), B::Scalar::one());
        [
            [r[0][0], r[0][1], r[0][2], p[0]],
            [r[1][0], r[1][1], r[1][2], p[1]],
            [r[2][0], r[2][1], r[2][2], p[2]],
            [z, z, z, o],
        ]
    }

    /// The motion of a homogeneous matrix, checked exactly with no tolerance: bottom row
    /// `[0, 0, 0, 1]` and the rotation block as [`SO3::from_matrix_exact`] checks it.
    pub fn from_matrix_exact(rows: [[B::Scalar; 4]; 4]) -> Result<Self> {
        if let Some(x) = rows.as_flattened().iter().find(|x| !x.is_number()) {
            return Err(Error::NonFinite {
                what: "the homogeneous matrix",
                value: x.to_f64_approx(),
            });
        }
        let (z, o) = (B::Scalar::zero(), B::Scalar::one());
        if rows[3] != [z, z, z, o] {
            return Err(Error::NotHomogeneous {
                row: rows[3].map(|x| x.to_f64_approx()),
            });
        }
        let r = std::array::from_fn(|i| [rows[i][0], rows[i][1], rows[i][2]]);
        Ok(Self::from_parts(
            SO3::from_matrix_exact(r)?,
            B::vec3(rows[0][3], rows[1][3], rows[2][3]),
        ))
    }

    /// The identity motion.
    pub fn identity() -> Self {
        Self::from_parts(
            SO3::identity(),
            B::vec3(Zero::zero(), Zero::zero(), Zero::zero()),
        )
    }

    /// `(R1, p1)(R2, p2) = (R1 R2, R1 p2 + p1)`.
    #[inline(always)]
    pub fn compose(&self, o: &Self) -> Self {
        Self::from_parts(
            self.rotation.compose(&o.rotation),
            B::add3(&self.rotation.act(&o.translation), &self.translation),
        )
    }

    /// [`SE3::compose`] with an `o` whose rotation is the identity matrix exactly, which the
    /// caller has checked: `(R1, p1)(I, p2) = (R1, R1 p2 + p1)`, without the matrix product.
    /// Equal to [`SE3::compose`] entry by entry for a finite `self` (the product's terms in
    /// the identity's exact zeros change no sum, up to the sign of a zero), and counted
    /// and corrected as [`SO3::compose`] counts and corrects its product.
    #[inline]
    pub(crate) fn compose_unrotated(&self, o: &Self) -> Self {
        Self::from_parts(
            self.rotation.with_product(
                self.rotation.matrix().clone(),
                o.rotation.products_since_reorthonormalization(),
            ),
            B::add3(&self.rotation.act(&o.translation), &self.translation),
        )
    }

    /// `(R, p)⁻¹ = (R^T, -R^T p)`.
    pub fn inverse(&self) -> Self {
        let ri = self.rotation.inverse();
        let p = B::scale3(&ri.act(&self.translation), -B::Scalar::one());
        Self::from_parts(ri, p)
    }

    /// The action `R x + p`.
    pub fn act(&self, x: &B::Vec3) -> B::Vec3 {
        B::add3(&self.rotation.act(x), &self.translation)
    }

    /// `xi^ = [[w^, v], [0, 0]]` (thesis eq. \[6\]; Solà eq. 169).
    pub fn hat(tau: &Twist<B>) -> Mat4<B> {
        tau.hat()
    }

    /// The vee of se(3), the inverse of [`SE3::hat`].
    pub fn vee(m: &Mat4<B>) -> Twist<B> {
        Twist::vee(m)
    }

    /// The homogeneous matrix as a [`Mat4`].
    pub fn to_matrix(&self) -> Mat4<B> {
        Mat4::from_rows(self.rows())
    }

    /// `Ad(R, p) = [[R, p^ R], [0, R]]` in the `[v; w]` order (Murray, Li & Sastry 1994,
    /// eq. 2.58; Solà Appendix D, in its order).
    pub fn adjoint(&self) -> Mat6<B> {
        let r = self.rotation.matrix().clone();
        let pr = B::mat3_mul(&skew::<B>(&self.translation), &r);
        Mat6::upper(r, pr)
    }

    /// `ad(v, w) = [[w^, v^], [0, w^]]`.
    pub fn small_adjoint(tau: &Twist<B>) -> Mat6<B> {
        Mat6::upper(skew::<B>(&tau.w), skew::<B>(&tau.v))
    }
}

impl<B: Backend> SE3<B> {
    /// The motion with this rotation and translation (checked: translation finite).
    pub fn from_rotation_translation(
        rotation: SO3<B>,
        translation: [B::Scalar; 3],
    ) -> Result<Self> {
        validate::check_lengths("the translation", &translation)?;
        Ok(Self::from_parts(
            rotation,
            B::vec3(translation[0], translation[1], translation[2]),
        ))
    }

    /// The motion of a homogeneous 4x4 matrix (rows), checked: finite, rotation block
    /// orthonormal within [`validate::default_tolerance`] with determinant +1, bottom row
    /// `[0, 0, 0, 1]` exactly.
    pub fn from_matrix(rows: [[B::Scalar; 4]; 4]) -> Result<Self> {
        validate::check_finite("the homogeneous matrix", rows.as_flattened())?;
        let (z, o) = (B::Scalar::zero(), B::Scalar::one());
        if rows[3] != [z, z, z, o] {
            return Err(Error::NotHomogeneous {
                row: rows[3].map(|x| x.to_f64_lossless()),
            });
        }
        let r = std::array::from_fn(|i| [rows[i][0], rows[i][1], rows[i][2]]);
        let rotation = SO3::from_matrix(r)?;
        validate::check_lengths("the translation", &[rows[0][3], rows[1][3], rows[2][3]])?;
        Ok(Self::from_parts(
            rotation,
            B::vec3(rows[0][3], rows[1][3], rows[2][3]),
        ))
    }

    /// The motion that rotates by `angle` about the unit `axis` through the origin, then
    /// translates by `translation` (checked like [`SO3::from_axis_angle`] and
    /// [`SE3::from_rotation_translation`]).
    pub fn from_axis_angle(
        axis: [B::Scalar; 3],
        angle: B::Scalar,
        translation: [B::Scalar; 3],
    ) -> Result<Self> {
        Self::from_rotation_translation(SO3::from_axis_angle(axis, angle)?, translation)
    }

    /// The pure translation by `p` (checked: finite).
    pub fn from_translation(p: [B::Scalar; 3]) -> Result<Self> {
        Self::from_rotation_translation(SO3::identity(), p)
    }
}

/// The block `Q(rho, phi)` of the SE(3) left Jacobian (Solà eq. 180; Barfoot & Furgale 2014,
/// eq. 102), coefficients with series branches near 0.
fn q_block<B: Backend>(rho: &B::Vec3, phi: &B::Vec3) -> B::Mat3 {
    let theta_sq = B::dot(phi, phi);
    let (p, w) = (skew::<B>(rho), skew::<B>(phi));
    let m = |a: &B::Mat3, b: &B::Mat3| B::mat3_mul(a, b);
    let add = |a: &B::Mat3, b: &B::Mat3| B::mat3_add(a, b);
    let wp = m(&w, &p);
    let pw = m(&p, &w);
    let wpw = m(&wp, &w);
    let wwp = m(&w, &wp);
    let pww = m(&pw, &w);
    let wpww = m(&wpw, &w);
    let wwpw = m(&w, &wpw);
    let c3 = theta_minus_sin_over_theta_cubed_from_sq(theta_sq);
    let c4 = se3_q_coefficient_4_from_sq(theta_sq);
    let c5 = se3_q_coefficient_5_from_sq(theta_sq);
    let half = B::Scalar::lit(0.5);
    let three = B::Scalar::lit(3.0);
    let t1 = B::mat3_scale(&p, half);
    let t2 = B::mat3_scale(&add(&add(&wp, &pw), &wpw), c3);
    let t3 = B::mat3_scale(
        &B::mat3_sub(&add(&wwp, &pww), &B::mat3_scale(&wpw, three)),
        -c4,
    );
    let t4 = B::mat3_scale(&add(&wpww, &wwpw), -half * (c4 - three * c5));
    add(&add(&t1, &t2), &add(&t3, &t4))
}

/// `[[J, Q], [0, J]]` and its inverse `[[J⁻¹, -J⁻¹ Q J⁻¹], [0, J⁻¹]]`.
fn jacobian_blocks<B: Backend>(j: B::Mat3, q: B::Mat3, inverse: Option<B::Mat3>) -> Mat6<B> {
    match inverse {
        None => Mat6::upper(j, q),
        Some(ji) => {
            let corner = B::mat3_scale(&B::mat3_mul(&B::mat3_mul(&ji, &q), &ji), -B::Scalar::one());
            Mat6::upper(ji, corner)
        }
    }
}

impl<B: Backend> LieGroup for SE3<B> {
    type Scalar = B::Scalar;
    type Tangent = Twist<B>;
    type Jacobian = Mat6<B>;
    type Matrix = Mat4<B>;
    type Point = B::Vec3;
    const NAME: &'static str = "SE(3)";

    fn identity() -> Self {
        SE3::identity()
    }

    /// [`SE3::compose`].
    #[inline(always)]
    fn compose(&self, o: &Self) -> Self {
        SE3::compose(self, o)
    }

    /// [`SE3::inverse`].
    fn inverse(&self) -> Self {
        SE3::inverse(self)
    }

    fn act(&self, x: &B::Vec3) -> B::Vec3 {
        SE3::act(self, x)
    }

    /// `exp((v, w)) = (exp(w), J_l(w) v)`, where the SO(3) left Jacobian is the `V(theta)` of
    /// Solà eqs. 172 and 174 (Lynch & Park 2017, eq. 3.88, in the order `(w, v)`).
    fn exp(tau: &Twist<B>) -> Self {
        // The coefficients once for both: R = I + a w^ + b w^2, V = I + b w^ + c w^2.
        // V v by two cross products, without forming V.
        let [a, b, c] = exp_coefficients_from_sq(B::dot(&tau.w, &tau.w));
        Self::from_parts(
            SO3::from_matrix_unchecked(so3::quadratic_in_skew::<B>(&tau.w, a, b)),
            so3::apply_quadratic_in_skew::<B>(&tau.w, b, c, &tau.v),
        )
    }

    /// `log(R, p) = (J_l⁻¹(phi) p, phi)` with `phi = log(R)` in `[0, pi]` (Solà Appendix D; Lynch & Park 2017, Sec. 3.3.3.2).
    ///
    /// Where the rotation's logarithm has the unit axis `a` and the angle `theta` apart (an
    /// angle between the series' branch and `2 pi / 3`), with `phi = theta a`:
    /// `J_l⁻¹ p = p - (theta / 2) a x p + k a x (a x p)`, with `k` Solà eq. 146's coefficient
    /// times `theta^2`: `1 - theta (1 + cos) / (2 sin)` from the logarithm's own `1 / sin`
    /// (no division; the cross products wait for the axis only, not for the angle), except
    /// below [`SERIES_THRESHOLD`](crate::lie::coefficients::SERIES_THRESHOLD), where that
    /// difference from 1 cancels (`k` is about `theta^2 / 12`) and `k` is `theta^2` times
    /// the coefficient's series. Elsewhere (the series' branch of the logarithm, angles
    /// above `2 pi / 3`), `J_l⁻¹(phi) p` with the coefficient of eq. 146 from `|phi|^2`.
    fn log(&self) -> Twist<B> {
        let phi = match self.rotation.log_parts() {
            so3::LogParts::Axis {
                axis,
                theta,
                cos,
                inv_sin,
            } => {
                let half = B::Scalar::lit(0.5);
                let theta_sq = theta * theta;
                let k = if in_series_branch(theta_sq) {
                    theta_sq * inverse_jacobian_coefficient_from_sq(theta_sq)
                } else {
                    B::Scalar::one() - theta * ((B::Scalar::one() + cos) * (inv_sin * half))
                };
                let v =
                    so3::apply_quadratic_in_skew::<B>(&axis, -(theta * half), k, &self.translation);
                return Twist {
                    v,
                    w: B::scale3(&axis, theta),
                };
            }
            so3::LogParts::Vector(phi) => phi.0,
        };
        let coefficient = inverse_jacobian_coefficient_from_sq(B::dot(&phi, &phi));
        // J_l^-1 p by two cross products, without forming J_l^-1.
        let v = so3::apply_quadratic_in_skew::<B>(
            &phi,
            -B::Scalar::lit(0.5),
            coefficient,
            &self.translation,
        );
        Twist { v, w: phi }
    }

    /// [`SE3::hat`] (thesis eq. \[6\]).
    fn hat(tau: &Twist<B>) -> Mat4<B> {
        SE3::hat(tau)
    }

    fn vee(m: &Mat4<B>) -> Twist<B> {
        SE3::vee(m)
    }

    fn to_matrix(&self) -> Mat4<B> {
        SE3::to_matrix(self)
    }

    /// [`SE3::adjoint`]: `Ad(R, p) = [[R, p^ R], [0, R]]`.
    fn adjoint(&self) -> Mat6<B> {
        SE3::adjoint(self)
    }

    /// [`SE3::small_adjoint`]: `ad(v, w) = [[w^, v^], [0, w^]]`.
    fn small_adjoint(tau: &Twist<B>) -> Mat6<B> {
        SE3::small_adjoint(tau)
    }

    /// `J_r(v, w) = [[J_r(w), Q(-v, -w)], [0, J_r(w)]]` (Solà eq. 179 and the note after
    /// it).
    fn right_jacobian(tau: &Twist<B>) -> Mat6<B> {
        let neg = tau.scale(-B::Scalar::one());
        let j = SO3::<B>::right_jacobian(&SO3Tangent(tau.w.clone())).0;
        jacobian_blocks(j, q_block::<B>(&neg.v, &neg.w), None)
    }

    /// The inverse of [`LieGroup::right_jacobian`], blockwise.
    fn right_jacobian_inverse(tau: &Twist<B>) -> Mat6<B> {
        let neg = tau.scale(-B::Scalar::one());
        let ji = SO3::<B>::right_jacobian_inverse(&SO3Tangent(tau.w.clone())).0;
        jacobian_blocks(ji.clone(), q_block::<B>(&neg.v, &neg.w), Some(ji))
    }

    /// `J_l(v, w) = [[J_l(w), Q(v, w)], [0, J_l(w)]]` (Solà eqs. 179-180), computed directly.
    fn left_jacobian(tau: &Twist<B>) -> Mat6<B> {
        jacobian_blocks(
            so3::left_jacobian::<B>(&tau.w),
            q_block::<B>(&tau.v, &tau.w),
            None,
        )
    }

    /// The inverse of [`LieGroup::left_jacobian`], blockwise.
    fn left_jacobian_inverse(tau: &Twist<B>) -> Mat6<B> {
        let ji = so3::left_jacobian_inverse::<B>(&tau.w);
        jacobian_blocks(ji.clone(), q_block::<B>(&tau.v, &tau.w), Some(ji))
    }
}

#[cfg(feature = "rand")]
impl<B: Backend> super::RandomGroup for SE3<B> {
    fn random<R: rand::Rng + ?Sized>(rng: &mut R) -> Self {
        let rotation = <SO3<B> as super::RandomGroup>::random(rng);
        let mut u = || B::Scalar::lit(2.0 * rng.random::<f64>() - 1.0);
        let t = B::vec3(u(), u(), u());
        Self::from_parts(rotation, t)
    }
}
