//! The generic law suite for SO(3) and SE(3) x {nalgebra, faer} x {f64, f32}.

use screwkin::prelude::*;
use screwkin::testing::{check_laws, LawConfig, TestableGroup};

fn assert_laws<G: TestableGroup>(cases: u32) {
    // The Jacobians are checked by dual numbers (tests/dual_jacobians.rs), exactly; central
    // differences would add nothing.
    let config = LawConfig {
        cases,
        central_differences: false,
        ..LawConfig::default()
    };
    if let Err(failure) = check_laws::<G>(&config) {
        panic!("{failure}");
    }
}

#[test]
fn so3_nalgebra_f64() {
    assert_laws::<SO3<Nalgebra<f64>>>(256);
}
#[test]
fn so3_nalgebra_f32() {
    assert_laws::<SO3<Nalgebra<f32>>>(256);
}
#[test]
fn so3_faer_f64() {
    assert_laws::<SO3<Faer<f64>>>(64);
}
#[test]
fn so3_faer_f32() {
    assert_laws::<SO3<Faer<f32>>>(64);
}
#[test]
fn se3_nalgebra_f64() {
    assert_laws::<SE3<Nalgebra<f64>>>(256);
}
#[test]
fn se3_nalgebra_f32() {
    assert_laws::<SE3<Nalgebra<f32>>>(256);
}
#[test]
fn se3_faer_f64() {
    assert_laws::<SE3<Faer<f64>>>(64);
}
#[test]
fn se3_faer_f32() {
    assert_laws::<SE3<Faer<f32>>>(64);
}

/// The f32 edge list tries an angle just below pi (pi - 1e-9 would round to pi in f32).
#[test]
fn the_f32_edges_include_an_angle_just_below_pi() {
    use screwkin::testing::edge_angles;
    let e = edge_angles::<SO3<Nalgebra<f32>>>();
    let pi = std::f32::consts::PI;
    assert!(e.iter().any(|&x| x < pi && x > pi - 1e-5), "{e:?}");
    let e64 = edge_angles::<SO3<Nalgebra<f64>>>();
    assert!(e64.contains(&(std::f64::consts::PI - 1e-9)));
}
