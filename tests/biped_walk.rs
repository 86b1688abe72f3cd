//! Two legs, re-rooting and the walking cycle (issue 14, items 2 and 3): forward kinematics
//! from the foot and from the waist give inverse poses; the swing foot from the support foot
//! equals the two legs composed through the waist; every frame of the walk within the limits,
//! on its planned path, the soles level and the waist upright.

use proptest::prelude::*;
use screwkin::lie::SE3;
use screwkin::prelude::*;
use screwkin::robonova::gait::{cycloid, plan, walk, GaitParameters};
use screwkin::robonova::model::{Biped, Side, HIP_SPACING_CM};

type B = Nalgebra<f64>;

fn within_limits(chain: &screwkin::chain::Chain<B>) -> impl Strategy<Value = Vec<f64>> {
    let ranges: Vec<_> = chain.joints().iter().map(|j| j.lower..=j.upper).collect();
    ranges
}

fn max_abs_diff(a: &SE3<B>, b: &SE3<B>) -> f64 {
    let (a, b) = (a.rows(), b.rows());
    (0..4)
        .flat_map(|i| (0..4).map(move |j| (i, j)))
        .map(|(i, j)| (a[i][j] - b[i][j]).abs())
        .fold(0.0, f64::max)
}

proptest! {
    #[test]
    fn reversed_leg_gives_the_inverse_pose(q in within_limits(&Biped::<B>::robonova().right), left in any::<bool>()) {
        let robot = Biped::<B>::robonova();
        let side = if left { Side::Left } else { Side::Right };
        let from_waist = robot.leg(side).fk_space(&q).unwrap();
        let rev: Vec<f64> = q.iter().rev().copied().collect();
        let from_foot = robot.waist_from_foot(side).unwrap().fk_space(&rev).unwrap();
        prop_assert!(max_abs_diff(&from_foot, &from_waist.inverse()) < 1e-12);
        prop_assert!(max_abs_diff(&from_foot.compose(&from_waist), &SE3::identity()) < 1e-12);
        // The reversed chain's Jacobian is a genuine chain's: its joints keep names and limits.
        let names: Vec<_> = robot.waist_from_foot(side).unwrap().joints().iter().map(|j| j.name.clone()).collect();
        let mut expected: Vec<_> = robot.leg(side).joints().iter().map(|j| j.name.clone()).collect();
        expected.reverse();
        prop_assert_eq!(names, expected);
    }

    #[test]
    fn swing_foot_from_support_foot_goes_through_the_waist(
        qs in within_limits(&Biped::<B>::robonova().right),
        qw in within_limits(&Biped::<B>::robonova().right),
        left in any::<bool>(),
    ) {
        let robot = Biped::<B>::robonova();
        let support = if left { Side::Left } else { Side::Right };
        let support_foot = robot.leg(support).fk_space(&qs).unwrap();
        let swing_foot = robot.leg(support.other()).fk_space(&qw).unwrap();
        let expected = support_foot.inverse().compose(&swing_foot);
        let q: Vec<f64> = qs.iter().rev().chain(&qw).copied().collect();
        let got = robot.swing_from_support(support).unwrap().fk_space(&q).unwrap();
        prop_assert!(max_abs_diff(&got, &expected) < 1e-12);
    }
}

#[test]
fn the_hips_are_apart_by_the_thesis_offset_and_the_legs_mirror() {
    let robot = Biped::<B>::robonova();
    let (right, left) = robot
        .feet(&[0.1, -0.2, -0.5, 0.4, 0.05, 0.1, -0.2, -0.5, 0.4, 0.05])
        .unwrap();
    let (r, l) = (right.translation(), left.translation());
    assert!((r.x + l.x).abs() < 1e-14 && (r.y - l.y).abs() < 1e-14 && (r.z - l.z).abs() < 1e-14);
    let hips = (
        robot.right.joints()[0].point.x,
        robot.left.joints()[0].point.x,
    );
    assert_eq!(hips.0 - hips.1, HIP_SPACING_CM);
    assert_eq!(HIP_SPACING_CM, 5.0);
    assert!(robot.feet(&[0.0; 9]).is_err());
}

#[test]
fn cycloid_starts_and_ends_at_rest() {
    assert_eq!(cycloid(0.0), 0.0);
    assert!((cycloid(1.0) - 1.0).abs() < 1e-15);
    assert!((cycloid(0.5) - 0.5).abs() < 1e-15);
    let h = 1e-6;
    assert!(cycloid(h) < 1e-12 && (1.0 - cycloid(1.0 - h)) < 1e-12);
}

#[test]
fn every_frame_of_the_default_walk_is_within_limits_on_its_path_and_level() {
    let robot = Biped::<B>::robonova();
    let p = GaitParameters::default();
    let frames = walk(&robot, &p).unwrap();
    assert_eq!(frames.len(), p.steps * p.frames_per_step + 1);
    for (n, f) in frames.iter().enumerate() {
        assert!(
            f.path_error_cm() < 1e-6,
            "frame {n}: path error {}",
            f.path_error_cm()
        );
        assert!(robot
            .right
            .limit_violations(&f.angles[..5])
            .unwrap()
            .is_empty());
        assert!(robot
            .left
            .limit_violations(&f.angles[5..])
            .unwrap()
            .is_empty());
        for g in [&f.right_foot, &f.left_foot, &f.waist] {
            assert!(g.rotation().angle() < 1e-9, "frame {n}: not level/upright");
        }
        // Independently of the re-rooted chains: the feet from the waist.
        let (r, l) = robot.feet(&f.angles).unwrap();
        assert!(max_abs_diff(&f.waist.compose(&r), &f.right_foot) < 1e-9);
        assert!(max_abs_diff(&f.waist.compose(&l), &f.left_foot) < 1e-9);
        // The support foot is on the ground, the swing foot not below it.
        let (support, swing) = match f.planned.support {
            Side::Right => (&f.right_foot, &f.left_foot),
            Side::Left => (&f.left_foot, &f.right_foot),
        };
        assert!(support.translation().z.abs() < 1e-9);
        assert!(swing.translation().z > -1e-9);
    }
    // The support alternates, right swinging first.
    assert_eq!(frames[0].planned.support, Side::Left);
    assert_eq!(frames[p.frames_per_step].planned.support, Side::Right);
    // The last frame: the last swing foot landed at steps * L ahead.
    let last = frames.last().unwrap();
    let y = p.steps as f64 * p.step_length_cm;
    let landed = if p.steps % 2 == 1 {
        &last.right_foot
    } else {
        &last.left_foot
    };
    assert!((landed.translation().y - y).abs() < 1e-9);
    assert!(landed.translation().z.abs() < 1e-9);
}

#[test]
fn the_swing_foot_reaches_the_step_height_mid_step() {
    let p = GaitParameters {
        frames_per_step: 4,
        ..GaitParameters::default()
    };
    let frames = plan(&p).unwrap();
    // Frame 2 of step 1 is tau = 0.5: the right foot at its highest, halfway.
    let mid = frames[2];
    assert_eq!(mid.support, Side::Left);
    assert!((mid.right_foot[2] - p.step_height_cm).abs() < 1e-12);
    assert!((mid.right_foot[1] - p.step_length_cm / 2.0).abs() < 1e-12);
    assert!(
        (mid.waist[0] + p.sway_cm).abs() < 1e-12,
        "sways towards the left (support) foot"
    );
}

#[test]
fn an_impossible_walk_is_an_error_naming_the_frame() {
    let robot = Biped::<B>::robonova();
    let too_long = GaitParameters {
        step_length_cm: 30.0,
        ..GaitParameters::default()
    };
    let e = walk(&robot, &too_long).unwrap_err().to_string();
    assert!(
        e.contains("frame") && e.contains("no exact solution within the joint limits"),
        "{e}"
    );
    for bad in [
        GaitParameters {
            steps: 0,
            ..GaitParameters::default()
        },
        GaitParameters {
            frames_per_step: 0,
            ..GaitParameters::default()
        },
        GaitParameters {
            step_height_cm: f64::NAN,
            ..GaitParameters::default()
        },
        GaitParameters {
            waist_height_cm: -1.0,
            ..GaitParameters::default()
        },
        GaitParameters {
            step_length_cm: 1e300,
            ..GaitParameters::default()
        },
        GaitParameters {
            steps: usize::MAX,
            ..GaitParameters::default()
        },
    ] {
        assert!(walk(&robot, &bad).is_err(), "{bad:?}");
    }
}
