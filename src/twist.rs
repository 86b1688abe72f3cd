//! Twists `xi = (v, w)`, the elements of se(3) (thesis eq. \[2\]): the joint screws of a
//! kinematic chain, and the tangent of [`SE3`].
//!
//! A revolute joint with unit axis `w` through the point `r` has the twist
//! `xi = (-w x r, w)` (thesis eq. \[15\]; Murray, Li & Sastry 1994, eq. 2.38); a prismatic
//! joint along the unit direction `d` has `xi = (d, 0)`. The exponential `exp(xi^ theta)`
//! (eq. \[7\]) moves a body by the joint's motion through `theta`; the logarithm (eq. \[8\])
//! recovers `(xi, theta)` from a motion.

use crate::backend::{Backend, Field, FieldBackend, Real};
use crate::error::{Error, Result};
use crate::lie::coefficients;
use crate::lie::so3::{self, SO3};
use crate::lie::{LieGroup, TangentVector, SE3};
use crate::validate;
use num_traits::{Float, One, Zero};

pub use crate::lie::Twist;

/// `exp(xi^ theta)` for a unit `w` from `sin(theta)`, `1 - cos(theta)` and `theta` (eq.
/// \[7\]): rotation `I + s [w]x + (1 - c) [w]x^2`, translation `(I - R)(w x v) + w w^T v
/// theta`, with `I - R` formed directly and `R = I - (I - R)` from it (9 subtractions, not
/// a second set of 15 products).
fn unit_motion<B: FieldBackend>(
    w: &B::Vec3,
    v: &B::Vec3,
    sin: B::Scalar,
    one_minus_cos: B::Scalar,
    theta: B::Scalar,
) -> SE3<B> {
    let zero = B::Scalar::zero();
    let i_minus_r = so3::skew_quadratic::<B>(w, zero, -sin, -one_minus_cos);
    let rotation = SO3::from_matrix_unchecked(B::mat3_sub(&B::mat3_identity(), &i_minus_r));
    let p = B::add3(
        &B::mat3_mul_vec(&i_minus_r, &B::cross(w, v)),
        &B::scale3(w, B::dot(w, v) * theta),
    );
    SE3::from_parts(rotation, p)
}

/// The joint motion from `(cos, sin)`, a polynomial, for any [`FieldBackend`] (exact scalars
/// included).
impl<B: FieldBackend> Twist<B> {
    /// The motion of a revolute twist (unit `w`, `w . v = 0`, as [`Twist::revolute`] builds
    /// it) from the cosine `c` and sine `s` of its angle: eq. \[7\] without its `w w^T v
    /// theta` term (zero for such a twist), a polynomial in `(c, s)`. On exact scalars (a
    /// rational `(c, s)` from a Pythagorean triple, `backend::exact`) it is exact. Errors
    /// unless every input is a number, `|w| = 1`, `w . v = 0` (relative to `1 + |v|^2`) and
    /// `c^2 + s^2 = 1`, to rounding ([`Field::is_negligible`]: within `64 eps` for a float,
    /// exactly for an exact scalar).
    pub fn exp_from_cos_sin(&self, c: B::Scalar, s: B::Scalar) -> Result<SE3<B>> {
        let one = B::Scalar::one();
        let inputs = [B::to_array3(&self.v), B::to_array3(&self.w), [c, s, one]];
        if let Some(x) = inputs.as_flattened().iter().find(|x| !x.is_number()) {
            return Err(Error::NonFinite {
                what: "the revolute twist or its (cos, sin)",
                value: x.to_f64_approx(),
            });
        }
        let checks = [
            (
                "|w|^2 - 1 of the revolute twist",
                B::dot(&self.w, &self.w) - one,
            ),
            (
                "w . v / (1 + |v|^2) of the revolute twist",
                B::dot(&self.w, &self.v) / (one + B::dot(&self.v, &self.v)),
            ),
            ("c^2 + s^2 - 1 of the angle", c * c + s * s - one),
        ];
        for (what, x) in checks {
            if !x.is_negligible() {
                return Err(Error::OutOfRange {
                    what,
                    value: x.to_f64_approx(),
                    valid: "0 (to rounding)",
                });
            }
        }
        Ok(unit_motion::<B>(
            &self.w,
            &self.v,
            s,
            one - c,
            B::Scalar::zero(),
        ))
    }
}

/// The screw constructors and the joint motion of a twist (Murray, Li & Sastry 1994,
/// Sec. 2.3).
impl<B: Backend> Twist<B> {
    /// The twist of a revolute joint with unit `axis` through `point`: `(-w x r, w)`
    /// (thesis eq. \[15\]). Checked: finite, axis not zero and of unit length within
    /// [`validate::default_tolerance`] (it is then re-normalised).
    pub fn revolute(axis: [B::Scalar; 3], point: [B::Scalar; 3]) -> Result<Self> {
        let w = validate::unit_axis::<B>("the joint axis", axis, validate::default_tolerance())?;
        validate::check_lengths("the point on the joint axis", &point)?;
        let r = B::vec3(point[0], point[1], point[2]);
        let v = B::scale3(&B::cross(&w, &r), -B::Scalar::one());
        Ok(Twist { v, w })
    }

    /// The twist of a prismatic joint along the unit `direction`: `(d, 0)` (Murray, Li &
    /// Sastry 1994, eq. 2.41). Checked like [`Twist::revolute`].
    pub fn prismatic(direction: [B::Scalar; 3]) -> Result<Self> {
        let d = validate::unit_axis::<B>(
            "the joint direction",
            direction,
            validate::default_tolerance(),
        )?;
        let z = B::Scalar::zero();
        Ok(Twist {
            v: d,
            w: B::vec3(z, z, z),
        })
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
    /// subtracting the rotation from `I`, and `1 - cos` as `2 sin^2(theta/2)`, so that small
    /// angles and a small `|w|` lose no digits; `sin` and `1 - cos` come from one `sin_cos` of
    /// the half angle ([`coefficients::sin_and_one_minus_cos`]).
    pub fn exp(&self, theta: B::Scalar) -> SE3<B> {
        let n_sq = B::dot(&self.w, &self.w);
        if n_sq.is_exactly_one() {
            // A unit axis (every joint of a checked chain whose axis is exactly of unit
            // length): the scaling below would be by 1, exactly; skipped.
            let (sin, one_minus_cos) = coefficients::sin_and_one_minus_cos(theta);
            return unit_motion::<B>(&self.w, &self.v, sin, one_minus_cos, theta);
        }
        let n = n_sq.sqrt();
        if n == B::Scalar::zero() {
            return SE3::from_parts(SO3::identity(), B::scale3(&self.v, theta));
        }
        let inv = B::Scalar::one() / n;
        let (w, v, th) = (B::scale3(&self.w, inv), B::scale3(&self.v, inv), theta * n);
        let (sin, one_minus_cos) = coefficients::sin_and_one_minus_cos(th);
        unit_motion::<B>(&w, &v, sin, one_minus_cos, th)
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
