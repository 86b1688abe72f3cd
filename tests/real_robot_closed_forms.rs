//! The closed forms on real robots' URDFs (experiments/robots/, from pybullet_data): every
//! exact branch of [`srs_arm`] (the KUKA iiwa) and [`three_joint_leg`] (the Unitree A1's
//! front-right leg) reproduces the target by forward kinematics, the configuration the target
//! was drawn from is among the branches, and the solvers behind the IK interface answer
//! within the limits from the zero seed. Targets are drawn here with proptest's seeds, not the
//! benchmark's.

use proptest::prelude::*;
use screwkin::ik::closed_form::{six_joint_leg, srs_arm, three_joint_leg, SrsArm, ThreeJointLeg};
use screwkin::ik::restarts::{random_configuration, SplitMix64};
use screwkin::prelude::*;

fn robot(file: &str, base: &str, tip: &str) -> ChainF64 {
    let path = format!("{}/experiments/robots/{file}", env!("CARGO_MANIFEST_DIR"));
    ChainF64::from_urdf_file(path, base, tip).unwrap()
}

fn iiwa() -> ChainF64 {
    robot("kuka_iiwa.urdf", "lbr_iiwa_link_0", "lbr_iiwa_link_7")
}

fn a1_front_right() -> ChainF64 {
    robot("a1.urdf", "trunk", "FR_toe")
}

/// The largest difference between two poses: position (model units) and rotation (the
/// angle of `R_a^T R_b`, radians), by the chain's forward kinematics.
fn pose_gap(a: &SE3F64, b: &SE3F64) -> (f64, f64) {
    let dp = (a.translation() - b.translation()).norm();
    let dr = a.rotation().inverse().compose(b.rotation()).angle();
    (dp, dr)
}

/// Equal angles up to a whole number of turns.
fn same_angles(a: &[f64], b: &[f64], tol: f64) -> bool {
    a.iter().zip(b).all(|(x, y)| {
        let d = (x - y).rem_euclid(std::f64::consts::TAU);
        d.min(std::f64::consts::TAU - d) < tol
    })
}

/// `SrsArm` within the limits on a pose 3 m away (beyond any arm here), from zeros with the
/// third angle at `seed_3`.
fn solve_far(arm: &ChainF64, seed_3: f64) -> IkSolutionF64 {
    let far = SE3F64::from_translation([3.0, 0.0, 0.5]).unwrap();
    let mut seed = [0.0; 7];
    seed[2] = seed_3;
    SrsArm::default()
        .solve(
            arm,
            &TaskF64::pose(&far, 1.0),
            &seed,
            &IkOptions::within_limits(),
        )
        .unwrap()
}

/// Limits checked here, apart from the library: every angle within `[lower, upper]`.
fn inside(chain: &ChainF64, q: &[f64]) -> bool {
    chain
        .joints()
        .iter()
        .zip(q)
        .all(|(j, &x)| j.lower <= x && x <= j.upper)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    /// At the drawn configuration's third angle, every exact branch reaches the pose and the
    /// drawn configuration is one of them.
    #[test]
    fn every_exact_srs_branch_reproduces_the_pose(seed in any::<u64>()) {
        let arm = iiwa();
        let q = random_configuration(&arm, &mut SplitMix64::new(seed));
        let g = arm.fk_space(&q).unwrap();
        let branches = srs_arm(&arm, &g, q[2]).unwrap();
        prop_assert!(branches.iter().any(|(_, exact)| *exact));
        for (b, exact) in &branches {
            prop_assert!((b[2] - q[2]).abs() < 1e-12);
            let (dp, dr) = pose_gap(&arm.fk_space(b).unwrap(), &g);
            if *exact {
                prop_assert!(dp < 1e-9 && dr < 1e-9, "branch {b:?}: {dp:e} m, {dr:e} rad");
            }
        }
        prop_assert!(branches.iter().any(|(b, _)| same_angles(b, &q, 1e-6)),
            "the drawn {q:?} is not among {branches:?}");
    }

    /// Away from the drawn third angle the branches still reach the pose when exact (the
    /// self-motion), and any exact one is a different configuration of the same pose.
    #[test]
    fn srs_branches_at_another_angle_reach_the_pose(seed in any::<u64>(), shift in -0.3f64..0.3) {
        let arm = iiwa();
        let q = random_configuration(&arm, &mut SplitMix64::new(seed));
        let g = arm.fk_space(&q).unwrap();
        for (b, exact) in srs_arm(&arm, &g, q[2] + shift).unwrap() {
            let (dp, dr) = pose_gap(&arm.fk_space(&b).unwrap(), &g);
            prop_assert_eq!(exact, dp < 1e-6 && dr < 1e-6, "{:?}: {:e} m, {:e} rad", b, dp, dr);
        }
    }

    /// The sweep from the zero seed answers every drawn pose within the limits, confirmed
    /// here by forward kinematics and the limits.
    #[test]
    fn the_srs_sweep_solves_within_the_limits(seed in any::<u64>()) {
        let arm = iiwa();
        let q = random_configuration(&arm, &mut SplitMix64::new(seed));
        let g = arm.fk_space(&q).unwrap();
        let s = SrsArm::default()
            .solve(&arm, &TaskF64::pose(&g, 1.0), &[0.0; 7], &IkOptions::within_limits())
            .unwrap();
        let (dp, dr) = pose_gap(&arm.fk_space(&s.angles).unwrap(), &g);
        prop_assert!(dp < 1e-9 && dr < 1e-9 && inside(&arm, &s.angles), "{:?}", s.angles);
        prop_assert!(s.solved());
    }

    /// Near the limits, where the third angles with a branch within them can span less
    /// than the sweep's step: the arm's y-axis joints (1, 3, 5) drawn within 0.01 rad of a
    /// limit, the seed's third angle anywhere in its range. The refinement finds a
    /// solution within the limits (the drawn configuration is one).
    #[test]
    fn the_srs_sweep_solves_near_the_limits(
        seed in any::<u64>(),
        near in proptest::collection::vec((any::<bool>(), 0.0f64..0.01), 3),
        seed_3 in -2.9f64..2.9,
    ) {
        let arm = iiwa();
        let mut q = random_configuration(&arm, &mut SplitMix64::new(seed));
        for (&j, &(upper, d)) in [1usize, 3, 5].iter().zip(&near) {
            let joint = &arm.joints()[j];
            q[j] = if upper { joint.upper - d } else { joint.lower + d };
        }
        let g = arm.fk_space(&q).unwrap();
        let mut start = [0.0; 7];
        start[2] = seed_3;
        let s = SrsArm::default()
            .solve(&arm, &TaskF64::pose(&g, 1.0), &start, &IkOptions::within_limits())
            .unwrap();
        let (dp, dr) = pose_gap(&arm.fk_space(&s.angles).unwrap(), &g);
        prop_assert!(dp < 1e-9 && dr < 1e-9 && inside(&arm, &s.angles), "{:?} for {:?}", s.angles, q);
    }

    /// The quadruped leg: every exact branch reaches the foot position, the drawn
    /// configuration is among them, and with the pose asked for the solver returns a
    /// configuration that reaches the whole pose within the limits.
    #[test]
    fn every_exact_leg_branch_reaches_the_foot(seed in any::<u64>()) {
        let leg = a1_front_right();
        let q = random_configuration(&leg, &mut SplitMix64::new(seed));
        let g = leg.fk_space(&q).unwrap();
        let branches = three_joint_leg(&leg, g.translation(), None).unwrap();
        for (b, exact) in &branches {
            let dp = (leg.fk_space(b).unwrap().translation() - g.translation()).norm();
            prop_assert_eq!(*exact, dp < 1e-9, "{:?}: {:e} m", b, dp);
        }
        prop_assert!(branches.iter().any(|(b, _)| same_angles(b, &q, 1e-6)));
        // With the orientation asked for, a branch is exact exactly when it reaches the whole
        // pose: here only the drawn configuration (its hip angle and thigh-plus-calf angle
        // fix the foot's orientation).
        let posed = three_joint_leg(&leg, g.translation(), Some(g.rotation())).unwrap();
        for (b, exact) in &posed {
            let (dp, dr) = pose_gap(&leg.fk_space(b).unwrap(), &g);
            prop_assert_eq!(*exact, dp < 1e-9 && dr < 1e-9, "{:?}: {:e} m, {:e} rad", b, dp, dr);
        }
        prop_assert_eq!(posed.iter().filter(|(_, e)| *e).count(), 1);
        let s = ThreeJointLeg
            .solve(&leg, &TaskF64::pose(&g, 1.0), &[0.0; 3], &IkOptions::within_limits())
            .unwrap();
        let (dp, dr) = pose_gap(&leg.fk_space(&s.angles).unwrap(), &g);
        prop_assert!(dp < 1e-9 && dr < 1e-9 && inside(&leg, &s.angles), "{:?} for {:?}", s.angles, q);
        prop_assert!(s.solved());
    }
}

/// The A1's thigh ranges from -60 to 240 degrees: a branch beyond 180 degrees is reported
/// there, not a turn below (where it would be outside the limits).
#[test]
fn a_leg_branch_beyond_half_a_turn_is_turned_into_the_limits() {
    let leg = a1_front_right();
    let q = [0.1, 3.5, -1.2];
    let g = leg.fk_space(&q).unwrap();
    let branches = three_joint_leg(&leg, g.translation(), None).unwrap();
    assert!(
        branches.iter().any(|(b, _)| (b[1] - 3.5).abs() < 1e-9),
        "{branches:?}"
    );
}

/// Robots whose axes do not meet as the closed forms need are refused, with the reason.
#[test]
fn a_robot_without_the_geometry_is_refused() {
    let panda = robot("franka_panda.urdf", "panda_link0", "panda_link8");
    let g = panda.fk_space(&[0.0; 7]).unwrap();
    let e = srs_arm(&panda, &g, 0.0).unwrap_err();
    assert!(matches!(e, Error::AxesDoNotIntersect { .. }), "{e}");
    let xarm = robot("xarm6.urdf", "link_base", "link6");
    let g = xarm.fk_space(&[0.0; 6]).unwrap();
    assert!(six_joint_leg(&xarm, &g).is_err());
    let e = srs_arm(&a1_front_right(), &g, 0.0).unwrap_err();
    assert!(
        matches!(
            e,
            Error::WrongCount {
                expected: 7,
                got: 3,
                ..
            }
        ),
        "{e}"
    );
    let e = three_joint_leg(&iiwa(), g.translation(), None).unwrap_err();
    assert!(
        matches!(
            e,
            Error::WrongCount {
                expected: 3,
                got: 7,
                ..
            }
        ),
        "{e}"
    );
    let e = srs_arm(&iiwa(), &g, f64::NAN).unwrap_err();
    assert!(e.to_string().contains("third joint"), "{e}");
    let e = SrsArm { step: 0.0 }
        .solve(
            &iiwa(),
            &TaskF64::pose(&g, 1.0),
            &[0.0; 7],
            &IkOptions::default(),
        )
        .unwrap_err();
    assert!(e.to_string().contains("step"), "{e}");
    let e = SrsArm::default()
        .solve(
            &iiwa(),
            &TaskF64::position([0.1, 0.0, 0.5]),
            &[0.0; 7],
            &IkOptions::default(),
        )
        .unwrap_err();
    assert!(e.to_string().contains("pose task"), "{e}");
}

/// A pose no configuration within the limits reaches (beyond the arm's reach): the sweep
/// ends, and the answer says it did not reach.
#[test]
fn an_unreachable_pose_is_reported_as_not_reached() {
    let s = solve_far(&iiwa(), 0.0);
    assert!(!s.reached && !s.solved());
    assert!(s.angles.iter().all(|x| x.is_finite()));
    let leg = a1_front_right();
    let s = ThreeJointLeg
        .solve(
            &leg,
            &TaskF64::position([0.18, -0.13, -1.0]),
            &[0.0; 3],
            &IkOptions::within_limits(),
        )
        .unwrap();
    assert!(!s.reached && s.angles.iter().all(|x| x.is_finite()));
}

/// The doctest's arm of the iiwa's shape (shoulder z, y, z at 0.36 m, elbow y at 0.78 m,
/// wrist z, y, z at 1.18 m) with each joint's limits `limits(j)`.
fn srs_shaped(limits: impl Fn(usize) -> (f64, f64)) -> ChainF64 {
    let (zz, yy) = ([0.0, 0.0, 1.0], [0.0, 1.0, 0.0]);
    let joints = [
        (zz, 0.0),
        (yy, 0.36),
        (zz, 0.5),
        (yy, 0.78),
        (zz, 0.9),
        (yy, 1.18),
        (zz, 1.2),
    ]
    .iter()
    .enumerate()
    .map(|(j, &(axis, z))| {
        JointF64::revolute(&format!("a{j}"), axis, [0.0, 0.0, z], limits(j)).unwrap()
    })
    .collect();
    ChainF64::new(joints, SE3F64::from_translation([0.0, 0.0, 1.26]).unwrap()).unwrap()
}

/// Every joint but the third held within 0.02 rad of the drawn configuration, so that only
/// third angles near the drawn one have a branch within the limits.
///
/// - With a third joint ranging over 5.8 rad (under a turn) the sweep covers the whole range:
///   from a seed at 2.5 it finds the drawn -2.0, beyond half a turn.
/// - With a third joint ranging over 40 rad it sweeps one turn about the seed's angle: from 0.5
///   it finds a drawn -2.0 below and a drawn 2.0 above (each within half a turn, no other turn
///   of either in reach).
#[test]
fn the_sweep_reaches_far_third_angles_and_one_turn_of_a_wide_joint() {
    let solve = |q: [f64; 7], third: (f64, f64), seed_3: f64| {
        let arm = srs_shaped(|j| {
            if j == 2 {
                third
            } else {
                (q[j] - 0.02, q[j] + 0.02)
            }
        });
        let g = arm.fk_space(&q).unwrap();
        let mut seed = q;
        seed[2] = seed_3;
        let s = SrsArm::default()
            .solve(
                &arm,
                &TaskF64::pose(&g, 1.0),
                &seed,
                &IkOptions::within_limits(),
            )
            .unwrap();
        let (dp, dr) = pose_gap(&arm.fk_space(&s.angles).unwrap(), &g);
        assert!(
            dp < 1e-9 && dr < 1e-9 && inside(&arm, &s.angles),
            "{q:?} from {seed_3}: {:?}",
            s.angles
        );
        assert!(
            (s.angles[2] - q[2]).abs() < 0.2,
            "{q:?} from {seed_3}: {:?}",
            s.angles
        );
    };
    let low = [0.4, -0.7, -2.0, 1.2, -0.5, 0.9, 0.3];
    let high = [0.4, -0.7, 2.0, 1.2, -0.5, 0.9, 0.3];
    solve(low, (-2.9, 2.9), 2.5);
    solve(high, (-2.9, 2.9), -2.5);
    solve(low, (-20.0, 20.0), 0.5);
    solve(high, (-20.0, 20.0), 0.5);
}

/// Seeded at the drawn configuration, the sweep's first angle is the drawn third angle, and
/// of its exact branches within the limits the answer is the one nearest the seed: the
/// drawn configuration itself.
#[test]
fn the_branch_nearest_the_seed_is_the_answer() {
    let arm = iiwa();
    for seed in [3u64, 4, 5, 6] {
        let q = random_configuration(&arm, &mut SplitMix64::new(seed));
        let g = arm.fk_space(&q).unwrap();
        let s = SrsArm::default()
            .solve(
                &arm,
                &TaskF64::pose(&g, 1.0),
                &q,
                &IkOptions::within_limits(),
            )
            .unwrap();
        assert_eq!(s.iterations, 1);
        assert!(same_angles(&s.angles, &q, 1e-9), "{:?} for {q:?}", s.angles);
    }
}

/// An unreachable pose on an arm whose third joint ranges over 40 rad: the sweep covers one
/// turn about the seed's angle, 361 angles of a degree (no exact branch, so no refinement),
/// not the whole range (2292 angles).
#[test]
fn a_wide_third_joint_is_swept_over_one_turn() {
    let arm = srs_shaped(|j| if j == 2 { (-20.0, 20.0) } else { (-2.9, 2.9) });
    let s = solve_far(&arm, 0.0);
    assert!(!s.reached);
    assert_eq!(s.iterations, 361);
}

/// The review's pose: joints 1, 3 and 5 of the iiwa within 0.01 degrees of -120 or +120, where
/// the third angles with a branch inside the limits span less than the sweep's degree. The
/// coarse sweep finds none; the refinement around the angles nearest the limits finds one.
#[test]
fn the_refinement_finds_a_pose_between_the_sweeps_angles() {
    let arm = iiwa();
    let q: Vec<f64> = [-59.451, -119.992, 3.5, 119.993, 59.323, -119.991, 137.750]
        .iter()
        .map(|d: &f64| d.to_radians())
        .collect();
    let g = arm.fk_space(&q).unwrap();
    let task = TaskF64::pose(&g, 1.0);
    let s = SrsArm::default()
        .solve(&arm, &task, &[0.0; 7], &IkOptions::within_limits())
        .unwrap();
    let (dp, dr) = pose_gap(&arm.fk_space(&s.angles).unwrap(), &g);
    assert!(
        dp < 1e-9 && dr < 1e-9 && inside(&arm, &s.angles),
        "{:?}",
        s.angles
    );
    // More angles were tried than the coarse sweep's 341: the refinement ran.
    assert!(s.iterations > 341, "{}", s.iterations);
}

/// The closed forms' names and what they say of the limits (the command line and the
/// benchmark's rows use the names).
#[test]
fn the_closed_forms_are_named() {
    type B = NalgebraF64;
    assert_eq!(IkSolver::<B>::name(&SrsArm::default()), "srs-arm");
    assert_eq!(IkSolver::<B>::name(&ThreeJointLeg), "three-joint-leg");
    assert_eq!(
        IkSolver::<B>::limit_handling(&SrsArm::default()),
        LimitHandling::ClampedAfter
    );
    assert_eq!(
        IkSolver::<B>::limit_handling(&ThreeJointLeg),
        LimitHandling::ClampedAfter
    );
}

/// From a seed near the third joint's upper limit, the sweep tries only angles within the
/// range: of an unreachable pose, the start, 26 whole degrees up (to 2.5 + 26 deg = 2.954 of
/// 2.967) and 313 down (to 2.5 - 313 deg = -2.963), 340 angles, and no refinement (no
/// exact branch came near).
#[test]
fn the_sweep_tries_the_angles_within_the_range_once() {
    let s = solve_far(&iiwa(), 2.5);
    assert!(!s.reached);
    assert_eq!(s.iterations, 340);
}
