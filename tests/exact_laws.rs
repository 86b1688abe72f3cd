//! The library's own polynomial code on exact rationals (`backend::exact::Rational` on the
//! `Arrays` backend), compared with `==`, zero tolerance: the group laws of SO(3) and SE(3) on
//! rotations from the Cayley formula (rational entries), the adjoint identities, the action of
//! a product, and compose's re-orthonormalisation the identity on exact rotations. Deliberately
//! wrong identities (`Ad(gh) = Ad(h) Ad(g)`, a flipped sign in the adjoint's translation block)
//! are shown to fail, and overflow gives "not a number", never a wrapped value.

use proptest::prelude::*;
use screwkin::backend::exact::Rational;
use screwkin::backend::{Arrays, FieldBackend};
use screwkin::lie::{Mat4, SquareMatrix, Twist, SE3, SO3};

type A = Arrays<Rational>;
type Q = Rational;

fn q(n: i64, d: i64) -> Q {
    Q::new(i128::from(n), i128::from(d))
}

/// The Cayley rotation of `a`: ((1 - |a|^2) I + 2 a a^T + 2 [a]x) / (1 + |a|^2) (proofs/lemmas/cayley.md).
fn cayley(a: [Q; 3]) -> SO3<A> {
    let n2 = a[0] * a[0] + a[1] * a[1] + a[2] * a[2];
    let one = Q::int(1);
    let two = Q::int(2);
    let skew = [
        [Q::int(0), -a[2], a[1]],
        [a[2], Q::int(0), -a[0]],
        [-a[1], a[0], Q::int(0)],
    ];
    let r = std::array::from_fn(|i| {
        std::array::from_fn(|j| {
            let d = if i == j { one - n2 } else { Q::int(0) };
            (d + two * a[i] * a[j] + two * skew[i][j]) / (one + n2)
        })
    });
    SO3::from_matrix_exact(r).expect("a Cayley matrix is an exact rotation")
}

fn small() -> impl Strategy<Value = Q> {
    (-6i64..=6, 1i64..=4).prop_map(|(n, d)| q(n, d))
}

fn rotation() -> impl Strategy<Value = SO3<A>> {
    [small(), small(), small()].prop_map(cayley)
}

fn pose() -> impl Strategy<Value = SE3<A>> {
    (rotation(), [small(), small(), small()]).prop_map(|(r, p)| SE3::from_parts(r, p))
}

fn twist() -> impl Strategy<Value = Twist<A>> {
    ([small(), small(), small()], [small(), small(), small()]).prop_map(|(v, w)| Twist { v, w })
}

fn rows6(m: &screwkin::lie::Mat6<A>) -> Vec<Vec<Q>> {
    m.to_rows()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn compose_is_associative_and_inverse_exact(g in pose(), h in pose(), k in pose()) {
        prop_assert_eq!(g.compose(&h).compose(&k).rows(), g.compose(&h.compose(&k)).rows());
        prop_assert_eq!(g.compose(&g.inverse()).rows(), SE3::<A>::identity().rows());
        prop_assert_eq!(g.inverse().inverse().rows(), g.rows());
    }

    #[test]
    fn rotations_compose_exactly_and_reorthonormalisation_changes_nothing(r in rotation(), s in rotation()) {
        // The stored product is the exact product of the matrices.
        let exact = A::mat3_mul(r.matrix(), s.matrix());
        prop_assert_eq!(r.compose(&s).rows(), A::mat3_to_rows(&exact));
        prop_assert!(SO3::<A>::from_matrix_exact(r.compose(&s).rows()).is_ok());
    }

    #[test]
    fn the_action_of_a_product_is_the_product_of_actions(g in pose(), h in pose(), p in [small(), small(), small()]) {
        prop_assert_eq!(g.compose(&h).act(&p), g.act(&h.act(&p)));
    }

    #[test]
    fn adjoint_is_conjugation_and_a_homomorphism(g in pose(), h in pose(), xi in twist()) {
        // Ad(g) xi = (g xi^ g⁻¹)ˇ
        let conj = g.to_matrix().mul(&SE3::<A>::hat(&xi)).mul(&g.inverse().to_matrix());
        prop_assert_eq!(g.adjoint().apply(&xi), SE3::<A>::vee(&conj));
        // Ad(gh) = Ad(g) Ad(h)
        prop_assert_eq!(rows6(&g.compose(&h).adjoint()), rows6(&g.adjoint().mul(&h.adjoint())));
    }

    #[test]
    fn small_adjoint_is_the_bracket_and_commutes_with_ad(g in pose(), xi in twist(), eta in twist()) {
        // ad(xi) eta = [xi^, eta^]ˇ
        let (a, b) = (SE3::<A>::hat(&xi), SE3::<A>::hat(&eta));
        let bracket = Mat4::<A>::from_fn(|i, j| a.mul(&b).entry(i, j) - b.mul(&a).entry(i, j));
        prop_assert_eq!(SE3::<A>::small_adjoint(&xi).apply(&eta), SE3::<A>::vee(&bracket));
        // Ad(g) ad(xi) Ad(g)⁻¹ = ad(Ad(g) xi)
        let lhs = g.adjoint().mul(&SE3::<A>::small_adjoint(&xi)).mul(&g.inverse().adjoint());
        prop_assert_eq!(rows6(&lhs), rows6(&SE3::<A>::small_adjoint(&g.adjoint().apply(&xi))));
    }

    #[test]
    fn hat_and_vee_are_inverse(xi in twist()) {
        prop_assert_eq!(SE3::<A>::vee(&SE3::<A>::hat(&xi)), xi);
    }
}

/// Two rotations that do not commute, and two poses built from them.
fn noncommuting() -> (SE3<A>, SE3<A>) {
    let g = SE3::from_parts(
        cayley([q(1, 2), q(0, 1), q(0, 1)]),
        [q(1, 1), q(2, 1), q(0, 1)],
    );
    let h = SE3::from_parts(
        cayley([q(0, 1), q(1, 3), q(1, 1)]),
        [q(-1, 2), q(0, 1), q(3, 1)],
    );
    (g, h)
}

#[test]
fn a_deliberately_wrong_identity_fails() {
    let (g, h) = noncommuting();
    // Ad(gh) = Ad(g) Ad(h) holds, Ad(gh) = Ad(h) Ad(g) does not.
    assert_eq!(
        rows6(&g.compose(&h).adjoint()),
        rows6(&g.adjoint().mul(&h.adjoint()))
    );
    assert_ne!(
        rows6(&g.compose(&h).adjoint()),
        rows6(&h.adjoint().mul(&g.adjoint()))
    );
    // An adjoint with the sign of its translation block flipped is not conjugation.
    let xi = Twist::<A> {
        v: [q(1, 1), q(0, 1), q(2, 1)],
        w: [q(0, 1), q(1, 1), q(1, 2)],
    };
    let ad = g.adjoint();
    let wrong = screwkin::lie::Mat6::<A>::from_fn(|i, j| {
        if i < 3 && j >= 3 {
            -ad.entry(i, j)
        } else {
            ad.entry(i, j)
        }
    });
    let conj = g
        .to_matrix()
        .mul(&SE3::<A>::hat(&xi))
        .mul(&g.inverse().to_matrix());
    assert_eq!(ad.apply(&xi), SE3::<A>::vee(&conj));
    assert_ne!(wrong.apply(&xi), SE3::<A>::vee(&conj));
}

#[test]
fn overflow_is_not_a_number_never_a_wrap() {
    // Products of a rotation with denominators 5 grow their denominators as 5^n: past i128
    // the entries are "not a number", which the checks refuse, and never a wrapped value.
    let r = cayley([q(1, 2), q(1, 3), q(1, 5)]);
    let mut p = r.clone();
    let mut overflowed = false;
    for _ in 0..200 {
        p = p.compose(&r);
        match SO3::<A>::from_matrix_exact(p.rows()) {
            // Until then every product is exactly orthonormal.
            Ok(_) => {}
            // The first refusal is an overflow (of the product's entries, or of the check's
            // own products R^T R), never a wrapped value that is a number but not a rotation,
            // whose departure from orthonormality would be a finite number.
            Err(e) => {
                let overflow = match e {
                    screwkin::Error::NonFinite { .. } => true,
                    screwkin::Error::NotOrthonormal { deviation, .. } => deviation.is_nan(),
                    screwkin::Error::Reflection { determinant } => determinant.is_nan(),
                    _ => false,
                };
                assert!(overflow, "refused for another reason: {e}");
                overflowed = true;
                break;
            }
        }
    }
    assert!(
        overflowed,
        "200 products of denominators 2, 3, 5 overflow i128"
    );
}

/// Rational points of the unit circle: `((1 - t^2) / (1 + t^2), 2 t / (1 + t^2))` for rational
/// `t = tan(theta / 2)` (Pythagorean triples).
fn circle_point() -> impl Strategy<Value = (Q, Q)> {
    (-5i64..=5, 1i64..=4).prop_map(|(n, d)| {
        let t = q(n, d);
        let one = Q::int(1);
        (
            (one - t * t) / (one + t * t),
            (Q::int(2) * t) / (one + t * t),
        )
    })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    /// Forward kinematics of the Robonova leg at rational angles, exactly: the same under any
    /// bracketing of the product, and the left leg exactly the mirror image of the right.
    #[test]
    fn forward_kinematics_is_exact_under_any_bracketing_and_the_legs_mirror(cs in prop::collection::vec(circle_point(), 5)) {
        let right = screwkin::robonova::model::robonova_right_leg::<A>();
        let g = right.fk_space_cos_sin(&cs).unwrap();
        let e: Vec<SE3<A>> = right.joints().iter().zip(&cs).map(|(j, &(c, s))| j.twist.exp_from_cos_sin(c, s).unwrap()).collect();
        let left_first = e[0].compose(&e[1]).compose(&e[2]).compose(&e[3]).compose(&e[4]).compose(right.home());
        let right_first = e[0].compose(&e[1].compose(&e[2].compose(&e[3].compose(&e[4].compose(right.home())))));
        let middle = e[0].compose(&e[1]).compose(&e[2].compose(&e[3])).compose(&e[4].compose(right.home()));
        prop_assert_eq!(g.rows(), left_first.rows());
        prop_assert_eq!(g.rows(), right_first.rows());
        prop_assert_eq!(g.rows(), middle.rows());
        // The left leg: M g M with M = diag(-1, 1, 1, 1).
        let left = screwkin::robonova::model::robonova_left_leg::<A>().fk_space_cos_sin(&cs).unwrap().rows();
        let rows = g.rows();
        let sign = |i: usize| if i == 0 { -Q::int(1) } else { Q::int(1) };
        for i in 0..4 {
            for j in 0..4 {
                prop_assert_eq!(left[i][j], sign(i) * rows[i][j] * sign(j));
            }
        }
    }

    /// PK1's atan2 arguments encode the angle exactly: for a target reached by the rotation
    /// `(c, s)`, `(S, C)` is `(s, c)` times `|u'|^2`, so the half-angle
    /// `t = S / (|u'|^2 + C)` gives back `c = (1 - t^2)/(1 + t^2)`, `s = 2t/(1 + t^2)`.
    #[test]
    fn pk1_atan2_arguments_satisfy_the_half_angle_identity(cs in circle_point(), p in [small(), small(), small()], r in [small(), small(), small()]) {
        let (c, s) = cs;
        let xi = Twist::<A>::revolute_unchecked([Q::int(0), Q::int(0), Q::int(1)], r);
        let k = xi.exp_from_cos_sin(c, s).unwrap().act(&p);
        let axis = screwkin::subproblems::RotationAxis::<A> { w: [Q::int(0), Q::int(0), Q::int(1)], r };
        let (big_s, big_c) = screwkin::subproblems::pk1_atan2_arguments(&axis, &p, &k);
        let u = [p[0] - r[0], p[1] - r[1]];
        let n = u[0] * u[0] + u[1] * u[1];
        prop_assume!(n != Q::int(0) && c != -Q::int(1));
        prop_assert_eq!(big_c, n * c);
        prop_assert_eq!(big_s, n * s);
        let t = big_s / (n + big_c);
        let one = Q::int(1);
        prop_assert_eq!((one - t * t) / (one + t * t), c);
        prop_assert_eq!((Q::int(2) * t) / (one + t * t), s);
    }
}

#[test]
fn exact_motions_refuse_points_off_the_circle() {
    let xi = Twist::<A>::revolute_unchecked(
        [Q::int(0), Q::int(1), Q::int(0)],
        [Q::int(1), Q::int(0), Q::int(0)],
    );
    assert!(xi.exp_from_cos_sin(q(3, 5), q(4, 5)).is_ok());
    assert!(xi.exp_from_cos_sin(q(3, 5), q(3, 5)).is_err());
    // Off by the smallest amount an exact scalar can be: refused (zero tolerance).
    let nearly = q(4, 5) + Q::new(1, i128::from(i64::MAX));
    assert!(xi.exp_from_cos_sin(q(3, 5), nearly).is_err());
    // A non-unit axis, and an axis not orthogonal to v, are refused too.
    let long = Twist::<A>::revolute_unchecked(
        [Q::int(0), Q::int(2), Q::int(0)],
        [Q::int(1), Q::int(0), Q::int(0)],
    );
    assert!(long.exp_from_cos_sin(q(3, 5), q(4, 5)).is_err());
    let pitched = Twist::<A> {
        v: [Q::int(0), Q::int(1), Q::int(0)],
        w: [Q::int(0), Q::int(1), Q::int(0)],
    };
    assert!(pitched.exp_from_cos_sin(q(3, 5), q(4, 5)).is_err());
    let leg = screwkin::robonova::model::robonova_right_leg::<A>();
    assert!(leg.fk_space_cos_sin(&[(Q::int(1), Q::int(0)); 4]).is_err());
    // At (1, 0) every joint is at 0: the home pose, exactly.
    assert_eq!(
        leg.fk_space_cos_sin(&[(Q::int(1), Q::int(0)); 5])
            .unwrap()
            .rows(),
        leg.home().rows()
    );
}
