//! The non-recursive method's error as a formula (proofs/lemmas/nonrecursive.md), checked
//! against the library: the foot error of `robonova::thesis_ik::sagittal_two_joint` (one pass with
//! the home orientation as the desired one, thesis 4.2.3 and 4.2.4), measured by forward
//! kinematics of its angles, is `| |t - K| - L2 |` with `K = h + L1 (t + d - h) / |t + d - h|`,
//! computed here from the chain's joint points alone (no PK1, no library IK). That the formula
//! gives the printed digits of [72] and [83] is checked by `proofs/sympy/nonrecursive.py`.

use screwkin::backend::{FieldBackend, Nalgebra};
use screwkin::robonova::model::{leg, robonova_right_leg};
use screwkin::robonova::thesis_ik::sagittal_two_joint;
use screwkin_experiments::thesis_data::thesis;

type B = Nalgebra<f64>;

fn yz(p: [f64; 3]) -> [f64; 2] {
    [p[1], p[2]]
}
fn sub(a: [f64; 2], b: [f64; 2]) -> [f64; 2] {
    [a[0] - b[0], a[1] - b[1]]
}
fn norm(a: [f64; 2]) -> f64 {
    a[0].hypot(a[1])
}

/// The lemma's prediction of the foot error for the target `t` (cm), and `|t - F0|`.
fn predicted(t: [f64; 3]) -> (f64, f64) {
    let chain = robonova_right_leg::<B>();
    let point = |j: usize| yz(B::to_array3(&chain.joints()[j].point));
    let (h, k0) = (point(leg::HIP_PITCH), point(leg::KNEE));
    let f0 = yz(B::to_array3(chain.home().translation()));
    let (l1, l2) = (norm(sub(k0, h)), norm(sub(f0, k0)));
    let t = yz(t);
    let ka = [t[0] + k0[0] - f0[0], t[1] + k0[1] - f0[1]];
    let u = sub(ka, h);
    let k = [h[0] + l1 * u[0] / norm(u), h[1] + l1 * u[1] / norm(u)];
    ((norm(sub(t, k)) - l2).abs(), norm(sub(t, f0)))
}

/// The error of the library's pass, by forward kinematics of its angles.
fn measured(t: [f64; 3]) -> f64 {
    let chain = robonova_right_leg::<B>();
    let s = sagittal_two_joint(&chain, t, screwkin::ik::Limits::Ignore).unwrap();
    let foot = B::to_array3(chain.fk_space(&s.angles).unwrap().translation());
    (0..3).map(|i| (foot[i] - t[i]).powi(2)).sum::<f64>().sqrt()
}

#[test]
fn the_formula_is_the_error_of_the_thesis_experiments() {
    for section in ["4.2.3", "4.2.4"] {
        let t = thesis().unwrap().target(section).unwrap();
        let (e, _) = predicted(t);
        let m = measured(t);
        assert!((e - m).abs() < 1e-12, "{section}: formula {e} vs FK {m}");
    }
    // Not the same number twice: the two experiments' errors differ by two orders.
    let e3 = predicted(thesis().unwrap().target("4.2.3").unwrap()).0;
    let e4 = predicted(thesis().unwrap().target("4.2.4").unwrap()).0;
    assert!(e3 < 0.05 && e4 > 2.0, "{e3} {e4}");
}

#[test]
fn the_formula_is_the_error_of_the_pass_at_random_sagittal_targets() {
    // A deterministic spread of targets in the leg's sagittal plane, x at the hip's 2.5 cm.
    let mut checked = 0;
    let mut nonzero = 0;
    for i in 0..400 {
        let y = -8.0 + 16.0 * ((i as f64 * 0.618_034) % 1.0);
        let z = -19.0 + 11.0 * ((i as f64 * 0.414_214) % 1.0);
        let t = [2.5, y, z];
        let (e, _) = predicted(t);
        let m = measured(t);
        assert!(
            (e - m).abs() < 1e-9 * (1.0 + m),
            "target {t:?}: formula {e} vs FK {m}"
        );
        checked += 1;
        nonzero += usize::from(m > 1e-3);
    }
    assert_eq!(checked, 400);
    assert!(nonzero > 300, "the pass misses most targets: {nonzero}");
}

#[test]
fn the_error_vanishes_exactly_where_the_home_orientation_is_reachable() {
    // Targets reached with the sole level need theta_2 + theta_3 = 0: the foot moves with
    // the knee point by the hip rotation alone. There the formula and the pass give 0.
    let chain = robonova_right_leg::<B>();
    for theta in [-0.4_f64, -0.1, 0.2, 0.5] {
        let mut q = vec![0.0; 5];
        q[leg::HIP_PITCH] = theta;
        q[leg::KNEE] = -theta;
        let t = B::to_array3(chain.fk_space(&q).unwrap().translation());
        let t = [t[0], t[1], t[2]];
        assert!(predicted(t).0 < 1e-12 && measured(t) < 1e-12, "{t:?}");
    }
}
