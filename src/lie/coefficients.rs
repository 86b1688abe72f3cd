//! The scalar coefficient functions of the SO(3) and SE(3) exponential, logarithm and
//! Jacobians, each accurate to a few ulp for every angle, with a Taylor branch near zero.
//!
//! Every closed form here divides a difference that vanishes at `theta = 0` by a power of
//! `theta`, so evaluated directly it loses digits as `theta -> 0` (the
//! `(1 - theta^2/2 - cos theta)/theta^4` of the SE(3) Jacobian loses all of them below about
//! `1e-4`). Below [`SERIES_THRESHOLD`] each function is therefore summed from its Taylor
//! series instead, with enough terms that the truncation error is below `f64::EPSILON`
//! relative at the threshold. Above it, a closed form with `theta^k` in its denominator has
//! an absolute cancellation error of about `eps / theta^k`, and every formula that uses it
//! multiplies it by a matrix of size `theta^(k-2)` times its input: the error it adds to an
//! exponential or Jacobian is at most `eps / SERIES_THRESHOLD^2 = 4 eps` (relative to the
//! input). So the two branches meet within a few ulp, and the formulas are continuous across
//! the threshold to working precision (the tests step one ulp either side of it).
//!
//! The three coefficients of the exponential keep their series further, up to
//! [`EXP_SERIES_THRESHOLD`] (a quarter turn), as polynomials with precomputed coefficients:
//! there they are as accurate as the closed forms and need neither `sqrt` nor `sin_cos`.
//!
//! Notation follows Solà, Deray & Atchuthan (2018), "A micro Lie theory for state estimation
//! in robotics", Appendices B (SO(3)) and D (SE(3)).

use crate::backend::Real;

/// Below this angle (radians) every coefficient is summed from its Taylor series (the
/// exponential's three, further: [`EXP_SERIES_THRESHOLD`]).
///
/// One threshold for all coefficients and both scalar types keeps the branch structure
/// simple to test: at `theta = 0.5` twelve terms of each series are exact to below
/// `1e-20` relative, and the closed forms have lost at most two bits.
pub const SERIES_THRESHOLD: f64 = 0.5;

/// Number of Taylor terms summed below [`SERIES_THRESHOLD`].
const TERMS: usize = 12;

/// `sum_{k>=0} (-1)^k t^k / (2k + n)!` for `t = theta^2`, by the term recurrence
/// `term_{k+1} = -term_k t / ((2k+n+1)(2k+n+2))`, summed from the smallest term up.
fn factorial_series<T: Real>(theta_sq: T, n: u32) -> T {
    let mut first = T::one();
    for i in 2..=n {
        first /= T::lit(f64::from(i));
    }
    let mut terms = [T::zero(); TERMS];
    terms[0] = first;
    for k in 1..TERMS {
        let m = f64::from(2 * (k as u32 - 1) + n);
        terms[k] = -terms[k - 1] * theta_sq / T::lit((m + 1.0) * (m + 2.0));
    }
    terms.iter().rev().fold(T::zero(), |acc, &x| acc + x)
}

/// Below this angle (radians), a quarter turn, the three coefficients of the exponential
/// ([`sin_over_theta`], [`one_minus_cos_over_theta_sq`],
/// [`theta_minus_sin_over_theta_cubed`] and their `_from_sq` forms, and
/// [`exp_coefficients_from_sq`]) are their Taylor polynomials of degree 10 in `theta^2`,
/// with no square root, no `sin_cos` and no division; the other coefficients switch at
/// [`SERIES_THRESHOLD`].
///
/// Why a quarter turn: there the first term left out is below `1.3e-18` of the value, and
/// the sum of the terms' magnitudes is at most about 2.3 times the value
/// (`sinh(theta) / sin(theta)` for `sin(theta)/theta`, less for the other two), so rounding
/// adds little. Against 50-digit values at 20,000 angles of `[0, pi/2)` the largest errors
/// were 1.54, 1.19 and 1.82 eps (`proofs/series_coefficients.py`, which checks 2 eps, on an
/// evaluation that `tests/coefficients.rs` shows to be this one bit for bit): a sample, not
/// a proof. The closed forms above the threshold are within about 4 ulp. Towards `pi`,
/// `sin(theta)/theta` falls to 0 and its series cancels without bound.
pub const EXP_SERIES_THRESHOLD: f64 = core::f64::consts::FRAC_PI_2;

/// Number of Taylor terms of the exponential's coefficients below [`EXP_SERIES_THRESHOLD`].
const EXP_TERMS: usize = 11;

/// `1 / n!`: the exact factorial rounded to `f64`, then the quotient rounded (two roundings,
/// within an ulp of `1 / n!`).
const fn inverse_factorial(n: u32) -> f64 {
    let mut factorial: u128 = 1;
    let mut i = 2;
    while i <= n {
        factorial *= i as u128;
        i += 1;
    }
    1.0 / (factorial as f64)
}

/// `(-1)^k / (2k + n)!` for `k = 0..EXP_TERMS`: the Taylor coefficients, in powers of
/// `theta^2`, of `sin(theta)/theta` (`n = 1`), `(1 - cos(theta))/theta^2` (2) and
/// `(theta - sin(theta))/theta^3` (3).
const fn exp_series_coefficients(n: u32) -> [f64; EXP_TERMS] {
    let mut c = [0.0; EXP_TERMS];
    let mut k = 0;
    while k < EXP_TERMS {
        let magnitude = inverse_factorial(2 * k as u32 + n);
        c[k] = if k % 2 == 0 { magnitude } else { -magnitude };
        k += 1;
    }
    c
}

/// The Taylor coefficients of the exponential's three coefficients, in the order of
/// [`exp_coefficients_from_sq`].
const EXP_SERIES: [[f64; EXP_TERMS]; 3] = [
    exp_series_coefficients(1),
    exp_series_coefficients(2),
    exp_series_coefficients(3),
];

/// The powers `[x, x^2, x^4, x^8]` of `x = theta^2` that [`exp_series`] combines.
#[inline]
fn estrin_powers<T: Real>(theta_sq: T) -> [T; 4] {
    let x2 = theta_sq * theta_sq;
    let x4 = x2 * x2;
    [theta_sq, x2, x4, x4 * x4]
}

/// `sum_k c[k] x^k` for the 11 coefficients `c`, by Estrin's scheme (pairs, then pairs of
/// pairs, with the powers of [`estrin_powers`]): the same terms as Horner's rule, in a chain
/// of seven dependent operations instead of twenty (no fused multiply-add on baseline
/// x86-64), so that the three coefficients are ready sooner: faster than Horner's rule and
/// than `sin_cos` (`benches/lie_groups.rs`). Horner's rule is a little more accurate
/// (within an ulp either way; `tests/coefficients.rs` bounds this one) but slower.
#[inline]
fn exp_series<T: Real>(c: &[f64; EXP_TERMS], [x, x2, x4, x8]: [T; 4]) -> T {
    let l = |i: usize| T::lit(c[i]);
    let low = (l(0) + l(1) * x) + (l(2) + l(3) * x) * x2;
    let middle = (l(4) + l(5) * x) + (l(6) + l(7) * x) * x2;
    let high = (l(8) + l(9) * x) + l(10) * x2;
    (low + middle * x4) + high * x8
}

/// Whether the exponential's coefficients take their series branch at this `theta^2`:
/// `theta^2 < EXP_SERIES_THRESHOLD^2` (the same test as `|theta| < EXP_SERIES_THRESHOLD`,
/// `tests/coefficients.rs`).
///
/// ```
/// use screwkin::lie::coefficients::{in_exp_series_branch, EXP_SERIES_THRESHOLD};
/// assert!(in_exp_series_branch(EXP_SERIES_THRESHOLD.next_down().powi(2)));
/// assert!(!in_exp_series_branch(EXP_SERIES_THRESHOLD * EXP_SERIES_THRESHOLD));
/// ```
pub fn in_exp_series_branch<T: Real>(theta_sq: T) -> bool {
    theta_sq < T::lit(EXP_SERIES_THRESHOLD * EXP_SERIES_THRESHOLD)
}

/// Whether the coefficients of this module take their series branch at this `theta^2`:
/// `theta^2 < SERIES_THRESHOLD^2`, which for a given `theta` is the same test as
/// `|theta| < SERIES_THRESHOLD` (the square of the largest value below the threshold rounds
/// below its square). For edge-case tests that want each side of the switch.
///
/// ```
/// use screwkin::lie::coefficients::{in_series_branch, SERIES_THRESHOLD};
/// assert!(in_series_branch(SERIES_THRESHOLD.next_down().powi(2)));
/// assert!(!in_series_branch(SERIES_THRESHOLD * SERIES_THRESHOLD));
/// ```
pub fn in_series_branch<T: Real>(theta_sq: T) -> bool {
    theta_sq < T::lit(SERIES_THRESHOLD * SERIES_THRESHOLD)
}

/// `1 - cos(theta)`, as `2 sin^2(theta / 2)`: the direct difference keeps only about
/// `16 + 2 log10(theta)` digits for small angles (at `theta = 1e-6`, ten).
pub fn one_minus_cos<T: Real>(theta: T) -> T {
    let s = (theta * T::lit(0.5)).sin();
    T::lit(2.0) * s * s
}

/// `(sin(theta), 1 - cos(theta))` from one `sin_cos(theta / 2)`, by the double-angle
/// formulas `sin(theta) = 2 sin(theta/2) cos(theta/2)` and `1 - cos(theta) = 2 sin^2(theta/2)`
/// (the second is [`one_minus_cos`], bit for bit): one `sin_cos`, which LLVM merges into one
/// call to glibc's `sincos` in an optimised build (two calls, `sin` and `cos`, elsewhere),
/// instead of two sines. `sin(theta)` so formed carries three roundings (the half-angle sine
/// and cosine and the product): within 1.5 eps relative, under 3 ulp (measured against
/// mpmath: at most 1.9 ulp).
///
/// ```
/// use screwkin::lie::coefficients::{one_minus_cos, sin_and_one_minus_cos};
/// for t in [1e-9_f64, 0.3, 1.7, 3.1, -2.0, 40.0] {
///     let (s, omc) = sin_and_one_minus_cos(t);
///     assert!((s - t.sin()).abs() <= 2.0 * f64::EPSILON * t.sin().abs().max(f64::MIN_POSITIVE));
///     assert_eq!(omc, one_minus_cos(t));
/// }
/// ```
#[inline]
pub fn sin_and_one_minus_cos<T: Real>(theta: T) -> (T, T) {
    let (s, c) = (theta * T::lit(0.5)).sin_cos();
    let two_s = T::lit(2.0) * s;
    (two_s * c, two_s * s)
}

/// `[1 / theta, 1 / theta^2, 1 / theta^3]` from one division, `1 / (theta theta)`: the
/// coefficients below multiply by them instead of dividing: one division instead of three,
/// depending on `theta` only (the compiler may place it after the `sin_cos` call or beside
/// it). The angles from [`EXP_SERIES_THRESHOLD`] on take this branch. A product by the
/// rounded reciprocals is within about 4 ulp of the quotient, against half an ulp for three
/// divisions (`tests/coefficients.rs` checks every coefficient against 50-digit values to
/// 8 eps).
#[inline]
fn reciprocal_powers<T: Real>(theta: T) -> [T; 3] {
    let inv_sq = T::one() / (theta * theta);
    let inv = theta * inv_sq;
    [inv, inv_sq, inv * inv_sq]
}

/// `sin(theta) / theta` (1 at `theta = 0`).
pub fn sin_over_theta<T: Real>(theta: T) -> T {
    sin_over_theta_impl(theta * theta, || theta)
}

/// The same function of `theta^2` (see [`sin_over_theta`]): its derivative is finite at
/// `theta = 0`, where `theta = sqrt(theta^2)` has none, so that automatic differentiation
/// through the exponential and the Jacobians works at the identity.
pub fn sin_over_theta_from_sq<T: Real>(theta_sq: T) -> T {
    sin_over_theta_impl(theta_sq, || theta_sq.sqrt())
}

fn sin_over_theta_impl<T: Real>(theta_sq: T, theta: impl FnOnce() -> T) -> T {
    if in_exp_series_branch(theta_sq) {
        exp_series(&EXP_SERIES[0], estrin_powers(theta_sq))
    } else {
        let theta = theta();
        sin_and_one_minus_cos(theta).0 * reciprocal_powers(theta)[0]
    }
}

/// `(1 - cos(theta)) / theta^2` (1/2 at `theta = 0`).
pub fn one_minus_cos_over_theta_sq<T: Real>(theta: T) -> T {
    one_minus_cos_over_theta_sq_impl(theta * theta, || theta)
}

/// The same function of `theta^2` (see [`one_minus_cos_over_theta_sq`]): its derivative is finite at
/// `theta = 0`, where `theta = sqrt(theta^2)` has none, so that automatic differentiation
/// through the exponential and the Jacobians works at the identity.
pub fn one_minus_cos_over_theta_sq_from_sq<T: Real>(theta_sq: T) -> T {
    one_minus_cos_over_theta_sq_impl(theta_sq, || theta_sq.sqrt())
}

fn one_minus_cos_over_theta_sq_impl<T: Real>(theta_sq: T, theta: impl FnOnce() -> T) -> T {
    if in_exp_series_branch(theta_sq) {
        exp_series(&EXP_SERIES[1], estrin_powers(theta_sq))
    } else {
        let theta = theta();
        sin_and_one_minus_cos(theta).1 * reciprocal_powers(theta)[1]
    }
}

/// `(theta - sin(theta)) / theta^3` (1/6 at `theta = 0`).
pub fn theta_minus_sin_over_theta_cubed<T: Real>(theta: T) -> T {
    theta_minus_sin_over_theta_cubed_impl(theta * theta, || theta)
}

/// The same function of `theta^2` (see [`theta_minus_sin_over_theta_cubed`]): its derivative is finite at
/// `theta = 0`, where `theta = sqrt(theta^2)` has none, so that automatic differentiation
/// through the exponential and the Jacobians works at the identity.
pub fn theta_minus_sin_over_theta_cubed_from_sq<T: Real>(theta_sq: T) -> T {
    theta_minus_sin_over_theta_cubed_impl(theta_sq, || theta_sq.sqrt())
}

fn theta_minus_sin_over_theta_cubed_impl<T: Real>(theta_sq: T, theta: impl FnOnce() -> T) -> T {
    if in_exp_series_branch(theta_sq) {
        exp_series(&EXP_SERIES[2], estrin_powers(theta_sq))
    } else {
        let theta = theta();
        (theta - sin_and_one_minus_cos(theta).0) * reciprocal_powers(theta)[2]
    }
}

/// The three coefficients of the SO(3) and SE(3) exponentials, `[sin(theta)/theta,
/// (1 - cos(theta))/theta^2, (theta - sin(theta))/theta^3]` (Solà et al. 2018, eqs. 132 and
/// 174), from `theta^2`: below [`EXP_SERIES_THRESHOLD`] their Taylor polynomials, sharing the
/// powers of `theta^2`; above it with one square root and one `sin_cos` of the half angle
/// ([`sin_and_one_minus_cos`]). Bit for bit [`sin_over_theta_from_sq`],
/// [`one_minus_cos_over_theta_sq_from_sq`] and [`theta_minus_sin_over_theta_cubed_from_sq`],
/// which evaluated one by one take three square roots and three `sin_cos` above it.
///
/// ```
/// use screwkin::lie::coefficients::*;
/// for t2 in [0.0, 0.01, 0.25, 0.3, 2.0, 2.5, 9.0] {
///     let [a, b, c] = exp_coefficients_from_sq(t2);
///     assert_eq!(a, sin_over_theta_from_sq(t2));
///     assert_eq!(b, one_minus_cos_over_theta_sq_from_sq(t2));
///     assert_eq!(c, theta_minus_sin_over_theta_cubed_from_sq(t2));
/// }
/// ```
pub fn exp_coefficients_from_sq<T: Real>(theta_sq: T) -> [T; 3] {
    if in_exp_series_branch(theta_sq) {
        let powers = estrin_powers(theta_sq);
        [
            exp_series(&EXP_SERIES[0], powers),
            exp_series(&EXP_SERIES[1], powers),
            exp_series(&EXP_SERIES[2], powers),
        ]
    } else {
        let theta = theta_sq.sqrt();
        let (sin, one_minus_cos) = sin_and_one_minus_cos(theta);
        let [inv, inv_sq, inv_cubed] = reciprocal_powers(theta);
        [sin * inv, one_minus_cos * inv_sq, (theta - sin) * inv_cubed]
    }
}

/// `(1 - theta^2/2 - cos(theta)) / theta^4` (-1/24 at `theta = 0`), a coefficient of the
/// SE(3) Jacobian block `Q` (Solà et al. 2018, eq. 180).
pub fn se3_q_coefficient_4<T: Real>(theta: T) -> T {
    se3_q_coefficient_4_impl(theta * theta, || theta)
}

/// The same function of `theta^2` (see [`se3_q_coefficient_4`]; finite derivative at 0).
pub fn se3_q_coefficient_4_from_sq<T: Real>(theta_sq: T) -> T {
    se3_q_coefficient_4_impl(theta_sq, || theta_sq.sqrt())
}

fn se3_q_coefficient_4_impl<T: Real>(theta_sq: T, theta: impl FnOnce() -> T) -> T {
    if in_series_branch(theta_sq) {
        -factorial_series(theta_sq, 4)
    } else {
        let theta = theta();
        let t2 = theta * theta;
        (T::one() - t2 / T::lit(2.0) - theta.cos()) / (t2 * t2)
    }
}

/// `(theta - sin(theta) - theta^3/6) / theta^5` (-1/120 at `theta = 0`), a coefficient of the
/// SE(3) Jacobian block `Q` (Solà et al. 2018, eq. 180).
pub fn se3_q_coefficient_5<T: Real>(theta: T) -> T {
    se3_q_coefficient_5_impl(theta * theta, || theta)
}

/// The same function of `theta^2` (see [`se3_q_coefficient_5`]; finite derivative at 0).
pub fn se3_q_coefficient_5_from_sq<T: Real>(theta_sq: T) -> T {
    se3_q_coefficient_5_impl(theta_sq, || theta_sq.sqrt())
}

fn se3_q_coefficient_5_impl<T: Real>(theta_sq: T, theta: impl FnOnce() -> T) -> T {
    if in_series_branch(theta_sq) {
        -factorial_series(theta_sq, 5)
    } else {
        let theta = theta();
        let t2 = theta * theta;
        (theta - theta.sin() - t2 * theta / T::lit(6.0)) / (t2 * t2 * theta)
    }
}

/// Taylor coefficients of [`inverse_jacobian_coefficient`] in powers of `theta^2`:
/// `(-1)^k B_{2k+2} / (2k+2)!` with `B` the Bernoulli numbers (exact fractions; the script
/// `proofs/series_coefficients.py` re-derives them with sympy).
const INVERSE_JACOBIAN_SERIES: [f64; 10] = [
    1.0 / 12.0,
    1.0 / 720.0,
    1.0 / 30240.0,
    1.0 / 1209600.0,
    1.0 / 47900160.0,
    691.0 / 1307674368000.0,
    1.0 / 74724249600.0,
    3617.0 / 10670622842880000.0,
    43867.0 / 5109094217170944000.0,
    174611.0 / 802857662698291200000.0,
];

/// `1/theta^2 - (1 + cos(theta)) / (2 theta sin(theta))` (1/12 at `theta = 0`), the
/// coefficient of `[phi]x^2` in the inverse SO(3) Jacobians (Solà et al. 2018, eqs. 144
/// and 146).
///
/// Evaluated as `1/theta^2 - cot(theta/2) / (2 theta)`, which is the same function but finite
/// at `theta = pi` (where the printed form is 0/0); it is singular at `theta = 2 pi`, outside
/// the range `[0, pi]` that `SO3::log` returns.
pub fn inverse_jacobian_coefficient<T: Real>(theta: T) -> T {
    inverse_jacobian_coefficient_impl(theta * theta, || theta)
}

/// The same function of `theta^2` (see [`inverse_jacobian_coefficient`]; finite derivative
/// at 0).
pub fn inverse_jacobian_coefficient_from_sq<T: Real>(theta_sq: T) -> T {
    inverse_jacobian_coefficient_impl(theta_sq, || theta_sq.sqrt())
}

/// The same function from `theta^2`, `cos(theta)` and `theta sin(theta)`, as the SO(3)
/// logarithm knows them for `theta <= 2 pi / 3`: `1/theta^2 - (1 + cos) / (2 theta sin)`
/// (Solà et al. 2018, eq. 146) with no trigonometric function; the series of
/// [`inverse_jacobian_coefficient_from_sq`] below [`SERIES_THRESHOLD`].
///
/// ```
/// use screwkin::lie::coefficients::*;
/// for t in [0.3f64, 0.7, 1.5, 2.0] {
///     let direct = inverse_jacobian_coefficient(t);
///     let fused = inverse_jacobian_coefficient_from_cos(t * t, t.cos(), t * t.sin());
///     assert!((direct - fused).abs() < 1e-15);
/// }
/// ```
pub fn inverse_jacobian_coefficient_from_cos<T: Real>(theta_sq: T, cos: T, theta_sin: T) -> T {
    if in_series_branch(theta_sq) {
        inverse_jacobian_coefficient_impl(theta_sq, || theta_sq.sqrt())
    } else {
        T::one() / theta_sq - (T::one() + cos) / (T::lit(2.0) * theta_sin)
    }
}

fn inverse_jacobian_coefficient_impl<T: Real>(theta_sq: T, theta: impl FnOnce() -> T) -> T {
    if in_series_branch(theta_sq) {
        INVERSE_JACOBIAN_SERIES
            .iter()
            .rev()
            .fold(T::zero(), |acc, &c| acc * theta_sq + T::lit(c))
    } else {
        let theta = theta();
        let half = theta / T::lit(2.0);
        T::one() / (theta * theta) - half.cos() / (T::lit(2.0) * theta * half.sin())
    }
}

/// Below this `sin^2(theta)` (`theta` below about 0.1), [`theta_over_sin_from_sq`] sums the
/// series of `asin(s) / s` ([`ASIN_OVER_X_SERIES`]).
pub const LOG_SERIES_SIN_SQ: f64 = 0.01;

/// Above this cosine (`theta < pi / 4`) [`theta_over_sin_from_sq`] takes the angle from the
/// sine, `asin(s)`, and below it from the cosine, `acos(c)`: each where its derivative,
/// `1 / cos(theta)` or `1 / sin(theta)`, is at most `sqrt(2)`, so that the rounding of `s`
/// and `c` is not amplified.
pub const LOG_ASIN_COS: f64 = std::f64::consts::FRAC_1_SQRT_2;

/// Taylor coefficients of `asin(s) / s` in powers of `s^2`:
/// `C(2k, k) / (4^k (2k + 1))` (exact fractions; `proofs/series_coefficients.py` re-derives
/// them with sympy). Nine terms: below [`LOG_SERIES_SIN_SQ`] the first omitted one is below
/// `1e-20`.
#[allow(clippy::eq_op)] // 1.0 / 1.0: every entry as the fraction that the sympy check reads
pub const ASIN_OVER_X_SERIES: [f64; 9] = [
    1.0 / 1.0,
    1.0 / 6.0,
    3.0 / 40.0,
    5.0 / 112.0,
    35.0 / 1152.0,
    63.0 / 2816.0,
    231.0 / 13312.0,
    143.0 / 10240.0,
    6435.0 / 557056.0,
];

/// `theta / sin(theta)` from `s^2 = sin^2(theta)` and `c = cos(theta)` (a point of the unit
/// circle, `s^2 + c^2 = 1`, with `c >= -1/2`): the factor that turns the skew part
/// `sin(theta) w` of a rotation into its rotation vector. Below [`LOG_SERIES_SIN_SQ`] it is
/// the series of `asin(s) / s` in `s^2` (a smooth function whose derivative is finite at the
/// identity); else `asin(s) / s` for `c >` [`LOG_ASIN_COS`] and `acos(c) / s` below it
/// (one inverse trigonometric function, cheaper than `atan2`). 1 at `s = 0`.
pub fn theta_over_sin_from_sq<T: Real>(s_sq: T, c: T) -> T {
    match angle_from_sine_or_cosine(s_sq, c) {
        Some(AngleAndInvSin { theta, inv_sin }) => theta * inv_sin,
        None => asin_over_sin_series(s_sq),
    }
}

/// The series branch of [`theta_over_sin_from_sq`]: `asin(s) / s` from [`ASIN_OVER_X_SERIES`]
/// in powers of `s^2`.
pub(crate) fn asin_over_sin_series<T: Real>(s_sq: T) -> T {
    ASIN_OVER_X_SERIES
        .iter()
        .rev()
        .fold(T::zero(), |acc, &a| acc * s_sq + T::lit(a))
}

/// An angle `theta` with `1 / sin(theta)`, from [`angle_from_sine_or_cosine`].
#[derive(Clone, Copy, Debug)]
pub(crate) struct AngleAndInvSin<T> {
    /// The angle.
    pub(crate) theta: T,
    /// `1 / sin(theta)`.
    pub(crate) inv_sin: T,
}

/// The branch of [`theta_over_sin_from_sq`], in one place for it and `SO3::log_parts`:
/// `None` below [`LOG_SERIES_SIN_SQ`] with `c > 0` (the series' branch, a small angle: a small
/// sine with `c < 0` is an angle near pi, for which `acos(c)` is right); else the angle by
/// `asin(s)` for `c >` [`LOG_ASIN_COS`] or `acos(c)` below it, with `1 / s`, written
/// so that only products follow the call.
#[inline]
pub(crate) fn angle_from_sine_or_cosine<T: Real>(s_sq: T, c: T) -> Option<AngleAndInvSin<T>> {
    if c > T::zero() && s_sq < T::lit(LOG_SERIES_SIN_SQ) {
        return None;
    }
    let sin = s_sq.sqrt();
    let inv_sin = sin.recip();
    let theta = if c > T::lit(LOG_ASIN_COS) {
        sin.asin()
    } else {
        c.acos()
    };
    Some(AngleAndInvSin { theta, inv_sin })
}
