//! exp, log, compose and act for SO(3) and SE(3) on both backends, beside nalgebra's own
//! `UnitQuaternion`, `Rotation3` and `Isometry3` doing the same job, in one run.
//!
//! nalgebra has no se(3) exponential; for SE(3) exp and log its nearest operations are
//! `Isometry3::new(translation, scaled_axis)` (an exponential of the rotation only) and
//! reading back `(translation, scaled_axis)`; they are listed as such.
//!
//! Every routine reads its input through `black_box(&input)` on every iteration, so that no
//! implementation can have its work hoisted out of the timing loop, and nothing else is
//! timed: no copy of the input and no stored output (an earlier version moved fresh inputs
//! in by value with `iter_batched`, and a profile showed that storing its outputs, page
//! faults included, took more time than the operations themselves, more for larger types).
//!
//! Each group's members run back to back, in an order that alternates between the rounds of
//! `benches/performance.sh` (`benches/support/paired.rs`).
//!
//! Run: `cargo bench --bench lie_groups`, then `python3 benches/ratios.py nalgebra-`.

use criterion::{criterion_group, criterion_main, Criterion};
use nalgebra::{Isometry3, Point3, Rotation3, UnitQuaternion, Vector3};
use screwkin::prelude::*;
use std::time::Duration;

#[path = "support/paired.rs"]
mod paired;
use paired::{member, Member};

const PHI: [f64; 3] = [0.3, -1.1, 0.8];
const PHI2: [f64; 3] = [-0.4, 0.2, 1.3];
/// A rotation vector of 2.47 rad, above `EXP_SERIES_THRESHOLD` (a quarter turn), where the
/// exponential's coefficients take `sqrt` and `sin_cos` (PHI's 1.39 rad takes their series),
/// and above `2 pi / 3` (`LOG_SYMMETRIC_BRANCH_COS`), where the logarithm reads the axis
/// from the symmetric part (PHI's from the skew part).
const PHI_LARGE: [f64; 3] = [0.5, -1.9, 1.5];
const RHO: [f64; 3] = [2.5, 0.4, -19.0];
const RHO2: [f64; 3] = [1.0, 2.0, 3.0];
const POINT: [f64; 3] = [1.0, -2.0, 0.5];

fn so3_members<B: Backend<Scalar = f64>>() -> Vec<Member<'static>> {
    let name = format!("screwkin-{}", B::NAME);
    let tau = SO3Tangent::<B>::new(PHI[0], PHI[1], PHI[2]);
    let g = SO3::<B>::exp(&tau);
    let h = SO3::<B>::exp(&SO3Tangent::new(PHI2[0], PHI2[1], PHI2[2]));
    let p = B::vec3(POINT[0], POINT[1], POINT[2]);
    let large = SO3Tangent::<B>::new(PHI_LARGE[0], PHI_LARGE[1], PHI_LARGE[2]);
    vec![
        member("SO3 exp", &name, tau, SO3::<B>::exp),
        member("SO3 exp 2.47 rad", &name, large.clone(), SO3::<B>::exp),
        member("SO3 log", &name, g.clone(), |g| g.log()),
        member("SO3 log 2.47 rad", &name, SO3::<B>::exp(&large), |g| {
            g.log()
        }),
        member("SO3 compose", &name, (g.clone(), h.clone()), |(g, h)| {
            g.compose(h)
        }),
        // 32 successive products from the identity: one of them re-orthonormalises, so the
        // correction's cost is in the figure (a single product from two fresh rotations
        // never takes that branch).
        member(
            "SO3 compose x32",
            &name,
            (g.clone(), h.clone()),
            |(g, h)| (0..16).fold(SO3::<B>::identity(), |r, _| r.compose(g).compose(h)),
        ),
        member("SO3 act", &name, (g, p), |(g, p)| g.act(p)),
    ]
}

fn se3_members<B: Backend<Scalar = f64>>() -> Vec<Member<'static>> {
    let name = format!("screwkin-{}", B::NAME);
    let xi = Twist::<B>::from_vw_array([RHO[0], RHO[1], RHO[2], PHI[0], PHI[1], PHI[2]]);
    let g = SE3::<B>::exp(&xi);
    let h = SE3::<B>::exp(&Twist::from_vw_array([
        RHO2[0], RHO2[1], RHO2[2], PHI2[0], PHI2[1], PHI2[2],
    ]));
    let large = Twist::<B>::from_vw_array([
        RHO[0],
        RHO[1],
        RHO[2],
        PHI_LARGE[0],
        PHI_LARGE[1],
        PHI_LARGE[2],
    ]);
    let p = B::vec3(POINT[0], POINT[1], POINT[2]);
    vec![
        member("SE3 exp", &name, xi, SE3::<B>::exp),
        member("SE3 exp 2.47 rad", &name, large.clone(), SE3::<B>::exp),
        member("SE3 log", &name, g.clone(), |g| g.log()),
        member("SE3 log 2.47 rad", &name, SE3::<B>::exp(&large), |g| {
            g.log()
        }),
        member("SE3 compose", &name, (g.clone(), h.clone()), |(g, h)| {
            g.compose(h)
        }),
        member(
            "SE3 compose x32",
            &name,
            (g.clone(), h.clone()),
            |(g, h)| (0..16).fold(SE3::<B>::identity(), |r, _| r.compose(g).compose(h)),
        ),
        member("SE3 act", &name, (g, p), |(g, p)| g.act(p)),
    ]
}

fn nalgebra_members() -> Vec<Member<'static>> {
    let (phi, phi2) = (Vector3::from(PHI), Vector3::from(PHI2));
    let q = UnitQuaternion::from_scaled_axis(phi);
    let q2 = UnitQuaternion::from_scaled_axis(phi2);
    let r = Rotation3::from_scaled_axis(phi);
    let r2 = Rotation3::from_scaled_axis(phi2);
    let large = Vector3::from(PHI_LARGE);
    let p = Point3::from(POINT);
    let t = Vector3::from(RHO);
    let iso = Isometry3::new(t, phi);
    let iso2 = Isometry3::new(Vector3::from(RHO2), phi2);
    vec![
        member("SO3 exp", "nalgebra-UnitQuaternion", phi, |v| {
            UnitQuaternion::from_scaled_axis(*v)
        }),
        member("SO3 exp", "nalgebra-Rotation3", phi, |v| {
            Rotation3::from_scaled_axis(*v)
        }),
        member("SO3 exp 2.47 rad", "nalgebra-Rotation3", large, |v| {
            Rotation3::from_scaled_axis(*v)
        }),
        member("SO3 log", "nalgebra-UnitQuaternion", q, |q| q.scaled_axis()),
        member("SO3 log", "nalgebra-Rotation3", r, |r| r.scaled_axis()),
        member(
            "SO3 log 2.47 rad",
            "nalgebra-Rotation3",
            Rotation3::from_scaled_axis(large),
            |r| r.scaled_axis(),
        ),
        member(
            "SO3 compose",
            "nalgebra-UnitQuaternion",
            (q, q2),
            |(a, b)| a * b,
        ),
        member("SO3 compose", "nalgebra-Rotation3", (r, r2), |(a, b)| a * b),
        // A/A: the same routine under two names, measured as every pair is; the spread of
        // its ratio over the rounds is the noise of a ratio of identical code.
        member("A/A compose", "first", (r, r2), |(a, b)| a * b),
        member("A/A compose", "second", (r, r2), |(a, b)| a * b),
        member(
            "SO3 compose x32",
            "nalgebra-Rotation3",
            (r, r2),
            |(a, b)| (0..16).fold(Rotation3::identity(), |x, _| x * a * b),
        ),
        member("SO3 act", "nalgebra-UnitQuaternion", (q, p), |(a, p)| a * p),
        member("SO3 act", "nalgebra-Rotation3", (r, p), |(a, p)| a * p),
        member("SE3 exp", "nalgebra-Isometry3-new", (t, phi), |(t, w)| {
            Isometry3::new(*t, *w)
        }),
        member(
            "SE3 exp 2.47 rad",
            "nalgebra-Isometry3-new",
            (t, large),
            |(t, w)| Isometry3::new(*t, *w),
        ),
        member("SE3 log", "nalgebra-Isometry3-parts", iso, |i| {
            (i.translation.vector, i.rotation.scaled_axis())
        }),
        member(
            "SE3 log 2.47 rad",
            "nalgebra-Isometry3-parts",
            Isometry3::new(t, large),
            |i| (i.translation.vector, i.rotation.scaled_axis()),
        ),
        member(
            "SE3 compose",
            "nalgebra-Isometry3",
            (iso, iso2),
            |(a, b)| a * b,
        ),
        member(
            "SE3 compose x32",
            "nalgebra-Isometry3",
            (iso, iso2),
            |(a, b)| (0..16).fold(Isometry3::identity(), |x, _| x * a * b),
        ),
        member("SE3 act", "nalgebra-Isometry3", (iso, p), |(a, p)| a * p),
    ]
}

fn all(c: &mut Criterion) {
    // Each group's members back to back (benches/support/paired.rs): nalgebra's, then
    // screwkin's on the nalgebra and the faer backends (the reverse on alternate rounds).
    let members = [
        nalgebra_members(),
        so3_members::<Nalgebra<f64>>(),
        so3_members::<Faer<f64>>(),
        se3_members::<Nalgebra<f64>>(),
        se3_members::<Faer<f64>>(),
    ];
    paired::run(c, members.into_iter().flatten().collect());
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
