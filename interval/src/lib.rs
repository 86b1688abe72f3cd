//! Interval arithmetic as a screwkin scalar: [`Iv`], a closed interval of reals with outward
//! rounding (inari, IEEE 1788-2015), implementing the library's [`Field`] so that the generic
//! polynomial code (forward kinematics from each joint's cosine and sine,
//! `Chain::fk_space_cos_sin`; composition and action of SE(3)) runs on it unchanged, as it runs
//! on exact rationals. Every result encloses the exact result of the same formula on any reals
//! inside the input intervals: the basis of certified IK (Krawczyk's test) that screwkin's
//! issue 40 builds.
//!
//! ```
//! use screwkin::backend::Arrays;
//! use screwkin_interval::Iv;
//! // The Robonova leg, its joints at the angle whose cosine and sine are 3/5 and 4/5.
//! let leg = screwkin::robonova::model::robonova_right_leg::<Arrays<Iv>>();
//! let (c, s) = (Iv::enclose_ratio(3, 5), Iv::enclose_ratio(4, 5));
//! let g = leg.fk_space_cos_sin(&[(c, s); 5]).unwrap();
//! // Every entry is a narrow interval that holds the exact value.
//! assert!(g.rows().iter().flatten().all(|x| x.width() < 1e-12));
//! ```

use inari::Interval;
use screwkin::backend::Field;
use std::iter::Sum;
use std::ops::{Add, AddAssign, Div, DivAssign, Mul, MulAssign, Neg, Sub, SubAssign};

/// A closed interval of reals, `[lo, hi]`, with inari's outwardly rounded arithmetic. The
/// empty interval is the "not a number" of [`Field::invalid`] (a division by an interval
/// holding 0 is not empty but unbounded, which [`Field::is_number`] rejects).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Iv(pub Interval);

impl Iv {
    /// The interval `[lo, hi]`; the empty interval when `lo > hi` or a bound is NaN.
    pub fn new(lo: f64, hi: f64) -> Self {
        Iv(Interval::try_from((lo, hi)).unwrap_or(Interval::EMPTY))
    }

    /// An interval that holds the rational `n / d` (`d != 0`, `|n|, |d| <= 2^53` so that both
    /// are exact `f64`s): the correctly rounded quotient widened by one ulp each way.
    pub fn enclose_ratio(n: i64, d: i64) -> Self {
        let q = n as f64 / d as f64;
        Iv::new(q.next_down(), q.next_up())
    }

    /// The lower bound.
    pub fn lo(self) -> f64 {
        self.0.inf()
    }

    /// The upper bound.
    pub fn hi(self) -> f64 {
        self.0.sup()
    }

    /// The width `hi - lo` (rounded up), infinite for an unbounded interval, NaN for the
    /// empty one.
    pub fn width(self) -> f64 {
        self.0.wid()
    }

    /// Whether `x` lies in the interval.
    pub fn contains(self, x: f64) -> bool {
        self.0.contains(x)
    }

    /// Whether every value of `self` lies in `other`.
    pub fn subset(self, other: Iv) -> bool {
        self.0.subset(other.0)
    }

    /// Enclosures of the cosine and the sine over every angle of the interval (radians), by
    /// inari's correctly bounded elementary functions: the `(c, s)` pair of a joint whose
    /// angle is only known to lie in a box, for `Chain::fk_space_cos_sin`.
    pub fn cos_sin(self) -> (Iv, Iv) {
        (Iv(self.0.cos()), Iv(self.0.sin()))
    }
}

/// An enclosure of the tip pose of an all-revolute chain over the box of configurations
/// `q_i - r <= theta_i <= q_i + r`: every entry of `g(theta)` for every `theta` in the box
/// (and its exact value, rounding included) lies in the entry's interval. The chain's
/// forward kinematics from each joint's cosine and sine (`Chain::fk_space_cos_sin`) on
/// intervals; the interval of each joint's angle is widened outwards by one ulp each way, so
/// that it holds the real `q_i +- r`. Errors as `fk_space_cos_sin` does (a wrong count, a
/// prismatic joint), or when `r` is negative or not finite.
pub fn fk_box(
    chain: &screwkin::chain::Chain<screwkin::backend::Arrays<Iv>>,
    q: &[f64],
    r: f64,
) -> screwkin::Result<screwkin::lie::SE3<screwkin::backend::Arrays<Iv>>> {
    let cs = box_cos_sin(q, r, chain.dof())?;
    chain.fk_space_cos_sin(&cs)
}

macro_rules! binary {
    ($tr:ident, $f:ident, $tra:ident, $fa:ident, $op:tt) => {
        impl $tr for Iv {
            type Output = Iv;
            fn $f(self, o: Iv) -> Iv {
                Iv(self.0 $op o.0)
            }
        }
        impl $tra for Iv {
            fn $fa(&mut self, o: Iv) {
                self.0 = self.0 $op o.0;
            }
        }
    };
}
binary!(Add, add, AddAssign, add_assign, +);
binary!(Sub, sub, SubAssign, sub_assign, -);
binary!(Mul, mul, MulAssign, mul_assign, *);
binary!(Div, div, DivAssign, div_assign, /);

impl Neg for Iv {
    type Output = Iv;
    fn neg(self) -> Iv {
        Iv(-self.0)
    }
}

impl num_traits::Zero for Iv {
    fn zero() -> Self {
        Iv::new(0.0, 0.0)
    }
    fn is_zero(&self) -> bool {
        self.0.inf() == 0.0 && self.0.sup() == 0.0
    }
}

impl num_traits::One for Iv {
    fn one() -> Self {
        Iv::new(1.0, 1.0)
    }
}

impl Sum for Iv {
    fn sum<I: Iterator<Item = Iv>>(iter: I) -> Iv {
        iter.fold(<Iv as num_traits::Zero>::zero(), |a, b| a + b)
    }
}

impl Field for Iv {
    const NAME: &'static str = "interval";

    /// The point interval `[x, x]` (every finite `f64` is exact); empty for NaN.
    fn lit(x: f64) -> Self {
        Iv::new(x, x)
    }

    /// The empty interval.
    fn invalid() -> Self {
        Iv(Interval::EMPTY)
    }

    /// Whether some value of the interval is within `64 EPSILON` of 0 (the interval's
    /// magnitude nearest 0, `mig`, is): a unit-circle or unit-norm check on an enclosure
    /// refuses only a pair that is certainly off, never one whose exact value may be on it.
    fn is_negligible(self) -> bool {
        !self.0.is_empty() && self.0.mig() <= 64.0 * f64::EPSILON
    }

    /// Whether the interval is non-empty and bounded.
    fn is_number(self) -> bool {
        self.0.is_common_interval()
    }

    /// The midpoint (NaN for the empty interval).
    fn to_f64_approx(self) -> f64 {
        self.0.mid()
    }

    fn is_exactly_one(self) -> bool {
        self.0.inf() == 1.0 && self.0.sup() == 1.0
    }

    fn is_exactly_zero(self) -> bool {
        self.0.inf() == 0.0 && self.0.sup() == 0.0
    }
}

/// Each joint's `(cos, sin)` enclosed over `q_i +- r` (the interval widened outwards by one
/// ulp each way so that it holds the real bounds), or the error for a bad radius or count.
fn box_cos_sin(q: &[f64], r: f64, dof: usize) -> screwkin::Result<Vec<(Iv, Iv)>> {
    if !(r.is_finite() && r >= 0.0) {
        return Err(screwkin::Error::OutOfRange {
            what: "the box's radius",
            value: r,
            valid: "finite and >= 0",
        });
    }
    if q.len() != dof {
        return Err(screwkin::Error::WrongCount {
            what: "joint angles",
            expected: dof,
            got: q.len(),
        });
    }
    Ok(q.iter()
        .map(|&x| Iv::new((x - r).next_down(), (x + r).next_up()).cos_sin())
        .collect())
}

/// Enclosures of the space Jacobian's columns over the box `q_i - r <= theta_i <= q_i + r`:
/// column `i` is `Ad(exp(xi_1 theta_1) ... exp(xi_{i-1} theta_{i-1})) xi_i` (Lynch & Park
/// 2017, eq. 5.11), in the `[v; w]` order, each exponential from enclosures of its joint's
/// cosine and sine (`Twist::exp_from_cos_sin`), so that every column of `J_s(theta)` for
/// every `theta` in the box lies in the enclosure. With [`fk_box`], the interval Jacobian a
/// Krawczyk test needs. Errors on a bad radius, a wrong count or a prismatic joint.
pub fn space_jacobian_box(
    chain: &screwkin::chain::Chain<screwkin::backend::Arrays<Iv>>,
    q: &[f64],
    r: f64,
) -> screwkin::Result<Vec<screwkin::lie::Twist<screwkin::backend::Arrays<Iv>>>> {
    use screwkin::lie::{SquareMatrix, SE3};
    let cs = box_cos_sin(q, r, chain.dof())?;
    let mut prefix = SE3::<screwkin::backend::Arrays<Iv>>::identity();
    let mut columns = Vec::with_capacity(chain.dof());
    for (j, &(c, s)) in chain.joints().iter().zip(&cs) {
        columns.push(prefix.adjoint().apply(&j.twist));
        prefix = prefix.compose(&j.twist.exp_from_cos_sin(c, s)?);
    }
    Ok(columns)
}
