//! Floating-point operation counts of the library's own code, by running it on a counting
//! scalar: [`Counted`] is an `f64` that records every `+ - * /`, square root and elementary
//! function applied to it (in a per-thread tally), so that the counts are those of the code
//! as written, not of a hand count. Negation, comparisons and copies are not counted (a
//! negation is a sign flip; comparisons are listed apart).
//!
//! The counts are of the generic code on the [`screwkin::backend::Arrays`] backend (plain
//! `[T; 3]` arrays): the same formulas as the nalgebra backend, which the compiler then
//! vectorises.
//!
//! ```
//! use screwkin_experiments::flops::{count, Counted};
//! let (value, tally) = count(|| Counted::new(2.0) * Counted::new(3.0) + Counted::new(1.0));
//! assert_eq!(value.value(), 7.0);
//! assert_eq!((tally.mul, tally.add), (1, 1));
//! ```

use num_traits::{Float, FloatConst, Num, NumCast, One, ToPrimitive, Zero};
use screwkin::backend::{Field, Real};
use std::cell::{Cell, RefCell};
use std::cmp::Ordering;
use std::fmt;
use std::iter::Sum;
use std::num::FpCategory;
use std::ops::{
    Add, AddAssign, Div, DivAssign, Mul, MulAssign, Neg, Rem, RemAssign, Sub, SubAssign,
};

/// How many operations of each kind a computation performed.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Tally {
    /// Additions and subtractions.
    pub add: u64,
    /// Multiplications.
    pub mul: u64,
    /// Divisions (and reciprocals).
    pub div: u64,
    /// Square roots.
    pub sqrt: u64,
    /// Calls to an elementary function (sin, cos, atan2, asin, acos, ...).
    pub elementary: u64,
    /// Comparisons (`<`, `>`, `==`, min, max, abs, finiteness tests): not floating-point
    /// arithmetic, listed apart.
    pub compare: u64,
}

impl Tally {
    /// `+ - * /` and square roots: the basic operations, one instruction each on this
    /// machine's floating-point unit.
    pub fn basic(&self) -> u64 {
        self.add + self.mul + self.div + self.sqrt
    }
}

thread_local! {
    static TALLY: Cell<Tally> = const { Cell::new(Tally { add: 0, mul: 0, div: 0, sqrt: 0, elementary: 0, compare: 0 }) };
}

fn record(f: impl FnOnce(&mut Tally)) {
    TALLY.with(|t| {
        let mut x = t.get();
        f(&mut x);
        t.set(x);
    });
}

/// Runs `f` and returns its result with the operations it performed on [`Counted`] numbers
/// (on this thread), except those inside a nested `count`, which that count reports.
pub fn count<R>(f: impl FnOnce() -> R) -> (R, Tally) {
    let before = TALLY.with(|t| t.replace(Tally::default()));
    let r = f();
    let tally = TALLY.with(|t| t.replace(before));
    (r, tally)
}

/// The calls to libm's elementary functions that a computation on [`Counted`] numbers made,
/// with their arguments, by function: what [`trace`] records, so that
/// [`LibmCalls::replay`] can make the same calls alone, without the computation around them
/// (`benches/performance.sh` times that replay: the time a method spends in libm, a floor
/// under its own time as long as it calls the same functions).
///
/// `sin_cos` is one call (an optimised `f64` build makes it one call to glibc's `sincos`);
/// `sin` and `cos` called apart are in `other`, with every function but `atan2`, `acos` and
/// `asin`.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct LibmCalls {
    /// The arguments of the `sin_cos` calls.
    pub sin_cos: Vec<f64>,
    /// The arguments `(y, x)` of the `atan2` calls (`y.atan2(x)`).
    pub atan2: Vec<(f64, f64)>,
    /// The arguments of the `acos` calls.
    pub acos: Vec<f64>,
    /// The arguments of the `asin` calls.
    pub asin: Vec<f64>,
    /// Every other elementary function called, by name, with its first argument.
    pub other: Vec<(&'static str, f64)>,
}

impl LibmCalls {
    /// The number of calls of every function.
    pub fn len(&self) -> usize {
        self.replayed() + self.other.len()
    }

    /// The number of calls [`LibmCalls::replay`] makes: all but [`LibmCalls::other`].
    pub fn replayed(&self) -> usize {
        self.sin_cos.len() + self.atan2.len() + self.acos.len() + self.asin.len()
    }

    /// Whether no call was recorded.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Makes the recorded `sin_cos`, `atan2`, `acos` and `asin` calls again, on `f64`, each function's
    /// calls in one loop (no dispatch between them; every argument and result passes through
    /// [`std::hint::black_box`], so that no call is hoisted or dropped); the calls in
    /// [`LibmCalls::other`] are not made. Returns the number of calls made.
    pub fn replay(&self) -> usize {
        use std::hint::black_box;
        for &x in &self.sin_cos {
            black_box(black_box(x).sin_cos());
        }
        for &(y, x) in &self.atan2 {
            black_box(black_box(y).atan2(black_box(x)));
        }
        for &x in &self.acos {
            black_box(black_box(x).acos());
        }
        for &x in &self.asin {
            black_box(black_box(x).asin());
        }
        self.replayed()
    }
}

thread_local! {
    static TRACE: RefCell<Option<LibmCalls>> = const { RefCell::new(None) };
}

fn trace_call(f: impl FnOnce(&mut LibmCalls)) {
    TRACE.with(|t| {
        if let Some(calls) = t.borrow_mut().as_mut() {
            f(calls);
        }
    });
}

/// Runs `f` and returns its result with the libm calls it made on [`Counted`] numbers (on
/// this thread), in the order of each function's calls; a nested `trace` takes the calls
/// made inside it.
///
/// ```
/// use screwkin_experiments::flops::{trace, Counted};
/// use num_traits::Float;
/// let (_, calls) = trace(|| Counted::new(0.5).sin_cos().0 + Counted::new(1.0).atan2(Counted::new(2.0)));
/// assert_eq!((&calls.sin_cos, &calls.atan2), (&vec![0.5], &vec![(1.0, 2.0)]));
/// assert_eq!(calls.replay(), 2);
/// ```
pub fn trace<R>(f: impl FnOnce() -> R) -> (R, LibmCalls) {
    let before = TRACE.with(|t| t.replace(Some(LibmCalls::default())));
    let r = f();
    let calls = TRACE.with(|t| t.replace(before)).unwrap_or_default();
    (r, calls)
}

/// An `f64` whose operations are counted (see the [module documentation](self)).
#[derive(Clone, Copy, Debug, Default)]
pub struct Counted(f64);

impl Counted {
    /// The number `x`.
    pub const fn new(x: f64) -> Self {
        Counted(x)
    }
    /// The value.
    pub fn value(self) -> f64 {
        self.0
    }
}

impl From<f64> for Counted {
    fn from(x: f64) -> Self {
        Counted(x)
    }
}

macro_rules! binary {
    ($tr:ident, $m:ident, $tra:ident, $ma:ident, $o:tt, $field:ident) => {
        impl $tr for Counted {
            type Output = Self;
            #[allow(clippy::suspicious_arithmetic_impl)] // the tally's `+= 1`
            fn $m(self, o: Self) -> Self {
                record(|t| t.$field += 1);
                Counted(self.0 $o o.0)
            }
        }
        impl $tra for Counted {
            fn $ma(&mut self, o: Self) {
                *self = *self $o o;
            }
        }
    };
}
binary!(Add, add, AddAssign, add_assign, +, add);
binary!(Sub, sub, SubAssign, sub_assign, -, add);
binary!(Mul, mul, MulAssign, mul_assign, *, mul);
binary!(Div, div, DivAssign, div_assign, /, div);

impl Rem for Counted {
    type Output = Self;
    #[allow(clippy::suspicious_arithmetic_impl)] // the tally's `+= 1`
    fn rem(self, o: Self) -> Self {
        record(|t| t.div += 1);
        Counted(self.0 % o.0)
    }
}
impl RemAssign for Counted {
    fn rem_assign(&mut self, o: Self) {
        *self = *self % o;
    }
}
impl Neg for Counted {
    type Output = Self;
    fn neg(self) -> Self {
        Counted(-self.0)
    }
}
impl PartialEq for Counted {
    fn eq(&self, o: &Self) -> bool {
        record(|t| t.compare += 1);
        self.0 == o.0
    }
}
impl PartialOrd for Counted {
    fn partial_cmp(&self, o: &Self) -> Option<Ordering> {
        record(|t| t.compare += 1);
        self.0.partial_cmp(&o.0)
    }
}
impl fmt::Display for Counted {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        fmt::Display::fmt(&self.0, f)
    }
}
impl fmt::LowerExp for Counted {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        fmt::LowerExp::fmt(&self.0, f)
    }
}
impl Sum for Counted {
    fn sum<I: Iterator<Item = Self>>(it: I) -> Self {
        it.fold(Self::zero(), |a, b| a + b)
    }
}
impl Zero for Counted {
    fn zero() -> Self {
        Counted(0.0)
    }
    fn is_zero(&self) -> bool {
        record(|t| t.compare += 1);
        self.0 == 0.0
    }
}
impl One for Counted {
    fn one() -> Self {
        Counted(1.0)
    }
}
impl Num for Counted {
    type FromStrRadixErr = <f64 as Num>::FromStrRadixErr;
    fn from_str_radix(s: &str, radix: u32) -> Result<Self, Self::FromStrRadixErr> {
        f64::from_str_radix(s, radix).map(Counted)
    }
}
impl ToPrimitive for Counted {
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
impl NumCast for Counted {
    fn from<N: ToPrimitive>(n: N) -> Option<Self> {
        n.to_f64().map(Counted)
    }
}

macro_rules! consts {
    ($($c:ident),*) => {
        $(fn $c() -> Self { Counted(<f64 as FloatConst>::$c()) })*
    };
}
impl FloatConst for Counted {
    consts!(
        E,
        FRAC_1_PI,
        FRAC_1_SQRT_2,
        FRAC_2_PI,
        FRAC_2_SQRT_PI,
        FRAC_PI_2,
        FRAC_PI_3,
        FRAC_PI_4,
        FRAC_PI_6,
        FRAC_PI_8,
        LN_10,
        LN_2,
        LOG10_E,
        LOG2_E,
        PI,
        SQRT_2
    );
}

/// An elementary function of one argument, counted as one call.
macro_rules! elementary {
    ($($m:ident),*) => {
        $(fn $m(self) -> Self {
            record(|t| t.elementary += 1);
            let x = self.0;
            trace_call(|c| {
                if stringify!($m) == "acos" {
                    c.acos.push(x)
                } else if stringify!($m) == "asin" {
                    c.asin.push(x)
                } else {
                    c.other.push((stringify!($m), x))
                }
            });
            Counted(self.0.$m())
        })*
    };
}
/// A test or piecewise function, counted as a comparison.
macro_rules! piecewise {
    ($($m:ident),*) => {
        $(fn $m(self) -> Self {
            record(|t| t.compare += 1);
            Counted(self.0.$m())
        })*
    };
}
/// A classification, counted as a comparison.
macro_rules! test {
    ($($m:ident),*) => {
        $(fn $m(self) -> bool {
            record(|t| t.compare += 1);
            self.0.$m()
        })*
    };
}

impl Float for Counted {
    fn nan() -> Self {
        Counted(f64::NAN)
    }
    fn infinity() -> Self {
        Counted(f64::INFINITY)
    }
    fn neg_infinity() -> Self {
        Counted(f64::NEG_INFINITY)
    }
    fn neg_zero() -> Self {
        Counted(-0.0)
    }
    fn min_value() -> Self {
        Counted(f64::MIN)
    }
    fn min_positive_value() -> Self {
        Counted(f64::MIN_POSITIVE)
    }
    fn max_value() -> Self {
        Counted(f64::MAX)
    }
    test!(
        is_nan,
        is_infinite,
        is_finite,
        is_normal,
        is_sign_positive,
        is_sign_negative
    );
    fn classify(self) -> FpCategory {
        record(|t| t.compare += 1);
        self.0.classify()
    }
    piecewise!(floor, ceil, round, trunc, fract, abs, signum);
    elementary!(
        exp, exp2, ln, log2, log10, cbrt, sin, cos, tan, asin, acos, atan, exp_m1, ln_1p, sinh,
        cosh, tanh, asinh, acosh, atanh
    );
    fn mul_add(self, a: Self, b: Self) -> Self {
        self * a + b
    }
    fn recip(self) -> Self {
        Self::one() / self
    }
    fn powi(self, n: i32) -> Self {
        record(|t| t.elementary += 1);
        trace_call(|c| c.other.push(("powi", self.0)));
        Counted(self.0.powi(n))
    }
    fn powf(self, n: Self) -> Self {
        record(|t| t.elementary += 1);
        trace_call(|c| c.other.push(("powf", self.0)));
        Counted(self.0.powf(n.0))
    }
    fn sqrt(self) -> Self {
        record(|t| t.sqrt += 1);
        Counted(self.0.sqrt())
    }
    fn log(self, base: Self) -> Self {
        record(|t| t.elementary += 1);
        trace_call(|c| c.other.push(("log", self.0)));
        Counted(self.0.log(base.0))
    }
    fn max(self, o: Self) -> Self {
        record(|t| t.compare += 1);
        Counted(self.0.max(o.0))
    }
    fn min(self, o: Self) -> Self {
        record(|t| t.compare += 1);
        Counted(self.0.min(o.0))
    }
    #[allow(deprecated)]
    fn abs_sub(self, o: Self) -> Self {
        record(|t| t.add += 1);
        Counted((self.0 - o.0).max(0.0))
    }
    fn hypot(self, o: Self) -> Self {
        record(|t| t.elementary += 1);
        trace_call(|c| c.other.push(("hypot", self.0)));
        Counted(self.0.hypot(o.0))
    }
    fn atan2(self, o: Self) -> Self {
        record(|t| t.elementary += 1);
        trace_call(|c| c.atan2.push((self.0, o.0)));
        Counted(self.0.atan2(o.0))
    }
    /// Counted as two elementary functions (a sine and a cosine), traced as one call.
    fn sin_cos(self) -> (Self, Self) {
        record(|t| t.elementary += 2);
        trace_call(|c| c.sin_cos.push(self.0));
        let (s, c) = self.0.sin_cos();
        (Counted(s), Counted(c))
    }
    fn integer_decode(self) -> (u64, i16, i8) {
        Float::integer_decode(self.0)
    }
}

impl Field for Counted {
    const NAME: &'static str = "counted f64";
    fn lit(x: f64) -> Self {
        Counted(x)
    }
    fn invalid() -> Self {
        Counted(f64::NAN)
    }
    fn is_negligible(self) -> bool {
        record(|t| t.compare += 1);
        self.0.is_negligible()
    }
    fn is_number(self) -> bool {
        record(|t| t.compare += 1);
        self.0.is_finite()
    }
    fn to_f64_approx(self) -> f64 {
        self.0
    }
    fn is_exactly_one(self) -> bool {
        record(|t| t.compare += 1);
        self.0 == 1.0
    }
    fn is_exactly_zero(self) -> bool {
        record(|t| t.compare += 1);
        self.0 == 0.0
    }
}

impl Real for Counted {
    const EPSILON: Self = Counted(f64::EPSILON);
    fn to_f64_lossless(self) -> f64 {
        self.0
    }
    fn next_up_ulp(self) -> Self {
        Counted(self.0.next_up())
    }
    fn next_down_ulp(self) -> Self {
        Counted(self.0.next_down())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use screwkin::backend::{Arrays, FieldBackend};
    use screwkin::lie::{LieGroup, SO3Tangent, SO3};

    type C = Arrays<Counted>;

    #[test]
    fn a_dot_product_is_three_multiplications_and_two_additions() {
        let (a, b) = (
            C::vec3(1.0.into(), 2.0.into(), 3.0.into()),
            C::vec3(4.0.into(), 5.0.into(), 6.0.into()),
        );
        let (d, t) = count(|| C::dot(&a, &b));
        assert_eq!(d.value(), 32.0);
        assert_eq!(
            t,
            Tally {
                add: 2,
                mul: 3,
                ..Tally::default()
            }
        );
    }

    #[test]
    fn counts_are_per_call_and_nest() {
        let x = Counted::new(2.0);
        let (_, outer) = count(|| {
            let _ = x * x;
            let (_, inner) = count(|| x.sqrt() + x);
            assert_eq!((inner.sqrt, inner.add, inner.mul), (1, 1, 0));
            x / x
        });
        // The inner count is the inner computation's only.
        assert_eq!((outer.mul, outer.div, outer.sqrt, outer.add), (1, 1, 0, 0));
    }

    #[test]
    fn the_counted_exponential_is_the_f64_one() {
        // 1.39 rad, below a quarter turn (the coefficients' series: no square root and no
        // `sin_cos`), and 2.47 rad above it: one square root, and the sine and cosine of
        // theta / 2 (one `sin_cos`).
        for (phi, calls) in [([0.3, -1.1, 0.8], (0, 0)), ([0.5, -1.9, 1.5], (1, 2))] {
            let (r, t) = count(|| {
                SO3::<C>::exp(&SO3Tangent::new(
                    phi[0].into(),
                    phi[1].into(),
                    phi[2].into(),
                ))
            });
            let expected = SO3::<Arrays<f64>>::exp(&SO3Tangent::new(phi[0], phi[1], phi[2]));
            let rows = r.rows().map(|row| row.map(Counted::value));
            assert_eq!(rows, expected.rows());
            assert_eq!((t.sqrt, t.elementary), calls, "{phi:?}");
        }
    }

    #[test]
    fn a_trace_holds_each_call_with_its_arguments_and_only_the_inner_ones() {
        let (x, y) = (Counted::new(0.3), Counted::new(-0.8));
        let ((_, inner), outer) = trace(|| {
            let _ = x.sin_cos();
            let _ = y.acos();
            let _ = x.asin();
            let nested = trace(|| x.atan2(y));
            let _ = x.sin();
            nested
        });
        assert_eq!(inner.atan2, vec![(0.3, -0.8)]);
        assert_eq!(inner.len(), 1);
        assert_eq!(outer.sin_cos, vec![0.3]);
        assert_eq!(outer.acos, vec![-0.8]);
        assert_eq!(outer.asin, vec![0.3]);
        assert!(outer.atan2.is_empty());
        assert_eq!(outer.other, vec![("sin", 0.3)]);
        // The replay makes the sin_cos, the acos and the asin, not the `other` sine.
        assert_eq!(outer.replay(), 3);
        assert_eq!(outer.len(), 4);
        // Outside a trace nothing is recorded.
        let _ = x.sin_cos();
        let ((), none) = trace(|| ());
        assert!(none.is_empty());
    }

    #[test]
    fn the_walk_traces_every_elementary_call_it_counts() {
        let data = crate::thesis_data::thesis().unwrap();
        let leg = screwkin::robonova::model::robonova_right_leg::<C>();
        let walk: Vec<[Counted; 3]> = data.walk.iter().map(|h| h.map(Counted::new)).collect();
        let ((steps, calls), tally) = count(|| {
            trace(|| {
                screwkin::robonova::thesis_ik::step_sequence(
                    &leg,
                    &walk,
                    screwkin::robonova::thesis_ik::FixPointOptions::default(),
                    screwkin::ik::Limits::Ignore,
                )
                .unwrap()
            })
        });
        // The counted walk is the f64 one: the same passes at every position (151).
        let plain = screwkin::robonova::thesis_ik::step_sequence(
            &screwkin::robonova::model::robonova_right_leg::<Arrays<f64>>(),
            &data.walk,
            screwkin::robonova::thesis_ik::FixPointOptions::default(),
            screwkin::ik::Limits::Ignore,
        )
        .unwrap();
        let passes = |i: usize| (steps[i].solution.iterations, plain[i].solution.iterations);
        assert!((0..8).all(|i| passes(i).0 == passes(i).1));
        assert_eq!(
            plain.iter().map(|s| s.solution.iterations).sum::<usize>(),
            151
        );
        // A sin_cos counts two (a sine and a cosine), every other call one.
        let counted = calls.sin_cos.len() + calls.len();
        assert_eq!(counted as u64, tally.elementary);
        assert!(calls.sin_cos.len() > 100 && calls.atan2.len() > 100);
        // The replay makes them all.
        assert!(calls.other.is_empty(), "{:?}", calls.other);
        assert_eq!(calls.replay(), calls.len());
    }
}
