//! URDF import (issue 14, item 4): chains built from URDF files against an independent
//! forward kinematics written here from URDF's definition (the tree walked link by link,
//! 4x4 matrices, origin then motion), the committed Robonova legs against the built-in
//! model, the six-joint leg in closed form and numerically, and every malformed input a
//! clear error naming its element.

use nalgebra::{Matrix4, Rotation3, Unit, Vector3};
use proptest::prelude::*;
use screwkin::ik::closed_form::{six_joint_leg, six_joint_leg_ik};
use screwkin::ik::task::Task;
use screwkin::lie::{LieGroup, SE3};
use screwkin::prelude::*;
use screwkin::robonova::model::{robonova_left_leg, robonova_right_leg};
use screwkin::urdf::{chain_from_file, chain_from_str};
use std::path::PathBuf;

type B = Nalgebra<f64>;

fn robots_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("experiments/robots")
}

/// One joint of a test robot, as URDF writes it.
#[derive(Clone, Debug)]
struct J {
    kind: &'static str,
    xyz: [f64; 3],
    rpy: [f64; 3],
    axis: [f64; 3],
    limits: (f64, f64),
}

/// A URDF chain link0 -> link1 -> ... -> linkN, joint i between link i and link i+1.
fn urdf_of(joints: &[J]) -> String {
    let mut s = String::from("<robot name=\"test\">\n");
    for i in 0..=joints.len() {
        s += &format!("<link name=\"link{i}\"/>\n");
    }
    for (i, j) in joints.iter().enumerate() {
        s +=
            &format!(
            "<joint name=\"j{i}\" type=\"{}\"><parent link=\"link{i}\"/><child link=\"link{}\"/>\
             <origin xyz=\"{:?} {:?} {:?}\" rpy=\"{:?} {:?} {:?}\"/><axis xyz=\"{:?} {:?} {:?}\"/>\
             <limit lower=\"{:?}\" upper=\"{:?}\" effort=\"1\" velocity=\"1\"/></joint>\n",
            j.kind, i + 1, j.xyz[0], j.xyz[1], j.xyz[2], j.rpy[0], j.rpy[1], j.rpy[2],
            j.axis[0], j.axis[1], j.axis[2], j.limits.0, j.limits.1
        );
    }
    s + "</robot>\n"
}

/// URDF's forward kinematics by its definition, independent of screwkin: for each joint,
/// T <- T * Trans(xyz) * Rz(y) Ry(p) Rx(r) * motion(axis, q), with nalgebra's rotations.
fn reference_fk(joints: &[J], q: &[f64]) -> Matrix4<f64> {
    let mut t = Matrix4::identity();
    let mut k = 0;
    for j in joints {
        let origin = Matrix4::new_translation(&Vector3::from(j.xyz))
            * Rotation3::from_euler_angles(j.rpy[0], j.rpy[1], j.rpy[2]).to_homogeneous();
        let axis = Unit::new_normalize(Vector3::from(j.axis));
        let motion = match j.kind {
            "fixed" => Matrix4::identity(),
            "prismatic" => {
                k += 1;
                Matrix4::new_translation(&(axis.into_inner() * q[k - 1]))
            }
            _ => {
                k += 1;
                Rotation3::from_axis_angle(&axis, q[k - 1]).to_homogeneous()
            }
        };
        t = t * origin * motion;
    }
    t
}

fn max_diff(g: &SE3<B>, m: &Matrix4<f64>) -> f64 {
    let r = g.rows();
    (0..4)
        .flat_map(|i| (0..4).map(move |j| (i, j)))
        .map(|(i, j)| (r[i][j] - m[(i, j)]).abs())
        .fold(0.0, f64::max)
}

fn joint() -> impl Strategy<Value = J> {
    let v = || -1.0..1.0f64;
    (
        prop_oneof![
            Just("revolute"),
            Just("continuous"),
            Just("prismatic"),
            Just("fixed")
        ],
        [v(), v(), v()],
        [-3.1..3.1f64, -3.1..3.1f64, -3.1..3.1f64],
        [v(), v(), v()].prop_filter("a non-zero axis", |a| {
            a.iter().map(|x| x * x).sum::<f64>() > 0.01
        }),
        (-2.0..0.0f64, 0.0..2.0f64),
    )
        .prop_map(|(kind, xyz, rpy, axis, limits)| J {
            kind,
            xyz,
            rpy,
            axis,
            limits,
        })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]
    #[test]
    fn random_urdf_chains_match_urdfs_definition(joints in prop::collection::vec(joint(), 1..9), seed in prop::collection::vec(0.0..1.0f64, 9)) {
        let xml = urdf_of(&joints);
        let n = joints.len();
        let chain = chain_from_str::<B>(&xml, "link0", &format!("link{n}")).unwrap();
        let movable: Vec<&J> = joints.iter().filter(|j| j.kind != "fixed").collect();
        prop_assert_eq!(chain.dof(), movable.len());
        let q: Vec<f64> = movable.iter().zip(&seed).map(|(j, s)| {
            if j.kind == "continuous" { (s - 0.5) * 12.0 } else { j.limits.0 + s * (j.limits.1 - j.limits.0) }
        }).collect();
        let got = chain.fk_space(&q).unwrap();
        prop_assert!(max_diff(&got, &reference_fk(&joints, &q)) < 1e-12);
        // Names in the URDF's order along the chain; limits read (continuous: unbounded).
        let names: Vec<String> = chain.joints().iter().map(|j| j.name.clone()).collect();
        let expected: Vec<String> = joints.iter().enumerate().filter(|(_, j)| j.kind != "fixed").map(|(i, _)| format!("j{i}")).collect();
        prop_assert_eq!(names, expected);
        for (cj, uj) in chain.joints().iter().zip(&movable) {
            if uj.kind == "continuous" {
                prop_assert!(cj.lower <= -1e5 && cj.upper >= 1e5);
            } else {
                prop_assert_eq!((cj.lower, cj.upper), uj.limits);
            }
        }
        // Walked backwards (tip to base), the chain gives the inverse pose, same values.
        let back = chain_from_str::<B>(&xml, &format!("link{n}"), "link0").unwrap();
        let inv = reference_fk(&joints, &q).try_inverse().unwrap();
        let q_back: Vec<f64> = q.iter().rev().copied().collect();
        prop_assert!(max_diff(&back.fk_space(&q_back).unwrap(), &inv) < 1e-11);
    }
}

#[test]
fn the_committed_robonova_urdf_is_the_built_in_model_in_metres() {
    let file = robots_dir().join("robonova_legs.urdf");
    for (tip, built_in) in [
        ("right_foot", robonova_right_leg::<B>()),
        ("left_foot", robonova_left_leg::<B>()),
    ] {
        let chain = chain_from_file::<B>(&file, "waist", tip).unwrap();
        assert_eq!(chain.dof(), 5);
        for (a, b) in chain.joints().iter().zip(built_in.joints()) {
            assert!(
                (a.lower - b.lower).abs() < 1e-15 && (a.upper - b.upper).abs() < 1e-15,
                "{}",
                a.name
            );
        }
        let mut rng = 0x2545F4914F6CDD1Du64;
        for _ in 0..200 {
            let q: Vec<f64> = built_in
                .joints()
                .iter()
                .map(|j| {
                    rng ^= rng << 13;
                    rng ^= rng >> 7;
                    rng ^= rng << 17;
                    j.lower + (rng as f64 / u64::MAX as f64) * (j.upper - j.lower)
                })
                .collect();
            let (m, cm) = (
                chain.fk_space(&q).unwrap().rows(),
                built_in.fk_space(&q).unwrap().rows(),
            );
            for i in 0..3 {
                for j in 0..3 {
                    assert!((m[i][j] - cm[i][j]).abs() < 1e-14);
                }
                assert!((100.0 * m[i][3] - cm[i][3]).abs() < 1e-12, "{tip} {q:?}");
            }
        }
    }
    // From one foot to the other through the waist: ten joints.
    let feet = chain_from_file::<B>(&file, "right_foot", "left_foot").unwrap();
    assert_eq!(feet.dof(), 10);
    let home = feet.fk_space(&[0.0; 10]).unwrap();
    assert!((home.translation() - Vector3::new(-0.05, 0.0, 0.0)).norm() < 1e-15);
}

fn leg6() -> screwkin::chain::Chain<B> {
    chain_from_file::<B>(&robots_dir().join("humanoid_leg6.urdf"), "pelvis", "sole").unwrap()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]
    #[test]
    fn the_six_joint_leg_in_closed_form_reproduces_the_pose(seed in prop::collection::vec(0.02..0.98f64, 6)) {
        let chain = leg6();
        let q: Vec<f64> = chain.joints().iter().zip(&seed).map(|(j, s)| j.lower + s * (j.upper - j.lower)).collect();
        let target = chain.fk_space(&q).unwrap();
        let branches = six_joint_leg(&chain, &target).unwrap();
        prop_assert!(!branches.is_empty() && branches.len() <= 8);
        // Every branch flagged exact reproduces the pose; one of them is the original angles.
        for (b, exact) in &branches {
            let g = chain.fk_space(b).unwrap();
            let d = g.max_abs_diff(&target);
            prop_assert_eq!(*exact, d < 1e-9, "flag {} but pose error {}", exact, d);
        }
        let wrap = |x: f64| x.sin().atan2(x.cos());
        prop_assert!(branches.iter().any(|(b, _)| b.iter().zip(&q).all(|(a, c)| wrap(a - c).abs() < 1e-7)),
            "{:?} not among {:?}", q, branches);
        let sol = six_joint_leg_ik(&chain, &target, Limits::Respect).unwrap();
        prop_assert!(sol.reached && sol.status == screwkin::ik::IkStatus::Exact);
        prop_assert!(chain.limit_violations(&sol.angles).unwrap().is_empty());
    }
}

#[test]
fn the_six_joint_leg_numerically_agrees() {
    let chain = leg6();
    let q = [0.2, -0.1, -0.7, 1.2, -0.4, 0.15];
    let target = chain.fk_space(&q).unwrap();
    let p = target.translation();
    let task = Task::<B>::position([p.x, p.y, p.z]);
    let q0 = [0.0, 0.0, -0.3, 0.6, -0.3, 0.0];
    for method in [Method::Newton, Method::Dls] {
        let s = method
            .solve(&chain, &task, &q0, &IkOptions::default())
            .unwrap();
        assert!(s.reached, "{method}: {s:?}");
        assert!((chain.fk_space(&s.angles).unwrap().translation() - p).norm() < 1e-9);
    }
    let s = ClarabelQp::default()
        .solve(&chain, &task, &q0, &IkOptions::within_limits())
        .unwrap();
    assert!(s.reached && chain.limit_violations(&s.angles).unwrap().is_empty());
    assert!(s.solved());
    // With the orientation asked, Newton finds the closed form's pose as well.
    let full = Task::<B> {
        orientation: Some((target.rotation().clone(), 0.1)),
        ..task
    };
    let s = Dls { damping: 0.01 }
        .solve(&chain, &full, &q0, &IkOptions::default())
        .unwrap();
    assert!(s.reached, "{s:?}");
}

#[test]
fn a_leg_without_intersecting_hip_axes_is_refused_by_the_closed_form() {
    let xml = std::fs::read_to_string(robots_dir().join("humanoid_leg6.urdf")).unwrap();
    let moved = xml.replacen(
        "<origin xyz=\"0 0 0\" rpy=\"0 0 0\"/>\n    <axis xyz=\"1 0 0\"/>",
        "<origin xyz=\"0 0.01 0\" rpy=\"0 0 0\"/>\n    <axis xyz=\"1 0 0\"/>",
        1,
    );
    assert_ne!(moved, xml);
    let chain = chain_from_str::<B>(&moved, "pelvis", "sole").unwrap();
    let target = chain.fk_space(&[0.0; 6]).unwrap();
    let e = six_joint_leg(&chain, &target).unwrap_err();
    assert!(matches!(e, Error::AxesDoNotIntersect { .. }), "{e}");
    assert!(six_joint_leg(&robonova_right_leg::<B>(), &target).is_err());
}

#[test]
fn malformed_urdf_is_an_error_naming_the_element() {
    let two = |a: &str, b: &str| {
        format!(
        "<robot name=\"r\"><link name=\"a\"/><link name=\"b\"/><link name=\"c\"/>{a}{b}</robot>")
    };
    let joint = |name: &str, kind: &str, parent: &str, child: &str, axis: &str| {
        format!(
        "<joint name=\"{name}\" type=\"{kind}\"><parent link=\"{parent}\"/><child link=\"{child}\"/>\
         <axis xyz=\"{axis}\"/><limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>")
    };
    let cases = [
        (
            two(
                &joint("j1", "revolute", "a", "b", "0 0 1"),
                &joint("j2", "revolute", "c", "b", "0 0 1"),
            ),
            "c",
            "link \"b\"",
            "closed loop",
        ),
        (
            two(
                &joint("j1", "revolute", "a", "b", "0 0 1"),
                &joint("j2", "revolute", "b", "a", "0 0 1"),
            ),
            "c",
            "link \"",
            "closed loop",
        ),
        (
            two(
                &joint("j1", "revolute", "a", "b", "0 0 1"),
                &joint("j2", "revolute", "b", "zz", "0 0 1"),
            ),
            "c",
            "joint \"j2\"",
            "not declared",
        ),
        (
            two(
                &joint("j1", "floating", "a", "b", "0 0 1"),
                &joint("j2", "revolute", "b", "c", "0 0 1"),
            ),
            "c",
            "joint \"j1\"",
            "floating",
        ),
        (
            two(&joint("j1", "planar", "a", "b", "0 0 1"), ""),
            "b",
            "joint \"j1\"",
            "planar",
        ),
        (
            two(&joint("j1", "revolute", "a", "b", "0 0 0"), ""),
            "b",
            "joint \"j1\"",
            "zero",
        ),
        (
            two(&joint("j1", "revolute", "a", "b", "0 0 1"), ""),
            "nope",
            "link \"nope\"",
            "not in the robot",
        ),
        (
            two(&joint("j1", "revolute", "a", "b", "0 0 1"), ""),
            "c",
            "links \"a\" and \"c\"",
            "no path",
        ),
        (
            two(&joint("j1", "hinge", "a", "b", "0 0 1"), ""),
            "b",
            "joint \"j1\"",
            "type \"hinge\" is not a URDF joint type",
        ),
        (
            "<robot name=\"r\"><link name=\"a\"/>".to_string(),
            "a",
            "document",
            "",
        ),
    ];
    for (xml, tip, element, problem) in cases {
        let e = chain_from_str::<B>(&xml, "a", tip).unwrap_err();
        let msg = e.to_string();
        assert!(matches!(e, Error::Urdf { .. }), "{msg}");
        assert!(msg.contains(element) && msg.contains(problem), "{msg}");
        assert!(!msg.contains('\n'), "one line: {msg}");
    }
    let unordered = joint("j1", "revolute", "a", "b", "0 0 1")
        .replace("lower=\"-1\" upper=\"1\"", "lower=\"1\" upper=\"-1\"");
    let e = chain_from_str::<B>(&two(&unordered, ""), "a", "b")
        .unwrap_err()
        .to_string();
    assert!(e.contains("joint \"j1\"") && e.contains("limits"), "{e}");
    // A name holding a newline (or another control character) is named on one line.
    let named = unordered.replace("name=\"j1\"", "name=\"j\n\t1\"");
    assert_ne!(named, unordered);
    let e = chain_from_str::<B>(&two(&named, ""), "a", "b")
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("joint \"j  1\"") && !e.chars().any(char::is_control),
        "{e:?}"
    );
    let e = chain_from_file::<B>(std::path::Path::new("/nonexistent.urdf"), "a", "b")
        .unwrap_err()
        .to_string();
    assert!(e.contains("/nonexistent.urdf"), "{e}");
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]
    /// Damaged files (characters cut, replaced, inserted) never panic: a chain that passes
    /// `Chain::new`'s checks, or a one-line error.
    #[test]
    fn damaged_urdf_never_panics(cuts in prop::collection::vec((0.0..1.0f64, 0usize..3, any::<char>()), 1..6), base_is_pelvis in any::<bool>()) {
        let mut text: Vec<char> = std::fs::read_to_string(robots_dir().join("humanoid_leg6.urdf")).unwrap().chars().collect();
        for (at, op, c) in cuts {
            let i = ((at * text.len() as f64) as usize).min(text.len().saturating_sub(1));
            match op {
                0 => { text.remove(i); }
                1 => text[i] = c,
                _ => text.insert(i, c),
            }
        }
        let xml: String = text.into_iter().collect();
        let (base, tip) = if base_is_pelvis { ("pelvis", "foot") } else { ("sole", "pelvis") };
        match chain_from_str::<B>(&xml, base, tip) {
            Ok(chain) => {
                let g = chain.fk_space(&vec![0.1; chain.dof()]).unwrap();
                prop_assert!(g.rows().iter().flatten().all(|x| x.is_finite()));
            }
            Err(e) => prop_assert!(!e.to_string().chars().any(char::is_control)),
        }
    }
}

/// A random tree of links, its joints written in a shuffled order: the chain between two
/// random links (climbing to their common ancestor and descending) against URDF's forward
/// kinematics computed here link by link from the root.
fn tree_case(seed: u64) {
    use rand::seq::SliceRandom;
    use rand::{Rng, SeedableRng};
    let mut rng = rand::rngs::StdRng::seed_from_u64(seed);
    let n = rng.random_range(2..10);
    let kinds = ["revolute", "continuous", "prismatic", "fixed"];
    // Link i > 0 hangs from a random earlier link by joint i - 1.
    let mut joints = Vec::new();
    for i in 1..n {
        let parent = rng.random_range(0..i);
        let j = J {
            kind: kinds[rng.random_range(0..4)],
            xyz: std::array::from_fn(|_| rng.random_range(-1.0..1.0)),
            rpy: std::array::from_fn(|_| rng.random_range(-3.0..3.0)),
            axis: std::array::from_fn(|_| rng.random_range(0.2..1.0)),
            limits: (-2.0, 2.0),
        };
        joints.push((parent, i, j));
    }
    let mut order: Vec<usize> = (0..joints.len()).collect();
    order.shuffle(&mut rng);
    let mut xml = String::from("<robot name=\"tree\">\n");
    let mut links: Vec<usize> = (0..n).collect();
    links.shuffle(&mut rng);
    for l in &links {
        xml += &format!("<link name=\"l{l}\"/>\n");
    }
    for &k in &order {
        let (p, c, j) = &joints[k];
        xml += &format!(
            "<joint name=\"j{c}\" type=\"{}\"><parent link=\"l{p}\"/><child link=\"l{c}\"/>\
             <origin xyz=\"{:?} {:?} {:?}\" rpy=\"{:?} {:?} {:?}\"/><axis xyz=\"{:?} {:?} {:?}\"/>\
             <limit lower=\"-2\" upper=\"2\" effort=\"1\" velocity=\"1\"/></joint>\n",
            j.kind,
            j.xyz[0],
            j.xyz[1],
            j.xyz[2],
            j.rpy[0],
            j.rpy[1],
            j.rpy[2],
            j.axis[0],
            j.axis[1],
            j.axis[2]
        );
    }
    xml += "</robot>\n";
    let values: Vec<f64> = (0..n).map(|_| rng.random_range(-1.5..1.5)).collect();
    // World poses by URDF's definition, parents first (link i's parent is < i).
    let mut world = vec![Matrix4::<f64>::identity(); n];
    for (p, c, j) in &joints {
        world[*c] = world[*p] * reference_fk(std::slice::from_ref(j), &[values[*c]]);
    }
    let (base, tip) = (rng.random_range(0..n), rng.random_range(0..n));
    let chain = chain_from_str::<B>(&xml, &format!("l{base}"), &format!("l{tip}")).unwrap();
    let q: Vec<f64> = chain
        .joints()
        .iter()
        .map(|j| values[j.name[1..].parse::<usize>().unwrap()])
        .collect();
    let expected = world[base].try_inverse().unwrap() * world[tip];
    let got = chain.fk_space(&q).unwrap();
    assert!(
        max_diff(&got, &expected) < 1e-11,
        "seed {seed}: base l{base} tip l{tip}\n{xml}"
    );
}

#[test]
fn chains_between_any_two_links_of_a_shuffled_tree_match_urdfs_definition() {
    for seed in 0..400 {
        tree_case(seed);
    }
}

#[test]
fn duplicate_names_and_missing_limits_are_errors() {
    let joint = |name: &str, parent: &str, child: &str, limit: &str| {
        format!(
        "<joint name=\"{name}\" type=\"revolute\"><parent link=\"{parent}\"/><child link=\"{child}\"/>\
         <axis xyz=\"0 0 1\"/>{limit}</joint>")
    };
    let limit = "<limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/>";
    let cases = [
        (format!("<robot name=\"r\"><link name=\"a\"/><link name=\"b\"/><link name=\"a\"/>{}</robot>", joint("j", "a", "b", limit)), "link \"a\"", "two links"),
        (format!("<robot name=\"r\"><link name=\"a\"/><link name=\"b\"/><link name=\"c\"/>{}{}</robot>", joint("j", "a", "b", limit), joint("j", "b", "c", limit)), "joint \"j\"", "two joints"),
        (format!("<robot name=\"r\"><link name=\"a\"/><link name=\"b\"/>{}</robot>", joint("j", "a", "b", "")), "joint \"j\"", "no <limit>"),
    ];
    for (xml, element, problem) in cases {
        let e = chain_from_str::<B>(&xml, "a", "b").unwrap_err().to_string();
        assert!(e.contains(element) && e.contains(problem), "{e}");
    }
    // A huge but finite axis is normalised, not called infinite; a URDF 1.2 limit without an
    // upper bound is unbounded above.
    let xml = "<robot name=\"r\" version=\"1.2\"><link name=\"a\"/><link name=\"b\"/>\
        <joint name=\"s\" type=\"prismatic\"><parent link=\"a\"/><child link=\"b\"/>\
        <axis xyz=\"1e200 1e200 0\"/><limit lower=\"0\" effort=\"1\" velocity=\"1\"/></joint></robot>";
    let chain = chain_from_str::<B>(xml, "a", "b").unwrap();
    let j = &chain.joints()[0];
    assert!(
        (j.twist.v.x - 0.5f64.sqrt()).abs() < 1e-15 && (j.twist.v.y - 0.5f64.sqrt()).abs() < 1e-15
    );
    assert_eq!(j.lower, 0.0);
    assert!(j.upper >= 1e6);
}

#[test]
fn reversed_six_joint_leg_gives_the_inverse_pose() {
    let chain = leg6();
    assert!(
        chain.home().rotation().angle() > 0.05,
        "a home rotation that is not the identity"
    );
    let back = chain.reversed().unwrap();
    let q = [0.3, -0.2, -0.9, 1.1, -0.5, 0.2];
    let rev: Vec<f64> = q.iter().rev().copied().collect();
    let a = chain.fk_space(&q).unwrap().inverse();
    assert!(back.fk_space(&rev).unwrap().max_abs_diff(&a) < 1e-14);
    // The same from URDF, walking from the sole up to the pelvis.
    let up =
        chain_from_file::<B>(&robots_dir().join("humanoid_leg6.urdf"), "sole", "pelvis").unwrap();
    assert!(up.fk_space(&rev).unwrap().max_abs_diff(&a) < 1e-14);
}
