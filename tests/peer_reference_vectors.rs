//! SE(3) exp, log, adjoint and Jacobians against reference vectors written by peers that
//! nobody here wrote: Pinocchio ([v; w]), Modern Robotics and pytransform3d ([w; v]).
//! The vectors and their generating script are in `proofs/reference/`; no Python is needed
//! to run this test.

use screwkin::prelude::*;
use serde_json::Value;

const TOLERANCE: f64 = 1e-10;

fn vectors() -> Value {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/proofs/reference/se3_vectors.json"
    ))
    .expect("the committed reference vectors");
    serde_json::from_str(&text).expect("valid JSON")
}

fn array<const N: usize>(v: &Value) -> [f64; N] {
    let a = v.as_array().expect("an array");
    assert_eq!(a.len(), N);
    std::array::from_fn(|i| a[i].as_f64().expect("a number"))
}

fn matrix<const N: usize>(v: &Value) -> [[f64; N]; N] {
    let rows = v.as_array().expect("rows");
    assert_eq!(rows.len(), N);
    std::array::from_fn(|i| array::<N>(&rows[i]))
}

fn max_diff<M: SquareMatrix<Scalar = f64>, const N: usize>(
    m: &M,
    reference: &[[f64; N]; N],
) -> f64 {
    assert_eq!(M::DIM, N);
    let mut d = 0.0f64;
    for (i, row) in reference.iter().enumerate() {
        for (j, x) in row.iter().enumerate() {
            d = d.max((m.entry(i, j) - x).abs());
        }
    }
    d
}

/// A [v; w] 6x6 matrix written in [w; v] order, and back (the permutation is an involution).
fn swap_order(m: &[[f64; 6]; 6]) -> [[f64; 6]; 6] {
    let p = |i: usize| (i + 3) % 6;
    std::array::from_fn(|i| std::array::from_fn(|j| m[p(i)][p(j)]))
}

fn check_exp_cases<B: Backend<Scalar = f64>>() {
    let data = vectors();
    let cases = data["cases"].as_array().unwrap();
    assert!(cases.len() >= 200, "a few hundred cases");
    let mut worst = [0.0f64; 7];
    for case in cases {
        let xi = Twist::<B>::from_vw_array(array::<6>(&case["tangent_vw"]));
        let g = SE3::exp(&xi);
        let m = g.to_matrix();
        worst[0] = worst[0].max(max_diff(&m, &matrix::<4>(&case["exp_pinocchio"])));
        worst[0] = worst[0].max(max_diff(&m, &matrix::<4>(&case["exp_pytransform3d"])));
        let theta = xi.to_vw_array()[3..]
            .iter()
            .map(|x| x * x)
            .sum::<f64>()
            .sqrt();
        // Modern Robotics' MatrixExp6 forms 1 - cos(theta) directly, which keeps only
        // about 16 + 2 log10(theta) digits: at theta = 1e-6 it differs from Pinocchio and
        // pytransform3d (which agree with each other to 2e-16) by up to 1.1e-10. It is
        // compared only where that cancellation costs less than 1e-10 (its adjoint, built
        // from the same matrix, likewise).
        let modern_robotics_accurate = theta == 0.0 || theta >= 1e-3;
        if modern_robotics_accurate {
            worst[0] = worst[0].max(max_diff(&m, &matrix::<4>(&case["exp_modern_robotics"])));
        }

        // The thesis's eq. [7], an independent formula, on the normalised twist.
        let via_eq7 = if theta > 0.0 {
            xi.scale(1.0 / theta).exp(theta)
        } else {
            xi.exp(1.0)
        };
        worst[1] = worst[1].max(max_diff(
            &via_eq7.to_matrix(),
            &matrix::<4>(&case["exp_pinocchio"]),
        ));

        worst[2] = worst[2].max(max_diff(
            &g.adjoint(),
            &matrix::<6>(&case["adjoint_vw_pinocchio"]),
        ));
        if modern_robotics_accurate {
            let mr_adjoint = swap_order(&matrix::<6>(&case["adjoint_wv_modern_robotics"]));
            worst[2] = worst[2].max(max_diff(&g.adjoint(), &mr_adjoint));
        }

        let jr = SE3::<B>::right_jacobian(&xi);
        worst[3] = worst[3].max(max_diff(
            &jr,
            &matrix::<6>(&case["right_jacobian_vw_pinocchio"]),
        ));
        let jl = SE3::<B>::left_jacobian(&xi);
        let pt_jl = swap_order(&matrix::<6>(&case["left_jacobian_wv_pytransform3d"]));
        worst[4] = worst[4].max(max_diff(&jl, &pt_jl));
        let jli = SE3::<B>::left_jacobian_inverse(&xi);
        let pt_jli = swap_order(&matrix::<6>(
            &case["left_jacobian_inverse_wv_pytransform3d"],
        ));
        worst[5] = worst[5].max(max_diff(&jli, &pt_jli));
    }
    let names = ["exp", "exp by eq. [7]", "adjoint", "J_r", "J_l", "J_l^-1"];
    for (name, w) in names.iter().zip(worst) {
        assert!(w <= TOLERANCE, "{} {name}: worst difference {w:e}", B::NAME);
    }
}

fn check_log_cases<B: Backend<Scalar = f64>>() {
    let data = vectors();
    let logs = data["logs"].as_array().unwrap();
    assert!(logs.len() >= 100);
    let mut worst = [0.0f64; 4];
    for case in logs {
        let g = SE3::<B>::from_matrix(matrix::<4>(&case["matrix"])).expect("a valid motion");
        let log = g.log().to_vw_array();
        let diff = |a: [f64; 6], b: [f64; 6]| {
            a.iter()
                .zip(b)
                .fold(0.0f64, |m, (x, y)| m.max((x - y).abs()))
        };
        worst[0] = worst[0].max(diff(log, array::<6>(&case["log_vw_pinocchio"])));
        let wv = g.log().to_wv_array();
        worst[1] = worst[1].max(diff(wv, array::<6>(&case["log_wv_modern_robotics"])));
        worst[2] = worst[2].max(diff(wv, array::<6>(&case["log_wv_pytransform3d"])));
        let jlog = SE3::<B>::right_jacobian_inverse(&g.log());
        worst[3] = worst[3].max(max_diff(
            &jlog,
            &matrix::<6>(&case["log_jacobian_vw_pinocchio"]),
        ));
    }
    let names = [
        "log vs Pinocchio",
        "log vs Modern Robotics",
        "log vs pytransform3d",
        "J_r^-1(log) vs Jlog6",
    ];
    for (name, w) in names.iter().zip(worst) {
        assert!(w <= TOLERANCE, "{} {name}: worst difference {w:e}", B::NAME);
    }
}

#[test]
fn exp_adjoint_and_jacobians_match_peers_nalgebra() {
    check_exp_cases::<Nalgebra<f64>>();
}

#[test]
fn exp_adjoint_and_jacobians_match_peers_faer() {
    check_exp_cases::<Faer<f64>>();
}

#[test]
fn log_and_its_jacobian_match_peers_nalgebra() {
    check_log_cases::<Nalgebra<f64>>();
}

#[test]
fn log_and_its_jacobian_match_peers_faer() {
    check_log_cases::<Faer<f64>>();
}
