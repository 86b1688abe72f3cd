//! screwkin's PK1, PK2, PK3 beside ik-geo's subproblem1, subproblem2, subproblem3, and the
//! five-joint Robonova leg's forward kinematics beside the k crate's, in one run, on the
//! same problems. Run: `cargo bench -p screwkin-peers`, then
//! `python3 benches/ratios.py ik-geo` and `python3 benches/ratios.py k-` from the root.

use criterion::{criterion_group, criterion_main, Criterion};
use screwkin::prelude::*;
use screwkin::robonova::model::robonova_right_leg;
use screwkin::subproblems::{pk1, pk2, pk3, RotationAxis};
use screwkin_peers::{ik_vec, k_foot_rows, k_right_leg};
use std::time::Duration;

#[path = "../../benches/support/paired.rs"]
mod paired;
use paired::member;

type B = Nalgebra<f64>;
type V = nalgebra::Vector3<f64>;

/// Every routine times `op` on `black_box(&input)` (`paired::member`, as in
/// `benches/lie_groups.rs`: no copy of the input and no stored output is timed).
fn all(c: &mut Criterion) {
    let mut members = Vec::new();
    // PK1: a rotation about a unit axis through the origin (ik-geo's convention).
    let w = [0.0, 0.6, 0.8];
    let p = [1.0, -2.0, 0.5];
    let x = Twist::<B>::revolute(w, [0.0; 3]).unwrap();
    let k1: [f64; 3] = x.exp(0.7).act(&V::from(p)).into();
    let axis = RotationAxis::<B>::new(w, [0.0; 3]).unwrap();
    members.push(member(
        "PK1",
        "screwkin-nalgebra",
        (axis.clone(), V::from(p), V::from(k1)),
        |(a, p, k)| pk1(a, p, k),
    ));
    members.push(member(
        "PK1",
        "ik-geo",
        (ik_vec(p), ik_vec(k1), ik_vec(w)),
        |(p, k, w)| ik_geo::subproblems::subproblem1(p, k, w),
    ));

    // PK2: two rotations about intersecting axes through the origin.
    let (w1, w2) = ([1.0, 0.0, 0.0], [0.0, 0.6, 0.8]);
    let (x1, x2) = (
        Twist::<B>::revolute(w1, [0.0; 3]).unwrap(),
        Twist::<B>::revolute(w2, [0.0; 3]).unwrap(),
    );
    let k2: [f64; 3] = x1.exp(0.4).act(&x2.exp(-1.1).act(&V::from(p))).into();
    let (a1, a2) = (
        RotationAxis::<B>::new(w1, [0.0; 3]).unwrap(),
        RotationAxis::<B>::new(w2, [0.0; 3]).unwrap(),
    );
    members.push(member(
        "PK2",
        "screwkin-nalgebra",
        (a1, a2, V::from(p), V::from(k2)),
        |(a1, a2, p, k)| pk2(a1, a2, p, k),
    ));
    members.push(member(
        "PK2",
        "ik-geo",
        (ik_vec(k2), ik_vec(p), ik_vec(w1), ik_vec(w2)),
        |(p1, p2, k1, k2)| ik_geo::subproblems::subproblem2(p1, p2, k1, k2),
    ));

    // PK3: a rotation bringing p to a distance d from k.
    let q = [2.0, 1.0, -1.0];
    let d = (x.exp(0.9).act(&V::from(p)) - V::from(q)).norm();
    members.push(member(
        "PK3",
        "screwkin-nalgebra",
        (axis, V::from(p), V::from(q), d),
        |(a, p, k, d)| pk3(a, p, k, *d),
    ));
    members.push(member(
        "PK3",
        "ik-geo",
        (ik_vec(p), ik_vec(q), ik_vec(w), d),
        |(p, k, w, d)| ik_geo::subproblems::subproblem3(p, k, w, *d),
    ));

    // The five-joint leg's forward kinematics.
    let angles = vec![-0.3, 0.4, -0.8, 0.5, 0.2];
    let leg = robonova_right_leg::<B>();
    let leg_faer = robonova_right_leg::<Faer<f64>>();
    members.push(member(
        "leg FK",
        "screwkin-nalgebra",
        angles.clone(),
        move |q| leg.fk_space(q),
    ));
    members.push(member(
        "leg FK",
        "screwkin-faer",
        angles.clone(),
        move |q| leg_faer.fk_space(q),
    ));
    let k_leg = k_right_leg();
    members.push(member("leg FK", "k-SerialChain", angles, move |q| {
        k_foot_rows(&k_leg, q)
    }));
    // A/A: screwkin's PK1 under two names (the noise of a ratio of identical code here).
    let a1 = RotationAxis::<B>::new(w, [0.0; 3]).unwrap();
    for name in ["first", "second"] {
        members.push(member(
            "A/A PK1",
            name,
            (a1.clone(), V::from(p), V::from(k1)),
            |(a, p, k)| pk1(a, p, k),
        ));
    }
    // Each group's members back to back, the reverse on alternate rounds
    // (benches/support/paired.rs).
    paired::run(c, members);
}

criterion_group! {
    name = benches;
    config = Criterion::default()
        .warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(2))
        .sample_size(40);
    targets = all
}
criterion_main!(benches);
