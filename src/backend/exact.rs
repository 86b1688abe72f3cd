//! Exact numbers as library scalars (feature `exact`): [`Rational`], a fraction of `i128`s
//! (num-rational) with checked arithmetic, and [`Modular`], the prime field of integers
//! modulo `2^61 - 1`. Both are [`Field`]s and nothing more: they run the library's polynomial
//! code (compose, inverse, act, hat and vee, Ad, ad, the re-orthonormalisation of products,
//! joint motions from `(cos, sin)`, forward kinematics, PK1's `atan2` arguments) on the
//! [`super::Arrays`] backend exactly, compared with `==`, at zero tolerance. They are not
//! [`super::Real`]: the transcendental parts of the library (exp, log, the subproblems'
//! square roots, every tolerance) do not accept them, by type.
//!
//! Overflow is never a wrap: an operation whose exact result does not fit, or a division by
//! zero, gives the value "not a number", which propagates and is unequal to everything
//! (so that an exact law that overflowed fails instead of passing).
//!
//! ```
//! use screwkin::backend::{exact::Rational, Arrays};
//! use screwkin::lie::SO3;
//! let q = |n: i128, d: i128| Rational::new(n, d);
//! // The Cayley rotation of a = (1/2, 0, 0): a rotation with rational entries.
//! let r = SO3::<Arrays<Rational>>::from_matrix_exact([
//!     [q(1, 1), q(0, 1), q(0, 1)],
//!     [q(0, 1), q(3, 5), q(-4, 5)],
//!     [q(0, 1), q(4, 5), q(3, 5)],
//! ]).unwrap();
//! let rr = r.compose(&r).compose(&r.inverse());
//! assert_eq!(rr.rows(), r.rows()); // exactly: the re-orthonormalisation changes nothing
//! ```
//!
//! The exponential is transcendental, and an exact scalar is not accepted by it (this does
//! not compile; the same line with `f64` for `Rational` does):
//!
//! ```compile_fail
//! use screwkin::backend::{exact::Rational, Arrays};
//! use screwkin::lie::{LieGroup, SO3, SO3Tangent};
//! let z = Rational::int(0);
//! let _ = SO3::<Arrays<Rational>>::exp(&SO3Tangent([z, z, z]));
//! ```
//!
//! ```
//! use screwkin::backend::Arrays;
//! use screwkin::lie::{LieGroup, SO3, SO3Tangent};
//! let z = 0.0_f64;
//! let _ = SO3::<Arrays<f64>>::exp(&SO3Tangent([z, z, z]));
//! ```

use super::Field;
use num_rational::Ratio;
use num_traits::{CheckedAdd, CheckedDiv, CheckedMul, CheckedSub, One, Signed, ToPrimitive, Zero};
use std::cmp::Ordering;
use std::fmt;
use std::ops::{Add, AddAssign, Div, DivAssign, Mul, MulAssign, Neg, Sub, SubAssign};

/// The sign, mantissa and binary exponent of a finite `f64`: `x = sign * mantissa * 2^exp`.
fn decode(x: f64) -> (i128, i32) {
    let bits = x.to_bits();
    let sign: i128 = if bits >> 63 == 0 { 1 } else { -1 };
    let exponent = ((bits >> 52) & 0x7ff) as i32;
    let fraction = i128::from(bits & ((1u64 << 52) - 1));
    if exponent == 0 {
        (sign * fraction, -1074)
    } else {
        (sign * (fraction | (1i128 << 52)), exponent - 1075)
    }
}

/// An exact rational number, or "not a number" (`None`: an overflow or a division by zero).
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

    /// Whether the value is "not a number".
    pub fn is_nan(self) -> bool {
        self.0.is_none()
    }

    /// The exact value of a finite `f64` (every one is a dyadic fraction), or not a number
    /// when it is not finite or does not fit in `i128 / i128`.
    pub fn from_f64(x: f64) -> Self {
        if !x.is_finite() {
            return Rational(None);
        }
        if x == 0.0 {
            return Rational::int(0);
        }
        let (m, exponent) = decode(x);
        let power = 2i128.checked_pow(exponent.unsigned_abs());
        if exponent >= 0 {
            Rational(
                power
                    .and_then(|p| m.checked_mul(p))
                    .map(Ratio::from_integer),
            )
        } else {
            // Reduce first: m 2^e with a large negative e has common factors of 2.
            let shift = m.trailing_zeros().min(exponent.unsigned_abs());
            let (m, e) = (m >> shift, exponent.unsigned_abs() - shift);
            Rational(2i128.checked_pow(e).map(|p| Ratio::new(m, p)))
        }
    }

    fn map2(self, o: Self, f: impl Fn(&Ratio<i128>, &Ratio<i128>) -> Option<Ratio<i128>>) -> Self {
        match (self.0, o.0) {
            (Some(a), Some(b)) => Rational(f(&a, &b)),
            _ => Rational(None),
        }
    }

    /// The nearest `f64` (NaN for not a number).
    pub fn to_f64(self) -> f64 {
        self.0.map_or(f64::NAN, |r| {
            r.numer().to_f64().unwrap_or(f64::NAN) / r.denom().to_f64().unwrap_or(f64::NAN)
        })
    }

    /// `|x|`.
    pub fn abs(self) -> Self {
        Rational(self.0.map(|r| r.abs()))
    }
}

impl PartialEq for Rational {
    /// Equal values; "not a number" is unequal to everything, itself included.
    fn eq(&self, o: &Self) -> bool {
        matches!((self.0, o.0), (Some(a), Some(b)) if a == b)
    }
}

impl PartialOrd for Rational {
    /// The order of the values; "not a number" is unordered.
    fn partial_cmp(&self, o: &Self) -> Option<Ordering> {
        match (self.0, o.0) {
            (Some(a), Some(b)) => Some(a.cmp(&b)),
            _ => None,
        }
    }
}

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

macro_rules! rational_op {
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
rational_op!(Add, add, AddAssign, add_assign, checked_add);
rational_op!(Sub, sub, SubAssign, sub_assign, checked_sub);
rational_op!(Mul, mul, MulAssign, mul_assign, checked_mul);
rational_op!(Div, div, DivAssign, div_assign, checked_div);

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

impl std::iter::Sum for Rational {
    fn sum<I: Iterator<Item = Self>>(it: I) -> Self {
        it.fold(Rational::int(0), |a, b| a + b)
    }
}

impl Field for Rational {
    const NAME: &'static str = "rational";
    /// The exact value of the literal ([`Rational::from_f64`]).
    fn lit(x: f64) -> Self {
        Rational::from_f64(x)
    }
    fn invalid() -> Self {
        Rational::NAN
    }
    /// Exactly zero: exact arithmetic, zero tolerance.
    fn is_negligible(self) -> bool {
        self.is_zero()
    }
    fn is_number(self) -> bool {
        !self.is_nan()
    }
    fn to_f64_approx(self) -> f64 {
        self.to_f64()
    }
}

/// The prime `2^61 - 1` of [`Modular`].
pub const MODULUS: u64 = (1 << 61) - 1;

/// An element of the prime field of integers modulo [`MODULUS`] (`2^61 - 1`), or "not a
/// number" (a division by zero). The library's polynomial code run on random field points
/// checks a polynomial identity of degree `d` in those points with a false-pass probability
/// at most `d / p` per point (Schwartz-Zippel): the field's laws at random points are proofs
/// with probability `1 - 1e-17` each. Literals map exactly: a finite `f64` is a dyadic
/// fraction `m 2^e`, sent to `m (2^e mod p)`. The field has no order, and this type has none.
#[derive(Copy, Clone, Debug)]
pub struct Modular(pub Option<u64>);

impl Modular {
    /// The element `n mod p`.
    pub fn new(n: i128) -> Self {
        Modular(Some(n.rem_euclid(i128::from(MODULUS)) as u64))
    }

    /// Not a number.
    pub const NAN: Modular = Modular(None);

    /// Whether the value is "not a number".
    pub fn is_nan(self) -> bool {
        self.0.is_none()
    }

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
    ((u128::from(a) * u128::from(b)) % u128::from(MODULUS)) as u64
}

impl PartialEq for Modular {
    /// Equal elements; "not a number" is unequal to everything, itself included.
    fn eq(&self, o: &Self) -> bool {
        matches!((self.0, o.0), (Some(a), Some(b)) if a == b)
    }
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

impl std::iter::Sum for Modular {
    fn sum<I: Iterator<Item = Self>>(it: I) -> Self {
        it.fold(Modular::zero(), |a, b| a + b)
    }
}

impl Field for Modular {
    const NAME: &'static str = "integers mod 2^61 - 1";
    /// A finite `f64`, a dyadic fraction `m 2^e`, as `m (2^e mod p)`; not a number otherwise.
    fn lit(x: f64) -> Self {
        if !x.is_finite() {
            return Modular::NAN;
        }
        let (m, exponent) = decode(x);
        let two = Modular(Some(2));
        let scale = if exponent >= 0 {
            two.pow(u64::from(exponent.unsigned_abs()))
        } else {
            two.inverse().pow(u64::from(exponent.unsigned_abs()))
        };
        Modular::new(m) * scale
    }
    fn invalid() -> Self {
        Modular::NAN
    }
    /// Exactly zero: exact arithmetic, zero tolerance.
    fn is_negligible(self) -> bool {
        self.is_zero()
    }
    fn is_number(self) -> bool {
        !self.is_nan()
    }
    /// The representative in `[0, p)` as an `f64` (a field element has no real value).
    fn to_f64_approx(self) -> f64 {
        self.0.map_or(f64::NAN, |x| x as f64)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rational_arithmetic_is_exact_and_overflow_is_not_a_number() {
        let third = Rational::new(1, 3);
        assert_eq!(third + third + third, Rational::int(1));
        // 0.1 as a double is not 1/10: exactly its dyadic value.
        assert_ne!(
            Rational::from_f64(0.1) * Rational::int(10),
            Rational::int(1)
        );
        assert_eq!(
            Rational::from_f64(0.1),
            Rational::new(3602879701896397, 36028797018963968)
        );
        assert_eq!(Rational::from_f64(0.375), Rational::new(3, 8));
        assert_eq!(Rational::from_f64(-19.0), Rational::int(-19));
        assert_eq!(Rational::from_f64(2.5), Rational::new(5, 2));
        assert!(Rational::from_f64(1e300).is_nan(), "does not fit in i128");
        assert!(Rational::from_f64(f64::NAN).is_nan());
        let big = Rational::int(i128::MAX / 2);
        assert!(
            (big * Rational::int(3)).is_nan(),
            "overflow is never a wrap"
        );
        assert!((Rational::int(i128::MIN + 1) - Rational::int(2)).is_nan());
        assert!((Rational::int(1) / Rational::int(0)).is_nan());
        assert!(Rational::NAN != Rational::NAN);
        assert_eq!(-Rational::new(2, 3), Rational::new(-2, 3));
        assert!(Rational::new(1, 3) < Rational::new(1, 2));
        assert_eq!(Rational::default(), Rational::int(0));
        assert!(Rational::int(0).is_negligible());
        assert!(!Rational::new(1, i128::MAX).is_negligible());
        assert_eq!(Rational::new(-3, 4).to_f64_approx(), -0.75);
    }

    #[test]
    fn the_field_has_inverses_and_exact_literals() {
        let x = Modular::new(123_456_789);
        assert_eq!(x * x.inverse(), Modular::one());
        assert_eq!(Modular::new(-1) + Modular::one(), Modular::zero());
        assert_eq!(Modular::lit(0.5) * Modular::new(2), Modular::one());
        assert_eq!(Modular::lit(-3.0), Modular::new(-3));
        assert_eq!(Modular::lit(2.5) * Modular::new(2), Modular::new(5));
        assert_eq!(
            Modular::lit(0.1) * Modular::lit(36028797018963968.0),
            Modular::new(3602879701896397)
        );
        assert!(Modular::lit(f64::INFINITY).is_nan());
        assert!((Modular::one() / Modular::zero()).is_nan());
        assert_eq!(Modular::new(3) / Modular::new(3), Modular::one());
        assert_eq!(Modular::new(MODULUS as i128), Modular::zero());
        assert!(Modular::NAN != Modular::NAN);
        assert!(Modular::zero().is_negligible() && !Modular::one().is_negligible());
    }
}
