//! The bodies of the fuzz targets (`fuzz/`, cargo-fuzz), here so that the regression test
//! (`tests/fuzz_regressions.rs`) replays every input kept in `fuzz/regressions/` through the
//! same code. Each panics on what counts as a crash: a panic inside, an exit code other than
//! 0, 1 or 2, a non-finite number in an `Ok`, or (URDF) an error message holding a control
//! character (a newline or a tab: not one line as printed).

use screwkin::chain::{Chain, Joint};
use screwkin::prelude::*;
use screwkin::robonova::thesis_ik::{self, FixPointOptions};
use screwkin::subproblems::{pk1, pk3, RotationAxis};

type B = Nalgebra<f64>;
type V = nalgebra::Vector3<f64>;

/// The command-line arguments an input stands for: its bytes (lossily UTF-8) split on NUL,
/// at most 12, after the program name; `None` for inputs that name `reproduce` or `plot`
/// (they write files and are not fuzzed).
pub fn cli_args(data: &[u8]) -> Option<Vec<String>> {
    let text = String::from_utf8_lossy(data);
    let mut args: Vec<String> = vec!["screwkin".into()];
    args.extend(text.split('\0').take(12).map(str::to_string));
    if args.iter().any(|a| a == "reproduce" || a == "plot") {
        return None;
    }
    Some(args)
}

/// Runs the command line in process on the input's arguments; panics if its exit code is
/// not 0, 1 or 2. Returns the exit code (`None` for an input not run).
pub fn fuzz_cli(data: &[u8]) -> Option<u8> {
    let args = cli_args(data)?;
    let code = crate::cli::run(args);
    assert!(code <= 2, "exit code {code}");
    Some(code)
}

/// The input read as `f64`s, eight bytes each (little endian; any bit pattern).
pub fn numbers(data: &[u8]) -> Vec<f64> {
    data.chunks(8)
        .map(|c| {
            let mut b = [0u8; 8];
            b[..c.len()].copy_from_slice(c);
            f64::from_le_bytes(b)
        })
        .collect()
}

/// Reads the input as a URDF file and the chain between two of its links: the first line
/// names the base and tip links (`BASE TIP`), the rest is the XML (lossily UTF-8). Panics on
/// a chain whose forward kinematics at 0.1 rad (or length unit) a joint is not finite or
/// fails, and on an error message holding a control character. Returns whether a chain was
/// built.
pub fn fuzz_urdf(data: &[u8]) -> bool {
    // The input's format is written by `urdf_input` (and by fuzz/run.sh for the seeds).
    let text = String::from_utf8_lossy(data);
    let (names, xml) = text.split_once('\n').unwrap_or((&text, ""));
    let mut names = names.split_whitespace();
    let (base, tip) = (names.next().unwrap_or(""), names.next().unwrap_or(""));
    match screwkin::urdf::chain_from_str::<B>(xml, base, tip) {
        Ok(chain) => match chain.fk_space(&vec![0.1; chain.dof()]) {
            Ok(g) => {
                assert!(finite(&g), "{base} -> {tip}: a non-finite pose");
                true
            }
            Err(e) => panic!("{base} -> {tip}: a chain built from the file fails at 0.1: {e}"),
        },
        Err(e) => {
            let message = e.to_string();
            assert!(
                !message.chars().any(char::is_control),
                "not one line: {message:?}"
            );
            false
        }
    }
}

/// The input [`fuzz_urdf`] reads: the line `BASE TIP`, then the file.
pub fn urdf_input(base: &str, tip: &str, xml: &[u8]) -> Vec<u8> {
    [format!("{base} {tip}\n").as_bytes(), xml].concat()
}

fn finite(g: &SE3<B>) -> bool {
    g.rows().iter().flatten().all(|x| x.is_finite())
}

/// Drives the public constructors, the subproblems and the thesis's IK methods with the
/// input's numbers; panics on a non-finite number in an `Ok`.
pub fn fuzz_constructors(data: &[u8]) {
    let x = numbers(data);
    let at = |i: usize| x.get(i).copied().unwrap_or(0.0);
    let p3 = |i: usize| [at(i), at(i + 1), at(i + 2)];
    if let Ok(axis) = RotationAxis::<B>::new(p3(0), p3(3)) {
        if let Ok(s) = pk1(&axis, &V::from(p3(6)), &V::from(p3(9))) {
            assert!(s.theta.is_finite());
        }
        if let Ok(s) = pk3(&axis, &V::from(p3(6)), &V::from(p3(9)), at(12)) {
            assert!(s.solutions.as_slice().iter().all(|t| t.is_finite()));
        }
    }
    if let Ok(r) = SO3::<B>::from_matrix([p3(0), p3(3), p3(6)]) {
        assert!(r.log().angle().is_finite());
    }
    if let Ok(g) = SE3::<B>::from_axis_angle(p3(0), at(3), p3(4)) {
        assert!(finite(&g));
    }
    let _ = SO3::<B>::from_quaternion_wxyz([at(0), at(1), at(2), at(3)]);
    let _ = SO3::<B>::from_uniform_samples(at(0), at(1), at(2));
    if let Ok(t) = Twist::<B>::revolute(p3(0), p3(3)) {
        if screwkin::validate::check_angles("theta", &[at(6)]).is_ok() {
            assert!(finite(&t.exp(at(6))));
        }
    }
    // A chain of up to five joints from the input, and the thesis's methods on it.
    let joints: Vec<Joint<B>> = (0..5)
        .filter_map(|j| {
            let k = 13 + 8 * j;
            Joint::revolute(&format!("j{j}"), p3(k), p3(k + 3), (at(k + 6), at(k + 7))).ok()
        })
        .collect();
    let Ok(home) = SE3::<B>::from_translation(p3(53)) else {
        return;
    };
    let Ok(chain) = Chain::new(joints, home) else {
        return;
    };
    let target = p3(56);
    let o = FixPointOptions {
        tolerance: 1e-12,
        max_iterations: 20,
        ..FixPointOptions::default()
    };
    for s in [
        thesis_ik::pk1_single_joint(&chain, 0, target, Limits::Respect),
        thesis_ik::lateral(&chain, target, Limits::Ignore),
        thesis_ik::sagittal_two_joint(&chain, target, Limits::Ignore),
        thesis_ik::sagittal_two_joint_fixpoint(&chain, target, o, Limits::Respect),
        thesis_ik::sagittal_three_joint_fixpoint(&chain, target, o, Limits::Ignore),
    ]
    .into_iter()
    .flatten()
    {
        assert!(s.position_error.is_finite() && finite(&s.end_effector));
        assert!(s.angles.iter().all(|a| a.is_finite()));
    }
    let q: Vec<f64> = (59..64).map(at).take(chain.dof()).collect();
    if let Ok(g) = chain.fk_space(&q) {
        assert!(finite(&g));
    }
}
