//! Twists: the exponential [7] against an independent computation (the power series of the
//! 4x4 matrix exponential), the screw property of revolute joints, the logarithm [8], and the
//! thesis's own numbers.

use proptest::prelude::*;
use screwkin::prelude::*;
use screwkin::testing::strategies::{revolute_twist, twist, unit_vector};
use std::f64::consts::PI;

type B = Nalgebra<f64>;

/// `e^M` by scaling and squaring: the truncated power series of `M / 2^s` (norm below 1/2,
/// 30 terms) squared `s` times. Independent of every closed form in the library.
fn matrix_exponential(m: [[f64; 4]; 4]) -> [[f64; 4]; 4] {
    let mul = |a: &[[f64; 4]; 4], b: &[[f64; 4]; 4]| -> [[f64; 4]; 4] {
        std::array::from_fn(|i| std::array::from_fn(|j| (0..4).map(|k| a[i][k] * b[k][j]).sum()))
    };
    let norm = m.iter().flatten().map(|x| x.abs()).sum::<f64>();
    let mut s = 0;
    while norm / f64::powi(2.0, s) > 0.5 {
        s += 1;
    }
    let scaled: [[f64; 4]; 4] =
        std::array::from_fn(|i| std::array::from_fn(|j| m[i][j] / f64::powi(2.0, s)));
    let mut sum: [[f64; 4]; 4] =
        std::array::from_fn(|i| std::array::from_fn(|j| if i == j { 1.0 } else { 0.0 }));
    let mut term = sum;
    for k in 1..30 {
        term = mul(&term, &scaled);
        term = term.map(|r| r.map(|x| x / k as f64));
        for i in 0..4 {
            for j in 0..4 {
                sum[i][j] += term[i][j];
            }
        }
    }
    for _ in 0..s {
        sum = mul(&sum, &sum);
    }
    sum
}

fn max_diff4(a: &[[f64; 4]; 4], b: &[[f64; 4]; 4]) -> f64 {
    (0..4)
        .flat_map(|i| (0..4).map(move |j| (i, j)))
        .fold(0.0f64, |m, (i, j)| m.max((a[i][j] - b[i][j]).abs()))
}

fn scaled_hat(xi: &Twist<B>, theta: f64) -> [[f64; 4]; 4] {
    xi.hat().rows().map(|r| r.map(|x| x * theta))
}

proptest! {
    #[test]
    fn eq7_matches_the_power_series_of_the_matrix_exponential(xi in revolute_twist::<B>(), theta in -6.0..6.0f64) {
        let closed = xi.exp(theta).rows();
        let series = matrix_exponential(scaled_hat(&xi, theta));
        let scale = 1.0 + xi.v.norm() * theta.abs();
        prop_assert!(max_diff4(&closed, &series) < 1e-12 * scale, "{closed:?} vs {series:?}");
    }

    #[test]
    fn eq7_for_general_twists_matches_the_power_series(xi in twist::<B>(3.0), theta in -2.0..2.0f64) {
        let closed = xi.exp(theta).rows();
        let series = matrix_exponential(scaled_hat(&xi, theta));
        prop_assert!(max_diff4(&closed, &series) < 1e-12 * (1.0 + xi.v.norm()));
    }

    #[test]
    fn eq7_for_a_prismatic_twist_is_a_translation(d in unit_vector(), theta in -30.0..30.0f64) {
        let xi = Twist::<B>::prismatic(d).unwrap();
        let series = matrix_exponential(scaled_hat(&xi, theta));
        prop_assert!(max_diff4(&xi.exp(theta).rows(), &series) < 1e-12 * (1.0 + theta.abs()));
        let p = xi.exp(theta).act(&nalgebra::Vector3::zeros());
        prop_assert!((p - nalgebra::Vector3::from(d) * theta).norm() < 1e-13 * (1.0 + theta.abs()));
    }

    #[test]
    fn eq7_agrees_with_the_group_exponential(xi in twist::<B>(3.0), theta in -3.0..3.0f64) {
        let by_eq7 = xi.exp(theta);
        let by_group = SE3::exp(&xi.scale(theta));
        prop_assert!(by_eq7.max_abs_diff(&by_group) < 1e-13 * (1.0 + xi.v.norm() * theta.abs()));
    }

    #[test]
    fn a_point_on_a_revolute_axis_is_fixed(axis in unit_vector(), r in proptest::array::uniform3(-20.0..20.0f64), s in -10.0..10.0f64, theta in -6.3..6.3f64) {
        let xi = Twist::<B>::revolute(axis, r).unwrap();
        let on_axis = nalgebra::Vector3::from(r) + nalgebra::Vector3::from(axis) * s;
        let moved = xi.exp(theta).act(&on_axis);
        prop_assert!((moved - on_axis).norm() < 1e-12 * (1.0 + on_axis.norm()));
    }

    #[test]
    fn a_point_off_the_axis_keeps_its_distance_to_the_axis(xi in revolute_twist::<B>(), p in proptest::array::uniform3(-20.0..20.0f64), theta in -6.3..6.3f64) {
        // Distance to the axis line through r = w x v (the foot of the origin) with direction w.
        let r = xi.w.cross(&xi.v);
        let dist = |x: &nalgebra::Vector3<f64>| (x - r).cross(&xi.w).norm();
        let p = nalgebra::Vector3::from(p);
        let moved = xi.exp(theta).act(&p);
        prop_assert!((dist(&moved) - dist(&p)).abs() < 1e-11 * (1.0 + p.norm()));
        prop_assert!((moved.dot(&xi.w) - p.dot(&xi.w)).abs() < 1e-11 * (1.0 + p.norm()));
    }

    #[test]
    fn log_recovers_a_revolute_twist_and_angle(xi in revolute_twist::<B>(), theta in 1e-6..(PI - 1e-3)) {
        let (back, angle) = Twist::log(&xi.exp(theta));
        prop_assert!((angle - theta).abs() < 1e-12);
        prop_assert!(back.max_abs_diff(&xi) < 1e-10 * (1.0 + xi.v.norm() / theta.min(1.0)));
    }

    #[test]
    fn log_of_a_negative_angle_gives_the_opposite_axis(xi in revolute_twist::<B>(), theta in 1e-3..(PI - 1e-3)) {
        let (back, angle) = Twist::log(&xi.exp(-theta));
        prop_assert!((angle - theta).abs() < 1e-12);
        prop_assert!(back.max_abs_diff(&xi.scale(-1.0)) < 1e-9);
    }

    #[test]
    fn log_recovers_a_prismatic_twist(d in unit_vector(), theta in 1e-6..30.0f64) {
        let xi = Twist::<B>::prismatic(d).unwrap();
        let (back, angle) = Twist::log(&xi.exp(theta));
        prop_assert!((angle - theta).abs() < 1e-12 * theta.max(1.0));
        prop_assert!(back.max_abs_diff(&xi) < 1e-12);
    }

    #[test]
    fn revolute_twist_is_minus_w_cross_r(axis in unit_vector(), r in proptest::array::uniform3(-20.0..20.0f64)) {
        let xi = Twist::<B>::revolute(axis, r).unwrap();
        let expected = -nalgebra::Vector3::from(axis).cross(&nalgebra::Vector3::from(r));
        prop_assert!((xi.v - expected).norm() < 1e-13 * (1.0 + expected.norm()));
        prop_assert!(xi.v.dot(&xi.w).abs() < 1e-12 * (1.0 + expected.norm()));
    }

    #[test]
    fn tangent_order_conversions_are_inverse(a in proptest::array::uniform6(-5.0..5.0f64)) {
        prop_assert_eq!(Twist::<B>::from_wv_array(a).to_wv_array(), a);
        prop_assert_eq!(Twist::<B>::from_vw_array(a).to_vw_array(), a);
        let t = Twist::<B>::from_vw_array(a);
        let wv = t.to_wv_array();
        prop_assert_eq!([wv[3], wv[4], wv[5], wv[0], wv[1], wv[2]], a);
    }
}

#[test]
fn log_of_the_identity_is_the_zero_twist_and_zero_angle() {
    let (xi, theta) = Twist::log(&SE3::<B>::identity());
    assert_eq!(theta, 0.0);
    assert_eq!(xi.to_vw_array(), [0.0; 6]);
}

/// Thesis 4.1.1, eq. [33]: the hip-roll twist (axis y through (2.5, 0, 0), eq. [25]) at
/// -90 degrees, printed with integer entries.
#[test]
fn thesis_eq_33_hip_roll_at_minus_90_degrees() {
    let xi = Twist::<B>::revolute([0.0, 1.0, 0.0], [2.5, 0.0, 0.0]).unwrap();
    assert_eq!(xi.to_vw_array(), [0.0, 0.0, 2.5, 0.0, 1.0, 0.0]);
    let printed = [
        [0.0, 0.0, -1.0, 2.5],
        [0.0, 1.0, 0.0, 0.0],
        [1.0, 0.0, 0.0, -2.5],
        [0.0, 0.0, 0.0, 1.0],
    ];
    let g = xi.exp((-90.0f64).to_radians()).rows();
    assert!(max_diff4(&g, &printed) < 0.5e-4, "{g:?}");
}

proptest! {
    /// The polynomial form from (cos, sin) is the exponential (a check of
    /// `Twist::exp_from_cos_sin`, which the exact-arithmetic tests run on rationals).
    #[test]
    fn exp_from_cos_sin_is_the_exponential(xi in revolute_twist::<B>(), theta in -6.3..6.3f64) {
        let a = xi.exp_from_cos_sin(theta.cos(), theta.sin()).unwrap();
        prop_assert!(a.max_abs_diff(&xi.exp(theta)) < 1e-12);
    }
}

#[test]
fn exp_from_cos_sin_refuses_what_is_not_a_revolute_motion() {
    let xi = Twist::<B>::revolute([0.0, 0.0, 1.0], [1.0, 2.0, 0.0]).unwrap();
    assert!(xi.exp_from_cos_sin(0.6, 0.8).is_ok());
    for (c, s) in [(f64::NAN, 0.0), (0.0, f64::NAN), (0.6, 0.6), (1.0, 1e-3)] {
        assert!(xi.exp_from_cos_sin(c, s).is_err(), "({c}, {s})");
    }
    // A twist with pitch (w . v != 0) needs its angle, not only (cos, sin).
    let pitched = Twist::<B>::new([0.0, 0.0, 0.5], [0.0, 0.0, 1.0]).unwrap();
    assert!(pitched.exp_from_cos_sin(0.6, 0.8).is_err());
    let long = Twist::<B>::new([0.0, 0.0, 0.0], [0.0, 0.0, 2.0]).unwrap();
    assert!(long.exp_from_cos_sin(0.6, 0.8).is_err());
}

/// `exp_from_cos_sin` on a revolute axis through the origin, where `v = 0`: its check of
/// `w . v = 0` is relative to `1 + |v|^2` (not to `|v|^2`, which would divide 0 by 0 there),
/// so the twist is accepted, and the motion equals `exp(theta)`.
#[test]
fn exp_from_cos_sin_on_an_axis_through_the_origin() {
    let xi = Twist::<B>::revolute([0.0, 0.6, 0.8], [0.0, 0.0, 0.0]).unwrap();
    let theta: f64 = 0.7;
    let g = xi.exp_from_cos_sin(theta.cos(), theta.sin()).unwrap();
    let h = xi.exp(theta);
    let (a, b) = (g.to_matrix().rows(), h.to_matrix().rows());
    for i in 0..4 {
        for j in 0..4 {
            assert!((a[i][j] - b[i][j]).abs() < 1e-15, "{a:?} {b:?}");
        }
    }
}

/// The unit-axis fast path of `Twist::exp` (taken when `|w|^2` is exactly one) must not be
/// taken for a dual-number axis of value length 1 whose length has a derivative: there the
/// normalisation by `|w|` carries a derivative. `w = (1 + e, 0, 0)`, `v = (1 + e) v0` is
/// `|w| = 1 + e` times the unit twist `((1, 0, 0), v0)`, so its exponential at `theta` is
/// that unit twist's at `theta (1 + e)`, derivative included; the fast path taken on the value
/// alone would treat `(1 + e, 0, 0)` as a unit axis and get another derivative.
#[test]
fn exp_of_a_dual_axis_of_unit_value_but_growing_length_normalises_it() {
    use screwkin::backend::dual::Dual;
    use screwkin::backend::Arrays;
    type D = Arrays<Dual<f64>>;
    let c = Dual::<f64>::constant;
    let (one, zero) = (Dual::<f64>::constant(1.0), Dual::<f64>::constant(0.0));
    let grow = Dual::<f64>::new(1.0, 1.0);
    let v0 = [0.0, 2.0, -3.0];
    let theta = 0.7;
    let scaled = Twist::<D> {
        v: [zero, grow * c(v0[1]), grow * c(v0[2])],
        w: [grow, zero, zero],
    };
    let unit = Twist::<D> {
        v: [zero, c(v0[1]), c(v0[2])],
        w: [one, zero, zero],
    };
    let got = scaled.exp(c(theta)).rows();
    let want = unit.exp(Dual::<f64>::new(theta, theta)).rows();
    let mut largest = 0.0_f64;
    for (a, b) in got.as_flattened().iter().zip(want.as_flattened()) {
        largest = largest.max((a.value() - b.value()).abs());
        largest = largest.max((a.derivative() - b.derivative()).abs());
    }
    assert!(largest < 1e-14, "value or derivative off by {largest:e}");
    // And independently of the library: about x by the angle theta (1 + e), the entry (1, 1)
    // is cos(theta (1 + e)), with derivative -theta sin(theta) along e.
    let (c11, s21) = (got[1][1], got[2][1]);
    assert!((c11.value() - theta.cos()).abs() < 1e-15);
    assert!((c11.derivative() + theta * theta.sin()).abs() < 1e-15);
    assert!((s21.derivative() - theta * theta.cos()).abs() < 1e-15);
    // The test is not empty: the motion's derivative is not zero.
    assert!(want
        .as_flattened()
        .iter()
        .any(|x| x.derivative().abs() > 0.1));
}
