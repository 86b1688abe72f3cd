//! The library on the thesis's own inputs (read from `thesis_reference.json`), where a
//! property of a single subproblem or method shows on a printed experiment.

use screwkin::prelude::*;
use screwkin::robonova::model::{leg, robonova_right_leg};
use screwkin::subproblems::{pk1, RotationAxis, RotationCase};
use screwkin_experiments::thesis_data::thesis;

type B = Nalgebra<f64>;
type V = nalgebra::Vector3<f64>;

#[test]
fn thesis_4_1_1_and_4_1_2_hip_roll() {
    let leg = robonova_right_leg::<B>();
    let hip = RotationAxis::<B>::from_twist(&leg.joints()[leg::HIP_ROLL].twist).unwrap();
    let p = *leg.home().translation();
    let d = thesis().unwrap();
    // 4.1.1, eq. [30]: theta = -90 deg, exact.
    let exact = V::from(d.target("4.1.1").unwrap());
    let s = pk1(&hip, &p, &exact).unwrap();
    assert_eq!(format!("{:.0}", s.theta.to_degrees()), "-90");
    assert!(!s.is_least_squares && s.case == RotationCase::Regular);
    // 4.1.2: k one cm further out is out of reach: the same angle, least squares, and the
    // foot ends at the closest point, the 4.1.1 target.
    let s = pk1(&hip, &p, &V::from(d.target("4.1.2").unwrap())).unwrap();
    assert_eq!(format!("{:.0}", s.theta.to_degrees()), "-90");
    assert!(s.is_least_squares);
    assert!((s.radius_gap + 1.0).abs() < 1e-12);
    let reached = leg.joints()[leg::HIP_ROLL].twist.exp(s.theta).act(&p);
    assert!((reached - exact).norm() < 0.5e-4, "{reached}");
}
