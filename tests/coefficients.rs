//! The scalar coefficients of the SO(3)/SE(3) formulas (`lie::coefficients`): both branches
//! against 50-digit values, continuity across the series switches, the value at pi, the
//! branch switches themselves, and the `theta` and `theta^2` forms agreeing.

use screwkin::backend::Real;
use screwkin::lie::coefficients::*;

/// Reference values from a 50-digit mpmath evaluation of the closed forms at
/// theta = 0.3 (series branch) and 1.7 (closed-form branch), printed to 17 digits.
/// (The exponential's three take their series at both 0.3 and 1.5, and their closed form at
/// 1.7: [`EXP_SERIES_THRESHOLD`].)
#[test]
#[allow(clippy::excessive_precision, clippy::type_complexity)]
fn both_branches_match_50_digit_values() {
    let cases: [(fn(f64) -> f64, f64, f64); 15] = [
        (sin_over_theta, 0.3, 0.98506735553779858),
        (sin_over_theta, 1.7, 0.5833322414426286),
        (one_minus_cos_over_theta_sq, 0.3, 0.49626123193771089),
        (one_minus_cos_over_theta_sq, 1.7, 0.39060363124412619),
        (theta_minus_sin_over_theta_cubed, 0.3, 0.16591827180223796),
        (theta_minus_sin_over_theta_cubed, 1.7, 0.14417569500255066),
        (sin_over_theta, 1.5, 0.66499665773603629),
        (one_minus_cos_over_theta_sq, 1.5, 0.4130056881476876),
        (theta_minus_sin_over_theta_cubed, 1.5, 0.14889037433953943),
        (se3_q_coefficient_4, 0.3, -0.041541867358767857),
        (se3_q_coefficient_4, 1.7, -0.037853414794420004),
        (se3_q_coefficient_5, 0.3, -0.0083154984936523067),
        (se3_q_coefficient_5, 1.7, -0.0077823431363723212),
        (inverse_jacobian_coefficient, 0.3, 0.083458601794527613),
        (inverse_jacobian_coefficient, 1.7, 0.087644942259788925),
    ];
    for (f, theta, expected) in cases {
        let got = f(theta);
        let rel = ((got - expected) / expected).abs();
        assert!(
            rel <= 8.0 * f64::EPSILON,
            "theta {theta}: got {got}, expected {expected}"
        );
        let got32 = f(theta as f32 as f64) as f32;
        assert!(((got32 as f64 - expected) / expected).abs() < 1e-6);
    }
}

/// A coefficient with `theta^k` in its denominator multiplies, in every formula that
/// uses it, a matrix of size `theta^(k-2)` times the input; so the jump across the
/// threshold, weighted by `theta^(k-2)`, is the jump of the formula's value. It must be a
/// few ulp. (The exponential's three do not switch here but at a quarter turn: the next
/// tests.)
#[test]
#[allow(clippy::type_complexity)]
fn every_coefficient_is_continuous_across_the_series_threshold() {
    let weighted: [(fn(f64) -> f64, i32); 3] = [
        (se3_q_coefficient_4, 4),
        (se3_q_coefficient_5, 5),
        (inverse_jacobian_coefficient, 2),
    ];
    let t = SERIES_THRESHOLD;
    for (f, k) in weighted {
        let w = t.powi(k - 2);
        for side in [t.next_down_ulp(), t.next_up_ulp()] {
            let jump = (f(side) - f(t)).abs() * w;
            assert!(jump < 8.0 * f64::EPSILON, "k = {k}: jump {jump:e}");
        }
    }
    let t = SERIES_THRESHOLD as f32;
    for (f, k) in [
        (se3_q_coefficient_5::<f32> as fn(f32) -> f32, 5),
        (inverse_jacobian_coefficient::<f32>, 2),
    ] {
        let jump = (f(t.next_down_ulp()) - f(t)).abs() * t.powi(k - 2);
        assert!(jump < 8.0 * f32::EPSILON, "f32 k = {k}: jump {jump:e}");
    }
}

#[test]
fn inverse_jacobian_coefficient_is_finite_at_pi() {
    let pi = std::f64::consts::PI;
    // 1/pi^2 - cot(pi/2)/(2 pi) = 1/pi^2.
    assert!((inverse_jacobian_coefficient(pi) - 1.0 / (pi * pi)).abs() < 1e-16);
}

/// The switch is at `theta^2 = SERIES_THRESHOLD^2` exactly: below it the series, at and above
/// it the closed form.
#[test]
fn the_series_branch_ends_at_the_threshold() {
    let t2 = SERIES_THRESHOLD * SERIES_THRESHOLD;
    assert!(in_series_branch(t2.next_down()));
    assert!(in_series_branch(0.0_f64));
    assert!(!in_series_branch(t2));
    assert!(!in_series_branch(0.3_f64));
    assert!(!in_series_branch(0.9_f64));
    assert!(in_series_branch(
        (SERIES_THRESHOLD as f32).next_down().powi(2)
    ));
    assert!(!in_series_branch(0.26_f32));
}

/// Each coefficient of `theta` equals its form of `theta^2` (the two share one branch test),
/// on both sides of the switch.
#[test]
#[allow(clippy::type_complexity)]
fn the_theta_and_theta_squared_forms_agree() {
    let pairs: [(fn(f64) -> f64, fn(f64) -> f64); 6] = [
        (sin_over_theta, sin_over_theta_from_sq),
        (
            one_minus_cos_over_theta_sq,
            one_minus_cos_over_theta_sq_from_sq,
        ),
        (
            theta_minus_sin_over_theta_cubed,
            theta_minus_sin_over_theta_cubed_from_sq,
        ),
        (se3_q_coefficient_4, se3_q_coefficient_4_from_sq),
        (se3_q_coefficient_5, se3_q_coefficient_5_from_sq),
        (
            inverse_jacobian_coefficient,
            inverse_jacobian_coefficient_from_sq,
        ),
    ];
    for (f, g) in pairs {
        for theta in [0.0, 1e-8, 0.1, 0.3, 0.49, 0.5, 0.7, 1.2, 1.5, 1.7, 3.0] {
            let (a, b) = (f(theta), g(theta * theta));
            assert!(
                (a - b).abs() <= 4.0 * f64::EPSILON * a.abs().max(1e-300),
                "{theta}: {a} vs {b}"
            );
        }
    }
    assert_eq!(sin_over_theta(0.0_f64), 1.0);
    assert_eq!(one_minus_cos_over_theta_sq(0.0_f64), 0.5);
    assert!((one_minus_cos(1e-8_f64) - 5e-17).abs() < 1e-30);
}

/// Below [`EXP_SERIES_THRESHOLD`] the exponential's three coefficients are their Taylor
/// polynomials, within 2 eps of 50-digit mpmath values (printed to 17 digits) up to the
/// threshold's last `f64`, both in [`exp_coefficients_from_sq`] and one by one. At 0.6 rad
/// the closed form of `(theta - sin theta)/theta^3` is about 8.7 eps off (emulated in Python
/// on glibc's `sin` and `cos`): so this fails if the series ends at 0.5 again.
#[test]
#[allow(clippy::excessive_precision)]
fn the_exponential_series_is_within_2_eps_up_to_a_quarter_turn() {
    let last = EXP_SERIES_THRESHOLD.next_down();
    let cases: [(f64, [f64; 3]); 5] = [
        (
            0.6,
            [0.9410707889917256, 0.48517884747311584, 0.16369225280076224],
        ),
        (
            0.9,
            [
                0.87036323291942598,
                0.46714818732016734,
                0.16004539145749878,
            ],
        ),
        (
            1.2,
            [
                0.77669923830602197,
                0.44280711494675446,
                0.15506997339859586,
            ],
        ),
        (
            1.5,
            [0.66499665773603629, 0.4130056881476876, 0.14889037433953943],
        ),
        (
            last,
            [
                0.63661977236758146,
                0.40528473456935112,
                0.14727245910375518,
            ],
        ),
    ];
    for (theta, expected) in cases {
        assert!(in_exp_series_branch(theta * theta), "{theta}");
        let one_by_one = [
            sin_over_theta(theta),
            one_minus_cos_over_theta_sq(theta),
            theta_minus_sin_over_theta_cubed(theta),
        ];
        for (got, want) in exp_coefficients_from_sq(theta * theta)
            .into_iter()
            .zip(one_by_one)
            .zip(expected)
        {
            for g in [got.0, got.1] {
                let rel = ((g - want) / want).abs();
                assert!(rel < 2.0 * f64::EPSILON, "{theta}: {g} vs {want}: {rel:e}");
            }
        }
    }
}

/// The exponential's coefficients are continuous across [`EXP_SERIES_THRESHOLD`]: one ulp
/// either side of it (and at it, the closed form) they agree to a few ulp of their value, in
/// `f64` and `f32`.
#[test]
fn the_exponential_coefficients_are_continuous_across_a_quarter_turn() {
    let t = EXP_SERIES_THRESHOLD;
    for f in [
        sin_over_theta,
        one_minus_cos_over_theta_sq,
        theta_minus_sin_over_theta_cubed,
    ] {
        for side in [t.next_down_ulp(), t.next_up_ulp()] {
            let jump = ((f(side) - f(t)) / f(t)).abs();
            assert!(jump < 6.0 * f64::EPSILON, "jump {jump:e}");
        }
    }
    let t = EXP_SERIES_THRESHOLD as f32;
    for f in [
        sin_over_theta::<f32> as fn(f32) -> f32,
        one_minus_cos_over_theta_sq::<f32>,
        theta_minus_sin_over_theta_cubed::<f32>,
    ] {
        let jump = ((f(t.next_down_ulp()) - f(t)) / f(t)).abs();
        assert!(jump < 6.0 * f32::EPSILON, "f32: jump {jump:e}");
    }
}

/// The exponential's switch is at `theta^2 = EXP_SERIES_THRESHOLD^2` exactly, and for an
/// angle it is the test `theta < EXP_SERIES_THRESHOLD`: the square of the last angle below
/// the threshold rounds below the threshold's square (f64 and f32).
#[test]
fn the_exponential_series_ends_at_a_quarter_turn() {
    let t = EXP_SERIES_THRESHOLD;
    assert!(in_exp_series_branch(t.next_down() * t.next_down()));
    assert!(in_exp_series_branch(0.0_f64));
    assert!(in_exp_series_branch(2.4_f64));
    assert!(!in_exp_series_branch(t * t));
    assert!(!in_exp_series_branch(2.5_f64));
    let t = EXP_SERIES_THRESHOLD as f32;
    assert!(in_exp_series_branch(t.next_down() * t.next_down()));
    assert!(!in_exp_series_branch(t * t));
}

/// Below [`EXP_SERIES_THRESHOLD`] the three coefficients are, bit for bit, the evaluation
/// that `proofs/series_coefficients.py` checks against 50-digit values at 20,000 angles
/// (within 2 eps): it reads the Rust expressions, evaluates them in Python's doubles at 68
/// angles and commits the bits (`proofs/reference/exp_series_bits.txt`). A changed
/// coefficient, term or order of operations changes bits here.
#[test]
fn the_exponential_series_is_bit_for_bit_the_evaluation_checked_against_50_digits() {
    let text = include_str!("../proofs/reference/exp_series_bits.txt");
    let mut rows = 0;
    for line in text.lines().filter(|l| !l.starts_with('#')) {
        let v: Vec<f64> = line
            .split_whitespace()
            .map(|h| f64::from_bits(u64::from_str_radix(h, 16).unwrap()))
            .collect();
        let (theta_sq, expected) = (v[0], [v[1], v[2], v[3]]);
        assert!(in_exp_series_branch(theta_sq));
        let one_by_one = [
            sin_over_theta_from_sq(theta_sq),
            one_minus_cos_over_theta_sq_from_sq(theta_sq),
            theta_minus_sin_over_theta_cubed_from_sq(theta_sq),
        ];
        assert_eq!(exp_coefficients_from_sq(theta_sq), expected, "{theta_sq}");
        assert_eq!(one_by_one, expected, "{theta_sq}");
        rows += 1;
    }
    assert_eq!(rows, 68);
}
