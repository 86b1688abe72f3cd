//! The IK entry points that do not touch the heap (`*_no_heap`) give what their heap-using
//! counterparts give, field for field and bit for bit, on random sagittal targets in reach,
//! out of reach and beyond the joint limits; and refuse what those refuse. (That they do
//! not allocate is `tests/no_alloc.rs`'s.)

use proptest::prelude::*;
use screwkin::chain::Chain;
use screwkin::ik::closed_form::{choose_branch, sagittal_two_joint, sagittal_two_joint_no_heap};
use screwkin::ik::thesis::{
    sagittal_two_joint_fixpoint, sagittal_two_joint_fixpoint_no_heap, FixPointOptions,
};
use screwkin::ik::{reach_tolerance, IkStatus, JointValues, MAX_STACK_JOINTS};
use screwkin::prelude::*;
use screwkin::robots::robonova_right_leg;

type B = Nalgebra<f64>;

/// Sagittal targets (x = 2.5, the leg's plane, or off it) from well inside the workspace to
/// twice its reach.
fn targets() -> impl Strategy<Value = [f64; 3]> {
    (
        prop_oneof![Just(2.5), -5.0..10.0f64],
        -40.0..40.0f64,
        -45.0..30.0f64,
    )
        .prop_map(|(x, y, z)| [x, y, z])
}

fn distance(g: &screwkin::lie::SE3<B>, t: [f64; 3]) -> f64 {
    (g.translation() - nalgebra::Vector3::from(t)).norm()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    #[test]
    fn the_closed_form_on_the_stack_is_the_chosen_branch(target in targets()) {
        let leg = robonova_right_leg::<B>();
        let s = sagittal_two_joint_no_heap(&leg, target).unwrap();
        let branches = sagittal_two_joint(&leg, target).unwrap();
        let (q, exact) = choose_branch(&leg, target, &branches).unwrap();
        prop_assert_eq!(s.angles.as_slice(), q.as_slice());
        prop_assert_eq!(&s.end_effector, &leg.fk_space(q).unwrap());
        let e = distance(&s.end_effector, target);
        prop_assert_eq!(s.position_error, e);
        let tol = reach_tolerance(nalgebra::Vector3::from(target).norm());
        prop_assert_eq!(s.reached, e <= tol);
        prop_assert_eq!(s.iterations, 1);
        // Reached: exact. Missed: least squares when the branch says so; a branch that
        // claims exactness and misses keeps its claim (as every closed form's status does),
        // and `reached` tells.
        let expected = if s.reached || *exact { IkStatus::Exact } else { IkStatus::LeastSquares };
        prop_assert_eq!(s.status, expected);
    }

    #[test]
    fn the_fixpoint_on_the_stack_is_the_fixpoint(target in targets(), cap in 1usize..60) {
        let leg = robonova_right_leg::<B>();
        for options in [FixPointOptions::default(), FixPointOptions { max_iterations: cap, ..FixPointOptions::default() }] {
            let s = sagittal_two_joint_fixpoint_no_heap(&leg, target, options).unwrap();
            let h = sagittal_two_joint_fixpoint(&leg, target, options, false).unwrap();
            prop_assert_eq!(s.angles.as_slice(), h.angles.as_slice());
            prop_assert_eq!(&s.end_effector, &h.end_effector);
            prop_assert_eq!(&s.end_effector, &leg.fk_space(&s.angles).unwrap());
            prop_assert_eq!(s.position_error, h.position_error);
            prop_assert_eq!(s.position_error, distance(&s.end_effector, target));
            prop_assert_eq!(s.reached, h.reached);
            prop_assert_eq!(s.status, h.status);
            prop_assert_eq!(s.iterations, h.iterations);
            prop_assert_eq!(s.iterations, h.residuals.len());
            prop_assert!(s.iterations <= options.max_iterations);
        }
    }

    #[test]
    fn within_limits_is_no_limit_violation(q in proptest::collection::vec(-3.5..3.5f64, 5)) {
        let leg = robonova_right_leg::<B>();
        prop_assert_eq!(leg.within_limits(&q).unwrap(), leg.limit_violations(&q).unwrap().is_empty());
    }
}

/// The branch rule takes stack-held branches as it takes `Vec`s: the same choice, including
/// a branch outside the limits passed over for one inside.
#[test]
fn the_branch_rule_takes_stack_held_branches() {
    let leg = robonova_right_leg::<B>();
    // Hip pitch and knee: both branches of a reachable target, one outside the knee's
    // limits once the knee is bent the other way.
    let target = [2.5, 3.0, -16.0];
    let branches = sagittal_two_joint(&leg, target).unwrap();
    assert_eq!(branches.len(), 2);
    let inside: Vec<bool> = branches
        .iter()
        .map(|(q, _)| leg.within_limits(q).unwrap())
        .collect();
    assert_eq!(inside.iter().filter(|x| **x).count(), 1, "{branches:?}");
    let stack: Vec<(JointValues<f64>, bool)> = branches
        .iter()
        .map(|(q, e)| {
            let mut v = JointValues::zeros(q.len()).unwrap();
            v.copy_from_slice(q);
            (v, *e)
        })
        .collect();
    for order in [[0, 1], [1, 0]] {
        let vecs = [branches[order[0]].clone(), branches[order[1]].clone()];
        let held = [stack[order[0]], stack[order[1]]];
        let a = choose_branch(&leg, target, &vecs).unwrap();
        let b = choose_branch(&leg, target, &held).unwrap();
        assert_eq!(a.0.as_slice(), b.0.as_slice());
        assert!(leg.within_limits(&a.0).unwrap());
    }
}

/// Bad input is refused as the heap-using entry points refuse it, and a chain too long for
/// the stack is refused, not truncated.
#[test]
fn bad_input_is_refused_alike() {
    let leg = robonova_right_leg::<B>();
    for target in [
        [f64::NAN, 0.0, -17.0],
        [2.5, f64::INFINITY, -17.0],
        [2.5, 0.0, 1e300],
    ] {
        // The messages (an error holding NaN is unequal to itself).
        assert_eq!(
            sagittal_two_joint_no_heap(&leg, target)
                .unwrap_err()
                .to_string(),
            sagittal_two_joint(&leg, target).unwrap_err().to_string()
        );
        let o = FixPointOptions::default();
        assert_eq!(
            sagittal_two_joint_fixpoint_no_heap(&leg, target, o)
                .unwrap_err()
                .to_string(),
            sagittal_two_joint_fixpoint(&leg, target, o, false)
                .unwrap_err()
                .to_string()
        );
    }
    let bad = FixPointOptions {
        tolerance: f64::NAN,
        ..FixPointOptions::default()
    };
    assert!(sagittal_two_joint_fixpoint_no_heap(&leg, [2.5, 0.0, -17.0], bad).is_err());
    // Short chains: the hip pitch and the knee must exist.
    let short = leg.subchain(&[0, 1]).unwrap();
    assert!(sagittal_two_joint_no_heap(&short, [2.5, 0.0, -17.0]).is_err());
    assert!(sagittal_two_joint_fixpoint_no_heap(
        &short,
        [2.5, 0.0, -17.0],
        FixPointOptions::default()
    )
    .is_err());
    // A chain of more joints than the stack holds: the leg with extra joints after the foot.
    let mut joints = leg.joints().to_vec();
    while joints.len() <= MAX_STACK_JOINTS {
        joints.push(leg.joints()[4].clone());
    }
    let long = Chain::new(joints, leg.home().clone()).unwrap();
    let target = [2.5, 0.0, -17.0];
    assert!(sagittal_two_joint(&long, target).is_ok());
    assert!(matches!(
        sagittal_two_joint_no_heap(&long, target),
        Err(screwkin::error::Error::OutOfRange { .. })
    ));
    assert!(matches!(
        sagittal_two_joint_fixpoint_no_heap(&long, target, FixPointOptions::default()),
        Err(screwkin::error::Error::OutOfRange { .. })
    ));
}
