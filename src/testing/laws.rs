//! The Lie-group laws, each a function generic over the group (and so over the backend and
//! the scalar), with tolerances scaled to the scalar's epsilon.
//!
//! Algebraic laws are checked to `64 eps` times the size of the quantities involved;
//! orthonormality after 10,000 compositions to `4504 eps` (`1e-12` in `f64`).
//!
//! **Jacobians.** The laws here check the Jacobians' algebra (`J_l(tau) = J_r(-tau)`,
//! `J J⁻¹ = I`), not that they are the derivatives of exp and log. For screwkin's own groups
//! that is checked exactly, by forward-mode dual numbers run through the library's own exp
//! and log (`tests/dual_jacobians.rs`, feature `dual`), in `f64` and `f32` to tolerances of a
//! few hundred ulps. For a user's group that cannot run on dual numbers, the suite offers
//! central differences, on by default ([`LawConfig::central_differences`],
//! [`CENTRAL_DIFFERENCE_LAWS`]): step `h = eps^(1/3)`, tolerance `1000 eps^(2/3)` (the
//! accuracy a central difference can reach) times the size of the Jacobian. In `f64` that is
//! `3.7e-8`; in `f32` it is `0.024`, which checks little, so prefer dual numbers there.

use super::strategies::{unit_vector, TestableGroup};
use crate::backend::Field;
use crate::backend::Real;
use crate::lie::{LieGroup, SquareMatrix, TangentVector};
use num_traits::{Float, FloatConst, One, Zero};
use proptest::prelude::*;
use proptest::test_runner::{Config, RngAlgorithm, TestCaseError, TestError, TestRng, TestRunner};
use rand::SeedableRng;
use std::fmt;

/// How the law suite runs.
#[derive(Clone, Debug)]
pub struct LawConfig {
    /// Random cases per law, on top of the listed edge cases.
    pub cases: u32,
    /// Multiplies every tolerance (1 = the documented tolerances).
    pub tolerance_factor: f64,
    /// `true`: the same cases every run (fixed seed); `false`: fresh random cases.
    pub deterministic: bool,
    /// `true`: also run [`CENTRAL_DIFFERENCE_LAWS`], the Jacobians against central
    /// differences (for a group that cannot be differentiated by dual numbers; see the
    /// [module documentation](self)). On by default; screwkin's own law tests turn it off,
    /// since dual numbers check its Jacobians exactly.
    pub central_differences: bool,
}

impl Default for LawConfig {
    fn default() -> Self {
        LawConfig {
            cases: 64,
            tolerance_factor: 1.0,
            deterministic: true,
            central_differences: true,
        }
    }
}

/// A law that does not hold: which group, scalar and law, and the case that breaks it.
#[derive(Clone, Debug)]
pub struct LawFailure {
    /// The group's name.
    pub group: &'static str,
    /// The scalar's name.
    pub scalar: &'static str,
    /// The law's name (one of [`LAWS`]).
    pub law: &'static str,
    /// What went wrong, with the (shrunk) input.
    pub message: String,
}

impl fmt::Display for LawFailure {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "{} ({}): law `{}` fails: {}",
            self.group, self.scalar, self.law, self.message
        )
    }
}

impl std::error::Error for LawFailure {}

type Check = Result<(), TestCaseError>;
type LawFn = fn(&LawConfig) -> Result<(), LawFailure>;

/// The names of the laws [`check_laws`] runs, in order (followed by
/// [`CENTRAL_DIFFERENCE_LAWS`] when [`LawConfig::central_differences`] is set).
pub const LAWS: &[&str] = &[
    "associativity",
    "identity",
    "inverse",
    "inverse_of_product",
    "action",
    "exp_of_log",
    "log_of_exp",
    "hat_vee_round_trip",
    "adjoint_is_conjugation",
    "adjoint_is_homomorphism",
    "exp_of_adjoint",
    "small_adjoint_is_bracket",
    "left_jacobian_is_right_jacobian_of_negative",
    "jacobian_times_inverse_is_identity",
    "plus_of_minus",
    "interpolation",
    "continuity_across_thresholds",
    "orthonormality_over_10000_compositions",
];

/// The optional laws that check the Jacobians against central differences of exp and log.
pub const CENTRAL_DIFFERENCE_LAWS: &[&str] = &[
    "right_jacobian_by_central_differences",
    "left_jacobian_by_central_differences",
];

fn laws<G: TestableGroup>() -> Vec<LawFn> {
    vec![
        associativity::<G>,
        identity::<G>,
        inverse::<G>,
        inverse_of_product::<G>,
        action::<G>,
        exp_of_log::<G>,
        log_of_exp::<G>,
        hat_vee_round_trip::<G>,
        adjoint_is_conjugation::<G>,
        adjoint_is_homomorphism::<G>,
        exp_of_adjoint::<G>,
        small_adjoint_is_bracket::<G>,
        left_jacobian_is_right_jacobian_of_negative::<G>,
        jacobian_times_inverse_is_identity::<G>,
        plus_of_minus::<G>,
        interpolation::<G>,
        continuity_across_thresholds::<G>,
        orthonormality_over_10000_compositions::<G>,
    ]
}

fn central_difference_laws<G: TestableGroup>() -> Vec<LawFn> {
    vec![
        right_jacobian_by_central_differences::<G>,
        left_jacobian_by_central_differences::<G>,
    ]
}

/// Runs every law of [`LAWS`] (and, when configured, of [`CENTRAL_DIFFERENCE_LAWS`]) for the
/// group `G`; the first failure is returned.
pub fn check_laws<G: TestableGroup>(config: &LawConfig) -> Result<(), LawFailure> {
    let mut all = laws::<G>();
    if config.central_differences {
        all.extend(central_difference_laws::<G>());
    }
    all.into_iter().try_for_each(|law| law(config))
}

fn failure<G: TestableGroup>(law: &'static str, message: String) -> LawFailure {
    LawFailure {
        group: G::NAME,
        scalar: <G::Scalar as Field>::NAME,
        law,
        message,
    }
}

/// `k eps` times the configured factor.
fn eps_tol<G: TestableGroup>(cfg: &LawConfig, k: f64) -> G::Scalar {
    G::Scalar::lit(k * cfg.tolerance_factor) * G::Scalar::EPSILON
}

fn ensure<T: Real>(what: &str, error: T, tolerance: T) -> Check {
    if error <= tolerance {
        Ok(())
    } else {
        Err(TestCaseError::fail(format!(
            "{what}: error {error:e} exceeds tolerance {tolerance:e}"
        )))
    }
}

fn size<G: LieGroup>(g: &G) -> G::Scalar {
    G::Scalar::one() + g.to_matrix().max_abs()
}

/// Runs `check` on every edge case, then on `cfg.cases` random cases of `strategy`.
fn run<G, S>(
    cfg: &LawConfig,
    law: &'static str,
    edges: Vec<S::Value>,
    strategy: S,
    check: impl Fn(S::Value) -> Check,
) -> Result<(), LawFailure>
where
    G: TestableGroup,
    S: Strategy,
{
    for case in edges {
        let shown = format!("{case:?}");
        check(case).map_err(|e| failure::<G>(law, format!("edge case {shown}: {e}")))?;
    }
    let config = Config {
        cases: cfg.cases,
        failure_persistence: None,
        ..Config::default()
    };
    let mut runner = if cfg.deterministic {
        TestRunner::new_with_rng(config, TestRng::deterministic_rng(RngAlgorithm::ChaCha))
    } else {
        TestRunner::new(config)
    };
    runner.run(&strategy, check).map_err(|e| match e {
        TestError::Fail(reason, case) => failure::<G>(law, format!("{reason} for input {case:?}")),
        TestError::Abort(reason) => failure::<G>(law, format!("aborted: {reason}")),
    })
}

const EDGE_DIRECTIONS: [[f64; 3]; 4] = [
    [1.0, 0.0, 0.0],
    [0.0, 1.0, 0.0],
    [0.0, 0.0, 1.0],
    [
        0.267_261_241_912_424_4,
        0.534_522_483_824_848_8,
        0.801_783_725_737_273_2,
    ],
];

fn edge_tangents<G: TestableGroup>() -> Vec<G::Tangent> {
    let mut out = Vec::new();
    for a in super::edge_angles::<G>() {
        for d in EDGE_DIRECTIONS {
            out.push(G::tangent_at_angle(a, d, [0.3, -1.2, 0.7]));
        }
    }
    out
}

fn edge_elements<G: TestableGroup>() -> Vec<G> {
    edge_tangents::<G>().iter().map(G::exp).collect()
}

fn element_triples<G: TestableGroup>() -> impl Strategy<Value = (G, G, G)> {
    (
        G::element_strategy(),
        G::element_strategy(),
        G::element_strategy(),
    )
}

/// `(a b) c = a (b c)`.
pub fn associativity<G: TestableGroup>(cfg: &LawConfig) -> Result<(), LawFailure> {
    run::<G, _>(
        cfg,
        "associativity",
        vec![],
        element_triples::<G>(),
        |(a, b, c)| {
            let left = a.compose(&b).compose(&c);
            let right = a.compose(&b.compose(&c));
            ensure(
                "(ab)c vs a(bc)",
                left.max_abs_diff(&right),
                eps_tol::<G>(cfg, 64.0) * size(&left),
            )
        },
    )
}

/// `e a = a = a e` (to `8 eps`: a product is re-orthonormalised, which may move an ulp).
pub fn identity<G: TestableGroup>(cfg: &LawConfig) -> Result<(), LawFailure> {
    run::<G, _>(
        cfg,
        "identity",
        edge_elements::<G>(),
        G::element_strategy(),
        |a| {
            let e = G::identity();
            let tol = eps_tol::<G>(cfg, 8.0) * size(&a);
            ensure("e a vs a", e.compose(&a).max_abs_diff(&a), tol)?;
            ensure("a e vs a", a.compose(&e).max_abs_diff(&a), tol)
        },
    )
}

/// `a a⁻¹ = e = a⁻¹ a`.
pub fn inverse<G: TestableGroup>(cfg: &LawConfig) -> Result<(), LawFailure> {
    run::<G, _>(
        cfg,
        "inverse",
        edge_elements::<G>(),
        G::element_strategy(),
        |a| {
            let e = G::identity();
            let tol = eps_tol::<G>(cfg, 64.0) * size(&a);
            ensure("a a⁻¹ vs e", a.compose(&a.inverse()).max_abs_diff(&e), tol)?;
            ensure("a⁻¹ a vs e", a.inverse().compose(&a).max_abs_diff(&e), tol)
        },
    )
}

/// `(g h)⁻¹ = h⁻¹ g⁻¹`.
pub fn inverse_of_product<G: TestableGroup>(cfg: &LawConfig) -> Result<(), LawFailure> {
    run::<G, _>(
        cfg,
        "inverse_of_product",
        vec![],
        element_triples::<G>(),
        |(g, h, _)| {
            let left = g.compose(&h).inverse();
            let right = h.inverse().compose(&g.inverse());
            ensure(
                "(gh)⁻¹ vs h⁻¹g⁻¹",
                left.max_abs_diff(&right),
                eps_tol::<G>(cfg, 64.0) * size(&left),
            )
        },
    )
}

/// `(g h) · p = g · (h · p)` and `e · p = p`.
pub fn action<G: TestableGroup>(cfg: &LawConfig) -> Result<(), LawFailure> {
    let strategy = (
        G::element_strategy(),
        G::element_strategy(),
        proptest::array::uniform3(-3.0..3.0f64),
    );
    run::<G, _>(cfg, "action", vec![], strategy, |(g, h, p)| {
        let p = G::point_from(p.map(G::Scalar::lit));
        let diff = |a: &G::Point, b: &G::Point| {
            let (a, b) = (G::point_coords(a), G::point_coords(b));
            (0..3).fold(G::Scalar::zero(), |m, i| m.max((a[i] - b[i]).abs()))
        };
        let left = g.compose(&h).act(&p);
        let right = g.act(&h.act(&p));
        ensure(
            "(gh)p vs g(hp)",
            diff(&left, &right),
            eps_tol::<G>(cfg, 64.0) * G::Scalar::lit(8.0) * size(&g) * size(&h),
        )?;
        ensure(
            "e p vs p",
            diff(&G::identity().act(&p), &p),
            G::Scalar::zero(),
        )
    })
}

/// `exp(log g) = g`, for every element (rotation angles up to `pi`).
pub fn exp_of_log<G: TestableGroup>(cfg: &LawConfig) -> Result<(), LawFailure> {
    run::<G, _>(
        cfg,
        "exp_of_log",
        edge_elements::<G>(),
        G::element_strategy(),
        |g| {
            let back = G::exp(&g.log());
            ensure(
                "exp(log g) vs g",
                back.max_abs_diff(&g),
                eps_tol::<G>(cfg, 64.0) * size(&g),
            )
        },
    )
}

/// `log(exp tau) = tau` for rotation angles below `pi`; at `pi` (where `tau` and `-tau` are
/// the same element) `exp(log(exp tau)) = exp tau` and the angle stays `pi`.
pub fn log_of_exp<G: TestableGroup>(cfg: &LawConfig) -> Result<(), LawFailure> {
    let strategy = G::tangent_strategy(std::f64::consts::PI);
    run::<G, _>(cfg, "log_of_exp", edge_tangents::<G>(), strategy, |tau| {
        let g = G::exp(&tau);
        let back = g.log();
        let tol = eps_tol::<G>(cfg, 64.0) * (G::Scalar::one() + tau.norm()) * size(&g);
        if rotation_angle::<G>(&tau) >= G::Scalar::PI() {
            ensure(
                "exp(log(exp tau)) vs exp tau at pi",
                G::exp(&back).max_abs_diff(&g),
                tol,
            )
        } else {
            ensure("log(exp tau) vs tau", back.max_abs_diff(&tau), tol)
        }
    })
}

/// The rotation angle of a tangent: the norm of its last three coordinates.
fn rotation_angle<G: TestableGroup>(tau: &G::Tangent) -> G::Scalar {
    let n = G::Tangent::DIM;
    (n - 3..n)
        .map(|i| tau.coord(i) * tau.coord(i))
        .sum::<G::Scalar>()
        .sqrt()
}

/// `vee(hat tau) = tau`.
pub fn hat_vee_round_trip<G: TestableGroup>(cfg: &LawConfig) -> Result<(), LawFailure> {
    run::<G, _>(
        cfg,
        "hat_vee_round_trip",
        edge_tangents::<G>(),
        G::tangent_strategy(10.0),
        |tau| {
            ensure(
                "vee(hat tau) vs tau",
                G::vee(&G::hat(&tau)).max_abs_diff(&tau),
                G::Scalar::zero(),
            )
        },
    )
}

fn element_and_tangent<G: TestableGroup>() -> impl Strategy<Value = (G, G::Tangent)> {
    (
        G::element_strategy(),
        G::tangent_strategy(std::f64::consts::PI),
    )
}

/// `Ad(g) tau = (g tau^ g⁻¹)^∨`.
pub fn adjoint_is_conjugation<G: TestableGroup>(cfg: &LawConfig) -> Result<(), LawFailure> {
    run::<G, _>(
        cfg,
        "adjoint_is_conjugation",
        vec![],
        element_and_tangent::<G>(),
        |(g, tau)| {
            let left = g.adjoint().apply(&tau);
            let m = g
                .to_matrix()
                .mul(&G::hat(&tau))
                .mul(&g.inverse().to_matrix());
            let right = G::vee(&m);
            let tol =
                eps_tol::<G>(cfg, 64.0) * size(&g) * size(&g) * (G::Scalar::one() + tau.norm());
            ensure(
                "Ad(g) tau vs (g tau^ g⁻¹)^∨",
                left.max_abs_diff(&right),
                tol,
            )
        },
    )
}

/// `Ad(g h) = Ad(g) Ad(h)`.
pub fn adjoint_is_homomorphism<G: TestableGroup>(cfg: &LawConfig) -> Result<(), LawFailure> {
    run::<G, _>(
        cfg,
        "adjoint_is_homomorphism",
        vec![],
        element_triples::<G>(),
        |(g, h, _)| {
            let left = g.compose(&h).adjoint();
            let right = g.adjoint().mul(&h.adjoint());
            let tol = eps_tol::<G>(cfg, 64.0) * size(&g) * size(&h) * size(&g);
            ensure("Ad(gh) vs Ad(g)Ad(h)", left.max_abs_diff(&right), tol)
        },
    )
}

/// `exp(Ad(g) tau) = g exp(tau) g⁻¹`.
pub fn exp_of_adjoint<G: TestableGroup>(cfg: &LawConfig) -> Result<(), LawFailure> {
    run::<G, _>(
        cfg,
        "exp_of_adjoint",
        vec![],
        element_and_tangent::<G>(),
        |(g, tau)| {
            let left = G::exp(&g.adjoint().apply(&tau));
            let right = g.compose(&G::exp(&tau)).compose(&g.inverse());
            let tol =
                eps_tol::<G>(cfg, 64.0) * size(&g) * size(&g) * (G::Scalar::one() + tau.norm());
            ensure(
                "exp(Ad(g) tau) vs g exp(tau) g⁻¹",
                left.max_abs_diff(&right),
                tol,
            )
        },
    )
}

/// `ad(a) b = (a^ b^ - b^ a^)^∨`.
pub fn small_adjoint_is_bracket<G: TestableGroup>(cfg: &LawConfig) -> Result<(), LawFailure> {
    let strategy = (G::tangent_strategy(3.0), G::tangent_strategy(3.0));
    run::<G, _>(
        cfg,
        "small_adjoint_is_bracket",
        vec![],
        strategy,
        |(a, b)| {
            let left = G::small_adjoint(&a).apply(&b);
            let (ha, hb) = (G::hat(&a), G::hat(&b));
            let right = G::vee(&ha.mul(&hb).sub(&hb.mul(&ha)));
            let tol = eps_tol::<G>(cfg, 64.0)
                * (G::Scalar::one() + a.norm())
                * (G::Scalar::one() + b.norm());
            ensure("ad(a) b vs [a^, b^]^∨", left.max_abs_diff(&right), tol)
        },
    )
}

/// `J_l(tau) = J_r(-tau)` and `J_l(tau) = Ad(exp tau) J_r(tau)`.
pub fn left_jacobian_is_right_jacobian_of_negative<G: TestableGroup>(
    cfg: &LawConfig,
) -> Result<(), LawFailure> {
    let law = "left_jacobian_is_right_jacobian_of_negative";
    run::<G, _>(
        cfg,
        law,
        edge_tangents::<G>(),
        G::tangent_strategy(std::f64::consts::PI),
        |tau| {
            let jl = G::left_jacobian(&tau);
            let tol = eps_tol::<G>(cfg, 64.0)
                * (G::Scalar::one() + jl.max_abs())
                * (G::Scalar::one() + tau.norm());
            let minus = tau.scale(-G::Scalar::one());
            ensure(
                "J_l(tau) vs J_r(-tau)",
                jl.max_abs_diff(&G::right_jacobian(&minus)),
                tol,
            )?;
            let via_adjoint = G::exp(&tau).adjoint().mul(&G::right_jacobian(&tau));
            ensure(
                "J_l(tau) vs Ad(exp tau) J_r(tau)",
                jl.max_abs_diff(&via_adjoint),
                tol,
            )
        },
    )
}

/// `J_r J_r⁻¹ = I` and `J_l J_l⁻¹ = I`.
pub fn jacobian_times_inverse_is_identity<G: TestableGroup>(
    cfg: &LawConfig,
) -> Result<(), LawFailure> {
    let law = "jacobian_times_inverse_is_identity";
    run::<G, _>(
        cfg,
        law,
        edge_tangents::<G>(),
        G::tangent_strategy(std::f64::consts::PI),
        |tau| {
            let i = G::Jacobian::identity();
            let (jr, jri) = (G::right_jacobian(&tau), G::right_jacobian_inverse(&tau));
            let (jl, jli) = (G::left_jacobian(&tau), G::left_jacobian_inverse(&tau));
            let tol = eps_tol::<G>(cfg, 64.0)
                * (G::Scalar::one() + jri.max_abs())
                * (G::Scalar::one() + tau.norm());
            ensure("J_r J_r⁻¹ vs I", jr.mul(&jri).max_abs_diff(&i), tol)?;
            ensure("J_l J_l⁻¹ vs I", jl.mul(&jli).max_abs_diff(&i), tol)
        },
    )
}

/// The Jacobian `d f(tau + delta) / d delta` at 0, by central differences of `f`.
fn central_differences<G: TestableGroup>(
    tau: &G::Tangent,
    f: impl Fn(&G::Tangent) -> G::Tangent,
) -> G::Jacobian {
    let h = G::Scalar::EPSILON.cbrt();
    let n = G::Tangent::DIM;
    let columns: Vec<G::Tangent> = (0..n)
        .map(|j| {
            let step = G::Tangent::from_fn(|i| if i == j { h } else { G::Scalar::zero() });
            let plus = f(&tau.add(&step));
            let minus = f(&tau.sub(&step));
            plus.sub(&minus).scale(G::Scalar::one() / (h + h))
        })
        .collect();
    G::Jacobian::from_fn(|i, j| columns[j].coord(i))
}

fn fd_tol<G: TestableGroup>(cfg: &LawConfig, scale: G::Scalar) -> G::Scalar {
    G::Scalar::lit(1000.0 * cfg.tolerance_factor) * G::Scalar::EPSILON.cbrt().powi(2) * scale
}

/// Checks `analytic(tau)` against the central difference of `delta -> local(tau, delta)`
/// on the edge tangents and random tangents.
fn jacobian_by_central_differences<G: TestableGroup>(
    cfg: &LawConfig,
    law: &'static str,
    analytic: fn(&G::Tangent) -> G::Jacobian,
    local: fn(&G, &G::Tangent) -> G::Tangent,
) -> Result<(), LawFailure> {
    let strategy = G::tangent_strategy(std::f64::consts::PI);
    run::<G, _>(cfg, law, edge_tangents::<G>(), strategy, |tau| {
        let base = G::exp(&tau);
        let numeric = central_differences::<G>(&tau, |t| local(&base, t));
        let jacobian = analytic(&tau);
        let scale = (G::Scalar::one() + jacobian.max_abs()) * (G::Scalar::one() + tau.norm());
        let error = jacobian.max_abs_diff(&numeric);
        ensure(
            "analytic vs central differences",
            error,
            fd_tol::<G>(cfg, scale),
        )
    })
}

/// `J_r(tau)` equals the central difference of `delta -> exp(tau + delta) ⊖ exp(tau)`.
pub fn right_jacobian_by_central_differences<G: TestableGroup>(
    cfg: &LawConfig,
) -> Result<(), LawFailure> {
    jacobian_by_central_differences::<G>(
        cfg,
        "right_jacobian_by_central_differences",
        G::right_jacobian,
        |base, t| G::exp(t).minus(base),
    )
}

/// `J_l(tau)` equals the central difference of `delta -> log(exp(tau + delta) exp(tau)⁻¹)`.
pub fn left_jacobian_by_central_differences<G: TestableGroup>(
    cfg: &LawConfig,
) -> Result<(), LawFailure> {
    jacobian_by_central_differences::<G>(
        cfg,
        "left_jacobian_by_central_differences",
        G::left_jacobian,
        |base, t| G::exp(t).compose(&base.inverse()).log(),
    )
}

/// `X ⊕ (Y ⊖ X) = Y`.
pub fn plus_of_minus<G: TestableGroup>(cfg: &LawConfig) -> Result<(), LawFailure> {
    run::<G, _>(
        cfg,
        "plus_of_minus",
        vec![],
        element_triples::<G>(),
        |(x, y, _)| {
            let back = x.plus(&y.minus(&x));
            ensure(
                "X ⊕ (Y ⊖ X) vs Y",
                back.max_abs_diff(&y),
                eps_tol::<G>(cfg, 64.0) * size(&x) * size(&y),
            )
        },
    )
}

/// The geodesic `X ⊕ t (Y ⊖ X)` starts at `X`, ends at `Y`, and is left-invariant:
/// `interp(gX, gY, t) = g interp(X, Y, t)`.
pub fn interpolation<G: TestableGroup>(cfg: &LawConfig) -> Result<(), LawFailure> {
    let strategy = (element_triples::<G>(), 0.0..=1.0f64);
    run::<G, _>(cfg, "interpolation", vec![], strategy, |((x, y, g), t)| {
        let t = G::Scalar::lit(t);
        let tol = eps_tol::<G>(cfg, 64.0) * size(&x) * size(&y) * size(&g);
        ensure(
            "interp(X, Y, 0) vs X",
            x.interpolate(&y, G::Scalar::zero()).max_abs_diff(&x),
            tol,
        )?;
        ensure(
            "interp(X, Y, 1) vs Y",
            x.interpolate(&y, G::Scalar::one()).max_abs_diff(&y),
            tol,
        )?;
        let moved = g.compose(&x).interpolate(&g.compose(&y), t);
        let expected = g.compose(&x.interpolate(&y, t));
        ensure(
            "interp(gX, gY, t) vs g interp(X, Y, t)",
            moved.max_abs_diff(&expected),
            tol,
        )
    })
}

/// At every branch threshold, exp, log, and the four Jacobians one ulp below and one ulp
/// above agree to working precision.
pub fn continuity_across_thresholds<G: TestableGroup>(cfg: &LawConfig) -> Result<(), LawFailure> {
    let law = "continuity_across_thresholds";
    for threshold in G::branch_thresholds() {
        let strategy = (unit_vector(), proptest::array::uniform3(-2.0..2.0f64));
        run::<G, _>(cfg, law, vec![], strategy, |(d, extra)| {
            let below = G::tangent_at_angle(threshold.next_down_ulp(), d, extra);
            let above = G::tangent_at_angle(threshold.next_up_ulp(), d, extra);
            let tol = eps_tol::<G>(cfg, 64.0) * (G::Scalar::one() + above.norm());
            let (gb, ga) = (G::exp(&below), G::exp(&above));
            ensure("exp", gb.max_abs_diff(&ga), tol)?;
            ensure("log", gb.log().max_abs_diff(&ga.log()), tol)?;
            let pairs = [
                ("J_r", G::right_jacobian(&below), G::right_jacobian(&above)),
                (
                    "J_r⁻¹",
                    G::right_jacobian_inverse(&below),
                    G::right_jacobian_inverse(&above),
                ),
                ("J_l", G::left_jacobian(&below), G::left_jacobian(&above)),
                (
                    "J_l⁻¹",
                    G::left_jacobian_inverse(&below),
                    G::left_jacobian_inverse(&above),
                ),
            ];
            for (name, b, a) in pairs {
                ensure(
                    name,
                    b.max_abs_diff(&a),
                    tol * (G::Scalar::one() + a.max_abs()),
                )?;
            }
            Ok(())
        })?;
    }
    Ok(())
}

/// The product of 10,000 random elements stays on the group: `max |R^T R - I| <= 4504 eps`
/// (`1e-12` in `f64`).
pub fn orthonormality_over_10000_compositions<G: TestableGroup>(
    cfg: &LawConfig,
) -> Result<(), LawFailure> {
    let law = "orthonormality_over_10000_compositions";
    let mut rng = rand::rngs::StdRng::seed_from_u64(2013);
    let mut product = G::identity();
    for _ in 0..10_000 {
        product = product.compose(&G::random(&mut rng));
    }
    let error = product.representation_error();
    let tol = eps_tol::<G>(cfg, 1e-12 / f64::EPSILON);
    ensure("max |R^T R - I| of the product", error, tol)
        .map_err(|e| failure::<G>(law, e.to_string()))
}
