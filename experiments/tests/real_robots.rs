//! The real-robot comparison and the full-pose `ik --urdf`: the committed robot list loads,
//! the two phases agree on the targets, a peer's answers are judged by our FK and the URDF
//! limits with each rejection tested against its hypothesis, and bad input is refused in
//! one line with exit 1.

mod common;
use common::screwkin;
use screwkin::prelude::*;
use screwkin_experiments::ik_bench::{self, BenchConfig, BenchMethod, ClosedForm};
use screwkin_experiments::real_robots::{self, Side};

const ROBOTS: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/robots");

fn config(samples: usize, methods: &str) -> BenchConfig {
    BenchConfig {
        samples,
        seed: 21,
        methods: ik_bench::parse_methods(methods).unwrap(),
        timeout_ms: 5.0,
        tolerance: 1e-5,
    }
}

/// Every robot of robots.csv loads, with the joints the issue names, and each closed form
/// solves its robot's targets (drawn here with another seed than the report's).
#[test]
fn the_committed_robots_load_and_their_closed_forms_solve_them() {
    let robots = real_robots::robots(ROBOTS.as_ref()).unwrap();
    let names: Vec<&str> = robots.iter().map(|r| r.name.as_str()).collect();
    assert_eq!(
        names,
        [
            "kuka_iiwa",
            "franka_panda",
            "xarm6",
            "a1_front_right_leg",
            "robonova_right_leg",
            "humanoid_leg6"
        ]
    );
    for r in &robots {
        let chain = ChainF64::from_urdf_file(&r.urdf, &r.base, &r.tip).unwrap();
        // The general method's claimed successes are confirmed by the benchmark's own FK and
        // the limits on every robot (false_claims counts the ones that are not).
        let targets = ik_bench::targets(&chain, 20, 78).unwrap();
        let row = &ik_bench::run(&chain, &targets, &config(20, "restarts")).unwrap()[0];
        assert_eq!(row.false_claims, 0, "{}: {:?}", r.name, row.failures);
        let Some(c) = r.closed_form else { continue };
        let targets = ik_bench::targets(&chain, 40, 77).unwrap();
        let cfg = BenchConfig {
            methods: vec![BenchMethod::Closed(c)],
            ..config(40, "newton")
        };
        let row = &ik_bench::run(&chain, &targets, &cfg).unwrap()[0];
        assert_eq!(
            row.solve_rate,
            1.0,
            "{} by {}: {:?}",
            r.name,
            c.name(),
            row.failures
        );
        assert_eq!(row.false_claims, 0);
    }
    let closed: Vec<_> = robots.iter().filter_map(|r| r.closed_form).collect();
    assert_eq!(closed.len(), 4);
    assert!(ClosedForm::ALL.iter().all(|c| closed.contains(c)));
}

/// The two phases: targets written, then the report (no peer files: no peer rows, said so);
/// targets of another seed are refused.
#[test]
fn the_report_reads_the_targets_it_wrote_and_refuses_stale_ones() {
    let all = real_robots::robots(ROBOTS.as_ref()).unwrap();
    let robots: Vec<_> = all
        .into_iter()
        .filter(|r| r.name == "a1_front_right_leg")
        .collect();
    let work = tempfile::tempdir().unwrap();
    let cfg = config(6, "newton,restarts");
    real_robots::write_targets(&robots, work.path(), &cfg).unwrap();
    let reports = real_robots::report(&robots, work.path(), &cfg).unwrap();
    let r = &reports[0];
    let methods: Vec<&str> = r.rows.iter().map(|(_, m)| m.method.as_str()).collect();
    assert_eq!(methods, ["newton", "restarts", "three-joint-leg"]);
    assert!(r
        .rows
        .iter()
        .all(|(_, m)| m.false_claims == 0 && m.samples == 6));
    assert!(r.rows.iter().all(|(s, _)| *s != Side::Peer) && r.fk.is_none());
    let md = real_robots::report_md(&reports, &cfg);
    assert!(md.contains("TRAC-IK did not run on this robot"), "{md}");
    let other = BenchConfig { seed: 22, ..cfg };
    let e = real_robots::report(&robots, work.path(), &other).unwrap_err();
    assert!(e.to_string().contains("not the targets of"), "{e}");
}

/// A peer that answers with the drawn configurations, one nudged past a limit by less than
/// the limit's f32 rounding (which moves its pose), and KDL's FK a nanometre off: the report
/// rejects that one claim, explains it by neither hypothesis, and finds the nanometre.
#[test]
fn a_peers_answers_are_judged_and_its_rejections_explained() {
    let all = real_robots::robots(ROBOTS.as_ref()).unwrap();
    let robots: Vec<_> = all.into_iter().filter(|r| r.name == "kuka_iiwa").collect();
    let r = &robots[0];
    let chain = ChainF64::from_urdf_file(&r.urdf, &r.base, &r.tip).unwrap();
    let work = tempfile::tempdir().unwrap();
    let cfg = config(8, "newton");
    real_robots::write_targets(&robots, work.path(), &cfg).unwrap();
    let targets = ik_bench::targets(&chain, 8, 21).unwrap();
    let dir = work.path().join("kuka_iiwa");
    let mut answers = String::from("index,claimed,seconds,q0,q1,q2,q3,q4,q5,q6\n");
    let mut fk = String::from("index,x,y,z,r00,r01,r02,r10,r11,r12,r20,r21,r22\n");
    for (k, t) in targets.iter().enumerate() {
        let mut q = t.q.clone();
        if k == 0 {
            // Joint 1's upper limit 2.09439510239 is 2.094395160675049 as an f32.
            q[1] = 2.09439513;
        }
        let row: Vec<String> = q.iter().map(|x| format!("{x:?}")).collect();
        answers += &format!("{k},1,0.0002,{}\n", row.join(","));
        let g = chain.fk_space(&t.q).unwrap();
        let p = g.translation();
        let m = g.rotation().matrix();
        let mut v = vec![p.x + 1e-9, p.y, p.z];
        v.extend((0..3).flat_map(|i| (0..3).map(move |j| m[(i, j)])));
        let v: Vec<String> = v.iter().map(|x| format!("{x:?}")).collect();
        fk += &format!("{k},{}\n", v.join(","));
    }
    std::fs::write(dir.join("trac_ik_speed.csv"), answers).unwrap();
    std::fs::write(dir.join("kdl_fk.csv"), fk).unwrap();
    let lower: Vec<String> = chain
        .joints()
        .iter()
        .map(|j| format!("{:?}", j.lower as f32 as f64))
        .collect();
    let upper: Vec<String> = chain
        .joints()
        .iter()
        .map(|j| format!("{:?}", j.upper as f32 as f64))
        .collect();
    std::fs::write(
        dir.join("trac_ik_boundary.csv"),
        format!(
            "what,seconds\nmedian fk call through python,2e-06\nlower limits as TRAC-IK reads them,{}\nupper limits as TRAC-IK reads them,{}\n",
            lower.join(" "),
            upper.join(" ")
        ),
    )
    .unwrap();
    let reports = real_robots::report(&robots, work.path(), &cfg).unwrap();
    let rep = &reports[0];
    let (side, peer) = rep.rows.last().unwrap();
    assert_eq!(*side, Side::Peer);
    // Target 0's answer is outside the URDF limit and, its joint 1 moved, off the pose: a
    // rejected claim that neither hypothesis explains (TRAC-IK's own rule rejects it too).
    assert_eq!(peer.false_claims, 1);
    assert_eq!(peer.audit.outside_limits, 1);
    assert_eq!(peer.audit.pass_own_rule, 0);
    assert_eq!(peer.solve_rate, 7.0 / 8.0);
    assert_eq!(peer.solve_rate_own_rule, 7.0 / 8.0);
    assert!(rep.peer_limits_agree);
    let f = rep.fk.unwrap();
    assert_eq!(f.configurations, 8);
    assert!(
        (f.position - 1e-9).abs() < 1e-12 && f.rotation < 1e-12,
        "{f:?}"
    );
    let csv = real_robots::report_csv(&reports);
    let fields = csv.lines().next().unwrap().split(',').count();
    assert!(csv.lines().all(|l| l.split(',').count() == fields), "{csv}");
    let line = csv.lines().find(|l| l.contains("trac_ik_speed")).unwrap();
    // mean 200 us, boundary 2 us: 198 less the boundary.
    assert!(line.contains(",200.0,200.0,200.0,2.0,198.0,"), "{line}");
    let md = real_robots::report_md(&reports, &cfg);
    assert!(md.contains("TRAC-IK read the URDF's limits"), "{md}");
    // The Panda quirk: a peer that read every limit as [0, 0] is reported as not comparable.
    let zeros = ["0.0"; 7].join(" ");
    std::fs::write(
        dir.join("trac_ik_boundary.csv"),
        format!(
            "what,seconds\nmedian fk call through python,2e-06\nlower limits as TRAC-IK reads them,{zeros}\nupper limits as TRAC-IK reads them,{zeros}\n"
        ),
    )
    .unwrap();
    let reports = real_robots::report(&robots, work.path(), &cfg).unwrap();
    assert!(!reports[0].peer_limits_agree);
    let md = real_robots::report_md(&reports, &cfg);
    assert!(
        md.contains("not the URDF's") && md.contains("not comparable"),
        "{md}"
    );
}

/// The target frame's error twist: a base-frame offset (1, 1, 0) 1e-5 seen from a target
/// turned 45 degrees about z is (sqrt 2, 0, 0) 1e-5 there.
#[test]
fn the_target_frame_error_rotates_the_offset() {
    let r = SO3F64::from_axis_angle([0.0, 0.0, 1.0], std::f64::consts::FRAC_PI_4).unwrap();
    let target = SE3F64::from_parts(r.clone(), nalgebra::Vector3::new(0.1, 0.2, 0.3));
    let pose = SE3F64::from_parts(r, nalgebra::Vector3::new(0.1 + 1e-5, 0.2 + 1e-5, 0.3));
    let e = ik_bench::target_frame_error(&pose, &target);
    assert!((e - 2f64.sqrt() * 1e-5).abs() < 1e-15, "{e:e}");
}

fn iiwa_args() -> Vec<String> {
    let file = format!("{ROBOTS}/kuka_iiwa.urdf");
    [
        "--urdf",
        &file,
        "--base",
        "lbr_iiwa_link_0",
        "--tip",
        "lbr_iiwa_link_7",
    ]
    .iter()
    .map(|s| s.to_string())
    .collect()
}

/// `ik --urdf --target-pose` by every general method and the arm's closed form: the tip
/// pose printed is the target (checked here from the quaternion), within the limits.
#[test]
fn a_full_pose_target_is_reached_by_every_method() {
    // A pose of the arm: Rz(30 deg) Ry(100 deg), at (0.35, -0.1, 0.65) m.
    let (a, b) = (30f64.to_radians() / 2.0, 100f64.to_radians() / 2.0);
    let q = [
        a.cos() * b.cos(),
        -a.sin() * b.sin(),
        a.cos() * b.sin(),
        a.sin() * b.cos(),
    ];
    let pose = format!("0.35,-0.1,0.65,{},{},{},{}", q[0], q[1], q[2], q[3]);
    let r = SO3F64::from_quaternion_wxyz(q).unwrap();
    for method in ["newton", "dls", "qp", "restarts", "srs-arm"] {
        let mut args = vec!["ik".to_string()];
        args.extend(iiwa_args());
        args.extend(
            [
                "--method",
                method,
                "--limits",
                "--json",
                "--target-pose",
                &pose,
            ]
            .map(String::from),
        );
        let (code, out, err) = screwkin(&args);
        assert_eq!(code, 0, "{method}: {err}");
        let v: serde_json::Value = serde_json::from_str(&out).unwrap();
        let tip: Vec<Vec<f64>> = serde_json::from_value(v["tip"].clone()).unwrap();
        let m = r.matrix();
        for i in 0..3 {
            for j in 0..3 {
                assert!((tip[i][j] - m[(i, j)]).abs() < 2e-5, "{method}: {tip:?}");
            }
        }
        for (i, x) in [0.35, -0.1, 0.65].iter().enumerate() {
            assert!((tip[i][3] - x).abs() <= 1e-5, "{method}: {tip:?}");
        }
        assert_eq!(v["reached"], true, "{method}");
        assert_eq!(v["within_limits"], true, "{method}");
        assert_eq!(v["tolerance"], 1e-5, "{method}");
        // The printed angles, by this test's own FK and the URDF's limits.
        let chain = ChainF64::from_urdf_file(
            format!("{ROBOTS}/kuka_iiwa.urdf"),
            "lbr_iiwa_link_0",
            "lbr_iiwa_link_7",
        )
        .unwrap();
        let angles = common::angles_rad(&v);
        let g = chain.fk_space(&angles).unwrap();
        let dp = (g.translation() - nalgebra::Vector3::new(0.35, -0.1, 0.65)).norm();
        let dr = r.inverse().compose(g.rotation()).angle();
        assert!(dp < 2e-5 && dr < 2e-5, "{method}: {dp:e} m, {dr:e} rad");
        for (j, x) in chain.joints().iter().zip(&angles) {
            // Degrees printed to full precision: within the limits up to that rounding.
            assert!(
                j.lower - 1e-12 <= *x && *x <= j.upper + 1e-12,
                "{method}: {x} outside {j:?}"
            );
        }
    }
}

/// A quaternion typed to six decimals (norm 1 + 3e-7) is accepted and normalised; `restarts`
/// keeps the limits without `--limits`.
#[test]
fn a_six_decimal_quaternion_is_accepted_and_restarts_keeps_the_limits() {
    let chain = ChainF64::from_urdf_file(
        format!("{ROBOTS}/kuka_iiwa.urdf"),
        "lbr_iiwa_link_0",
        "lbr_iiwa_link_7",
    )
    .unwrap();
    let g = chain
        .fk_space(&[0.4, 0.9, -0.3, -1.1, 0.5, 0.8, -0.2])
        .unwrap();
    let p = g.translation();
    let q = g.rotation().to_unit_quaternion();
    let pose = format!(
        "{:.6},{:.6},{:.6},{:.6},{:.6},{:.6},{:.6}",
        p.x, p.y, p.z, q.w, q.i, q.j, q.k
    );
    let mut args = vec!["ik".to_string()];
    args.extend(iiwa_args());
    args.extend(["--method", "restarts", "--json", "--target-pose", &pose].map(String::from));
    let (code, out, err) = screwkin(&args);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["limits"], "enforced");
    assert_eq!(v["reached"], true);
}

/// Bad poses and URDFs: one line on stderr naming the problem, exit 1, nothing on stdout.
#[test]
fn bad_poses_and_urdfs_are_refused_in_one_line() {
    let dir = tempfile::tempdir().unwrap();
    let iiwa = std::fs::read_to_string(format!("{ROBOTS}/kuka_iiwa.urdf")).unwrap();
    let start = iiwa.find("<limit").unwrap();
    let end = start + iiwa[start..].find("/>").unwrap() + 2;
    let no_limits = dir.path().join("no_limits.urdf");
    std::fs::write(&no_limits, format!("{}{}", &iiwa[..start], &iiwa[end..])).unwrap();
    let no_limits = no_limits.to_str().unwrap().to_string();
    let mut cases: Vec<(Vec<String>, &str)> = Vec::new();
    let pose = |p: &str| {
        ["--method", "dls", "--target-pose", p]
            .map(String::from)
            .to_vec()
    };
    cases.push((pose("0.3,0.2,0.7,1,1,0,0"), "has norm 1.414"));
    cases.push((pose("0.3,0.2,0.7,1.00002,0,0,0"), "within 1e-5 of 1"));
    cases.push((
        ["--method", "srs-arm", "--target", "0.3,0.2,0.7"]
            .map(String::from)
            .to_vec(),
        "--method srs-arm: the number of pose components",
    ));
    cases.push((pose("0.3,0.2,0.7,0,0,0,0"), "has norm 0"));
    cases.push((pose("0.3,NaN,0.7,1,0,0,0"), "not a finite number"));
    cases.push((pose("0.3,0.2,0.7,1,0,0"), "give 7"));
    cases.push((pose("1e300,0.2,0.7,1,0,0,0"), "domain"));
    cases.push((
        ["--method", "dls"].map(String::from).to_vec(),
        "give one target",
    ));
    cases.push((
        [
            "--method",
            "dls",
            "--target-xyz-rpy-deg",
            "0.3,0.2,0.7,0,inf,0",
        ]
        .map(String::from)
        .to_vec(),
        "not a finite number",
    ));
    cases.push((
        [
            "--method",
            "three-joint-leg",
            "--target-pose",
            "0.3,0.2,0.7,1,0,0,0",
        ]
        .map(String::from)
        .to_vec(),
        "--method three-joint-leg: expected 3 revolute joints",
    ));
    cases.push((
        [
            "--method",
            "dls",
            "--timeout-ms",
            "3",
            "--target-pose",
            "0.3,0.2,0.7,1,0,0,0",
        ]
        .map(String::from)
        .to_vec(),
        "restarts only",
    ));
    for (extra, expect) in &cases {
        let mut args = vec!["ik".to_string()];
        args.extend(iiwa_args());
        args.extend(extra.iter().cloned());
        let (code, out, err) = screwkin(&args);
        assert_eq!(code, 1, "{args:?}: {err}");
        assert!(
            out.is_empty() && err.lines().count() == 1 && err.contains(expect),
            "{args:?}: {err}"
        );
    }
    let p = ["--method", "dls", "--target-pose", "0.3,0.2,0.7,1,0,0,0"];
    for (urdf, tip, expect) in [
        (
            format!("{ROBOTS}/kuka_iiwa.urdf"),
            "no_such_link",
            "no_such_link",
        ),
        (no_limits.clone(), "lbr_iiwa_link_7", "no <limit>"),
        (
            "missing.urdf".to_string(),
            "lbr_iiwa_link_7",
            "missing.urdf",
        ),
    ] {
        let mut args: Vec<String> = [
            "ik",
            "--urdf",
            &urdf,
            "--base",
            "lbr_iiwa_link_0",
            "--tip",
            tip,
        ]
        .map(String::from)
        .to_vec();
        args.extend(p.map(String::from));
        let (code, out, err) = screwkin(&args);
        assert_eq!(code, 1, "{args:?}: {err}");
        assert!(
            out.is_empty() && err.lines().count() == 1 && err.contains(expect),
            "{args:?}: {err}"
        );
    }
}

/// `ik-real-robots` without peer answers: the report is written to --out (required), and
/// stderr says which robots have no peer rows.
#[test]
fn the_report_without_peer_answers_says_so() {
    let dir = tempfile::tempdir().unwrap();
    let robots = dir.path().join("robots");
    std::fs::create_dir(&robots).unwrap();
    std::fs::copy(format!("{ROBOTS}/a1.urdf"), robots.join("a1.urdf")).unwrap();
    std::fs::write(
        robots.join("robots.csv"),
        "robot,urdf,base,tip,closed_form\nleg,a1.urdf,trunk,FR_toe,three-joint-leg\n",
    )
    .unwrap();
    let work = dir.path().join("work");
    let base = [
        "ik-real-robots",
        "--robots",
        robots.to_str().unwrap(),
        "--work",
        work.to_str().unwrap(),
        "--samples",
        "5",
    ];
    let mut targets = base.to_vec();
    targets.push("--targets-only");
    assert_eq!(screwkin(&targets).0, 0);
    let (code, _, err) = screwkin(&base);
    assert_eq!(code, 2, "--out is required: {err}");
    let out = dir.path().join("out");
    let mut args = base.to_vec();
    args.extend(["--out", out.to_str().unwrap()]);
    let (code, _, err) = screwkin(&args);
    assert_eq!(code, 0, "{err}");
    assert!(
        err.contains("no TRAC-IK answers") && err.contains("leg"),
        "{err}"
    );
    let md = std::fs::read_to_string(out.join("ik_real_robots.md")).unwrap();
    assert!(md.contains("TRAC-IK's answers were not found"), "{md}");
    assert!(out.join("ik_real_robots.svg").exists());
}

/// `ik-real-robots` from an empty folder without the robots: one line, exit 1.
#[test]
fn the_report_without_its_robots_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let work = dir.path().join("work");
    let (code, out, err) = screwkin(&[
        "ik-real-robots",
        "--robots",
        dir.path().to_str().unwrap(),
        "--work",
        work.to_str().unwrap(),
        "--targets-only",
    ]);
    assert_eq!(code, 1, "{err}");
    assert!(
        out.is_empty() && err.lines().count() == 1 && err.contains("robots.csv"),
        "{err}"
    );
}
