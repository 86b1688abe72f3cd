//! Twists `xi = (v, w)`, the elements of se(3) (thesis eq. \[2\]): the joint screws of a
//! kinematic chain, and the tangent of [`SE3`].
//!
//! A revolute joint with unit axis `w` through the point `r` has the twist
//! `xi = (-w x r, w)` (thesis eq. \[15\]; Murray, Li & Sastry 1994, eq. 2.38); a prismatic
//! joint along the unit direction `d` has `xi = (d, 0)`. The exponential `exp(xi^ theta)`
//! (eq. \[7\]) moves a body by the joint's motion through `theta`; the logarithm (eq. \[8\])
//! recovers `(xi, theta)` from a motion.
//!
//! ```
//! use screwkin::prelude::*;
//! // The Robonova's knee: axis x through (2.5, 2.9, -10) cm (thesis eq. [14]).
//! let knee = TwistF64::revolute([1.0, 0.0, 0.0], [2.5, 2.9, -10.0]).unwrap();
//! // Its screw (-w x r, w) = ((0, -10, -2.9), (1, 0, 0)) (thesis eq. [15]).
//! assert_eq!(knee.to_vw_array(), [0.0, -10.0, -2.9, 1.0, 0.0, 0.0]);
//! // A point on the axis does not move; the foot turns about it.
//! let g = knee.exp(0.5);
//! let on_axis = nalgebra::Vector3::new(2.5, 2.9, -10.0);
//! assert!((g.act(&on_axis) - on_axis).norm() < 1e-14);
//! // The logarithm gives the screw and the angle back (eq. [8]).
//! let (xi, theta) = TwistF64::log(&g);
//! assert!((theta - 0.5).abs() < 1e-15 && xi.max_abs_diff(&knee) < 1e-14);
//! // A prismatic joint: (d, 0); a non-unit axis is refused.
//! assert!(TwistF64::prismatic([0.0, 0.0, 1.0]).is_ok());
//! assert!(TwistF64::revolute([2.0, 0.0, 0.0], [0.0; 3]).is_err());
//! ```

use crate::backend::{Backend, Field, FieldBackend};
use crate::error::{Error, Result};
use crate::lie::coefficients;
use crate::lie::so3::SO3;
use crate::lie::{LieGroup, TangentVector, SE3};
use crate::validate;
use num_traits::{Float, One, Zero};

pub use crate::lie::Twist;

mod exp;
use exp::unit_motion;
pub(crate) use exp::TwistExp;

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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::backend::Nalgebra;
    #[cfg(feature = "dual")]
    use crate::backend::{dual::Dual, Arrays};
    use proptest::prelude::*;

    type B = Nalgebra<f64>;
    #[cfg(feature = "dual")]
    type D = Arrays<Dual<f64>>;

    fn twist<K: FieldBackend>(v: [K::Scalar; 3], w: [K::Scalar; 3]) -> Twist<K> {
        Twist {
            v: K::vec3(v[0], v[1], v[2]),
            w: K::vec3(w[0], w[1], w[2]),
        }
    }

    /// The twists a chain holds and more: a unit axis with `w . v = 0` (a revolute joint), a
    /// unit axis with `w . v != 0` (a screw), an axis of length 1e-3 to 1e3 (not normalised),
    /// and `w = 0` (a prismatic joint).
    fn any_twist() -> impl Strategy<Value = ([f64; 3], [f64; 3])> {
        let unit = prop::array::uniform3(-1.0..1.0f64)
            .prop_filter("not too short", |w| {
                w.iter().map(|x| x * x).sum::<f64>() > 1e-2
            })
            .prop_map(|w| {
                let n = w.iter().map(|x| x * x).sum::<f64>().sqrt();
                w.map(|x| x / n)
            });
        let v = prop::array::uniform3(-30.0..30.0f64);
        (unit, v, 0..4usize, -3.0..3.0f64).prop_map(|(w, v, kind, exponent)| match kind {
            // v made normal to w: a revolute joint's twist.
            0 => {
                let wv: f64 = (0..3).map(|i| w[i] * v[i]).sum();
                (std::array::from_fn(|i| v[i] - wv * w[i]), w)
            }
            1 => (v, w),
            2 => (v, w.map(|x| x * 10f64.powf(exponent))),
            _ => (v, [0.0; 3]),
        })
    }

    /// An axis so short that `1 / |w|^2` overflows: the prepared exponential is still
    /// [`Twist::exp`] (finite), not a division by zero's infinities.
    #[test]
    fn a_tiny_axis_is_the_twists_exponential() {
        for n in [1e-160, 1e-200, 5e-324] {
            let t = twist::<B>([0.0, -3.0, 1.0], [n, 0.0, n]);
            let (got, want) = (TwistExp::new(&t).exp(0.7).rows(), t.exp(0.7).rows());
            assert!(want.as_flattened().iter().all(|x| x.is_finite()));
            assert_eq!(got, want, "|w| about {n}");
        }
    }

    proptest! {
        /// The prepared exponential is [`Twist::exp`]: every entry within 1e-13 of
        /// `1 + |v| |theta|` (the size of the translation).
        #[test]
        fn the_prepared_exponential_is_the_twists((v, w) in any_twist(), theta in -10.0..10.0f64) {
            let t = twist::<B>(v, w);
            let (got, want) = (TwistExp::new(&t).exp(theta).rows(), t.exp(theta).rows());
            let size = 1.0 + v.iter().map(|x| x * x).sum::<f64>().sqrt() * theta.abs();
            for (g, x) in got.as_flattened().iter().zip(want.as_flattened()) {
                prop_assert!((g - x).abs() <= 1e-13 * size, "{got:?} against {want:?}");
            }
        }
    }

    /// A twist `(v, w)` and an angle.
    type Part<S> = ([S; 3], [S; 3], S);

    /// A pose holding up to 39 products (so that the products' count and its correction
    /// every 32 are exercised too): the product of the exponentials of the parts.
    fn some_pose<K: Backend>(parts: &[Part<K::Scalar>]) -> SE3<K> {
        parts.iter().fold(SE3::identity(), |g, (v, w, t)| {
            g.compose(&twist::<K>(*v, *w).exp(*t))
        })
    }

    /// A coordinate axis `+-e_k` with an arbitrary `v` (a revolute joint's when `v . w = 0`,
    /// else a screw's).
    fn coordinate_twist() -> impl Strategy<Value = ([f64; 3], [f64; 3])> {
        (
            0..3usize,
            prop::bool::ANY,
            prop::array::uniform3(-30.0..30.0f64),
            prop::bool::ANY,
        )
            .prop_map(|(k, negative, mut v, revolute)| {
                let mut w = [0.0; 3];
                w[k] = if negative { -1.0 } else { 1.0 };
                if revolute {
                    v[k] = 0.0;
                }
                (v, w)
            })
    }

    fn pose_parts() -> impl Strategy<Value = Vec<([f64; 3], [f64; 3], f64)>> {
        prop::collection::vec(
            (any_twist(), -3.0..3.0f64).prop_map(|((v, w), t)| (v, w, t)),
            0..40,
        )
    }

    /// Every coordinate axis and sign, for certain (the property test below draws them at
    /// random): the written-out product is the full one, `==` entry by entry.
    #[test]
    fn the_product_after_a_pose_is_the_full_product_for_each_axis_and_sign() {
        let g = some_pose::<B>(&[
            ([1.0, -2.0, 0.5], [0.3, 0.4, -0.2], 0.9),
            ([0.0, 3.0, -1.0], [0.0, 0.6, 0.8], -1.7),
        ]);
        for k in 0..3 {
            for sign in [1.0, -1.0] {
                let mut w = [0.0; 3];
                w[k] = sign;
                // A screw's (v . w != 0) and a revolute joint's (v_k = 0).
                let mut revolute = [2.5, -19.0, 4.0];
                revolute[k] = 0.0;
                for v in [[2.5, -19.0, 4.0], revolute] {
                    let prepared = TwistExp::new(&twist::<B>(v, w));
                    assert_eq!(prepared.written_out(), Some(k));
                    // Written out indeed (its results alone could not tell: they are the
                    // full formula's).
                    assert_eq!(prepared.planar(0.7).map(|(axis, _)| axis), Some(k));
                    for theta in [0.7, -2.9, 1e-9, 3.1] {
                        let got = prepared.compose_after(&g, theta);
                        let want = g.compose(&prepared.exp_in_full(theta));
                        assert_eq!(
                            got.rows(),
                            want.rows(),
                            "axis {k}, sign {sign}, {v:?}, {theta}"
                        );
                        let (got, want) = (prepared.exp(theta), prepared.exp_in_full(theta));
                        assert_eq!(
                            got.rows(),
                            want.rows(),
                            "exp: axis {k}, sign {sign}, {v:?}, {theta}"
                        );
                    }
                }
            }
        }
    }

    /// The product is written out for the coordinate axes of constant entries only.
    #[test]
    fn the_product_is_written_out_for_constant_coordinate_axes_only() {
        for k in 0..3 {
            for sign in [1.0, -1.0] {
                let mut w = [0.0; 3];
                w[k] = sign;
                let t = twist::<B>([0.5, -2.0, 3.0], w);
                assert_eq!(TwistExp::new(&t).written_out(), Some(k), "{w:?}");
                let twice = twist::<B>([0.5, -2.0, 3.0], w.map(|x| 2.0 * x));
                assert_eq!(TwistExp::new(&twice).written_out(), None);
            }
        }
        for w in [[0.6, 0.8, 0.0], [0.0; 3], [1.0, 1e-300, 0.0]] {
            let prepared = TwistExp::new(&twist::<B>([0.5, -2.0, 3.0], w));
            assert_eq!(prepared.written_out(), None);
            assert!(prepared.planar(0.7).is_none());
        }
        // A coordinate axis whose translation constants are not numbers (no chain holds
        // one: its twists are checked finite) lacks the exact zeros the written-out
        // translation drops.
        let w = [1.0, 0.0, 0.0];
        for v in [[f64::INFINITY, 0.0, 0.0], [0.0, f64::NAN, 1.0]] {
            assert_eq!(
                TwistExp::new(&twist::<B>(v, w)).written_out(),
                None,
                "{v:?}"
            );
        }
        #[cfg(feature = "dual")]
        {
            let dual = |re: f64, eps: f64| Dual(num_dual::Dual::new(re, eps));
            let v = [0.5, -2.0, 3.0].map(|x| dual(x, 0.3));
            for k in 0..3 {
                for sign in [1.0, -1.0] {
                    // Of derivative 0 but for at most one entry, the axis's or another's.
                    for moving in [None, Some(k), Some((k + 1) % 3), Some((k + 2) % 3)] {
                        let w = std::array::from_fn(|m| {
                            let value = if m == k { sign } else { 0.0 };
                            dual(value, if moving == Some(m) { 0.7 } else { 0.0 })
                        });
                        let got = TwistExp::new(&twist::<D>(v, w)).written_out();
                        let want = if moving.is_none() { Some(k) } else { None };
                        assert_eq!(got, want, "axis {k}, sign {sign}, moving {moving:?}");
                    }
                }
            }
        }
    }

    proptest! {
        /// `g exp(xi^ theta)` written out for a coordinate axis is the full product, entry
        /// by entry (`==`: equal but for the sign of a zero), and holds the same count of
        /// products; for any other axis it is the full product. The same for `exp(xi^
        /// theta)` alone.
        #[test]
        fn the_product_after_a_pose_is_the_full_product(
            (v, w) in prop_oneof![coordinate_twist(), any_twist()],
            parts in pose_parts(),
            theta in -10.0..10.0f64,
        ) {
            let g = some_pose::<B>(&parts);
            let t = twist::<B>(v, w);
            let prepared = TwistExp::new(&t);
            let (got, want) = (prepared.compose_after(&g, theta), g.compose(&prepared.exp_in_full(theta)));
            prop_assert_eq!(got.rows(), want.rows());
            prop_assert_eq!(prepared.exp(theta).rows(), prepared.exp_in_full(theta).rows());
            prop_assert_eq!(
                got.rotation().products_since_reorthonormalization(),
                want.rotation().products_since_reorthonormalization()
            );
        }
    }

    // Dual numbers (feature `dual`, which the tests enable).
    #[cfg(feature = "dual")]
    proptest! {
        /// The same on dual numbers, derivatives included: along the angle and the pose (a
        /// coordinate axis of derivative 0, written out), and along the axis too (an axis of
        /// value `+-e_k` and derivative not 0, which must not be written out: the product
        /// would drop the axis's derivative).
        #[test]
        fn the_product_after_a_pose_is_the_full_product_on_dual_numbers(
            (v, w) in coordinate_twist(),
            parts in pose_parts(),
            dw in prop::array::uniform3(-1.0..1.0f64),
            moving_axis in prop::bool::ANY,
            theta in -10.0..10.0f64,
        ) {
            let dual = |re: f64, eps: f64| Dual(num_dual::Dual::new(re, eps));
            let dual_parts: Vec<_> = parts
                .iter()
                .map(|(v, w, t)| (v.map(|x| dual(x, 0.1)), w.map(|x| dual(x, 0.0)), dual(*t, -0.2)))
                .collect();
            let g = some_pose::<D>(&dual_parts);
            let t = twist::<D>(
                v.map(|x| dual(x, 0.3)),
                std::array::from_fn(|i| dual(w[i], if moving_axis { dw[i] } else { 0.0 })),
            );
            let th = dual(theta, 0.5);
            let got = TwistExp::new(&t).compose_after(&g, th).rows();
            let want = g.compose(&TwistExp::new(&t).exp_in_full(th)).rows();
            for (a, b) in got.as_flattened().iter().zip(want.as_flattened()) {
                prop_assert_eq!(a.0.re, b.0.re);
                prop_assert_eq!(a.0.eps, b.0.eps, "{:?} against {:?}", got, want);
            }
            let got = TwistExp::new(&t).exp(th).rows();
            let want = TwistExp::new(&t).exp_in_full(th).rows();
            for (a, b) in got.as_flattened().iter().zip(want.as_flattened()) {
                prop_assert_eq!(a.0.re, b.0.re);
                prop_assert_eq!(a.0.eps, b.0.eps, "exp: {:?} against {:?}", got, want);
            }
        }
    }

    // Dual numbers (feature `dual`, which the tests enable).
    #[cfg(feature = "dual")]
    proptest! {
        /// And so is its derivative, on dual numbers, along a direction in the twist and the
        /// angle together (of an axis not exactly of unit length, so that the normalisation is
        /// differentiated too).
        #[test]
        fn its_derivative_is_the_twists(
            (v, w) in any_twist(),
            dv in prop::array::uniform3(-1.0..1.0f64),
            dw in prop::array::uniform3(-1.0..1.0f64),
            theta in -10.0..10.0f64,
        ) {
            let dual = |re: f64, eps: f64| Dual(num_dual::Dual::new(re, eps));
            let t = twist::<D>(
                std::array::from_fn(|i| dual(v[i], dv[i])),
                std::array::from_fn(|i| dual(w[i], if w == [0.0; 3] { 0.0 } else { dw[i] })),
            );
            let th = dual(theta, 0.5);
            let (got, want) = (TwistExp::new(&t).exp(th).rows(), t.exp(th).rows());
            let size = 1.0 + v.iter().map(|x| x * x).sum::<f64>().sqrt() * (1.0 + theta.abs());
            // A derivative through the normalisation by |w| = n is amplified by up to about
            // 1 / n (a short axis) or n (a long one).
            let n = w.iter().map(|x| x * x).sum::<f64>().sqrt();
            let amplified = if n > 0.0 { size * (n + 1.0 / n) } else { size };
            for (g, x) in got.as_flattened().iter().zip(want.as_flattened()) {
                prop_assert!((g.0.re - x.0.re).abs() <= 1e-13 * size);
                prop_assert!((g.0.eps - x.0.eps).abs() <= 1e-13 * amplified, "{g:?} {x:?}");
            }
        }
    }
}
