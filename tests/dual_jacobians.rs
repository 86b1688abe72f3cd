//! Every Jacobian of the library against forward-mode automatic derivatives (num-dual, through
//! `backend::dual::Dual` on the `Arrays` backend) of the library's own exp, log and forward
//! kinematics: SO(3) and SE(3) right and left Jacobians and their inverses, Ad as the
//! derivative of conjugation, and the spatial and body Jacobians of chains. 10,000 random
//! inputs per group plus an edge list (0, 1e-300, 1e-12, each series threshold one ulp either
//! side, pi - 1e-9, pi), to 1e-13 relative in f64; and the same in f32 with f32's edges and
//! a tolerance of 64 f32 epsilons. The Jacobians checked are the production ones (the nalgebra
//! backend); only the derivatives come from dual numbers.

use rand::{Rng, SeedableRng};
use screwkin::backend::dual::Dual;
use screwkin::backend::Field;
use screwkin::backend::{Arrays, Nalgebra, Real};
use screwkin::chain::{Chain, Joint};
use screwkin::lie::coefficients::{EXP_SERIES_THRESHOLD, SERIES_THRESHOLD};
use screwkin::lie::coefficients::{LOG_ASIN_COS, LOG_SERIES_SIN_SQ};
use screwkin::lie::{LieGroup, SO3Tangent, SquareMatrix, TangentVector, Twist, SE3, SO3};
use screwkin::robonova::model::robonova_right_leg;

/// A scalar type with its dual twin, for running one test in f64 and in f32.
trait Prec: Real + Into<f64> + Copy {
    type D: Real;
    /// The production backend for this scalar.
    type NB: screwkin::backend::Backend<Scalar = Self>;
    fn dual(re: Self, eps: Self) -> Self::D;
    fn parts(d: Self::D) -> (Self, Self);
    fn from64(x: f64) -> Self;
    const TOL: f64;
    /// The edge angles representable in this type.
    fn edges() -> Vec<f64>;
}

impl Prec for f64 {
    type D = Dual<f64>;
    type NB = Nalgebra<f64>;
    fn dual(re: f64, eps: f64) -> Dual<f64> {
        Dual::<f64>::new(re, eps)
    }
    fn parts(d: Dual<f64>) -> (f64, f64) {
        (d.value(), d.derivative())
    }
    fn from64(x: f64) -> f64 {
        x
    }
    const TOL: f64 = 1e-13;
    fn edges() -> Vec<f64> {
        let t = SERIES_THRESHOLD;
        let quarter = EXP_SERIES_THRESHOLD;
        let pi = std::f64::consts::PI;
        let sin_edge = LOG_SERIES_SIN_SQ.sqrt().asin();
        let cos_edge = LOG_ASIN_COS.acos();
        vec![
            0.0,
            1e-300,
            1e-12,
            t.next_down(),
            t,
            t.next_up(),
            quarter.next_down(),
            quarter,
            quarter.next_up(),
            sin_edge.next_down(),
            sin_edge,
            sin_edge.next_up(),
            cos_edge.next_down(),
            cos_edge,
            cos_edge.next_up(),
            2.0 * pi / 3.0,
            pi - 1e-9,
            pi,
        ]
    }
}

impl Prec for f32 {
    type D = Dual<f32>;
    type NB = Nalgebra<f32>;
    fn dual(re: f32, eps: f32) -> Dual<f32> {
        Dual::<f32>::new(re, eps)
    }
    fn parts(d: Dual<f32>) -> (f32, f32) {
        (d.value(), d.derivative())
    }
    fn from64(x: f64) -> f32 {
        x as f32
    }
    const TOL: f64 = 64.0 * f32::EPSILON as f64;
    fn edges() -> Vec<f64> {
        let t = SERIES_THRESHOLD as f32;
        let quarter = EXP_SERIES_THRESHOLD as f32;
        let pi = std::f32::consts::PI;
        let sin_edge = (LOG_SERIES_SIN_SQ as f32).sqrt().asin();
        let cos_edge = (LOG_ASIN_COS as f32).acos();
        [
            0.0,
            1e-30,
            1e-6,
            t.next_down(),
            t,
            t.next_up(),
            quarter.next_down(),
            quarter,
            quarter.next_up(),
            sin_edge.next_down(),
            sin_edge,
            sin_edge.next_up(),
            cos_edge.next_down(),
            cos_edge,
            cos_edge.next_up(),
            2.0 * pi / 3.0,
            pi - 1e-3,
            pi,
        ]
        .iter()
        .map(|&x| f64::from(x))
        .collect()
    }
}

type N<T> = <T as Prec>::NB;
type A<T> = Arrays<<T as Prec>::D>;

/// Whether `|a - b| <= tol (1 + max |b|)` entry by entry, all finite.
fn agree(a: &[Vec<f64>], b: &[Vec<f64>], tol: f64) -> bool {
    let scale = 1.0 + b.iter().flatten().fold(0.0f64, |m, x| m.max(x.abs()));
    a.iter().zip(b).all(|(ra, rb)| {
        ra.iter()
            .zip(rb)
            .all(|(x, y)| x.is_finite() && y.is_finite() && (x - y).abs() <= tol * scale)
    })
}

/// `|a - b| <= tol (1 + max |b|)` entry by entry, with a message.
fn close(what: &str, a: &[Vec<f64>], b: &[Vec<f64>], tol: f64) {
    let scale = 1.0 + b.iter().flatten().fold(0.0f64, |m, x| m.max(x.abs()));
    for (i, (ra, rb)) in a.iter().zip(b).enumerate() {
        for (j, (x, y)) in ra.iter().zip(rb).enumerate() {
            assert!(
                x.is_finite() && y.is_finite(),
                "{what}: non-finite at ({i}, {j}): {x} {y}"
            );
            assert!(
                (x - y).abs() <= tol * scale,
                "{what}: ({i}, {j}) {x} vs {y} (tol {tol}, scale {scale})"
            );
        }
    }
}

fn rows_of<M: SquareMatrix>(m: &M) -> Vec<Vec<f64>>
where
    M::Scalar: Into<f64>,
{
    m.to_rows()
        .into_iter()
        .map(|r| r.into_iter().map(Into::into).collect())
        .collect()
}

/// Rotation vectors: random ones and the edge angles about random axes.
fn rotation_vectors<T: Prec>(n: usize, seed: u64) -> Vec<[f64; 3]> {
    let mut rng = rand::rngs::StdRng::seed_from_u64(seed);
    let mut axis = move || {
        let v: [f64; 3] = std::array::from_fn(|_| rng.random_range(-1.0..1.0));
        let n = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt().max(1e-3);
        v.map(|x| x / n)
    };
    let mut out: Vec<[f64; 3]> = T::edges()
        .into_iter()
        .map(|t| axis().map(|a| a * t))
        .collect();
    // The coordinate axes too, where components are exactly zero.
    for t in T::edges() {
        out.push([t, 0.0, 0.0]);
        out.push([0.0, 0.0, t]);
    }
    let mut rng = rand::rngs::StdRng::seed_from_u64(seed + 1);
    for _ in 0..n {
        let a = axis();
        let t = rng.random_range(0.0..std::f64::consts::PI);
        out.push(a.map(|x| x * t));
    }
    out
}

/// Column `i` of a derivative: `f` evaluated on duals with direction `e_i`, its derivative
/// part read by `read` into a vector.
fn dual_vec3<T: Prec>(x: [f64; 3], i: usize) -> [T::D; 3] {
    std::array::from_fn(|k| T::dual(T::from64(x[k]), T::from64(if k == i { 1.0 } else { 0.0 })))
}

fn split3<T: Prec>(m: [[T::D; 3]; 3]) -> ([[f64; 3]; 3], [[f64; 3]; 3]) {
    let v = m.map(|r| r.map(|x| T::parts(x).0.into()));
    let d = m.map(|r| r.map(|x| T::parts(x).1.into()));
    (v, d)
}

fn mul3(a: &[[f64; 3]; 3], b: &[[f64; 3]; 3]) -> [[f64; 3]; 3] {
    std::array::from_fn(|i| std::array::from_fn(|j| (0..3).map(|k| a[i][k] * b[k][j]).sum()))
}

fn t3(a: &[[f64; 3]; 3]) -> [[f64; 3]; 3] {
    std::array::from_fn(|i| std::array::from_fn(|j| a[j][i]))
}

/// The vee of a (numerically) skew matrix, averaging its two halves.
fn vee3(m: &[[f64; 3]; 3]) -> [f64; 3] {
    [
        (m[2][1] - m[1][2]) / 2.0,
        (m[0][2] - m[2][0]) / 2.0,
        (m[1][0] - m[0][1]) / 2.0,
    ]
}

fn columns(cols: Vec<Vec<f64>>) -> Vec<Vec<f64>> {
    let n = cols[0].len();
    (0..n)
        .map(|i| cols.iter().map(|c| c[i]).collect())
        .collect()
}

fn so3_jacobians<T: Prec>(n: usize) {
    for phi in rotation_vectors::<T>(n, 7) {
        let tau = SO3Tangent::<N<T>>::from_fn(|k| T::from64(phi[k]));
        let at_pi =
            (phi.iter().map(|x| x * x).sum::<f64>().sqrt() - std::f64::consts::PI).abs() < 2e-3;
        // J_r and J_l: R^T dR and dR R^T along each direction.
        let (mut jr, mut jl) = (Vec::new(), Vec::new());
        for i in 0..3 {
            let r = SO3::<A<T>>::exp(&SO3Tangent(dual_vec3::<T>(phi, i)));
            let (v, d) = split3::<T>(r.rows());
            jr.push(vee3(&mul3(&t3(&v), &d)).to_vec());
            jl.push(vee3(&mul3(&d, &t3(&v))).to_vec());
        }
        let what = format!("SO(3) {} at {phi:?}", <T as Field>::NAME);
        close(
            &format!("J_r {what}"),
            &rows_of(&SO3::<N<T>>::right_jacobian(&tau)),
            &columns(jr),
            T::TOL,
        );
        close(
            &format!("J_l {what}"),
            &rows_of(&SO3::<N<T>>::left_jacobian(&tau)),
            &columns(jl),
            T::TOL,
        );
        // The inverses as the derivative of log: d/dt log(R exp(t e_i)) = J_r⁻¹ e_i.
        if !at_pi {
            let r = SO3::<A<T>>::exp(&SO3Tangent(
                phi.map(|x| T::dual(T::from64(x), T::from64(0.0))),
            ));
            let (mut jri, mut jli) = (Vec::new(), Vec::new());
            for i in 0..3 {
                let e = SO3::<A<T>>::exp(&SO3Tangent(dual_vec3::<T>([0.0; 3], i)));
                let right = r.compose(&e).log().0.map(|x| T::parts(x).1.into());
                let left = e.compose(&r).log().0.map(|x| T::parts(x).1.into());
                jri.push(right.to_vec());
                jli.push(left.to_vec());
            }
            close(
                &format!("J_r^-1 {what}"),
                &rows_of(&SO3::<N<T>>::right_jacobian_inverse(&tau)),
                &columns(jri),
                T::TOL,
            );
            close(
                &format!("J_l^-1 {what}"),
                &rows_of(&SO3::<N<T>>::left_jacobian_inverse(&tau)),
                &columns(jli),
                T::TOL,
            );
        }
    }
}

/// The SE(3) element of a twist on duals, and its value and derivative as 4x4 rows.
fn split4<T: Prec>(g: &SE3<A<T>>) -> ([[f64; 4]; 4], [[f64; 4]; 4]) {
    let m = g.rows();
    (
        m.map(|r| r.map(|x| T::parts(x).0.into())),
        m.map(|r| r.map(|x| T::parts(x).1.into())),
    )
}

fn mul4(a: &[[f64; 4]; 4], b: &[[f64; 4]; 4]) -> [[f64; 4]; 4] {
    std::array::from_fn(|i| std::array::from_fn(|j| (0..4).map(|k| a[i][k] * b[k][j]).sum()))
}

/// The inverse of a rigid motion `[R p; 0 1]`: `[R^T -R^T p; 0 1]`.
fn inv4(g: &[[f64; 4]; 4]) -> [[f64; 4]; 4] {
    let mut out = [[0.0; 4]; 4];
    for i in 0..3 {
        for j in 0..3 {
            out[i][j] = g[j][i];
        }
        out[i][3] = -(0..3).map(|k| g[k][i] * g[k][3]).sum::<f64>();
    }
    out[3][3] = 1.0;
    out
}

/// The vee of a twist matrix, `[v; w]`.
fn vee4(m: &[[f64; 4]; 4]) -> Vec<f64> {
    let r = [
        [m[0][0], m[0][1], m[0][2]],
        [m[1][0], m[1][1], m[1][2]],
        [m[2][0], m[2][1], m[2][2]],
    ];
    let w = vee3(&r);
    vec![m[0][3], m[1][3], m[2][3], w[0], w[1], w[2]]
}

fn dual_twist<T: Prec>(x: [f64; 6], i: usize) -> Twist<A<T>> {
    let d = |k: usize| T::dual(T::from64(x[k]), T::from64(if k == i { 1.0 } else { 0.0 }));
    Twist {
        v: [d(0), d(1), d(2)],
        w: [d(3), d(4), d(5)],
    }
}

fn se3_jacobians<T: Prec>(n: usize) {
    let mut rng = rand::rngs::StdRng::seed_from_u64(11);
    for phi in rotation_vectors::<T>(n, 13) {
        let v: [f64; 3] = std::array::from_fn(|_| rng.random_range(-2.0..2.0));
        let x = [v[0], v[1], v[2], phi[0], phi[1], phi[2]];
        let tau = Twist::<N<T>>::from_vw_array(x.map(T::from64));
        let at_pi =
            (phi.iter().map(|x| x * x).sum::<f64>().sqrt() - std::f64::consts::PI).abs() < 2e-3;
        let (mut jr, mut jl) = (Vec::new(), Vec::new());
        for i in 0..6 {
            let g = SE3::<A<T>>::exp(&dual_twist::<T>(x, i));
            let (val, d) = split4::<T>(&g);
            jr.push(vee4(&mul4(&inv4(&val), &d)));
            jl.push(vee4(&mul4(&d, &inv4(&val))));
        }
        let what = format!("SE(3) {} at {x:?}", <T as Field>::NAME);
        close(
            &format!("J_r {what}"),
            &rows_of(&SE3::<N<T>>::right_jacobian(&tau)),
            &columns(jr),
            T::TOL,
        );
        close(
            &format!("J_l {what}"),
            &rows_of(&SE3::<N<T>>::left_jacobian(&tau)),
            &columns(jl),
            T::TOL,
        );
        let g = SE3::<A<T>>::exp(&dual_twist::<T>(x, 99));
        if !at_pi {
            let (mut jri, mut jli) = (Vec::new(), Vec::new());
            for i in 0..6 {
                let e = SE3::<A<T>>::exp(&dual_twist::<T>([0.0; 6], i));
                let d = |t: Twist<A<T>>| t.to_vw_array().map(|x| T::parts(x).1.into()).to_vec();
                jri.push(d(g.compose(&e).log()));
                jli.push(d(e.compose(&g).log()));
            }
            close(
                &format!("J_r^-1 {what}"),
                &rows_of(&SE3::<N<T>>::right_jacobian_inverse(&tau)),
                &columns(jri),
                T::TOL,
            );
            close(
                &format!("J_l^-1 {what}"),
                &rows_of(&SE3::<N<T>>::left_jacobian_inverse(&tau)),
                &columns(jli),
                T::TOL,
            );
        }
        // Ad(g) e_i = d/dt (g exp(t e_i) g⁻¹)^vee.
        let mut ad = Vec::new();
        for i in 0..6 {
            let e = SE3::<A<T>>::exp(&dual_twist::<T>([0.0; 6], i));
            let (_, d) = split4::<T>(&g.compose(&e).compose(&g.inverse()));
            ad.push(vee4(&d));
        }
        let g_n = SE3::<N<T>>::exp(&tau);
        close(
            &format!("Ad {what}"),
            &rows_of(&g_n.adjoint()),
            &columns(ad),
            T::TOL,
        );
    }
}

#[test]
fn so3_jacobians_are_the_derivatives_of_exp_and_log_f64() {
    so3_jacobians::<f64>(10_000);
}

#[test]
fn so3_jacobians_are_the_derivatives_of_exp_and_log_f32() {
    so3_jacobians::<f32>(2_000);
}

#[test]
fn se3_jacobians_are_the_derivatives_of_exp_and_log_f64() {
    se3_jacobians::<f64>(10_000);
}

#[test]
fn se3_jacobians_are_the_derivatives_of_exp_and_log_f32() {
    se3_jacobians::<f32>(2_000);
}

/// The same chain on the nalgebra backend and on duals.
fn chain_pair(seed: u64, n: usize) -> (Chain<Nalgebra<f64>>, Chain<Arrays<Dual<f64>>>) {
    let mut rng = rand::rngs::StdRng::seed_from_u64(seed);
    let mut specs = Vec::new();
    for _ in 0..n {
        let a: [f64; 3] = std::array::from_fn(|_| rng.random_range(-1.0..1.0));
        let len = (a[0] * a[0] + a[1] * a[1] + a[2] * a[2]).sqrt().max(1e-3);
        let axis = a.map(|x| x / len);
        let point: [f64; 3] = std::array::from_fn(|_| rng.random_range(-20.0..20.0));
        specs.push((rng.random_bool(0.8), axis, point));
    }
    fn build<B: screwkin::backend::Backend>(specs: &[(bool, [f64; 3], [f64; 3])]) -> Chain<B> {
        let lit = |a: [f64; 3]| a.map(B::Scalar::lit);
        let limits = (B::Scalar::lit(-10.0), B::Scalar::lit(10.0));
        let joints = specs
            .iter()
            .enumerate()
            .map(|(i, (revolute, axis, point))| {
                let name = format!("j{i}");
                if *revolute {
                    Joint::revolute(&name, lit(*axis), lit(*point), limits).unwrap()
                } else {
                    Joint::prismatic(&name, lit(*axis), lit(*point), limits).unwrap()
                }
            })
            .collect();
        Chain::new(
            joints,
            SE3::from_translation(lit([1.0, -2.0, 3.0])).unwrap(),
        )
        .unwrap()
    }
    (build(&specs), build(&specs))
}

fn check_chain(
    n_chain: &Chain<Nalgebra<f64>>,
    d_chain: &Chain<Arrays<Dual<f64>>>,
    q: &[f64],
    what: &str,
) {
    let (mut js, mut jb) = (Vec::new(), Vec::new());
    for i in 0..q.len() {
        let qd: Vec<Dual<f64>> = q
            .iter()
            .enumerate()
            .map(|(k, &x)| Dual::<f64>::new(x, if k == i { 1.0 } else { 0.0 }))
            .collect();
        let g = d_chain.fk_space(&qd).unwrap().rows();
        let val = g.map(|r| r.map(|x| x.value()));
        let d = g.map(|r| r.map(|x| x.derivative()));
        js.push(vee4(&mul4(&d, &inv4(&val))));
        jb.push(vee4(&mul4(&inv4(&val), &d)));
    }
    let cols = |j: Vec<Twist<Nalgebra<f64>>>| {
        columns(j.iter().map(|t| t.to_vw_array().to_vec()).collect())
    };
    close(
        &format!("spatial Jacobian {what}"),
        &cols(n_chain.space_jacobian(q).unwrap()),
        &columns(js),
        1e-13,
    );
    close(
        &format!("body Jacobian {what}"),
        &cols(n_chain.body_jacobian(q).unwrap()),
        &columns(jb),
        1e-13,
    );
}

#[test]
fn chain_jacobians_are_the_derivatives_of_forward_kinematics() {
    let leg = robonova_right_leg::<Nalgebra<f64>>();
    let leg_d = robonova_right_leg::<Arrays<Dual<f64>>>();
    let mut rng = rand::rngs::StdRng::seed_from_u64(3);
    for _ in 0..2_000 {
        let q: Vec<f64> = leg
            .joints()
            .iter()
            .map(|j| rng.random_range(j.lower..=j.upper))
            .collect();
        check_chain(&leg, &leg_d, &q, "Robonova leg");
    }
    check_chain(&leg, &leg_d, &[0.0; 5], "Robonova leg at home");
    for seed in 0..200 {
        let n = 1 + (seed as usize % 9);
        let (c, d) = chain_pair(seed, n);
        let q: Vec<f64> = (0..n).map(|_| rng.random_range(-3.0..3.0)).collect();
        check_chain(&c, &d, &q, &format!("random chain {seed}"));
    }
}

/// The derivatives are finite at the identity and continuous across the exponential's series
/// switch: the derivative of exp's matrix one ulp either side of the threshold agrees to 1e-14
/// (the input `(t, 0, 0)`, whose squared norm is `t^2` rounded, so that `t` and the `f64`
/// below it fall on the two sides, `tests/coefficients.rs`).
#[test]
fn derivatives_are_finite_at_zero_and_continuous_across_the_switch() {
    let d_exp = |t: f64| {
        let r = SO3::<Arrays<Dual<f64>>>::exp(&SO3Tangent([
            Dual::<f64>::new(t, 0.3),
            Dual::<f64>::new(0.0, -0.2),
            Dual::<f64>::new(0.0, 1.0),
        ]));
        r.rows().map(|row| row.map(|x| x.derivative()))
    };
    for t in [0.0, 1e-300, 1e-12] {
        assert!(d_exp(t).iter().flatten().all(|x| x.is_finite()), "{t}");
    }
    // The exponential's switch: its coefficients' series end at a quarter turn (the input's
    // norm is t). (At SERIES_THRESHOLD the exponential no longer switches; the Q and
    // inverse-Jacobian coefficients do, and the edges of the Jacobian checks above include it.)
    let t = EXP_SERIES_THRESHOLD;
    let (below, above) = (d_exp(t.next_down()), d_exp(t));
    for i in 0..3 {
        for j in 0..3 {
            assert!(
                (below[i][j] - above[i][j]).abs() < 1e-14,
                "{i} {j}: {} {}",
                below[i][j],
                above[i][j]
            );
        }
    }
    // log at the identity, along a direction: the derivative is the direction.
    let e = SO3::<Arrays<Dual<f64>>>::exp(&SO3Tangent([
        Dual::<f64>::new(0.0, 0.25),
        Dual::<f64>::new(0.0, -0.5),
        Dual::<f64>::new(0.0, 1.0),
    ]));
    let l = e.log().0.map(|x| x.derivative());
    assert_eq!(l, [0.25, -0.5, 1.0]);
}

/// The check bites: a deliberately wrong SE(3) right Jacobian (its `Q` block's sign flipped)
/// and the left Jacobian in place of the right one both disagree with the derivatives.
#[test]
fn a_wrong_jacobian_fails_the_check() {
    type B = Nalgebra<f64>;
    let x = [0.3, -1.2, 0.7, 0.4, -0.2, 0.9];
    let mut jr = Vec::new();
    for i in 0..6 {
        let g = SE3::<A<f64>>::exp(&dual_twist::<f64>(x, i));
        let (val, d) = split4::<f64>(&g);
        jr.push(vee4(&mul4(&inv4(&val), &d)));
    }
    let derivative = columns(jr);
    let tau = Twist::<B>::from_vw_array(x);
    let right = rows_of(&SE3::<B>::right_jacobian(&tau));
    assert!(agree(&right, &derivative, 1e-13));
    let mut flipped = right.clone();
    for row in flipped.iter_mut().take(3) {
        for v in row.iter_mut().skip(3) {
            *v = -*v;
        }
    }
    assert!(!agree(&flipped, &derivative, 1e-13));
    assert!(!agree(
        &rows_of(&SE3::<B>::left_jacobian(&tau)),
        &derivative,
        1e-13
    ));
}

/// The foot position for a random hip pitch and knee in the given ranges (radians).
fn sagittal_foot(
    chain: &Chain<Nalgebra<f64>>,
    rng: &mut rand::rngs::StdRng,
    hip: (f64, f64),
    knee: (f64, f64),
) -> nalgebra::Vector3<f64> {
    use screwkin::robonova::model::leg;
    let mut q = vec![0.0; 5];
    q[leg::HIP_PITCH] = rng.random_range(hip.0..hip.1);
    q[leg::KNEE] = rng.random_range(knee.0..knee.1);
    *chain.fk_space(&q).unwrap().translation()
}

/// The inverse of the foot's position Jacobian in (hip pitch, knee), rows y and z (the
/// linear velocity `v_i + w_i x p` of the foot point, Lynch & Park 2017, Sec. 5.1.1), at `q`;
/// `None` when singular.
fn sagittal_jacobian_inverse(
    chain: &Chain<Nalgebra<f64>>,
    q: &[f64],
) -> Option<nalgebra::Matrix2<f64>> {
    use screwkin::robonova::model::leg;
    let js = chain.space_jacobian(q).ok()?;
    let foot = *chain.fk_space(q).ok()?.translation();
    let col = |i: usize| js[i].v + js[i].w.cross(&foot);
    let (a, b) = (col(leg::HIP_PITCH), col(leg::KNEE));
    nalgebra::Matrix2::new(a.y, b.y, a.z, b.z).try_inverse()
}

/// Differentiating through IK: the derivative of the recursive fix-point's solution with
/// respect to the target, by dual numbers through the library's own iteration, is the inverse
/// of the forward-kinematics position Jacobian there (implicit function theorem), at random
/// reachable sagittal targets.
#[test]
fn the_fixpoints_derivative_is_the_inverse_jacobian() {
    use screwkin::robonova::model::leg;
    use screwkin::robonova::thesis_ik::{sagittal_two_joint_fixpoint, FixPointOptions};
    let chain = robonova_right_leg::<Nalgebra<f64>>();
    let chain_d = robonova_right_leg::<Arrays<Dual<f64>>>();
    let mut rng = rand::rngs::StdRng::seed_from_u64(5);
    let mut checked = 0;
    for _ in 0..60 {
        let p = sagittal_foot(&chain, &mut rng, (-1.2, 1.2), (-1.6, -0.2));
        let s = sagittal_two_joint_fixpoint(
            &chain,
            [p.x, p.y, p.z],
            FixPointOptions::default(),
            screwkin::ik::Limits::Ignore,
        )
        .unwrap();
        if !s.reached {
            continue;
        }
        let inv = sagittal_jacobian_inverse(&chain, &s.angles).unwrap();
        for (row, dir) in [(0, [0.0, 1.0, 0.0]), (1, [0.0, 0.0, 1.0])] {
            let t = [0, 1, 2].map(|k| Dual::<f64>::new(p[k], dir[k]));
            let options = FixPointOptions {
                tolerance: Dual::<f64>::constant(1e-13),
                ..FixPointOptions::default()
            };
            let sd =
                sagittal_two_joint_fixpoint(&chain_d, t, options, screwkin::ik::Limits::Ignore)
                    .unwrap();
            let d = [
                sd.angles[leg::HIP_PITCH].derivative(),
                sd.angles[leg::KNEE].derivative(),
            ];
            let expected = [inv[(0, row)], inv[(1, row)]];
            for k in 0..2 {
                assert!(
                    (d[k] - expected[k]).abs() <= 1e-7 * (1.0 + expected[k].abs()),
                    "target {p:?}, d/d{} of joint {k}: {} vs {}",
                    ["y", "z"][row],
                    d[k],
                    expected[k]
                );
            }
        }
        checked += 1;
    }
    assert!(checked > 40, "{checked} targets");
}

/// The closed form's branches, differentiated by dual numbers through the library's own
/// PK3 and PK1, have the inverse position Jacobian as their derivative too (each exact branch
/// at its own configuration).
#[test]
fn the_closed_forms_derivative_is_the_inverse_jacobian() {
    use screwkin::robonova::closed_form::sagittal_two_joint;
    use screwkin::robonova::model::leg;
    let chain = robonova_right_leg::<Nalgebra<f64>>();
    let chain_d = robonova_right_leg::<Arrays<Dual<f64>>>();
    let mut rng = rand::rngs::StdRng::seed_from_u64(8);
    let mut checked = 0;
    for _ in 0..200 {
        let p = sagittal_foot(&chain, &mut rng, (-1.5, 1.5), (-2.5, -0.1));
        let branches = sagittal_two_joint(&chain, [p.x, p.y, p.z]).unwrap();
        for (row, dir) in [(0, [0.0, 1.0, 0.0]), (1, [0.0, 0.0, 1.0])] {
            let t = [0, 1, 2].map(|k| Dual::<f64>::new(p[k], dir[k]));
            let dual_branches = sagittal_two_joint(&chain_d, t).unwrap();
            assert_eq!(dual_branches.len(), branches.len());
            for ((qb, exact), (qd, _)) in branches.iter().zip(&dual_branches) {
                if !exact {
                    continue;
                }
                let Some(inv) = sagittal_jacobian_inverse(&chain, qb) else {
                    continue;
                };
                if inv.abs().max() > 1e3 {
                    continue; // near the workspace's boundary the Jacobian is singular
                }
                for (k, joint) in [(0, leg::HIP_PITCH), (1, leg::KNEE)] {
                    let d = qd[joint].derivative();
                    let e = inv[(k, row)];
                    assert!((d - e).abs() <= 1e-8 * (1.0 + e.abs()), "{p:?}: {d} vs {e}");
                }
                checked += 1;
            }
        }
    }
    assert!(checked > 300, "{checked}");
}
