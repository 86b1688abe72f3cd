//! The `faer` backend: 3-vectors and 3x3 / 4x4 matrices stored on the stack (fixed-size
//! arrays, matrices column by column, as faer lays them out), every operation read through
//! faer's views of them (`ColRef`, `MatRef`, built by `from_column_major_array`): products,
//! sums and transposes entry by entry on the views' indexing (`m[(i, j)]`), the cross
//! product and the 3x3 determinant written out, the norm `sqrt(v . v)` (as the nalgebra
//! backend's: it overflows above about 1e154 and underflows below about 1e-162 in `f64`,
//! far outside the lengths the library accepts, `validate::MAX_LENGTH`). Nothing is
//! allocated on the heap except by [`Backend::solve3`] (faer's LU owns its factors).
//!
//! Not faer's general kernels: on 3x3s its `linalg::matmul`, its `zip!` loops and its
//! `norm_l2` (which rescales against overflow) are several times slower than the
//! entry-by-entry operations on its views (`benches/lie_groups.rs` measures the backend);
//! faer is built for large dense problems, where [`super::dense::faer_dense`] uses its SVD
//! and Cholesky. Every method is `#[inline]`: without it the generic Lie-group code,
//! monomorphised in the caller's crate, calls each 3-vector operation out of line. The backend exists so that screwkin's
//! algorithms are demonstrably backend-independent: the same generic code on a second
//! storage layout (column-major, written independently of the nalgebra backend), checked
//! against it (`tests/backend_agreement.rs`).
//!
//! ```
//! use screwkin::backend::{Faer, FieldBackend};
//! type F = Faer<f64>;
//! let m = F::mat3_from_rows([[1.0, 2.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]);
//! let v = F::mat3_mul_vec(&m, &F::vec3(1.0, 1.0, 1.0));
//! assert_eq!(F::to_array3(&v), [3.0, 1.0, 1.0]);
//! assert_eq!(m.as_mat()[(0, 1)], 2.0); // a faer view of the stack storage
//! ```

use super::{singular3, Backend, FieldBackend};
use faer::linalg::solvers::Solve;
use faer::{ColRef, MatRef};
use std::marker::PhantomData;

/// The `faer` backend over the scalar `T` (`f64` or `f32`).
#[derive(Copy, Clone, Debug, Default, PartialEq, Eq)]
pub struct Faer<T>(PhantomData<T>);

/// A 3-vector of the [`Faer`] backend, on the stack.
#[derive(Copy, Clone, Debug, Default, PartialEq)]
pub struct FaerVec3<T>(pub [T; 3]);

/// An `N x N` matrix of the [`Faer`] backend, on the stack, stored column by column
/// (`columns[j][i]` is the entry of row `i`, column `j`).
#[derive(Copy, Clone, Debug, PartialEq)]
pub struct FaerMat<T, const N: usize> {
    /// The columns.
    pub columns: [[T; N]; N],
}

impl<T: faer::traits::ComplexField> FaerVec3<T> {
    /// A faer view of the vector.
    #[inline]
    pub fn as_col(&self) -> ColRef<'_, T> {
        ColRef::from_slice(&self.0)
    }
}

impl<T: faer::traits::ComplexField, const N: usize> FaerMat<T, N> {
    /// A faer view of the matrix.
    #[inline]
    pub fn as_mat(&self) -> MatRef<'_, T> {
        MatRef::from_column_major_array(&self.columns)
    }
}

/// The transpose of an `N x N` array of arrays (rows to columns and back), with plain loops,
/// as everywhere in this backend: written with `std::array::from_fn` and closures, the
/// products were left out of line, several times slower.
#[inline]
fn transposed<T: Copy + Default, const N: usize>(a: [[T; N]; N]) -> [[T; N]; N] {
    let mut out = [[T::default(); N]; N];
    for (i, row) in a.iter().enumerate() {
        for (j, x) in row.iter().enumerate() {
            out[j][i] = *x;
        }
    }
    out
}

macro_rules! impl_faer {
    ($t:ty) => {
        impl Faer<$t> {
            /// `a b`, entry by entry on faer views: `sum_k a[(i, k)] b[(k, j)]`, `k` in order.
            #[inline]
            fn mat_mul<const N: usize>(a: &FaerMat<$t, N>, b: &FaerMat<$t, N>) -> FaerMat<$t, N> {
                let (a, b) = (a.as_mat(), b.as_mat());
                let mut columns = [[0.0; N]; N];
                for (j, column) in columns.iter_mut().enumerate() {
                    for (i, entry) in column.iter_mut().enumerate() {
                        let mut sum = a[(i, 0)] * b[(0, j)];
                        for k in 1..N {
                            sum += a[(i, k)] * b[(k, j)];
                        }
                        *entry = sum;
                    }
                }
                FaerMat { columns }
            }
            /// `f` entry by entry on faer views of two 3x3 matrices.
            #[inline]
            fn mat_zip(
                a: &FaerMat<$t, 3>,
                b: &FaerMat<$t, 3>,
                f: impl Fn($t, $t) -> $t,
            ) -> FaerMat<$t, 3> {
                let (a, b) = (a.as_mat(), b.as_mat());
                let mut columns = [[0.0; 3]; 3];
                for (j, column) in columns.iter_mut().enumerate() {
                    for (i, entry) in column.iter_mut().enumerate() {
                        *entry = f(a[(i, j)], b[(i, j)]);
                    }
                }
                FaerMat { columns }
            }
            /// `f` entry by entry on faer views of two 3-vectors.
            #[inline]
            fn vec_zip(
                a: &FaerVec3<$t>,
                b: &FaerVec3<$t>,
                f: impl Fn($t, $t) -> $t,
            ) -> FaerVec3<$t> {
                let (a, b) = (a.as_col(), b.as_col());
                FaerVec3([f(a[0], b[0]), f(a[1], b[1]), f(a[2], b[2])])
            }
        }

        impl FieldBackend for Faer<$t> {
            type Scalar = $t;
            type Vec3 = FaerVec3<$t>;
            type Mat3 = FaerMat<$t, 3>;
            type Mat4 = FaerMat<$t, 4>;
            const NAME: &'static str = "faer";

            #[inline]
            fn vec3(x: $t, y: $t, z: $t) -> FaerVec3<$t> {
                FaerVec3([x, y, z])
            }
            #[inline]
            fn to_array3(v: &FaerVec3<$t>) -> [$t; 3] {
                v.0
            }
            #[inline]
            fn add3(a: &FaerVec3<$t>, b: &FaerVec3<$t>) -> FaerVec3<$t> {
                Self::vec_zip(a, b, |x, y| x + y)
            }
            #[inline]
            fn sub3(a: &FaerVec3<$t>, b: &FaerVec3<$t>) -> FaerVec3<$t> {
                Self::vec_zip(a, b, |x, y| x - y)
            }
            #[inline]
            fn scale3(a: &FaerVec3<$t>, s: $t) -> FaerVec3<$t> {
                let a = a.as_col();
                FaerVec3([a[0] * s, a[1] * s, a[2] * s])
            }
            #[inline]
            fn dot(a: &FaerVec3<$t>, b: &FaerVec3<$t>) -> $t {
                let (a, b) = (a.as_col(), b.as_col());
                a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
            }
            #[inline]
            fn cross(a: &FaerVec3<$t>, b: &FaerVec3<$t>) -> FaerVec3<$t> {
                let (a, b) = (a.0, b.0);
                FaerVec3([
                    a[1] * b[2] - a[2] * b[1],
                    a[2] * b[0] - a[0] * b[2],
                    a[0] * b[1] - a[1] * b[0],
                ])
            }
            #[inline]
            fn mat3_from_rows(r: [[$t; 3]; 3]) -> FaerMat<$t, 3> {
                FaerMat {
                    columns: transposed(r),
                }
            }
            #[inline]
            fn mat3_to_rows(m: &FaerMat<$t, 3>) -> [[$t; 3]; 3] {
                transposed(m.columns)
            }
            #[inline]
            fn mat3_mul(a: &FaerMat<$t, 3>, b: &FaerMat<$t, 3>) -> FaerMat<$t, 3> {
                Self::mat_mul(a, b)
            }
            #[inline]
            fn mat3_mul_vec(m: &FaerMat<$t, 3>, v: &FaerVec3<$t>) -> FaerVec3<$t> {
                let (m, v) = (m.as_mat(), v.as_col());
                FaerVec3([
                    m[(0, 0)] * v[0] + m[(0, 1)] * v[1] + m[(0, 2)] * v[2],
                    m[(1, 0)] * v[0] + m[(1, 1)] * v[1] + m[(1, 2)] * v[2],
                    m[(2, 0)] * v[0] + m[(2, 1)] * v[1] + m[(2, 2)] * v[2],
                ])
            }
            #[inline]
            fn mat3_transpose(m: &FaerMat<$t, 3>) -> FaerMat<$t, 3> {
                let t = m.as_mat().transpose();
                let mut columns = [[0.0; 3]; 3];
                for (j, column) in columns.iter_mut().enumerate() {
                    for (i, entry) in column.iter_mut().enumerate() {
                        *entry = t[(i, j)];
                    }
                }
                FaerMat { columns }
            }
            #[inline]
            fn mat3_add(a: &FaerMat<$t, 3>, b: &FaerMat<$t, 3>) -> FaerMat<$t, 3> {
                Self::mat_zip(a, b, |x, y| x + y)
            }
            #[inline]
            fn mat3_sub(a: &FaerMat<$t, 3>, b: &FaerMat<$t, 3>) -> FaerMat<$t, 3> {
                Self::mat_zip(a, b, |x, y| x - y)
            }
            #[inline]
            fn mat3_scale(m: &FaerMat<$t, 3>, s: $t) -> FaerMat<$t, 3> {
                let m = m.as_mat();
                let mut columns = [[0.0; 3]; 3];
                for (j, column) in columns.iter_mut().enumerate() {
                    for (i, entry) in column.iter_mut().enumerate() {
                        *entry = m[(i, j)] * s;
                    }
                }
                FaerMat { columns }
            }
            #[inline]
            fn determinant3(m: &FaerMat<$t, 3>) -> $t {
                // Written out: faer's determinant factorises into a heap-allocated copy.
                let [a, b, c] = Self::mat3_to_rows(m);
                a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0])
                    + a[2] * (b[0] * c[1] - b[1] * c[0])
            }
            #[inline]
            fn mat4_from_rows(r: [[$t; 4]; 4]) -> FaerMat<$t, 4> {
                FaerMat {
                    columns: transposed(r),
                }
            }
            #[inline]
            fn mat4_to_rows(m: &FaerMat<$t, 4>) -> [[$t; 4]; 4] {
                transposed(m.columns)
            }
            #[inline]
            fn mat4_mul(a: &FaerMat<$t, 4>, b: &FaerMat<$t, 4>) -> FaerMat<$t, 4> {
                Self::mat_mul(a, b)
            }
        }

        impl Backend for Faer<$t> {
            #[inline]
            fn norm(a: &FaerVec3<$t>) -> $t {
                Self::dot(a, a).sqrt()
            }
            #[inline]
            fn solve3(m: &FaerMat<$t, 3>, b: &FaerVec3<$t>) -> Option<FaerVec3<$t>> {
                if singular3(&Self::mat3_to_rows(m), Self::determinant3(m)) {
                    return None;
                }
                let x = m.as_mat().full_piv_lu().solve(b.as_col());
                let out = FaerVec3([x[0], x[1], x[2]]);
                out.0.iter().all(|c| c.is_finite()).then_some(out)
            }
        }
    };
}

impl_faer!(f64);
impl_faer!(f32);
