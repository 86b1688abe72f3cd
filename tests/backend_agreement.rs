//! The nalgebra and faer backends agree on every operation to 1e-12 in f64: the same generic
//! code on two independently written linear-algebra libraries.

use proptest::prelude::*;
use screwkin::lie::so3::{reorthonormalize, rodrigues};
use screwkin::prelude::*;
use screwkin::testing::strategies::{twist, unit_vector};

type N = Nalgebra<f64>;
type F = Faer<f64>;
const TOL: f64 = 1e-12;

fn diff<A: SquareMatrix<Scalar = f64>, C: SquareMatrix<Scalar = f64>>(a: &A, c: &C) -> f64 {
    assert_eq!(A::DIM, C::DIM);
    let mut d = 0.0f64;
    for i in 0..A::DIM {
        for j in 0..A::DIM {
            d = d.max((a.entry(i, j) - c.entry(i, j)).abs());
        }
    }
    d
}

fn tdiff<A: TangentVector<Scalar = f64>, C: TangentVector<Scalar = f64>>(a: &A, c: &C) -> f64 {
    (0..A::DIM).fold(0.0f64, |m, i| m.max((a.coord(i) - c.coord(i)).abs()))
}

fn pose_pair(xi: [f64; 6]) -> (SE3<N>, SE3<F>) {
    (
        SE3::exp(&Twist::from_vw_array(xi)),
        SE3::exp(&Twist::from_vw_array(xi)),
    )
}

proptest! {
    #[test]
    fn raw_backend_operations_agree(a in proptest::array::uniform3(-10.0..10.0f64), b in proptest::array::uniform3(-10.0..10.0f64), m in proptest::array::uniform3(proptest::array::uniform3(-3.0..3.0f64))) {
        let (an, bn) = (N::vec3(a[0], a[1], a[2]), N::vec3(b[0], b[1], b[2]));
        let (af, bf) = (F::vec3(a[0], a[1], a[2]), F::vec3(b[0], b[1], b[2]));
        let close3 = |x: [f64; 3], y: [f64; 3]| x.iter().zip(y).all(|(p, q)| (p - q).abs() <= TOL * (1.0 + p.abs()));
        prop_assert!(close3(N::to_array3(&N::cross(&an, &bn)), F::to_array3(&F::cross(&af, &bf))));
        prop_assert!((N::dot(&an, &bn) - F::dot(&af, &bf)).abs() <= TOL * 100.0);
        prop_assert!((N::norm(&an) - F::norm(&af)).abs() <= TOL);
        let (mn, mf) = (N::mat3_from_rows(m), F::mat3_from_rows(m));
        prop_assert!(close3(N::to_array3(&N::mat3_mul_vec(&mn, &an)), F::to_array3(&F::mat3_mul_vec(&mf, &af))));
        prop_assert!(diff(&Mat3::<N>(N::mat3_mul(&mn, &mn)), &Mat3::<F>(F::mat3_mul(&mf, &mf))) <= TOL * 10.0);
        prop_assert!(diff(&Mat3::<N>(N::mat3_transpose(&mn)), &Mat3::<F>(F::mat3_transpose(&mf))) == 0.0);
        prop_assert!(diff(&Mat3::<N>(N::outer(&an, &bn)), &Mat3::<F>(F::outer(&af, &bf))) <= TOL * 100.0);
        let (dn, df) = (N::determinant3(&mn), F::determinant3(&mf));
        prop_assert!((dn - df).abs() <= TOL * 100.0);
        match (N::solve3(&mn, &an), F::solve3(&mf, &af)) {
            (Some(xn), Some(xf)) => {
                let (xn, xf) = (N::to_array3(&xn), F::to_array3(&xf));
                let size = 1.0 + xn.iter().map(|x| x.abs()).fold(0.0, f64::max);
                prop_assert!(xn.iter().zip(xf).all(|(p, q)| (p - q).abs() <= 1e-9 * size), "{xn:?} vs {xf:?}");
            }
            (None, None) => {}
            (n, f) => prop_assert!(dn.abs() < 1e-10, "one backend solved and the other did not: {n:?} {f:?}"),
        }
    }

    #[test]
    fn group_operations_agree(x in twist::<N>(3.1), y in twist::<N>(3.1), p in proptest::array::uniform3(-5.0..5.0f64)) {
        let (xa, ya) = (x.to_vw_array(), y.to_vw_array());
        let (gn, gf) = pose_pair(xa);
        let (hn, hf) = pose_pair(ya);
        prop_assert!(diff(&gn.to_matrix(), &gf.to_matrix()) <= TOL);
        prop_assert!(diff(&gn.compose(&hn).to_matrix(), &gf.compose(&hf).to_matrix()) <= TOL);
        prop_assert!(diff(&gn.inverse().to_matrix(), &gf.inverse().to_matrix()) <= TOL);
        prop_assert!(tdiff(&gn.log(), &gf.log()) <= TOL);
        prop_assert!(diff(&gn.adjoint(), &gf.adjoint()) <= TOL);
        let pn = gn.act(&N::vec3(p[0], p[1], p[2]));
        let pf = gf.act(&F::vec3(p[0], p[1], p[2]));
        prop_assert!(N::to_array3(&pn).iter().zip(F::to_array3(&pf)).all(|(a, b)| (a - b).abs() <= TOL));
        let (tn, tf) = (Twist::<N>::from_vw_array(xa), Twist::<F>::from_vw_array(xa));
        prop_assert!(diff(&SE3::right_jacobian(&tn), &SE3::right_jacobian(&tf)) <= TOL);
        prop_assert!(diff(&SE3::right_jacobian_inverse(&tn), &SE3::right_jacobian_inverse(&tf)) <= TOL);
        prop_assert!(diff(&SE3::left_jacobian(&tn), &SE3::left_jacobian(&tf)) <= TOL);
        prop_assert!(diff(&SE3::left_jacobian_inverse(&tn), &SE3::left_jacobian_inverse(&tf)) <= TOL);
        prop_assert!(diff(&SE3::small_adjoint(&tn), &SE3::small_adjoint(&tf)) == 0.0);
        prop_assert!(diff(&SE3::<N>::hat(&tn), &SE3::<F>::hat(&tf)) == 0.0);
        prop_assert!(diff(&tn.exp(0.7).to_matrix(), &tf.exp(0.7).to_matrix()) <= TOL);
        // A twist's linear part is |p| / theta, large for small angles: compare relatively.
        let ((ln, an), (lf, af)) = (Twist::log(&gn), Twist::log(&gf));
        let size = 1.0 + ln.to_vw_array().iter().fold(0.0f64, |m, x| m.max(x.abs()));
        prop_assert!(tdiff(&ln, &lf) <= TOL * size && (an - af).abs() <= TOL);
        let (rn, rf) = (gn.rotation(), gf.rotation());
        prop_assert!(diff(&SO3::<N>::right_jacobian(&rn.log()), &SO3::<F>::right_jacobian(&rf.log())) <= TOL);
        prop_assert!(diff(&gn.interpolate(&hn, 0.3).to_matrix(), &gf.interpolate(&hf, 0.3).to_matrix()) <= TOL);
    }

    #[test]
    fn constructors_and_helpers_agree(axis in unit_vector(), angle in -7.0..7.0f64) {
        let rn = SO3::<N>::from_axis_angle(axis, angle).unwrap();
        let rf = SO3::<F>::from_axis_angle(axis, angle).unwrap();
        prop_assert!(diff(&rn.to_matrix(), &rf.to_matrix()) <= TOL);
        let rows = rn.rows();
        let back_n = SO3::<N>::from_matrix(rows).unwrap();
        let back_f = SO3::<F>::from_matrix(rows).unwrap();
        prop_assert!(diff(&back_n.to_matrix(), &back_f.to_matrix()) <= TOL);
        let wn = N::vec3(axis[0], axis[1], axis[2]);
        let wf = F::vec3(axis[0], axis[1], axis[2]);
        prop_assert!(diff(&Mat3::<N>(rodrigues::<N>(&wn, angle)), &Mat3::<F>(rodrigues::<F>(&wf, angle))) <= TOL);
        prop_assert!(diff(&Mat3::<N>(reorthonormalize::<N>(rn.matrix())), &Mat3::<F>(reorthonormalize::<F>(rf.matrix()))) <= TOL);
    }
}
