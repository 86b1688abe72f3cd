//! The IK baselines (Clarabel SQP, Newton, damped least squares, closed form) against each
//! other and the thesis's fix-point, on random reachable and unreachable sagittal targets.

use proptest::prelude::*;
use screwkin::ik::task::Task;
use screwkin::prelude::*;
use screwkin::robonova::closed_form;
use screwkin::robonova::model::robonova_right_leg;
use screwkin::robonova::thesis_ik::{self, FixPointOptions};

type B = Nalgebra<f64>;

fn sagittal_target(t2: f64, t3: f64) -> [f64; 3] {
    let leg = robonova_right_leg::<B>();
    (*leg
        .fk_space(&[0.0, t2, t3, 0.0, 0.0])
        .unwrap()
        .translation())
    .into()
}

fn within_limits(chain: &screwkin::chain::Chain<B>, q: &[f64]) -> bool {
    chain
        .joints()
        .iter()
        .zip(q)
        .all(|(j, x)| *x >= j.lower - 1e-12 && *x <= j.upper + 1e-12)
}

fn angles() -> impl Strategy<Value = (f64, f64)> {
    (-60.0..60.0f64, -90.0..-10.0f64).prop_map(|(a, b)| (a.to_radians(), b.to_radians()))
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn every_method_but_the_non_recursive_one_reaches_reachable_targets((t2, t3) in angles()) {
        let leg = robonova_right_leg::<B>();
        let two = leg.subchain(&[1, 2]).unwrap();
        let target = sagittal_target(t2, t3);
        let task = Task::<B>::position(target);
        let q0 = [0.0, 0.0];
        let fix = thesis_ik::sagittal_two_joint_fixpoint(&leg, target, FixPointOptions::default(), Limits::Ignore).unwrap();
        prop_assert!(fix.position_error < 1e-6, "fix-point {}", fix.position_error);
        let n = Newton.solve(&two, &task, &q0, &IkOptions::default()).unwrap();
        prop_assert!(n.position_error < 1e-6, "newton {}", n.position_error);
        let d = Dls::default().solve(&two, &task, &q0, &IkOptions::default()).unwrap();
        prop_assert!(d.position_error < 1e-6, "dls {}", d.position_error);
        let q = ClarabelQp::default().solve(&two, &task, &q0, &IkOptions::within_limits()).unwrap();
        let report = q.solver.clone().unwrap();
        prop_assert!(q.position_error < 1e-6, "qp {} ({})", q.position_error, report.status);
        prop_assert!(within_limits(&two, &q.angles));
        // One QP per step (a retry after a failed QP is a step too), at most Clarabel's cap
        // of 200 iterations each, and some iterations in all.
        prop_assert_eq!(report.solves, q.iterations);
        prop_assert!(report.iterations >= 1);
        prop_assert!(report.iterations <= 200 * report.solves);
        prop_assert_eq!(q.limits, LimitHandling::Enforced);
        prop_assert!(q.within_limits && q.limit_violations.is_empty());
        let branches = closed_form::sagittal_two_joint(&leg, target).unwrap();
        for (b, exact) in &branches {
            prop_assert!(*exact);
            let e = (leg.fk_space(b).unwrap().translation() - nalgebra::Vector3::from(target)).norm();
            prop_assert!(e < 1e-9, "closed form {e}");
        }
        // Where exactly one branch lies inside the limits, the QP with limits finds it.
        let inside: Vec<&Vec<f64>> = branches.iter().map(|(b, _)| b).filter(|b| within_limits(&leg, b)).collect();
        if inside.len() == 1 {
            for (k, j) in [1usize, 2].iter().enumerate() {
                prop_assert!((q.angles[k] - inside[0][*j]).to_degrees().abs() < 1e-6,
                    "qp {:?} vs closed form {:?}", q.angles, inside[0]);
            }
        }
    }

    #[test]
    fn unreachable_targets_give_results_within_caps_and_limits(y in -30.0..30.0f64, z in -40.0..10.0f64) {
        let leg = robonova_right_leg::<B>();
        let two = leg.subchain(&[1, 2]).unwrap();
        let target = [2.5, y, z];
        let task = Task::<B>::position(target);
        let caps = IterationOptions { max_iterations: 50, ..IterationOptions::default() };
        let n = Dls::default().solve(&two, &task, &[0.0, 0.0], &IkOptions { iterations: caps, ..IkOptions::default() }).unwrap();
        prop_assert!(n.iterations <= 50 && n.position_error.is_finite());
        let q = ClarabelQp::default().solve(&two, &task, &[0.0, 0.0], &IkOptions { iterations: caps, limits: Limits::Respect }).unwrap();
        prop_assert!(q.iterations <= 50);
        prop_assert!(within_limits(&two, &q.angles), "{:?}", q.angles);
        let f = thesis_ik::sagittal_two_joint_fixpoint(&leg, target, FixPointOptions { max_iterations: 50, ..FixPointOptions::default() }, Limits::Ignore).unwrap();
        prop_assert!(f.iterations <= 50);
        prop_assert!(closed_form::sagittal_two_joint(&leg, target).is_ok());
    }
}

#[test]
fn the_qp_respects_limits_that_the_unconstrained_methods_break() {
    let leg = robonova_right_leg::<B>();
    let two = leg.subchain(&[1, 2]).unwrap();
    // Reachable only with the knee bent forward beyond its 30 deg limit.
    let target = sagittal_target(-0.3, 1.0);
    let task = Task::<B>::position(target);
    let qp = ClarabelQp::default();
    let free = qp
        .solve(&two, &task, &[0.0, 0.0], &IkOptions::default())
        .unwrap();
    let limited = qp
        .solve(&two, &task, &[0.0, 0.0], &IkOptions::within_limits())
        .unwrap();
    // Each answer says what it did with the limits, and whether it is within them.
    assert_eq!(free.limits, LimitHandling::Ignored);
    assert!(!free.within_limits && free.limit_violations == vec![1]);
    assert!(free.reached && !free.solved());
    assert_eq!(limited.limits, LimitHandling::Enforced);
    assert!(limited.within_limits && !limited.reached);
    assert!(within_limits(&two, &limited.angles));
    assert!(limited.position_error > free.position_error);
    assert!(limited.angles[1] <= 30f64.to_radians() + 1e-12);
}

#[test]
fn three_joint_closed_form_keeps_the_sole_level() {
    let leg = robonova_right_leg::<B>();
    let target = [2.5, -4.0, -16.0];
    let branches = closed_form::sagittal_three_joint(&leg, target).unwrap();
    assert_eq!(branches.len(), 2);
    for (q, exact) in branches {
        assert!(exact);
        let g = leg.fk_space(&q).unwrap();
        assert!((g.translation() - nalgebra::Vector3::from(target)).norm() < 1e-9);
        assert!(g.rotation().angle() < 1e-12);
    }
}

#[test]
fn bad_input_is_an_error() {
    let leg = robonova_right_leg::<B>();
    let task = Task::<B>::position([2.5, 0.5, -17.5]);
    assert!(matches!(
        Newton.solve(&leg, &task, &[0.0; 3], &IkOptions::default()),
        Err(Error::WrongCount { .. })
    ));
    assert!(matches!(
        ClarabelQp::default().solve(&leg, &task, &[f64::NAN; 5], &IkOptions::default()),
        Err(Error::NonFinite { .. })
    ));
}

/// Between branches that both reach the target, the closed form's choice is the first in
/// the given order, whatever the last bits of their forward kinematics: reversing the list
/// reverses the choice (a rule that compared the errors to the last bit would pick the same
/// branch both ways, the one that rounding favours). A branch that misses loses to one that
/// reaches.
#[test]
fn branches_that_both_reach_are_chosen_in_order() {
    let leg = robonova_right_leg::<B>();
    let mut seen = 0;
    // Knee angles above its upper limit (30 deg): both branches are outside the limits, so
    // the rule applies to all of them.
    for (t2, t3) in [(0.3f64, 0.7f64), (-0.2, 0.6), (0.1, 0.9), (-0.5, 0.8)] {
        let target = sagittal_target(t2, t3);
        let branches = closed_form::sagittal_two_joint(&leg, target).unwrap();
        let exact: Vec<_> = branches
            .iter()
            .filter(|(q, exact)| *exact && !within_limits(&leg, q))
            .cloned()
            .collect();
        if exact.len() < 2 || (exact[0].0[1] - exact[1].0[1]).abs() < 1e-6 {
            continue;
        }
        seen += 1;
        let forward = screwkin::ik::closed_form::choose_branch(&leg, target, &exact).unwrap();
        let reversed: Vec<_> = exact.iter().rev().cloned().collect();
        let backward = screwkin::ik::closed_form::choose_branch(&leg, target, &reversed).unwrap();
        assert_eq!(forward, &exact[0]);
        assert_eq!(backward, &reversed[0]);
        // A missing branch placed first loses to a reaching one.
        let mut off = exact[0].clone();
        off.0[1] += 0.1;
        let with_miss = vec![off, exact[1].clone()];
        assert_eq!(
            screwkin::ik::closed_form::choose_branch(&leg, target, &with_miss).unwrap(),
            &exact[1]
        );
    }
    assert!(
        seen >= 2,
        "only {seen} targets with two distinct reaching branches"
    );
}

/// An iteration stopped by a tolerance looser than the reach tolerance meets its tolerance
/// and misses the target: `missed`, not `converged` (`IkStatus::judged`). With the default
/// tolerance (1e-10, below the reach tolerance) the same solves converge and reach.
#[test]
fn a_loose_tolerance_met_short_of_the_target_is_missed() {
    use screwkin::ik::IkStatus;
    let leg = robonova_right_leg::<B>();
    let two = leg.subchain(&[1, 2]).unwrap();
    let task = Task::<B>::position(sagittal_target(0.4, -0.9));
    let loose = IterationOptions {
        tolerance: 1e-2,
        ..IterationOptions::default()
    };
    let solves = |iterations: IterationOptions| {
        let it = IkOptions {
            iterations,
            ..IkOptions::default()
        };
        [
            Newton.solve(&two, &task, &[0.0, -0.3], &it).unwrap(),
            Dls::default()
                .solve(&two, &task, &[0.0, -0.3], &it)
                .unwrap(),
            ClarabelQp::default()
                .solve(
                    &two,
                    &task,
                    &[0.0, -0.3],
                    &IkOptions {
                        limits: Limits::Respect,
                        ..it
                    },
                )
                .unwrap(),
        ]
    };
    for s in solves(loose) {
        assert!(
            !s.reached && s.position_error > 1e-9 && s.position_error <= 1e-2,
            "{s:?}"
        );
        assert_eq!(s.status, IkStatus::Missed, "{s:?}");
    }
    for s in solves(IterationOptions::default()) {
        assert!(s.reached && s.status == IkStatus::Converged, "{s:?}");
    }
}
