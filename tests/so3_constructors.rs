//! The checked constructors of SO(3) at their boundaries: the orthonormality tolerance (met
//! exactly, NaN anywhere), reflections, the re-orthonormalisation of a matrix within the
//! tolerance, and the quaternion's unit tolerance (met exactly, and just exceeded).

use screwkin::lie::{LieGroup, SO3Tangent, SO3};
use screwkin::prelude::*;

type R = SO3<Nalgebra<f64>>;
const I: [[f64; 3]; 3] = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];

#[test]
fn the_orthonormality_tolerance_is_inclusive_and_nan_is_refused() {
    // The identity deviates by exactly 0: accepted at tolerance 0.
    assert!(R::from_matrix_with_tolerance(I, 0.0).is_ok());
    assert!(matches!(
        R::from_matrix_with_tolerance(I, f64::NAN),
        Err(Error::NotOrthonormal { .. })
    ));
    let mut off = I;
    off[0][1] = 1e-3;
    assert!(matches!(
        R::from_matrix_with_tolerance(off, 1e-6),
        Err(Error::NotOrthonormal { .. })
    ));
    assert!(R::from_matrix_with_tolerance(off, 1e-2).is_ok());
    // A reflection is orthonormal, and refused for its determinant.
    let mut mirror = I;
    mirror[2][2] = -1.0;
    assert!(matches!(
        R::from_matrix(mirror),
        Err(Error::Reflection { .. })
    ));
}

#[test]
fn a_matrix_within_the_tolerance_is_projected_onto_so3() {
    let mut m = R::from_axis_angle([0.0, 0.6, 0.8], 0.7).unwrap().rows();
    m[0][0] += 3e-9;
    m[1][2] -= 2e-9;
    let r = R::from_matrix(m).unwrap();
    assert!(
        r.orthonormality_error() <= 4.0 * f64::EPSILON,
        "{}",
        r.orthonormality_error()
    );
    let rows = r.rows();
    let moved = (0..3)
        .flat_map(|i| (0..3).map(move |j| (i, j)))
        .map(|(i, j)| (rows[i][j] - m[i][j]).abs())
        .fold(0.0, f64::max);
    assert!(moved < 1e-8 && moved > 0.0, "{moved}");
}

#[test]
fn the_quaternion_unit_tolerance_is_inclusive() {
    // The default tolerance is sqrt(eps) = 2^-26 exactly, and 1 + 2^-26 is a float.
    let tol = f64::EPSILON.sqrt();
    assert_eq!(tol, 2f64.powi(-26));
    assert!(R::from_quaternion_wxyz([1.0 + tol, 0.0, 0.0, 0.0]).is_ok());
    assert!(matches!(
        R::from_quaternion_wxyz([1.0 + 2.0 * tol, 0.0, 0.0, 0.0]),
        Err(Error::NonUnitAxis { .. })
    ));
    assert!(matches!(
        R::from_quaternion_wxyz([0.0; 4]),
        Err(Error::ZeroAxis { .. })
    ));
    assert!(matches!(
        R::from_quaternion_wxyz([f64::EPSILON, 0.0, 0.0, 0.0]),
        Err(Error::ZeroAxis { .. })
    ));
    // A unit quaternion gives its rotation: (cos 0.35, sin 0.35 e_z) is 0.7 about z.
    let q = R::from_quaternion_wxyz([0.35f64.cos(), 0.0, 0.0, 0.35f64.sin()]).unwrap();
    assert!(q.max_abs_diff(&R::from_axis_angle([0.0, 0.0, 1.0], 0.7).unwrap()) < 1e-15);
}

/// A singular matrix is not a rotation, however loose the tolerance that lets it past the
/// orthonormality check.
#[test]
fn a_singular_matrix_is_refused_at_any_tolerance() {
    assert!(matches!(
        R::from_matrix_with_tolerance([[0.0; 3]; 3], 10.0),
        Err(Error::Reflection { .. })
    ));
    let flat = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 0.0]];
    assert!(matches!(
        R::from_matrix_with_tolerance(flat, 2.0),
        Err(Error::Reflection { .. })
    ));
}

/// SE(3) from a homogeneous matrix: the bottom row must be `[0, 0, 0, 1]`, in the checked
/// and in the exact constructor alike.
#[test]
fn se3_needs_the_homogeneous_bottom_row() {
    use screwkin::backend::Arrays;
    let good = [
        [1.0, 0.0, 0.0, 2.5],
        [0.0, 0.6, -0.8, 0.0],
        [0.0, 0.8, 0.6, -19.0],
        [0.0, 0.0, 0.0, 1.0],
    ];
    let mut bad = good;
    bad[3] = [0.0, 0.0, 0.1, 1.0];
    assert!(SE3::<Nalgebra<f64>>::from_matrix(good).is_ok());
    assert!(matches!(
        SE3::<Nalgebra<f64>>::from_matrix(bad),
        Err(Error::NotHomogeneous { .. })
    ));
    assert!(SE3::<Arrays<f64>>::from_matrix_exact(good).is_ok());
    assert!(matches!(
        SE3::<Arrays<f64>>::from_matrix_exact(bad),
        Err(Error::NotHomogeneous { .. })
    ));
}

/// `SE3::random` puts the translation uniformly in the cube `[-1, 1]^3`, as documented.
#[test]
fn random_translations_fill_the_documented_cube() {
    use rand::SeedableRng;
    let mut rng = rand::rngs::StdRng::seed_from_u64(7);
    let ps: Vec<[f64; 3]> = (0..3000)
        .map(|_| {
            let g = SE3::<Nalgebra<f64>>::random(&mut rng);
            let t = g.translation();
            [t.x, t.y, t.z]
        })
        .collect();
    for i in 0..3 {
        let c: Vec<f64> = ps.iter().map(|p| p[i]).collect();
        let (lo, hi) = c
            .iter()
            .fold((f64::MAX, f64::MIN), |(a, b), &x| (a.min(x), b.max(x)));
        let mean = c.iter().sum::<f64>() / c.len() as f64;
        assert!(lo >= -1.0 && hi <= 1.0, "[{lo}, {hi}]");
        assert!(lo < -0.99 && hi > 0.99, "[{lo}, {hi}]");
        assert!(mean.abs() < 0.05, "{mean}");
    }
}

/// A quaternion within the unit tolerance is normalised before it is used (the rotation is
/// orthonormal to rounding, not to the quaternion's 1e-9); uniform samples outside [0, 1] are
/// refused; the angle and the orthonormality error report what they should.
#[test]
fn quaternions_are_normalised_and_samples_checked() {
    let n = 1.0 + 1e-9;
    let (c, s) = (0.35f64.cos() * n, 0.35f64.sin() * n);
    let r = R::from_quaternion_wxyz([c, 0.0, 0.0, s]).unwrap();
    assert!(
        r.orthonormality_error() < 1e-14,
        "{}",
        r.orthonormality_error()
    );
    assert!((r.angle() - 0.7).abs() < 1e-14);
    assert!(R::from_uniform_samples(0.2, 0.5, 0.9).is_ok());
    for bad in [[1.5, 0.5, 0.5], [0.5, -0.1, 0.5], [0.5, 0.5, f64::NAN]] {
        assert!(
            matches!(
                R::from_uniform_samples(bad[0], bad[1], bad[2]),
                Err(Error::OutOfRange { .. })
            ),
            "{bad:?}"
        );
    }
    // The exact constructor accepts a matrix orthonormal to rounding (and keeps it: the
    // error reports how far off it is), and refuses one off by more, or not a number.
    use screwkin::backend::Arrays;
    let mut m = I;
    m[0][1] = 2.0 * f64::EPSILON;
    let off = SO3::<Arrays<f64>>::from_matrix_exact(m).unwrap();
    let e = off.orthonormality_error();
    assert!(e > f64::EPSILON && e < 8.0 * f64::EPSILON, "{e}");
    m[0][1] = 1e-10;
    assert!(SO3::<Arrays<f64>>::from_matrix_exact(m).is_err());
    m[0][1] = f64::NAN;
    assert!(matches!(
        SO3::<Arrays<f64>>::from_matrix_exact(m),
        Err(Error::NonFinite { .. })
    ));
    let mut g = [
        [1.0, 0.0, 0.0, 0.0],
        [0.0, 1.0, 0.0, 0.0],
        [0.0, 0.0, 1.0, f64::INFINITY],
        [0.0, 0.0, 0.0, 1.0],
    ];
    assert!(matches!(
        screwkin::lie::SE3::<Arrays<f64>>::from_matrix_exact(g),
        Err(Error::NonFinite { .. })
    ));
    g[2][3] = 4.0;
    assert!(screwkin::lie::SE3::<Arrays<f64>>::from_matrix_exact(g).is_ok());
}

/// `Twist::exp_from_cos_sin` on floats accepts `(cos, sin)` computed in f64 (on the unit
/// circle to rounding) and refuses a pair off it by 1e-10, or not a number.
#[test]
fn exp_from_cos_sin_needs_the_unit_circle_to_rounding() {
    let knee = Twist::<Nalgebra<f64>>::revolute([1.0, 0.0, 0.0], [2.5, 2.9, -10.0]).unwrap();
    let (c, s) = (0.7f64.cos(), 0.7f64.sin());
    let g = knee.exp_from_cos_sin(c, s).unwrap();
    assert!(g.max_abs_diff(&knee.exp(0.7)) < 1e-14);
    assert!(knee.exp_from_cos_sin(c + 1e-10, s).is_err());
    assert!(matches!(
        knee.exp_from_cos_sin(f64::NAN, s),
        Err(Error::NonFinite { .. })
    ));
}

/// `compose` re-orthonormalises a product once it holds `REORTHONORMALIZE_AFTER_PRODUCTS`
/// products: the counter grows by one per product (plus the factors' own counts), is
/// reset by the correction, and over a long chain the departure from orthonormality stays
/// at a few ulp, where the bare matrix products of the same factors drift by orders of
/// magnitude more.
#[test]
fn long_products_stay_orthonormal_and_the_counter_resets() {
    use screwkin::lie::so3::REORTHONORMALIZE_AFTER_PRODUCTS;
    let limit = REORTHONORMALIZE_AFTER_PRODUCTS;
    let f = |u: f64| R::from_uniform_samples(u, (u * 7.3).fract(), (u * 3.1).fract()).unwrap();
    let factors: Vec<R> = (1..=97).map(|i| f(f64::from(i) / 98.0)).collect();
    assert_eq!(factors[0].products_since_reorthonormalization(), 0);
    let two = factors[0].compose(&factors[1]);
    assert_eq!(two.products_since_reorthonormalization(), 1);
    // A product of two products counts both factors' products and its own.
    assert_eq!(two.compose(&two).products_since_reorthonormalization(), 3);
    assert_eq!(two.inverse().products_since_reorthonormalization(), 1);
    let mut r = R::identity();
    let mut bare = nalgebra::Matrix3::<f64>::identity();
    // The largest departure along the chain, not only at its end (where a correction may
    // just have happened).
    let mut worst = 0.0f64;
    for i in 0..100_000 {
        let g = &factors[i % factors.len()];
        r = r.compose(g);
        bare *= g.matrix();
        worst = worst.max(r.orthonormality_error());
        assert!(r.products_since_reorthonormalization() < limit);
    }
    let bare_error = (bare.transpose() * bare - nalgebra::Matrix3::identity())
        .abs()
        .max();
    // At most 31 products since the last correction (the documented 32), each adding a few
    // ulp (4 allowed); fixed, so that a longer period fails here.
    let bound = 4.0 * 32.0 * f64::EPSILON;
    assert!(worst <= bound, "{worst} > {bound}");
    assert!(bare_error > 1000.0 * f64::EPSILON, "{bare_error}");
    // The correction on request resets the count and keeps the rotation.
    let fixed = two.reorthonormalized();
    assert_eq!(fixed.products_since_reorthonormalization(), 0);
    assert!((fixed.matrix() - two.matrix()).abs().max() <= 4.0 * f64::EPSILON);
}

/// Equality compares the rotation matrices, not the bookkeeping of products: a rotation
/// times the identity (an exact product in floating point) equals it although it holds one
/// more product, and a different rotation is unequal.
#[test]
fn equality_compares_the_matrices_not_the_product_count() {
    let a = R::from_axis_angle([0.0, 0.0, 1.0], 0.3).unwrap();
    let same = a.compose(&R::identity());
    assert_eq!(same.products_since_reorthonormalization(), 1);
    assert_eq!(a.products_since_reorthonormalization(), 0);
    assert_eq!(same, a);
    assert_eq!(R::from_axis_angle([0.0, 0.0, 1.0], 0.3).unwrap(), a);
    assert_ne!(R::from_axis_angle([0.0, 0.0, 1.0], 0.3 + 1e-9).unwrap(), a);
    assert_ne!(a.inverse(), a);
}

/// The logarithm at the identity is exactly zero and, near it, the series branch of
/// `theta / sin(theta)` keeps every digit (the direct `asin(s) / s` would be 0 / 0 at the
/// identity itself).
#[test]
fn log_at_and_near_the_identity() {
    use screwkin::lie::coefficients::theta_over_sin_from_sq;
    assert_eq!(R::identity().log().to_array(), [0.0; 3]);
    assert_eq!(theta_over_sin_from_sq(0.0f64, 1.0), 1.0);
    for t in [1e-300, 1e-150, 1e-12, 1e-6, 0.05, 0.0999] {
        let phi = [t, -t / 2.0, t / 3.0];
        let back = R::exp(&SO3Tangent::new(phi[0], phi[1], phi[2]))
            .log()
            .to_array();
        for (x, y) in back.iter().zip(phi) {
            assert!(
                (x - y).abs() <= 4.0 * f64::EPSILON * y.abs(),
                "{back:?} vs {phi:?}"
            );
        }
    }
}

/// `theta_over_sin_from_sq` itself, on every branch: the series (theta below about 0.1),
/// `asin(s) / s` (below pi / 4) and `acos(c) / s` (from pi / 4 to 2 pi / 3), each within a few
/// ulp of `theta / sin(theta)` (the logarithm no longer goes through its last two: it forms
/// the axis `skew / s` itself, so they need their own test).
#[test]
fn theta_over_sin_on_each_branch() {
    use screwkin::lie::coefficients::{theta_over_sin_from_sq, LOG_ASIN_COS, LOG_SERIES_SIN_SQ};
    for theta in [0.05f64, 0.09, 0.2, 0.5, 0.7, 0.9, 1.2, 1.5, 2.0, 2.09] {
        let (s, c) = theta.sin_cos();
        let got = theta_over_sin_from_sq(s * s, c);
        let want = theta / s;
        assert!(
            (got - want).abs() <= 8.0 * f64::EPSILON * want,
            "theta {theta}: {got} against {want}"
        );
    }
    // The branches are the ones named: the three sample angles of each side of the switches.
    assert!(0.09f64.sin().powi(2) < LOG_SERIES_SIN_SQ && 0.2f64.sin().powi(2) > LOG_SERIES_SIN_SQ);
    assert!(0.7f64.cos() > LOG_ASIN_COS && 0.9f64.cos() < LOG_ASIN_COS);
}
