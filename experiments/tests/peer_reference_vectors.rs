//! SE(3) exp, log, adjoint and Jacobians against reference vectors written by peers that
//! nobody here wrote: Pinocchio ([v; w]), Modern Robotics and pytransform3d ([w; v]).
//! The vectors and their generating script are in `proofs/reference/`; no Python is needed
//! to run this test.

use screwkin::prelude::*;
use screwkin_experiments::peer_agreement::se3_peer_agreement;
use screwkin_experiments::reproduce::SE3_VECTORS_JSON;

const TOLERANCE: f64 = 1e-10;

fn check<B: Backend<Scalar = f64>>() {
    let rows = se3_peer_agreement::<B>(SE3_VECTORS_JSON).expect("well-formed reference data");
    // Every quantity the issue names, from every peer that provides it.
    let expected = [
        ("exp", "Pinocchio"),
        ("exp", "Modern Robotics"),
        ("exp", "pytransform3d"),
        ("exp by eq. [7]", "Pinocchio"),
        ("adjoint", "Pinocchio"),
        ("adjoint", "Modern Robotics"),
        ("right Jacobian", "Pinocchio"),
        ("left Jacobian", "pytransform3d"),
        ("inverse left Jacobian", "pytransform3d"),
        ("log", "Pinocchio"),
        ("log", "Modern Robotics"),
        ("log", "pytransform3d"),
        ("inverse right Jacobian of log", "Pinocchio"),
    ];
    for (quantity, peer) in expected {
        let row = rows
            .iter()
            .find(|r| r.quantity == quantity && r.peer == peer)
            .unwrap_or_else(|| panic!("no comparison of {quantity} with {peer}"));
        assert!(
            row.cases >= 100,
            "{quantity} vs {peer}: only {} cases",
            row.cases
        );
        assert!(
            row.max_abs_diff <= TOLERANCE,
            "{} {quantity} vs {peer}: worst difference {:e} over {} cases",
            B::NAME,
            row.max_abs_diff,
            row.cases
        );
    }
}

#[test]
fn se3_matches_peers_on_nalgebra() {
    check::<Nalgebra<f64>>();
}

#[test]
fn se3_matches_peers_on_faer() {
    check::<Faer<f64>>();
}

#[test]
fn malformed_reference_data_is_an_error_not_a_panic() {
    assert!(se3_peer_agreement::<Nalgebra<f64>>("not json").is_err());
    assert!(se3_peer_agreement::<Nalgebra<f64>>("{}").is_err());
    assert!(se3_peer_agreement::<Nalgebra<f64>>(
        r#"{"cases": [{"tangent_vw": [1, 2]}], "logs": []}"#
    )
    .is_err());
}
