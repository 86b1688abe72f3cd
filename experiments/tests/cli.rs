//! The command line: `screwkin fk` output and its handling of bad input.

use screwkin::prelude::*;
use screwkin::robonova::model::{robonova_leg, Side};
use screwkin_experiments::thesis_data::thesis;

mod common;
use common::screwkin;

/// A thesis target as the command line takes it: `x,y,z`.
fn arg(section: &str) -> String {
    thesis()
        .unwrap()
        .target(section)
        .unwrap()
        .map(|x| x.to_string())
        .join(",")
}

/// The first `n` of the walk's positions as `--positions` takes them.
fn walk_arg(n: usize) -> String {
    let walk = &thesis().unwrap().walk[..n];
    let points: Vec<String> = walk
        .iter()
        .map(|p| p.map(|x| x.to_string()).join(","))
        .collect();
    points.join(";")
}

#[test]
fn fk_json_is_the_library_result_at_full_precision() {
    for (leg, angles) in [
        ("right", [-90.0, 12.5, -33.0, 47.25, 45.0]),
        ("left", [3.0, -80.0, 20.0, 100.0, -10.0]),
    ] {
        let arg = angles.map(|a| a.to_string()).join(",");
        let (code, stdout, stderr) =
            screwkin(&["fk", "--leg", leg, "--angles-deg", &arg, "--json"]);
        assert_eq!(code, 0, "{stderr}");
        let v: serde_json::Value = serde_json::from_str(stdout.trim()).expect("one JSON object");
        let chain = robonova_leg::<Nalgebra<f64>>(leg.parse().unwrap());
        let q: Vec<f64> = angles.iter().map(|a: &f64| a.to_radians()).collect();
        let state = chain.state(&q).unwrap();
        let foot = state.end_effector.rows();
        for i in 0..4 {
            for j in 0..4 {
                assert_eq!(
                    v["foot"][i][j].as_f64().unwrap(),
                    foot[i][j],
                    "exact, not rounded"
                );
            }
        }
        let points = v["axis_points"].as_array().unwrap();
        assert_eq!(points.len(), 5);
        for (p, ours) in points.iter().zip(&state.axis_points) {
            for c in 0..3 {
                assert_eq!(p[c].as_f64().unwrap(), ours[c]);
            }
        }
        assert_eq!(v.as_object().unwrap().len(), 2, "only foot and axis_points");
    }
}

#[test]
fn fk_text_output_shows_the_thesis_pose_58() {
    let (code, stdout, _) = screwkin(&["fk", "--angles-deg", "-90,0,0,0,45"]);
    assert_eq!(code, 0);
    assert!(stdout.contains("0.7071"), "{stdout}");
    assert!(stdout.contains("21.5000"));
    assert!(stdout.contains("ankle roll"));
}

#[test]
fn fk_warns_about_limits_but_computes() {
    let (code, stdout, stderr) = screwkin(&["fk", "--angles-deg", "0,0,0,0,90", "--json"]);
    assert_eq!(code, 0);
    assert!(serde_json::from_str::<serde_json::Value>(stdout.trim()).is_ok());
    assert!(
        stderr.contains("ankle roll") && stderr.contains("[-15.0000, 45.0000]"),
        "{stderr}"
    );
}

#[test]
fn bad_input_gives_one_line_and_a_non_zero_exit() {
    let cases: [(&[&str], &str); 8] = [
        (&["fk", "--angles-deg", "1,2,3"], "got 3 value(s)"),
        (&["fk", "--angles-deg", "1,2,3,4,5,6"], "got 6 value(s)"),
        (&["fk", "--angles-deg", "0,x,0,0,0"], "`x` is not a number"),
        (
            &["fk", "--angles-deg", "0,NaN,0,0,0"],
            "`NaN` is not a finite number",
        ),
        (
            &["fk", "--angles-deg", "0,0,inf,0,0"],
            "`inf` is not a finite number",
        ),
        (
            &["fk", "--leg", "middle", "--angles-deg", "0,0,0,0,0"],
            "valid: right, left",
        ),
        (&["fk"], "--angles-deg"),
        (&["teleport"], "unrecognized subcommand"),
    ];
    for (args, expected) in cases {
        let (code, stdout, stderr) = screwkin(args);
        assert_ne!(code, 0, "{args:?}");
        assert!(stdout.is_empty(), "{args:?}: {stdout}");
        assert_eq!(
            stderr.trim_end().lines().count(),
            1,
            "{args:?}: one line, got {stderr:?}"
        );
        assert!(stderr.contains(expected), "{args:?}: {stderr}");
        assert!(!stderr.contains("panicked"));
    }
}

#[test]
fn ik_json_has_the_documented_fields() {
    for method in [
        "pk1",
        "lateral",
        "sagittal2",
        "sagittal2-fixpoint",
        "sagittal3-fixpoint",
    ] {
        let target = if method == "pk1" || method == "lateral" {
            arg("4.1.1")
        } else {
            arg("4.2.3")
        };
        let (code, stdout, stderr) =
            screwkin(&["ik", "--method", method, "--target", &target, "--json"]);
        assert_eq!(code, 0, "{method}: {stderr}");
        let v: serde_json::Value = serde_json::from_str(stdout.trim()).unwrap();
        assert_eq!(v["angles_deg"].as_array().unwrap().len(), 5);
        assert_eq!(v["foot"].as_array().unwrap().len(), 4);
        assert!(v["position_error"].as_f64().is_some());
        assert!(v["iterations"].as_u64().unwrap() >= 1);
        assert!(v["reached"].is_boolean());
        let status = v["status"].as_str().unwrap();
        let expected = match method {
            "sagittal2" => "single_pass",
            "pk1" | "lateral" => "exact",
            _ => "converged",
        };
        assert_eq!(status, expected, "{method}");
        assert!(v["clamped"].is_array());
        assert!(v.get("converged").is_none());
    }
    let (_, stdout, _) = screwkin(&[
        "ik",
        "--method",
        "sagittal2-fixpoint",
        "--target",
        &arg("4.2.5"),
        "--json",
    ]);
    let v: serde_json::Value = serde_json::from_str(stdout.trim()).unwrap();
    assert!(v["position_error"].as_f64().unwrap() < 1e-9);
    assert!((v["angles_deg"][1].as_f64().unwrap() - 49.807429).abs() < 1e-5);
}

#[test]
fn ik_with_limits_reports_the_clamped_joint_and_an_unreachable_target_is_a_result() {
    let (code, stdout, _) = screwkin(&[
        "ik",
        "--method",
        "lateral",
        "--target",
        &arg("4.2.1"),
        "--limits",
        "--json",
    ]);
    assert_eq!(code, 0);
    let v: serde_json::Value = serde_json::from_str(stdout.trim()).unwrap();
    assert_eq!(v["clamped"], serde_json::json!([4]));
    assert!((v["angles_deg"][4].as_f64().unwrap() - 45.0).abs() < 1e-9);
    let (code, stdout, _) = screwkin(&[
        "ik",
        "--method",
        "sagittal3-fixpoint",
        "--target",
        "2.5,40,-10",
        "--json",
    ]);
    assert_eq!(code, 0);
    let v: serde_json::Value = serde_json::from_str(stdout.trim()).unwrap();
    assert!(v["position_error"].as_f64().unwrap() > 1.0);
}

#[test]
fn step_json_is_one_object_per_position_with_axis_points() {
    let (code, stdout, stderr) = screwkin(&["step", "--positions", &walk_arg(3), "--json"]);
    assert_eq!(code, 0, "{stderr}");
    let v: serde_json::Value = serde_json::from_str(stdout.trim()).unwrap();
    let a = v.as_array().unwrap();
    assert_eq!(a.len(), 3);
    // Thesis eq. [106]: the first step's increments.
    let inc: Vec<String> = (1..4)
        .map(|i| format!("{:.4}", a[0]["angles_deg"][i].as_f64().unwrap()))
        .collect();
    assert_eq!(inc, ["14.1219", "-31.7245", "17.6026"]);
    for s in a {
        assert_eq!(s["axis_points"].as_array().unwrap().len(), 5);
        assert_eq!(s["status"], "converged");
        assert_eq!(s["reached"], true);
    }
}

#[test]
fn ik_and_step_bad_input_gives_one_line() {
    let cases: [(&[&str], &str); 6] = [
        (
            &["ik", "--method", "teleport", "--target", "1,2,3"],
            "possible values",
        ),
        (
            &["ik", "--method", "pk1", "--target", "1,2"],
            "got 2 value(s)",
        ),
        (
            &["ik", "--method", "pk1", "--target", "1,nan,2"],
            "not a finite number",
        ),
        (&["ik", "--method", "pk1"], "--target"),
        (&["step", "--positions", "1,2,3;4,5"], "got 2 value(s)"),
        (&["step", "--positions", ";"], "no position given"),
    ];
    for (args, expected) in cases {
        let (code, stdout, stderr) = screwkin(args);
        assert_ne!(code, 0, "{args:?}");
        assert!(stdout.is_empty());
        assert_eq!(stderr.trim_end().lines().count(), 1, "{args:?}: {stderr:?}");
        assert!(stderr.contains(expected), "{args:?}: {stderr}");
    }
}

#[test]
fn plot_writes_a_figure_and_rejects_bad_input_in_one_line() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("leg.svg");
    let (code, _, stderr) = screwkin(&[
        "plot",
        "--method",
        "sagittal2",
        "--target",
        &arg("4.2.3"),
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{stderr}");
    assert!(std::fs::read_to_string(&out)
        .unwrap()
        .contains("projection on Y-Z"));
    let png = dir.path().join("leg.png");
    let (code, _, _) = screwkin(&[
        "plot",
        "--angles-deg",
        "0,30,-60,30,0",
        "--out",
        png.to_str().unwrap(),
    ]);
    assert_eq!(code, 0);
    assert!(std::fs::metadata(&png).unwrap().len() > 10_000);
    let cases: [(&[&str], &str); 3] = [
        (&["plot"], "give either --angles-deg"),
        (&["plot", "--angles-deg", "1,2"], "got 2 value(s)"),
        (
            &["plot", "--angles-deg", "0,0,0,0,0", "--out", "x.jpg"],
            "must end in .png or .svg",
        ),
    ];
    for (args, expected) in cases {
        let (code, stdout, stderr) = screwkin(args);
        assert_ne!(code, 0, "{args:?}");
        assert!(stdout.is_empty());
        assert_eq!(stderr.trim_end().lines().count(), 1, "{args:?}: {stderr:?}");
        assert!(stderr.contains(expected), "{args:?}: {stderr}");
    }
}

/// The measured failures, each now an honest answer or one clear line.
#[test]
fn the_measured_failures_are_honest_now() {
    let json = |args: &[&str]| {
        let (code, stdout, stderr) = screwkin(args);
        assert_eq!(code, 0, "{args:?}: {stderr}");
        serde_json::from_str::<serde_json::Value>(stdout.trim()).unwrap()
    };
    // PK1 on a point it cannot reach: least squares, not reached.
    let v = json(&["ik", "--method", "pk1", "--target", "2.5,0,-4", "--json"]);
    assert_eq!(
        (v["reached"].as_bool(), v["status"].as_str()),
        (Some(false), Some("least_squares"))
    );
    assert!((v["position_error"].as_f64().unwrap() - 15.0).abs() < 1e-9);
    // The fix-point on an unreachable target: never "converged" and reached.
    let v = json(&[
        "ik",
        "--method",
        "sagittal2-fixpoint",
        "--target",
        "2.5,0,-40",
        "--json",
    ]);
    assert_eq!(v["reached"], false);
    assert_ne!(v["status"], "converged");
    assert_ne!(v["status"], "exact");
    // Clamping that misses the target says so.
    let v = json(&[
        "ik", "--method", "lateral", "--target", "21,0,-1", "--limits", "--json",
    ]);
    if v["reached"] == false && !v["clamped"].as_array().unwrap().is_empty() {
        assert_eq!(v["status"], "clamped");
    }
    // Absurd magnitudes: one readable line, exit 1.
    for args in [
        &["ik", "--method", "pk1", "--target", "1e200,0,0", "--json"][..],
        &[
            "ik",
            "--method",
            "newton",
            "--target",
            "1e200,0,0",
            "--json",
        ][..],
        &["fk", "--angles-deg", "1e300,0,0,0,0"][..],
    ] {
        let (code, stdout, stderr) = screwkin(args);
        assert_eq!(code, 1, "{args:?}");
        assert!(stdout.is_empty());
        assert_eq!(stderr.trim_end().lines().count(), 1, "{stderr}");
        assert!(stderr.len() < 300 && stderr.contains("domain"), "{stderr}");
    }
    // No subcommand: one line, exit 2.
    let (code, _, stderr) = screwkin::<&str>(&[]);
    assert_eq!(code, 2);
    assert_eq!(stderr.trim_end().lines().count(), 1, "{stderr}");
    assert!(stderr.contains("a subcommand is required"), "{stderr}");
}

/// All five joints: the JSON of the other methods plus every branch; one branch is the
/// answer, and each branch's forward kinematics reaches the target with a level sole.
#[test]
fn full5_prints_its_branches_and_reaches_with_a_level_sole() {
    let leg = robonova_leg::<Nalgebra<f64>>(Side::Right);
    let q = [-0.2, 0.4, -0.9, 0.5, 0.2];
    let target: [f64; 3] = (*leg.fk_space(&q).unwrap().translation()).into();
    let arg = target.map(|x| x.to_string()).join(",");
    let (code, stdout, stderr) = screwkin(&["ik", "--method", "full5", "--target", &arg, "--json"]);
    assert_eq!(code, 0, "{stderr}");
    let v: serde_json::Value = serde_json::from_str(stdout.trim()).unwrap();
    assert_eq!(v["reached"], true);
    assert_eq!(v["status"], "exact");
    let branches = v["branches"].as_array().unwrap();
    assert!(!branches.is_empty() && branches.len() <= 4);
    assert!(branches.contains(&v["angles_deg"]));
    let exact = v["branches_exact"].as_array().unwrap();
    assert_eq!(exact.len(), branches.len());
    for (b, e) in branches.iter().zip(exact) {
        if e != true {
            continue;
        }
        let q: Vec<f64> = b
            .as_array()
            .unwrap()
            .iter()
            .map(|a| a.as_f64().unwrap().to_radians())
            .collect();
        let g = leg.fk_space(&q).unwrap();
        assert!((g.translation() - nalgebra::Vector3::from(target)).norm() < 1e-9);
        assert!(g.rotation().angle() < 1e-9, "the sole is level");
    }
    // A sole turned about the vertical is out of the leg's reach: least squares, said.
    let (_, stdout, _) = screwkin(&[
        "ik",
        "--method",
        "full5",
        "--target",
        &arg,
        "--sole-rpy-deg",
        "0,0,20",
        "--json",
    ]);
    let v: serde_json::Value = serde_json::from_str(stdout.trim()).unwrap();
    assert_eq!(v["reached"], false);
    assert!(v["orientation_error"].as_f64().unwrap() > 0.1);
    // The option belongs to full5.
    let (code, _, stderr) = screwkin(&[
        "ik",
        "--method",
        "pk1",
        "--target",
        &arg,
        "--sole-rpy-deg",
        "0,0,0",
    ]);
    assert_eq!(code, 1, "{stderr}");
}
