//! The logarithm near and at a rotation of pi: accurate for theta in [pi - 1e-9, pi], and a
//! documented, consistent axis at exactly pi.

use proptest::prelude::*;
use screwkin::lie::so3::rodrigues;
use screwkin::prelude::*;
use screwkin::testing::strategies::unit_vector;
use std::f64::consts::PI;

type B = Nalgebra<f64>;

fn rotation(axis: [f64; 3], angle: f64) -> SO3<B> {
    SO3::from_axis_angle(axis, angle).unwrap()
}

proptest! {
    #[test]
    fn angle_and_axis_are_accurate_within_1e_9_of_pi(axis in unit_vector(), k in 0u32..=9) {
        // theta = pi - 10^-k (k = 9: pi - 1e-9), pi - 1e-12 and pi - 1e-14; closer to pi
        // than 4 eps the rotation is "at pi" (see the next test).
        let delta = 10f64.powi(-(k as i32));
        for d in [delta, 1e-12, 1e-14] {
            let theta = PI - d;
            let phi = rotation(axis, theta).log();
            prop_assert!((phi.angle() - theta).abs() <= 8.0 * f64::EPSILON, "theta {theta}: {}", phi.angle());
            let w = phi.to_array().map(|x| x / phi.angle());
            let dot: f64 = w.iter().zip(axis).map(|(a, b)| a * b).sum();
            // Below pi the sign of the axis is determined; the axis is accurate to the
            // rounding of the matrix entries.
            prop_assert!(dot > 1.0 - 1e-12, "axis {w:?} vs {axis:?}");
        }
    }

    /// `2 w w^T - I` is the rotation by exactly pi about `w`, and in floating point it is
    /// exactly symmetric (entry `(i, j)` and `(j, i)` are the same product), so its skew part
    /// is exactly zero and the documented choice applies.
    #[test]
    fn exactly_pi_gives_the_axis_with_its_largest_component_positive(axis in unit_vector()) {
        let m: [[f64; 3]; 3] = std::array::from_fn(|i| std::array::from_fn(|j| {
            2.0 * axis[i] * axis[j] - if i == j { 1.0 } else { 0.0 }
        }));
        let r = SO3::<B>::from_matrix(m).unwrap();
        let phi = r.log();
        prop_assert!((phi.angle() - PI).abs() <= 8.0 * f64::EPSILON);
        let w = phi.to_array();
        let k = (0..3).fold(0, |best, i| if w[i].abs() > w[best].abs() + 1e-12 { i } else { best });
        prop_assert!(w[k] > 0.0, "{w:?}");
        // And it is the same rotation.
        let back = SO3::<B>::exp(&phi);
        prop_assert!(back.max_abs_diff(&r) < 1e-14);
    }
}

#[test]
fn exactly_pi_choice_on_exact_matrices() {
    // diag(1, -1, -1) is the rotation by pi about x: either sign of x is valid; +x is chosen.
    let r = SO3::<B>::from_matrix([[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]]).unwrap();
    assert_eq!(r.log().to_array(), [PI, 0.0, 0.0]);
    let r = SO3::<B>::from_matrix([[-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]]).unwrap();
    assert_eq!(r.log().to_array(), [0.0, 0.0, PI]);
    // Rodrigues with the f64 PI (= pi - 1.2e-16) about -z: a skew part of sin(PI) = 1.2e-16,
    // below the 4 eps at which the sign is rounding noise, so the canonical +z is returned.
    let w = nalgebra::Vector3::new(0.0, 0.0, -1.0);
    let r = SO3::<B>::from_matrix(Mat3::<B>(rodrigues::<B>(&w, PI)).rows()).unwrap();
    let phi = r.log().to_array();
    assert!(phi[2] > 0.0 && (phi[2] - PI).abs() < 1e-15, "{phi:?}");
    // A rotation 1e-14 short of pi about -z keeps its axis.
    let r = SO3::<B>::from_axis_angle([0.0, 0.0, -1.0], PI - 1e-14).unwrap();
    assert!(r.log().to_array()[2] < 0.0);
}

#[test]
fn angle_is_continuous_through_the_symmetric_branch_switch() {
    // The log reads the axis from the symmetric part above 2 pi / 3.
    let t = 2.0 * PI / 3.0;
    for axis in [[1.0, 0.0, 0.0], [0.0, 0.6, 0.8], [0.48, 0.6, 0.64]] {
        for theta in [t.next_down(), t, t.next_up()] {
            let phi = rotation(axis, theta).log();
            assert!((phi.angle() - theta).abs() <= 4.0 * f64::EPSILON);
        }
    }
}

/// At exactly pi the returned axis is the canonical one: its component of largest magnitude
/// positive, the first such component on a tie (`SO3::log`'s documentation), whatever sign
/// the matrix's rounding would suggest.
#[test]
fn the_axis_at_exactly_pi_is_canonical() {
    type R = SO3<B>;
    let pi = PI;
    let h = std::f64::consts::FRAC_1_SQRT_2;
    // R = 2 w w^T - I, exact in f64 for these axes.
    for (rows, axis) in [
        (
            [[-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]],
            [0.0, 0.0, 1.0],
        ),
        (
            [[0.0, -1.0, 0.0], [-1.0, 0.0, 0.0], [0.0, 0.0, -1.0]],
            [h, -h, 0.0],
        ),
        (
            [[-1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, -1.0, 0.0]],
            [0.0, h, -h],
        ),
        // The first and last diagonals tied (d0 = d2 > d1), of opposite signs: the first
        // column, x, is chosen; the last would give the opposite axis.
        (
            [[0.0, 0.0, -1.0], [0.0, -1.0, 0.0], [-1.0, 0.0, 0.0]],
            [h, 0.0, -h],
        ),
    ] {
        let phi = R::from_matrix(rows).unwrap().log().to_array();
        for i in 0..3 {
            assert!((phi[i] - pi * axis[i]).abs() < 1e-12, "{rows:?}: {phi:?}");
        }
    }
}

/// At pi with the three diagonals tied bit for bit (`R = 2 w w^T - I` from one rounded
/// `1/sqrt(3)`, not projected) and a zero skew part: the first component of the returned
/// axis is the positive one; the second or third column would give `-w`.
#[test]
fn the_axis_at_exactly_pi_on_a_three_way_tie() {
    let t = 1.0 / 3f64.sqrt();
    let w = [t, -t, -t];
    let rows: [[f64; 3]; 3] = std::array::from_fn(|i| {
        std::array::from_fn(|j| 2.0 * w[i] * w[j] - if i == j { 1.0 } else { 0.0 })
    });
    assert!(rows[0][0] == rows[1][1] && rows[1][1] == rows[2][2]);
    let phi = SO3::<B>::from_matrix_exact(rows).unwrap().log().to_array();
    for i in 0..3 {
        assert!((phi[i] - PI * w[i]).abs() < 1e-12, "{phi:?}");
    }
}

/// "At pi" includes its bound: a rotation about x whose sine is exactly
/// `-LOG_PI_SIN_TOLERANCE_EPS` ulp (the matrix is orthonormal to the last bit, so nothing is
/// projected) still gets the canonical axis +x, with angle pi - 4 eps; at twice the bound the
/// sign of the skew part decides, and the axis is -x.
#[test]
fn the_pi_tolerance_includes_its_bound() {
    use screwkin::lie::so3::LOG_PI_SIN_TOLERANCE_EPS;
    let log_of = |s: f64| {
        SO3::<B>::from_matrix([[1.0, 0.0, 0.0], [0.0, -1.0, s], [0.0, -s, -1.0]])
            .unwrap()
            .log()
            .to_array()
    };
    let bound = LOG_PI_SIN_TOLERANCE_EPS * f64::EPSILON;
    let at = log_of(bound);
    assert!(
        (at[0] - (PI - bound)).abs() < 1e-15 && at[1] == 0.0 && at[2] == 0.0,
        "{at:?}"
    );
    let beyond = log_of(2.0 * bound);
    assert!((beyond[0] + (PI - 2.0 * bound)).abs() < 1e-15, "{beyond:?}");
}
