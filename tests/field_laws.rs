//! The library's own polynomial code over the prime field of integers modulo 2^61 - 1
//! (`backend::exact::Modular` on the `Arrays` backend), at random field points, with `==`:
//! each law is a polynomial identity of small degree `d` in the random inputs, so a false law
//! passes one random point with probability at most `d / p` (Schwartz-Zippel), below 1e-16 per
//! case. Laws: associativity, inverse, Ad(g) xi = (g xi^ g⁻¹)ˇ, Ad(gh) = Ad(g) Ad(h),
//! ad(xi) eta = [xi^, eta^]ˇ, Ad(g) ad(xi) Ad(g)⁻¹ = ad(Ad(g) xi), the action of a product,
//! forward kinematics under any bracketing, the left leg the mirror of the right; and
//! deliberately wrong identities fail.

use proptest::prelude::*;
use screwkin::backend::exact::{Modular, MODULUS};
use screwkin::backend::Arrays;
use screwkin::lie::{Mat4, Mat6, SquareMatrix, Twist, SE3, SO3};

type A = Arrays<Modular>;
type F = Modular;

fn element() -> impl Strategy<Value = F> {
    (0..MODULUS).prop_map(|x| Modular(Some(x)))
}

/// The Cayley rotation of `a` over the field (`None` when `1 + |a|^2 = 0`).
fn cayley(a: [F; 3]) -> Option<SO3<A>> {
    let one = F::new(1);
    let n2 = a[0] * a[0] + a[1] * a[1] + a[2] * a[2];
    let d = one + n2;
    if d == F::new(0) {
        return None;
    }
    let z = F::new(0);
    let skew = [[z, -a[2], a[1]], [a[2], z, -a[0]], [-a[1], a[0], z]];
    let r = std::array::from_fn(|i| {
        std::array::from_fn(|j| {
            ((if i == j { one - n2 } else { z }) + F::new(2) * a[i] * a[j] + F::new(2) * skew[i][j])
                / d
        })
    });
    Some(SO3::from_matrix_exact(r).expect("a Cayley matrix over the field is orthogonal"))
}

fn pose() -> impl Strategy<Value = SE3<A>> {
    (
        [element(), element(), element()],
        [element(), element(), element()],
    )
        .prop_filter_map("1 + |a|^2 = 0", |(a, p)| {
            cayley(a).map(|r| SE3::from_parts(r, p))
        })
}

fn twist() -> impl Strategy<Value = Twist<A>> {
    (
        [element(), element(), element()],
        [element(), element(), element()],
    )
        .prop_map(|(v, w)| Twist { v, w })
}

/// A point of the unit circle over the field: ((1 - t^2)/(1 + t^2), 2t/(1 + t^2)).
fn circle_point() -> impl Strategy<Value = (F, F)> {
    element().prop_filter_map("1 + t^2 = 0", |t| {
        let one = F::new(1);
        let d = one + t * t;
        (d != F::new(0)).then(|| ((one - t * t) / d, F::new(2) * t / d))
    })
}

fn rows6(m: &Mat6<A>) -> Vec<Vec<F>> {
    m.to_rows()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(128))]

    #[test]
    fn group_laws(g in pose(), h in pose(), k in pose(), p in [element(), element(), element()]) {
        prop_assert_eq!(g.compose(&h).compose(&k).rows(), g.compose(&h.compose(&k)).rows());
        prop_assert_eq!(g.compose(&g.inverse()).rows(), SE3::<A>::identity().rows());
        prop_assert_eq!(g.compose(&h).act(&p), g.act(&h.act(&p)));
    }

    #[test]
    fn adjoint_laws(g in pose(), h in pose(), xi in twist(), eta in twist()) {
        let conj = g.to_matrix().mul(&SE3::<A>::hat(&xi)).mul(&g.inverse().to_matrix());
        prop_assert_eq!(g.adjoint().apply(&xi), SE3::<A>::vee(&conj));
        prop_assert_eq!(rows6(&g.compose(&h).adjoint()), rows6(&g.adjoint().mul(&h.adjoint())));
        let (a, b) = (SE3::<A>::hat(&xi), SE3::<A>::hat(&eta));
        let bracket = Mat4::<A>::from_fn(|i, j| a.mul(&b).entry(i, j) - b.mul(&a).entry(i, j));
        prop_assert_eq!(SE3::<A>::small_adjoint(&xi).apply(&eta), SE3::<A>::vee(&bracket));
        let lhs = g.adjoint().mul(&SE3::<A>::small_adjoint(&xi)).mul(&g.inverse().adjoint());
        prop_assert_eq!(rows6(&lhs), rows6(&SE3::<A>::small_adjoint(&g.adjoint().apply(&xi))));
        // A deliberately wrong identity fails at a random point.
        prop_assert_ne!(rows6(&g.compose(&h).adjoint()), rows6(&h.adjoint().mul(&g.adjoint())));
    }

    #[test]
    fn forward_kinematics_brackets_and_mirrors(cs in prop::collection::vec(circle_point(), 5)) {
        let right = screwkin::robonova::model::robonova_right_leg::<A>();
        let g = right.fk_space_cos_sin(&cs).unwrap();
        let e: Vec<SE3<A>> = right.joints().iter().zip(&cs).map(|(j, &(c, s))| j.twist.exp_from_cos_sin(c, s).unwrap()).collect();
        let nested = e[0].compose(&e[1].compose(&e[2].compose(&e[3].compose(&e[4].compose(right.home())))));
        let grouped = e[0].compose(&e[1]).compose(&e[2].compose(&e[3])).compose(&e[4].compose(right.home()));
        prop_assert_eq!(g.rows(), nested.rows());
        prop_assert_eq!(g.rows(), grouped.rows());
        let left = screwkin::robonova::model::robonova_left_leg::<A>().fk_space_cos_sin(&cs).unwrap().rows();
        let rows = g.rows();
        let sign = |i: usize| if i == 0 { -F::new(1) } else { F::new(1) };
        for i in 0..4 {
            for j in 0..4 {
                prop_assert_eq!(left[i][j], sign(i) * rows[i][j] * sign(j));
            }
        }
        // Wrong: the left leg equal to the right leg unmirrored.
        prop_assert_ne!(left, rows);
    }
}
