//! The Paden-Kahan subproblems on random geometry: round trips, least squares that cannot
//! be improved, the degenerate cases, and the thesis's 4.1.1 / 4.1.2 numbers.

use nalgebra::Vector3;
use proptest::prelude::*;
use screwkin::prelude::*;
use screwkin::subproblems::{pk1, pk2, pk3, Pk2Case, RotationAxis, RotationCase};
use screwkin::testing::strategies::unit_vector;
use std::f64::consts::PI;

type B = Nalgebra<f64>;
type V = Vector3<f64>;

fn point() -> impl Strategy<Value = [f64; 3]> {
    proptest::array::uniform3(-20.0..20.0f64)
}

fn rot(axis: &RotationAxis<B>, theta: f64, p: &V) -> V {
    let xi = Twist::<B>::revolute(axis.w.into(), axis.r.into()).unwrap();
    xi.exp(theta).act(p)
}

/// The length `d` equal to the subproblems' tolerance at size `d`, `d = 1000 eps (1 + d)`: the
/// fixed point, reached exactly in f64 after a few iterations.
fn tolerance_at_its_own_size() -> f64 {
    use screwkin::subproblems::TOLERANCE_EPS;
    let mut d = TOLERANCE_EPS * f64::EPSILON;
    for _ in 0..4 {
        d = TOLERANCE_EPS * f64::EPSILON * (1.0 + d);
    }
    d
}

fn angle_diff(a: f64, b: f64) -> f64 {
    let d = (a - b).rem_euclid(2.0 * PI);
    d.min(2.0 * PI - d)
}

proptest! {
    #[test]
    fn pk1_round_trip(w in unit_vector(), r in point(), p in point(), theta in -3.13..3.13f64) {
        let axis = RotationAxis::<B>::new(w, r).unwrap();
        let p = V::from(p);
        let k = rot(&axis, theta, &p);
        let s = pk1(&axis, &p, &k).unwrap();
        prop_assert!(!s.is_least_squares, "{s:?}");
        prop_assert!((rot(&axis, s.theta, &p) - k).norm() < 1e-9);
        let radius = (p - axis.r - axis.w * axis.w.dot(&(p - axis.r))).norm();
        if radius > 1e-3 {
            prop_assert!(angle_diff(s.theta, theta) < 1e-9 / radius.min(1.0), "{} vs {theta}", s.theta);
        }
    }

    #[test]
    fn pk1_least_squares_cannot_be_improved(w in unit_vector(), r in point(), p in point(), k in point()) {
        let axis = RotationAxis::<B>::new(w, r).unwrap();
        let (p, k) = (V::from(p), V::from(k));
        let s = pk1(&axis, &p, &k).unwrap();
        prop_assert!(s.is_least_squares, "random targets are unreachable: {s:?}");
        let d = |t: f64| (rot(&axis, t, &p) - k).norm();
        for step in [1e-6, -1e-6] {
            prop_assert!(d(s.theta + step) >= d(s.theta) - 1e-12);
        }
    }

    #[test]
    fn pk2_round_trip(w1 in unit_vector(), w2 in unit_vector(), r in point(), p in point(), t1 in -3.1..3.1f64, t2 in -3.1..3.1f64) {
        prop_assume!(V::from(w1).cross(&V::from(w2)).norm() > 0.05);
        let a1 = RotationAxis::<B>::new(w1, r).unwrap();
        let a2 = RotationAxis::<B>::new(w2, r).unwrap();
        let p = V::from(p);
        let k = rot(&a1, t1, &rot(&a2, t2, &p));
        let s = pk2(&a1, &a2, &p, &k).unwrap();
        prop_assert!(!s.is_least_squares, "{s:?}");
        for &(x1, x2) in s.solutions.as_slice() {
            let reached = rot(&a1, x1, &rot(&a2, x2, &p));
            prop_assert!((reached - k).norm() < 1e-9, "{s:?}");
        }
        if s.case == Pk2Case::TwoSolutions && (p - V::from(r)).norm() > 1e-2 {
            let found = s.solutions.as_slice().iter().any(|&(x1, x2)| angle_diff(x1, t1) < 1e-6 && angle_diff(x2, t2) < 1e-6);
            let c = rot(&a2, t2, &p) - V::from(r);
            let well_posed = c.cross(&a1.w).norm() > 1e-2 && c.cross(&a2.w).norm() > 1e-2;
            prop_assert!(found || !well_posed, "({t1}, {t2}) not among {s:?}");
        }
    }

    #[test]
    fn pk2_least_squares_cannot_be_improved(w1 in unit_vector(), w2 in unit_vector(), r in point(), p in point(), k in point()) {
        prop_assume!(V::from(w1).cross(&V::from(w2)).norm() > 0.05);
        let a1 = RotationAxis::<B>::new(w1, r).unwrap();
        let a2 = RotationAxis::<B>::new(w2, r).unwrap();
        let (p, k) = (V::from(p), V::from(k));
        let s = pk2(&a1, &a2, &p, &k).unwrap();
        prop_assert!(s.is_least_squares, "random targets are unreachable: {s:?}");
        let (x1, x2) = s.solutions.first();
        let d = |a: f64, b: f64| (rot(&a1, a, &rot(&a2, b, &p)) - k).norm();
        let best = d(x1, x2);
        for (e1, e2) in [(1e-6, 0.0), (-1e-6, 0.0), (0.0, 1e-6), (0.0, -1e-6), (1e-6, 1e-6), (-1e-6, 1e-6), (1e-6, -1e-6), (-1e-6, -1e-6)] {
            prop_assert!(d(x1 + e1, x2 + e2) >= best - 1e-11, "{s:?}: {} < {best}", d(x1 + e1, x2 + e2));
        }
        // And over the whole torus of angle pairs, not only locally.
        let grid = (0..36).flat_map(|i| (0..36).map(move |j| (i, j)));
        let step = 2.0 * PI / 36.0;
        let global = grid.map(|(i, j)| d(-PI + step * f64::from(i), -PI + step * f64::from(j))).fold(f64::INFINITY, f64::min);
        prop_assert!(best <= global + 1e-9, "{s:?}: {best} > {global}");
    }

    #[test]
    fn pk3_round_trip(w in unit_vector(), r in point(), p in point(), k in point(), theta in -3.1..3.1f64) {
        let axis = RotationAxis::<B>::new(w, r).unwrap();
        let (p, k) = (V::from(p), V::from(k));
        let delta = (rot(&axis, theta, &p) - k).norm();
        let s = pk3(&axis, &p, &k, delta).unwrap();
        prop_assert!(!s.is_least_squares, "{s:?}");
        for &t in s.solutions.as_slice() {
            prop_assert!(((rot(&axis, t, &p) - k).norm() - delta).abs() < 1e-9);
            prop_assert!(t > -PI && t <= PI, "{t} outside (-pi, pi]");
        }
        let radius = (p - axis.r - axis.w * axis.w.dot(&(p - axis.r))).norm();
        let kr = (k - axis.r - axis.w * axis.w.dot(&(k - axis.r))).norm();
        if radius > 1e-2 && kr > 1e-2 && s.solutions.len() == 2 {
            prop_assert!(s.solutions.as_slice().iter().any(|&t| angle_diff(t, theta) < 1e-5), "{theta} not in {s:?}");
        }
    }

    #[test]
    fn pk3_least_squares_cannot_be_improved(w in unit_vector(), r in point(), p in point(), k in point(), far in proptest::bool::ANY) {
        let axis = RotationAxis::<B>::new(w, r).unwrap();
        let (p, k) = (V::from(p), V::from(k));
        let dist = |t: f64| (rot(&axis, t, &p) - k).norm();
        // The exact extremes of the distance: radii |u'|, |v'| and the axial gap.
        let (u, v) = (p - axis.r, k - axis.r);
        let (up, vp) = (u - axis.w * axis.w.dot(&u), v - axis.w * axis.w.dot(&v));
        let axial = axis.w.dot(&(u - v));
        let lo = (axial * axial + (up.norm() - vp.norm()).powi(2)).sqrt();
        let hi = (axial * axial + (up.norm() + vp.norm()).powi(2)).sqrt();
        let delta = if far { hi * 1.5 + 1.0 } else { lo * 0.5 };
        let s = pk3(&axis, &p, &k, delta).unwrap();
        prop_assert!(s.is_least_squares || lo < 1e-6, "{s:?} lo {lo} hi {hi} delta {delta}");
        let t = s.solutions.first();
        prop_assert!(t > -PI && t <= PI, "{t} outside (-pi, pi]");
        let err = |t: f64| (dist(t) - delta).abs();
        // The best over the whole circle, not only locally (the nearest and the farthest
        // approach are both stationary).
        let best = (0..720).map(|i| err(-PI + f64::from(i) * PI / 360.0)).fold(f64::INFINITY, f64::min);
        prop_assert!(err(t) <= best + 1e-9, "{s:?}: error {} against {best}", err(t));
    }
}

#[test]
fn degenerate_cases_are_named() {
    let axis = RotationAxis::<B>::new([0.0, 0.0, 1.0], [1.0, 1.0, 0.0]).unwrap();
    let on_axis = V::new(1.0, 1.0, 5.0);
    let s = pk1(&axis, &on_axis, &on_axis).unwrap();
    assert_eq!(s.case, RotationCase::PointOnAxis);
    assert!(!s.is_least_squares);
    let s = pk1(&axis, &on_axis, &V::new(3.0, 1.0, 5.0)).unwrap();
    assert!(s.case == RotationCase::PointOnAxis && s.is_least_squares);
    let s = pk1(&axis, &V::new(3.0, 1.0, 5.0), &on_axis).unwrap();
    assert!(s.case == RotationCase::TargetOnAxis && s.is_least_squares);
    // Different heights along the axis: least squares, with the gap reported.
    let s = pk1(&axis, &V::new(2.0, 1.0, 0.0), &V::new(1.0, 2.0, 3.0)).unwrap();
    assert!(s.is_least_squares && (s.axial_gap - 3.0).abs() < 1e-15 && s.radius_gap.abs() < 1e-15);
    assert!((s.theta - PI / 2.0).abs() < 1e-15);

    let a1 = RotationAxis::<B>::new([1.0, 0.0, 0.0], [0.0; 3]).unwrap();
    let a2 = RotationAxis::<B>::new([0.0, 1.0, 0.0], [0.0; 3]).unwrap();
    let s = pk2(&a1, &a2, &V::zeros(), &V::zeros()).unwrap();
    assert!(s.case == Pk2Case::PointAtIntersection && !s.is_least_squares);
    let s = pk2(&a1, &a2, &V::new(1.0, 0.0, 0.0), &V::zeros()).unwrap();
    assert!(s.case == Pk2Case::TargetAtIntersection && s.is_least_squares);
    let parallel = RotationAxis::<B>::new([1.0, 0.0, 0.0], [0.0, 1.0, 0.0]).unwrap();
    assert!(matches!(
        pk2(&a1, &parallel, &V::x(), &V::y()),
        Err(Error::ParallelAxes { .. })
    ));
    let skew = RotationAxis::<B>::new([0.0, 1.0, 0.0], [0.0, 0.0, 2.0]).unwrap();
    assert!(
        matches!(pk2(&a1, &skew, &V::x(), &V::y()), Err(Error::AxesDoNotIntersect { distance }) if (distance - 2.0).abs() < 1e-12)
    );
    // Skew axes at 53.13 deg (|w1 x w2| = 0.8): the distance is |d . n| / |n| = 1.6 / 0.8.
    let oblique = RotationAxis::<B>::new([0.6, 0.8, 0.0], [0.0, 0.0, 2.0]).unwrap();
    assert!(
        matches!(pk2(&a1, &oblique, &V::x(), &V::y()), Err(Error::AxesDoNotIntersect { distance }) if (distance - 2.0).abs() < 1e-12)
    );

    let s = pk3(&axis, &on_axis, &V::new(4.0, 5.0, 5.0), 5.0).unwrap();
    assert!(s.case == RotationCase::PointOnAxis && !s.is_least_squares);
    assert!(matches!(
        pk3(&axis, &on_axis, &on_axis, -1.0),
        Err(Error::OutOfRange { .. })
    ));
}

#[test]
fn non_finite_points_are_errors() {
    let axis = RotationAxis::<B>::new([0.0, 0.0, 1.0], [0.0; 3]).unwrap();
    let bad = V::new(f64::NAN, 0.0, 0.0);
    assert!(matches!(
        pk1(&axis, &bad, &V::x()),
        Err(Error::NonFinite { .. })
    ));
    assert!(matches!(
        pk1(&axis, &V::x(), &V::new(0.0, f64::INFINITY, 0.0)),
        Err(Error::NonFinite { .. })
    ));
    assert!(matches!(
        pk3(&axis, &V::x(), &V::y(), f64::NAN),
        Err(Error::NonFinite { .. })
    ));
    let a2 = RotationAxis::<B>::new([1.0, 0.0, 0.0], [0.0; 3]).unwrap();
    assert!(matches!(
        pk2(&axis, &a2, &bad, &V::x()),
        Err(Error::NonFinite { .. })
    ));
    assert!(matches!(
        RotationAxis::<B>::new([0.0, 0.0, 2.0], [0.0; 3]),
        Err(Error::NonUnitAxis { .. })
    ));
    assert!(matches!(
        RotationAxis::<B>::from_twist(&Twist::prismatic([1.0, 0.0, 0.0]).unwrap()),
        Err(Error::NotRevolute)
    ));
}

#[test]
fn axis_from_a_revolute_twist() {
    let xi = Twist::<B>::revolute([1.0, 0.0, 0.0], [2.5, 2.9, -10.0]).unwrap();
    let a = RotationAxis::from_twist(&xi).unwrap();
    // The point nearest the origin on the knee axis.
    assert!((a.r - V::new(0.0, 2.9, -10.0)).norm() < 1e-14);
}

#[test]
fn the_faer_backend_gives_the_same_subproblem_answers() {
    let an = RotationAxis::<B>::new([0.0, 0.6, 0.8], [1.0, 2.0, 3.0]).unwrap();
    let af = RotationAxis::<Faer<f64>>::new([0.0, 0.6, 0.8], [1.0, 2.0, 3.0]).unwrap();
    let (p, k) = ([4.0, -1.0, 2.0], [0.5, 3.0, -2.0]);
    let sn = pk1(&an, &V::from(p), &V::from(k)).unwrap();
    let sf = pk1(
        &af,
        &Faer::<f64>::vec3(p[0], p[1], p[2]),
        &Faer::<f64>::vec3(k[0], k[1], k[2]),
    )
    .unwrap();
    assert!((sn.theta - sf.theta).abs() < 1e-12 && sn.is_least_squares == sf.is_least_squares);
}

fn leg_axis(i: usize) -> RotationAxis<B> {
    let leg = screwkin::robonova::model::robonova_right_leg::<B>();
    RotationAxis::from_twist(&leg.joints()[i].twist).unwrap()
}

proptest! {
    /// On the Robonova leg: each joint alone moves a point of the foot; PK1 about that joint's
    /// axis recovers the angle from forward kinematics.
    #[test]
    fn pk1_recovers_each_leg_joint_from_forward_kinematics(i in 0usize..5, theta in -3.1..3.1f64) {
        let leg = screwkin::robonova::model::robonova_right_leg::<B>();
        let mut q = [0.0; 5];
        q[i] = theta;
        // A point of the foot off every joint axis, in the foot frame.
        let toe = V::new(1.5, 1.5, -1.0);
        let p = leg.home().act(&toe);
        let k = leg.fk_space(&q).unwrap().act(&toe);
        let s = pk1(&leg_axis(i), &p, &k).unwrap();
        prop_assert!(!s.is_least_squares);
        prop_assert!(angle_diff(s.theta, theta) < 1e-9, "joint {}: {} vs {theta}", i + 1, s.theta);
    }

    /// The knee alone sets the distance from the hip-pitch axis point to the ankle-pitch
    /// axis point: PK3 about the knee recovers the knee angle among its two solutions.
    #[test]
    fn pk3_recovers_the_knee_angle_from_a_distance(t2 in -1.5..1.5f64, t3 in -1.7..0.5f64) {
        let leg = screwkin::robonova::model::robonova_right_leg::<B>();
        let q = [0.0, t2, t3, 0.0, 0.0];
        let points = leg.axis_points(&q).unwrap();
        let hip = points[1];
        let delta = (points[3] - hip).norm();
        let home = leg.axis_points(&[0.0; 5]).unwrap();
        // In the thigh's frame the hip point is fixed: undo the hip pitch.
        let s = pk3(&leg_axis(2), &home[3], &home[1], delta).unwrap();
        prop_assert!(!s.is_least_squares);
        prop_assert!(s.solutions.as_slice().iter().any(|&t| angle_diff(t, t3) < 1e-9), "{t3} not in {s:?}");
    }
}

/// The solution counts: two for PK2 and PK3 where two circles cross, one where they touch or
/// miss; never none, and the slice has the count's length.
#[test]
fn solution_counts_are_reported() {
    let z = RotationAxis::<B>::new([0.0, 0.0, 1.0], [0.0, 0.0, 0.0]).unwrap();
    let x = RotationAxis::<B>::new([1.0, 0.0, 0.0], [0.0, 0.0, 0.0]).unwrap();
    // p = e_y turned by 0.5 about x, then by 0.3 about z.
    let (a, b) = (0.5_f64, 0.3_f64);
    let k = Vector3::new(-b.sin() * a.cos(), b.cos() * a.cos(), a.sin());
    let two = pk2(&z, &x, &Vector3::new(0.0, 1.0, 0.0), &k).unwrap();
    assert_eq!(two.solutions.len(), 2);
    assert_eq!(two.solutions.as_slice().len(), 2);
    assert!(!two.solutions.is_empty());
    let p = Vector3::new(1.0, 0.0, 0.0);
    let crossing = pk3(&z, &p, &Vector3::new(0.0, 2.0, 0.0), 2.0).unwrap();
    assert_eq!(crossing.solutions.len(), 2);
    let missing = pk3(&z, &p, &Vector3::new(0.0, 2.0, 0.0), 9.0).unwrap();
    assert_eq!(missing.solutions.len(), 1);
    assert_eq!(missing.solutions.as_slice().len(), 1);
    assert!(!missing.solutions.is_empty());
    assert!(missing.is_least_squares);
}

/// PK1's exactness tolerance is `TOLERANCE_EPS eps (1 + |u| + |v|)`: a radius gap of half of
/// it is exact and of twice it least squares, for large points (where the `|u| + |v|` term
/// dominates) and for tiny ones (where the `1` does).
#[test]
fn pk1_decides_exactness_at_its_documented_tolerance() {
    use screwkin::subproblems::TOLERANCE_EPS;
    let z = RotationAxis::<B>::new([0.0, 0.0, 1.0], [0.0, 0.0, 0.0]).unwrap();
    for r in [1000.0_f64, 1e-3] {
        let tol = TOLERANCE_EPS * f64::EPSILON * (1.0 + 2.0 * r);
        for (gap, least_squares) in [(0.5 * tol, false), (2.0 * tol, true)] {
            let s = pk1(
                &z,
                &Vector3::new(r, 0.0, 0.0),
                &Vector3::new(0.0, r + gap, 0.0),
            )
            .unwrap();
            assert_eq!(s.is_least_squares, least_squares, "r = {r}, gap = {gap:e}");
            assert!((s.theta - PI / 2.0).abs() < 1e-12);
        }
    }
}

/// At the tolerance itself the answer is exact (`gap <= tol`), one ulp beyond it least
/// squares: for the radius gap and for the axial gap, at points chosen so that the gap and
/// the documented tolerance `TOLERANCE_EPS eps (1 + |u| + |v|)` are equal in f64.
#[test]
fn pk1_exactness_includes_the_tolerance_itself() {
    use screwkin::subproblems::TOLERANCE_EPS;
    let z = RotationAxis::<B>::new([0.0, 0.0, 1.0], [0.0, 0.0, 0.0]).unwrap();
    // Radius: |u| = 3.5 + h and |v| = 3.5 - h with 2h = TOLERANCE_EPS eps 8, so that
    // 1 + |u| + |v| = 8 and the gap 2h equal the tolerance exactly in f64.
    let h = TOLERANCE_EPS * f64::EPSILON * 4.0;
    let (pr, kr) = (
        Vector3::new(3.5 + h, 0.0, 0.0),
        Vector3::new(0.0, 3.5 - h, 0.0),
    );
    let tol_r = TOLERANCE_EPS * f64::EPSILON * (1.0 + (pr.norm() + kr.norm()));
    assert_eq!(pr.norm() - kr.norm(), tol_r);
    assert!(!pk1(&z, &pr, &kr).unwrap().is_least_squares);
    let beyond = Vector3::new(0.0, (3.5 - h).next_down(), 0.0);
    assert!(pk1(&z, &pr, &beyond).unwrap().is_least_squares);
    // Axial: p = (1, 0, 0), k = (0, 1, h) with h equal to the tolerance (|k| = 1 to the
    // last bit).
    let p = Vector3::new(1.0, 0.0, 0.0);
    let tol = |k: &V| TOLERANCE_EPS * f64::EPSILON * (1.0 + (p.norm() + k.norm()));
    let h = TOLERANCE_EPS * f64::EPSILON * 3.0;
    let axial = Vector3::new(0.0, 1.0, h);
    assert_eq!(tol(&axial), h);
    assert!(!pk1(&z, &p, &axial).unwrap().is_least_squares);
    assert!(
        pk1(&z, &p, &Vector3::new(0.0, 1.0, h.next_up()))
            .unwrap()
            .is_least_squares
    );
}

/// The intersection of two axes: the common point, whatever points on the axes describe them
/// and at any angle between them; axes farther apart than `TOLERANCE_EPS eps (1 + |r_a| +
/// |r_b|)` do not intersect (at the tolerance itself they do), parallel axes are an error.
#[test]
fn axes_intersect_at_their_common_point_within_the_tolerance() {
    use screwkin::subproblems::{intersection, TOLERANCE_EPS};
    let c = Vector3::new(1.0, -2.0, 0.5);
    let (w1, w2) = (Vector3::new(0.0, 0.6, 0.8), Vector3::new(0.0, 0.0, 1.0)); // sin = 0.6
    let axis = |w: V, r: V| RotationAxis::<B>::new([w.x, w.y, w.z], [r.x, r.y, r.z]).unwrap();
    let (a, b) = (axis(w1, c + w1 * 3.0), axis(w2, c - w2 * 7.0));
    assert!((intersection(&a, &b).unwrap() - c).norm() < 1e-13);
    // Far from the origin, offset along the common normal by half and by twice the
    // tolerance (whose size term dominates there).
    let far = Vector3::new(600.0, -500.0, 400.0);
    let n = w1.cross(&w2).normalize();
    let (ra, rb) = (far + w1 * 300.0, far - w2 * 200.0);
    let tol = TOLERANCE_EPS * f64::EPSILON * (1.0 + ra.norm() + rb.norm());
    assert!(intersection(&axis(w1, ra), &axis(w2, rb + n * (0.5 * tol))).is_ok());
    assert!(matches!(
        intersection(&axis(w1, ra), &axis(w2, rb + n * (2.0 * tol))),
        Err(Error::AxesDoNotIntersect { .. })
    ));
    // At the tolerance itself: x and y axes 1000 eps (1 + d) apart, a fixed point of f64.
    let d = tolerance_at_its_own_size();
    let x_axis = axis(Vector3::x(), Vector3::zeros());
    assert!(intersection(&x_axis, &axis(Vector3::y(), Vector3::new(0.0, 0.0, d))).is_ok());
    assert!(intersection(
        &x_axis,
        &axis(Vector3::y(), Vector3::new(0.0, 0.0, d.next_up()))
    )
    .is_err());
    assert!(matches!(
        intersection(&x_axis, &axis(Vector3::x(), Vector3::new(0.0, 1.0, 0.0))),
        Err(Error::ParallelAxes { .. })
    ));
}

/// PK2's exactness tolerance, `TOLERANCE_EPS eps (1 + |u| + |v|)` with `u`, `v` measured from
/// the axes' intersection: far from it a radius mismatch of half the tolerance is exact and of
/// twice it least squares; with `p` at the intersection, `k` within the tolerance of it (the
/// tolerance itself included) is exact and beyond it least squares.
#[test]
fn pk2_decides_exactness_at_its_documented_tolerance() {
    use screwkin::subproblems::TOLERANCE_EPS;
    let z = RotationAxis::<B>::new([0.0, 0.0, 1.0], [0.0, 0.0, 0.0]).unwrap();
    let x = RotationAxis::<B>::new([1.0, 0.0, 0.0], [0.0, 0.0, 0.0]).unwrap();
    let (a, b) = (0.5_f64, 0.3_f64);
    let dir = Vector3::new(-b.sin() * a.cos(), b.cos() * a.cos(), a.sin());
    let r = 1000.0;
    let p = Vector3::new(0.0, r, 0.0);
    let tol = TOLERANCE_EPS * f64::EPSILON * (1.0 + 2.0 * r);
    for (gap, least_squares) in [(0.5 * tol, false), (2.0 * tol, true)] {
        let s = pk2(&z, &x, &p, &(dir * (r + gap))).unwrap();
        assert_eq!(s.solutions.len(), 2);
        assert_eq!(s.is_least_squares, least_squares, "gap {gap:e}");
    }
    let origin = Vector3::zeros();
    let d = tolerance_at_its_own_size();
    let at = |k: V| pk2(&z, &x, &origin, &k).unwrap();
    assert_eq!(at(origin).case, Pk2Case::PointAtIntersection);
    assert!(!at(origin).is_least_squares);
    assert!(!at(Vector3::new(0.0, 0.0, d)).is_least_squares);
    assert!(at(Vector3::new(0.0, 0.0, d.next_up() * 4.0)).is_least_squares);
    assert!(at(Vector3::new(0.0, 3.0, 4.0)).is_least_squares);
}

/// PK3 where the circle of `p` touches the sphere of radius `delta` about `k` (one exact
/// solution), just misses it (least squares) or crosses it (two); with `p` or `k` on the
/// axis (every angle gives the same distance); and far from the origin, where the size term
/// of the tolerance dominates.
#[test]
fn pk3_tangent_missing_crossing_and_on_the_axis() {
    let z = RotationAxis::<B>::new([0.0, 0.0, 1.0], [0.0, 0.0, 0.0]).unwrap();
    for scale in [1.0, 1000.0] {
        let p = Vector3::new(scale, 0.0, 0.0);
        let k = Vector3::new(0.0, 3.0 * scale, 0.5 * scale);
        let (nearest, farthest) = (
            (4.0 + 0.25_f64).sqrt() * scale,
            (16.0 + 0.25_f64).sqrt() * scale,
        );
        let tangent = pk3(&z, &p, &k, nearest).unwrap();
        assert!(!tangent.is_least_squares, "{scale}: {tangent:?}");
        assert_eq!(tangent.solutions.len(), 1);
        assert!((tangent.solutions.first() - PI / 2.0).abs() < 1e-6);
        let far = pk3(&z, &p, &k, farthest).unwrap();
        assert!(!far.is_least_squares && far.solutions.len() == 1);
        assert!((far.solutions.first() + PI / 2.0).abs() < 1e-6);
        for (delta, theta) in [
            (nearest * (1.0 - 1e-6), PI / 2.0),
            (farthest * (1.0 + 1e-6), -PI / 2.0),
        ] {
            let miss = pk3(&z, &p, &k, delta).unwrap();
            assert!(miss.is_least_squares, "{scale}, {delta}: {miss:?}");
            assert!((miss.solutions.first() - theta).abs() < 1e-9);
        }
        let crossing = pk3(&z, &p, &k, 0.5 * (nearest + farthest)).unwrap();
        assert!(!crossing.is_least_squares && crossing.solutions.len() == 2);
    }
    // p on the axis: the distance to k is the same at every angle.
    let on = Vector3::new(0.0, 0.0, 2.0);
    let k = Vector3::new(3.0, 0.0, 6.0);
    let d = (on - k).norm();
    let exact = pk3(&z, &on, &k, d).unwrap();
    assert_eq!(exact.case, RotationCase::PointOnAxis);
    assert!(!exact.is_least_squares);
    assert!(pk3(&z, &on, &k, d + 1e-6).unwrap().is_least_squares);
    // k on the axis.
    let target = pk3(&z, &k, &on, d).unwrap();
    assert_eq!(target.case, RotationCase::TargetOnAxis);
    assert!(!target.is_least_squares);
    assert!(pk3(&z, &k, &on, d - 1e-6).unwrap().is_least_squares);
}

/// PK2 where the circles touch (one exact solution): `p = e_y` about `x` reaches `k = e_z`
/// only through `c = e_z`, which the first axis `z` leaves in place.
#[test]
fn pk2_tangent_circles_give_one_exact_solution() {
    let z = RotationAxis::<B>::new([0.0, 0.0, 1.0], [0.0, 0.0, 0.0]).unwrap();
    let x = RotationAxis::<B>::new([1.0, 0.0, 0.0], [0.0, 0.0, 0.0]).unwrap();
    let (p, k) = (Vector3::new(0.0, 1.0, 0.0), Vector3::new(0.0, 0.0, 1.0));
    let s = pk2(&z, &x, &p, &k).unwrap();
    assert_eq!(s.case, Pk2Case::OneSolution);
    assert!(!s.is_least_squares, "{s:?}");
    let (t1, t2) = s.solutions.first();
    assert!((rot(&z, t1, &rot(&x, t2, &p)) - k).norm() < 1e-12);
}

/// PK2 with tangent circles where the touching point `c = (1, 1, 0)` lies on neither axis,
/// so that both angles are determined: about `w2 = y`, `p = (0, 1, 1)` turns by +90 deg to
/// `c`; about `w1 = x`, `c` turns by +90 deg to `k = (1, 0, 1)` (worked by hand: `Rot_y(90)`
/// maps `(x, y, z)` to `(z, y, -x)` and `Rot_x(90)` maps it to `(x, -z, y)`). With `w1 . w2 =
/// 0` and `|u| = |v|`, `alpha = w1 . v` and `beta = w2 . u` (of `z` itself) are both 1, so
/// `gamma^2 = |u|^2 - alpha^2 - beta^2 = 2 - 1 - 1` is exactly zero: one solution.
#[test]
fn pk2_tangent_circles_off_the_axes_give_both_angles() {
    let x = RotationAxis::<B>::new([1.0, 0.0, 0.0], [0.0, 0.0, 0.0]).unwrap();
    let y = RotationAxis::<B>::new([0.0, 1.0, 0.0], [0.0, 0.0, 0.0]).unwrap();
    let (p, k) = (Vector3::new(0.0, 1.0, 1.0), Vector3::new(1.0, 0.0, 1.0));
    let s = pk2(&x, &y, &p, &k).unwrap();
    assert_eq!(s.case, Pk2Case::OneSolution, "{s:?}");
    assert!(!s.is_least_squares, "{s:?}");
    let (t1, t2) = s.solutions.first();
    assert!(
        (t1 - PI / 2.0).abs() < 1e-12 && (t2 - PI / 2.0).abs() < 1e-12,
        "{s:?}"
    );
    assert!((rot(&y, t2, &p) - Vector3::new(1.0, 1.0, 0.0)).norm() < 1e-12);
    assert!((rot(&x, t1, &rot(&y, t2, &p)) - k).norm() < 1e-12);
}

/// PK3 with `delta = 0` (k on the circle of p): exact; for k opposite p the angle is pi,
/// returned as pi (the range is (-pi, pi]), not -pi or beyond.
#[test]
fn pk3_with_zero_distance_and_the_angle_pi() {
    let z = RotationAxis::<B>::new([0.0, 0.0, 1.0], [0.0, 0.0, 0.0]).unwrap();
    let s = pk3(
        &z,
        &Vector3::new(1.0, 0.0, 0.0),
        &Vector3::new(0.0, 1.0, 0.0),
        0.0,
    )
    .unwrap();
    assert!(!s.is_least_squares);
    assert!((s.solutions.first() - PI / 2.0).abs() < 1e-6);
    let opposite = pk3(
        &z,
        &Vector3::new(1.0, 0.0, 0.0),
        &Vector3::new(-1.0, 0.0, 0.0),
        0.0,
    )
    .unwrap();
    assert!(!opposite.is_least_squares);
    assert_eq!(opposite.solutions.len(), 1);
    assert_eq!(opposite.solutions.first(), PI);
}

/// PK2's radius mismatch at the tolerance itself is exact, one ulp beyond it least squares:
/// `|u| = 3.5 + h`, `|v| = 3.5 - h` with `2h = TOLERANCE_EPS eps 8`, the tolerance at
/// `1 + |u| + |v| = 8`, all exact in f64.
#[test]
fn pk2_radius_mismatch_at_the_tolerance() {
    use screwkin::subproblems::TOLERANCE_EPS;
    let z = RotationAxis::<B>::new([0.0, 0.0, 1.0], [0.0, 0.0, 0.0]).unwrap();
    let x = RotationAxis::<B>::new([1.0, 0.0, 0.0], [0.0, 0.0, 0.0]).unwrap();
    let h = TOLERANCE_EPS * f64::EPSILON * 4.0;
    let p = Vector3::new(0.0, 3.5 + h, 0.0);
    assert!(
        !pk2(&z, &x, &p, &Vector3::new(0.0, 0.0, 3.5 - h))
            .unwrap()
            .is_least_squares
    );
    let beyond = Vector3::new(0.0, 0.0, (3.5 - h).next_down());
    assert!(pk2(&z, &x, &p, &beyond).unwrap().is_least_squares);
}

/// PK2 with `|u|` and `|v|` unequal but within the radius tolerance: exact, one solution, and
/// the foot of the rotations as near `k` as the mismatch allows (the residual is `||u| -
/// |v||`). In both cases the intermediate point's `gamma^2` is 0 for the directions, but
/// not for `z`'s own form taken with unequal radii (6cda4bf did so within the whole radius
/// tolerance): there it was `|u|^2 - |v|^2` times a cosine, 14h here, two solutions with a
/// residual of about 3.5e-6, in the first case, and in the second two solutions 4.5e-4 rad
/// off, each flagged exact.
#[test]
fn pk2_radii_unequal_within_the_tolerance() {
    use screwkin::subproblems::TOLERANCE_EPS;
    let eps = f64::EPSILON;
    let check = |w1: &RotationAxis<B>, w2: &RotationAxis<B>, p: V, k: V, t2_expected: f64| {
        let s = pk2(w1, w2, &p, &k).unwrap();
        assert!(!s.is_least_squares, "{s:?}");
        assert_eq!(s.case, Pk2Case::OneSolution, "{s:?}");
        let (t1, t2) = s.solutions.first();
        assert!((t2 - t2_expected).abs() < 1e-12, "{s:?}");
        let gap = p.norm() - k.norm();
        let residual = (rot(w1, t1, &rot(w2, t2, &p)) - k).norm();
        assert!(
            residual <= 1.01 * gap + 4.0 * eps * p.norm(),
            "{residual:e} {gap:e}"
        );
        let tol = TOLERANCE_EPS * eps * (1.0 + p.norm() + k.norm());
        assert!(gap <= tol, "the case is within the radius tolerance");
    };
    // k on the first axis (z), |u| - |v| = 2h, the radius tolerance itself: theta2 takes p
    // to (0, 0, |u|) about x, +90 deg.
    let z = RotationAxis::<B>::new([0.0, 0.0, 1.0], [0.0, 0.0, 0.0]).unwrap();
    let x = RotationAxis::<B>::new([1.0, 0.0, 0.0], [0.0, 0.0, 0.0]).unwrap();
    let h = TOLERANCE_EPS * eps * 4.0;
    let (p, k) = (V::new(0.0, 3.5 + h, 0.0), V::new(0.0, 0.0, 3.5 - h));
    check(&z, &x, p, k, PI / 2.0);
    // Tangent circles off the axes (as pk2_tangent_circles_off_the_axes_give_both_angles) at
    // |u| = 1e-6, |v| = |u| (1 - 1e-7): 1e-13 apart, within the tolerance 2.2e-13 (whose
    // floor TOLERANCE_EPS eps is absolute).
    let y = RotationAxis::<B>::new([0.0, 1.0, 0.0], [0.0, 0.0, 0.0]).unwrap();
    let s = 1e-6 / 2f64.sqrt();
    let (p, k) = (
        V::new(0.0, s, s),
        V::new(1.0, 0.0, 1.0) * (s * (1.0 - 1e-7)),
    );
    check(&x, &y, p, k, PI / 2.0);
}

/// PK3 with `p` on the axis decides exactness with `TOLERANCE_EPS eps (1 + |u| + |v| +
/// delta)`: half of it is exact, twice it least squares, when `|v|` dominates the size.
#[test]
fn pk3_on_the_axis_decides_at_its_documented_tolerance() {
    use screwkin::subproblems::TOLERANCE_EPS;
    let z = RotationAxis::<B>::new([0.0, 0.0, 1.0], [0.0, 0.0, 0.0]).unwrap();
    let p = Vector3::new(0.0, 0.0, 10.0);
    let k = Vector3::new(600.0, 0.0, 10.0 + 800.0);
    let d = (k - p).norm();
    let tol = TOLERANCE_EPS * f64::EPSILON * (1.0 + p.norm() + k.norm() + d);
    assert!(!pk3(&z, &p, &k, d + 0.5 * tol).unwrap().is_least_squares);
    assert!(pk3(&z, &p, &k, d + 2.0 * tol).unwrap().is_least_squares);
}

/// PK3's tolerance on the cosine, `tol (1 + size) / (|u'| |v'|)`, at two scales: a
/// near-tangent miss whose cosine exceeds 1 by 1e-10 at radius 1000 is least squares (the
/// tolerance there is about 9e-13), and one exceeding 1 by 1e-8 at radius 1e-3 is within it
/// (about 2e-7 there), exact with one solution.
#[test]
fn pk3_cosine_tolerance_at_two_scales() {
    let z = RotationAxis::<B>::new([0.0, 0.0, 1.0], [0.0, 0.0, 0.0]).unwrap();
    // cos_phi - 1 = (a^2 - delta^2) / (2 r^2) with p = (r, 0, 0), k = (r, 0, a).
    let case = |r: f64, a: f64, excess: f64| {
        let delta = (a * a - excess * 2.0 * r * r).sqrt();
        pk3(
            &z,
            &Vector3::new(r, 0.0, 0.0),
            &Vector3::new(r, 0.0, a),
            delta,
        )
        .unwrap()
    };
    let far = case(1000.0, 1.0, 1e-10);
    assert!(far.is_least_squares, "{far:?}");
    let small = case(1e-3, 1e-3, 1e-8);
    assert!(!small.is_least_squares, "{small:?}");
    assert_eq!(small.solutions.len(), 1);
}

/// Each tolerance decision of PK2 and PK3 at the tolerance itself, to the last bit: "within
/// the tolerance" includes it. The inputs are chosen so that the decided quantity equals its
/// tolerance exactly in f64 (each found by solving the code's documented formula for the
/// input and checking the rounding by hand), and a few ulp of the input beyond it flip the
/// decision, so each case pins the comparison itself (`>` against `>=`).
#[test]
fn pk2_and_pk3_at_the_tolerance_itself() {
    use screwkin::subproblems::TOLERANCE_EPS;
    let eps = f64::EPSILON;
    let z = RotationAxis::<B>::new([0.0, 0.0, 1.0], [0.0, 0.0, 0.0]).unwrap();
    let x = RotationAxis::<B>::new([1.0, 0.0, 0.0], [0.0, 0.0, 0.0]).unwrap();
    // PK2, axes z and x, p = (0, 1, 0), k = (0, sqrt(2000 eps), c) with c = 1 - 1000 eps
    // (exact in f64; |k| = 1 to the last bit): alpha = w1 . k = c, beta = 0, and gamma^2 =
    // |u|^2 - c^2 = 1 - (1 - 2000 eps) = 2000 eps exactly (c^2 rounds to 1 - 2000 eps), the
    // tolerance 1000 eps (1 + 1) |u|^2 itself: the circles touch (one solution). One ulp
    // below c, gamma^2 is 2001 eps: two solutions; one ulp above, 1999 eps: one. Scaled by
    // 8 or 1/8 (powers of 2: every operation scales exactly), gamma^2 and its tolerance both
    // scale by the square, so the decisions stay (a tolerance not scaled with |u|^2, or
    // divided by it, would flip them).
    let g = (2.0 * TOLERANCE_EPS * eps).sqrt();
    let c = 1.0 - TOLERANCE_EPS * eps;
    for scale in [1.0, 8.0, 0.125] {
        let p = Vector3::new(0.0, scale, 0.0);
        let k = |c: f64| Vector3::new(0.0, scale * g, scale * c);
        let touch = pk2(&z, &x, &p, &k(c)).unwrap();
        assert_eq!(touch.case, Pk2Case::OneSolution, "{scale}: {touch:?}");
        assert!(!touch.is_least_squares, "{scale}: {touch:?}");
        let cross = pk2(&z, &x, &p, &k(c.next_down())).unwrap();
        assert_eq!(cross.case, Pk2Case::TwoSolutions, "{scale}: {cross:?}");
        let within = pk2(&z, &x, &p, &k(c.next_up())).unwrap();
        assert_eq!(within.case, Pk2Case::OneSolution, "{scale}: {within:?}");
    }
    // PK3 with p = k at the origin, on the axis: |d - delta| = delta; the tolerance is
    // 1000 eps (1 + delta), whose fixed point delta = 1000 eps (1 + delta) is exact.
    let origin = Vector3::zeros();
    let t = tolerance_at_its_own_size();
    assert!(!pk3(&z, &origin, &origin, t).unwrap().is_least_squares);
    assert!(
        pk3(&z, &origin, &origin, t.next_up())
            .unwrap()
            .is_least_squares
    );
    // PK3, p = (1, 0, 0), k = (2, 0, 0): the nearest distance is 1, and at this delta the
    // cosine is 1 + cos_tol exactly (exact, one solution: theta0 = 0).
    let (p, k) = (Vector3::new(1.0, 0.0, 0.0), Vector3::new(2.0, 0.0, 0.0));
    let near: f64 = 0.9999999999944491;
    let s = pk3(&z, &p, &k, near).unwrap();
    assert!(!s.is_least_squares, "{s:?}");
    assert_eq!(s.solutions.len(), 1);
    assert!(pk3(&z, &p, &k, near - 1e-15).unwrap().is_least_squares);
    // PK3, p = k = (1, 0, 0): the farthest distance is 2, and at this delta the cosine is
    // -1 - cos_tol exactly (exact, one solution: theta0 + pi).
    let far: f64 = 2.0000000000027756;
    let s = pk3(&z, &p, &p, far).unwrap();
    assert!(!s.is_least_squares, "{s:?}");
    assert!((s.solutions.first().abs() - PI).abs() < 1e-5, "{s:?}");
    assert!(pk3(&z, &p, &p, far + 1e-15).unwrap().is_least_squares);
}

/// PK3's merged double root is the first root of the two-solution branch, `theta0 + phi`:
/// as the two roots merge (phi below sqrt(cos_tol)), the one answer is the continuation of
/// `solutions.first()`, not its mirror `theta0 - phi`. Here theta0 = 0 (p and k in the same
/// half-plane), so the merged root is positive.
#[test]
fn pk3_merged_root_continues_the_first_root() {
    let z = RotationAxis::<B>::new([0.0, 0.0, 1.0], [0.0, 0.0, 0.0]).unwrap();
    let (r, a) = (1e-3, 1e-3);
    let (p, k) = (Vector3::new(r, 0.0, 0.0), Vector3::new(r, 0.0, a));
    // |exp(z theta) p - k|^2 = a^2 + 2 r^2 (1 - cos theta): phi = 1.4e-4 merges (cos_tol is
    // about 2e-7 here, sqrt 4.5e-4), phi = 1e-2 does not.
    for (phi, merged) in [(1.4e-4_f64, true), (1e-2, false)] {
        let delta = (a * a + 2.0 * r * r * (1.0 - phi.cos())).sqrt();
        let s = pk3(&z, &p, &k, delta).unwrap();
        assert!(!s.is_least_squares, "{s:?}");
        assert_eq!(s.solutions.len() == 1, merged, "{s:?}");
        assert!((s.solutions.first() - phi).abs() < 1e-6, "{phi}: {s:?}");
    }
}

/// The angles are in `(-pi, pi]`: where atan2 would give `-pi` (a sine of `-0`, or one so
/// small that `atan2(s, -1)` rounds to `-pi`), PK1 returns `pi`, the same rotation.
#[test]
fn pk1_half_turn_is_pi_not_minus_pi() {
    let cases = [
        ([-1.0, 0.0, 0.0], [0.0, 1.0, -0.0], [0.0, -1.0, 0.0]),
        ([0.0, 0.0, 1.0], [1.0, 0.0, 0.0], [-1.0, -1e-300, 0.0]),
        ([0.0, 0.0, 1.0], [1.0, 0.0, 0.0], [-1.0, -1e-17, 0.0]),
    ];
    for (w, p, k) in cases {
        let axis = RotationAxis::<B>::new(w, [0.0, 0.0, 0.0]).unwrap();
        let s = pk1(&axis, &Vector3::from(p), &Vector3::from(k)).unwrap();
        assert_eq!(s.theta, PI, "{w:?} {p:?} {k:?}: {s:?}");
        assert!(!s.is_least_squares);
    }
    // Just above -pi stays where it is.
    let axis = RotationAxis::<B>::new([0.0, 0.0, 1.0], [0.0, 0.0, 0.0]).unwrap();
    let s = pk1(
        &axis,
        &Vector3::new(1.0, 0.0, 0.0),
        &Vector3::new(-1.0, -1e-9, 0.0),
    )
    .unwrap();
    assert!((s.theta + PI - 1e-9).abs() < 1e-15, "{s:?}");
}

/// The axes' intersection tells parallel axes at its tolerance, `|w1 x w2| <= 1000 eps`
/// (about 2.2e-13): axes at a sine of 1e-12 meet (here at `(1, 2, 3)`, the point both are
/// given through: where else they would meet is ill-conditioned, about eps / sine), at 1e-13
/// they are parallel, and the error gives the sine.
#[test]
fn intersection_tells_parallel_axes_at_its_tolerance() {
    use screwkin::subproblems::intersection;
    let at = V::new(1.0, 2.0, 3.0);
    let a = RotationAxis::<B>::new([1.0, 0.0, 0.0], at.into()).unwrap();
    let b = |sine: f64| {
        let w = V::new((1.0 - sine * sine).sqrt(), sine, 0.0);
        RotationAxis::<B>::new(w.into(), at.into()).unwrap()
    };
    let r = intersection(&a, &b(1e-12)).unwrap();
    assert_eq!(r, at);
    assert!(matches!(
        intersection(&a, &b(1e-13)),
        Err(Error::ParallelAxes { sine }) if (sine - 1e-13).abs() < 1e-16
    ));
}

/// PK2 on dual numbers: the derivatives of its angles along two motions of the target, from
/// the definition. Turning `k` about the first axis by `e` turns `theta1` by `e` and leaves
/// `theta2`; stretching `k` away from the intersection (`|v|` grows, `|u|` does not) leaves
/// both, since the answer where `|u| != |v|` is that of the directions, which do not move.
/// (The form of `z` itself, which plain floats take where the radii are equal to rounding,
/// has the same values there but not these derivatives: stretching moves its angles.)
#[test]
fn pk2_derivatives_along_the_target_on_dual_numbers() {
    use screwkin::backend::dual::Dual;
    use screwkin::backend::Arrays;
    type D = Arrays<Dual<f64>>;
    let c = |x: f64| Dual::<f64>::new(x, 0.0);
    let (w1, w2) = ([1.0, 0.0, 0.0], [0.0, 0.6, 0.8]);
    let a1 = RotationAxis::<B>::new(w1, [0.0; 3]).unwrap();
    let a2 = RotationAxis::<B>::new(w2, [0.0; 3]).unwrap();
    let d1 = RotationAxis::<D>::new(w1.map(c), [c(0.0); 3]).unwrap();
    let d2 = RotationAxis::<D>::new(w2.map(c), [c(0.0); 3]).unwrap();
    let p = V::new(0.3, -0.7, 1.2);
    let k = rot(&a1, 0.4, &rot(&a2, -1.1, &p));
    let plain = pk2(&a1, &a2, &p, &k).unwrap();
    assert_eq!(plain.case, Pk2Case::TwoSolutions, "{plain:?}");
    let pd = [c(p.x), c(p.y), c(p.z)];
    let turn = V::new(w1[0], w1[1], w1[2]).cross(&k);
    for (motion, dk, expected) in [("turn", turn, (1.0, 0.0)), ("stretch", k, (0.0, 0.0))] {
        let kd = [0, 1, 2].map(|i| Dual::<f64>::new(k[i], dk[i]));
        let s = pk2(&d1, &d2, &pd, &kd).unwrap();
        assert_eq!(s.solutions.len(), 2, "{motion}: {s:?}");
        for (i, (t1, t2)) in s.solutions.as_slice().iter().enumerate() {
            let (v1, v2) = plain.solutions.as_slice()[i];
            assert!((t1.value() - v1).abs() < 1e-12 && (t2.value() - v2).abs() < 1e-12);
            let (e1, e2) = (t1.derivative(), t2.derivative());
            assert!(
                (e1 - expected.0).abs() < 1e-9 && (e2 - expected.1).abs() < 1e-9,
                "{motion}, solution {i}: d theta1 = {e1}, d theta2 = {e2}, expected {expected:?}"
            );
        }
    }
}
