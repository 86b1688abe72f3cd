//! The scalar types the algorithms are generic over: a [`Field`] for the polynomial parts of
//! the library, and a [`Real`] for the rest.
//!
//! The polynomial parts (compose, inverse and act, hat and vee, `Ad` and `ad`, the Rodrigues
//! form of a joint motion given `(cos, sin)`, PK1's `atan2` arguments, products of
//! exponentials) use only `+ - * /` and are written for a [`Field`] scalar, so that they run
//! on exact numbers (`backend::exact`, feature `exact`) as well as on floating point. The
//! transcendental parts (exp, log, the Jacobians' coefficients, the subproblems' square roots
//! and `atan2`, every tolerance) need a [`Real`] scalar: a [`Field`] that is also a
//! [`num_traits::Float`]. The crate implements both for `f64` and `f32` (and, feature `dual`,
//! for dual numbers). Tolerances throughout are expressed as multiples of
//! [`Real::EPSILON`], so that a law checked at `1e-12` for `f64` is checked at the
//! corresponding precision for `f32`.

use std::fmt::{Debug, Display};
use std::iter::Sum;
use std::ops::{Add, AddAssign, Div, DivAssign, Mul, MulAssign, Neg, Sub, SubAssign};

/// A field scalar: exact or rounded `+ - * /`, the constants 0 and 1, and literals. Enough
/// for the polynomial parts of the library (see the [module documentation](self)).
///
/// A field scalar may have a value "not a number" (a division by zero, an overflow of an
/// exact type, NaN of a float), which [`Field::invalid`] returns and which is unequal to
/// everything.
pub trait Field:
    Copy
    + Debug
    + PartialEq
    + Send
    + Sync
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
    + num_traits::Zero
    + num_traits::One
    + Sum
    + AddAssign
    + SubAssign
    + MulAssign
    + DivAssign
    + 'static
{
    /// The type's name, for example `"f64"`, for reports.
    const NAME: &'static str;

    /// Converts a literal (or any `f64`) to this scalar: rounded to nearest for a float,
    /// exactly (as the dyadic fraction that every finite `f64` is) for an exact type.
    fn lit(x: f64) -> Self;

    /// The value "not a number" (NaN for a float), for an undefined result (for example a
    /// coordinate index out of range).
    fn invalid() -> Self;

    /// Whether the value is zero to this scalar's rounding, for a quantity of size about 1
    /// (the departure of a unit norm, of `c^2 + s^2`, of an entry of `R^T R`, from its exact
    /// value): `|x| <= 64 EPSILON` for a float, `x == 0` for an exact type; never for "not
    /// a number".
    fn is_negligible(self) -> bool;

    /// Whether the value is a number: finite for a float, not "not a number" for an exact
    /// type.
    fn is_number(self) -> bool;

    /// The value as the nearest `f64`, for error reports (a prime-field element reports its
    /// representative in `[0, p)`; "not a number" reports NaN).
    fn to_f64_approx(self) -> f64;

    /// Whether the value is exactly 1 and has no other part (for a dual number: value 1 and
    /// derivative 0). The test under which a fast path may skip a division or a scaling by
    /// the value and give the same result, derivatives included; `==` does not do for a dual
    /// number, whose comparison reads its value only. By default `false`, which only turns
    /// such fast paths off: a scalar type of one's own stays correct without implementing it.
    fn is_exactly_one(self) -> bool {
        false
    }

    /// Whether the value is exactly 0 (either sign) and has no other part (for a dual number:
    /// value 0 and derivative 0): the test under which a fast path may skip a factor that is
    /// then the identity, such as a joint's exponential at angle 0 in forward kinematics,
    /// derivatives included. By default `false`, like [`Field::is_exactly_one`].
    fn is_exactly_zero(self) -> bool {
        false
    }
}

/// A real floating-point scalar: the arithmetic, elementary functions and constants the
/// kinematics needs.
///
/// A [`Field`] that is also a [`num_traits::Float`]; adds the machine epsilon as a constant,
/// lossless conversion to `f64`, and ulp stepping (used by the branch-threshold tests).
pub trait Real:
    Field
    + num_traits::Float
    + num_traits::FloatConst
    + Debug
    + Display
    + std::fmt::LowerExp
    + Default
    + Send
    + Sync
    + Sum
    + AddAssign
    + SubAssign
    + MulAssign
    + DivAssign
    + 'static
{
    /// Machine epsilon: the gap between 1 and the next representable number.
    const EPSILON: Self;
    /// Converts to `f64` exactly (every `f32` is an `f64`).
    fn to_f64_lossless(self) -> f64;

    /// The next representable value towards +infinity.
    fn next_up_ulp(self) -> Self;

    /// The next representable value towards -infinity.
    fn next_down_ulp(self) -> Self;

    /// Whether `self` is finite with magnitude at most the finite `limit`. A plain float
    /// ([`Real::IS_PLAIN`]) needs only `|self| <= limit`, false for NaN and for either
    /// infinity; any other scalar is asked [`num_traits::Float::is_finite`] too (which on a
    /// dual number covers the derivative).
    #[inline]
    fn is_finite_within(self, limit: Self) -> bool {
        (Self::IS_PLAIN || self.is_finite()) && self.abs() <= limit
    }

    /// `true` for `f64` and `f32`, whose value is all a number holds; `false`, the default,
    /// for a scalar that carries more, such as a dual number's derivative. Only where it is
    /// `true` may code take a faster branch whose results agree with the other branch's in
    /// value but not in their derivatives ([`crate::subproblems::pk2`]'s form of the
    /// intermediate point where the radii are equal to rounding).
    const IS_PLAIN: bool = false;
}

macro_rules! impl_real {
    ($t:ty, $name:literal) => {
        impl Field for $t {
            const NAME: &'static str = $name;

            #[inline]
            fn lit(x: f64) -> Self {
                x as $t
            }

            #[inline]
            fn invalid() -> Self {
                <$t>::NAN
            }

            #[inline]
            fn is_negligible(self) -> bool {
                self.abs() <= 64.0 * <$t>::EPSILON
            }

            #[inline]
            fn is_number(self) -> bool {
                self.is_finite()
            }

            #[inline]
            fn to_f64_approx(self) -> f64 {
                self as f64
            }

            #[inline]
            fn is_exactly_one(self) -> bool {
                self == 1.0
            }

            #[inline]
            fn is_exactly_zero(self) -> bool {
                self == 0.0
            }
        }

        impl Real for $t {
            const EPSILON: Self = <$t>::EPSILON;

            #[inline]
            fn to_f64_lossless(self) -> f64 {
                self as f64
            }

            #[inline]
            fn next_up_ulp(self) -> Self {
                <$t>::next_up(self)
            }

            #[inline]
            fn next_down_ulp(self) -> Self {
                <$t>::next_down(self)
            }

            const IS_PLAIN: bool = true;
        }
    };
}

impl_real!(f64, "f64");
impl_real!(f32, "f32");

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ulp_steps_move_by_one_representable_value() {
        let x = 0.5_f64;
        assert!(x.next_up_ulp() > x);
        assert_eq!(x.next_up_ulp().next_down_ulp(), x);
        assert_eq!((x.next_up_ulp() - x), f64::EPSILON / 2.0);
        let y = 0.5_f32;
        assert_eq!((y - y.next_down_ulp()), f32::EPSILON / 4.0);
    }

    #[test]
    fn literals_round_to_nearest() {
        assert_eq!(f32::lit(0.1), 0.1_f32);
        assert_eq!(f64::lit(0.1), 0.1_f64);
    }
}
