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
