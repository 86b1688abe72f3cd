//! screwkin against ik-geo's subproblems and k's forward kinematics on the same random
//! problems.

use proptest::prelude::*;
use screwkin::prelude::*;
use screwkin::robonova::model::robonova_right_leg;
use screwkin::subproblems::{pk1, pk2, pk3, RotationAxis};
use screwkin_peers::{ik_vec, k_foot_rows, k_right_leg};

type B = Nalgebra<f64>;
type V = nalgebra::Vector3<f64>;

fn unit() -> impl Strategy<Value = [f64; 3]> {
    (-1.0..=1.0f64, 0.0..std::f64::consts::TAU).prop_map(|(z, p)| {
        let r = (1.0 - z * z).sqrt();
        [r * p.cos(), r * p.sin(), z]
    })
}

fn point() -> impl Strategy<Value = [f64; 3]> {
    proptest::array::uniform3(-10.0..10.0f64)
}

proptest! {
    #[test]
    fn pk1_agrees_with_ik_geo_subproblem1(w in unit(), p in point(), t in -3.0..3.0f64) {
        let axis = RotationAxis::<B>::new(w, [0.0; 3]).unwrap();
        let xi = Twist::<B>::revolute(w, [0.0; 3]).unwrap();
        let k = xi.exp(t).act(&V::from(p));
        let ours = pk1(&axis, &V::from(p), &k).unwrap();
        let (theirs, ls) = ik_geo::subproblems::subproblem1(&ik_vec(p), &ik_vec(k.into()), &ik_vec(w));
        prop_assert!(!ls && !ours.is_least_squares);
        prop_assert!((ours.theta - theirs).abs() < 1e-9 || V::from(p).cross(&V::from(w)).norm() < 1e-3);
    }

    #[test]
    fn pk3_agrees_with_ik_geo_subproblem3(w in unit(), p in point(), k in point(), t in -3.0..3.0f64) {
        let axis = RotationAxis::<B>::new(w, [0.0; 3]).unwrap();
        let xi = Twist::<B>::revolute(w, [0.0; 3]).unwrap();
        let d = (xi.exp(t).act(&V::from(p)) - V::from(k)).norm();
        let ours = pk3(&axis, &V::from(p), &V::from(k), d).unwrap();
        let (theirs, _) = ik_geo::subproblems::subproblem3(&ik_vec(p), &ik_vec(k), &ik_vec(w), d);
        let theirs: Vec<f64> = match theirs {
            ik_geo::solutionset::SolutionSet2::Zero => vec![],
            ik_geo::solutionset::SolutionSet2::One(a) => vec![a],
            ik_geo::solutionset::SolutionSet2::Two(a, b) => vec![a, b],
        };
        // Every angle of ours is one of theirs (when both find two) and gives the distance.
        for &a in ours.solutions.as_slice() {
            prop_assert!(((xi.exp(a).act(&V::from(p)) - V::from(k)).norm() - d).abs() < 1e-9);
            if theirs.len() == 2 && ours.solutions.len() == 2 {
                prop_assert!(theirs.iter().any(|&b| (a - b).abs() < 1e-6 || (a - b).abs() > 2.0 * std::f64::consts::PI - 1e-6), "{a} vs {theirs:?}");
            }
        }
    }

    #[test]
    fn pk2_agrees_with_ik_geo_subproblem2(w1 in unit(), w2 in unit(), p in point(), t1 in -3.0..3.0f64, t2 in -3.0..3.0f64) {
        prop_assume!(V::from(w1).cross(&V::from(w2)).norm() > 0.1);
        let (a1, a2) = (RotationAxis::<B>::new(w1, [0.0; 3]).unwrap(), RotationAxis::<B>::new(w2, [0.0; 3]).unwrap());
        let (x1, x2) = (Twist::<B>::revolute(w1, [0.0; 3]).unwrap(), Twist::<B>::revolute(w2, [0.0; 3]).unwrap());
        let k = x1.exp(t1).act(&x2.exp(t2).act(&V::from(p)));
        let ours = pk2(&a1, &a2, &V::from(p), &k).unwrap();
        // ik-geo: rot(k1, a) p1 = rot(k2, b) p2, here with p1 = k, k1 = w1 (a = -theta1), p2 = p, k2 = w2.
        let (theirs, _) = ik_geo::subproblems::subproblem2(&ik_vec(k.into()), &ik_vec(p), &ik_vec(w1), &ik_vec(w2));
        let theirs: Vec<(f64, f64)> = match theirs {
            ik_geo::solutionset::SolutionSet2::Zero => vec![],
            ik_geo::solutionset::SolutionSet2::One(a) => vec![a],
            ik_geo::solutionset::SolutionSet2::Two(a, b) => vec![a, b],
        };
        let close = |a: f64, b: f64| { let d = (a - b).rem_euclid(std::f64::consts::TAU); d.min(std::f64::consts::TAU - d) < 1e-6 };
        for &(o1, o2) in ours.solutions.as_slice() {
            prop_assert!(theirs.iter().any(|&(a, b)| close(o1, -a) && close(o2, b)), "{:?} vs {theirs:?}", ours.solutions.as_slice());
        }
    }

    #[test]
    fn leg_forward_kinematics_agrees_with_k(q in proptest::collection::vec(-3.0..3.0f64, 5)) {
        let ours = robonova_right_leg::<B>().fk_space(&q).unwrap().rows();
        let theirs = k_foot_rows(&k_right_leg(), &q);
        for i in 0..4 {
            for j in 0..4 {
                prop_assert!((ours[i][j] - theirs[i][j]).abs() < 1e-12, "{ours:?} vs {theirs:?}");
            }
        }
    }
}
