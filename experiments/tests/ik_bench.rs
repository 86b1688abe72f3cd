//! `screwkin ik-bench`: the same targets for the same seed, successes the benchmark's own
//! forward kinematics confirms, and bad input refused in one line.

mod common;
use common::screwkin;
use screwkin::prelude::*;
use screwkin_experiments::ik_bench::{self, BenchConfig};

fn iiwa() -> (String, ChainF64) {
    let file = concat!(env!("CARGO_MANIFEST_DIR"), "/robots/kuka_iiwa.urdf").to_string();
    let chain = ChainF64::from_urdf_file(&file, "lbr_iiwa_link_0", "lbr_iiwa_link_7").unwrap();
    (file, chain)
}

#[test]
fn the_targets_are_the_seeds_and_successes_are_confirmed() {
    let (file, chain) = iiwa();
    let dir = tempfile::tempdir().unwrap();
    let run = |seed: &str, out: &std::path::Path| {
        let (code, stdout, stderr) = screwkin(&[
            "ik-bench",
            "--urdf",
            &file,
            "--base",
            "lbr_iiwa_link_0",
            "--tip",
            "lbr_iiwa_link_7",
            "--samples",
            "12",
            "--seed",
            seed,
            "--methods",
            "newton,restarts",
            "--out",
            out.to_str().unwrap(),
        ]);
        assert_eq!(code, 0, "{stderr}");
        assert!(stdout.starts_with("method,samples,solve_rate"), "{stdout}");
        std::fs::read_to_string(out.join("targets.csv")).unwrap()
    };
    let a = run("3", &dir.path().join("a"));
    let b = run("3", &dir.path().join("b"));
    let c = run("4", &dir.path().join("c"));
    assert_eq!(a, b);
    assert_ne!(a, c);
    assert_eq!(a.lines().count(), 13);
    // Every target's configuration is within the limits and its pose is its forward
    // kinematics (read back from the CSV).
    for line in a.lines().skip(1) {
        let v: Vec<f64> = line
            .split(',')
            .skip(1)
            .map(|x| x.parse().unwrap())
            .collect();
        let (q, pose) = v.split_at(chain.dof());
        assert!(chain.within_limits(q).unwrap());
        let g = chain.fk_space(q).unwrap();
        let p = g.translation();
        assert!((p.x - pose[0]).abs() + (p.y - pose[1]).abs() + (p.z - pose[2]).abs() < 1e-15);
    }
    // The library's run on its own targets: each success the methods claim is one the
    // benchmark's judgement confirms, and the solve rate counts the confirmed ones.
    let targets = ik_bench::targets(&chain, 20, 11).unwrap();
    let config = BenchConfig {
        samples: 20,
        seed: 11,
        methods: ik_bench::parse_methods("newton,dls,qp,restarts").unwrap(),
        timeout_ms: 5.0,
        tolerance: 1e-5,
    };
    for row in ik_bench::run(&chain, &targets, &config).unwrap() {
        assert_eq!(row.false_claims, 0, "{row:?}");
        let solved = row.samples - row.failures.len();
        assert!((row.solve_rate - solved as f64 / 20.0).abs() < 1e-12);
        assert!(row.failures.iter().all(|&(_, e)| e > 1e-5), "{row:?}");
    }
    // The judgement itself: the drawn configuration solves its own target; one 1e-3 rad
    // away does not; one outside the limits is not within them.
    let t = &targets[0];
    assert!(ik_bench::judge(&chain, &t.q, &t.pose, 1e-5).0);
    let mut off = t.q.clone();
    off[3] += 1e-3;
    assert!(!ik_bench::judge(&chain, &off, &t.pose, 1e-5).0);
    // Joint 6 turns the flange about its own axis: the tip's position stays, its orientation
    // does not, and the judgement sees it.
    let mut turned = t.q.clone();
    turned[6] += 1e-3;
    let g = chain.fk_space(&turned).unwrap();
    assert!((g.translation() - t.pose.translation()).norm() < 1e-12);
    assert!(!ik_bench::judge(&chain, &turned, &t.pose, 1e-5).0);
    let mut out = t.q.clone();
    out[0] = chain.joints()[0].upper + 0.1;
    assert!(!ik_bench::judge(&chain, &out, &t.pose, 1e-5).1);
}

#[test]
fn bad_input_is_one_line_and_exit_one() {
    let (file, _) = iiwa();
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().to_str().unwrap().to_string();
    for (flag, value, says) in [
        ("--samples", "0", "--samples"),
        ("--tolerance", "nan", "--tolerance"),
        ("--timeout-ms", "-1", "--timeout-ms"),
        ("--methods", "simplex", "simplex"),
        ("--methods", "newton,dls,newton", "given twice"),
        ("--tolerance", "1e300", "1e300 is not"),
        // The iiwa's wrist axes meet, its sixth joint is not a six-joint leg's ankle: the
        // closed form refuses the robot, and the run stops saying which method and why.
        (
            "--methods",
            "newton,six-joint-leg",
            "--methods six-joint-leg: target 0",
        ),
        ("--tip", "hand", "hand"),
    ] {
        let mut args = vec![
            "ik-bench",
            "--urdf",
            &file,
            "--base",
            "lbr_iiwa_link_0",
            "--tip",
            "lbr_iiwa_link_7",
            "--out",
            &out,
        ];
        if flag == "--tip" {
            args[6] = value;
        } else {
            args.extend([flag, value]);
        }
        let (code, stdout, stderr) = screwkin(&args);
        assert!(code == 1 || code == 2, "{flag} {value}: {code} {stderr}");
        assert!(stdout.is_empty(), "{flag}: {stdout}");
        assert_eq!(stderr.lines().count(), 1, "{flag}: {stderr}");
        assert!(stderr.contains(says), "{flag}: {stderr}");
    }
}

/// A peer's file is judged only when it answers every target once, by its integer index.
#[test]
fn a_peer_file_answers_each_target_once() {
    let (_, chain) = iiwa();
    let targets = ik_bench::targets(&chain, 3, 5).unwrap();
    let row = |k: &str, q: &[f64]| {
        let q: Vec<String> = q.iter().map(|x| x.to_string()).collect();
        format!("{k},1,0.001,{}\n", q.join(","))
    };
    let header = "index,claimed,seconds,q0,q1,q2,q3,q4,q5,q6\n";
    let good: String = header.to_string()
        + &row("0", &targets[0].q)
        + &row("1", &targets[1].q)
        + &row("2", &targets[0].q);
    let r = ik_bench::judge_peer(&chain, &targets, "p", &good, 1e-5).unwrap();
    // Target 2 answered with target 0's angles: a claim the judgement rejects.
    assert_eq!((r.failures.len(), r.false_claims), (1, 1));
    assert!((r.solve_rate - 2.0 / 3.0).abs() < 1e-12);
    for bad in [
        header.to_string()
            + &row("0", &targets[0].q)
            + &row("0", &targets[0].q)
            + &row("1", &targets[1].q),
        header.to_string()
            + &row("0.5", &targets[0].q)
            + &row("1", &targets[1].q)
            + &row("2", &targets[2].q),
        header.to_string()
            + &row("3", &targets[0].q)
            + &row("1", &targets[1].q)
            + &row("2", &targets[2].q),
        header.to_string() + &row("0", &targets[0].q),
    ] {
        assert!(
            ik_bench::judge_peer(&chain, &targets, "p", &bad, 1e-5).is_err(),
            "{bad}"
        );
    }
}

/// The audit of rejected claims, on answers built to fall under each hypothesis: (a) joint 1
/// just past its URDF limit 2.09439510239 but inside its f32 rounding 2.094395160675049, the
/// pose exact; (b) the base joint turned 1.2e-5 rad on a target whose wrist is tilted 45
/// degrees, so that the rotation error is (0, 0, 1.2e-5) in the base frame (beyond 1e-5) and
/// (-0.85, 0, 0.85) 1e-5 in the target's frame (within it); (c) an answer 1e-3 rad off,
/// which no rule accepts.
#[test]
fn each_rejected_claim_is_classified_by_its_hypothesis() {
    let (_, chain) = iiwa();
    let target = |q: Vec<f64>| ik_bench::Target {
        pose: chain.fk_space(&q).unwrap(),
        q,
    };
    let mut qa = vec![0.3, 2.09439513, -0.4, 1.0, 0.2, -0.5, 0.1];
    let qb = vec![0.0, 0.0, 0.0, 0.0, 0.0, std::f64::consts::FRAC_PI_4, 0.0];
    let qc = vec![0.5, -0.6, 0.7, -0.8, 0.9, -1.0, 1.1];
    let targets = vec![target(qa.clone()), target(qb.clone()), target(qc.clone())];
    let mut answers = String::from("index,claimed,seconds,q0,q1,q2,q3,q4,q5,q6\n");
    let mut b = qb.clone();
    b[0] += 1.2e-5;
    let mut c = qc.clone();
    c[3] += 1e-3;
    for (k, q) in [&qa, &b, &c].iter().enumerate() {
        let v: Vec<String> = q.iter().map(|x| format!("{x:?}")).collect();
        answers += &format!("{k},1,0.0001,{}\n", v.join(","));
    }
    let r = ik_bench::judge_peer(&chain, &targets, "p", &answers, 1e-5).unwrap();
    assert_eq!(r.false_claims, 3);
    assert_eq!((r.audit.outside_limits, r.audit.pass_own_rule), (1, 1));
    assert_eq!(
        (r.audit.beyond_tolerance, r.audit.within_in_target_frame),
        (2, 1)
    );
    assert_eq!(r.solve_rate, 0.0);
    assert!((r.solve_rate_own_rule - 2.0 / 3.0).abs() < 1e-12);
    // The same answers within the limits and the tolerance: accepted by both rules.
    qa[1] = 2.0;
    let targets = vec![target(qa.clone())];
    let v: Vec<String> = qa.iter().map(|x| format!("{x:?}")).collect();
    let one = format!(
        "index,claimed,seconds,q0,q1,q2,q3,q4,q5,q6\n0,1,0.0001,{}\n",
        v.join(",")
    );
    let r = ik_bench::judge_peer(&chain, &targets, "p", &one, 1e-5).unwrap();
    assert_eq!(
        (r.false_claims, r.solve_rate, r.solve_rate_own_rule),
        (0, 1.0, 1.0)
    );
}
