//! The command line as a user meets it: hundreds of random malformed or absurd invocations,
//! each run as its own process. None may panic (exit code 101); each exits 0, 1 or 2; a
//! failure prints one line on stderr and nothing on stdout; a JSON answer holds no null,
//! NaN or infinity; and `reached` is what forward kinematics of the printed angles says.

use proptest::prelude::*;
use screwkin::prelude::*;
use screwkin::robonova::model::{robonova_leg, Side};

mod common;
use common::{angles_rad, screwkin};

/// A value as a user might type one: a number of any size, a word, an empty string, a list.
fn value() -> impl Strategy<Value = String> {
    prop_oneof![
        (-40.0..40.0f64).prop_map(|x| format!("{x}")),
        Just("1e300".to_string()),
        Just("-1e308".to_string()),
        Just("1e-320".to_string()),
        Just("nan".to_string()),
        Just("inf".to_string()),
        Just("".to_string()),
        Just("x".to_string()),
        Just("--".to_string()),
        Just("1,2".to_string()),
        Just(";;".to_string()),
        prop::collection::vec(
            prop_oneof![
                (-40.0..40.0f64).prop_map(|x| format!("{x}")),
                Just("1e200".to_string()),
                Just("NaN".to_string())
            ],
            0..7
        )
        .prop_map(|v| v.join(",")),
    ]
}

fn word() -> impl Strategy<Value = String> {
    prop::sample::select(vec![
        "fk",
        "ik",
        "step",
        "--leg",
        "right",
        "left",
        "middle",
        "--angles-deg",
        "--target",
        "--positions",
        "--method",
        "pk1",
        "lateral",
        "sagittal2",
        "sagittal2-fixpoint",
        "sagittal3-fixpoint",
        "qp",
        "newton",
        "dls",
        "closed",
        "--limits",
        "--json",
        "--help",
        "-x",
    ])
    .prop_map(str::to_string)
}

fn invocation() -> impl Strategy<Value = Vec<String>> {
    prop::collection::vec(prop_oneof![2 => word(), 1 => value()], 0..8)
}

fn no_null_or_non_finite(v: &serde_json::Value) -> bool {
    match v {
        serde_json::Value::Null => false,
        serde_json::Value::Number(n) => n.as_f64().is_some_and(f64::is_finite),
        serde_json::Value::Array(a) => a.iter().all(no_null_or_non_finite),
        serde_json::Value::Object(o) => o.values().all(no_null_or_non_finite),
        _ => true,
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    #[test]
    fn random_invocations_never_panic_and_answer_in_one_line(args in invocation()) {
        let (code, stdout, stderr) = screwkin(&args);
        prop_assert!(code == 0 || code == 1 || code == 2, "{args:?}: exit {code}, {stderr}");
        prop_assert!(!stderr.contains("panicked"), "{args:?}: {stderr}");
        if code != 0 {
            prop_assert!(stdout.is_empty(), "{args:?}: {stdout}");
            prop_assert_eq!(stderr.trim_end().lines().count(), 1, "{:?}: {}", args, stderr);
        } else if args.iter().any(|a| a == "--json") && !args.iter().any(|a| a == "--help") {
            let v: serde_json::Value = serde_json::from_str(stdout.trim())
                .map_err(|e| TestCaseError::fail(format!("{args:?}: {e}: {stdout}")))?;
            prop_assert!(no_null_or_non_finite(&v), "{args:?}: {stdout}");
        }
        prop_assert!(!stdout.contains("NaN") && !stdout.contains("inf"), "{args:?}: {stdout}");
    }
}

/// `reached` agrees with forward kinematics of the printed angles, whatever the target:
/// reachable targets (the foot moved by random angles inside the limits) and unreachable ones
/// (far outside the leg's reach).
#[test]
fn reached_is_what_forward_kinematics_says() {
    let leg = robonova_leg::<Nalgebra<f64>>(Side::Right);
    let mut rng_state = 2013u64;
    let mut next = || {
        rng_state = rng_state
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (rng_state >> 11) as f64 / (1u64 << 53) as f64
    };
    let mut targets = vec![
        [2.5, 0.0, -40.0],
        [30.0, 0.0, 0.0],
        [2.5, 25.0, -5.0],
        [2.5, 0.0, -4.0],
    ];
    for _ in 0..6 {
        // Hip pitch, knee, ankle pitch inside their limits; the sole kept level.
        let (a, b) = ((next() - 0.5) * 1.0, -next() * 1.2 - 0.2);
        let q = [0.0, a, b, -(a + b), 0.0];
        targets.push((*leg.fk_space(&q).unwrap().translation()).into());
    }
    for t in targets {
        let arg = t.map(|x| x.to_string()).join(",");
        for method in [
            "sagittal2-fixpoint",
            "sagittal3-fixpoint",
            "closed",
            "newton",
            "dls",
            "qp",
            "pk1",
            "sagittal2",
        ] {
            let args: Vec<String> = ["ik", "--method", method, "--target", &arg, "--json"]
                .iter()
                .map(|s| s.to_string())
                .collect();
            let (code, stdout, stderr) = screwkin(&args);
            assert_eq!(code, 0, "{args:?}: {stderr}");
            let v: serde_json::Value = serde_json::from_str(stdout.trim()).unwrap();
            let q: Vec<f64> = angles_rad(&v);
            let g = leg.fk_space(&q).unwrap();
            let error = (g.translation() - nalgebra::Vector3::from(t)).norm();
            let reached = v["reached"].as_bool().unwrap();
            // Angles printed at full precision: the error recomputed here is the one printed.
            assert!(
                (error - v["position_error"].as_f64().unwrap()).abs() < 1e-9,
                "{args:?}"
            );
            if reached {
                assert!(error < 1e-7, "{args:?} says reached at {error}");
                assert!(["exact", "converged"].contains(&v["status"].as_str().unwrap()));
            } else {
                assert!(
                    error > 1e-9 || v.get("orientation_error").is_some(),
                    "{args:?}: {stdout}"
                );
            }
            // The targets made by forward kinematics of level-sole configurations inside the
            // limits are reached by the methods that solve for the position and the sole.
            let made = t[0] == 2.5
                && t[2] > -30.0
                && t[1].abs() < 20.0
                && t[2] < -4.5
                && t != [2.5, 25.0, -5.0];
            if made && ["sagittal3-fixpoint", "closed", "newton", "dls", "qp"].contains(&method) {
                assert!(
                    reached,
                    "{args:?}: a reachable target not reached: {stdout}"
                );
            }
            let far = t[2] < -30.0 || t[0] > 25.0 || t[1] > 20.0;
            if far {
                assert!(!reached, "{args:?}: an unreachable target reported reached");
                assert_ne!(v["status"], "exact");
                assert_ne!(v["status"], "converged");
            }
        }
    }
}
