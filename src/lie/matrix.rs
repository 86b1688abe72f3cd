//! Tangent vectors and the linear maps between tangent spaces (Jacobians, adjoints), as the
//! generic law suite and the group code see them.
//!
//! [`TangentVector`] and [`SquareMatrix`] are the two small traits through which code that is
//! generic over the group (the law suite in `screwkin::testing`, geodesic interpolation)
//! reads and builds tangents and Jacobians. The concrete types are
//! [`crate::lie::SO3Tangent`] and [`crate::twist::Twist`] for tangents, and [`Mat3`],
//! [`Mat4`] and [`Mat6`] for matrices.

use crate::backend::{Field, FieldBackend, Real};
use num_traits::{Float, One, Zero};
use std::fmt::Debug;

/// A vector of a Lie algebra in coordinates: `DIM` scalars with vector-space operations.
pub trait TangentVector: Clone + Debug + Send + Sync {
    /// The scalar type.
    type Scalar: Field;
    /// The number of coordinates (the group's degrees of freedom).
    const DIM: usize;

    /// The vector whose coordinate `i` is `f(i)`.
    fn from_fn(f: impl FnMut(usize) -> Self::Scalar) -> Self;
    /// Coordinate `i`; an index `i >= DIM` gives [`Field::invalid`] (NaN for a float), never
    /// a panic.
    fn coord(&self, i: usize) -> Self::Scalar;

    /// The zero vector.
    fn zero() -> Self {
        Self::from_fn(|_| Self::Scalar::zero())
    }
    /// `self + other`.
    fn add(&self, other: &Self) -> Self {
        Self::from_fn(|i| self.coord(i) + other.coord(i))
    }
    /// `self - other`.
    fn sub(&self, other: &Self) -> Self {
        Self::from_fn(|i| self.coord(i) - other.coord(i))
    }
    /// `s self`.
    fn scale(&self, s: Self::Scalar) -> Self {
        Self::from_fn(|i| self.coord(i) * s)
    }
    /// The Euclidean norm of the coordinates.
    fn norm(&self) -> Self::Scalar
    where
        Self::Scalar: Real,
    {
        (0..Self::DIM)
            .map(|i| self.coord(i) * self.coord(i))
            .sum::<Self::Scalar>()
            .sqrt()
    }
    /// The coordinates as a vector.
    fn to_vec(&self) -> Vec<Self::Scalar> {
        (0..Self::DIM).map(|i| self.coord(i)).collect()
    }
    /// The largest absolute coordinate difference.
    fn max_abs_diff(&self, other: &Self) -> Self::Scalar
    where
        Self::Scalar: Real,
    {
        (0..Self::DIM).fold(Self::Scalar::zero(), |m, i| {
            m.max((self.coord(i) - other.coord(i)).abs())
        })
    }
}

/// A square matrix of size `DIM` with the operations the law suite needs.
pub trait SquareMatrix: Clone + Debug + Send + Sync {
    /// The scalar type.
    type Scalar: Field;
    /// Rows (= columns).
    const DIM: usize;

    /// The matrix whose entry `(i, j)` is `f(i, j)`.
    fn from_fn(f: impl FnMut(usize, usize) -> Self::Scalar) -> Self;
    /// Entry `(i, j)`; an index `>= DIM` gives [`Field::invalid`] (NaN for a float), never a
    /// panic.
    fn entry(&self, i: usize, j: usize) -> Self::Scalar;
    /// The product `self other`.
    fn mul(&self, other: &Self) -> Self {
        Self::from_fn(|i, j| {
            (0..Self::DIM)
                .map(|k| self.entry(i, k) * other.entry(k, j))
                .sum()
        })
    }
    /// The identity.
    fn identity() -> Self {
        Self::from_fn(|i, j| {
            if i == j {
                Self::Scalar::one()
            } else {
                Self::Scalar::zero()
            }
        })
    }
    /// `self - other`.
    fn sub(&self, other: &Self) -> Self {
        Self::from_fn(|i, j| self.entry(i, j) - other.entry(i, j))
    }
    /// The transpose.
    fn transpose(&self) -> Self {
        Self::from_fn(|i, j| self.entry(j, i))
    }
    /// The matrix-vector product `self v`, for a tangent vector of the same dimension.
    fn apply<V: TangentVector<Scalar = Self::Scalar>>(&self, v: &V) -> V {
        V::from_fn(|i| (0..Self::DIM).map(|j| self.entry(i, j) * v.coord(j)).sum())
    }
    /// The largest absolute entry.
    fn max_abs(&self) -> Self::Scalar
    where
        Self::Scalar: Real,
    {
        let mut m = Self::Scalar::zero();
        for i in 0..Self::DIM {
            for j in 0..Self::DIM {
                m = m.max(self.entry(i, j).abs());
            }
        }
        m
    }
    /// The largest absolute entry-wise difference.
    fn max_abs_diff(&self, other: &Self) -> Self::Scalar
    where
        Self::Scalar: Real,
    {
        self.sub(other).max_abs()
    }
    /// The rows, as nested vectors (for printing and serialisation).
    fn to_rows(&self) -> Vec<Vec<Self::Scalar>> {
        (0..Self::DIM)
            .map(|i| (0..Self::DIM).map(|j| self.entry(i, j)).collect())
            .collect()
    }
}

/// A 3x3 matrix of the backend `B`: the SO(3) Jacobians and adjoints, and the elements of
/// so(3).
#[derive(Clone, Debug, PartialEq)]
pub struct Mat3<B: FieldBackend>(pub B::Mat3);

/// A 4x4 matrix of the backend `B`: homogeneous transforms and the elements of se(3).
#[derive(Clone, Debug, PartialEq)]
pub struct Mat4<B: FieldBackend>(pub B::Mat4);

/// A 6x6 matrix as a 2x2 grid of 3x3 blocks of the backend `B`, in the tangent order
/// `[v; w]`: the SE(3) Jacobians and adjoints.
///
/// `blocks[0][0]` maps `v` to `v`, `blocks[0][1]` maps `w` to `v`, `blocks[1][0]` maps `v`
/// to `w`, `blocks[1][1]` maps `w` to `w`.
#[derive(Clone, Debug, PartialEq)]
pub struct Mat6<B: FieldBackend> {
    /// The four 3x3 blocks, row-major.
    pub blocks: [[B::Mat3; 2]; 2],
}

impl<B: FieldBackend> Mat3<B> {
    /// The matrix with the given rows.
    pub fn from_rows(rows: [[B::Scalar; 3]; 3]) -> Self {
        Mat3(B::mat3_from_rows(rows))
    }
    /// The rows.
    pub fn rows(&self) -> [[B::Scalar; 3]; 3] {
        B::mat3_to_rows(&self.0)
    }
}

impl<B: FieldBackend> Mat4<B> {
    /// The matrix with the given rows.
    pub fn from_rows(rows: [[B::Scalar; 4]; 4]) -> Self {
        Mat4(B::mat4_from_rows(rows))
    }
    /// The rows.
    pub fn rows(&self) -> [[B::Scalar; 4]; 4] {
        B::mat4_to_rows(&self.0)
    }
}

impl<B: FieldBackend> Mat6<B> {
    /// The block matrix `[[a, b], [c, d]]`.
    pub fn from_blocks(a: B::Mat3, b: B::Mat3, c: B::Mat3, d: B::Mat3) -> Self {
        Mat6 {
            blocks: [[a, b], [c, d]],
        }
    }
    /// The block-upper-triangular matrix `[[a, b], [0, a]]`, the shape of every SE(3)
    /// adjoint and Jacobian.
    pub fn upper(a: B::Mat3, b: B::Mat3) -> Self {
        let zero = B::mat3_scale(&a, B::Scalar::zero());
        Self::from_blocks(a.clone(), b, zero, a)
    }
}

/// `m v` from the rows of `m`, read once: `(m v)_i = sum_j m_ij v_j`, summed in the order of
/// [`SquareMatrix::apply`]'s default (so the same result to the bit), which reads the matrix
/// again for every entry. A row `i >= rows.len()` gives [`Field::invalid`] (NaN for a float,
/// as the default; for a dual number, NaN with derivative 0).
fn apply_rows<S: Field, V: TangentVector<Scalar = S>, const N: usize>(rows: &[[S; N]], v: &V) -> V {
    let x: [S; N] = std::array::from_fn(|j| v.coord(j));
    V::from_fn(|i| {
        rows.get(i).map_or_else(S::invalid, |row| {
            row.iter().zip(&x).map(|(m, x)| *m * *x).sum()
        })
    })
}

impl<B: FieldBackend> SquareMatrix for Mat3<B> {
    type Scalar = B::Scalar;
    const DIM: usize = 3;
    fn from_fn(mut f: impl FnMut(usize, usize) -> B::Scalar) -> Self {
        Mat3(B::mat3_from_rows(std::array::from_fn(|i| {
            std::array::from_fn(|j| f(i, j))
        })))
    }
    fn entry(&self, i: usize, j: usize) -> B::Scalar {
        let rows = B::mat3_to_rows(&self.0);
        rows.get(i)
            .and_then(|r| r.get(j))
            .copied()
            .unwrap_or_else(B::Scalar::invalid)
    }
    fn mul(&self, other: &Self) -> Self {
        Mat3(B::mat3_mul(&self.0, &other.0))
    }
    fn apply<V: TangentVector<Scalar = B::Scalar>>(&self, v: &V) -> V {
        apply_rows(&self.rows(), v)
    }
    fn identity() -> Self {
        Mat3(B::mat3_identity())
    }
    fn sub(&self, other: &Self) -> Self {
        Mat3(B::mat3_sub(&self.0, &other.0))
    }
    fn transpose(&self) -> Self {
        Mat3(B::mat3_transpose(&self.0))
    }
}

impl<B: FieldBackend> SquareMatrix for Mat4<B> {
    type Scalar = B::Scalar;
    const DIM: usize = 4;
    fn from_fn(mut f: impl FnMut(usize, usize) -> B::Scalar) -> Self {
        Mat4(B::mat4_from_rows(std::array::from_fn(|i| {
            std::array::from_fn(|j| f(i, j))
        })))
    }
    fn entry(&self, i: usize, j: usize) -> B::Scalar {
        let rows = B::mat4_to_rows(&self.0);
        rows.get(i)
            .and_then(|r| r.get(j))
            .copied()
            .unwrap_or_else(B::Scalar::invalid)
    }
    fn mul(&self, other: &Self) -> Self {
        Mat4(B::mat4_mul(&self.0, &other.0))
    }
    fn apply<V: TangentVector<Scalar = B::Scalar>>(&self, v: &V) -> V {
        apply_rows(&self.rows(), v)
    }
}

impl<B: FieldBackend> SquareMatrix for Mat6<B> {
    type Scalar = B::Scalar;
    const DIM: usize = 6;
    fn from_fn(mut f: impl FnMut(usize, usize) -> B::Scalar) -> Self {
        let mut block = |bi: usize, bj: usize| {
            B::mat3_from_rows(std::array::from_fn(|i| {
                std::array::from_fn(|j| f(3 * bi + i, 3 * bj + j))
            }))
        };
        let (a, b, c, d) = (block(0, 0), block(0, 1), block(1, 0), block(1, 1));
        Self::from_blocks(a, b, c, d)
    }
    fn entry(&self, i: usize, j: usize) -> B::Scalar {
        if i >= 6 || j >= 6 {
            return B::Scalar::invalid();
        }
        B::mat3_to_rows(&self.blocks[i / 3][j / 3])[i % 3][j % 3]
    }
    fn mul(&self, o: &Self) -> Self {
        let p = |i: usize, j: usize| {
            B::mat3_add(
                &B::mat3_mul(&self.blocks[i][0], &o.blocks[0][j]),
                &B::mat3_mul(&self.blocks[i][1], &o.blocks[1][j]),
            )
        };
        Self::from_blocks(p(0, 0), p(0, 1), p(1, 0), p(1, 1))
    }
    /// The matrix-vector product `self v`: the default's sums, from each block's rows read
    /// once (the adjoint's action on a twist, in every Jacobian and rebasing, is this).
    fn apply<V: TangentVector<Scalar = B::Scalar>>(&self, v: &V) -> V {
        let [[a, b], [c, d]] = self
            .blocks
            .each_ref()
            .map(|r| r.each_ref().map(B::mat3_to_rows));
        let rows: [[B::Scalar; 6]; 6] = std::array::from_fn(|i| {
            let (left, right) = if i < 3 {
                (&a[i], &b[i])
            } else {
                (&c[i - 3], &d[i - 3])
            };
            std::array::from_fn(|j| if j < 3 { left[j] } else { right[j - 3] })
        });
        apply_rows(&rows, v)
    }
}
