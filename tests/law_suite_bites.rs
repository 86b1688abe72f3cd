//! The law suite fails on wrong formulas: a user's group that wraps SO(3) with one formula
//! changed at a time. Each wrong group must fail, naming the law that catches it; the correct
//! wrapper must pass (so that the failures come from the change, not from the wrapper).
//!
//! The last case is why the suite keeps central differences as an option: Jacobians that are
//! wrong but consistent with each other (`J_r (I + 0.1 [phi]x^2)`, with its exact inverse,
//! and the left Jacobian `J_l(tau) = J_r(-tau)` that follows) satisfy every algebraic law,
//! `J_l = Ad(exp tau) J_r` included, and only a derivative check catches them. (Swapping
//! `J_r` and `J_l` does not get that far: `J_l = Ad(exp tau) J_r` catches it.)

use proptest::strategy::{BoxedStrategy, Strategy};
use screwkin::backend::Nalgebra;
use screwkin::lie::{LieGroup, Mat3, SO3Tangent, TangentVector, SO3};
use screwkin::testing::{check_laws, LawConfig, TestableGroup};

type R = SO3<Nalgebra<f64>>;
type V = nalgebra::Vector3<f64>;

/// Which formula of the wrapper is wrong.
trait Fault: Clone + std::fmt::Debug + Send + Sync + 'static {
    const NAME: &'static str;
    /// `log` with the sign of the rotation vector flipped.
    const NEGATED_LOG: bool = false;
    /// `adjoint` transposed (`R^T` instead of `R`).
    const TRANSPOSED_ADJOINT: bool = false;
    /// `J_r` and `J_l` (and their inverses) swapped.
    const SWAPPED_JACOBIANS: bool = false;
    /// `J_r` times the even factor `I + 0.1 [phi]x^2`, its inverse the exact inverse.
    const RESCALED_JACOBIANS: bool = false;
}

#[derive(Clone, Debug)]
struct Correct;
impl Fault for Correct {
    const NAME: &'static str = "correct wrapper";
}
#[derive(Clone, Debug)]
struct NegatedLog;
impl Fault for NegatedLog {
    const NAME: &'static str = "negated log";
    const NEGATED_LOG: bool = true;
}
#[derive(Clone, Debug)]
struct TransposedAdjoint;
impl Fault for TransposedAdjoint {
    const NAME: &'static str = "transposed adjoint";
    const TRANSPOSED_ADJOINT: bool = true;
}
#[derive(Clone, Debug)]
struct SwappedJacobians;
impl Fault for SwappedJacobians {
    const NAME: &'static str = "swapped Jacobians";
    const SWAPPED_JACOBIANS: bool = true;
}

#[derive(Clone, Debug)]
struct RescaledJacobians;
impl Fault for RescaledJacobians {
    const NAME: &'static str = "rescaled Jacobians";
    const RESCALED_JACOBIANS: bool = true;
}

/// `I + 0.1 [phi]x^2`: even in `phi`, and commuting with every polynomial in `[phi]x`.
fn even_factor(tau: &SO3Tangent<Nalgebra<f64>>) -> nalgebra::Matrix3<f64> {
    let k = R::hat(tau).0;
    nalgebra::Matrix3::identity() + k * k * 0.1
}

#[derive(Clone, Debug)]
struct Wrapped<F: Fault>(R, std::marker::PhantomData<F>);

fn wrap<F: Fault>(r: R) -> Wrapped<F> {
    Wrapped(r, std::marker::PhantomData)
}

impl<F: Fault> LieGroup for Wrapped<F> {
    type Scalar = f64;
    type Tangent = SO3Tangent<Nalgebra<f64>>;
    type Jacobian = Mat3<Nalgebra<f64>>;
    type Matrix = Mat3<Nalgebra<f64>>;
    type Point = V;
    const NAME: &'static str = F::NAME;

    fn identity() -> Self {
        wrap(R::identity())
    }
    fn compose(&self, o: &Self) -> Self {
        wrap(self.0.compose(&o.0))
    }
    fn inverse(&self) -> Self {
        wrap(self.0.inverse())
    }
    fn act(&self, p: &V) -> V {
        self.0.act(p)
    }
    fn exp(tau: &Self::Tangent) -> Self {
        wrap(<R as LieGroup>::exp(tau))
    }
    fn log(&self) -> Self::Tangent {
        let l = <R as LieGroup>::log(&self.0);
        if F::NEGATED_LOG {
            l.scale(-1.0)
        } else {
            l
        }
    }
    fn hat(tau: &Self::Tangent) -> Self::Matrix {
        R::hat(tau)
    }
    fn vee(m: &Self::Matrix) -> Self::Tangent {
        R::vee(m)
    }
    fn to_matrix(&self) -> Self::Matrix {
        self.0.to_matrix()
    }
    fn adjoint(&self) -> Self::Jacobian {
        if F::TRANSPOSED_ADJOINT {
            self.0.inverse().adjoint()
        } else {
            self.0.adjoint()
        }
    }
    fn small_adjoint(tau: &Self::Tangent) -> Self::Jacobian {
        R::small_adjoint(tau)
    }
    fn right_jacobian(tau: &Self::Tangent) -> Self::Jacobian {
        if F::SWAPPED_JACOBIANS {
            <R as LieGroup>::left_jacobian(tau)
        } else if F::RESCALED_JACOBIANS {
            Mat3(<R as LieGroup>::right_jacobian(tau).0 * even_factor(tau))
        } else {
            <R as LieGroup>::right_jacobian(tau)
        }
    }
    fn right_jacobian_inverse(tau: &Self::Tangent) -> Self::Jacobian {
        if F::SWAPPED_JACOBIANS {
            <R as LieGroup>::left_jacobian_inverse(tau)
        } else if F::RESCALED_JACOBIANS {
            let inverse = even_factor(tau)
                .try_inverse()
                .expect("I + 0.1 K^2 is invertible");
            Mat3(inverse * <R as LieGroup>::right_jacobian_inverse(tau).0)
        } else {
            <R as LieGroup>::right_jacobian_inverse(tau)
        }
    }
}

impl<F: Fault> screwkin::lie::RandomGroup for Wrapped<F> {
    fn random<G: rand::Rng + ?Sized>(rng: &mut G) -> Self {
        wrap(<R as screwkin::lie::RandomGroup>::random(rng))
    }
}

impl<F: Fault> TestableGroup for Wrapped<F> {
    fn element_strategy() -> BoxedStrategy<Self> {
        R::element_strategy().prop_map(wrap).boxed()
    }
    fn tangent_strategy(max_angle: f64) -> BoxedStrategy<Self::Tangent> {
        R::tangent_strategy(max_angle)
    }
    fn tangent_at_angle(angle: f64, direction: [f64; 3], extra: [f64; 3]) -> Self::Tangent {
        R::tangent_at_angle(angle, direction, extra)
    }
    fn branch_thresholds() -> Vec<f64> {
        R::branch_thresholds()
    }
    fn representation_error(&self) -> f64 {
        self.0.representation_error()
    }
    fn point_coords(p: &V) -> [f64; 3] {
        R::point_coords(p)
    }
    fn point_from(c: [f64; 3]) -> V {
        R::point_from(c)
    }
}

fn config(central_differences: bool) -> LawConfig {
    LawConfig {
        cases: 32,
        central_differences,
        ..LawConfig::default()
    }
}

#[test]
fn the_correct_wrapper_passes_every_law_including_central_differences() {
    check_laws::<Wrapped<Correct>>(&config(true)).unwrap();
}

#[test]
fn a_negated_log_fails() {
    let f = check_laws::<Wrapped<NegatedLog>>(&config(false)).unwrap_err();
    assert_eq!(f.law, "exp_of_log", "{f}");
}

#[test]
fn a_transposed_adjoint_fails() {
    let f = check_laws::<Wrapped<TransposedAdjoint>>(&config(false)).unwrap_err();
    assert_eq!(f.law, "adjoint_is_conjugation", "{f}");
}

#[test]
fn swapped_jacobians_fail_the_adjoint_relation() {
    let f = check_laws::<Wrapped<SwappedJacobians>>(&config(false)).unwrap_err();
    assert_eq!(f.law, "left_jacobian_is_right_jacobian_of_negative", "{f}");
}

#[test]
fn rescaled_jacobians_pass_the_algebra_and_fail_the_derivative_check() {
    // Consistent with each other, the rescaled Jacobians satisfy every algebraic law...
    check_laws::<Wrapped<RescaledJacobians>>(&config(false)).unwrap();
    // ...and only the derivative check catches them.
    let f = check_laws::<Wrapped<RescaledJacobians>>(&config(true)).unwrap_err();
    assert_eq!(f.law, "right_jacobian_by_central_differences", "{f}");
}
