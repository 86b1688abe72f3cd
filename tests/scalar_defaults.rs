//! A scalar type of one's own that implements only what `Field` and `Real` require, leaving
//! `Field::is_exactly_one` and `Field::is_exactly_zero` at their defaults, gets the same
//! results as `f64`: the defaults (`false`) only turn the fast paths off. `Plain` is an `f64`
//! in a wrapper, every operation the `f64` one, so its results must be `f64`'s exactly
//! (values compared with `==`, which does not tell the signs of zeros apart: the skipped
//! identity factors can change a zero's sign, nothing else). A default made `true` would make
//! `Twist::exp` skip its normalisation of a non-unit axis and forward kinematics skip every
//! joint; both are checked below.

use num_traits::{Float, FloatConst, Num, NumCast, One, ToPrimitive, Zero};
use screwkin::backend::{Arrays, Field, FieldBackend, Real};
use screwkin::chain::Chain;
use screwkin::lie::Twist;
use screwkin::robonova::model::robonova_right_leg;
use std::fmt;
use std::num::FpCategory;
use std::ops::{
    Add, AddAssign, Div, DivAssign, Mul, MulAssign, Neg, Rem, RemAssign, Sub, SubAssign,
};

/// An `f64` that implements `Real` without its optional methods.
#[derive(Clone, Copy, Debug, Default, PartialEq, PartialOrd)]
struct Plain(f64);

macro_rules! binary {
    ($($tr:ident $m:ident $tra:ident $ma:ident $o:tt),*) => {$(
        impl $tr for Plain {
            type Output = Self;
            fn $m(self, o: Self) -> Self {
                Plain(self.0 $o o.0)
            }
        }
        impl $tra for Plain {
            fn $ma(&mut self, o: Self) {
                self.0 = self.0 $o o.0;
            }
        }
    )*};
}
binary!(Add add AddAssign add_assign +, Sub sub SubAssign sub_assign -,
        Mul mul MulAssign mul_assign *, Div div DivAssign div_assign /,
        Rem rem RemAssign rem_assign %);

impl Neg for Plain {
    type Output = Self;
    fn neg(self) -> Self {
        Plain(-self.0)
    }
}
impl fmt::Display for Plain {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        fmt::Display::fmt(&self.0, f)
    }
}
impl fmt::LowerExp for Plain {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        fmt::LowerExp::fmt(&self.0, f)
    }
}
impl std::iter::Sum for Plain {
    fn sum<I: Iterator<Item = Self>>(it: I) -> Self {
        it.fold(Plain(0.0), |a, b| a + b)
    }
}
impl Zero for Plain {
    fn zero() -> Self {
        Plain(0.0)
    }
    fn is_zero(&self) -> bool {
        self.0 == 0.0
    }
}
impl One for Plain {
    fn one() -> Self {
        Plain(1.0)
    }
}
impl Num for Plain {
    type FromStrRadixErr = <f64 as Num>::FromStrRadixErr;
    fn from_str_radix(s: &str, radix: u32) -> Result<Self, Self::FromStrRadixErr> {
        f64::from_str_radix(s, radix).map(Plain)
    }
}
impl ToPrimitive for Plain {
    fn to_i64(&self) -> Option<i64> {
        self.0.to_i64()
    }
    fn to_u64(&self) -> Option<u64> {
        self.0.to_u64()
    }
    fn to_f64(&self) -> Option<f64> {
        Some(self.0)
    }
}
impl NumCast for Plain {
    fn from<N: ToPrimitive>(n: N) -> Option<Self> {
        n.to_f64().map(Plain)
    }
}

/// Methods of `f64` with the same signature, `Self` for `f64`.
macro_rules! unary {
    ($($m:ident),*) => {$(fn $m(self) -> Self { Plain(self.0.$m()) })*};
}
macro_rules! test {
    ($($m:ident),*) => {$(fn $m(self) -> bool { self.0.$m() })*};
}
macro_rules! constant {
    ($($m:ident = $v:expr),*) => {$(fn $m() -> Self { Plain($v) })*};
}
macro_rules! binary_fn {
    ($($m:ident),*) => {$(fn $m(self, o: Self) -> Self { Plain(self.0.$m(o.0)) })*};
}

impl FloatConst for Plain {
    constant!(
        E = f64::E(),
        FRAC_1_PI = f64::FRAC_1_PI(),
        FRAC_1_SQRT_2 = f64::FRAC_1_SQRT_2(),
        FRAC_2_PI = f64::FRAC_2_PI(),
        FRAC_2_SQRT_PI = f64::FRAC_2_SQRT_PI(),
        FRAC_PI_2 = f64::FRAC_PI_2(),
        FRAC_PI_3 = f64::FRAC_PI_3(),
        FRAC_PI_4 = f64::FRAC_PI_4(),
        FRAC_PI_6 = f64::FRAC_PI_6(),
        FRAC_PI_8 = f64::FRAC_PI_8(),
        LN_10 = f64::LN_10(),
        LN_2 = f64::LN_2(),
        LOG10_E = f64::LOG10_E(),
        LOG2_E = f64::LOG2_E(),
        PI = f64::PI(),
        SQRT_2 = f64::SQRT_2()
    );
}

impl Float for Plain {
    constant!(
        nan = f64::NAN,
        infinity = f64::INFINITY,
        neg_infinity = f64::NEG_INFINITY,
        neg_zero = -0.0,
        min_value = f64::MIN,
        min_positive_value = f64::MIN_POSITIVE,
        max_value = f64::MAX
    );
    test!(
        is_nan,
        is_infinite,
        is_finite,
        is_normal,
        is_sign_positive,
        is_sign_negative
    );
    unary!(
        floor, ceil, round, trunc, fract, abs, signum, exp, exp2, ln, log2, log10, cbrt, sin, cos,
        tan, asin, acos, atan, exp_m1, ln_1p, sinh, cosh, tanh, asinh, acosh, atanh, sqrt, recip
    );
    binary_fn!(powf, log, max, min, hypot, atan2);
    fn classify(self) -> FpCategory {
        self.0.classify()
    }
    fn mul_add(self, a: Self, b: Self) -> Self {
        Plain(self.0.mul_add(a.0, b.0))
    }
    fn powi(self, n: i32) -> Self {
        Plain(self.0.powi(n))
    }
    #[allow(deprecated)]
    fn abs_sub(self, o: Self) -> Self {
        Plain((self.0 - o.0).max(0.0))
    }
    fn sin_cos(self) -> (Self, Self) {
        let (s, c) = self.0.sin_cos();
        (Plain(s), Plain(c))
    }
    fn integer_decode(self) -> (u64, i16, i8) {
        Float::integer_decode(self.0)
    }
}

impl Field for Plain {
    const NAME: &'static str = "plain f64 (Real's defaults)";
    fn lit(x: f64) -> Self {
        Plain(x)
    }
    fn invalid() -> Self {
        Plain(f64::NAN)
    }
    fn is_negligible(self) -> bool {
        self.0.is_negligible()
    }
    fn is_number(self) -> bool {
        self.0.is_finite()
    }
    fn to_f64_approx(self) -> f64 {
        self.0
    }
}

/// `Real` with only its required items (and `Field` above with only its own):
/// `is_exactly_one` and `is_exactly_zero` are the defaults.
impl Real for Plain {
    const EPSILON: Self = Plain(f64::EPSILON);
    fn to_f64_lossless(self) -> f64 {
        self.0
    }
    fn next_up_ulp(self) -> Self {
        Plain(self.0.next_up())
    }
    fn next_down_ulp(self) -> Self {
        Plain(self.0.next_down())
    }
}

type P = Arrays<Plain>;
type F = Arrays<f64>;

fn pose_entries<B: FieldBackend>(g: &screwkin::lie::SE3<B>) -> Vec<f64>
where
    B::Scalar: Real,
{
    g.rows()
        .iter()
        .flatten()
        .map(|x| x.to_f64_lossless())
        .collect()
}

#[test]
fn the_defaults_are_false_and_change_no_result() {
    assert!(!Plain(1.0).is_exactly_one() && !Plain(0.0).is_exactly_zero());
    // A twist whose axis is not of unit length (|w| = 2, so the normalisation matters) and
    // one whose axis is.
    for vw in [
        [1.0, -2.0, 0.5, 0.0, 0.0, 2.0],
        [1.0, -2.0, 0.5, 0.0, 0.6, 0.8],
    ] {
        let plain = Twist::<P>::from_vw_array(vw.map(Plain));
        let float = Twist::<F>::from_vw_array(vw);
        for theta in [0.7, -1.3] {
            assert_eq!(
                pose_entries(&plain.exp(Plain(theta))),
                pose_entries(&float.exp(theta)),
                "twist {vw:?} at {theta}"
            );
        }
    }
    // The leg's forward kinematics, with a joint at exactly 0 and without.
    let plain: Chain<P> = robonova_right_leg();
    let float: Chain<F> = robonova_right_leg();
    for q in [[-0.3, 0.4, -0.8, 0.5, 0.2], [0.0, 0.4, -0.8, 0.0, 0.2]] {
        let fk_plain = plain.fk_space(&q.map(Plain)).unwrap();
        let fk_float = float.fk_space(&q).unwrap();
        assert_eq!(pose_entries(&fk_plain), pose_entries(&fk_float), "{q:?}");
        assert_ne!(pose_entries(&fk_float), pose_entries(float.home()));
    }
}

/// `Real::is_finite_within` at its default (on `Plain`, and on the dual numbers, which keep
/// it to cover the derivative) and `f64`'s own (`|x| <= limit` alone) agree on values, and
/// the default rejects a finite value whose derivative is not finite.
#[test]
fn is_finite_within_rejects_what_is_not_a_finite_value_within_the_limit() {
    use screwkin::backend::dual::Dual;
    let limit = 10.0;
    for (x, within) in [
        (1.0, true),
        (-10.0, true),
        (10.0, true),
        (10.000000000000002, false),
        (-20.0, false),
        (f64::INFINITY, false),
        (f64::NEG_INFINITY, false),
        (f64::NAN, false),
    ] {
        assert_eq!(Real::is_finite_within(x, limit), within, "f64 {x}");
        assert_eq!(
            Real::is_finite_within(Plain(x), Plain(limit)),
            within,
            "Plain {x}"
        );
        let d = Dual::<f64>::new(x, 3.0);
        assert_eq!(
            d.is_finite_within(Dual::<f64>::new(limit, 0.0)),
            within,
            "dual {x}"
        );
    }
    for eps in [f64::NAN, f64::INFINITY] {
        let d = Dual::<f64>::new(1.0, eps);
        assert!(
            !d.is_finite_within(Dual::<f64>::new(limit, 0.0)),
            "derivative {eps}"
        );
    }
}
