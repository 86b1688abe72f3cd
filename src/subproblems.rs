//! The Paden-Kahan subproblems: closed-form inverse kinematics of one or two rotations,
//! written once on the backend trait.
//!
//! - [`pk1`]: the angle of a rotation about one axis that takes `p` to `k`,
//!   `exp(xi^ theta) p = k` (thesis eqs. \[10\], \[11\]; Murray, Li & Sastry 1994, Sec. 3.2.2,
//!   subproblem 1).
//! - [`pk2`]: the angles of two successive rotations about intersecting axes,
//!   `exp(xi1^ theta1) exp(xi2^ theta2) p = k` (subproblem 2).
//! - [`pk3`]: the angles of a rotation that brings `p` to the distance `delta` from `k`,
//!   `|exp(xi^ theta) p - k| = delta` (subproblem 3).
//!
//! Each returns its solutions together with whether they are exact or least squares (in the
//! manner of IK-Geo), and names its degenerate cases. When no exact solution exists the
//! least-squares answer is the one that brings `p` as close as possible to `k` (PK1, PK2) or
//! the distance as close as possible to `delta` (PK3) — the thesis's "closest reachable
//! point" (4.1.2). Angles are in radians, in `(-pi, pi]`.
//!
//! "Exact" is decided with the tolerance [`TOLERANCE_EPS`] `eps` times the size of the
//! problem (`1 + |u| + |v|`), about `4e-12` cm for the Robonova leg in `f64`.

use crate::backend::{Backend, Field, FieldBackend, Real};
use crate::error::{Error, Result};
use crate::twist::Twist;
use crate::validate::{check_lengths_within, default_tolerance, unit_axis, SUBPROBLEM_MAX_LENGTH};

/// Checks a point handed to a subproblem: finite, within [`SUBPROBLEM_MAX_LENGTH`].
fn check_point<B: Backend>(what: &'static str, p: &B::Vec3) -> Result<()> {
    check_lengths_within(what, &B::to_array3(p), SUBPROBLEM_MAX_LENGTH)
}
use num_traits::{Float, FloatConst, One, Zero};

/// The exactness tolerance of the subproblems, in machine epsilons relative to the size of
/// the problem.
pub const TOLERANCE_EPS: f64 = 1000.0;

/// A rotation axis: a unit direction `w` through a point `r`.
#[derive(Clone, Debug, PartialEq)]
pub struct RotationAxis<B: FieldBackend> {
    /// The unit direction.
    pub w: B::Vec3,
    /// A point on the axis.
    pub r: B::Vec3,
}

impl<B: Backend> RotationAxis<B> {
    /// The axis with unit direction `w` through `r` (checked: finite, `w` of unit length
    /// within the default tolerance; it is re-normalised).
    pub fn new(w: [B::Scalar; 3], r: [B::Scalar; 3]) -> Result<Self> {
        let w = unit_axis::<B>("the rotation axis", w, default_tolerance())?;
        check_lengths_within("the point on the rotation axis", &r, SUBPROBLEM_MAX_LENGTH)?;
        Ok(RotationAxis {
            w,
            r: B::vec3(r[0], r[1], r[2]),
        })
    }

    /// The axis of a revolute twist `(v, w)`, `|w| = 1`: the point `r = w x v` is the point
    /// of the axis nearest the origin (the inverse of thesis eq. \[15\]).
    pub fn from_twist(xi: &Twist<B>) -> Result<Self> {
        let w = B::to_array3(&xi.w);
        if B::norm(&xi.w) == B::Scalar::zero() {
            return Err(Error::NotRevolute);
        }
        let w = unit_axis::<B>("the twist's rotation axis", w, default_tolerance())?;
        check_lengths_within("the twist", &B::to_array3(&xi.v), SUBPROBLEM_MAX_LENGTH)?;
        let r = B::cross(&w, &xi.v);
        Ok(RotationAxis { w, r })
    }
}

/// Up to two solutions, without allocation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Solutions<S> {
    items: [S; 2],
    len: usize,
}

impl<S: Copy> Solutions<S> {
    pub(crate) fn one(a: S) -> Self {
        Solutions {
            items: [a, a],
            len: 1,
        }
    }
    pub(crate) fn two(a: S, b: S) -> Self {
        Solutions {
            items: [a, b],
            len: 2,
        }
    }
    /// The solutions.
    pub fn as_slice(&self) -> &[S] {
        &self.items[..self.len]
    }
    /// How many (1 or 2).
    pub fn len(&self) -> usize {
        self.len
    }
    /// Always false: every subproblem returns at least one (possibly least-squares) answer.
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }
    /// The first solution.
    pub fn first(&self) -> S {
        self.items[0]
    }
}

/// The degenerate cases of PK1 and PK3.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum RotationCase {
    /// `p` and `k` both off the axis: one definite angle.
    Regular,
    /// `p` lies on the axis (`u' = 0`): no rotation moves it, every angle is a solution
    /// (exact if `p = k`); `0` is returned.
    PointOnAxis,
    /// `k` projects onto the axis (`v' = 0`) but `p` does not: every angle leaves `p` at the
    /// same distance from `k`; `0` is returned, least squares unless that distance is the
    /// one asked for (PK3).
    TargetOnAxis,
}

/// The solution of [`pk1`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Pk1<T> {
    /// The angle, in `(-pi, pi]`.
    pub theta: T,
    /// `false`: `exp(xi^ theta) p = k` holds (to the tolerance). `true`: no angle reaches
    /// `k`, and `theta` brings `p` as close to it as possible.
    pub is_least_squares: bool,
    /// Which case the geometry is.
    pub case: RotationCase,
    /// `|u'| - |v'|`: the difference of the distances of `p` and `k` from the axis (zero when
    /// `k` is reachable).
    pub radius_gap: T,
    /// `w . (k - p)`: the difference of their components along the axis (zero when `k` is
    /// reachable).
    pub axial_gap: T,
}

fn tolerance<T: Real>(size: T) -> T {
    T::lit(TOLERANCE_EPS) * T::EPSILON * (T::one() + size)
}

/// `x - w (w . x)`: the projection of `x` onto the plane normal to the unit `w`.
fn project<B: FieldBackend>(w: &B::Vec3, x: &B::Vec3) -> B::Vec3 {
    B::sub3(x, &B::scale3(w, B::dot(w, x)))
}

/// The signed angle about the unit `w` from `a` to `b`, both normal to `w`:
/// `atan2(w . (a x b), a . b)` (thesis eq. \[11\]), in `(-pi, pi]`: atan2 gives `-pi` for a
/// negative (or `-0`) sine that rounds to nothing beside `c < 0`, the same angle as `pi`.
fn signed_angle<B: Backend>(w: &B::Vec3, a: &B::Vec3, b: &B::Vec3) -> B::Scalar {
    let (s, c) = atan2_arguments::<B>(w, a, b);
    wrap_minus_pi(s.atan2(c))
}

/// An angle from `atan2` in `[-pi, pi]` into `(-pi, pi]`: `-pi` (a negative or `-0` sine
/// beside a negative cosine) is the same angle as `pi`.
#[inline(always)]
fn wrap_minus_pi<T: Real>(theta: T) -> T {
    if theta == -T::PI() {
        T::PI()
    } else {
        theta
    }
}

fn atan2_arguments<B: FieldBackend>(
    w: &B::Vec3,
    a: &B::Vec3,
    b: &B::Vec3,
) -> (B::Scalar, B::Scalar) {
    (B::dot(w, &B::cross(a, b)), B::dot(a, b))
}

/// The two arguments `(S, C) = (w . (u' x v'), u' . v')` of PK1's `atan2` (thesis eq.
/// \[11\]), polynomials in the inputs: `pk1`'s angle is `atan2(S, C)`, and
/// `C^2 + S^2 = |u'|^2 |v'|^2` (proofs/lemmas/pk1.md). Exact on exact scalars.
pub fn pk1_atan2_arguments<B: FieldBackend>(
    axis: &RotationAxis<B>,
    p: &B::Vec3,
    k: &B::Vec3,
) -> (B::Scalar, B::Scalar) {
    let (u, v) = (B::sub3(p, &axis.r), B::sub3(k, &axis.r));
    let (up, vp) = (project::<B>(&axis.w, &u), project::<B>(&axis.w, &v));
    atan2_arguments::<B>(&axis.w, &up, &vp)
}

/// Paden-Kahan subproblem 1: the angle `theta` of the rotation about `axis` with
/// `exp(xi^ theta) p = k` (thesis eqs. \[10\], \[11\]; Murray, Li & Sastry 1994, Sec. 3.2.2).
///
/// With `u = p - r`, `v = k - r` and their projections `u'`, `v'` onto the plane normal to
/// `w`, `theta = atan2(w . (u' x v'), u' . v')`. The thesis prints `w^T (u x v')`; with `u`
/// unprojected the value is the same, since `w . (w x v') = 0`.
///
/// Returns an error for a non-finite point. Every geometry has an answer: see
/// [`Pk1::is_least_squares`] and [`RotationCase`].
///
/// ```
/// use screwkin::backend::{FieldBackend, Nalgebra};
/// use screwkin::subproblems::{pk1, RotationAxis};
/// type B = Nalgebra<f64>;
/// // The Robonova hip roll (axis y through (2.5, 0, 0)) swings the foot (2.5, 0, -19) to
/// // (-16.5, 0, 0) by +90 deg.
/// let hip = RotationAxis::<B>::new([0.0, 1.0, 0.0], [2.5, 0.0, 0.0]).unwrap();
/// let s = pk1(&hip, &B::vec3(2.5, 0.0, -19.0), &B::vec3(-16.5, 0.0, 0.0)).unwrap();
/// assert!((s.theta.to_degrees() - 90.0).abs() < 1e-12 && !s.is_least_squares);
/// ```
///
/// Always inlined: called out of line, its result passed through memory, and reading it
/// back right after the call stalled (fields stored one by one, then loaded 16 bytes at a
/// time); inlined, PK1 and the thesis's walk are faster (`benches/lie_groups.rs`,
/// `thesis_timings`).
#[inline(always)]
pub fn pk1<B: Backend>(axis: &RotationAxis<B>, p: &B::Vec3, k: &B::Vec3) -> Result<Pk1<B::Scalar>> {
    check_point::<B>("the point p", p)?;
    check_point::<B>("the target point k", k)?;
    let (u, v) = (B::sub3(p, &axis.r), B::sub3(k, &axis.r));
    let (up, vp) = (project::<B>(&axis.w, &u), project::<B>(&axis.w, &v));
    let (nu, nv) = (B::norm(&up), B::norm(&vp));
    let tol = tolerance(B::norm(&u) + B::norm(&v));
    let radius_gap = nu - nv;
    let axial_gap = B::dot(&axis.w, &B::sub3(&v, &u));
    let off = radius_gap.abs() > tol || axial_gap.abs() > tol;
    let zero = B::Scalar::zero();
    let (theta, case) = if nu <= tol {
        (zero, RotationCase::PointOnAxis)
    } else if nv <= tol {
        (zero, RotationCase::TargetOnAxis)
    } else {
        (signed_angle::<B>(&axis.w, &up, &vp), RotationCase::Regular)
    };
    Ok(Pk1 {
        theta,
        is_least_squares: off,
        case,
        radius_gap,
        axial_gap,
    })
}

/// The degenerate cases of PK2.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum Pk2Case {
    /// Two solutions (the circles of `p` about the second axis and of `k` about the first
    /// cross twice).
    TwoSolutions,
    /// One solution: the circles touch (or, least squares, do not meet).
    OneSolution,
    /// `p` is the intersection point of the axes: no rotation moves it, every pair of angles
    /// is a solution (exact if `k` is there too); `(0, 0)` is returned.
    PointAtIntersection,
    /// `k` is the intersection point but `p` is not: every pair of angles leaves `p` at the
    /// same distance; `(0, 0)` is returned, least squares.
    TargetAtIntersection,
}

/// The solution of [`pk2`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Pk2<T> {
    /// The pairs `(theta1, theta2)`.
    pub solutions: Solutions<(T, T)>,
    /// `true`: no pair reaches `k`; the one returned brings `p` as close to it as possible.
    pub is_least_squares: bool,
    /// Which case the geometry is.
    pub case: Pk2Case,
}

/// The intersection point of two axes, or why there is none (parallel axes, or axes that
/// pass farther apart than the subproblems' tolerance).
pub fn intersection<B: Backend>(a: &RotationAxis<B>, b: &RotationAxis<B>) -> Result<B::Vec3> {
    let n = B::cross(&a.w, &b.w);
    let s2 = B::dot(&n, &n);
    let d = B::sub3(&b.r, &a.r);
    let size = B::norm(&a.r) + B::norm(&b.r);
    // The tests on the squares: |w1 x w2| <= limit as |w1 x w2|^2 <= limit^2, and the
    // distance |d . n| / |n| > tol as (d . n)^2 > tol^2 |n|^2, so that no square root or
    // division stands before the answer (they differ from the tests on the roots only where
    // a rounding decides, at the tolerances themselves); the roots are taken for the errors.
    let limit = B::Scalar::lit(TOLERANCE_EPS) * B::Scalar::EPSILON;
    if s2 <= limit * limit {
        return Err(Error::ParallelAxes {
            sine: s2.sqrt().to_f64_lossless(),
        });
    }
    let dn = B::dot(&d, &n);
    let tol = tolerance(size);
    if dn * dn > tol * tol * s2 {
        return Err(Error::AxesDoNotIntersect {
            distance: (dn / s2.sqrt()).abs().to_f64_lossless(),
        });
    }
    let t = B::dot(&B::cross(&d, &b.w), &n) / s2;
    Ok(B::add3(&a.r, &B::scale3(&a.w, t)))
}

/// Paden-Kahan subproblem 2: the angles of two rotations about intersecting axes with
/// `exp(xi1^ theta1) exp(xi2^ theta2) p = k` (Murray, Li & Sastry 1994, Sec. 3.2.2).
///
/// With the intersection `r`, `u = p - r`, `v = k - r`, the intermediate point
/// `c = r + z`, `z = alpha w1 + beta w2 + gamma (w1 x w2)`, lies on the circle of `p` about
/// `w2` and the circle of `k` about `w1`:
/// `alpha = ((w1.w2) w2.u - w1.v) / ((w1.w2)^2 - 1)`,
/// `beta = ((w1.w2) w1.v - w2.u) / ((w1.w2)^2 - 1)`,
/// `gamma^2 = (|u|^2 - alpha^2 - beta^2 - 2 alpha beta w1.w2) / |w1 x w2|^2`;
/// then `theta2 = PK1(w2, p -> c)` and `theta1 = PK1(w1, c -> k)`, whose `atan2` arguments
/// are formed from four dot products of `u` and `v` with `w1`, `w2` and `w1 x w2`, shared by
/// the two solutions (`proofs/lemmas/pk2.md`, part 2).
///
/// Least squares, when `|u| != |v|` or the circles do not meet: the problem is solved for the
/// directions `u/|u|`, `v/|v|` (the distance `|exp exp p - k|` depends only on the angle
/// between them), and when the circles do not meet, `c` is the point of the circle of `p`
/// nearest the circle of `k`, both taken on the great circle through `w1` and `w2`.
///
/// Errors: a non-finite point, parallel axes, axes that do not intersect.
///
/// ```
/// use screwkin::prelude::*;
/// use screwkin::subproblems::{pk2, RotationAxis};
/// type B = NalgebraF64;
/// // Axes z then x through the origin; p on the y axis goes to k by both solutions.
/// let (z, x) = ([0.0, 0.0, 1.0], [1.0, 0.0, 0.0]);
/// let (a1, a2) = (RotationAxis::<B>::new(z, [0.0; 3]).unwrap(), RotationAxis::<B>::new(x, [0.0; 3]).unwrap());
/// let p = B::vec3(0.0, 1.0, 0.0);
/// let k = B::vec3(-0.5, 0.5, 0.5f64.sqrt());
/// let s = pk2(&a1, &a2, &p, &k).unwrap();
/// assert!(!s.is_least_squares && s.solutions.len() == 2);
/// for &(t1, t2) in s.solutions.as_slice() {
///     let r = |a: [f64; 3], t| SO3F64::from_axis_angle(a, t).unwrap();
///     let moved = r(z, t1).act(&r(x, t2).act(&p));
///     assert!((moved - k).norm() < 1e-12);
/// }
/// ```
pub fn pk2<B: Backend>(
    axis1: &RotationAxis<B>,
    axis2: &RotationAxis<B>,
    p: &B::Vec3,
    k: &B::Vec3,
) -> Result<Pk2<B::Scalar>> {
    check_point::<B>("the point p", p)?;
    check_point::<B>("the target point k", k)?;
    let r = intersection(axis1, axis2)?;
    let (u, v) = (B::sub3(p, &r), B::sub3(k, &r));
    let (nu, nv) = (B::norm(&u), B::norm(&v));
    let tol = tolerance(nu + nv);
    let zero = B::Scalar::zero();
    if nu <= tol {
        return Ok(Pk2 {
            solutions: Solutions::one((zero, zero)),
            is_least_squares: nv > tol,
            case: Pk2Case::PointAtIntersection,
        });
    }
    if nv <= tol {
        return Ok(Pk2 {
            solutions: Solutions::one((zero, zero)),
            is_least_squares: true,
            case: Pk2Case::TargetAtIntersection,
        });
    }
    let (w1, w2) = (&axis1.w, &axis2.w);
    if (nu - nv).abs() > tol {
        return Ok(pk2_of_directions::<B>(w1, w2, &u, &v, nu, nv, true));
    }
    // z's own form only where |u|^2 and |v|^2 agree to rounding (see SAME_RADIUS_EPS), and
    // only on plain floats: on dual numbers the two forms' derivatives differ along a change
    // of |v| (the directions' is the least-squares answer's, which |v| does not move).
    let uu = B::dot(&u, &u);
    if !B::Scalar::IS_PLAIN
        || (uu - B::dot(&v, &v)).abs() > B::Scalar::lit(SAME_RADIUS_EPS) * B::Scalar::EPSILON * uu
    {
        return Ok(pk2_of_directions::<B>(w1, w2, &u, &v, nu, nv, false));
    }
    Ok(pk2_on_circles::<B>(w1, w2, &u, &v, nu, nv, false, false))
}

/// [`pk2`] takes the form of `z` itself (no normalisation) only where `||u|^2 - |v|^2|` is
/// within `SAME_RADIUS_EPS eps |u|^2`, radii equal to rounding. There the two forms' `gamma^2`
/// differ by about `2 (|v| / |u| - 1) |u|^2` (in the simplest geometry), at most about
/// `SAME_RADIUS_EPS eps |u|^2`, under 1% of the
/// touch tolerance `TOLERANCE_EPS eps (1 + 1) |u|^2`. Beyond it, though still within the
/// radius tolerance (whose floor, `TOLERANCE_EPS eps`, is absolute), the difference grew
/// to many touch tolerances at small `|u|`: the directions' form is used there, as it was
/// for every input before.
const SAME_RADIUS_EPS: f64 = 16.0;

/// [`pk2`] where `|u|` and `|v|` differ by more than rounding: solved for the directions
/// (least squares when `radius_mismatch`, `|u| != |v|` beyond the tolerance). Out of line and
/// cold, so that the branch to it is a branch: computed in line, the choice between the two
/// forms became a select whose operands waited for the points' norms, and PK2 was slower.
#[cold]
#[inline(never)]
fn pk2_of_directions<B: Backend>(
    w1: &B::Vec3,
    w2: &B::Vec3,
    u: &B::Vec3,
    v: &B::Vec3,
    nu: B::Scalar,
    nv: B::Scalar,
    radius_mismatch: bool,
) -> Pk2<B::Scalar> {
    pk2_on_circles::<B>(w1, w2, u, v, nu, nv, true, radius_mismatch)
}

/// [`pk2`]'s solution from the axes `w1`, `w2` through the origin and the points `u`, `v`
/// (relative to the axes' intersection) with norms `nu`, `nv` (both above the tolerance);
/// `directions`: solve for `u / |u|` and `v / |v|` (where `|u|` and `|v|` differ by more than
/// rounding); `radius_mismatch`: `|u| != |v|` beyond the tolerance, every answer least
/// squares.
#[allow(clippy::too_many_arguments)]
#[inline(always)]
fn pk2_on_circles<B: Backend>(
    w1: &B::Vec3,
    w2: &B::Vec3,
    u: &B::Vec3,
    v: &B::Vec3,
    nu: B::Scalar,
    nv: B::Scalar,
    directions: bool,
    radius_mismatch: bool,
) -> Pk2<B::Scalar> {
    let (zero, one) = (B::Scalar::zero(), B::Scalar::one());
    let a = B::dot(w1, w2);
    let n = B::cross(w1, w2);
    let s2 = B::dot(&n, &n);
    // (w1.w2)^2 - 1 = -|w1 x w2|^2 for unit axes (Lagrange's identity): the cross product's
    // square is the accurate one near parallel axes, and one reciprocal serves the three
    // quotients.
    let inv_s2 = one / s2;
    let (u1, u2) = (B::dot(w1, u), B::dot(w2, u));
    let (v1, v2) = (B::dot(w1, v), B::dot(w2, v));
    // (alpha, beta, gamma) up to a common positive factor, which changes no angle. Where
    // |u| = |v| to rounding (SAME_RADIUS_EPS), those of z itself (w1.z = w1.v, w2.z = w2.u,
    // |z|^2 = |u|^2), so that no square root or division of the points' norms stands before
    // the angles (its latency did, in the profile); otherwise those of the directions
    // (w1.v / |v|, w2.u / |u|, |z| = 1). The circles touch where gamma^2 is within
    // TOLERANCE_EPS eps (1 + 1) |z|^2 of 0.
    let (h1, h2, z_sq) = if directions {
        (v1 * (one / nv), u2 * (one / nu), one)
    } else {
        (v1, u2, B::dot(u, u))
    };
    let alpha = (h1 - a * h2) * inv_s2;
    let beta = (h2 - a * h1) * inv_s2;
    let gamma_sq =
        (z_sq - alpha * alpha - beta * beta - B::Scalar::lit(2.0) * alpha * beta * a) * inv_s2;
    let gamma_sq_tol = tolerance::<B::Scalar>(one) * z_sq;
    // The angles of c = alpha w1 + beta w2 + g (w1 x w2), g = +-sqrt(gamma^2), from four dot
    // products (proofs/lemmas/pk2.md, part 2): PK1's arguments for theta2 (u to c about w2)
    // are (alpha y2 - g x2, alpha x2 + g y2) and for theta1 (c to v about w1)
    // (beta y1 - g x1, beta x1 + g y1), with x2 = w1.u - (w1.w2) w2.u, y2 = (w1 x w2).u,
    // x1 = w2.v - (w1.w2) w1.v, y1 = (w1 x w2).v. An angle between two vectors does not
    // depend on their lengths, so u and v are not normalised (both arguments scale alike).
    let (x2, y2) = (u1 - a * u2, B::dot(&n, u));
    let (x1, y1) = (v2 - a * v1, B::dot(&n, v));
    let angles = |g: B::Scalar| {
        let t2 = wrap_minus_pi((alpha * y2 - g * x2).atan2(alpha * x2 + g * y2));
        let t1 = wrap_minus_pi((beta * y1 - g * x1).atan2(beta * x1 + g * y1));
        (t1, t2)
    };
    if gamma_sq > gamma_sq_tol {
        let g = gamma_sq.sqrt();
        return Pk2 {
            solutions: Solutions::two(angles(g), angles(-g)),
            is_least_squares: radius_mismatch,
            case: Pk2Case::TwoSolutions,
        };
    }
    if gamma_sq >= -gamma_sq_tol {
        return Pk2 {
            solutions: Solutions::one(angles(zero)),
            is_least_squares: radius_mismatch,
            case: Pk2Case::OneSolution,
        };
    }
    let (up2, vp1) = (project::<B>(w2, u), project::<B>(w1, v));
    // The directions' cosines about the axes (h1, h2 above where |u| != |v|).
    let (h1, h2) = (v1 * (one / nv), u2 * (one / nu));
    // The circles do not meet: work on the great circle through w1 and w2, parametrised
    // x(phi) = cos(phi) w1 + sin(phi) e2 with e2 = (w2 - a w1) / |w1 x w2|.
    let sin12 = s2.sqrt();
    let e2 = B::scale3(&B::sub3(w2, &B::scale3(w1, a)), one / sin12);
    let psi = sin12.atan2(a);
    let rho1 = h1.max(-one).min(one).acos();
    let rho2 = h2.max(-one).min(one).acos();
    let wrap = |x: B::Scalar| {
        let tau = B::Scalar::TAU();
        let y = x - tau * (x / tau).round();
        y.abs()
    };
    let mut best = (B::Scalar::infinity(), zero, zero);
    for phi1 in [rho1, -rho1] {
        for phi2 in [psi + rho2, psi - rho2] {
            let d = wrap(phi1 - phi2);
            if d < best.0 {
                best = (d, phi1, phi2);
            }
        }
    }
    let x = |phi: B::Scalar| B::add3(&B::scale3(w1, phi.cos()), &B::scale3(&e2, phi.sin()));
    let (c1, c2) = (x(best.1), x(best.2));
    let t2 = signed_angle::<B>(w2, &up2, &project::<B>(w2, &c2));
    let t1 = signed_angle::<B>(w1, &project::<B>(w1, &c1), &vp1);
    Pk2 {
        solutions: Solutions::one((t1, t2)),
        is_least_squares: true,
        case: Pk2Case::OneSolution,
    }
}

/// `x` wrapped into `(-pi, pi]` by one turn at most, for `x` in `[-2 pi, 2 pi]`: [`pk3`]'s
/// angles, `theta0` in `(-pi, pi]` ([`signed_angle`]) plus `pi`, or plus or minus `phi` in
/// `[0, pi]` (`acos`); with the scalar's constants `pi + pi` is `2 pi` exactly, so the rounded
/// sums stay in the interval. There it gives, to the bit, what `pk3` computed before,
/// `y = x - 2 pi floor((x + pi) / (2 pi))`, then `y + 2 pi` where `y <= -pi` (this module's
/// tests compare the two on f64 and f32): the floor is -1, 0 or 1; the difference with `2 pi`
/// on either branch here is exact (Sterbenz's lemma); and where the quotient rounds to 1 with
/// `x` not above `pi` (at `pi`, and at the float just below it) the old formula's last step
/// gave `x` back. On a dual number the derivative is `x`'s in both (the floor is a constant),
/// but for the sign of a zero derivative at those two points. The floor is a libm call on
/// baseline x86-64, which PK3 no longer makes.
fn wrap_by_one_turn<T: Real>(x: T) -> T {
    let (pi, tau) = (T::PI(), T::TAU());
    if x > pi {
        x - tau
    } else if x <= -pi {
        x + tau
    } else {
        x
    }
}

/// The solution of [`pk3`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Pk3<T> {
    /// The angles (one or two), in `(-pi, pi]`.
    pub solutions: Solutions<T>,
    /// `true`: no angle gives the distance `delta`; the one returned gives the distance
    /// closest to it.
    pub is_least_squares: bool,
    /// Which case the geometry is.
    pub case: RotationCase,
}

/// Paden-Kahan subproblem 3: the angles of the rotation about `axis` that bring `p` to the
/// distance `delta` from `k`, `|exp(xi^ theta) p - k| = delta` (Murray, Li & Sastry 1994,
/// Sec. 3.2.2).
///
/// With `u'`, `v'` as in [`pk1`] and `delta'^2 = delta^2 - (w . (p - k))^2`:
/// `theta = theta0 ± acos((|u'|^2 + |v'|^2 - delta'^2) / (2 |u'| |v'|))`,
/// `theta0 = atan2(w . (u' x v'), u' . v')`. When the cosine falls outside `[-1, 1]` (or
/// `delta'^2 < 0`) the answer is least squares: `theta0` (the nearest approach) or
/// `theta0 + pi` (the farthest), whichever distance is closer to `delta`.
///
/// Errors: a non-finite point, a negative or non-finite `delta`.
///
/// ```
/// use screwkin::prelude::*;
/// use screwkin::subproblems::{pk3, RotationAxis};
/// type B = NalgebraF64;
/// // A knee about x through the origin swings the foot (0, 0, -1) to 1.2 from the hip at
/// // (0, 0, 1): two angles, forward and backward.
/// let knee = RotationAxis::<B>::new([1.0, 0.0, 0.0], [0.0; 3]).unwrap();
/// let (foot, hip) = (B::vec3(0.0, 0.0, -1.0), B::vec3(0.0, 0.0, 1.0));
/// let s = pk3(&knee, &foot, &hip, 1.2).unwrap();
/// assert!(!s.is_least_squares && s.solutions.len() == 2);
/// for &t in s.solutions.as_slice() {
///     let moved = SO3F64::from_axis_angle([1.0, 0.0, 0.0], t).unwrap().act(&foot);
///     assert!(((moved - hip).norm() - 1.2).abs() < 1e-12);
/// }
/// // Beyond reach (2.5 > 2): the least-squares answer, the foot as far as it goes.
/// assert!(pk3(&knee, &foot, &hip, 2.5).unwrap().is_least_squares);
/// ```
pub fn pk3<B: Backend>(
    axis: &RotationAxis<B>,
    p: &B::Vec3,
    k: &B::Vec3,
    delta: B::Scalar,
) -> Result<Pk3<B::Scalar>> {
    check_point::<B>("the point p", p)?;
    check_point::<B>("the point k", k)?;
    check_lengths_within("the distance delta", &[delta], SUBPROBLEM_MAX_LENGTH)?;
    if delta < B::Scalar::zero() {
        return Err(Error::OutOfRange {
            what: "the distance delta",
            value: delta.to_f64_lossless(),
            valid: "zero or positive",
        });
    }
    let (u, v) = (B::sub3(p, &axis.r), B::sub3(k, &axis.r));
    let (up, vp) = (project::<B>(&axis.w, &u), project::<B>(&axis.w, &v));
    let (nu, nv) = (B::norm(&up), B::norm(&vp));
    let axial = B::dot(&axis.w, &B::sub3(&u, &v));
    let size = B::norm(&u) + B::norm(&v) + delta;
    let tol = tolerance(size);
    let zero = B::Scalar::zero();
    let two = B::Scalar::lit(2.0);
    if nu <= tol || nv <= tol {
        // Every angle gives the same distance.
        let d = (axial * axial + (nu - nv) * (nu - nv)).sqrt();
        let case = if nu <= tol {
            RotationCase::PointOnAxis
        } else {
            RotationCase::TargetOnAxis
        };
        return Ok(Pk3 {
            solutions: Solutions::one(zero),
            is_least_squares: (d - delta).abs() > tol,
            case,
        });
    }
    let theta0 = signed_angle::<B>(&axis.w, &up, &vp);
    let delta_sq = delta * delta - axial * axial;
    let cos_phi = (nu * nu + nv * nv - delta_sq) / (two * nu * nv);
    let cos_tol = tol * (B::Scalar::one() + size) / (nu * nv).max(B::Scalar::EPSILON);
    if cos_phi > B::Scalar::one() + cos_tol || cos_phi < -B::Scalar::one() - cos_tol {
        // Too close (cos > 1) -> nearest approach theta0; too far (cos < -1) -> farthest.
        let theta = if cos_phi > B::Scalar::one() {
            theta0
        } else {
            wrap_by_one_turn(theta0 + B::Scalar::PI())
        };
        return Ok(Pk3 {
            solutions: Solutions::one(theta),
            is_least_squares: true,
            case: RotationCase::Regular,
        });
    }
    let phi = cos_phi.max(-B::Scalar::one()).min(B::Scalar::one()).acos();
    let solutions = if phi <= cos_tol.sqrt() || (B::Scalar::PI() - phi) <= cos_tol.sqrt() {
        Solutions::one(wrap_by_one_turn(theta0 + phi))
    } else {
        Solutions::two(
            wrap_by_one_turn(theta0 + phi),
            wrap_by_one_turn(theta0 - phi),
        )
    };
    Ok(Pk3 {
        solutions,
        is_least_squares: false,
        case: RotationCase::Regular,
    })
}

#[cfg(test)]
mod tests {
    use super::wrap_by_one_turn;

    /// [`wrap_by_one_turn`] against the formula it replaced in `pk3`, bit for
    /// bit, and inside `(-pi, pi]`: on `-0`, on every float within 64 ulp of the points
    /// where either turns (`-2 pi`, `-pi`, `pi`, `2 pi`) and of 0, and on an even grid over
    /// `[-2 pi, 2 pi]`.
    macro_rules! agrees_with_the_floor_formula {
        ($name:ident, $t:ident) => {
            #[test]
            fn $name() {
                use std::$t::consts::{PI, TAU};
                let by_floor = |x: $t| {
                    let y = x - TAU * ((x + PI) / TAU).floor();
                    if y <= -PI {
                        y + TAU
                    } else {
                        y
                    }
                };
                let mut xs = vec![-0.0];
                for centre in [-TAU, -PI, 0.0, PI, TAU] {
                    xs.push(centre);
                    let (mut up, mut down) = (centre, centre);
                    for _ in 0..64 {
                        (up, down) = (up.next_up(), down.next_down());
                        xs.extend([up, down]);
                    }
                }
                let n = 1_000_000u32;
                xs.extend((0..=n).map(|i| -TAU + 2.0 * TAU * (i as $t) / (n as $t)));
                for x in xs.into_iter().filter(|x| (-TAU..=TAU).contains(x)) {
                    let (ours, floor) = (wrap_by_one_turn(x), by_floor(x));
                    assert_eq!(
                        ours.to_bits(),
                        floor.to_bits(),
                        "x = {x:e}: {ours:e} against {floor:e}"
                    );
                    assert!(-PI < ours && ours <= PI, "x = {x:e}: {ours:e}");
                }
            }
        };
    }

    agrees_with_the_floor_formula!(wrap_by_one_turn_is_the_floor_formula_f64, f64);
    agrees_with_the_floor_formula!(wrap_by_one_turn_is_the_floor_formula_f32, f32);
}
