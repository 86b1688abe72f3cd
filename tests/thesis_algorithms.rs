//! The thesis's IK algorithms on cases nobody printed: random reachable targets, the virtual
//! joints' invariants, the walk's bookkeeping, the stopping rule, and limits.

use proptest::prelude::*;
use screwkin::ik::IkStatus;
use screwkin::prelude::*;
use screwkin::robonova::model::robonova_right_leg;
use screwkin::robonova::thesis_ik::*;

type B = Nalgebra<f64>;
type V = nalgebra::Vector3<f64>;

/// Knee and hip angles inside the motors' ranges, away from the straight knee (where the
/// fix-point's PK1 on the knee point is degenerate).
fn sagittal_angles() -> impl Strategy<Value = (f64, f64)> {
    (-60.0..60.0f64, -90.0..-10.0f64).prop_map(|(a, b)| (a.to_radians(), b.to_radians()))
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(128))]

    #[test]
    fn the_fixpoint_reaches_reachable_sagittal_targets(angles in sagittal_angles()) {
        let leg = robonova_right_leg::<B>();
        let target: [f64; 3] = (*leg.fk_space(&[0.0, angles.0, angles.1, 0.0, 0.0]).unwrap().translation()).into();
        let s = sagittal_two_joint_fixpoint(&leg, target, FixPointOptions::default(), Limits::Ignore).unwrap();
        prop_assert_eq!(s.status, IkStatus::Converged, "{:?}", s);
        prop_assert!(s.reached);
        prop_assert!(s.position_error < 1e-9, "error {} after {} iterations", s.position_error, s.iterations);
        prop_assert_eq!(s.residuals.len(), s.iterations);
        // The non-recursive method's error is what the first pass of the fix-point leaves.
        let once = sagittal_two_joint(&leg, target, Limits::Ignore).unwrap();
        prop_assert!((once.position_error - s.residuals[0]).abs() < 1e-12);
    }

    #[test]
    fn three_joints_land_the_foot_with_the_sole_level(angles in sagittal_angles()) {
        let leg = robonova_right_leg::<B>();
        let q = [0.0, angles.0, angles.1, -(angles.0 + angles.1), 0.0];
        let target: [f64; 3] = (*leg.fk_space(&q).unwrap().translation()).into();
        let s = sagittal_three_joint_fixpoint(&leg, target, FixPointOptions::default(), Limits::Ignore).unwrap();
        prop_assert!(s.status == IkStatus::Converged && s.reached && s.position_error < 1e-9, "{s:?}");
        prop_assert!(s.orientation_error.unwrap() < 1e-12);
        // Virtual ankle pitch: theta_4 = -(theta_2 + theta_3), so the sole stays level.
        prop_assert!((s.angles[3] + s.angles[1] + s.angles[2]).abs() < 1e-15);
        prop_assert!(s.end_effector.rotation().angle() < 1e-12);
    }

    #[test]
    fn lateral_keeps_the_sole_level_with_theta5_equal_to_minus_theta1(t1 in -1.5..0.3f64) {
        let leg = robonova_right_leg::<B>();
        let target: [f64; 3] = (*leg.fk_space(&[t1, 0.0, 0.0, 0.0, 0.0]).unwrap().translation()).into();
        let s = lateral(&leg, target, Limits::Ignore).unwrap();
        prop_assert!((s.angles[4] + s.angles[0]).abs() < 1e-12);
        prop_assert!(s.position_error < 1e-12 && s.end_effector.rotation().angle() < 1e-12);
    }

    #[test]
    fn rebasing_turns_angles_into_increments(q0 in proptest::collection::vec(-1.0..1.0f64, 5), d in proptest::collection::vec(-1.0..1.0f64, 5)) {
        let leg = robonova_right_leg::<B>();
        let sum: Vec<f64> = q0.iter().zip(&d).map(|(a, b)| a + b).collect();
        let rebased = leg.rebased(&q0).unwrap();
        prop_assert!(rebased.fk_space(&d).unwrap().max_abs_diff(&leg.fk_space(&sum).unwrap()) < 1e-12);
        let (p1, p2) = (rebased.axis_points(&d).unwrap(), leg.axis_points(&sum).unwrap());
        for (a, b) in p1.iter().zip(&p2) {
            prop_assert!((a - b).norm() < 1e-12);
        }
    }
}

#[test]
fn the_walk_keeps_its_books() {
    let leg = robonova_right_leg::<B>();
    // A square in the sagittal plane, back to the home foot position (not the thesis's).
    let positions = [
        [2.5, 1.0, -16.5],
        [2.5, 3.0, -16.5],
        [2.5, 3.0, -18.0],
        [2.5, 0.0, -19.0],
    ];
    let steps =
        step_sequence(&leg, &positions, FixPointOptions::default(), Limits::Ignore).unwrap();
    let mut q = [0.0; 5];
    for (s, p) in steps.iter().zip(positions) {
        for (a, d) in q.iter_mut().zip(&s.solution.angles) {
            *a += d;
        }
        for (a, b) in q.iter().zip(&s.absolute_angles) {
            assert!((a - b).abs() < 1e-12);
        }
        let foot = leg.fk_space(&s.absolute_angles).unwrap();
        assert!(foot.max_abs_diff(&s.state.end_effector) < 1e-12);
        assert!(
            (foot.translation() - V::from(p)).norm() < 1e-9,
            "{:?} vs {p:?}",
            foot.translation()
        );
        let points = leg.axis_points(&s.absolute_angles).unwrap();
        assert_eq!(points, s.state.axis_points);
    }
    // Back at the start position: every joint back at zero.
    assert!(
        steps[3].absolute_angles.iter().all(|a| a.abs() < 1e-9),
        "{:?}",
        steps[3].absolute_angles
    );
}

#[test]
fn the_stopping_rule_is_honoured() {
    let leg = robonova_right_leg::<B>();
    let capped = FixPointOptions {
        tolerance: 1e-12,
        max_iterations: 2,
        ..FixPointOptions::default()
    };
    let target = [2.5, -4.0, -16.0];
    let s = sagittal_two_joint_fixpoint(&leg, target, capped, Limits::Ignore).unwrap();
    assert_eq!(s.iterations, 2);
    assert_eq!(s.status, IkStatus::MaxIterations);
    assert!(!s.reached);
    assert!(s.position_error > 1e-3);
    let loose = FixPointOptions {
        tolerance: 1.0,
        max_iterations: 100,
        ..FixPointOptions::default()
    };
    assert_eq!(
        sagittal_two_joint_fixpoint(&leg, target, loose, Limits::Ignore)
            .unwrap()
            .iterations,
        1
    );
}

#[test]
fn unreachable_targets_give_a_result_with_its_error() {
    let leg = robonova_right_leg::<B>();
    for target in [[2.5, 40.0, -10.0], [2.5, 0.0, -40.0], [100.0, 0.0, 0.0]] {
        let cap = FixPointOptions::<f64>::default().max_iterations;
        for s in [
            sagittal_two_joint_fixpoint(&leg, target, FixPointOptions::default(), Limits::Ignore)
                .unwrap(),
            sagittal_three_joint_fixpoint(&leg, target, FixPointOptions::default(), Limits::Ignore)
                .unwrap(),
        ] {
            assert!(s.position_error > 1.0 && s.iterations <= cap, "{s:?}");
            // Never a claim of success, whatever the reason the loop ended.
            assert!(!s.reached && !s.status.claims_success(), "{:?}", s.status);
        }
    }
    assert!(matches!(
        lateral(&leg, [f64::NAN, 0.0, 0.0], Limits::Ignore),
        Err(Error::NonFinite { .. })
    ));
}

#[test]
fn limits_clamp_and_report_the_joints() {
    let leg = robonova_right_leg::<B>();
    // The foot swung out by a hip roll of -70 deg: the ankle roll needs +70, beyond 45.
    let target: [f64; 3] = (*leg
        .fk_space(&[-70f64.to_radians(), 0.0, 0.0, 0.0, 0.0])
        .unwrap()
        .translation())
    .into();
    let s = lateral(&leg, target, Limits::Respect).unwrap();
    assert_eq!(s.clamped, [4]);
    assert!((s.angles[4].to_degrees() - 45.0).abs() < 1e-12);
    let free = lateral(&leg, target, Limits::Ignore).unwrap();
    assert!(free.clamped.is_empty() && (free.angles[4].to_degrees() - 70.0).abs() < 1e-9);
}

/// A pass is least squares when either of its two PK1s is; here the second. The desired
/// pose turns the leg by the hip pitch, after turning it about a vertical axis through the
/// knee: the knee point is where the hip pitch alone takes it (the first PK1 exact), but the
/// foot is off the circle the knee can swing it on (the second least squares). The pass's
/// own PK1s, recomputed from the points it reports, say so too; without the turn both are
/// exact.
#[test]
fn a_pass_is_least_squares_when_its_second_subproblem_is() {
    use screwkin::robonova::model::leg;
    use screwkin::subproblems::{pk1, RotationAxis};
    let chain = robonova_right_leg::<B>();
    let (a, b) = (leg::HIP_PITCH, leg::KNEE);
    let home = chain.home().clone();
    let foot = *home.translation();
    let (axis_a, axis_b) = (
        RotationAxis::<B>::from_twist(&chain.joints()[a].twist).unwrap(),
        RotationAxis::<B>::from_twist(&chain.joints()[b].twist).unwrap(),
    );
    let hip = chain.joints()[a].twist.exp(0.3);
    let knee_bend = chain.joints()[b].twist.exp(-0.5);
    let knee: [f64; 3] = chain.joints()[b].point.into();
    let turn = Twist::<B>::revolute([0.0, 0.0, 1.0], knee)
        .unwrap()
        .exp(0.4);
    for (second, expected) in [(knee_bend, false), (turn, true)] {
        let desired = hip.compose(&second).compose(&home);
        let pass = two_joint_pass(&chain, a, b, &home, &foot, &desired).unwrap();
        let first_pk1 = pk1(&axis_a, &pass.p_a, &pass.k_a).unwrap();
        let second_pk1 = pk1(&axis_b, &pass.p_b, &pass.k_b).unwrap();
        assert!(!first_pk1.is_least_squares && (pass.theta_a - 0.3).abs() < 1e-12);
        assert_eq!(second_pk1.is_least_squares, expected);
        assert_eq!(pass.is_least_squares, expected, "{pass:?}");
    }
}

/// A claim of success that forward kinematics contradicts is `missed`, never `exact`: two
/// chains on which a method's own steps are exact and its answer misses (found by a review;
/// each was reported `exact` before `IkStatus::judged`).
#[test]
fn a_claim_that_forward_kinematics_contradicts_is_missed() {
    use screwkin::chain::{Chain, Joint};
    let leg = robonova_right_leg::<B>();
    // The lateral method with the sole 1 cm below the ankle roll's axis: its point 1 cm above
    // the sole (eq. [53]) is then on that axis, so the second PK1 is exact at any angle and
    // gives 0. The target is the foot below the ankle point that a hip roll of 0.3 rad
    // reaches, so the first PK1 is exact too.
    let low = Chain::new(
        leg.joints().to_vec(),
        SE3::from_translation([2.5, 0.0, -20.0]).unwrap(),
    )
    .unwrap();
    let roll = 0.3f64;
    let target = [2.5 - 19.0 * roll.sin(), 0.0, -19.0 * roll.cos() - 1.0];
    let s = lateral(&low, target, Limits::Ignore).unwrap();
    // The hip roll alone moved the foot: it misses by 2 sin(0.15), its sole 0.3 rad off.
    assert!(
        (s.angles[0] - roll).abs() < 1e-12 && s.angles[4] == 0.0,
        "{s:?}"
    );
    assert!(
        (s.position_error - 2.0 * (roll / 2.0).sin()).abs() < 1e-12,
        "{s:?}"
    );
    assert!(!s.reached);
    assert_eq!(s.status, IkStatus::Missed);
    // The thesis's leg, whose sole is on that axis, aimed where the same roll puts its foot
    // with the sole level: reached, and exact (the status is kept when it is true).
    let foot: [f64; 3] = (*leg
        .fk_space(&[roll, 0.0, 0.0, 0.0, -roll])
        .unwrap()
        .translation())
    .into();
    let level = lateral(&leg, foot, Limits::Ignore).unwrap();
    assert!(
        level.reached && level.status == IkStatus::Exact,
        "{level:?}"
    );
    // PK1 alone, 10 km from its axis (in cm): a gap of 2e-7 cm is below PK1's own
    // tolerance (1000 eps of the vectors' sizes, about 4e-7 here) but above the reach
    // tolerance (1e-9 cm).
    let far = Chain::<B>::new(
        vec![Joint::revolute("far", [0.0, 0.0, 1.0], [1e6, 0.0, 0.0], (-3.0, 3.0)).unwrap()],
        SE3::from_translation([0.0, 0.0, 0.0]).unwrap(),
    )
    .unwrap();
    let s = pk1_single_joint(&far, 0, [2e-7, 0.0, 0.0], Limits::Ignore).unwrap();
    assert!(!s.reached && s.position_error > 1e-7, "{s:?}");
    assert_eq!(s.status, IkStatus::Missed);
}

/// The status words (the list in experiments/README.md's table of the command line's
/// fields, copied here), one per status in `IkStatus::ALL`'s order; only `exact` and `converged` claim
/// success.
#[test]
fn the_status_words_are_the_documented_ones() {
    let words: Vec<&str> = IkStatus::ALL.iter().map(|s| s.as_str()).collect();
    assert_eq!(
        words,
        [
            "exact",
            "least_squares",
            "converged",
            "max_iterations",
            "stalled",
            "single_pass",
            "clamped",
            "missed"
        ]
    );
    let claims: Vec<bool> = IkStatus::ALL.iter().map(|s| s.claims_success()).collect();
    assert_eq!(
        claims,
        [true, false, true, false, false, false, false, false]
    );
}
