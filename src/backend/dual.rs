//! Forward-mode dual numbers as a library scalar (feature `dual`): a thin wrapper around
//! num-dual's `Dual<F>` (`x + x' eps`, `eps^2 = 0`) that implements [`Real`], so that the
//! library's own formulas, run on the [`super::Arrays`] backend, carry their exact first
//! derivatives along. The derivative rules are num-dual's; this module only forwards to
//! them, and gives the piecewise functions (`abs`, `max`, `floor`, ...) the derivative of the
//! branch taken. Comparisons look at the value only, as num-dual's do.
//!
//! ```
//! use screwkin::backend::{dual::Dual, Arrays, Field};
//! use screwkin::lie::{LieGroup, SO3, SO3Tangent};
//! // d/dt of exp(t e_z) at t = 0.3: the z rotation's derivative, [e_z]x exp(0.3 e_z).
//! let t = Dual::<f64>::variable(0.3);
//! let r = SO3::<Arrays<Dual<f64>>>::exp(&SO3Tangent([Dual::lit(0.0), Dual::lit(0.0), t]));
//! let m = r.rows();
//! assert!((m[0][1].derivative() + 0.3f64.cos()).abs() < 1e-15); // d(-sin t)/dt
//! ```

use super::{Field, Real};
use num_traits::{Float, FloatConst, Num, NumCast, One, ToPrimitive, Zero};
use std::cmp::Ordering;
use std::fmt;
use std::iter::Sum;
use std::num::FpCategory;
use std::ops::{
    Add, AddAssign, Div, DivAssign, Mul, MulAssign, Neg, Rem, RemAssign, Sub, SubAssign,
};

/// A dual number over `f64` or `f32`: a value and its derivative along one direction.
#[derive(Copy, Clone, Debug)]
pub struct Dual<F>(pub num_dual::Dual<F>);

macro_rules! impl_dual {
    ($f:ty, $name:literal) => {
        impl Dual<$f> {
            /// The constant `re` (derivative 0).
            pub const fn constant(re: $f) -> Self {
                Dual(num_dual::Dual { re, eps: 0.0 })
            }
            /// The variable `re` (derivative 1): the direction one differentiates along.
            pub const fn variable(re: $f) -> Self {
                Dual(num_dual::Dual { re, eps: 1.0 })
            }
            /// `re + eps * epsilon`.
            pub const fn new(re: $f, eps: $f) -> Self {
                Dual(num_dual::Dual { re, eps })
            }
            /// The value.
            pub fn value(self) -> $f {
                self.0.re
            }
            /// The derivative.
            pub fn derivative(self) -> $f {
                self.0.eps
            }
        }

        impl Default for Dual<$f> {
            fn default() -> Self {
                Self::constant(0.0)
            }
        }
        impl PartialEq for Dual<$f> {
            fn eq(&self, o: &Self) -> bool {
                self.0.re == o.0.re
            }
        }
        impl PartialOrd for Dual<$f> {
            fn partial_cmp(&self, o: &Self) -> Option<Ordering> {
                self.0.re.partial_cmp(&o.0.re)
            }
        }
        impl fmt::Display for Dual<$f> {
            fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                write!(f, "{} + {}eps", self.0.re, self.0.eps)
            }
        }
        impl fmt::LowerExp for Dual<$f> {
            fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                write!(f, "{:e} + {:e}eps", self.0.re, self.0.eps)
            }
        }
        impl Neg for Dual<$f> {
            type Output = Self;
            fn neg(self) -> Self {
                Dual(-self.0)
            }
        }
        impl_dual!(@op $f, Add, add, AddAssign, add_assign, +);
        impl_dual!(@op $f, Sub, sub, SubAssign, sub_assign, -);
        impl_dual!(@op $f, Mul, mul, MulAssign, mul_assign, *);
        impl_dual!(@op $f, Div, div, DivAssign, div_assign, /);
        impl Rem for Dual<$f> {
            type Output = Self;
            /// `a - b trunc(a / b)`, differentiated as such.
            fn rem(self, o: Self) -> Self {
                self - o * (self / o).trunc()
            }
        }
        impl RemAssign for Dual<$f> {
            fn rem_assign(&mut self, o: Self) {
                *self = *self % o;
            }
        }
        impl Sum for Dual<$f> {
            fn sum<I: Iterator<Item = Self>>(it: I) -> Self {
                it.fold(Self::zero(), |a, b| a + b)
            }
        }
        impl Zero for Dual<$f> {
            fn zero() -> Self {
                Self::constant(0.0)
            }
            fn is_zero(&self) -> bool {
                self.0.re == 0.0
            }
        }
        impl One for Dual<$f> {
            fn one() -> Self {
                Self::constant(1.0)
            }
        }
        impl Num for Dual<$f> {
            type FromStrRadixErr = <$f as Num>::FromStrRadixErr;
            fn from_str_radix(s: &str, radix: u32) -> Result<Self, Self::FromStrRadixErr> {
                <$f>::from_str_radix(s, radix).map(Self::constant)
            }
        }
        impl ToPrimitive for Dual<$f> {
            fn to_i64(&self) -> Option<i64> {
                self.0.re.to_i64()
            }
            fn to_u64(&self) -> Option<u64> {
                self.0.re.to_u64()
            }
            fn to_f64(&self) -> Option<f64> {
                self.0.re.to_f64()
            }
        }
        impl NumCast for Dual<$f> {
            fn from<N: ToPrimitive>(n: N) -> Option<Self> {
                <$f as NumCast>::from(n).map(Self::constant)
            }
        }
        impl FloatConst for Dual<$f> {
            impl_dual!(@consts $f, E, FRAC_1_PI, FRAC_1_SQRT_2, FRAC_2_PI, FRAC_2_SQRT_PI,
                FRAC_PI_2, FRAC_PI_3, FRAC_PI_4, FRAC_PI_6, FRAC_PI_8, LN_10, LN_2, LOG10_E,
                LOG2_E, PI, SQRT_2);
        }
        impl Float for Dual<$f> {
            fn nan() -> Self { Self::constant(<$f>::NAN) }
            fn infinity() -> Self { Self::constant(<$f>::INFINITY) }
            fn neg_infinity() -> Self { Self::constant(<$f>::NEG_INFINITY) }
            fn neg_zero() -> Self { Self::constant(-0.0) }
            fn min_value() -> Self { Self::constant(<$f>::MIN) }
            fn min_positive_value() -> Self { Self::constant(<$f>::MIN_POSITIVE) }
            fn max_value() -> Self { Self::constant(<$f>::MAX) }
            /// NaN when the value or the derivative is.
            fn is_nan(self) -> bool { self.0.re.is_nan() || self.0.eps.is_nan() }
            fn is_infinite(self) -> bool { self.0.re.is_infinite() || self.0.eps.is_infinite() }
            /// Finite when the value and the derivative are.
            fn is_finite(self) -> bool { self.0.re.is_finite() && self.0.eps.is_finite() }
            fn is_normal(self) -> bool { self.0.re.is_normal() }
            fn classify(self) -> FpCategory { self.0.re.classify() }
            fn floor(self) -> Self { Self::constant(self.0.re.floor()) }
            fn ceil(self) -> Self { Self::constant(self.0.re.ceil()) }
            fn round(self) -> Self { Self::constant(self.0.re.round()) }
            fn trunc(self) -> Self { Self::constant(self.0.re.trunc()) }
            fn fract(self) -> Self { Self::new(self.0.re.fract(), self.0.eps) }
            fn abs(self) -> Self { if self.0.re < 0.0 { -self } else { self } }
            fn signum(self) -> Self { Self::constant(self.0.re.signum()) }
            fn is_sign_positive(self) -> bool { self.0.re.is_sign_positive() }
            fn is_sign_negative(self) -> bool { self.0.re.is_sign_negative() }
            fn mul_add(self, a: Self, b: Self) -> Self { self * a + b }
            fn recip(self) -> Self { Self::one() / self }
            fn powi(self, n: i32) -> Self { Dual(num_dual::DualNum::powi(&self.0, n)) }
            fn powf(self, n: Self) -> Self { (self.ln() * n).exp() }
            fn sqrt(self) -> Self { Dual(num_dual::DualNum::sqrt(&self.0)) }
            fn exp(self) -> Self { Dual(num_dual::DualNum::exp(&self.0)) }
            fn exp2(self) -> Self { Dual(num_dual::DualNum::exp2(&self.0)) }
            fn ln(self) -> Self { Dual(num_dual::DualNum::ln(&self.0)) }
            fn log(self, base: Self) -> Self { self.ln() / base.ln() }
            fn log2(self) -> Self { Dual(num_dual::DualNum::log2(&self.0)) }
            fn log10(self) -> Self { Dual(num_dual::DualNum::log10(&self.0)) }
            fn max(self, o: Self) -> Self { if o.0.re > self.0.re || self.0.re.is_nan() { o } else { self } }
            fn min(self, o: Self) -> Self { if o.0.re < self.0.re || self.0.re.is_nan() { o } else { self } }
            #[allow(deprecated)]
            fn abs_sub(self, o: Self) -> Self { if self.0.re > o.0.re { self - o } else { Self::zero() } }
            fn cbrt(self) -> Self { Dual(num_dual::DualNum::cbrt(&self.0)) }
            fn hypot(self, o: Self) -> Self { (self * self + o * o).sqrt() }
            fn sin(self) -> Self { Dual(num_dual::DualNum::sin(&self.0)) }
            fn cos(self) -> Self { Dual(num_dual::DualNum::cos(&self.0)) }
            fn tan(self) -> Self { Dual(num_dual::DualNum::tan(&self.0)) }
            fn asin(self) -> Self { Dual(num_dual::DualNum::asin(&self.0)) }
            fn acos(self) -> Self { Dual(num_dual::DualNum::acos(&self.0)) }
            fn atan(self) -> Self { Dual(num_dual::DualNum::atan(&self.0)) }
            fn atan2(self, o: Self) -> Self { Dual(num_dual::DualNum::atan2(&self.0, o.0)) }
            fn sin_cos(self) -> (Self, Self) { (self.sin(), self.cos()) }
            fn exp_m1(self) -> Self { Dual(num_dual::DualNum::exp_m1(&self.0)) }
            fn ln_1p(self) -> Self { Dual(num_dual::DualNum::ln_1p(&self.0)) }
            fn sinh(self) -> Self { Dual(num_dual::DualNum::sinh(&self.0)) }
            fn cosh(self) -> Self { Dual(num_dual::DualNum::cosh(&self.0)) }
            fn tanh(self) -> Self { Dual(num_dual::DualNum::tanh(&self.0)) }
            fn asinh(self) -> Self { Dual(num_dual::DualNum::asinh(&self.0)) }
            fn acosh(self) -> Self { Dual(num_dual::DualNum::acosh(&self.0)) }
            fn atanh(self) -> Self { Dual(num_dual::DualNum::atanh(&self.0)) }
            fn integer_decode(self) -> (u64, i16, i8) { Float::integer_decode(self.0.re) }
        }
        impl Field for Dual<$f> {
            const NAME: &'static str = $name;
            fn lit(x: f64) -> Self {
                Self::constant(x as $f)
            }
            fn invalid() -> Self {
                Self::constant(<$f>::NAN)
            }
            /// Whether the value part is negligible (as for its float).
            fn is_negligible(self) -> bool {
                self.0.re.is_negligible()
            }
            fn is_number(self) -> bool {
                self.0.re.is_finite() && self.0.eps.is_finite()
            }
            fn to_f64_approx(self) -> f64 {
                self.0.re as f64
            }
            /// Value 1 and derivative exactly 0.
            fn is_exactly_one(self) -> bool {
                self.0.re == 1.0 && self.0.eps == 0.0
            }
            /// Value 0 and derivative exactly 0.
            fn is_exactly_zero(self) -> bool {
                self.0.re == 0.0 && self.0.eps == 0.0
            }
        }
        impl Real for Dual<$f> {
            const EPSILON: Self = Self::constant(<$f>::EPSILON);
            fn to_f64_lossless(self) -> f64 {
                self.0.re as f64
            }
            fn next_up_ulp(self) -> Self {
                Self::new(self.0.re.next_up(), self.0.eps)
            }
            fn next_down_ulp(self) -> Self {
                Self::new(self.0.re.next_down(), self.0.eps)
            }
        }
    };
    (@op $f:ty, $tr:ident, $m:ident, $tra:ident, $ma:ident, $o:tt) => {
        impl $tr for Dual<$f> {
            type Output = Self;
            fn $m(self, o: Self) -> Self {
                Dual(self.0 $o o.0)
            }
        }
        impl $tra for Dual<$f> {
            fn $ma(&mut self, o: Self) {
                *self = *self $o o;
            }
        }
    };
    (@consts $f:ty, $($c:ident),*) => {
        $(
            fn $c() -> Self {
                Self::constant(<$f as FloatConst>::$c())
            }
        )*
    };
}

impl_dual!(f64, "dual<f64>");
impl_dual!(f32, "dual<f32>");

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn derivatives_follow_the_chain_rule() {
        let x = Dual::<f64>::variable(0.7);
        let y = (x * x).sin() / x + x.exp().sqrt();
        let expected = 2.0 * (0.49f64).cos() - (0.49f64).sin() / 0.49 + 0.5 * (0.35f64).exp();
        assert!((y.derivative() - expected).abs() < 1e-14);
        assert_eq!(Dual::<f64>::variable(-2.0).abs().derivative(), -1.0);
        let (a, b) = (Dual::<f64>::variable(1.0), Dual::<f64>::constant(2.0));
        assert_eq!(a.max(b).derivative(), 0.0);
        assert_eq!(a.min(b).derivative(), 1.0);
        let t = Dual::<f64>::variable(0.5).atan2(Dual::<f64>::constant(1.0));
        assert!((t.derivative() - 1.0 / 1.25).abs() < 1e-15);
        assert!(!Dual::<f64>::new(1.0, f64::NAN).is_finite());
        // sqrt has no derivative at 0: what the library avoids by taking theta^2.
        assert!(!Dual::<f32>::variable(0.0).sqrt().is_finite());
    }
}
