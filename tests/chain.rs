//! Serial chains: forward kinematics and Jacobians against Modern Robotics' FKinSpace,
//! FKinBody, JacobianSpace and JacobianBody (committed vectors), against central
//! differences, the axis points, the limits, the mirrored leg, and the thesis's matrices.

use nalgebra::Vector3;
use proptest::prelude::*;
use screwkin::chain::{Chain, Joint};
use screwkin::prelude::*;
use screwkin::robonova::model::{robonova_left_leg, robonova_leg, robonova_right_leg, Side};
use serde_json::Value;

type B = Nalgebra<f64>;

fn num(v: &Value) -> f64 {
    v.as_f64().expect("a number")
}

fn vec3(v: &Value) -> [f64; 3] {
    let a = v.as_array().unwrap();
    [num(&a[0]), num(&a[1]), num(&a[2])]
}

fn rows(v: &Value) -> Vec<Vec<f64>> {
    v.as_array()
        .unwrap()
        .iter()
        .map(|r| r.as_array().unwrap().iter().map(num).collect())
        .collect()
}

fn chain_from(c: &Value) -> Chain<B> {
    let joints = c["joints"]
        .as_array()
        .unwrap()
        .iter()
        .enumerate()
        .map(|(i, j)| {
            let name = format!("joint {}", i + 1);
            let (axis, point) = (vec3(&j["axis"]), vec3(&j["point"]));
            let limits = (-1e3, 1e3);
            match j["kind"].as_str().unwrap() {
                "revolute" => Joint::revolute(&name, axis, point, limits).unwrap(),
                _ => Joint::prismatic(&name, axis, point, limits).unwrap(),
            }
        })
        .collect();
    let h = rows(&c["home"]);
    let home = SE3::from_matrix(std::array::from_fn(|i| std::array::from_fn(|j| h[i][j]))).unwrap();
    Chain::new(joints, home).unwrap()
}

fn max_diff_pose(g: &SE3<B>, m: &[Vec<f64>]) -> f64 {
    let r = g.rows();
    (0..4)
        .flat_map(|i| (0..4).map(move |j| (i, j)))
        .fold(0.0f64, |d, (i, j)| d.max((r[i][j] - m[i][j]).abs()))
}

/// A Jacobian (columns of [v; w] twists) against a 6 x n matrix in Modern Robotics' [w; v].
fn max_diff_jacobian(j: &[Twist<B>], m: &[Vec<f64>]) -> f64 {
    let mut d = 0.0f64;
    for (col, t) in j.iter().enumerate() {
        let wv = t.to_wv_array();
        for row in 0..6 {
            d = d.max((wv[row] - m[row][col]).abs());
        }
    }
    d
}

#[test]
fn forward_kinematics_and_jacobians_match_modern_robotics() {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/proofs/reference/chain_vectors.json"
    ))
    .unwrap();
    let data: Value = serde_json::from_str(&text).unwrap();
    let mut worst = [0.0f64; 4];
    let mut configs = 0;
    for c in data["chains"].as_array().unwrap() {
        let chain = chain_from(c);
        for cfg in c["configs"].as_array().unwrap() {
            let q: Vec<f64> = cfg["theta"].as_array().unwrap().iter().map(num).collect();
            worst[0] = worst[0].max(max_diff_pose(
                &chain.fk_space(&q).unwrap(),
                &rows(&cfg["fk_space"]),
            ));
            worst[1] = worst[1].max(max_diff_pose(
                &chain.fk_body(&q).unwrap(),
                &rows(&cfg["fk_body"]),
            ));
            worst[2] = worst[2].max(max_diff_jacobian(
                &chain.space_jacobian(&q).unwrap(),
                &rows(&cfg["jacobian_space_wv"]),
            ));
            worst[3] = worst[3].max(max_diff_jacobian(
                &chain.body_jacobian(&q).unwrap(),
                &rows(&cfg["jacobian_body_wv"]),
            ));
            configs += 1;
        }
    }
    assert!(configs >= 150, "{configs} configurations");
    eprintln!("{configs} configurations; worst differences FKinSpace, FKinBody, JacobianSpace, JacobianBody: {worst:?}");
    for (name, w) in ["FKinSpace", "FKinBody", "JacobianSpace", "JacobianBody"]
        .iter()
        .zip(worst)
    {
        assert!(w <= 1e-10, "{name}: worst difference {w:e}");
    }
}

fn leg_angles() -> impl Strategy<Value = Vec<f64>> {
    proptest::collection::vec(-3.0..3.0f64, 5)
}

fn central_difference(chain: &Chain<B>, q: &[f64], i: usize, spatial: bool) -> Twist<B> {
    let h = 1e-5;
    let g = chain.fk_space(q).unwrap();
    let at = |s: f64| {
        let mut x = q.to_vec();
        x[i] += s;
        let gi = chain.fk_space(&x).unwrap();
        if spatial {
            gi.compose(&g.inverse()).log()
        } else {
            g.inverse().compose(&gi).log()
        }
    };
    at(h).sub(&at(-h)).scale(0.5 / h)
}

proptest! {
    #[test]
    fn jacobians_match_central_differences(q in leg_angles()) {
        let leg = robonova_right_leg::<B>();
        let js = leg.space_jacobian(&q).unwrap();
        let jb = leg.body_jacobian(&q).unwrap();
        for i in 0..5 {
            prop_assert!(js[i].max_abs_diff(&central_difference(&leg, &q, i, true)) < 1e-7);
            prop_assert!(jb[i].max_abs_diff(&central_difference(&leg, &q, i, false)) < 1e-7);
        }
    }

    #[test]
    fn body_jacobian_is_the_adjoint_of_the_spatial_one(q in leg_angles()) {
        let leg = robonova_right_leg::<B>();
        let g = leg.fk_space(&q).unwrap();
        let ad = g.inverse().adjoint();
        let (js, jb) = (leg.space_jacobian(&q).unwrap(), leg.body_jacobian(&q).unwrap());
        for i in 0..5 {
            prop_assert!(ad.apply(&js[i]).max_abs_diff(&jb[i]) < 1e-12);
        }
        prop_assert!(leg.fk_body(&q).unwrap().max_abs_diff(&g) < 1e-12);
    }

    #[test]
    fn each_axis_point_is_not_moved_by_its_own_joint_and_lies_on_its_moved_axis(q in leg_angles(), i in 0usize..5, extra in -2.0..2.0f64) {
        let leg = robonova_right_leg::<B>();
        let points = leg.axis_points(&q).unwrap();
        let mut q2 = q.clone();
        q2[i] += extra;
        let points2 = leg.axis_points(&q2).unwrap();
        // Joint i moves the points of the joints after it, never its own or earlier ones.
        for j in 0..=i {
            prop_assert!((points[j] - points2[j]).norm() < 1e-12);
        }
        // The spatial Jacobian's column is the revolute twist about the moved axis through
        // the moved point: v = -w x r.
        let js = leg.space_jacobian(&q).unwrap();
        for j in 0..5 {
            prop_assert!((js[j].v + js[j].w.cross(&points[j])).norm() < 1e-12);
        }
    }

    #[test]
    fn the_left_leg_is_the_mirrored_right_leg(q in leg_angles()) {
        let mirror = |g: &SE3<B>| {
            let r = g.rows();
            let s = |i: usize| if i == 0 { -1.0 } else { 1.0 };
            let m: [[f64; 4]; 4] = std::array::from_fn(|i| std::array::from_fn(|j| s(i) * r[i][j] * s(j)));
            SE3::<B>::from_matrix(m).unwrap()
        };
        let right = robonova_right_leg::<B>().fk_space(&q).unwrap();
        let left = robonova_left_leg::<B>().fk_space(&q).unwrap();
        prop_assert!(left.max_abs_diff(&mirror(&right)) < 1e-12);
        let rp = robonova_right_leg::<B>().axis_points(&q).unwrap();
        let lp = robonova_left_leg::<B>().axis_points(&q).unwrap();
        for (r, l) in rp.iter().zip(&lp) {
            prop_assert!((l - Vector3::new(-r.x, r.y, r.z)).norm() < 1e-12);
        }
    }
}

fn fk_deg(angles_deg: [f64; 5]) -> [[f64; 4]; 4] {
    robonova_right_leg::<B>()
        .fk_space(&angles_deg.map(f64::to_radians))
        .unwrap()
        .rows()
}

fn assert_printed(ours: [[f64; 4]; 4], printed: [[f64; 4]; 4], eq: &str) {
    // The thesis prints four decimals: agreement within half a unit of the last one.
    for i in 0..4 {
        for j in 0..4 {
            assert!(
                (ours[i][j] - printed[i][j]).abs() <= 0.5e-4,
                "eq. {eq} entry ({i},{j}): ours {} printed {}",
                ours[i][j],
                printed[i][j]
            );
        }
    }
}

#[test]
#[allow(clippy::approx_constant)] // 0.7071 is the thesis's printed value, kept as printed
fn thesis_matrices_33_34_57_58() {
    let leg = robonova_right_leg::<B>();
    // [33]: the hip-roll exponential at -90 deg.
    let e = leg.joints()[0].twist.exp((-90.0f64).to_radians()).rows();
    assert_printed(
        e,
        [
            [0.0, 0.0, -1.0, 2.5],
            [0.0, 1.0, 0.0, 0.0],
            [1.0, 0.0, 0.0, -2.5],
            [0.0, 0.0, 0.0, 1.0],
        ],
        "[33]",
    );
    // [34]: the foot after the hip roll alone.
    assert_printed(
        fk_deg([-90.0, 0.0, 0.0, 0.0, 0.0]),
        [
            [0.0, 0.0, -1.0, 21.5],
            [0.0, 1.0, 0.0, 0.0],
            [1.0, 0.0, 0.0, 0.0],
            [0.0, 0.0, 0.0, 1.0],
        ],
        "[34]",
    );
    // [57]: hip roll -90, ankle roll +90: the sole level again.
    assert_printed(
        fk_deg([-90.0, 0.0, 0.0, 0.0, 90.0]),
        [
            [1.0, 0.0, 0.0, 21.5],
            [0.0, 1.0, 0.0, 0.0],
            [0.0, 0.0, 1.0, 0.0],
            [0.0, 0.0, 0.0, 1.0],
        ],
        "[57]",
    );
    // [58]: the ankle roll clamped to its 45 deg limit.
    assert_printed(
        fk_deg([-90.0, 0.0, 0.0, 0.0, 45.0]),
        [
            [0.7071, 0.0, -0.7071, 21.5],
            [0.0, 1.0, 0.0, 0.0],
            [0.7071, 0.0, 0.7071, 0.0],
            [0.0, 0.0, 0.0, 1.0],
        ],
        "[58]",
    );
}

#[test]
fn limits_wrong_counts_and_names() {
    let leg = robonova_right_leg::<B>();
    assert!(leg.check_limits(&[0.0; 5]).is_ok());
    let q = [0.0, 0.0, 0.0, 0.0, 90f64.to_radians()];
    match leg.check_limits(&q).unwrap_err() {
        Error::JointLimit {
            joint,
            name,
            value,
            lower,
            upper,
            unit,
        } => {
            assert_eq!((joint, name.as_str(), unit), (4, "ankle roll", "deg"));
            assert!((value - 90.0).abs() < 1e-12);
            assert!((lower + 15.0).abs() < 1e-12 && (upper - 45.0).abs() < 1e-12);
        }
        other => panic!("expected JointLimit, got {other:?}"),
    }
    assert_eq!(
        leg.limit_violations(&[-2.0, 0.0, 0.0, 0.0, 1.0]).unwrap(),
        vec![0, 4]
    );
    let e = leg.fk_space(&[0.0; 4]).unwrap_err();
    assert_eq!(
        e,
        Error::WrongCount {
            what: "joint values",
            expected: 5,
            got: 4
        }
    );
    assert!(matches!(
        leg.fk_space(&[0.0, f64::NAN, 0.0, 0.0, 0.0]),
        Err(Error::NonFinite { .. })
    ));
    assert!(matches!(
        "middle".parse::<Side>(),
        Err(Error::UnknownName { .. })
    ));
    let left: Side = "left".parse().unwrap();
    assert_eq!(robonova_leg::<B>(left), robonova_left_leg::<B>());
    // Limits out of order or not finite are refused by the joint's constructors, and by the
    // chain when they are set on the joint's fields afterwards.
    for limits in [(1.0, -1.0), (f64::NAN, 1.0), (-1.0, f64::INFINITY)] {
        let r = Joint::<B>::revolute("j", [0.0, 0.0, 1.0], [0.0; 3], limits);
        assert!(matches!(r, Err(Error::OutOfRange { .. })), "{limits:?}");
        let p = Joint::<B>::prismatic("j", [0.0, 0.0, 1.0], [0.0; 3], limits);
        assert!(matches!(p, Err(Error::OutOfRange { .. })), "{limits:?}");
    }
    let mut bad = Joint::<B>::revolute("j", [0.0, 0.0, 1.0], [0.0; 3], (-1.0, 1.0)).unwrap();
    bad.lower = 2.0;
    assert!(matches!(
        Chain::new(vec![bad], SE3::identity()),
        Err(Error::InvalidLimits { joint: 0, .. })
    ));
    let joint_names: Vec<&str> = leg.joints().iter().map(|j| j.name.as_str()).collect();
    assert_eq!(
        joint_names,
        ["hip roll", "hip pitch", "knee", "ankle pitch", "ankle roll"]
    );
}

/// The thesis's legs are built without the input checks (so that any scalar can hold them);
/// the checks accept them in f64 and f32, unchanged.
#[test]
fn the_checked_constructor_accepts_the_built_in_legs() {
    use screwkin::robonova::model::{robonova_left_leg, robonova_right_leg};
    for leg in [
        robonova_right_leg::<Nalgebra<f64>>(),
        robonova_left_leg::<Nalgebra<f64>>(),
    ] {
        let checked = Chain::new(leg.joints().to_vec(), leg.home().clone()).unwrap();
        assert_eq!(checked, leg);
    }
    let leg = robonova_right_leg::<Nalgebra<f32>>();
    assert!(Chain::new(leg.joints().to_vec(), leg.home().clone()).is_ok());
}

/// A value exactly at a limit is within it; one ulp beyond is a violation (both ends).
#[test]
fn a_value_at_a_limit_is_within_it() {
    let leg = robonova_right_leg::<B>();
    let (lo, hi) = (leg.joints()[2].lower, leg.joints()[2].upper);
    let at = |x: f64| {
        let mut q = vec![0.0; 5];
        q[2] = x;
        leg.limit_violations(&q).unwrap()
    };
    assert!(at(lo).is_empty() && at(hi).is_empty());
    assert_eq!(at(lo.next_down()), vec![2]);
    assert_eq!(at(hi.next_up()), vec![2]);
}

/// The re-based chain's limits are the old ones shifted by `-q0`, and its joint values are
/// increments from `q0`.
#[test]
fn the_rebased_chain_shifts_the_limits_by_the_configuration() {
    let leg = robonova_right_leg::<B>();
    let q0 = [0.1, -0.3, -0.5, 0.4, 0.05];
    let r = leg.rebased(&q0).unwrap();
    for ((a, b), x) in leg.joints().iter().zip(r.joints()).zip(q0) {
        assert_eq!(b.lower, a.lower - x);
        assert_eq!(b.upper, a.upper - x);
    }
    let d = [0.02, 0.1, -0.2, 0.05, -0.1];
    let q: Vec<f64> = q0.iter().zip(d).map(|(a, b)| a + b).collect();
    let (g1, g2) = (r.fk_space(&d).unwrap(), leg.fk_space(&q).unwrap());
    assert!(g1.max_abs_diff(&g2) < 1e-12);
}

/// Out-of-range joint indices are errors that say how many joints the chain has and which
/// one was asked for.
#[test]
fn out_of_range_joints_name_the_count() {
    let leg = robonova_right_leg::<B>();
    let wrong = |e: Error| match e {
        Error::WrongCount { expected, got, .. } => (expected, got),
        other => panic!("{other}"),
    };
    assert_eq!(wrong(leg.joint(7).unwrap_err()), (8, 5));
    assert_eq!(wrong(leg.subchain(&[1, 9]).unwrap_err()), (10, 5));
    assert_eq!(leg.subchain(&[1, 2]).unwrap().dof(), 2);
}

/// Moving the base and reversing the chain move the axis points with it: each new point is
/// on its new axis (not moved by its own joint) and is the old point carried by the base
/// motion (or by `g(0)⁻¹`).
#[test]
fn based_and_reversed_chains_carry_their_axis_points() {
    let leg = robonova_right_leg::<B>();
    let base = SE3::<B>::from_axis_angle([0.0, 0.6, 0.8], 0.7, [1.0, -2.0, 3.0]).unwrap();
    let based = leg.based_at(&base).unwrap();
    for (a, b) in leg.joints().iter().zip(based.joints()) {
        assert!((b.point - base.act(&a.point)).norm() < 1e-12);
        assert!((b.twist.exp(0.9).act(&b.point) - b.point).norm() < 1e-12);
    }
    let reversed = leg.reversed().unwrap();
    let g0_inv = leg.home().inverse();
    for (a, b) in leg.joints().iter().rev().zip(reversed.joints()) {
        assert!((b.point - g0_inv.act(&a.point)).norm() < 1e-12);
        assert!((b.twist.exp(0.9).act(&b.point) - b.point).norm() < 1e-12);
    }
}

/// The mirror image of a chain whose home rotation is not the identity: every pose is
/// `M g(q) M` with `M = diag(-1, 1, 1)`, rotation included.
#[test]
fn the_mirror_conjugates_a_rotated_home_pose() {
    let leg = robonova_right_leg::<B>();
    let tilt =
        SE3::<B>::from_axis_angle([0.3, 0.4, 0.866_025_403_784_438_6], 0.8, [0.5, 0.2, -1.0])
            .unwrap();
    let chain = Chain::new(leg.joints().to_vec(), leg.home().compose(&tilt)).unwrap();
    let mirrored = chain.mirrored_x();
    let m = |i: usize| if i == 0 { -1.0 } else { 1.0 };
    for q in [[0.0; 5], [0.3, -0.4, -0.8, 0.5, 0.1]] {
        let (g, h) = (
            chain.fk_space(&q).unwrap().rows(),
            mirrored.fk_space(&q).unwrap().rows(),
        );
        for i in 0..4 {
            for j in 0..4 {
                assert!(
                    (h[i][j] - m(i) * g[i][j] * m(j)).abs() < 1e-12,
                    "({i}, {j})"
                );
            }
        }
    }
}

/// `within_limits` counts a limit as within: at exactly either limit of any joint (the
/// others mid-range) the configuration is within, one ulp beyond it is not, and then
/// `limit_violations` names that joint alone. A wrong count or a NaN is an error, not an
/// answer.
#[test]
fn within_limits_includes_each_limit_and_nothing_beyond_it() {
    let leg = robonova_right_leg::<B>();
    let middle: Vec<f64> = leg
        .joints()
        .iter()
        .map(|j| 0.5 * (j.lower + j.upper))
        .collect();
    assert!(leg.within_limits(&middle).unwrap());
    for (i, j) in leg.joints().iter().enumerate() {
        assert!(j.lower.is_finite() && j.upper.is_finite() && j.lower < j.upper);
        for (at, beyond) in [(j.lower, j.lower.next_down()), (j.upper, j.upper.next_up())] {
            let mut q = middle.clone();
            q[i] = at;
            assert!(leg.within_limits(&q).unwrap(), "{} at {at}", j.name);
            assert!(leg.limit_violations(&q).unwrap().is_empty());
            q[i] = beyond;
            assert!(!leg.within_limits(&q).unwrap(), "{} at {beyond}", j.name);
            assert_eq!(leg.limit_violations(&q).unwrap(), vec![i]);
        }
    }
    assert!(leg.within_limits(&middle[1..]).is_err());
    let mut nan = middle.clone();
    nan[2] = f64::NAN;
    assert!(leg.within_limits(&nan).is_err());
}
