//! Twists `xi = (v, w)`, the elements of se(3) (thesis eq. \[2\]): the joint screws of a
//! kinematic chain, and the tangent of [`SE3`].
//!
//! A revolute joint with unit axis `w` through the point `r` has the twist
//! `xi = (-w x r, w)` (thesis eq. \[15\]; Murray, Li & Sastry 1994, eq. 2.38); a prismatic
//! joint along the unit direction `d` has `xi = (d, 0)`. The exponential `exp(xi^ theta)`
//! (eq. \[7\]) moves a body by the joint's motion through `theta`; the logarithm (eq. \[8\])
//! recovers `(xi, theta)` from a motion.

use crate::backend::Backend;
use crate::error::Result;
use crate::lie::matrix::{Mat4, TangentVector};
use crate::lie::se3::vee4;
use crate::lie::so3::{self, skew, SO3};
use crate::lie::{LieGroup, SE3};
use num_traits::{Float, One, Zero};

/// A twist `xi = (v, w)`: linear part `v`, angular part `w`, in the thesis's order (eq. \[2\]).
///
/// As the tangent of [`SE3`] its coordinates are `[v; w]`: coordinate `i < 3` is `v[i]`,
/// coordinate `3 + i` is `w[i]`.
///
/// ```
/// use screwkin::backend::Nalgebra;
/// use screwkin::twist::Twist;
/// use screwkin::lie::LieGroup;
/// // The Robonova-I hip roll: axis y through (2.5, 0, 0) (thesis eqs. [13], [14]).
/// let hip = Twist::<Nalgebra<f64>>::revolute([0.0, 1.0, 0.0], [2.5, 0.0, 0.0]).unwrap();
/// // A point on the axis is not moved by the joint.
/// let on_axis = hip.exp(0.7).act(&nalgebra::Vector3::new(2.5, 3.0, 0.0));
/// assert!((on_axis - nalgebra::Vector3::new(2.5, 3.0, 0.0)).norm() < 1e-15);
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct Twist<B: Backend> {
    /// The linear part `v`.
    pub v: B::Vec3,
    /// The angular part `w`.
    pub w: B::Vec3,
}

impl<B: Backend> Twist<B> {
    /// The twist with these parts (checked: finite).
    pub fn new(v: [B::Scalar; 3], w: [B::Scalar; 3]) -> Result<Self> {
        so3::check_finite("the twist", &[v, w].concat())?;
        Ok(Twist {
            v: B::vec3(v[0], v[1], v[2]),
            w: B::vec3(w[0], w[1], w[2]),
        })
    }

    /// The twist of a revolute joint with unit `axis` through `point`: `(-w x r, w)`
    /// (thesis eq. \[15\]). Checked: finite, axis not zero and of unit length within
    /// [`so3::default_tolerance`] (it is then re-normalised).
    pub fn revolute(axis: [B::Scalar; 3], point: [B::Scalar; 3]) -> Result<Self> {
        let w = so3::unit_axis::<B>("the joint axis", axis, so3::default_tolerance())?;
        so3::check_finite("the point on the joint axis", &point)?;
        let r = B::vec3(point[0], point[1], point[2]);
        let v = B::scale3(&B::cross(&w, &r), -B::Scalar::one());
        Ok(Twist { v, w })
    }

    /// The twist of a prismatic joint along the unit `direction`: `(d, 0)` (Murray, Li &
    /// Sastry 1994, eq. 2.41). Checked like [`Twist::revolute`].
    pub fn prismatic(direction: [B::Scalar; 3]) -> Result<Self> {
        let d = so3::unit_axis::<B>("the joint direction", direction, so3::default_tolerance())?;
        let z = B::Scalar::zero();
        Ok(Twist {
            v: d,
            w: B::vec3(z, z, z),
        })
    }

    /// The twist from `[v; w]` coordinates (this crate's, Pinocchio's order); not checked.
    pub fn from_vw_array(a: [B::Scalar; 6]) -> Self {
        Twist {
            v: B::vec3(a[0], a[1], a[2]),
            w: B::vec3(a[3], a[4], a[5]),
        }
    }

    /// The twist from `[w; v]` coordinates (Modern Robotics', pytransform3d's order); not
    /// checked.
    pub fn from_wv_array(a: [B::Scalar; 6]) -> Self {
        Twist {
            v: B::vec3(a[3], a[4], a[5]),
            w: B::vec3(a[0], a[1], a[2]),
        }
    }

    /// The `[v; w]` coordinates.
    pub fn to_vw_array(&self) -> [B::Scalar; 6] {
        let (v, w) = (B::to_array3(&self.v), B::to_array3(&self.w));
        [v[0], v[1], v[2], w[0], w[1], w[2]]
    }

    /// The `[w; v]` coordinates (Modern Robotics' order).
    pub fn to_wv_array(&self) -> [B::Scalar; 6] {
        let (v, w) = (B::to_array3(&self.v), B::to_array3(&self.w));
        [w[0], w[1], w[2], v[0], v[1], v[2]]
    }

    /// `xi^ = [[w^, v], [0, 0]]`, the twist as a 4x4 matrix of se(3) (thesis eq. \[6\]).
    pub fn hat(&self) -> Mat4<B> {
        let k = B::mat3_to_rows(&skew::<B>(&self.w));
        let v = B::to_array3(&self.v);
        let z = B::Scalar::zero();
        Mat4::from_rows([
            [k[0][0], k[0][1], k[0][2], v[0]],
            [k[1][0], k[1][1], k[1][2], v[1]],
            [k[2][0], k[2][1], k[2][2], v[2]],
            [z, z, z, z],
        ])
    }

    /// The twist of an se(3) matrix, the inverse of [`Twist::hat`] (reads the skew block's
    /// entries `(2,1)`, `(0,2)`, `(1,0)` and the last column).
    pub fn vee(m: &Mat4<B>) -> Self {
        let (v, w) = vee4::<B>(m);
        Twist { v, w }
    }

    /// The motion `exp(xi^ theta)` by the thesis's eq. \[7\] (Murray, Li & Sastry 1994,
    /// eqs. 2.32 and 2.36):
    ///
    /// - `w != 0`: rotation `e^{w^ theta}` (Rodrigues \[9\]) and translation
    ///   `(I - e^{w^ theta})(w x v) + w w^T v theta`, for unit `w`. A twist with `|w| != 1` is
    ///   first written as `|w|` times a unit twist, so any `w != 0` is valid.
    /// - `w = 0`: the pure translation `v theta`.
    ///
    /// The thesis prints the last term as `w w^ v theta`; its source has `w w^T v theta`,
    /// used here. `I - e^{w^ theta}` is formed as `-(sin [w]x + (1 - cos) [w]x^2)`, not by
    /// subtracting the rotation from `I`, and `1 - cos` as `2 sin^2(theta/2)`
    /// ([`so3::one_minus_cos`]), so that small angles and a small `|w|` lose no digits.
    pub fn exp(&self, theta: B::Scalar) -> SE3<B> {
        let n = B::norm(&self.w);
        if n == B::Scalar::zero() {
            return SE3::from_parts(SO3::identity(), B::scale3(&self.v, theta));
        }
        let inv = B::Scalar::one() / n;
        let (w, v, th) = (B::scale3(&self.w, inv), B::scale3(&self.v, inv), theta * n);
        let k = skew::<B>(&w);
        let i_minus_r = B::mat3_scale(
            &B::mat3_add(
                &B::mat3_scale(&k, th.sin()),
                &B::mat3_scale(&B::mat3_mul(&k, &k), so3::one_minus_cos(th)),
            ),
            -B::Scalar::one(),
        );
        let rotation = SO3::from_matrix_unchecked(B::mat3_sub(&B::mat3_identity(), &i_minus_r));
        let p = B::add3(
            &B::mat3_mul_vec(&i_minus_r, &B::cross(&w, &v)),
            &B::scale3(&w, B::dot(&w, &v) * th),
        );
        SE3::from_parts(rotation, p)
    }

    /// The logarithm of a motion (thesis eq. \[8\]; Murray, Li & Sastry 1994, Prop. 2.9):
    /// the twist `xi` and magnitude `theta >= 0` with `exp(xi^ theta) = g`.
    ///
    /// - A rotation (angle in `(0, pi]`): `|w| = 1` and `theta` the rotation angle.
    /// - A pure translation `p != 0`: `w = 0`, `v = p / |p|`, `theta = |p|`.
    /// - The identity: the zero twist and `theta = 0`.
    ///
    /// Computed from [`SE3::log`] (which is accurate for every angle), normalised.
    pub fn log(g: &SE3<B>) -> (Self, B::Scalar) {
        let tau = g.log();
        let angle = B::norm(&tau.w);
        let theta = if angle > B::Scalar::zero() {
            angle
        } else {
            B::norm(&tau.v)
        };
        if theta == B::Scalar::zero() {
            return (tau, theta);
        }
        (tau.scale(B::Scalar::one() / theta), theta)
    }
}

impl<B: Backend> TangentVector for Twist<B> {
    type Scalar = B::Scalar;
    const DIM: usize = 6;
    fn from_fn(mut f: impl FnMut(usize) -> B::Scalar) -> Self {
        let v = B::vec3(f(0), f(1), f(2));
        let w = B::vec3(f(3), f(4), f(5));
        Twist { v, w }
    }
    fn coord(&self, i: usize) -> B::Scalar {
        if i < 3 {
            B::to_array3(&self.v)[i]
        } else {
            B::to_array3(&self.w)[i - 3]
        }
    }
    fn add(&self, o: &Self) -> Self {
        Twist {
            v: B::add3(&self.v, &o.v),
            w: B::add3(&self.w, &o.w),
        }
    }
    fn sub(&self, o: &Self) -> Self {
        Twist {
            v: B::sub3(&self.v, &o.v),
            w: B::sub3(&self.w, &o.w),
        }
    }
    fn scale(&self, s: B::Scalar) -> Self {
        Twist {
            v: B::scale3(&self.v, s),
            w: B::scale3(&self.w, s),
        }
    }
}
