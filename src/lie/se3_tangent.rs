//! The tangent of SE(3): the twist `xi = (v, w)`, an element of se(3) in coordinates
//! (thesis eq. \[2\]), with its hat \[6\] and vee and the conversions between the two
//! coordinate orders. The screw constructors of joints (revolute \[15\], prismatic), the
//! exponential of a joint's motion \[7\] and the logarithm \[8\] are in [`crate::twist`],
//! downstream of this module.

use super::matrix::{Mat4, TangentVector};
use super::so3::{skew, unskew};
use crate::backend::{Backend, Field, FieldBackend};
use crate::error::Result;
use crate::validate;
use num_traits::{One, Zero};

/// A twist `xi = (v, w)`: linear part `v`, angular part `w`, in the thesis's order (eq. \[2\]).
///
/// As the tangent of [`SE3`](super::SE3) its coordinates are `[v; w]`: coordinate `i < 3` is `v[i]`,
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
pub struct Twist<B: FieldBackend> {
    /// The linear part `v`.
    pub v: B::Vec3,
    /// The angular part `w`.
    pub w: B::Vec3,
}

impl<B: Backend> Twist<B> {
    /// The twist with these parts (checked: finite).
    pub fn new(v: [B::Scalar; 3], w: [B::Scalar; 3]) -> Result<Self> {
        validate::check_lengths("the twist", &[v, w].concat())?;
        Ok(Twist {
            v: B::vec3(v[0], v[1], v[2]),
            w: B::vec3(w[0], w[1], w[2]),
        })
    }
}

/// The coordinates, hat and vee of a twist, for any [`FieldBackend`] (exact scalars
/// included).
impl<B: FieldBackend> Twist<B> {
    /// The twist of a revolute joint with axis `w` through the point `r`, `(-w x r, w)`
    /// (thesis eq. \[15\]), not checked: a polynomial in `(w, r)`, for exact scalars. (For
    /// floating point use [`Twist::revolute`](crate::twist), which checks and normalises the
    /// axis.)
    pub fn revolute_unchecked(w: [B::Scalar; 3], r: [B::Scalar; 3]) -> Self {
        let (w, r) = (B::vec3(w[0], w[1], w[2]), B::vec3(r[0], r[1], r[2]));
        let v = B::scale3(&B::cross(&w, &r), -B::Scalar::one());
        Twist { v, w }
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
}

impl<B: FieldBackend> TangentVector for Twist<B> {
    type Scalar = B::Scalar;
    const DIM: usize = 6;
    fn from_fn(mut f: impl FnMut(usize) -> B::Scalar) -> Self {
        let v = B::vec3(f(0), f(1), f(2));
        let w = B::vec3(f(3), f(4), f(5));
        Twist { v, w }
    }
    fn coord(&self, i: usize) -> B::Scalar {
        match i {
            0..=2 => B::to_array3(&self.v)[i],
            3..=5 => B::to_array3(&self.w)[i - 3],
            _ => B::Scalar::invalid(),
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

/// The `[v; w]` coordinates of an se(3) matrix `[[w^, v], [0, 0]]`.
fn vee4<B: FieldBackend>(m: &Mat4<B>) -> (B::Vec3, B::Vec3) {
    let r = m.rows();
    let w = unskew::<B>(&B::mat3_from_rows(std::array::from_fn(|i| {
        [r[i][0], r[i][1], r[i][2]]
    })));
    (B::vec3(r[0][3], r[1][3], r[2][3]), w)
}
