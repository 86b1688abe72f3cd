//! The scalar types the algorithms are generic over.
//!
//! Every formula in screwkin is written once for a [`Real`] scalar; the crate implements it
//! for `f64` and `f32`. Tolerances throughout are expressed as multiples of
//! [`Real::EPSILON`], so that a law checked at `1e-12` for `f64` is checked at the
//! corresponding precision for `f32`.

use std::fmt::{Debug, Display};
use std::iter::Sum;
use std::ops::{AddAssign, DivAssign, MulAssign, SubAssign};

/// A real floating-point scalar: the arithmetic, elementary functions and constants the
/// kinematics needs.
///
/// Built on [`num_traits::Float`]; adds literal conversion from `f64`, the machine epsilon
/// as a constant, and ulp stepping (used by the branch-threshold tests).
pub trait Real:
    num_traits::Float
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
    /// The type's name, `"f64"` or `"f32"`, for reports.
    const NAME: &'static str;

    /// Converts a literal (or any `f64`) to this scalar, rounding to nearest.
    fn lit(x: f64) -> Self;

    /// Converts to `f64` exactly (every `f32` is an `f64`).
    fn to_f64_lossless(self) -> f64;

    /// The next representable value towards +infinity.
    fn next_up_ulp(self) -> Self;

    /// The next representable value towards -infinity.
    fn next_down_ulp(self) -> Self;
}

macro_rules! impl_real {
    ($t:ty, $name:literal) => {
        impl Real for $t {
            const EPSILON: Self = <$t>::EPSILON;
            const NAME: &'static str = $name;

            #[inline]
            fn lit(x: f64) -> Self {
                x as $t
            }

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
