//! A twist's exponential prepared once per joint ([`TwistExp`]): the parts of eq. \[7\] that
//! do not depend on the angle, computed when a chain is built, so that forward kinematics
//! costs one `sin_cos` and a few products per joint. And the motion of a unit twist from
//! `sin`, `1 - cos` and the angle ([`unit_motion`]), which [`super::Twist::exp`] shares.

use crate::backend::{Backend, Field, FieldBackend};
use crate::lie::coefficients;
use crate::lie::so3::{self, SO3};
use crate::lie::{Twist, SE3};
use num_traits::{Float, One, Zero};

/// `exp(xi^ theta)` for a unit `w` from `sin(theta)`, `1 - cos(theta)` and `theta` (eq.
/// \[7\]): rotation `I + s [w]x + (1 - c) [w]x^2`, translation `(I - R)(w x v) + w w^T v
/// theta`, with `I - R` formed directly and `R = I - (I - R)` from it (9 subtractions, not
/// a second set of 15 products).
pub(super) fn unit_motion<B: FieldBackend>(
    w: &B::Vec3,
    v: &B::Vec3,
    sin: B::Scalar,
    one_minus_cos: B::Scalar,
    theta: B::Scalar,
) -> SE3<B> {
    let zero = B::Scalar::zero();
    let i_minus_r = so3::skew_quadratic::<B>(w, zero, -sin, -one_minus_cos);
    let rotation = SO3::from_matrix_unchecked(B::mat3_sub(&B::mat3_identity(), &i_minus_r));
    let p = B::add3(
        &B::mat3_mul_vec(&i_minus_r, &B::cross(w, v)),
        &B::scale3(w, B::dot(w, v) * theta),
    );
    SE3::from_parts(rotation, p)
}

/// A twist's exponential `theta -> exp(xi^ theta)` with the parts that do not depend on
/// `theta` computed once: a chain holds one per joint, for its forward kinematics.
///
/// With `n^2 = |w|^2` and, for `w != 0`, the unit twist `xi / n` and the angle `n theta`,
/// eq. \[7\] (Murray, Li & Sastry 1994, eqs. 2.32 and 2.36) is
///
/// ```text
/// R = I + (s / n) [w]x + (1 - c) [w]x^2 / n^2
/// p = (I - R) (w x v) / n^2 + theta w (w . v) / n^2
///   = (s / n) (v - w (w . v) / n^2) + (1 - c) (w x v) / n^2 + theta w (w . v) / n^2
/// ```
///
/// (`s`, `c` of `n theta`), by `[w]x (w x v) = w (w . v) - n^2 v` and
/// `[w]x^2 (w x v) = -n^2 (w x v)`. So `[w]x^2 / n^2` and the three vectors
/// `e = v - w (w . v) / n^2`, `d = (w x v) / n^2`, `a = w (w . v) / n^2` are kept, and an
/// exponential costs one `sin_cos` and 40 operations as the counting scalar counts them
/// (the 9 entries of `R`, then `p = (s / n) e + (1 - c) d + theta a`) instead of 81; about
/// a coordinate axis, written out ([`TwistExp::exp`]), 10 (`c`, `w_k s`, the half-angle
/// coefficients and `p` without its terms in exact zeros). With `w = 0` it is the
/// translation `v theta`. The constants need only field operations, so any
/// [`FieldBackend`] can hold them; the exponential itself needs `sin_cos` (and `sqrt` when
/// `|w|^2` is not exactly 1), so it is for a [`Backend`]. It equals [`Twist::exp`] up to
/// rounding; where `1 / |w|^2` is not a number (`|w|` below about 1e-154, which no chain
/// holds: its axes are of unit length or zero) it is [`Twist::exp`]. Like [`Twist::exp`], it
/// tells `w = 0` by value: a dual `w` of value 0 is a translation, whatever its derivative.
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum TwistExp<B: FieldBackend> {
    /// `w = 0`: `exp(xi^ theta) = (I, v theta)`.
    Translation {
        /// `v`.
        v: [B::Scalar; 3],
    },
    /// `|w|` so small that `1 / |w|^2` is not a number: [`Twist::exp`] of the twist.
    Tiny(Twist<B>),
    /// `w != 0`.
    Screw {
        /// `Some(k)` when `w` is `+e_k` or `-e_k` exactly ([`Field::is_exactly_one`] and
        /// [`Field::is_exactly_zero`], derivatives included) and the motion's translation
        /// constants have their exact zeros (`e_k = d_k = 0`, `a_m = 0` off `k`; so for
        /// every twist with such an axis and finite `v`): then
        /// [`TwistExp::compose_after`] writes the product out.
        coordinate: Option<usize>,
        /// `|w|^2`.
        n_sq: B::Scalar,
        /// `w`.
        w: [B::Scalar; 3],
        /// `[w]x^2 / |w|^2`, row by row.
        w_hat_sq: [[B::Scalar; 3]; 3],
        /// `v - w (w . v) / |w|^2`.
        e: [B::Scalar; 3],
        /// `(w x v) / |w|^2`.
        d: [B::Scalar; 3],
        /// `w (w . v) / |w|^2`.
        a: [B::Scalar; 3],
    },
}

impl<B: FieldBackend> TwistExp<B> {
    /// The constants of `twist`'s exponential.
    pub(crate) fn new(twist: &Twist<B>) -> Self {
        let w = B::to_array3(&twist.w);
        let v = B::to_array3(&twist.v);
        let n_sq = B::dot(&twist.w, &twist.w);
        if n_sq == B::Scalar::zero() {
            return TwistExp::Translation { v };
        }
        let inv = B::Scalar::one() / n_sq;
        if !inv.is_number() {
            return TwistExp::Tiny(twist.clone());
        }
        let wv = B::dot(&twist.w, &twist.v) * inv;
        let a = w.map(|x| x * wv);
        let e = std::array::from_fn(|i| v[i] - a[i]);
        let d = B::to_array3(&B::cross(&twist.w, &twist.v)).map(|x| x * inv);
        // [w]x^2 = w w^T - |w|^2 I.
        let w_hat_sq = std::array::from_fn(|i| {
            std::array::from_fn(|j| {
                let outer = w[i] * w[j] * inv;
                if i == j {
                    outer - B::Scalar::one()
                } else {
                    outer
                }
            })
        });
        // Checked once here, so that the product need not check it (see `coordinate`).
        let coordinate = (0..3).find(|&k| {
            let axis = (w[k].is_exactly_one() || (-w[k]).is_exactly_one())
                && (0..3).all(|i| i == k || w[i].is_exactly_zero());
            axis && e[k].is_exactly_zero()
                && d[k].is_exactly_zero()
                && (0..3).all(|i| i == k || a[i].is_exactly_zero())
        });
        TwistExp::Screw {
            coordinate,
            n_sq,
            w,
            w_hat_sq,
            e,
            d,
            a,
        }
    }
}

impl<B: Backend> TwistExp<B> {
    /// `exp(xi^ theta)` (thesis eq. \[7\]; Murray, Li & Sastry 1994, eq. 2.36): written out
    /// for a coordinate axis `w = +-e_k` ([`TwistExp::written_out`]), where the rotation's
    /// entries are `1` at `(k, k)`, `c = 1 - (1 - cos theta)` at `(i, i)` and `(j, j)`,
    /// `w_k sin theta` at `(j, i)`, its negative at `(i, j)` and 0 elsewhere, and the
    /// translation is that of [`TwistExp::compose_after`]: the entries of
    /// [`TwistExp::exp_in_full`] but for the terms in exact zeros (so up to the sign of a
    /// zero), without computing them, for a finite `theta` (a NaN or infinite angle, which
    /// the chain's entry points refuse, would leave those exact ones and zeros where the whole
    /// formula gives NaN).
    #[inline]
    pub(crate) fn exp(&self, theta: B::Scalar) -> SE3<B> {
        match self.planar(theta) {
            Some((0, motion)) => motion.exp::<B, 1, 2, 0>(),
            Some((1, motion)) => motion.exp::<B, 2, 0, 1>(),
            Some((_, motion)) => motion.exp::<B, 0, 1, 2>(),
            None => self.exp_in_full(theta),
        }
    }

    /// The coordinate axis `k` and the motion's coefficients at `theta` when the motion is
    /// written out ([`TwistExp::written_out`]).
    #[inline(always)]
    pub(super) fn planar(&self, theta: B::Scalar) -> Option<(usize, Planar<'_, B::Scalar>)> {
        if let (Some(k), TwistExp::Screw { w, e, d, a, .. }) = (self.written_out(), self) {
            let (s, omc) = coefficients::sin_and_one_minus_cos(theta);
            return Some((
                k,
                Planar {
                    c: B::Scalar::one() - omc,
                    sk: s * w[k],
                    s,
                    omc,
                    theta,
                    e,
                    d,
                    a,
                },
            ));
        }
        None
    }

    /// `exp(xi^ theta)` by the whole formula, `I + sin(theta) [w]x + (1 - cos theta) [w]x^2`
    /// (for a unit `w`; Murray, Li & Sastry 1994, eq. 2.14) and its translation `s e +
    /// (1 - cos) d + theta a`, whatever the axis.
    pub(crate) fn exp_in_full(&self, theta: B::Scalar) -> SE3<B> {
        match self {
            TwistExp::Translation { v } => SE3::from_parts(
                SO3::identity(),
                B::vec3(v[0] * theta, v[1] * theta, v[2] * theta),
            ),
            TwistExp::Tiny(twist) => twist.exp(theta),
            TwistExp::Screw {
                n_sq,
                w,
                w_hat_sq: k,
                e,
                d,
                a,
                ..
            } => {
                // A unit axis (every joint of the Robonova model): n = 1, skipped.
                let (angle, inv_n) = if n_sq.is_exactly_one() {
                    (theta, None)
                } else {
                    let n = n_sq.sqrt();
                    (theta * n, Some(B::Scalar::one() / n))
                };
                let (sin, omc) = coefficients::sin_and_one_minus_cos(angle);
                let s = match inv_n {
                    Some(i) => sin * i,
                    None => sin,
                };
                let one = B::Scalar::one();
                let (sx, sy, sz) = (s * w[0], s * w[1], s * w[2]);
                let rotation = B::mat3_from_rows([
                    [one + omc * k[0][0], omc * k[0][1] - sz, omc * k[0][2] + sy],
                    [omc * k[1][0] + sz, one + omc * k[1][1], omc * k[1][2] - sx],
                    [omc * k[2][0] - sy, omc * k[2][1] + sx, one + omc * k[2][2]],
                ]);
                let p = |i: usize| s * e[i] + omc * d[i] + theta * a[i];
                SE3::from_parts(
                    SO3::from_matrix_unchecked(rotation),
                    B::vec3(p(0), p(1), p(2)),
                )
            }
        }
    }
}

impl<B: Backend> TwistExp<B> {
    /// `Some(k)` when [`TwistExp::compose_after`] writes its product out: the axis is `+e_k`
    /// or `-e_k` exactly, each entry of `w` a constant (for a dual number, of derivative 0:
    /// [`Field::is_exactly_one`], [`Field::is_exactly_zero`]), checked once by
    /// [`TwistExp::new`].
    #[inline]
    pub(crate) fn written_out(&self) -> Option<usize> {
        match self {
            TwistExp::Screw { coordinate, .. } => *coordinate,
            _ => None,
        }
    }

    /// `g exp(xi^ theta)`: `g.compose(&self.exp_in_full(theta))`, equal to it entry by entry
    /// for a finite `g` and `theta` (up to the sign of a zero; an infinite entry of `g` times
    /// the full product's exact zeros would give NaN where this gives a number), and cheaper when the
    /// axis is a coordinate axis `w = +-e_k` exactly (every joint of the Robonova model).
    /// Then `R = exp([w]x theta)` mixes only the two other coordinates `i, j` (`(i, j, k)` a
    /// cyclic order): with `c = 1 - (1 - cos theta)` and `s' = w_k sin theta` as
    /// [`TwistExp::exp`] rounds them, the columns of `R_g R` are `col_k`, `c col_i + s' col_j`
    /// and `c col_j - s' col_i` of `R_g` (12 products and 6 sums), where the full product
    /// takes 27 and 18 on a matrix whose other entries are exact zeros and ones. The motion's
    /// translation `p = s e + (1 - cos) d + theta a` is formed without its terms in the exact
    /// zeros `e_k`, `d_k` and `a_i`, `a_j` (so `p_k = theta a_k`: 5 products and 2 sums
    /// instead of 9 and 6). Adding or dropping zero terms changes no sum, so the entries are
    /// those of the full product; `R_g p + p_g` is computed as [`SE3::compose`] computes it,
    /// and the product counted as [`SO3::compose`] counts it.
    #[inline]
    pub(crate) fn compose_after(&self, g: &SE3<B>, theta: B::Scalar) -> SE3<B> {
        // The indices known at compile time, for each axis.
        match self.planar(theta) {
            Some((0, motion)) => motion.after::<B, 1, 2, 0>(g),
            Some((1, motion)) => motion.after::<B, 2, 0, 1>(g),
            Some((_, motion)) => motion.after::<B, 0, 1, 2>(g),
            None => g.compose(&self.exp_in_full(theta)),
        }
    }
}

/// The motion about a coordinate axis `e_K` that [`TwistExp::compose_after`] writes out:
/// its angle's coefficients and the twist's translation constants.
pub(super) struct Planar<'a, T> {
    /// `1 - (1 - cos theta)`.
    c: T,
    /// `w_K sin theta`.
    sk: T,
    /// `sin theta`.
    s: T,
    /// `1 - cos theta`.
    omc: T,
    /// `theta`.
    theta: T,
    /// The constants `e`, `d`, `a` of [`TwistExp::Screw`].
    e: &'a [T; 3],
    d: &'a [T; 3],
    a: &'a [T; 3],
}

impl<T: Field> Planar<'_, T> {
    /// `g exp(xi^ theta)` for `(I, J, K)` a cyclic order of the axes (see
    /// [`TwistExp::compose_after`]).
    #[inline(always)]
    fn after<B: Backend<Scalar = T>, const I: usize, const J: usize, const K: usize>(
        &self,
        g: &SE3<B>,
    ) -> SE3<B> {
        let rows = B::mat3_to_rows(g.rotation().matrix());
        let product = mix_columns::<_, I, J>(rows, self.c, self.sk);
        let rotation = g.rotation().with_product(B::mat3_from_rows(product), 0);
        let translation = B::add3(
            &g.rotation().act(&self.translation::<B, I, J, K>()),
            g.translation(),
        );
        SE3::from_parts(rotation, translation)
    }

    /// The motion's translation `p`, without its terms in exact zeros: `p_I = s e_I +
    /// (1 - cos) d_I`, the same for `J`, and `p_K = theta a_K`.
    #[inline(always)]
    fn translation<B: Backend<Scalar = T>, const I: usize, const J: usize, const K: usize>(
        &self,
    ) -> B::Vec3 {
        let mut p = [T::zero(); 3];
        p[I] = self.s * self.e[I] + self.omc * self.d[I];
        p[J] = self.s * self.e[J] + self.omc * self.d[J];
        p[K] = self.theta * self.a[K];
        B::vec3(p[0], p[1], p[2])
    }

    /// `exp(xi^ theta)` itself (see [`TwistExp::exp`]).
    #[inline(always)]
    fn exp<B: Backend<Scalar = T>, const I: usize, const J: usize, const K: usize>(
        &self,
    ) -> SE3<B> {
        let mut r = [[T::zero(); 3]; 3];
        r[K][K] = T::one();
        r[I][I] = self.c;
        r[J][J] = self.c;
        r[J][I] = self.sk;
        r[I][J] = -self.sk;
        SE3::from_parts(
            SO3::from_matrix_unchecked(B::mat3_from_rows(r)),
            self.translation::<B, I, J, K>(),
        )
    }
}

/// The rows of `A R` for the rotation `R` about the coordinate axis other than `I` and `J`
/// with `R_II = R_JJ = c`, `R_JI = s`, `R_IJ = -s` (`(I, J, k)` in cyclic order): columns `I`
/// and `J` mixed, the third kept (see [`TwistExp::compose_after`]).
#[inline(always)]
fn mix_columns<T: Field, const I: usize, const J: usize>(
    rows: [[T; 3]; 3],
    c: T,
    s: T,
) -> [[T; 3]; 3] {
    rows.map(|row| {
        let mut out = row;
        out[I] = row[I] * c + row[J] * s;
        out[J] = row[I] * -s + row[J] * c;
        out
    })
}
