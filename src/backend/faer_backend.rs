//! The `faer` backend: heap-allocated `faer::Col` and `faer::Mat` of the right sizes.
//!
//! faer is built for large dense problems; for 3x3 matrices every value is a heap
//! allocation, so this backend is slower than [`super::Nalgebra`] (the benchmarks measure by
//! how much). It exists so that screwkin's algorithms are demonstrably backend-independent
//! and checked against a second, independently written linear-algebra library.

use super::{singular3, Backend, FieldBackend};
use faer::linalg::solvers::Solve;
use faer::{Col, Mat};
use std::marker::PhantomData;

/// The `faer` backend over the scalar `T` (`f64` or `f32`).
#[derive(Copy, Clone, Debug, Default, PartialEq, Eq)]
pub struct Faer<T>(PhantomData<T>);

macro_rules! impl_faer {
    ($t:ty) => {
        impl FieldBackend for Faer<$t> {
            type Scalar = $t;
            type Vec3 = Col<$t>;
            type Mat3 = Mat<$t>;
            type Mat4 = Mat<$t>;
            const NAME: &'static str = "faer";

            fn vec3(x: $t, y: $t, z: $t) -> Col<$t> {
                let a = [x, y, z];
                Col::from_fn(3, |i| a[i])
            }
            fn to_array3(v: &Col<$t>) -> [$t; 3] {
                [v[0], v[1], v[2]]
            }
            fn add3(a: &Col<$t>, b: &Col<$t>) -> Col<$t> {
                a + b
            }
            fn sub3(a: &Col<$t>, b: &Col<$t>) -> Col<$t> {
                a - b
            }
            fn scale3(a: &Col<$t>, s: $t) -> Col<$t> {
                a * faer::Scale(s)
            }
            fn dot(a: &Col<$t>, b: &Col<$t>) -> $t {
                a.transpose() * b
            }
            fn cross(a: &Col<$t>, b: &Col<$t>) -> Col<$t> {
                Self::vec3(
                    a[1] * b[2] - a[2] * b[1],
                    a[2] * b[0] - a[0] * b[2],
                    a[0] * b[1] - a[1] * b[0],
                )
            }
            fn mat3_from_rows(r: [[$t; 3]; 3]) -> Mat<$t> {
                Mat::from_fn(3, 3, |i, j| r[i][j])
            }
            fn mat3_to_rows(m: &Mat<$t>) -> [[$t; 3]; 3] {
                std::array::from_fn(|i| std::array::from_fn(|j| m[(i, j)]))
            }
            fn mat3_identity() -> Mat<$t> {
                Mat::identity(3, 3)
            }
            fn mat3_mul(a: &Mat<$t>, b: &Mat<$t>) -> Mat<$t> {
                a * b
            }
            fn mat3_mul_vec(m: &Mat<$t>, v: &Col<$t>) -> Col<$t> {
                m * v
            }
            fn mat3_transpose(m: &Mat<$t>) -> Mat<$t> {
                m.transpose().to_owned()
            }
            fn mat3_add(a: &Mat<$t>, b: &Mat<$t>) -> Mat<$t> {
                a + b
            }
            fn mat3_sub(a: &Mat<$t>, b: &Mat<$t>) -> Mat<$t> {
                a - b
            }
            fn mat3_scale(m: &Mat<$t>, s: $t) -> Mat<$t> {
                m * faer::Scale(s)
            }
            fn outer(a: &Col<$t>, b: &Col<$t>) -> Mat<$t> {
                a * b.transpose()
            }
            fn determinant3(m: &Mat<$t>) -> $t {
                m.determinant()
            }
            fn mat4_from_rows(r: [[$t; 4]; 4]) -> Mat<$t> {
                Mat::from_fn(4, 4, |i, j| r[i][j])
            }
            fn mat4_to_rows(m: &Mat<$t>) -> [[$t; 4]; 4] {
                std::array::from_fn(|i| std::array::from_fn(|j| m[(i, j)]))
            }
            fn mat4_mul(a: &Mat<$t>, b: &Mat<$t>) -> Mat<$t> {
                a * b
            }
        }

        impl Backend for Faer<$t> {
            fn norm(a: &Col<$t>) -> $t {
                a.norm_l2()
            }
            fn solve3(m: &Mat<$t>, b: &Col<$t>) -> Option<Col<$t>> {
                if singular3(&Self::mat3_to_rows(m), m.determinant()) {
                    return None;
                }
                let x = m.full_piv_lu().solve(b);
                let finite = x.iter().all(|c| c.is_finite());
                finite.then_some(x)
            }
        }
    };
}

impl_faer!(f64);
impl_faer!(f32);
