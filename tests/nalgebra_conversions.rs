//! Conversions to and from nalgebra's geometry types, and nalgebra as a second peer for the
//! SO(3) exponential and logarithm.

use nalgebra::{Isometry3, Point3, UnitQuaternion, Vector3};
use proptest::prelude::*;
use screwkin::prelude::*;
use screwkin::testing::strategies::{pose, rotation_vector};

type B = Nalgebra<f64>;

proptest! {
    #[test]
    fn so3_exp_matches_nalgebra(phi in rotation_vector::<B>(std::f64::consts::PI)) {
        let ours = SO3::<B>::exp(&phi);
        let theirs = UnitQuaternion::from_scaled_axis(phi.0);
        prop_assert!(ours.to_unit_quaternion().angle_to(&theirs) < 1e-14);
        prop_assert!((ours.to_rotation3().matrix() - theirs.to_rotation_matrix().matrix()).amax() < 1e-14);
    }

    #[test]
    fn so3_log_matches_nalgebra_away_from_pi(phi in rotation_vector::<B>(3.0)) {
        let ours = SO3::<B>::exp(&phi).log();
        let theirs = UnitQuaternion::from_scaled_axis(phi.0).scaled_axis();
        prop_assert!((ours.0 - theirs).amax() < 1e-13);
    }

    #[test]
    fn isometry_round_trip_and_action(g in pose::<B>(), p in proptest::array::uniform3(-5.0..5.0f64)) {
        let iso: Isometry3<f64> = g.to_isometry3();
        let p = Vector3::from(p);
        prop_assert!((iso * Point3::from(p)).coords.metric_distance(&g.act(&p)) < 1e-14 * (1.0 + p.norm()));
        let back = SE3::<B>::from_isometry3(&iso).unwrap();
        prop_assert!(back.max_abs_diff(&g) < 1e-14);
        let r = SO3::<B>::from_rotation3(&g.rotation().to_rotation3()).unwrap();
        prop_assert!(r.max_abs_diff(g.rotation()) < 1e-15);
    }
}

#[test]
fn a_non_unit_quaternion_from_nalgebra_is_rejected() {
    let q = UnitQuaternion::new_unchecked(nalgebra::Quaternion::new(2.0, 0.0, 0.0, 0.0));
    assert!(matches!(
        SO3::<B>::from_unit_quaternion(&q),
        Err(Error::NonUnitAxis { .. })
    ));
}

#[test]
fn se3_from_axis_angle_and_translation() {
    let g = SE3::<B>::from_axis_angle(
        [0.0, 1.0, 0.0],
        -std::f64::consts::FRAC_PI_2,
        [1.0, 2.0, 3.0],
    )
    .unwrap();
    // R_y(-90 deg) takes (x, y, z) to (-z, y, x); then the translation.
    let p = g.act(&Vector3::new(2.5, 0.0, -19.0));
    assert!((p - Vector3::new(20.0, 2.0, 5.5)).norm() < 1e-13);
    assert!(matches!(
        SE3::<B>::from_axis_angle([0.0, 2.0, 0.0], 1.0, [0.0; 3]),
        Err(Error::NonUnitAxis { .. })
    ));
}
