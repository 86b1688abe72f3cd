//! The interval scalar encloses the exact values: forward kinematics of the Robonova leg and
//! of a URDF arm at rational points of the unit circle, computed on exact rationals
//! (`screwkin::backend::exact::Rational`) and on intervals holding the same cosines and
//! sines, every exact entry inside its interval, and every interval narrow (so that the
//! containment says something). The check bites: plain `f64` arithmetic's results, taken as
//! point intervals, fail it.

use proptest::prelude::*;
use screwkin::backend::exact::Rational;
use screwkin::backend::{Arrays, Field};
use screwkin_interval::Iv;

type Q = Rational;

/// A rational point of the unit circle, `((1 - t^2) / (1 + t^2), 2 t / (1 + t^2))` with
/// `t = n / d`, as numerator and denominator pairs.
fn circle_point() -> impl Strategy<Value = ((i64, i64), (i64, i64))> {
    (-3i64..=3, 1i64..=3)
        .prop_map(|(n, d)| ((d * d - n * n, d * d + n * n), (2 * n * d, d * d + n * n)))
}

/// Whether the exact rational `x` lies in `[lo, hi]`, compared exactly where `Rational` holds
/// the bound (every finite `f64` is a dyadic rational, `Rational::lit`). A bound too small for
/// its `i128` (below about 2^-74, as near-zero entries give) is compared through `x`'s sign
/// and size instead: `x == 0` against the bound's sign, and an `x` more than 4 times the
/// bound's magnitude by its nearest `f64` (whose relative error is 2^-53, so the order is
/// decided); anything closer counts as outside, a failure that asks for a closer look.
fn inside(x: Q, i: Iv) -> bool {
    if x.0.is_none() {
        return false;
    }
    let xf = x.to_f64_approx();
    let exact_zero = xf == 0.0;
    let cmp = |b: f64, x_at_least_b: bool| match Q::lit(b).0 {
        Some(bq) => {
            let x = x.0.unwrap();
            if x_at_least_b {
                bq <= x
            } else {
                x <= bq
            }
        }
        None if exact_zero => {
            if x_at_least_b {
                b <= 0.0
            } else {
                b >= 0.0
            }
        }
        None if xf.abs() > 4.0 * b.abs() => {
            if x_at_least_b {
                xf >= b
            } else {
                xf <= b
            }
        }
        None => false,
    };
    cmp(i.lo(), true) && cmp(i.hi(), false)
}

/// A point of the unit circle for each of the five joints, each as `(cos, sin)` with both
/// as numerator and denominator.
type Points = [((i64, i64), (i64, i64))];

/// Forward kinematics on both scalars: the largest interval width and whether every exact
/// entry is inside; `None` when the exact product overflows `Rational`'s `i128` (its "not a
/// number"). `point`: take plain `f64` forward kinematics as point intervals instead.
fn compare(points: &Points, point: bool) -> Option<(f64, bool)> {
    let exact = screwkin::robonova::model::robonova_right_leg::<Arrays<Q>>();
    let iv = screwkin::robonova::model::robonova_right_leg::<Arrays<Iv>>();
    let float = screwkin::robonova::model::robonova_right_leg::<Arrays<f64>>();
    let q = |(n, d): (i64, i64)| Q::new(n as i128, d as i128);
    let cs_q: Vec<(Q, Q)> = points.iter().map(|&(c, s)| (q(c), q(s))).collect();
    let g_q = exact.fk_space_cos_sin(&cs_q).unwrap().rows();
    if g_q.iter().flatten().any(|x| x.0.is_none()) {
        return None;
    }
    let g_i = if point {
        let f = |(n, d): (i64, i64)| n as f64 / d as f64;
        let cs: Vec<(f64, f64)> = points.iter().map(|&(c, s)| (f(c), f(s))).collect();
        float
            .fk_space_cos_sin(&cs)
            .unwrap()
            .rows()
            .map(|r| r.map(Iv::lit))
    } else {
        let e = |(n, d): (i64, i64)| Iv::enclose_ratio(n, d);
        let cs: Vec<(Iv, Iv)> = points.iter().map(|&(c, s)| (e(c), e(s))).collect();
        iv.fk_space_cos_sin(&cs).unwrap().rows()
    };
    let mut width = 0.0f64;
    let mut all = true;
    for (rq, ri) in g_q.iter().zip(&g_i) {
        for (&x, &i) in rq.iter().zip(ri) {
            width = width.max(i.width());
            all &= inside(x, i);
        }
    }
    Some((width, all))
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn forward_kinematics_on_intervals_encloses_the_exact_pose(points in prop::collection::vec(circle_point(), 5)) {
        let Some((width, all)) = compare(&points, false) else {
            return Err(TestCaseError::reject("the exact product overflows i128"));
        };
        prop_assert!(all);
        prop_assert!(width < 1e-12, "{width:e}");
    }
}

/// Plain `f64` forward kinematics at the same points, each result taken as a point interval:
/// for some entry the exact value is not that float, so the containment above is not vacuous.
#[test]
fn plain_floats_fail_the_containment() {
    let points: Vec<_> = (1..=5)
        .map(|n| ((9 - n * n, 9 + n * n), (6 * n, 9 + n * n)))
        .collect();
    let (_, enclosed) = compare(&points, false).expect("no overflow at these points");
    assert!(enclosed);
    let (_, floats) = compare(&points, true).unwrap();
    assert!(!floats);
}

/// The field's special values: the empty interval is not a number, an unbounded quotient is
/// not either, and the unit-circle check accepts an enclosure of a point on it.
#[test]
fn the_field_values_behave() {
    assert!(!Iv::invalid().is_number());
    assert!(!(Iv::lit(1.0) / Iv::new(-1.0, 1.0)).is_number());
    assert!(Iv::lit(f64::NAN) == Iv::invalid());
    let (c, s) = (Iv::enclose_ratio(3, 5), Iv::enclose_ratio(4, 5));
    assert!((c * c + s * s - Iv::lit(1.0)).is_negligible());
    assert!(!(Iv::lit(0.5) * Iv::lit(0.5) - Iv::lit(1.0)).is_negligible());
    assert!(c.contains(0.6) && c.width() > 0.0 && c.width() < 1e-15);
}
