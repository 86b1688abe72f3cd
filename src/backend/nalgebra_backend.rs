//! The default backend: `nalgebra`'s fixed-size, stack-allocated `Vector3`, `Matrix3` and
//! `Matrix4`.

use super::{singular3, Backend, FieldBackend, Real};
use nalgebra::{Matrix3, Matrix4, Vector3};
use std::marker::PhantomData;

/// The `nalgebra` backend over the scalar `T` (`f64` or `f32`).
///
/// Its vector and matrix types are `nalgebra::Vector3<T>`, `Matrix3<T>` and `Matrix4<T>`,
/// so values cross the public boundary without conversion.
#[derive(Copy, Clone, Debug, Default, PartialEq, Eq)]
pub struct Nalgebra<T>(PhantomData<T>);

macro_rules! impl_nalgebra {
    ($t:ty) => {
        impl FieldBackend for Nalgebra<$t> {
            type Scalar = $t;
            type Vec3 = Vector3<$t>;
            type Mat3 = Matrix3<$t>;
            type Mat4 = Matrix4<$t>;
            const NAME: &'static str = "nalgebra";

            #[inline]
            fn vec3(x: $t, y: $t, z: $t) -> Vector3<$t> {
                Vector3::new(x, y, z)
            }
            #[inline]
            fn to_array3(v: &Vector3<$t>) -> [$t; 3] {
                [v.x, v.y, v.z]
            }
            #[inline]
            fn add3(a: &Vector3<$t>, b: &Vector3<$t>) -> Vector3<$t> {
                a + b
            }
            #[inline]
            fn sub3(a: &Vector3<$t>, b: &Vector3<$t>) -> Vector3<$t> {
                a - b
            }
            #[inline]
            fn scale3(a: &Vector3<$t>, s: $t) -> Vector3<$t> {
                a * s
            }
            #[inline]
            fn dot(a: &Vector3<$t>, b: &Vector3<$t>) -> $t {
                a.dot(b)
            }
            #[inline]
            fn cross(a: &Vector3<$t>, b: &Vector3<$t>) -> Vector3<$t> {
                a.cross(b)
            }
            #[inline]
            fn mat3_from_rows(r: [[$t; 3]; 3]) -> Matrix3<$t> {
                Matrix3::new(
                    r[0][0], r[0][1], r[0][2], r[1][0], r[1][1], r[1][2], r[2][0], r[2][1], r[2][2],
                )
            }
            #[inline]
            fn mat3_to_rows(m: &Matrix3<$t>) -> [[$t; 3]; 3] {
                [
                    [m[(0, 0)], m[(0, 1)], m[(0, 2)]],
                    [m[(1, 0)], m[(1, 1)], m[(1, 2)]],
                    [m[(2, 0)], m[(2, 1)], m[(2, 2)]],
                ]
            }
            #[inline]
            fn mat3_identity() -> Matrix3<$t> {
                Matrix3::identity()
            }
            #[inline]
            fn mat3_mul(a: &Matrix3<$t>, b: &Matrix3<$t>) -> Matrix3<$t> {
                a * b
            }
            #[inline]
            fn mat3_mul_vec(m: &Matrix3<$t>, v: &Vector3<$t>) -> Vector3<$t> {
                m * v
            }
            #[inline]
            fn mat3_transpose(m: &Matrix3<$t>) -> Matrix3<$t> {
                m.transpose()
            }
            #[inline]
            fn mat3_add(a: &Matrix3<$t>, b: &Matrix3<$t>) -> Matrix3<$t> {
                a + b
            }
            #[inline]
            fn mat3_sub(a: &Matrix3<$t>, b: &Matrix3<$t>) -> Matrix3<$t> {
                a - b
            }
            #[inline]
            fn mat3_scale(m: &Matrix3<$t>, s: $t) -> Matrix3<$t> {
                m * s
            }
            #[inline]
            fn outer(a: &Vector3<$t>, b: &Vector3<$t>) -> Matrix3<$t> {
                a * b.transpose()
            }
            #[inline]
            fn determinant3(m: &Matrix3<$t>) -> $t {
                m.determinant()
            }
            #[inline]
            fn mat4_from_rows(r: [[$t; 4]; 4]) -> Matrix4<$t> {
                Matrix4::from_fn(|i, j| r[i][j])
            }
            #[inline]
            fn mat4_to_rows(m: &Matrix4<$t>) -> [[$t; 4]; 4] {
                std::array::from_fn(|i| std::array::from_fn(|j| m[(i, j)]))
            }
            #[inline]
            fn mat4_mul(a: &Matrix4<$t>, b: &Matrix4<$t>) -> Matrix4<$t> {
                a * b
            }
        }

        impl Backend for Nalgebra<$t> {
            #[inline]
            fn norm(a: &Vector3<$t>) -> $t {
                a.norm()
            }
            fn solve3(m: &Matrix3<$t>, b: &Vector3<$t>) -> Option<Vector3<$t>> {
                if singular3(&Self::mat3_to_rows(m), m.determinant()) {
                    return None;
                }
                let x = m.lu().solve(b)?;
                x.iter().all(|c| c.is_finite()).then_some(x)
            }
        }
    };
}

impl_nalgebra!(f64);
impl_nalgebra!(f32);

/// Marker so that generic code can require "a nalgebra backend" when converting.
pub trait NalgebraScalar: Real + nalgebra::RealField {}
impl NalgebraScalar for f64 {}
impl NalgebraScalar for f32 {}
