//! `screwkin walk` and the `--urdf` options of `fk` and `ik` (issue 14, items 3 and 4): the
//! walk's JSON against the plan's formulas computed here, and the URDF chains against the
//! built-in Robonova model.

use screwkin::prelude::*;
use screwkin::robonova::model::{robonova_leg, Biped};
use std::f64::consts::PI;
use std::path::PathBuf;

mod common;
use common::{angles_rad, screwkin};

fn robot_file(name: &str) -> String {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("robots")
        .join(name)
        .display()
        .to_string()
}

fn translation(pose: &serde_json::Value) -> [f64; 3] {
    std::array::from_fn(|i| pose[i][3].as_f64().unwrap())
}

#[test]
fn walk_json_follows_the_documented_plan_within_the_limits() {
    let (steps, f, l, h, waist, sway, dt) = (3usize, 8usize, 2.0, 1.0, 17.0, 0.4, 0.5);
    let (code, stdout, stderr) = screwkin(&[
        "walk",
        "--steps",
        "3",
        "--frames-per-step",
        "8",
        "--step-length",
        "2",
        "--step-height",
        "1",
        "--waist-height",
        "17",
        "--sway",
        "0.4",
        "--step-duration",
        "0.5",
        "--json",
    ]);
    assert_eq!(code, 0, "{stderr}");
    let frames: Vec<serde_json::Value> = serde_json::from_str(stdout.trim()).unwrap();
    assert_eq!(frames.len(), steps * f + 1);
    let robot = Biped::<Nalgebra<f64>>::robonova();
    // Footholds: step k lands its swing foot (right when k is odd) at y = k L.
    let mut foot_y = [0.0f64, 0.0]; // right, left
    let mut n = 0;
    for k in 1..=steps {
        let swing = if k % 2 == 1 { 0 } else { 1 };
        let (y0, y1, ys) = (foot_y[swing], k as f64 * l, foot_y[1 - swing]);
        let last = if k == steps { f } else { f - 1 };
        for i in 0..=last {
            let v = &frames[n];
            n += 1;
            let tau = i as f64 / f as f64;
            let s = tau - (2.0 * PI * tau).sin() / (2.0 * PI);
            assert!((v["t"].as_f64().unwrap() - ((k - 1) as f64 + tau) * dt).abs() < 1e-12);
            assert_eq!(v["support"], if swing == 0 { "left" } else { "right" });
            let x = |side: usize| if side == 0 { 2.5 } else { -2.5 };
            let swing_at = [
                x(swing),
                y0 + (y1 - y0) * s,
                h * (1.0 - (2.0 * PI * tau).cos()) / 2.0,
            ];
            let support_at = [x(1 - swing), ys, 0.0];
            let toward = if swing == 0 { -1.0 } else { 1.0 };
            let waist_at = [
                toward * sway * (PI * tau).sin(),
                (y0 + ys) / 2.0 + (y1 - y0) / 2.0 * s,
                waist,
            ];
            let names = ["right_foot", "left_foot"];
            for (pose, expected) in [
                (&v[names[swing]], swing_at),
                (&v[names[1 - swing]], support_at),
                (&v["waist"], waist_at),
            ] {
                let got = translation(pose);
                let d = (0..3)
                    .map(|j| (got[j] - expected[j]).powi(2))
                    .sum::<f64>()
                    .sqrt();
                assert!(d < 1e-6, "frame {n}: {got:?} vs {expected:?}");
            }
            let deg: Vec<f64> = v["angles_deg"]
                .as_array()
                .unwrap()
                .iter()
                .map(|a| a.as_f64().unwrap())
                .collect();
            let rad: Vec<f64> = deg.iter().map(|a| a.to_radians()).collect();
            assert!(robot.right.limit_violations(&rad[..5]).unwrap().is_empty());
            assert!(robot.left.limit_violations(&rad[5..]).unwrap().is_empty());
        }
        foot_y[swing] = y1;
    }
}

#[test]
fn walk_text_and_bad_input() {
    let (code, stdout, _) = screwkin(&["walk", "--steps", "1", "--frames-per-step", "2"]);
    assert_eq!(code, 0);
    assert_eq!(stdout.lines().count(), 1 + 3);
    for bad in [
        vec!["walk", "--step-length", "40"],
        vec!["walk", "--steps", "0"],
        vec!["walk", "--step-height", "-1"],
        vec!["walk", "--waist-height", "inf"],
        vec!["walk", "--frames-per-step", "1000000000"],
    ] {
        let (code, stdout, stderr) = screwkin(&bad);
        assert_eq!(code, 1, "{bad:?}: {stderr}");
        assert!(
            stdout.is_empty() && stderr.lines().count() == 1,
            "{bad:?}: {stderr}"
        );
    }
}

#[test]
fn fk_urdf_of_the_robonova_legs_is_the_built_in_model() {
    let file = robot_file("robonova_legs.urdf");
    for (leg, tip) in [("right", "right_foot"), ("left", "left_foot")] {
        let angles = "10,-35,-40,60,5";
        let (code, stdout, stderr) = screwkin(&[
            "fk",
            "--urdf",
            &file,
            "--base",
            "waist",
            "--tip",
            tip,
            "--angles-deg",
            angles,
            "--json",
        ]);
        assert_eq!(code, 0, "{stderr}");
        let v: serde_json::Value = serde_json::from_str(stdout.trim()).unwrap();
        let names: Vec<&str> = v["joint_names"]
            .as_array()
            .unwrap()
            .iter()
            .map(|n| n.as_str().unwrap())
            .collect();
        assert_eq!(
            names,
            ["hip_roll", "hip_pitch", "knee", "ankle_pitch", "ankle_roll"]
                .map(|n| format!("{leg}_{n}"))
        );
        let q: Vec<f64> = [10.0f64, -35.0, -40.0, 60.0, 5.0]
            .iter()
            .map(|a| a.to_radians())
            .collect();
        let cm = robonova_leg::<Nalgebra<f64>>(leg.parse().unwrap())
            .fk_space(&q)
            .unwrap()
            .rows();
        for i in 0..3 {
            for j in 0..3 {
                assert!((v["tip"][i][j].as_f64().unwrap() - cm[i][j]).abs() < 1e-14);
            }
            assert!((100.0 * v["tip"][i][3].as_f64().unwrap() - cm[i][3]).abs() < 1e-12);
        }
    }
}

#[test]
fn ik_urdf_reaches_by_every_numerical_method_and_says_so() {
    let file = robot_file("humanoid_leg6.urdf");
    for method in ["qp", "newton", "dls"] {
        for limits in [false, true] {
            let mut args = vec![
                "ik",
                "--urdf",
                &file,
                "--base",
                "pelvis",
                "--tip",
                "sole",
                "--method",
                method,
                "--target",
                "0.05,-0.06,-0.38",
                "--json",
            ];
            if limits {
                args.push("--limits");
            }
            let (code, stdout, stderr) = screwkin(&args);
            assert_eq!(code, 0, "{method}: {stderr}");
            let v: serde_json::Value = serde_json::from_str(stdout.trim()).unwrap();
            for field in ["angles_deg", "tip", "reached", "status", "position_error"] {
                assert!(v.get(field).is_some(), "{method}: {field}");
            }
            // Reached is what forward kinematics of the returned angles says.
            let chain = screwkin::urdf::chain_from_file::<Nalgebra<f64>>(
                std::path::Path::new(&file),
                "pelvis",
                "sole",
            )
            .unwrap();
            let q: Vec<f64> = angles_rad(&v);
            let p = chain.fk_space(&q).unwrap();
            let e = (p.translation() - nalgebra::Vector3::new(0.05, -0.06, -0.38)).norm();
            assert!((e - v["position_error"].as_f64().unwrap()).abs() < 1e-12);
            assert_eq!(
                v["reached"].as_bool().unwrap(),
                e <= 1e-9,
                "{method} {limits}: {v}"
            );
            assert!(v["reached"].as_bool().unwrap(), "{method} {limits}: {v}");
            if limits {
                assert!(chain.limit_violations(&q).unwrap().is_empty());
            }
        }
    }
    // Out of reach (the leg is 0.44 m long): a result that says it missed.
    let (code, stdout, _) = screwkin(&[
        "ik", "--urdf", &file, "--base", "pelvis", "--tip", "sole", "--method", "dls", "--target",
        "0,0,-2", "--json",
    ]);
    assert_eq!(code, 0);
    let v: serde_json::Value = serde_json::from_str(stdout.trim()).unwrap();
    assert_eq!(v["reached"], false);
    assert_ne!(v["status"], "converged");
}

#[test]
fn malformed_urdf_gives_one_line_and_a_non_zero_exit() {
    let dir = tempfile::tempdir().unwrap();
    let write = |name: &str, text: &str| {
        let p = dir.path().join(name);
        std::fs::write(&p, text).unwrap();
        p.display().to_string()
    };
    let good = robot_file("humanoid_leg6.urdf");
    let text = std::fs::read_to_string(&good).unwrap();
    let cases = [
        (
            write("truncated.urdf", &text[..text.len() / 2]),
            "pelvis",
            "sole",
            "ik",
        ),
        (
            write(
                "loop.urdf",
                &text.replace("<child link=\"hip_yaw_link\"/>", "<child link=\"pelvis\"/>"),
            ),
            "pelvis",
            "sole",
            "fk",
        ),
        (
            write(
                "zero.urdf",
                &text.replace("<axis xyz=\"0 0 1\"/>", "<axis xyz=\"0 0 0\"/>"),
            ),
            "pelvis",
            "sole",
            "fk",
        ),
        (
            write(
                "floating.urdf",
                &text.replace("type=\"revolute\"", "type=\"floating\""),
            ),
            "pelvis",
            "sole",
            "fk",
        ),
        (
            write(
                "unknown.urdf",
                &text.replace("type=\"revolute\"", "type=\"hinge\""),
            ),
            "pelvis",
            "sole",
            "ik",
        ),
        (good.clone(), "pelvis", "no_such_link", "fk"),
        ("/nonexistent/robot.urdf".to_string(), "a", "b", "fk"),
        (write("empty.urdf", ""), "a", "b", "fk"),
    ];
    for (file, base, tip, cmd) in cases {
        let mut args = vec![cmd, "--urdf", &file, "--base", base, "--tip", tip];
        if cmd == "fk" {
            args.extend(["--angles-deg", "0,0,0,0,0,0"]);
        } else {
            args.extend(["--method", "dls", "--target", "0,0,-0.3"]);
        }
        let (code, stdout, stderr) = screwkin(&args);
        assert_eq!(code, 1, "{file}: {stderr}");
        assert!(stdout.is_empty(), "{file}: {stdout}");
        assert_eq!(stderr.lines().count(), 1, "{file}: {stderr}");
        assert!(stderr.starts_with("screwkin: URDF"), "{file}: {stderr}");
    }
    // A method a URDF chain does not take, and a wrong count of values.
    let (code, _, stderr) = screwkin(&[
        "ik", "--urdf", &good, "--base", "pelvis", "--tip", "sole", "--method", "pk1", "--target",
        "0,0,-0.3",
    ]);
    assert!(code == 1 && stderr.contains("newton, dls, qp"), "{stderr}");
    let (code, _, stderr) = screwkin(&[
        "fk",
        "--urdf",
        &good,
        "--base",
        "pelvis",
        "--tip",
        "sole",
        "--angles-deg",
        "0,0",
    ]);
    assert!(code == 1 && stderr.contains("got 2"), "{stderr}");
}

/// A slider bounded below only (URDF 1.2 leaves the upper limit out): the solve starts near
/// zero, not in the middle of an unbounded range, and reaches.
#[test]
fn ik_urdf_starts_inside_one_sided_limits() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("slider.urdf");
    std::fs::write(
        &file,
        "<robot name=\"s\" version=\"1.2\"><link name=\"a\"/><link name=\"b\"/>\
         <joint name=\"slide\" type=\"prismatic\"><parent link=\"a\"/><child link=\"b\"/>\
         <axis xyz=\"1 0 0\"/><limit lower=\"0\" effort=\"1\" velocity=\"1\"/></joint></robot>",
    )
    .unwrap();
    let file = file.display().to_string();
    for method in ["qp", "newton", "dls"] {
        let (code, stdout, stderr) = screwkin(&[
            "ik", "--urdf", &file, "--base", "a", "--tip", "b", "--method", method, "--target",
            "0.5,0,0", "--limits", "--json",
        ]);
        assert_eq!(code, 0, "{stderr}");
        let v: serde_json::Value = serde_json::from_str(stdout.trim()).unwrap();
        assert_eq!(v["reached"], true, "{method}: {v}");
        assert!(
            (v["angles_deg"][0].as_f64().unwrap() - 0.5).abs() < 1e-9,
            "a length, not degrees: {v}"
        );
    }
    // A chain without movable joints: fk with no values, ik refused in one line.
    let leg = robot_file("humanoid_leg6.urdf");
    let (code, stdout, _) = screwkin(&[
        "fk",
        "--urdf",
        &leg,
        "--base",
        "pelvis",
        "--tip",
        "hip",
        "--angles-deg",
        "",
        "--json",
    ]);
    assert_eq!(code, 0);
    let v: serde_json::Value = serde_json::from_str(stdout.trim()).unwrap();
    assert_eq!(v["joint_names"].as_array().unwrap().len(), 0);
    assert_eq!(v["tip"][1][3], -0.05);
    let (code, _, stderr) = screwkin(&[
        "ik", "--urdf", &leg, "--base", "pelvis", "--tip", "hip", "--method", "dls", "--target",
        "0,0,0",
    ]);
    assert!(
        code == 1 && stderr.lines().count() == 1 && stderr.contains("no movable joint"),
        "{stderr}"
    );
    // Options of the Robonova leg do not mix with --urdf.
    let (code, _, stderr) = screwkin(&[
        "ik",
        "--urdf",
        &leg,
        "--base",
        "pelvis",
        "--tip",
        "sole",
        "--method",
        "qp",
        "--target",
        "0,0,-0.3",
        "--sole-rpy-deg",
        "1,0,0",
    ]);
    assert!(
        code == 2 && stderr.contains("cannot be used with"),
        "{stderr}"
    );
}

/// An answer outside the URDF's limits says so in its JSON: a planar arm whose elbow may turn
/// only within +-0.5 rad, on a target that only an elbow of 1.2 rad reaches. Without
/// `--limits` every method reaches it with the elbow (joint 1, from 0) outside, and reports
/// `within_limits: false`; with `--limits` every answer is within them and misses.
#[test]
fn ik_urdf_says_when_an_answer_breaks_the_limits() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("tight.urdf");
    std::fs::write(
        &file,
        "<robot name=\"t\"><link name=\"base\"/><link name=\"upper\"/><link name=\"fore\"/>\
         <link name=\"tool\"/>\
         <joint name=\"shoulder\" type=\"revolute\"><parent link=\"base\"/>\
         <child link=\"upper\"/><axis xyz=\"0 0 1\"/>\
         <limit lower=\"-3\" upper=\"3\" effort=\"1\" velocity=\"1\"/></joint>\
         <joint name=\"elbow\" type=\"revolute\"><parent link=\"upper\"/>\
         <child link=\"fore\"/><origin xyz=\"1 0 0\"/><axis xyz=\"0 0 1\"/>\
         <limit lower=\"-0.5\" upper=\"0.5\" effort=\"1\" velocity=\"1\"/></joint>\
         <joint name=\"mount\" type=\"fixed\"><parent link=\"fore\"/><child link=\"tool\"/>\
         <origin xyz=\"1 0 0\"/></joint></robot>",
    )
    .unwrap();
    let file = file.display().to_string();
    let chain = screwkin::urdf::chain_from_file::<Nalgebra<f64>>(&file, "base", "tool").unwrap();
    assert_eq!(chain.dof(), 2);
    // Where shoulder 0.3 and elbow 1.2 put the tool (elbow -1.2 is the other branch).
    let p = *chain.fk_space(&[0.3, 1.2]).unwrap().translation();
    let target = format!("{},{},{}", p.x, p.y, p.z);
    for method in ["newton", "dls", "qp"] {
        for limits in [false, true] {
            let mut args = vec![
                "ik", "--urdf", &file, "--base", "base", "--tip", "tool", "--method", method,
                "--target", &target, "--json",
            ];
            if limits {
                args.push("--limits");
            }
            let (code, stdout, stderr) = screwkin(&args);
            assert_eq!(code, 0, "{method}: {stderr}");
            let v: serde_json::Value = serde_json::from_str(stdout.trim()).unwrap();
            let q = angles_rad(&v);
            let outside = chain.limit_violations(&q).unwrap();
            assert_eq!(v["within_limits"], outside.is_empty(), "{method}: {v}");
            assert_eq!(
                v["limit_violations"],
                serde_json::json!(outside),
                "{method}: {v}"
            );
            if limits {
                assert_eq!(v["within_limits"], true, "{method}: {v}");
                let handling = if method == "qp" {
                    "enforced"
                } else {
                    "clamped_after"
                };
                assert_eq!(v["limits"], handling, "{method}: {v}");
            } else {
                assert_eq!(v["reached"], true, "{method}: {v}");
                assert_eq!(v["within_limits"], false, "{method}: {v}");
                assert_eq!(
                    v["limit_violations"],
                    serde_json::json!([1]),
                    "{method}: {v}"
                );
                assert_eq!(v["limits"], "ignored", "{method}: {v}");
            }
        }
    }
}
