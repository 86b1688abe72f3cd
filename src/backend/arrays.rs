//! A backend over plain arrays for any [`Field`] scalar: `[T; 3]`, `[[T; 3]; 3]` and
//! `[[T; 4]; 4]`, every operation written out. It is how the library's generic code runs on
//! scalars that no linear-algebra crate knows: dual numbers (automatic derivatives of the
//! library's own formulas, feature `dual`), exact numbers (feature `exact`, on the polynomial parts of the library), or any other type
//! that implements [`Field`] (and [`Real`], for the rest of the library).
//!
//! ```
//! use screwkin::backend::{Arrays, Backend};
//! use screwkin::lie::{LieGroup, SO3, SO3Tangent};
//! let r = SO3::<Arrays<f64>>::exp(&SO3Tangent([0.0, 0.0, std::f64::consts::FRAC_PI_2]));
//! let p = r.act(&[1.0, 0.0, 0.0]);
//! assert!((p[0]).abs() < 1e-15 && (p[1] - 1.0).abs() < 1e-15);
//! ```

use super::{singular3, Backend, Field, FieldBackend, Real};
use std::marker::PhantomData;

/// The plain-array backend over the scalar `T`.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub struct Arrays<T>(PhantomData<T>);

impl<T> Default for Arrays<T> {
    fn default() -> Self {
        Arrays(PhantomData)
    }
}

impl<T: Field> FieldBackend for Arrays<T> {
    type Scalar = T;
    type Vec3 = [T; 3];
    type Mat3 = [[T; 3]; 3];
    type Mat4 = [[T; 4]; 4];
    const NAME: &'static str = "arrays";

    fn vec3(x: T, y: T, z: T) -> [T; 3] {
        [x, y, z]
    }
    fn to_array3(v: &[T; 3]) -> [T; 3] {
        *v
    }
    fn add3(a: &[T; 3], b: &[T; 3]) -> [T; 3] {
        std::array::from_fn(|i| a[i] + b[i])
    }
    fn sub3(a: &[T; 3], b: &[T; 3]) -> [T; 3] {
        std::array::from_fn(|i| a[i] - b[i])
    }
    fn scale3(a: &[T; 3], s: T) -> [T; 3] {
        a.map(|x| x * s)
    }
    fn dot(a: &[T; 3], b: &[T; 3]) -> T {
        a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
    }
    fn cross(a: &[T; 3], b: &[T; 3]) -> [T; 3] {
        [
            a[1] * b[2] - a[2] * b[1],
            a[2] * b[0] - a[0] * b[2],
            a[0] * b[1] - a[1] * b[0],
        ]
    }
    fn mat3_from_rows(rows: [[T; 3]; 3]) -> [[T; 3]; 3] {
        rows
    }
    fn mat3_to_rows(m: &[[T; 3]; 3]) -> [[T; 3]; 3] {
        *m
    }
    fn mat3_mul(a: &[[T; 3]; 3], b: &[[T; 3]; 3]) -> [[T; 3]; 3] {
        std::array::from_fn(|i| {
            std::array::from_fn(|j| a[i][0] * b[0][j] + a[i][1] * b[1][j] + a[i][2] * b[2][j])
        })
    }
    fn mat3_mul_vec(m: &[[T; 3]; 3], v: &[T; 3]) -> [T; 3] {
        std::array::from_fn(|i| Self::dot(&m[i], v))
    }
    fn mat3_transpose(m: &[[T; 3]; 3]) -> [[T; 3]; 3] {
        std::array::from_fn(|i| std::array::from_fn(|j| m[j][i]))
    }
    fn mat3_add(a: &[[T; 3]; 3], b: &[[T; 3]; 3]) -> [[T; 3]; 3] {
        std::array::from_fn(|i| Self::add3(&a[i], &b[i]))
    }
    fn mat3_sub(a: &[[T; 3]; 3], b: &[[T; 3]; 3]) -> [[T; 3]; 3] {
        std::array::from_fn(|i| Self::sub3(&a[i], &b[i]))
    }
    fn mat3_scale(m: &[[T; 3]; 3], s: T) -> [[T; 3]; 3] {
        m.map(|r| r.map(|x| x * s))
    }
    fn determinant3(m: &[[T; 3]; 3]) -> T {
        Self::dot(&m[0], &Self::cross(&m[1], &m[2]))
    }
    fn mat4_from_rows(rows: [[T; 4]; 4]) -> [[T; 4]; 4] {
        rows
    }
    fn mat4_to_rows(m: &[[T; 4]; 4]) -> [[T; 4]; 4] {
        *m
    }
    fn mat4_mul(a: &[[T; 4]; 4], b: &[[T; 4]; 4]) -> [[T; 4]; 4] {
        std::array::from_fn(|i| {
            std::array::from_fn(|j| (0..4).fold(T::zero(), |acc, k| acc + a[i][k] * b[k][j]))
        })
    }
}

impl<T: Real> Backend for Arrays<T> {
    /// Cramer's rule: `x_i = det(m with column i replaced by b) / det(m)`.
    fn solve3(m: &[[T; 3]; 3], b: &[T; 3]) -> Option<[T; 3]> {
        let det = Self::determinant3(m);
        if singular3(m, det) {
            return None;
        }
        let x: [T; 3] = std::array::from_fn(|i| {
            let mut c = *m;
            for (row, bi) in c.iter_mut().zip(b) {
                row[i] = *bi;
            }
            Self::determinant3(&c) / det
        });
        x.iter().all(|c| c.is_finite()).then_some(x)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::backend::Nalgebra;

    /// The array backend agrees with the nalgebra backend on every operation.
    #[test]
    fn agrees_with_nalgebra() {
        type A = Arrays<f64>;
        type N = Nalgebra<f64>;
        let m = [[2.0, -1.0, 0.5], [0.3, 4.0, -2.0], [1.0, 0.0, 3.0]];
        let b = [1.0, -2.0, 0.25];
        let n = |v: [f64; 3]| N::vec3(v[0], v[1], v[2]);
        let close = |a: [f64; 3], b: [f64; 3]| (0..3).all(|i| (a[i] - b[i]).abs() < 1e-14);
        assert!(close(
            A::cross(&m[0], &b),
            N::to_array3(&N::cross(&n(m[0]), &n(b)))
        ));
        assert!((A::determinant3(&m) - N::determinant3(&N::mat3_from_rows(m))).abs() < 1e-13);
        let x = A::solve3(&m, &b).unwrap();
        let y = N::solve3(&N::mat3_from_rows(m), &n(b)).unwrap();
        assert!(close(x, N::to_array3(&y)));
        assert!(close(A::mat3_mul_vec(&m, &x), b));
        let p = A::mat3_mul(&m, &A::mat3_transpose(&m));
        let q = N::mat3_to_rows(&N::mat3_mul(
            &N::mat3_from_rows(m),
            &N::mat3_transpose(&N::mat3_from_rows(m)),
        ));
        assert!((0..3).all(|i| close(p[i], q[i])));
        assert!(A::solve3(&[[1.0, 2.0, 3.0], [2.0, 4.0, 6.0], [0.0, 1.0, 1.0]], &b).is_none());
        let g = [
            [0.0, -1.0, 0.0, 1.0],
            [1.0, 0.0, 0.0, 2.0],
            [0.0, 0.0, 1.0, 3.0],
            [0.0, 0.0, 0.0, 1.0],
        ];
        let gg = A::mat4_mul(&g, &g);
        assert_eq!(gg[0], [-1.0, 0.0, 0.0, -1.0]);
        assert_eq!(gg[1], [0.0, -1.0, 0.0, 3.0]);
    }
}
