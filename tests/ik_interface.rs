//! The one IK interface: every method answers with the one solution type, judged by forward
//! kinematics of its angles and by the chain's limits (never by the method's belief), joints
//! numbered from 0 everywhere, and says what it did with the limits.

use screwkin::ik::closed_form::SixJointLeg;
use screwkin::ik::{reach_tolerance, IkSolver, JointList};
use screwkin::prelude::*;
use screwkin::robonova::closed_form::FullLeg;
use screwkin::robonova::model::robonova_right_leg;

/// A planar arm of two revolute joints about z (links of 1 m) whose elbow may turn only
/// within +-0.5 rad, so that a target at elbow 1.2 rad is reachable only outside the limits
/// (both branches: elbow +1.2 and -1.2).
fn tight_arm() -> ChainF64 {
    let shoulder = JointF64::revolute("shoulder", [0.0, 0.0, 1.0], [0.0; 3], (-3.0, 3.0));
    let elbow = JointF64::revolute("elbow", [0.0, 0.0, 1.0], [1.0, 0.0, 0.0], (-0.5, 0.5));
    let home = SE3F64::from_translation([2.0, 0.0, 0.0]).unwrap();
    ChainF64::new(vec![shoulder.unwrap(), elbow.unwrap()], home).unwrap()
}

/// What every answer must say, recomputed here from its angles alone.
fn judged_independently(chain: &ChainF64, task: &TaskF64, s: &IkSolutionF64) {
    let pose = chain.fk_space(&s.angles).unwrap();
    let error = (pose.translation() - task.position).norm();
    assert!((error - s.position_error).abs() <= 1e-12, "{s:?}");
    let reached = error <= reach_tolerance(task.position.norm());
    let reached = reached
        && task.orientation.as_ref().is_none_or(|(r, _)| {
            let angle = r.inverse().compose(pose.rotation()).angle();
            assert!(
                (Some(angle) == s.orientation_error)
                    || (angle - s.orientation_error.unwrap()).abs() < 1e-12
            );
            angle <= 1e-9
        });
    assert_eq!(s.reached, reached, "{s:?}");
    let outside = chain.limit_violations(&s.angles).unwrap();
    assert_eq!(s.limit_violations, outside, "{s:?}");
    assert_eq!(s.within_limits, outside.is_empty(), "{s:?}");
    assert_eq!(s.solved(), reached && outside.is_empty());
    assert!(s.clamped.iter().all(|&j| j < chain.dof()));
    assert!(!s.status.claims_success() || s.reached, "{s:?}");
}

#[test]
fn every_general_method_reports_the_limits_it_broke_or_kept() {
    let arm = tight_arm();
    let target = *arm.fk_space(&[0.3, 1.2]).unwrap().translation();
    let task = TaskF64::position([target.x, target.y, target.z]);
    for &method in Method::ALL {
        let free = method
            .solve(&arm, &task, &[0.1, 0.2], &IkOptions::default())
            .unwrap();
        judged_independently(&arm, &task, &free);
        // Reached, with the elbow (joint 1, from 0) outside its limits, and saying so.
        assert!(free.reached, "{method}: {free:?}");
        assert_eq!(free.limit_violations, [1], "{method}");
        assert!(!free.within_limits && !free.solved());
        assert_eq!(free.limits, LimitHandling::Ignored);
        let held = method
            .solve(&arm, &task, &[0.1, 0.2], &IkOptions::within_limits())
            .unwrap();
        judged_independently(&arm, &task, &held);
        assert!(held.within_limits && !held.reached, "{method}: {held:?}");
        assert_eq!(
            held.limits,
            IkSolver::<NalgebraF64>::limit_handling(&method)
        );
        match held.limits {
            // Clamped after the solve: the elbow, joint 1, at its limit.
            LimitHandling::ClampedAfter => {
                assert_eq!(held.clamped, [1], "{method}");
                assert!((held.angles[1].abs() - 0.5).abs() < 1e-15);
                // The clamp's residual closes the list: the error at the clamped angles.
                assert_eq!(
                    held.residuals.last(),
                    Some(&held.position_error),
                    "{method}"
                );
            }
            LimitHandling::Enforced => assert!(held.clamped.is_empty()),
            LimitHandling::Ignored => panic!("{method} ignored the limits it was asked to keep"),
        }
    }
}

#[test]
fn the_error_and_the_answer_number_a_joint_alike() {
    let arm = tight_arm();
    let s = Newton
        .solve(
            &arm,
            &TaskF64::position([1.0, 1.5, 0.0]),
            &[0.2, 0.3],
            &IkOptions::default(),
        )
        .unwrap();
    assert_eq!(s.limit_violations, [1]);
    match arm.check_limits(&s.angles) {
        Err(Error::JointLimit { joint, name, .. }) => {
            assert_eq!((joint, name.as_str()), (1, "elbow"));
            assert_eq!(arm.joints()[joint].name, "elbow");
        }
        other => panic!("{other:?}"),
    }
}

#[test]
fn the_closed_forms_answer_through_the_same_interface() {
    let leg = robonova_right_leg::<NalgebraF64>();
    let q = [0.1, 0.3, -0.7, 0.4, -0.1];
    let g = leg.fk_space(&q).unwrap();
    let task = TaskF64::pose(&g, 1.0);
    let solvers: [&dyn IkSolver<NalgebraF64>; 4] =
        [&FullLeg, &Newton, &Dls::default(), &ClarabelQp::default()];
    for solver in solvers {
        let s = solver
            .solve(&leg, &task, &[0.0; 5], &IkOptions::within_limits())
            .unwrap();
        judged_independently(&leg, &task, &s);
        assert!(s.solved(), "{}: {s:?}", solver.name());
        assert!(s.orientation_error.unwrap() < 1e-9, "{}", solver.name());
    }
    // A six-joint leg needs the orientation: a position task is refused, not guessed.
    let r = |name, axis, point| JointF64::revolute(name, axis, point, (-2.5, 2.5)).unwrap();
    let (x, y, z) = ([1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]);
    let six = ChainF64::new(
        vec![
            r("yaw", z, [0.0; 3]),
            r("roll", y, [0.0; 3]),
            r("pitch", x, [0.0; 3]),
            r("knee", x, [0.0, 0.0, -0.3]),
            r("ankle pitch", x, [0.0, 0.0, -0.6]),
            r("ankle roll", y, [0.0, 0.0, -0.6]),
        ],
        SE3F64::from_translation([0.0, 0.0, -0.65]).unwrap(),
    )
    .unwrap();
    let g = six.fk_space(&[0.2, -0.1, 0.3, 0.9, -0.5, 0.1]).unwrap();
    let s = SixJointLeg
        .solve(
            &six,
            &TaskF64::pose(&g, 1.0),
            &[0.0; 6],
            &IkOptions::default(),
        )
        .unwrap();
    judged_independently(&six, &TaskF64::pose(&g, 1.0), &s);
    assert!(s.reached);
    let p = *g.translation();
    let position_only = TaskF64::position([p.x, p.y, p.z]);
    assert!(SixJointLeg
        .solve(&six, &position_only, &[0.0; 6], &IkOptions::default())
        .is_err());
}

#[test]
fn methods_by_name() {
    for &m in Method::ALL {
        assert_eq!(m.name().parse::<Method>().unwrap(), m);
        // The name is the solver's own (each typed once, beside its solver), through the
        // enum's inherent method, its IkSolver impl and its Display alike.
        assert_eq!(m.solver::<NalgebraF64>().name(), m.name());
        assert_eq!(IkSolver::<NalgebraF64>::name(&m), m.name());
        assert_eq!(m.to_string(), m.name());
    }
    // Each description says what the method is (the command line's help shows them).
    let described = [
        (Method::Newton, "Newton"),
        (Method::Dls, "damped least squares"),
        (Method::Qp, "QP on Clarabel"),
        (Method::Restarts, "restarted from random"),
    ];
    for (m, words) in described {
        assert!(m.description().contains(words), "{m}: {}", m.description());
    }
    let e = "simplex".parse::<Method>().unwrap_err().to_string();
    assert!(
        e.contains("simplex") && e.contains("newton, dls, qp"),
        "{e}"
    );
}

#[test]
fn a_joint_list_holds_many_joints_in_order() {
    let short: JointList = [3, 7].into_iter().collect();
    assert_eq!(short, [3, 7]);
    assert_ne!(short, [3, 8]);
    assert!(short == *[3usize, 7].as_slice() && short != *[7usize, 3].as_slice());
    assert_eq!(
        (&short).into_iter().copied().collect::<Vec<_>>(),
        vec![3, 7]
    );
    let long: JointList = (0..12).collect();
    assert_eq!(long.to_vec(), (0..12).collect::<Vec<_>>());
    assert_eq!(
        format!("{long:?}"),
        format!("{:?}", (0..12).collect::<Vec<_>>())
    );
    assert_ne!(long, (0..11).collect::<JointList>());
}

/// An answer within limits such as [0, 6.2] rad stays within them: Newton reports revolute
/// angles in (-pi, pi] only where that keeps them inside (4 rad is -2.28 rad wrapped, outside
/// [0, 6.2]).
#[test]
fn a_wrapped_angle_does_not_leave_its_limits() {
    let wheel = JointF64::revolute("wheel", [0.0, 0.0, 1.0], [0.0; 3], (0.0, 6.2)).unwrap();
    let arm = ChainF64::new(
        vec![wheel],
        SE3F64::from_translation([1.0, 0.0, 0.0]).unwrap(),
    )
    .unwrap();
    let target = *arm.fk_space(&[4.0]).unwrap().translation();
    let task = TaskF64::position([target.x, target.y, target.z]);
    for &method in Method::ALL {
        let s = method
            .solve(&arm, &task, &[3.5], &IkOptions::within_limits())
            .unwrap();
        judged_independently(&arm, &task, &s);
        assert!(s.solved(), "{method}: {s:?}");
        assert!((s.angles[0] - 4.0).abs() < 1e-9, "{method}: {s:?}");
    }
}

/// `Task::tolerance` is TRAC-IK's rule: every component of the pose error twist within eps
/// (not its norm), the library's reach tolerance without it; a bad tolerance is an error.
#[test]
fn a_task_tolerance_is_per_component_of_the_error_twist() {
    let g = SE3F64::from_translation([0.3, -0.2, 0.5]).unwrap();
    let task = TaskF64::pose(&g, 1.0);
    assert!(task.tolerance.is_none());
    let eps = screwkin::ik::task::TRAC_IK_EPSILON;
    let loose = task.clone().with_tolerance(eps);
    assert_eq!(loose.tolerance, Some(eps));
    // 0.8 eps on each position component: a norm of 1.39 eps, within the rule.
    let d = 0.8 * eps;
    let moved = SE3F64::from_translation([0.3 + d, -0.2 - d, 0.5 + d]).unwrap();
    assert!(loose.met_by(&moved) && !task.met_by(&moved));
    assert!(!task.clone().with_tolerance(0.5 * eps).met_by(&moved));
    // Turned about z by 0.9 eps, then by 1.1 eps.
    let turn = |a: f64| {
        let r = SO3F64::from_axis_angle([0.0, 0.0, 1.0], a).unwrap();
        SE3F64::from_parts(r, *g.translation())
    };
    assert!(loose.met_by(&turn(0.9 * eps)) && !loose.met_by(&turn(1.1 * eps)));
    // A position task ignores the orientation.
    let p = TaskF64::position([0.3, -0.2, 0.5]).with_tolerance(eps);
    assert!(p.met_by(&turn(1.0)));
    for bad in [0.0, -1e-5, f64::NAN, f64::INFINITY] {
        assert!(task.clone().with_tolerance(bad).check().is_err(), "{bad}");
    }
    assert!(loose.check().is_ok());
    // The judgement uses it: the same angles reached at eps, not at the library's tolerance.
    let arm = tight_arm();
    let target = *arm.fk_space(&[0.3, 0.2]).unwrap().translation();
    let near = TaskF64::position([target.x + d, target.y, target.z]);
    let judged = |t: &TaskF64| {
        t.judge(
            &arm,
            vec![0.3, 0.2],
            IkStatus::SinglePass,
            1,
            LimitHandling::Ignored,
        )
        .unwrap()
    };
    assert!(!judged(&near).reached);
    assert!(judged(&near.clone().with_tolerance(eps)).reached);
    // Below a lower limit as above an upper one: the elbow at -1.2 rad, outside [-0.5, 0.5].
    let low = near
        .judge(
            &arm,
            vec![0.3, -1.2],
            IkStatus::SinglePass,
            1,
            LimitHandling::Ignored,
        )
        .unwrap();
    assert!(!low.within_limits && low.limit_violations == [1], "{low:?}");
}

/// An iteration stopped by its cap whose last iterate meets the tolerance is `converged`
/// (one Newton step solves a slider exactly); one that meets only the task's own tolerance
/// is too; each iteration leaves its residual.
#[test]
fn the_last_iterate_decides_convergence() {
    let slide = JointF64::prismatic("slide", [1.0, 0.0, 0.0], [0.0; 3], (-2.0, 2.0)).unwrap();
    let slider = ChainF64::new(vec![slide], SE3F64::identity()).unwrap();
    let one = IkOptions {
        iterations: IterationOptions {
            max_iterations: 1,
            ..IterationOptions::default()
        },
        ..IkOptions::default()
    };
    let s = Newton
        .solve(&slider, &TaskF64::position([0.7, 0.0, 0.0]), &[0.0], &one)
        .unwrap();
    assert!(s.reached && s.status == IkStatus::Converged, "{s:?}");
    // A revolute arm one step from its target: near, not to 1e-10; converged only by a task
    // tolerance it meets.
    let arm = tight_arm();
    let target = *arm.fk_space(&[0.3, 0.2]).unwrap().translation();
    let task = TaskF64::position([target.x, target.y, target.z]);
    let strict = Newton.solve(&arm, &task, &[0.28, 0.21], &one).unwrap();
    assert_eq!(strict.status, IkStatus::MaxIterations, "{strict:?}");
    assert!(strict.position_error > 1e-10 && strict.position_error < 1e-3);
    let loose = Newton
        .solve(
            &arm,
            &task.clone().with_tolerance(1e-3),
            &[0.28, 0.21],
            &one,
        )
        .unwrap();
    assert!(
        loose.reached && loose.status == IkStatus::Converged,
        "{loose:?}"
    );
    let full = Newton
        .solve(&arm, &task, &[0.1, 0.4], &IkOptions::default())
        .unwrap();
    assert!(full.iterations > 1);
    assert_eq!(full.residuals.len(), full.iterations, "{full:?}");
}

/// Within limits wider than a turn, Newton reports a revolute angle in (-pi, pi]: 4 rad as
/// 4 - 2 pi, the same pose.
#[test]
fn an_angle_within_wide_limits_is_reported_in_one_turn() {
    let wheel = JointF64::revolute("wheel", [0.0, 0.0, 1.0], [0.0; 3], (-6.0, 6.0)).unwrap();
    let arm = ChainF64::new(
        vec![wheel],
        SE3F64::from_translation([1.0, 0.0, 0.0]).unwrap(),
    )
    .unwrap();
    let target = *arm.fk_space(&[4.0]).unwrap().translation();
    let task = TaskF64::position([target.x, target.y, target.z]);
    let s = Newton
        .solve(&arm, &task, &[3.5], &IkOptions::within_limits())
        .unwrap();
    assert!(s.solved());
    assert!(
        (s.angles[0] - (4.0 - std::f64::consts::TAU)).abs() < 1e-9,
        "{s:?}"
    );
}

/// Every solver of the interface says its name, as the tables print it.
#[test]
fn the_solvers_names() {
    assert_eq!(IkSolver::<NalgebraF64>::name(&SixJointLeg), "six-joint-leg");
    assert_eq!(IkSolver::<NalgebraF64>::name(&FullLeg), "full5");
    let restarts = screwkin::ik::RandomRestarts::default();
    assert_eq!(IkSolver::<NalgebraF64>::name(&restarts), "restarts");
    assert_eq!(Method::Restarts.name(), "restarts");
}

/// A closed form on a chain too short for it names the count it needs: the sagittal closed
/// form's knee is joint 2, so a two-joint chain is one short of three.
#[test]
fn a_chain_too_short_for_a_closed_form_is_a_count_error() {
    let leg = robonova_right_leg::<NalgebraF64>();
    let short = leg.subchain(&[0, 1]).unwrap();
    let r = screwkin::robonova::closed_form::sagittal_two_joint(&short, [2.5, 0.0, -17.0]);
    match r {
        Err(Error::WrongCount { expected, got, .. }) => assert_eq!((expected, got), (3, 2)),
        other => panic!("{other:?}"),
    }
}

/// The words of the limit handling, as JSON and tables print them.
#[test]
fn the_limit_handling_words() {
    let words = [
        (LimitHandling::Ignored, "ignored"),
        (LimitHandling::ClampedAfter, "clamped_after"),
        (LimitHandling::Enforced, "enforced"),
    ];
    for (h, w) in words {
        assert_eq!(h.as_str(), w);
    }
}

/// Clamping a QP's answer after the fact keeps the QP's own report of its inner solver and
/// says it clamped; an unclamped answer gains no residual.
#[test]
fn clamping_keeps_the_answers_report() {
    let arm = tight_arm();
    let target = *arm.fk_space(&[0.3, 1.2]).unwrap().translation();
    let task = TaskF64::position([target.x, target.y, target.z]);
    let free = ClarabelQp::default()
        .solve(&arm, &task, &[0.1, 0.2], &IkOptions::default())
        .unwrap();
    assert!(free.solver.is_some() && !free.within_limits);
    let n = free.residuals.len();
    let clamped = screwkin::ik::clamp_solution(&arm, free.clone(), &task.position, None).unwrap();
    assert_eq!(clamped.solver, free.solver);
    assert_eq!(clamped.limits, LimitHandling::ClampedAfter);
    assert_eq!(
        (clamped.clamped.to_vec(), clamped.residuals.len()),
        (vec![1], n + 1)
    );
    let inside = screwkin::ik::clamp_solution(&arm, clamped.clone(), &task.position, None);
    assert_eq!(inside.unwrap().residuals.len(), n + 1);
}

/// The task's tolerance holds on every path: a Newton answer that meets it within the limits
/// is reached (and converged) when the limits are respected too, and a closed form's exact
/// branch is not reached at a tolerance no float can meet.
#[test]
fn the_task_tolerance_is_kept_through_clamps_and_closed_forms() {
    let leg = robonova_right_leg::<NalgebraF64>();
    let g = leg.fk_space(&[0.1, 0.3, -0.7, 0.4, -0.1]).unwrap();
    let task = TaskF64::pose(&g, 1.0).with_tolerance(1e-5);
    for solver in [&Newton as &dyn IkSolver<NalgebraF64>, &Dls::default()] {
        let s = solver
            .solve(
                &leg,
                &task,
                &[0.05, 0.25, -0.6, 0.3, 0.0],
                &IkOptions::within_limits(),
            )
            .unwrap();
        assert!(
            s.solved() && s.status == IkStatus::Converged,
            "{}: {s:?}",
            solver.name()
        );
    }
    let impossible = TaskF64::pose(&g, 1.0).with_tolerance(1e-300);
    let s = FullLeg
        .solve(&leg, &impossible, &[0.0; 5], &IkOptions::default())
        .unwrap();
    assert!(!s.reached && s.status != IkStatus::Exact, "{s:?}");
    assert!(
        FullLeg
            .solve(&leg, &task, &[0.0; 5], &IkOptions::default())
            .unwrap()
            .reached
    );
}

/// A solve that creeps ends by the stall window, not by the iteration cap: damped least
/// squares on a two-link arm (links of 1) towards (2.5, 0, 0), beyond its reach of 2,
/// improves its error by less than a relative 1e-9 for 10 iterations before its 200th.
#[test]
fn a_creeping_solve_ends_by_the_stall_window() {
    let shoulder = JointF64::revolute("shoulder", [0.0, 0.0, 1.0], [0.0; 3], (-3.0, 3.0)).unwrap();
    let elbow = JointF64::revolute("elbow", [0.0, 0.0, 1.0], [1.0, 0.0, 0.0], (-3.0, 3.0)).unwrap();
    let home = SE3F64::from_translation([2.0, 0.0, 0.0]).unwrap();
    let arm = ChainF64::new(vec![shoulder, elbow], home).unwrap();
    let task = TaskF64::position([2.5, 0.0, 0.0]);
    let s = Method::Dls
        .solve(&arm, &task, &[0.3, 0.4], &IkOptions::default())
        .unwrap();
    assert_eq!(s.status, IkStatus::Stalled);
    assert!(s.iterations < 200, "{}", s.iterations);
    assert!((s.position_error - 0.5).abs() < 1e-6 && !s.reached);
}
