//! The default methods of `TangentVector` and `SquareMatrix`, which a user's own tangent and
//! matrix types get (screwkin's own types override most of them): checked on minimal types
//! that implement only the required methods, against values computed by hand.

use screwkin::lie::{SquareMatrix, TangentVector};

#[derive(Clone, Debug, PartialEq)]
struct V3([f64; 3]);

impl TangentVector for V3 {
    type Scalar = f64;
    const DIM: usize = 3;
    fn from_fn(mut f: impl FnMut(usize) -> f64) -> Self {
        V3([f(0), f(1), f(2)])
    }
    fn coord(&self, i: usize) -> f64 {
        self.0.get(i).copied().unwrap_or(f64::NAN)
    }
}

#[derive(Clone, Debug, PartialEq)]
struct M3([[f64; 3]; 3]);

impl SquareMatrix for M3 {
    type Scalar = f64;
    const DIM: usize = 3;
    fn from_fn(mut f: impl FnMut(usize, usize) -> f64) -> Self {
        M3(std::array::from_fn(|i| std::array::from_fn(|j| f(i, j))))
    }
    fn entry(&self, i: usize, j: usize) -> f64 {
        self.0
            .get(i)
            .and_then(|r| r.get(j))
            .copied()
            .unwrap_or(f64::NAN)
    }
}

#[test]
fn tangent_vector_defaults() {
    let (a, b) = (V3([1.0, -2.0, 3.0]), V3([0.5, 4.0, -1.0]));
    assert_eq!(a.add(&b), V3([1.5, 2.0, 2.0]));
    assert_eq!(a.sub(&b), V3([0.5, -6.0, 4.0]));
    assert_eq!(a.scale(-2.0), V3([-2.0, 4.0, -6.0]));
    assert_eq!(V3::zero(), V3([0.0; 3]));
    assert_eq!(V3([2.0, 3.0, 6.0]).norm(), 7.0);
    assert_eq!(a.to_vec(), vec![1.0, -2.0, 3.0]);
    assert_eq!(a.max_abs_diff(&b), 6.0);
}

#[test]
fn square_matrix_defaults() {
    let a = M3([[1.0, 2.0, 0.0], [0.0, -1.0, 3.0], [4.0, 0.0, 1.0]]);
    let b = M3([[0.0, 1.0, 0.0], [2.0, 0.0, 1.0], [1.0, 1.0, -1.0]]);
    assert_eq!(
        a.mul(&b),
        M3([[4.0, 1.0, 2.0], [1.0, 3.0, -4.0], [1.0, 5.0, -1.0]])
    );
    assert_eq!(
        M3::identity(),
        M3([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]])
    );
    assert_eq!(
        a.sub(&b),
        M3([[1.0, 1.0, 0.0], [-2.0, -1.0, 2.0], [3.0, -1.0, 2.0]])
    );
    assert_eq!(
        a.transpose(),
        M3([[1.0, 0.0, 4.0], [2.0, -1.0, 0.0], [0.0, 3.0, 1.0]])
    );
    assert_eq!(a.apply(&V3([1.0, 1.0, 2.0])), V3([3.0, 5.0, 6.0]));
    assert_eq!(a.max_abs(), 4.0);
    assert_eq!(a.max_abs_diff(&b), 3.0);
    assert_eq!(a.to_rows()[1], vec![0.0, -1.0, 3.0]);
}

/// screwkin's 6x6 matrices answer an index out of range with NaN, never a panic, in either
/// index.
#[test]
fn mat6_entries_out_of_range_are_nan() {
    use screwkin::lie::SE3;
    use screwkin::prelude::Nalgebra;
    let ad = SE3::<Nalgebra<f64>>::identity().adjoint();
    assert_eq!(ad.entry(5, 5), 1.0);
    assert!(ad.entry(6, 0).is_nan());
    assert!(ad.entry(0, 6).is_nan());
    assert!(ad.entry(9, 9).is_nan());
}

#[derive(Clone, Debug, PartialEq)]
struct V4([f64; 4]);

impl TangentVector for V4 {
    type Scalar = f64;
    const DIM: usize = 4;
    fn from_fn(mut f: impl FnMut(usize) -> f64) -> Self {
        V4([f(0), f(1), f(2), f(3)])
    }
    fn coord(&self, i: usize) -> f64 {
        self.0.get(i).copied().unwrap_or(f64::NAN)
    }
}

/// A matrix of screwkin's read through `entry` alone, so that its `apply` is the trait's
/// own default (whatever that default becomes), not screwkin's override.
#[derive(Clone, Debug)]
struct Entries<M>(M);

impl<M: SquareMatrix> SquareMatrix for Entries<M> {
    type Scalar = M::Scalar;
    const DIM: usize = M::DIM;
    fn from_fn(f: impl FnMut(usize, usize) -> M::Scalar) -> Self {
        Entries(M::from_fn(f))
    }
    fn entry(&self, i: usize, j: usize) -> M::Scalar {
        self.0.entry(i, j)
    }
}

/// `m v` by the trait's default `apply`.
fn by_entries<M: SquareMatrix<Scalar = f64>, V: TangentVector<Scalar = f64>>(m: &M, v: &V) -> V {
    Entries(m.clone()).apply(v)
}

/// Bit patterns, so that a result that differs in its last bit (another order of the sums)
/// or in the sign of a zero fails.
fn bits<V: TangentVector<Scalar = f64>>(v: &V) -> Vec<u64> {
    (0..V::DIM).map(|i| v.coord(i).to_bits()).collect()
}

/// screwkin's 3x3, 4x4 and 6x6 matrices override `apply` (each reads its rows once): the
/// same sums in the same order as the default, to the bit, on matrices and vectors whose
/// products round (entries of many digits, mixed signs and magnitudes).
#[test]
fn the_matrices_apply_overrides_give_the_defaults_sums_to_the_bit() {
    use screwkin::lie::matrix::{Mat3, Mat4, Mat6};
    use screwkin::lie::{SO3Tangent, Twist};
    use screwkin::prelude::Nalgebra;
    type B = Nalgebra<f64>;
    let mut state = 0x2545_f491_4f6c_dd1du64;
    let mut next = move || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        let unit = (state >> 11) as f64 / (1u64 << 53) as f64;
        (unit - 0.5) * 10f64.powi((state % 7) as i32 - 3)
    };
    for _ in 0..200 {
        let m3 = Mat3::<B>::from_fn(|_, _| next());
        let v3 = SO3Tangent::<B>::from_fn(|_| next());
        assert_eq!(bits(&m3.apply(&v3)), bits(&by_entries(&m3, &v3)));
        let m4 = Mat4::<B>::from_fn(|_, _| next());
        let v4 = V4::from_fn(|_| next());
        assert_eq!(bits(&m4.apply(&v4)), bits(&by_entries(&m4, &v4)));
        let m6 = Mat6::<B>::from_fn(|_, _| next());
        let v6 = Twist::<B>::from_fn(|_| next());
        assert_eq!(bits(&m6.apply(&v6)), bits(&by_entries(&m6, &v6)));
    }
    // Signed zeros: every product -0 (the sums' start value shows), or of mixed signs.
    for sign in [-1.0, 1.0] {
        let m3 = Mat3::<B>::from_fn(|i, j| if (i + j) % 2 == 0 { sign * 0.0 } else { 0.0 });
        let v3 = SO3Tangent::<B>::from_fn(|j| if j == 1 { -1.0 } else { 1.0 });
        assert_eq!(bits(&m3.apply(&v3)), bits(&by_entries(&m3, &v3)));
        let m6 = Mat6::<B>::from_fn(|_, _| sign * 0.0);
        let v6 = Twist::<B>::from_fn(|_| 1.0);
        assert_eq!(bits(&m6.apply(&v6)), bits(&by_entries(&m6, &v6)));
    }
    // A vector shorter than the matrix: the missing coordinates are NaN, as in the default.
    let m6 = Mat6::<B>::from_fn(|i, j| (i * 6 + j) as f64);
    assert!(m6.apply(&V3([1.0, 2.0, 3.0])).0.iter().all(|x| x.is_nan()));
    assert!(by_entries(&m6, &V3([1.0, 2.0, 3.0]))
        .0
        .iter()
        .all(|x| x.is_nan()));
    // A vector longer than the matrix: the rows past it are NaN, as in the default.
    let m3 = Mat3::<B>::from_fn(|i, j| (i * 3 + j) as f64);
    let v6 = Twist::<B>::from_fn(|j| j as f64 + 1.0);
    let (ours, default) = (m3.apply(&v6), by_entries(&m3, &v6));
    for i in 0..6 {
        if i < 3 {
            assert_eq!(ours.coord(i).to_bits(), default.coord(i).to_bits(), "{i}");
        } else {
            assert!(ours.coord(i).is_nan() && default.coord(i).is_nan(), "{i}");
        }
    }
}
