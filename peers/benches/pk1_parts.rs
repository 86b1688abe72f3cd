//! Where PK1's time goes, beside ik-geo's subproblem 1 (issue 12's PK1 goal, not met): in
//! one run, screwkin's `pk1`, ik-geo's `subproblem1`, `atan2` alone, and reduced copies of
//! `pk1`'s arithmetic, each adding one part of what `pk1` computes, plus two variants of its
//! least-squares test that were tried (each changes the test a little: see their docs). Not
//! a goal row: `benches/profile.sh` runs it and writes the medians to
//! `experiments/out/profiles/pk1_parts.txt`.
//!
//! The reduced copies are written here on nalgebra's types; they are not the library's code.
//! Before any timing, every member is checked against `pk1` on the bench's problem (an axis
//! through a point off the origin) and on a least-squares one: the angle, and the flag and
//! the gaps where the member returns them.
//! Run: `cargo bench -p screwkin-peers --bench pk1_parts`.

use criterion::{criterion_group, criterion_main, Criterion};
use screwkin::prelude::*;
use screwkin::subproblems::{pk1, RotationAxis};
use screwkin_peers::ik_vec;
use std::time::Duration;

#[path = "../../benches/support/paired.rs"]
mod paired;
use paired::member;

type B = Nalgebra<f64>;
type V = nalgebra::Vector3<f64>;

/// pk1's tolerance, `1000 eps (1 + size)` (`screwkin::subproblems::TOLERANCE_EPS`).
fn tolerance(size: f64) -> f64 {
    screwkin::subproblems::TOLERANCE_EPS * f64::EPSILON * (1.0 + size)
}

/// `atan2(w . (p x k), p . k - (w . p)(w . k))`: the angle of an axis through the origin,
/// from arguments that need no projection (ik-geo's `atan2` arguments, without its
/// least-squares flag).
#[inline(never)]
fn unprojected(w: &V, p: &V, k: &V) -> f64 {
    w.dot(&p.cross(k)).atan2(p.dot(k) - w.dot(p) * w.dot(k))
}

/// pk1's angle alone: `u = p - r`, `v = k - r`, their projections, `atan2`.
#[inline(never)]
fn projected(w: &V, r: &V, p: &V, k: &V) -> f64 {
    let (u, v) = (p - r, k - r);
    let (up, vp) = (u - w * w.dot(&u), v - w * w.dot(&v));
    w.dot(&up.cross(&vp)).atan2(up.dot(&vp))
}

/// Tried: [`projected`] with the sine as the thesis prints it, `w . (u x v')`, in the order
/// `(w x u) . v'` (equal by the triple product's cyclic rule): `w x u` is formed while `v'`
/// is, so one dot product follows the projections instead of a cross and a dot product.
#[inline(never)]
fn tried_thesis_sine(w: &V, r: &V, p: &V, k: &V) -> f64 {
    let (u, v) = (p - r, k - r);
    let (up, vp) = (u - w * w.dot(&u), v - w * w.dot(&v));
    w.cross(&u).dot(&vp).atan2(up.dot(&vp))
}

/// [`projected`], returning four values, as `pk1`'s angle, flag and two gaps (placeholders
/// here: no norms).
#[inline(never)]
fn projected_four_outputs(w: &V, r: &V, p: &V, k: &V) -> (f64, bool, f64, f64) {
    let (u, v) = (p - r, k - r);
    let (up, vp) = (u - w * w.dot(&u), v - w * w.dot(&v));
    let theta = w.dot(&up.cross(&vp)).atan2(up.dot(&vp));
    (theta, false, up[0], vp[0])
}

/// [`projected`] with pk1's least-squares test: the norms of `u'`, `v'`, `u`, `v`, the
/// tolerance, the radius and axial gaps; the angle and the flag returned.
#[inline(never)]
fn with_norms_two_outputs(w: &V, r: &V, p: &V, k: &V) -> (f64, bool) {
    let (u, v) = (p - r, k - r);
    let (up, vp) = (u - w * w.dot(&u), v - w * w.dot(&v));
    let tol = tolerance(u.norm() + v.norm());
    let radius_gap = up.norm() - vp.norm();
    let axial_gap = w.dot(&(v - u));
    let theta = w.dot(&up.cross(&vp)).atan2(up.dot(&vp));
    (theta, radius_gap.abs() > tol || axial_gap.abs() > tol)
}

/// [`with_norms_two_outputs`] returning pk1's four values (pk1 without its input checks,
/// its cases and its result type).
#[inline(never)]
fn with_norms(w: &V, r: &V, p: &V, k: &V) -> (f64, bool, f64, f64) {
    let (u, v) = (p - r, k - r);
    let (up, vp) = (u - w * w.dot(&u), v - w * w.dot(&v));
    let tol = tolerance(u.norm() + v.norm());
    let radius_gap = up.norm() - vp.norm();
    let axial_gap = w.dot(&(v - u));
    let theta = w.dot(&up.cross(&vp)).atan2(up.dot(&vp));
    let off = radius_gap.abs() > tol || axial_gap.abs() > tol;
    (theta, off, radius_gap, axial_gap)
}

/// Tried: [`with_norms`] with the tolerance's size from the largest components of `u` and
/// `v`, doubled (two square roots fewer; a tolerance 1.15 to 2 times pk1's).
#[inline(never)]
fn tried_size_without_roots(w: &V, r: &V, p: &V, k: &V) -> (f64, bool, f64, f64) {
    let (u, v) = (p - r, k - r);
    let (up, vp) = (u - w * w.dot(&u), v - w * w.dot(&v));
    let tol = tolerance(2.0 * (u.amax() + v.amax()));
    let radius_gap = up.norm() - vp.norm();
    let axial_gap = w.dot(&(v - u));
    let theta = w.dot(&up.cross(&vp)).atan2(up.dot(&vp));
    let off = radius_gap.abs() > tol || axial_gap.abs() > tol;
    (theta, off, radius_gap, axial_gap)
}

/// Tried: [`with_norms`] deciding the flag from `|u| - |v|` and the axial gap, before the
/// projections (reachable exactly when both vanish, since `|u|^2 = |u'|^2 + (w . u)^2`; the
/// tolerance then applies to `|u| - |v|`, not to `|u'| - |v'|`).
#[inline(never)]
fn tried_flag_first(w: &V, r: &V, p: &V, k: &V) -> (f64, bool, f64, f64) {
    let (u, v) = (p - r, k - r);
    let (nu, nv) = (u.norm(), v.norm());
    let tol = tolerance(nu + nv);
    let axial_gap = w.dot(&(v - u));
    let off = (nu - nv).abs() > tol || axial_gap.abs() > tol;
    let (up, vp) = (u - w * w.dot(&u), v - w * w.dot(&v));
    let theta = w.dot(&up.cross(&vp)).atan2(up.dot(&vp));
    (theta, off, up.norm() - vp.norm(), axial_gap)
}

/// Checks every member against `pk1` on the problem `p -> k` about the axis `w` through `r`:
/// the angle, and the flag and the gaps where the member returns them.
fn check_against_pk1(w: [f64; 3], r: [f64; 3], p: V, k: V) {
    let axis = RotationAxis::<B>::new(w, r).unwrap();
    let s = pk1(&axis, &p, &k).unwrap();
    let (wv, rv) = (V::from(w), V::from(r));
    let (p0, k0): ([f64; 3], [f64; 3]) = ((p - rv).into(), (k - rv).into());
    let near = |a: f64, b: f64, what: &str| {
        assert!((a - b).abs() < 1e-12, "{what}: {a} against pk1's {b}")
    };
    let full = |name: &str, (t, off, radius, axial): (f64, bool, f64, f64)| {
        near(t, s.theta, name);
        assert_eq!(off, s.is_least_squares, "{name}: the flag");
        near(radius, s.radius_gap, name);
        near(axial, s.axial_gap, name);
    };
    let (t, off) = ik_geo::subproblems::subproblem1(&ik_vec(p0), &ik_vec(k0), &ik_vec(w));
    near(t, s.theta, "ik-geo");
    assert_eq!(off, s.is_least_squares, "ik-geo: the flag");
    near(
        unprojected(&wv, &(p - rv), &(k - rv)),
        s.theta,
        "unprojected",
    );
    near(projected(&wv, &rv, &p, &k), s.theta, "projected");
    near(
        tried_thesis_sine(&wv, &rv, &p, &k),
        s.theta,
        "the thesis's sine",
    );
    near(
        projected_four_outputs(&wv, &rv, &p, &k).0,
        s.theta,
        "four outputs",
    );
    let (t, off) = with_norms_two_outputs(&wv, &rv, &p, &k);
    near(t, s.theta, "norms, two outputs");
    assert_eq!(off, s.is_least_squares, "norms, two outputs: the flag");
    full("norms", with_norms(&wv, &rv, &p, &k));
    full(
        "size without roots",
        tried_size_without_roots(&wv, &rv, &p, &k),
    );
    full("flag first", tried_flag_first(&wv, &rv, &p, &k));
}

fn all(c: &mut Criterion) {
    // The problem of `subproblems_and_fk`'s PK1 group (a unit axis through the origin),
    // timed as there; checked first about an axis through a point off the origin too, and
    // with a target off the circle (least squares).
    let w = [0.0, 0.6, 0.8];
    let p = [1.0, -2.0, 0.5];
    let x = Twist::<B>::revolute(w, [0.0; 3]).unwrap();
    let k: [f64; 3] = x.exp(0.7).act(&V::from(p)).into();
    let r = V::new(0.3, -1.2, 2.5);
    check_against_pk1(w, r.into(), V::from(p) + r, V::from(k) + r);
    let off_circle = V::from(k) * 1.3 + V::from(w) * 0.4;
    check_against_pk1(w, r.into(), V::from(p) + r, off_circle + r);
    check_against_pk1(w, [0.0; 3], V::from(p), V::from(k));
    let axis = RotationAxis::<B>::new(w, [0.0; 3]).unwrap();
    let (wv, pv, kv, rv) = (V::from(w), V::from(p), V::from(k), V::zeros());
    assert!((pk1(&axis, &pv, &kv).unwrap().theta - 0.7).abs() < 1e-12);
    let points = (wv, rv, pv, kv);
    let group = "PK1 parts";
    let members = vec![
        member(group, "atan2 alone", (0.3f64, 0.7f64), |(s, c)| s.atan2(*c)),
        member(
            group,
            "ik-geo subproblem1",
            (ik_vec(p), ik_vec(k), ik_vec(w)),
            |(p, k, w)| ik_geo::subproblems::subproblem1(p, k, w),
        ),
        member(group, "unprojected arguments", (wv, pv, kv), |(w, p, k)| {
            unprojected(w, p, k)
        }),
        member(group, "projected", points, |(w, r, p, k)| {
            projected(w, r, p, k)
        }),
        member(
            group,
            "tried: projected, the thesis's sine (w x u) . v'",
            points,
            |(w, r, p, k)| tried_thesis_sine(w, r, p, k),
        ),
        member(group, "projected, four outputs", points, |(w, r, p, k)| {
            projected_four_outputs(w, r, p, k)
        }),
        member(
            group,
            "projected, norms and tolerance, two outputs",
            points,
            |(w, r, p, k)| with_norms_two_outputs(w, r, p, k),
        ),
        member(
            group,
            "projected, norms and tolerance, four outputs",
            points,
            |(w, r, p, k)| with_norms(w, r, p, k),
        ),
        member(
            group,
            "tried: tolerance without square roots",
            points,
            |(w, r, p, k)| tried_size_without_roots(w, r, p, k),
        ),
        member(
            group,
            "tried: least-squares flag first",
            points,
            |(w, r, p, k)| tried_flag_first(w, r, p, k),
        ),
        member(group, "screwkin pk1", (axis, pv, kv), |(a, p, k)| {
            pk1(a, p, k)
        }),
    ];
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
