//! The `faer` backend: 3-vectors and 3x3 / 4x4 matrices stored on the stack (fixed-size
//! arrays, matrices column by column, as faer lays them out), every operation done by faer
//! on views of them (`ColRef`, `MatRef`, `MatMut`): faer's matrix products
//! (`linalg::matmul`), its element-wise `zip!` loops, its dot product and norm. Nothing is
//! allocated on the heap except by [`Backend::solve3`] (faer's LU owns its factors).
//!
//! Two exceptions, where faer has no fixed-size operation that does not allocate: the cross
//! product and the 3x3 determinant are written out. The backend exists so that screwkin's
//! algorithms are demonstrably backend-independent and checked against a second,
//! independently written linear-algebra library; faer is built for large dense problems,
//! and its general kernels cost more on 3x3s than nalgebra's fixed-size ones (the
//! benchmarks measure by how much).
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
use faer::linalg::matmul::matmul;
use faer::linalg::solvers::Solve;
use faer::{unzip, zip, Accum, ColMut, ColRef, MatMut, MatRef, Par};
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
    pub fn as_col(&self) -> ColRef<'_, T> {
        ColRef::from_slice(&self.0)
    }
}

impl<T: faer::traits::ComplexField, const N: usize> FaerMat<T, N> {
    /// A faer view of the matrix.
    pub fn as_mat(&self) -> MatRef<'_, T> {
        MatRef::from_column_major_slice(self.columns.as_flattened(), N, N)
    }
}

macro_rules! impl_faer {
    ($t:ty) => {
        impl Faer<$t> {
            fn mat_mul<const N: usize>(a: &FaerMat<$t, N>, b: &FaerMat<$t, N>) -> FaerMat<$t, N> {
                let mut out = FaerMat {
                    columns: [[0.0; N]; N],
                };
                matmul(
                    MatMut::from_column_major_slice_mut(out.columns.as_flattened_mut(), N, N),
                    Accum::Replace,
                    a.as_mat(),
                    b.as_mat(),
                    1.0,
                    Par::Seq,
                );
                out
            }
            fn mat_zip(
                a: &FaerMat<$t, 3>,
                b: &FaerMat<$t, 3>,
                f: impl Fn($t, $t) -> $t,
            ) -> FaerMat<$t, 3> {
                let mut out = FaerMat {
                    columns: [[0.0; 3]; 3],
                };
                zip!(
                    MatMut::from_column_major_slice_mut(out.columns.as_flattened_mut(), 3, 3),
                    a.as_mat(),
                    b.as_mat()
                )
                .for_each(|unzip!(o, x, y)| *o = f(*x, *y));
                out
            }
            fn vec_zip(
                a: &FaerVec3<$t>,
                b: &FaerVec3<$t>,
                f: impl Fn($t, $t) -> $t,
            ) -> FaerVec3<$t> {
                let mut out = FaerVec3([0.0; 3]);
                zip!(ColMut::from_slice_mut(&mut out.0), a.as_col(), b.as_col())
                    .for_each(|unzip!(o, x, y)| *o = f(*x, *y));
                out
            }
        }

        impl FieldBackend for Faer<$t> {
            type Scalar = $t;
            type Vec3 = FaerVec3<$t>;
            type Mat3 = FaerMat<$t, 3>;
            type Mat4 = FaerMat<$t, 4>;
            const NAME: &'static str = "faer";

            fn vec3(x: $t, y: $t, z: $t) -> FaerVec3<$t> {
                FaerVec3([x, y, z])
            }
            fn to_array3(v: &FaerVec3<$t>) -> [$t; 3] {
                v.0
            }
            fn add3(a: &FaerVec3<$t>, b: &FaerVec3<$t>) -> FaerVec3<$t> {
                Self::vec_zip(a, b, |x, y| x + y)
            }
            fn sub3(a: &FaerVec3<$t>, b: &FaerVec3<$t>) -> FaerVec3<$t> {
                Self::vec_zip(a, b, |x, y| x - y)
            }
            fn scale3(a: &FaerVec3<$t>, s: $t) -> FaerVec3<$t> {
                let mut out = FaerVec3([0.0; 3]);
                zip!(ColMut::from_slice_mut(&mut out.0), a.as_col())
                    .for_each(|unzip!(o, x)| *o = *x * s);
                out
            }
            fn dot(a: &FaerVec3<$t>, b: &FaerVec3<$t>) -> $t {
                a.as_col().transpose() * b.as_col()
            }
            fn cross(a: &FaerVec3<$t>, b: &FaerVec3<$t>) -> FaerVec3<$t> {
                let (a, b) = (a.0, b.0);
                FaerVec3([
                    a[1] * b[2] - a[2] * b[1],
                    a[2] * b[0] - a[0] * b[2],
                    a[0] * b[1] - a[1] * b[0],
                ])
            }
            fn mat3_from_rows(r: [[$t; 3]; 3]) -> FaerMat<$t, 3> {
                FaerMat {
                    columns: std::array::from_fn(|j| std::array::from_fn(|i| r[i][j])),
                }
            }
            fn mat3_to_rows(m: &FaerMat<$t, 3>) -> [[$t; 3]; 3] {
                std::array::from_fn(|i| std::array::from_fn(|j| m.columns[j][i]))
            }
            fn mat3_mul(a: &FaerMat<$t, 3>, b: &FaerMat<$t, 3>) -> FaerMat<$t, 3> {
                Self::mat_mul(a, b)
            }
            fn mat3_mul_vec(m: &FaerMat<$t, 3>, v: &FaerVec3<$t>) -> FaerVec3<$t> {
                let mut out = FaerVec3([0.0; 3]);
                matmul(
                    MatMut::from_column_major_slice_mut(&mut out.0, 3, 1),
                    Accum::Replace,
                    m.as_mat(),
                    MatRef::from_column_major_slice(&v.0, 3, 1),
                    1.0,
                    Par::Seq,
                );
                out
            }
            fn mat3_transpose(m: &FaerMat<$t, 3>) -> FaerMat<$t, 3> {
                let mut out = FaerMat {
                    columns: [[0.0; 3]; 3],
                };
                zip!(
                    MatMut::from_column_major_slice_mut(out.columns.as_flattened_mut(), 3, 3),
                    m.as_mat().transpose()
                )
                .for_each(|unzip!(o, x)| *o = *x);
                out
            }
            fn mat3_add(a: &FaerMat<$t, 3>, b: &FaerMat<$t, 3>) -> FaerMat<$t, 3> {
                Self::mat_zip(a, b, |x, y| x + y)
            }
            fn mat3_sub(a: &FaerMat<$t, 3>, b: &FaerMat<$t, 3>) -> FaerMat<$t, 3> {
                Self::mat_zip(a, b, |x, y| x - y)
            }
            fn mat3_scale(m: &FaerMat<$t, 3>, s: $t) -> FaerMat<$t, 3> {
                let mut out = FaerMat {
                    columns: [[0.0; 3]; 3],
                };
                zip!(
                    MatMut::from_column_major_slice_mut(out.columns.as_flattened_mut(), 3, 3),
                    m.as_mat()
                )
                .for_each(|unzip!(o, x)| *o = *x * s);
                out
            }
            fn determinant3(m: &FaerMat<$t, 3>) -> $t {
                // Written out: faer's determinant factorises into a heap-allocated copy.
                let [a, b, c] = Self::mat3_to_rows(m);
                a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0])
                    + a[2] * (b[0] * c[1] - b[1] * c[0])
            }
            fn mat4_from_rows(r: [[$t; 4]; 4]) -> FaerMat<$t, 4> {
                FaerMat {
                    columns: std::array::from_fn(|j| std::array::from_fn(|i| r[i][j])),
                }
            }
            fn mat4_to_rows(m: &FaerMat<$t, 4>) -> [[$t; 4]; 4] {
                std::array::from_fn(|i| std::array::from_fn(|j| m.columns[j][i]))
            }
            fn mat4_mul(a: &FaerMat<$t, 4>, b: &FaerMat<$t, 4>) -> FaerMat<$t, 4> {
                Self::mat_mul(a, b)
            }
        }

        impl Backend for Faer<$t> {
            fn norm(a: &FaerVec3<$t>) -> $t {
                a.as_col().norm_l2()
            }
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
