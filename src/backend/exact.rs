//! Exact rational numbers as a library scalar (feature `exact`): `Rational`, a fraction of
//! `i128`s (num-rational) with checked arithmetic, so that the library's polynomial code
//! (compose, inverse, act, hat and vee, Ad, ad, the re-orthonormalisation of products), run on
//! the [`super::Arrays`] backend, computes exactly and is compared with `==`, at zero
//! tolerance (its [`Real::EPSILON`] is 0).
//!
//! Overflow is never a wrap: an operation whose exact result does not fit, a division by zero,
//! and every transcendental function other than at the points where it is rational (`sqrt` of
//! a perfect square, `sin 0`, `cos 0`, ...) give the value "not a number", which propagates,
//! fails `is_finite`, and is refused by the library's input checks. Comparisons order the
//! exact values; "not a number" compares unequal to everything.
//!
//! ```
//! use screwkin::backend::{exact::Rational, Arrays, Real};
//! use screwkin::lie::{LieGroup, SO3};
//! let q = |n: i128, d: i128| Rational::new(n, d);
//! // The Cayley rotation of a = (1/2, 0, 0): a rotation with rational entries.
//! let r = SO3::<Arrays<Rational>>::from_matrix([
//!     [q(1, 1), q(0, 1), q(0, 1)],
//!     [q(0, 1), q(3, 5), q(-4, 5)],
//!     [q(0, 1), q(4, 5), q(3, 5)],
//! ]).unwrap();
//! let rr = r.compose(&r).compose(&r.inverse());
//! assert_eq!(rr.rows(), r.rows()); // exactly: the re-orthonormalisation changes nothing
//! ```

use super::Real;
use num_rational::Ratio;
use num_traits::{
    CheckedAdd, CheckedDiv, CheckedMul, CheckedSub, Float, FloatConst, Num, NumCast, One, Signed,
    ToPrimitive, Zero,
};
use std::cmp::Ordering;
use std::fmt;
use std::num::FpCategory;
use std::ops::{
    Add, AddAssign, Div, DivAssign, Mul, MulAssign, Neg, Rem, RemAssign, Sub, SubAssign,
};

/// An exact rational number, or "not a number" (`None`: an overflow, a division by zero, or a
/// value that is not rational).
#[derive(Copy, Clone, Debug)]
pub struct Rational(pub Option<Ratio<i128>>);

impl Rational {
    /// `n / d` (not a number when `d = 0`).
    pub fn new(n: i128, d: i128) -> Self {
        if d == 0 {
            Rational(None)
        } else {
            Rational(Some(Ratio::new(n, d)))
        }
    }

    /// The integer `n`.
    pub fn int(n: i128) -> Self {
        Rational(Some(Ratio::from_integer(n)))
    }

    /// Not a number.
    pub const NAN: Rational = Rational(None);

    /// The exact value of a finite `f64` (every one is a dyadic fraction), or not a number
    /// when it does not fit in `i128 / i128`.
    pub fn from_f64(x: f64) -> Self {
        if !x.is_finite() {
            return Rational(None);
        }
        if x == 0.0 {
            return Rational::int(0);
        }
        let (mantissa, exponent, sign) = Float::integer_decode(x);
        let m = (sign as i128) * (mantissa as i128);
        if exponent >= 0 {
            let shift = exponent as u32;
            Rational(
                2i128
                    .checked_pow(shift)
                    .and_then(|p| m.checked_mul(p))
                    .map(Ratio::from_integer),
            )
        } else {
            let shift = (-exponent) as u32;
            Rational(2i128.checked_pow(shift).map(|p| Ratio::new(m, p)))
        }
    }

    fn map2(self, o: Self, f: impl Fn(&Ratio<i128>, &Ratio<i128>) -> Option<Ratio<i128>>) -> Self {
        match (self.0, o.0) {
            (Some(a), Some(b)) => Rational(f(&a, &b)),
            _ => Rational(None),
        }
    }

    fn to_float(self) -> f64 {
        self.0.map_or(f64::NAN, |r| {
            r.numer().to_f64().unwrap_or(f64::NAN) / r.denom().to_f64().unwrap_or(f64::NAN)
        })
    }
}

/// What the two exact scalars share: equality and order of the values ("not a number" is
/// unequal to everything and unordered), the remainder's assignment, sums, and the
/// transcendental constants, none of which is exact ("not a number").
macro_rules! exact_common {
    ($t:ty) => {
        impl PartialEq for $t {
            fn eq(&self, o: &Self) -> bool {
                matches!((self.0, o.0), (Some(a), Some(b)) if a == b)
            }
        }
        impl PartialOrd for $t {
            fn partial_cmp(&self, o: &Self) -> Option<Ordering> {
                match (self.0, o.0) {
                    (Some(a), Some(b)) => Some(a.cmp(&b)),
                    _ => None,
                }
            }
        }
        impl RemAssign for $t {
            fn rem_assign(&mut self, o: Self) {
                *self = *self % o;
            }
        }
        impl std::iter::Sum for $t {
            fn sum<I: Iterator<Item = Self>>(it: I) -> Self {
                it.fold(<$t as Zero>::zero(), |a, b| a + b)
            }
        }
        impl FloatConst for $t {
            exact_common!(@nan E, FRAC_1_PI, FRAC_1_SQRT_2, FRAC_2_PI, FRAC_2_SQRT_PI, FRAC_PI_2,
                FRAC_PI_3, FRAC_PI_4, FRAC_PI_6, FRAC_PI_8, LN_10, LN_2, LOG10_E, LOG2_E, PI,
                SQRT_2);
        }
    };
    (@nan $($c:ident),*) => {
        $(
            fn $c() -> Self {
                Self(None)
            }
        )*
    };
}

/// The transcendental functions of the exact scalars: exact where their value is an integer
/// (`sin 0 = 0`, `cos 0 = 1`, `ln 1 = 0`, ...; `at(x, a, v)` gives `v` at `x = a`), "not a
/// number" elsewhere; `max` and `min` of the values; `hypot` by the exact square root.
macro_rules! exact_transcendentals {
    ($at:ident) => {
        fn exp(self) -> Self {
            $at(self, 0, 1)
        }
        fn exp2(self) -> Self {
            $at(self, 0, 1)
        }
        fn ln(self) -> Self {
            $at(self, 1, 0)
        }
        fn log(self, _base: Self) -> Self {
            $at(self, 1, 0)
        }
        fn log2(self) -> Self {
            $at(self, 1, 0)
        }
        fn log10(self) -> Self {
            $at(self, 1, 0)
        }
        fn max(self, o: Self) -> Self {
            if self.is_nan() || o > self {
                o
            } else {
                self
            }
        }
        fn min(self, o: Self) -> Self {
            if self.is_nan() || o < self {
                o
            } else {
                self
            }
        }
        fn cbrt(self) -> Self {
            $at(self, 0, 0)
        }
        fn hypot(self, o: Self) -> Self {
            (self * self + o * o).sqrt()
        }
        fn sin(self) -> Self {
            $at(self, 0, 0)
        }
        fn cos(self) -> Self {
            $at(self, 0, 1)
        }
        fn tan(self) -> Self {
            $at(self, 0, 0)
        }
        fn asin(self) -> Self {
            $at(self, 0, 0)
        }
        fn acos(self) -> Self {
            $at(self, 1, 0)
        }
        fn atan(self) -> Self {
            $at(self, 0, 0)
        }
        fn sin_cos(self) -> (Self, Self) {
            (self.sin(), self.cos())
        }
        fn exp_m1(self) -> Self {
            $at(self, 0, 0)
        }
        fn ln_1p(self) -> Self {
            $at(self, 0, 0)
        }
        fn sinh(self) -> Self {
            $at(self, 0, 0)
        }
        fn cosh(self) -> Self {
            $at(self, 0, 1)
        }
        fn tanh(self) -> Self {
            $at(self, 0, 0)
        }
        fn asinh(self) -> Self {
            $at(self, 0, 0)
        }
        fn acosh(self) -> Self {
            $at(self, 1, 0)
        }
        fn atanh(self) -> Self {
            $at(self, 0, 0)
        }
    };
}

exact_common!(Rational);
exact_common!(Modular);

impl Default for Rational {
    /// 0.
    fn default() -> Self {
        Rational::int(0)
    }
}

impl fmt::Display for Rational {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.0 {
            Some(r) => write!(f, "{r}"),
            None => write!(f, "NaN"),
        }
    }
}

impl fmt::LowerExp for Rational {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{:e}", self.to_float())
    }
}

macro_rules! op {
    ($tr:ident, $m:ident, $tra:ident, $ma:ident, $checked:ident) => {
        impl $tr for Rational {
            type Output = Self;
            fn $m(self, o: Self) -> Self {
                self.map2(o, |a, b| a.$checked(b))
            }
        }
        impl $tra for Rational {
            fn $ma(&mut self, o: Self) {
                *self = $tr::$m(*self, o);
            }
        }
    };
}
op!(Add, add, AddAssign, add_assign, checked_add);
op!(Sub, sub, SubAssign, sub_assign, checked_sub);
op!(Mul, mul, MulAssign, mul_assign, checked_mul);
op!(Div, div, DivAssign, div_assign, checked_div);

impl Rem for Rational {
    type Output = Self;
    fn rem(self, o: Self) -> Self {
        self.map2(o, |a, b| {
            if b.is_zero() {
                None
            } else {
                let q = a.checked_div(b)?.trunc();
                a.checked_sub(&q.checked_mul(b)?)
            }
        })
    }
}
impl Neg for Rational {
    type Output = Self;
    fn neg(self) -> Self {
        Rational(
            self.0
                .and_then(|r| Some(Ratio::new_raw(r.numer().checked_neg()?, *r.denom()))),
        )
    }
}
impl Zero for Rational {
    fn zero() -> Self {
        Rational::int(0)
    }
    fn is_zero(&self) -> bool {
        self.0.is_some_and(|r| r.is_zero())
    }
}
impl One for Rational {
    fn one() -> Self {
        Rational::int(1)
    }
}
impl Num for Rational {
    type FromStrRadixErr = ();
    fn from_str_radix(s: &str, radix: u32) -> Result<Self, ()> {
        Ratio::<i128>::from_str_radix(s, radix)
            .map(|r| Rational(Some(r)))
            .map_err(|_| ())
    }
}
impl ToPrimitive for Rational {
    fn to_i64(&self) -> Option<i64> {
        self.0?.to_integer().to_i64()
    }
    fn to_u64(&self) -> Option<u64> {
        self.0?.to_integer().to_u64()
    }
    fn to_f64(&self) -> Option<f64> {
        Some(self.to_float())
    }
}
impl NumCast for Rational {
    fn from<N: ToPrimitive>(n: N) -> Option<Self> {
        n.to_f64().map(Rational::from_f64)
    }
}

/// The exact square root of a perfect square, else not a number.
fn isqrt(n: i128) -> Option<i128> {
    if n < 0 {
        return None;
    }
    let r = (n as f64).sqrt() as i128;
    (r.saturating_sub(2)..=r.saturating_add(2))
        .find(|x| *x >= 0 && i128::checked_mul(*x, *x) == Some(n))
}

/// A transcendental function: its value where it is rational (given), else not a number.
fn only_at(x: Rational, at: i128, value: i128) -> Rational {
    if x == Rational::int(at) {
        Rational::int(value)
    } else {
        Rational::NAN
    }
}

impl Float for Rational {
    fn nan() -> Self {
        Rational::NAN
    }
    fn infinity() -> Self {
        Rational::NAN
    }
    fn neg_infinity() -> Self {
        Rational::NAN
    }
    fn neg_zero() -> Self {
        Rational::int(0)
    }
    fn min_value() -> Self {
        Rational::int(i128::MIN + 1)
    }
    fn min_positive_value() -> Self {
        Rational(Some(Ratio::new(1, i128::MAX)))
    }
    fn max_value() -> Self {
        Rational::int(i128::MAX)
    }
    fn is_nan(self) -> bool {
        self.0.is_none()
    }
    fn is_infinite(self) -> bool {
        false
    }
    fn is_finite(self) -> bool {
        self.0.is_some()
    }
    fn is_normal(self) -> bool {
        self.0.is_some_and(|r| !r.is_zero())
    }
    fn classify(self) -> FpCategory {
        match self.0 {
            None => FpCategory::Nan,
            Some(r) if r.is_zero() => FpCategory::Zero,
            _ => FpCategory::Normal,
        }
    }
    fn floor(self) -> Self {
        Rational(self.0.map(|r| r.floor()))
    }
    fn ceil(self) -> Self {
        Rational(self.0.map(|r| r.ceil()))
    }
    fn round(self) -> Self {
        Rational(self.0.map(|r| r.round()))
    }
    fn trunc(self) -> Self {
        Rational(self.0.map(|r| r.trunc()))
    }
    fn fract(self) -> Self {
        Rational(self.0.map(|r| r.fract()))
    }
    fn abs(self) -> Self {
        if self < Rational::int(0) {
            -self
        } else {
            self
        }
    }
    fn signum(self) -> Self {
        Rational(self.0.map(|r| r.signum()))
    }
    fn is_sign_positive(self) -> bool {
        self.0.is_some_and(|r| !r.is_negative())
    }
    fn is_sign_negative(self) -> bool {
        self.0.is_some_and(|r| r.is_negative())
    }
    fn mul_add(self, a: Self, b: Self) -> Self {
        self * a + b
    }
    fn recip(self) -> Self {
        Rational::int(1) / self
    }
    fn powi(self, n: i32) -> Self {
        let base = if n < 0 { self.recip() } else { self };
        (0..n.unsigned_abs()).fold(Rational::int(1), |acc, _| acc * base)
    }
    fn powf(self, n: Self) -> Self {
        match n.0 {
            Some(r) if r.is_integer() && r.numer().abs() <= 64 => self.powi(*r.numer() as i32),
            _ => Rational::NAN,
        }
    }
    /// Exact for the square of a rational, else not a number.
    fn sqrt(self) -> Self {
        match self.0 {
            Some(r) => match (isqrt(*r.numer()), isqrt(*r.denom())) {
                (Some(n), Some(d)) => Rational::new(n, d),
                _ => Rational::NAN,
            },
            None => Rational::NAN,
        }
    }
    fn abs_sub(self, o: Self) -> Self {
        if self > o {
            self - o
        } else {
            Rational::int(0)
        }
    }
    fn atan2(self, o: Self) -> Self {
        if self.is_zero() && o > Rational::int(0) {
            Rational::int(0)
        } else {
            Rational::NAN
        }
    }
    fn integer_decode(self) -> (u64, i16, i8) {
        Float::integer_decode(self.to_float())
    }
    exact_transcendentals!(only_at);
}

impl Real for Rational {
    /// 0: exact arithmetic, zero tolerance.
    const EPSILON: Self = Rational(Some(Ratio::new_raw(0, 1)));
    const NAME: &'static str = "rational";
    /// The exact value of the literal ([`Rational::from_f64`]).
    fn lit(x: f64) -> Self {
        Rational::from_f64(x)
    }
    /// The nearest `f64` (exact for dyadic fractions that fit).
    fn to_f64_lossless(self) -> f64 {
        self.to_float()
    }
    /// Exact numbers have no next representable value: the same value.
    fn next_up_ulp(self) -> Self {
        self
    }
    /// Exact numbers have no next representable value: the same value.
    fn next_down_ulp(self) -> Self {
        self
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn arithmetic_is_exact_and_overflow_is_not_a_number() {
        let third = Rational::new(1, 3);
        assert_eq!(third + third + third, Rational::int(1));
        // 0.1 as a double is not 1/10: exactly its dyadic value.
        assert_ne!(
            Rational::from_f64(0.1) * Rational::int(10),
            Rational::int(1)
        );
        assert_eq!(Rational::from_f64(0.375), Rational::new(3, 8));
        let big = Rational::int(i128::MAX / 2);
        assert!(
            (big * Rational::int(3)).is_nan(),
            "overflow is never a wrap"
        );
        assert!((Rational::int(1) / Rational::int(0)).is_nan());
        assert_eq!(Rational::new(9, 4).sqrt(), Rational::new(3, 2));
        assert!(Rational::int(2).sqrt().is_nan());
        assert!(Rational::int(1).sin().is_nan());
        assert!(Rational::NAN != Rational::NAN);
        assert_eq!(-Rational::new(2, 3), Rational::new(-2, 3));
        assert!(Rational::new(1, 3) < Rational::new(1, 2));
        assert_eq!(Rational::default(), Rational::int(0));
    }
}

/// The prime `2^61 - 1` of [`Modular`].
pub const MODULUS: u64 = (1 << 61) - 1;

/// An element of the prime field of integers modulo [`MODULUS`] (`2^61 - 1`), or "not a
/// number" (a division by zero, or a value the field does not have). The library's
/// polynomial code run on random field points checks a polynomial identity of degree `d` in
/// those points with a false-pass probability at most `d / p` per point (Schwartz-Zippel):
/// the field's laws at random points are proofs with probability `1 - 1e-17` each. Literals
/// map exactly: a finite `f64` is a dyadic fraction `m 2^e`, sent to `m (2^e mod p)`.
/// Comparisons order the representatives in `[0, p)` (the field has no order; zero is the
/// least, so "`|x| <= 0`" means `x = 0`, as the library's zero-tolerance checks need).
#[derive(Copy, Clone, Debug)]
pub struct Modular(pub Option<u64>);

impl Modular {
    /// The element `n mod p`.
    pub fn new(n: i128) -> Self {
        Modular(Some(n.rem_euclid(<i128 as From<_>>::from(MODULUS)) as u64))
    }
    /// Not a number.
    pub const NAN: Modular = Modular(None);

    fn pow(self, mut e: u64) -> Self {
        let Some(mut b) = self.0 else {
            return Modular::NAN;
        };
        let mut acc = 1u64;
        while e > 0 {
            if e & 1 == 1 {
                acc = mul_mod(acc, b);
            }
            b = mul_mod(b, b);
            e >>= 1;
        }
        Modular(Some(acc))
    }

    /// The multiplicative inverse (Fermat: `x^(p-2)`), not a number for 0.
    pub fn inverse(self) -> Self {
        match self.0 {
            Some(0) | None => Modular::NAN,
            Some(_) => self.pow(MODULUS - 2),
        }
    }
}

fn mul_mod(a: u64, b: u64) -> u64 {
    ((<u128 as From<_>>::from(a) * <u128 as From<_>>::from(b)) % <u128 as From<_>>::from(MODULUS))
        as u64
}

impl Default for Modular {
    /// 0.
    fn default() -> Self {
        Modular(Some(0))
    }
}
impl fmt::Display for Modular {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.0 {
            Some(x) => write!(f, "{x} (mod 2^61 - 1)"),
            None => write!(f, "NaN"),
        }
    }
}
impl fmt::LowerExp for Modular {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        fmt::Display::fmt(self, f)
    }
}
macro_rules! field_op {
    ($tr:ident, $m:ident, $tra:ident, $ma:ident, $body:expr) => {
        impl $tr for Modular {
            type Output = Self;
            fn $m(self, o: Self) -> Self {
                match (self.0, o.0) {
                    (Some(a), Some(b)) => {
                        let f: fn(u64, u64, Modular) -> Modular = $body;
                        f(a, b, o)
                    }
                    _ => Modular::NAN,
                }
            }
        }
        impl $tra for Modular {
            fn $ma(&mut self, o: Self) {
                *self = $tr::$m(*self, o);
            }
        }
    };
}
field_op!(Add, add, AddAssign, add_assign, |a, b, _| Modular(Some(
    (a + b) % MODULUS
)));
field_op!(Sub, sub, SubAssign, sub_assign, |a, b, _| Modular(Some(
    (a + MODULUS - b) % MODULUS
)));
field_op!(Mul, mul, MulAssign, mul_assign, |a, b, _| Modular(Some(
    mul_mod(a, b)
)));
field_op!(
    Div,
    div,
    DivAssign,
    div_assign,
    |a, _, o| match o.inverse().0 {
        Some(i) => Modular(Some(mul_mod(a, i))),
        None => Modular::NAN,
    }
);
impl Rem for Modular {
    type Output = Self;
    /// A field has no remainder: 0 for a non-zero divisor.
    fn rem(self, o: Self) -> Self {
        if o.is_zero() || self.0.is_none() {
            Modular::NAN
        } else {
            Modular(Some(0))
        }
    }
}
impl Neg for Modular {
    type Output = Self;
    fn neg(self) -> Self {
        Modular(self.0.map(|a| (MODULUS - a) % MODULUS))
    }
}
impl Zero for Modular {
    fn zero() -> Self {
        Modular(Some(0))
    }
    fn is_zero(&self) -> bool {
        self.0 == Some(0)
    }
}
impl One for Modular {
    fn one() -> Self {
        Modular(Some(1))
    }
}
impl Num for Modular {
    type FromStrRadixErr = ();
    fn from_str_radix(s: &str, radix: u32) -> Result<Self, ()> {
        i128::from_str_radix(s, radix)
            .map(Modular::new)
            .map_err(|_| ())
    }
}
impl ToPrimitive for Modular {
    fn to_i64(&self) -> Option<i64> {
        self.0.map(|x| x as i64)
    }
    fn to_u64(&self) -> Option<u64> {
        self.0
    }
    fn to_f64(&self) -> Option<f64> {
        Some(self.0.map_or(f64::NAN, |x| x as f64))
    }
}
impl NumCast for Modular {
    fn from<N: ToPrimitive>(n: N) -> Option<Self> {
        n.to_f64().map(<Modular as Real>::lit)
    }
}

/// A field function: its value at the points given, else not a number.
fn field_at(x: Modular, at: i128, value: i128) -> Modular {
    if x == Modular::new(at) {
        Modular::new(value)
    } else {
        Modular::NAN
    }
}

impl Float for Modular {
    fn nan() -> Self {
        Modular::NAN
    }
    fn infinity() -> Self {
        Modular::NAN
    }
    fn neg_infinity() -> Self {
        Modular::NAN
    }
    fn neg_zero() -> Self {
        Modular(Some(0))
    }
    fn min_value() -> Self {
        Modular(Some(0))
    }
    fn min_positive_value() -> Self {
        Modular(Some(1))
    }
    fn max_value() -> Self {
        Modular(Some(MODULUS - 1))
    }
    fn is_nan(self) -> bool {
        self.0.is_none()
    }
    fn is_infinite(self) -> bool {
        false
    }
    fn is_finite(self) -> bool {
        self.0.is_some()
    }
    fn is_normal(self) -> bool {
        self.0.is_some_and(|x| x != 0)
    }
    fn classify(self) -> FpCategory {
        match self.0 {
            None => FpCategory::Nan,
            Some(0) => FpCategory::Zero,
            _ => FpCategory::Normal,
        }
    }
    fn floor(self) -> Self {
        self
    }
    fn ceil(self) -> Self {
        self
    }
    fn round(self) -> Self {
        self
    }
    fn trunc(self) -> Self {
        self
    }
    fn fract(self) -> Self {
        Modular(self.0.map(|_| 0))
    }
    /// The field has no absolute value: the element itself (so `|x| = 0` iff `x = 0`).
    fn abs(self) -> Self {
        self
    }
    fn signum(self) -> Self {
        Modular(self.0.map(|x| <u64 as From<_>>::from(x != 0)))
    }
    fn is_sign_positive(self) -> bool {
        self.0.is_some()
    }
    fn is_sign_negative(self) -> bool {
        false
    }
    fn mul_add(self, a: Self, b: Self) -> Self {
        self * a + b
    }
    fn recip(self) -> Self {
        self.inverse()
    }
    fn powi(self, n: i32) -> Self {
        let p = self.pow(<u64 as From<_>>::from(n.unsigned_abs()));
        if n < 0 {
            p.inverse()
        } else {
            p
        }
    }
    fn powf(self, _n: Self) -> Self {
        Modular::NAN
    }
    fn sqrt(self) -> Self {
        if self.0 == Some(0) || self.0 == Some(1) {
            self
        } else {
            Modular::NAN
        }
    }
    fn abs_sub(self, o: Self) -> Self {
        self - o
    }
    fn atan2(self, _o: Self) -> Self {
        Modular::NAN
    }
    fn integer_decode(self) -> (u64, i16, i8) {
        (self.0.unwrap_or(0), 0, 1)
    }
    exact_transcendentals!(field_at);
}

impl Real for Modular {
    /// 0: exact arithmetic, zero tolerance.
    const EPSILON: Self = Modular(Some(0));
    const NAME: &'static str = "integers mod 2^61 - 1";
    /// A finite `f64`, a dyadic fraction `m 2^e`, as `m (2^e mod p)`; not a number otherwise.
    fn lit(x: f64) -> Self {
        if !x.is_finite() {
            return Modular::NAN;
        }
        let (mantissa, exponent, sign) = Float::integer_decode(x);
        let m = Modular::new(<i128 as From<_>>::from(sign) * <i128 as From<_>>::from(mantissa));
        let two = Modular(Some(2));
        let scale = if exponent >= 0 {
            two.pow(exponent as u64)
        } else {
            two.inverse()
                .pow(<u64 as From<_>>::from(exponent.unsigned_abs()))
        };
        m * scale
    }
    /// The representative in `[0, p)` as an `f64` (a field element has no real value).
    fn to_f64_lossless(self) -> f64 {
        self.0.map_or(f64::NAN, |x| x as f64)
    }
    /// No next representable value: the same element.
    fn next_up_ulp(self) -> Self {
        self
    }
    /// No next representable value: the same element.
    fn next_down_ulp(self) -> Self {
        self
    }
}

#[cfg(test)]
mod field_tests {
    use super::*;

    #[test]
    fn the_field_has_inverses_and_exact_literals() {
        let x = Modular::new(123_456_789);
        assert_eq!(x * x.inverse(), Modular::one());
        assert_eq!(Modular::new(-1) + Modular::one(), Modular::zero());
        assert_eq!(
            <Modular as Real>::lit(0.5) * Modular::new(2),
            Modular::one()
        );
        assert_eq!(<Modular as Real>::lit(-3.0), Modular::new(-3));
        assert!((Modular::one() / Modular::zero()).is_nan());
        assert_eq!(Modular::new(3).powi(-1) * Modular::new(3), Modular::one());
        assert!(Modular::new(5).sin().is_nan());
    }
}
