//! All five leg joints at once in closed form: random configurations inside the limits,
//! forward kinematics, then the full-leg IK: one of its branches reproduces the foot pose
//! (position to 1e-9 cm, sole orientation to 1e-9 rad), the chosen one is inside the limits,
//! and the Clarabel QP on the same target reaches the same pose with one of the branches'
//! angles.

use proptest::prelude::*;
use screwkin::ik::task::Task;
use screwkin::ik::IkStatus;
use screwkin::prelude::*;
use screwkin::robonova::closed_form::{full_leg, full_leg_ik};
use screwkin::robonova::model::robonova_right_leg;

type B = Nalgebra<f64>;

/// Five angles inside the Robonova's limits (a margin of 2 deg from each).
fn inside_limits() -> impl Strategy<Value = Vec<f64>> {
    let leg = robonova_right_leg::<B>();
    let ranges: Vec<(f64, f64)> = leg
        .joints()
        .iter()
        .map(|j| (j.lower + 2f64.to_radians(), j.upper - 2f64.to_radians()))
        .collect();
    ranges
        .into_iter()
        .map(|(lo, hi)| lo..hi)
        .collect::<Vec<_>>()
}

fn pose_error(leg: &screwkin::chain::Chain<B>, q: &[f64], g: &SE3<B>) -> (f64, f64) {
    let h = leg.fk_space(q).unwrap();
    (
        (h.translation() - g.translation()).norm(),
        h.rotation().inverse().compose(g.rotation()).angle(),
    )
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    #[test]
    fn a_branch_reproduces_the_pose_and_the_chosen_one_is_inside_the_limits(q in inside_limits()) {
        let leg = robonova_right_leg::<B>();
        let g = leg.fk_space(&q).unwrap();
        let target: [f64; 3] = (*g.translation()).into();
        let branches = full_leg(&leg, target, g.rotation()).unwrap();
        prop_assert!(!branches.is_empty() && branches.len() <= 4);
        let best = branches
            .iter()
            .map(|(b, _)| pose_error(&leg, b, &g))
            .fold((f64::MAX, f64::MAX), |a, e| if e.0 + e.1 < a.0 + a.1 { e } else { a });
        prop_assert!(best.0 < 1e-9 && best.1 < 1e-9, "{best:?} for {q:?}");
        // The original configuration is one of the branches.
        prop_assert!(branches.iter().any(|(b, exact)| *exact
            && b.iter().zip(&q).all(|(x, y)| (x - y).abs() < 1e-7)), "{q:?} not among {branches:?}");
        let s = full_leg_ik(&leg, target, g.rotation(), Limits::Respect).unwrap();
        prop_assert!(s.reached && s.status == IkStatus::Exact, "{s:?}");
        prop_assert!(s.clamped.is_empty());
        prop_assert!(leg.limit_violations(&s.angles).unwrap().is_empty());
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(24))]

    #[test]
    fn the_qp_agrees_with_a_branch(q in inside_limits()) {
        let leg = robonova_right_leg::<B>();
        let g = leg.fk_space(&q).unwrap();
        let target: [f64; 3] = (*g.translation()).into();
        let branches = full_leg(&leg, target, g.rotation()).unwrap();
        let task = Task::<B> {
            position: *g.translation(),
            orientation: Some((g.rotation().clone(), 1.0)),
            tolerance: None,
        };
        // From a start near the configuration, so that the QP converges to its branch.
        let q0: Vec<f64> = q.iter().map(|x| x + 0.05).collect();
        let s = ClarabelQp::default().solve(&leg, &task, &q0, &IkOptions::within_limits()).unwrap();
        prop_assume!(s.reached);
        prop_assert!(branches.iter().any(|(b, _)| b.iter().zip(&s.angles).all(|(x, y)| (x - y).abs() < 1e-6)),
            "QP {:?} not a branch of {branches:?}", s.angles);
    }
}

#[test]
fn an_unreachable_sole_or_target_is_least_squares_never_exact() {
    let leg = robonova_right_leg::<B>();
    // A sole turned about the vertical: the leg has no yaw joint.
    let yaw = SO3::<B>::from_axis_angle([0.0, 0.0, 1.0], 0.5).unwrap();
    let s = full_leg_ik(&leg, [2.5, 0.5, -17.5], &yaw, Limits::Ignore).unwrap();
    assert!(!s.reached && s.status != IkStatus::Exact, "{s:?}");
    // A target out of reach.
    let s = full_leg_ik(&leg, [2.5, 0.0, -40.0], &SO3::identity(), Limits::Ignore).unwrap();
    assert!(!s.reached && s.status == IkStatus::LeastSquares, "{s:?}");
    // Bad input is an error.
    assert!(full_leg(&leg, [f64::NAN, 0.0, 0.0], &SO3::identity()).is_err());
    assert!(full_leg(
        &leg.subchain(&[0, 1, 2]).unwrap(),
        [2.5, 0.5, -17.5],
        &SO3::identity()
    )
    .is_err());
}

/// A target on the hip roll's axis, to within rounding of its distance from the hip: every
/// hip roll leaves it where it is, and the closed form answers the roll 0 on every branch
/// (`hip_roll_roots`' degenerate case). The threshold is `eps (1 + |u|)`, `u` the target
/// seen from the hip: here `u = (6 eps, 5.5, 0)` (three ulps of 2.5 off the axis), inside
/// `eps (1 + 5.5)` and outside `eps * 5.5`, the threshold without its 1.
#[test]
fn a_target_on_the_hip_rolls_axis_keeps_the_roll_at_zero() {
    let leg = robonova_right_leg::<B>();
    let x = f64::from_bits(2.5f64.to_bits() + 3);
    assert_eq!(x - 2.5, 6.0 * f64::EPSILON);
    let branches = full_leg(&leg, [x, 5.5, 0.0], &SO3::identity()).unwrap();
    assert!(!branches.is_empty());
    assert!(branches.iter().all(|(q, _)| q[0] == 0.0), "{branches:?}");
}
