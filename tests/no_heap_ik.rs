//! The IK entry points that do not touch the heap (`*_no_heap`) give what their heap-using
//! counterparts give, field for field and bit for bit, on random sagittal targets in reach,
//! out of reach and beyond the joint limits; and refuse what those refuse. (That they do
//! not allocate is `tests/no_alloc.rs`'s.)

use proptest::prelude::*;
use screwkin::chain::Chain;
use screwkin::ik::closed_form::choose_branch;
use screwkin::ik::{reach_tolerance, IkStatus, JointValues, MAX_STACK_JOINTS, STALL_WINDOW};
use screwkin::lie::{LieGroup, TangentVector};
use screwkin::prelude::*;
use screwkin::robonova::closed_form::{sagittal_two_joint, sagittal_two_joint_no_heap};
use screwkin::robonova::model::leg;
use screwkin::robonova::model::robonova_right_leg;
use screwkin::robonova::thesis_ik::{
    sagittal_two_joint_fixpoint, sagittal_two_joint_fixpoint_no_heap, two_joint_fixpoint,
    FixPointOptions, StopOn,
};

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

/// The branch rule as it was written before the stack-held branches (commit 3289c9c), with
/// `Iterator::min_by` and every comparison's forward kinematics recomputed: the reference
/// that `choose_branch` must still agree with. Returns the index chosen.
fn reference_choice(
    chain: &Chain<B>,
    target: [f64; 3],
    branches: &[(Vec<f64>, bool)],
) -> Option<usize> {
    let t = nalgebra::Vector3::from(target);
    let error = |q: &Vec<f64>| {
        chain
            .fk_space(q)
            .map(|g| (g.translation() - t).norm())
            .unwrap_or(f64::MAX)
    };
    let tolerance = reach_tolerance(t.norm());
    let compare = |a: f64, b: f64| {
        if a <= tolerance && b <= tolerance {
            std::cmp::Ordering::Equal
        } else {
            a.total_cmp(&b)
        }
    };
    let inside = |q: &Vec<f64>| chain.limit_violations(q).is_ok_and(|v| v.is_empty());
    let nearest = |it: &mut dyn Iterator<Item = (usize, &(Vec<f64>, bool))>| {
        it.min_by(|(_, a), (_, b)| (!a.1).cmp(&!b.1).then(compare(error(&a.0), error(&b.0))))
            .map(|(i, _)| i)
    };
    nearest(&mut branches.iter().enumerate().filter(|(_, (q, _))| inside(q)))
        .or_else(|| nearest(&mut branches.iter().enumerate()))
}

/// `choose_branch` picks the branch that [`reference_choice`] picks, and the same one when
/// the branches are held on the stack.
fn same_choice_as_the_reference(
    leg: &Chain<B>,
    target: [f64; 3],
    branches: &[(Vec<f64>, bool)],
) -> std::result::Result<(), TestCaseError> {
    let chosen = choose_branch(leg, target, branches)
        .map(|b| branches.iter().position(|x| std::ptr::eq(x, b)).unwrap());
    prop_assert_eq!(chosen, reference_choice(leg, target, branches));
    let stack = on_the_stack(branches);
    let held = choose_branch(leg, target, &stack)
        .map(|b| stack.iter().position(|x| std::ptr::eq(x, b)).unwrap());
    prop_assert_eq!(held, chosen);
    Ok(())
}

/// The same branches with their angles held in `JointValues`.
fn on_the_stack(branches: &[(Vec<f64>, bool)]) -> Vec<(JointValues<f64>, bool)> {
    branches
        .iter()
        .map(|(q, e)| {
            let mut v = JointValues::zeros(q.len()).unwrap();
            v.copy_from_slice(q);
            (v, *e)
        })
        .collect()
}

/// Made-up branch lists: 1 to 4 branches, each 5 angles (some outside the leg's limits) or,
/// now and then, a wrong number of them; exact or not; duplicates for ties.
fn branch_lists() -> impl Strategy<Value = Vec<(Vec<f64>, bool)>> {
    let angles = prop_oneof![
        8 => proptest::collection::vec(-2.5..2.5f64, 5),
        1 => proptest::collection::vec(-2.5..2.5f64, 4),
    ];
    proptest::collection::vec((angles, any::<bool>()), 1..4).prop_map(|mut list| {
        // A duplicate of the first, for ties between equal errors.
        let first = list[0].clone();
        list.push(first);
        list
    })
}

/// The quantity that `stop_on` compares with the tolerance after pass `i` (thesis 4.2.5),
/// computed from the returned passes alone.
fn stop_quantity(
    stop_on: StopOn,
    passes: &[screwkin::robonova::thesis_ik::TwoJointPass<B>],
    i: usize,
    home: &screwkin::lie::SE3<B>,
    target: [f64; 3],
) -> f64 {
    let previous = if i == 0 {
        home.rotation()
    } else {
        passes[i - 1].reached.rotation()
    };
    let reached = passes[i].reached.rotation();
    match stop_on {
        StopOn::OrientationChange => reached.minus(previous).norm(),
        StopOn::AngleChange if i == 0 => f64::INFINITY,
        StopOn::AngleChange => (passes[i].theta_a - passes[i - 1].theta_a)
            .abs()
            .max((passes[i].theta_b - passes[i - 1].theta_b).abs()),
        StopOn::MatrixChange => reached.max_abs_diff(previous),
        StopOn::PositionError => distance(&passes[i].reached, target),
    }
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
        prop_assert_eq!(s.within_limits, leg.within_limits(q).unwrap());
        prop_assert_eq!(&s.limit_violations, &leg.limit_violations(q).unwrap());
        prop_assert_eq!(s.limits, LimitHandling::Ignored);
        // Reached: exact. Not reached: least squares when the branch says so, and missed
        // when the branch claims exactness (IkStatus::judged).
        let expected = match (s.reached, *exact) {
            (true, _) => IkStatus::Exact,
            (false, true) => IkStatus::Missed,
            (false, false) => IkStatus::LeastSquares,
        };
        prop_assert_eq!(s.status, expected);
    }

    #[test]
    fn the_fixpoint_on_the_stack_is_the_fixpoint(target in targets(), cap in 1usize..60) {
        let leg = robonova_right_leg::<B>();
        for options in [FixPointOptions::default(), FixPointOptions { max_iterations: cap, ..FixPointOptions::default() }] {
            let s = sagittal_two_joint_fixpoint_no_heap(&leg, target, options).unwrap();
            let h = sagittal_two_joint_fixpoint(&leg, target, options, Limits::Ignore).unwrap();
            prop_assert_eq!(s.angles.as_slice(), h.angles.as_slice());
            prop_assert_eq!(&s.end_effector, &h.end_effector);
            prop_assert_eq!(&s.end_effector, &leg.fk_space(&s.angles).unwrap());
            prop_assert_eq!(s.position_error, h.position_error);
            prop_assert_eq!(s.position_error, distance(&s.end_effector, target));
            prop_assert_eq!(s.reached, h.reached);
            prop_assert_eq!(s.status, h.status);
            prop_assert_eq!(s.iterations, h.iterations);
            prop_assert_eq!(s.within_limits, h.within_limits);
            prop_assert_eq!(&s.limit_violations, &h.limit_violations);
            prop_assert_eq!(s.iterations, h.residuals.len());
            prop_assert!(s.iterations <= options.max_iterations);
        }
    }

    #[test]
    fn the_branch_rule_is_the_rule_it_was(branches in branch_lists(), target in prop_oneof![
        4 => targets(),
        1 => Just([2.5, 0.0, 1e12]),
        1 => Just([f64::NAN, 0.0, -17.0]),
    ]) {
        same_choice_as_the_reference(&robonova_right_leg::<B>(), target, &branches)?;
    }

    /// The same rule on targets that branches reach: the target is the foot of one branch,
    /// moved by nothing, by less than, about, or more than the reach tolerance, and a copy
    /// of that branch nudged by a hair (its foot within the tolerance of the other's, at
    /// another distance from the target) goes first in the list, so that two different
    /// errors both reach, or one, or none. The rule keeps the first of the reaching ones;
    /// its shortcut (a best that reaches is not compared again) must give the reference's
    /// choice.
    #[test]
    fn the_branch_rule_is_the_rule_it_was_on_targets_that_branches_reach(
        mut branches in branch_lists(),
        pick in any::<proptest::sample::Index>(),
        joint in 0usize..5,
        nudge in prop_oneof![Just(0.0), 1e-13..1e-10f64, -1e-10..-1e-13f64],
        offset in prop_oneof![Just(0.0), 1e-12..1e-9f64, 1e-9..1e-6f64, 1e-3..1.0f64],
        direction in proptest::collection::vec(-1.0..1.0f64, 3),
    ) {
        let leg = robonova_right_leg::<B>();
        let chosen_one = pick.get(&branches).clone();
        let mut nudged = chosen_one.clone();
        if let Some(x) = nudged.0.get_mut(joint) {
            *x += nudge;
        }
        branches.insert(0, nudged);
        let Ok(foot) = leg.fk_space(&chosen_one.0) else {
            return Ok(());
        };
        let foot = foot.translation();
        let target = [
            foot[0] + offset * direction[0],
            foot[1] + offset * direction[1],
            foot[2] + offset * direction[2],
        ];
        same_choice_as_the_reference(&leg, target, &branches)?;
    }

    /// Every stopping rule ends where the passes say it should: the first pass whose
    /// quantity is within the tolerance (converged or least squares), or none of them
    /// (stalled, after more than `STALL_WINDOW` passes, or at the cap after exactly
    /// `max_iterations` passes), the stall where the documented rule puts it; and the
    /// no-heap entry point ends the same way.
    #[test]
    fn every_stopping_rule_stops_at_the_first_pass_within_its_tolerance(
        target in targets(),
        tolerance in prop_oneof![Just(1e-12), Just(1e-6), Just(1e-3)],
        cap in 1usize..40,
    ) {
        let leg = robonova_right_leg::<B>();
        let t = nalgebra::Vector3::from(target);
        let foot = *leg.home().translation();
        for stop_on in [StopOn::OrientationChange, StopOn::AngleChange, StopOn::MatrixChange, StopOn::PositionError] {
            let options = FixPointOptions { tolerance, max_iterations: cap, stop_on };
            let (passes, status) = two_joint_fixpoint(&leg, leg::HIP_PITCH, leg::KNEE, leg.home(), &foot, &t, options).unwrap();
            let q: Vec<f64> = (0..passes.len()).map(|i| stop_quantity(stop_on, &passes, i, leg.home(), target)).collect();
            let last = passes.len() - 1;
            prop_assert!(q[..last].iter().all(|x| *x > tolerance), "{stop_on:?}: an earlier pass was within {tolerance}: {q:?}");
            match status {
                IkStatus::Converged | IkStatus::LeastSquares => prop_assert!(q[last] <= tolerance),
                IkStatus::MaxIterations => prop_assert!(q[last] > tolerance && passes.len() == cap),
                // A stall is seen after STALL_WINDOW passes without improvement, at the
                // cap's pass at the latest.
                IkStatus::Stalled => prop_assert!(q[last] > tolerance && passes.len() > STALL_WINDOW && passes.len() <= cap),
                other => prop_assert!(false, "unexpected status {other:?}"),
            }
            // The stall rule as documented: the error, above the reach tolerance, has not
            // improved on its best for STALL_WINDOW passes (checked after the stopping rule).
            let reach = reach_tolerance(t.norm());
            let (mut best, mut since, mut stall_at) = (f64::INFINITY, 0usize, None);
            for (i, p) in passes.iter().enumerate() {
                if q[i] <= tolerance {
                    break;
                }
                let e = distance(&p.reached, target);
                if e < best {
                    (best, since) = (e, 0);
                } else {
                    since += 1;
                    if since >= STALL_WINDOW && e > reach {
                        stall_at = Some(i);
                        break;
                    }
                }
            }
            prop_assert_eq!(status == IkStatus::Stalled, stall_at == Some(last), "{:?} {:?} {:?}", stop_on, status, stall_at);
            let s = sagittal_two_joint_fixpoint_no_heap(&leg, target, options).unwrap();
            prop_assert_eq!(s.iterations, passes.len());
            prop_assert_eq!(s.angles[leg::HIP_PITCH], passes[last].theta_a);
            prop_assert_eq!(s.angles[leg::KNEE], passes[last].theta_b);
        }
    }

    #[test]
    fn within_limits_is_no_limit_violation(q in proptest::collection::vec(-3.5..3.5f64, 5)) {
        let leg = robonova_right_leg::<B>();
        prop_assert_eq!(leg.within_limits(&q).unwrap(), leg.limit_violations(&q).unwrap().is_empty());
    }
}

/// A target 1e-10 cm off the leg's plane: its subproblems flag least squares (the axial gap is
/// above their 1000-eps tolerance), yet forward kinematics reaches it within the reach
/// tolerance, so the answers say exact (the closed form) and converged (the fix-point), as
/// the heap-using entry points do.
#[test]
fn a_flagged_answer_that_reaches_is_exact_or_converged() {
    let leg = robonova_right_leg::<B>();
    let target = [2.5 + 1e-10, 6.0, -17.0];
    let branches = sagittal_two_joint(&leg, target).unwrap();
    assert!(branches.iter().all(|(_, exact)| !exact), "{branches:?}");
    let s = sagittal_two_joint_no_heap(&leg, target).unwrap();
    assert!(s.reached && s.position_error > 0.0);
    assert_eq!(s.status, IkStatus::Exact);
    let o = FixPointOptions::default();
    let f = sagittal_two_joint_fixpoint_no_heap(&leg, target, o).unwrap();
    let h = sagittal_two_joint_fixpoint(&leg, target, o, Limits::Ignore).unwrap();
    let foot = *leg.home().translation();
    let t = nalgebra::Vector3::from(target);
    let (passes, raw) =
        two_joint_fixpoint(&leg, leg::HIP_PITCH, leg::KNEE, leg.home(), &foot, &t, o).unwrap();
    assert!(passes.last().unwrap().is_least_squares);
    assert_eq!(raw, IkStatus::LeastSquares);
    assert!(f.reached && f.iterations > 1);
    assert_eq!(
        (f.status, h.status),
        (IkStatus::Converged, IkStatus::Converged)
    );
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
    let stack = on_the_stack(&branches);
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
            sagittal_two_joint_fixpoint(&leg, target, o, Limits::Ignore)
                .unwrap_err()
                .to_string()
        );
    }
    for tolerance in [f64::NAN, f64::INFINITY, -1e-12] {
        let bad = FixPointOptions {
            tolerance,
            ..FixPointOptions::default()
        };
        assert!(sagittal_two_joint_fixpoint_no_heap(&leg, [2.5, 0.0, -17.0], bad).is_err());
        assert!(sagittal_two_joint_fixpoint(&leg, [2.5, 0.0, -17.0], bad, Limits::Ignore).is_err());
    }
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

/// A value exactly at a joint's limit is within it, one ulp beyond is not: as
/// `limit_violations` says.
#[test]
fn a_value_at_a_limit_is_within_it() {
    let leg = robonova_right_leg::<B>();
    for (j, joint) in leg.joints().iter().enumerate() {
        for (at, beyond) in [
            (joint.lower, joint.lower.next_down()),
            (joint.upper, joint.upper.next_up()),
        ] {
            let mut q = vec![0.0; 5];
            q[j] = at;
            assert!(leg.within_limits(&q).unwrap(), "joint {j} at {at}");
            assert!(leg.limit_violations(&q).unwrap().is_empty());
            q[j] = beyond;
            assert!(!leg.within_limits(&q).unwrap(), "joint {j} at {beyond}");
            assert_eq!(leg.limit_violations(&q).unwrap(), vec![j]);
        }
    }
    assert!(leg.within_limits(&[0.0; 4]).is_err());
}

/// `JointValues` holds up to `MAX_STACK_JOINTS` values, and writes through its mutable slice
/// are what it then reads.
#[test]
fn joint_values_hold_up_to_the_stack_limit() {
    let mut q = JointValues::<f64>::zeros(MAX_STACK_JOINTS).unwrap();
    assert_eq!(q.len(), MAX_STACK_JOINTS);
    assert!(JointValues::<f64>::zeros(MAX_STACK_JOINTS + 1).is_err());
    q.as_mut_slice()[MAX_STACK_JOINTS - 1] = 2.5;
    q.as_mut_slice()[0] = -1.0;
    assert_eq!(q.as_slice()[MAX_STACK_JOINTS - 1], 2.5);
    assert_eq!(q[0], -1.0);
    assert_eq!(q.as_ref().iter().sum::<f64>(), 1.5);
    assert_eq!(
        JointValues::<f64>::zeros(0).unwrap().as_slice(),
        &[] as &[f64]
    );
}

/// Clamping re-evaluates the answer at the clamped angles: the pose, the errors, the verdict
/// and the status are those of forward kinematics there, not the method's.
#[test]
fn clamping_judges_the_clamped_angles() {
    let leg = robonova_right_leg::<B>();
    let target = [2.5, 6.0, -17.0];
    let s = sagittal_two_joint_fixpoint(&leg, target, FixPointOptions::default(), Limits::Ignore)
        .unwrap();
    assert!(s.reached);
    // The knee pushed beyond its upper limit.
    let mut pushed = s.clone();
    pushed.angles[leg::KNEE] = leg.joints()[leg::KNEE].upper + 0.5;
    let t = nalgebra::Vector3::from(target);
    let c = screwkin::ik::clamp_solution(&leg, pushed, &t, None).unwrap();
    assert_eq!(c.angles[leg::KNEE], leg.joints()[leg::KNEE].upper);
    assert_eq!(c.clamped, vec![leg::KNEE]);
    assert_eq!(c.end_effector, leg.fk_space(&c.angles).unwrap());
    assert_eq!(c.position_error, distance(&c.end_effector, target));
    let tol = reach_tolerance(t.norm());
    assert_eq!(c.reached, c.position_error <= tol);
    if !c.reached {
        assert_eq!(c.status, IkStatus::Clamped);
    }
    assert_ne!(c.end_effector, s.end_effector);
    // Asked for an orientation, the orientation error is that of the clamped pose.
    let sole = leg.home().rotation().clone();
    let mut pushed = s.clone();
    pushed.angles[leg::KNEE] = leg.joints()[leg::KNEE].upper + 0.5;
    let c = screwkin::ik::clamp_solution(&leg, pushed, &t, Some(&sole)).unwrap();
    let o = sole.inverse().compose(c.end_effector.rotation()).angle();
    assert_eq!(c.orientation_error, Some(o));
}

/// The stack-held closed form does not compute the second branch when the first is exact,
/// inside the limits and reaches the target (the rule picks it whatever the second); its
/// answer is the rule's on targets of each kind: such a first branch (kind 0); a first branch
/// outside the limits (kind 1: a target out of reach, whose one branch, the straightened leg,
/// is beyond the knee's limit, and on the leg with its knee's range moved, the second branch
/// inside and chosen, since the leg's own first branch, knee bent back, is the one inside);
/// and a first branch inside the limits that is not exact (kind 2: a target off the leg's
/// plane, PK1 least squares).
#[test]
fn the_closed_form_on_the_stack_is_the_rule_s_choice_on_each_path() {
    let leg = robonova_right_leg::<B>();
    let mut joints = leg.joints().to_vec();
    (joints[2].lower, joints[2].upper) = (-0.3, 2.5);
    let knee_forward = Chain::new(joints, leg.home().clone()).unwrap();
    let (mut kinds, mut second_chosen) = ([0usize; 3], 0);
    let cases = [
        (&leg, [2.5, 6.0, -17.0]),
        (&leg, [2.5, 3.0, -16.0]),
        (&leg, [2.5, -3.0, -16.0]),
        (&leg, [2.5, 0.5, -12.0]),
        (&leg, [2.5, 60.0, -17.0]),
        (&leg, [4.0, 2.0, -15.0]),
        (&knee_forward, [2.5, 3.0, -16.0]),
        (&knee_forward, [2.5, -3.0, -16.0]),
    ];
    for (chain, target) in cases {
        let branches = sagittal_two_joint(chain, target).unwrap();
        let (q0, exact0) = &branches[0];
        let g0 = chain.fk_space(q0).unwrap();
        let tol = reach_tolerance(nalgebra::Vector3::from(target).norm());
        let kind = if !chain.within_limits(q0).unwrap() {
            1
        } else if *exact0 && distance(&g0, target) <= tol {
            0
        } else {
            2
        };
        kinds[kind] += 1;
        let s = sagittal_two_joint_no_heap(chain, target).unwrap();
        let (q, _) = choose_branch(chain, target, &branches).unwrap();
        assert_eq!(s.angles.as_slice(), q.as_slice(), "{target:?}");
        assert_eq!(&s.end_effector, &chain.fk_space(q).unwrap());
        if kind == 1 && branches.len() == 2 && chain.within_limits(&branches[1].0).unwrap() {
            assert_eq!(
                q, &branches[1].0,
                "{target:?}: the second, inside the limits"
            );
            second_chosen += 1;
        }
    }
    // Each kind, and the second branch chosen for the first's limits.
    assert!(
        kinds.iter().all(|&n| n > 0) && second_chosen == 2,
        "{kinds:?}"
    );
}
