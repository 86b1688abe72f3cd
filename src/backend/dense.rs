//! Small dense matrices of any size, for the IK methods' Jacobians (row-major `Vec`s in,
//! `Vec`s out), on nalgebra's SVD and Cholesky; and (feature `faer`) the same two solves on
//! faer's, in `faer_dense`, so that the two libraries can be compared on the same chains
//! (`benches/scaling.rs`; the module is public only with the feature `internals`, not part of
//! the library's API); the Newton and DLS steps ([`least_squares_step`], [`damped_step`])
//! take faer's from the sizes where it was measured faster.

use nalgebra::DMatrix;

fn to_matrix(rows: &[Vec<f64>]) -> Option<DMatrix<f64>> {
    let r = rows.len();
    let c = rows.first().map_or(0, Vec::len);
    if r == 0 || c == 0 || rows.iter().any(|row| row.len() != c) {
        return None;
    }
    Some(DMatrix::from_fn(r, c, |i, j| rows[i][j]))
}

/// The least-squares solution `x = A⁺ b` of `A x = b` by the SVD pseudo-inverse, with
/// singular values below `rcond` times the largest treated as zero. `None` for empty or
/// ragged input, a wrong length of `b`, a negative or non-finite `rcond` (as
/// `faer_dense::pseudo_inverse_solve`), or a non-finite result.
pub fn pseudo_inverse_solve(a: &[Vec<f64>], b: &[f64], rcond: f64) -> Option<Vec<f64>> {
    let m = to_matrix(a)?;
    if b.len() != m.nrows() || !(rcond >= 0.0 && rcond.is_finite()) {
        return None;
    }
    let svd = m.svd(true, true);
    let max = svd.singular_values.iter().copied().fold(0.0, f64::max);
    let x = svd
        .solve(&nalgebra::DVector::from_column_slice(b), rcond * max)
        .ok()?;
    let out: Vec<f64> = x.iter().copied().collect();
    out.iter().all(|v| v.is_finite()).then_some(out)
}

/// The damped least-squares step `x = A^T (A A^T + lambda^2 I)⁻¹ b` (Levenberg; Wampler
/// 1986), by a Cholesky factorisation. `None` for bad input or a non-finite result.
pub fn damped_least_squares(a: &[Vec<f64>], b: &[f64], lambda: f64) -> Option<Vec<f64>> {
    let m = to_matrix(a)?;
    if b.len() != m.nrows() {
        return None;
    }
    let n = m.nrows();
    let g = &m * m.transpose() + DMatrix::identity(n, n) * (lambda * lambda);
    let y = g
        .cholesky()?
        .solve(&nalgebra::DVector::from_column_slice(b));
    let x = m.transpose() * y;
    let out: Vec<f64> = x.iter().copied().collect();
    out.iter().all(|v| v.is_finite()).then_some(out)
}

/// From this many columns (joints) [`least_squares_step`] uses faer's SVD pseudo-inverse
/// (with the `faer` feature) rather than nalgebra's: the crossover measured on the 6 x n
/// spatial Jacobians of `benches/scaling.rs` (groups `scaling pinv` and `crossover pinv`),
/// where the two take about the same time; above it faer's is faster, below it nalgebra's.
/// The crossover moves with the machine; `docs/performance.md` has the current figures.
#[cfg_attr(not(feature = "faer"), allow(dead_code))]
pub const FAER_PSEUDO_INVERSE_FROM_COLUMNS: usize = 80;

/// From this many columns [`damped_step`] uses faer's Cholesky rather than nalgebra's: the
/// crossover of the same benches (groups `scaling dls faer` / `nalgebra` and
/// `crossover dls`).
///
/// Both crossovers were measured on the 6 x n Jacobians of pose tasks; a position task's
/// are 3 x n. With the `faer` feature off (the default) the steps are nalgebra's at every
/// size.
#[cfg_attr(not(feature = "faer"), allow(dead_code))]
pub const FAER_DAMPED_FROM_COLUMNS: usize = 640;

/// [`pseudo_inverse_solve`] on the library that is faster for the size: faer's
/// (`faer_dense::pseudo_inverse_solve`) from [`FAER_PSEUDO_INVERSE_FROM_COLUMNS`]
/// columns when the `faer` feature is on, nalgebra's otherwise. The Newton step's solve.
pub fn least_squares_step(a: &[Vec<f64>], b: &[f64], rcond: f64) -> Option<Vec<f64>> {
    #[cfg(feature = "faer")]
    if a.first().map_or(0, Vec::len) >= FAER_PSEUDO_INVERSE_FROM_COLUMNS {
        return faer_dense::pseudo_inverse_solve(a, b, rcond);
    }
    pseudo_inverse_solve(a, b, rcond)
}

/// [`damped_least_squares`] on the library that is faster for the size: faer's
/// (`faer_dense::damped_least_squares`) from [`FAER_DAMPED_FROM_COLUMNS`] columns when the
/// `faer` feature is on, nalgebra's otherwise. The DLS step's solve.
pub fn damped_step(a: &[Vec<f64>], b: &[f64], lambda: f64) -> Option<Vec<f64>> {
    #[cfg(feature = "faer")]
    if a.first().map_or(0, Vec::len) >= FAER_DAMPED_FROM_COLUMNS {
        return faer_dense::damped_least_squares(a, b, lambda);
    }
    damped_least_squares(a, b, lambda)
}

/// The solves of the module on faer's thin SVD and Cholesky (LLT) factorisations, with the
/// same contracts as [`pseudo_inverse_solve`] and [`damped_least_squares`].
#[cfg(feature = "faer")]
pub mod faer_dense {
    use faer::linalg::solvers::Solve;
    use faer::{Col, Mat, Side};

    fn to_matrix(rows: &[Vec<f64>]) -> Option<Mat<f64>> {
        let r = rows.len();
        let c = rows.first().map_or(0, Vec::len);
        if r == 0 || c == 0 || rows.iter().any(|row| row.len() != c) {
            return None;
        }
        Some(Mat::from_fn(r, c, |i, j| rows[i][j]))
    }

    fn finite(x: Vec<f64>) -> Option<Vec<f64>> {
        x.iter().all(|v| v.is_finite()).then_some(x)
    }

    /// [`super::pseudo_inverse_solve`] on faer: `x = V S⁺ U^T b` from the thin SVD, with
    /// singular values below `rcond` times the largest treated as zero. `None` also for a
    /// negative or non-finite `rcond`.
    pub fn pseudo_inverse_solve(a: &[Vec<f64>], b: &[f64], rcond: f64) -> Option<Vec<f64>> {
        let m = to_matrix(a)?;
        if b.len() != m.nrows() {
            return None;
        }
        if !(rcond >= 0.0 && rcond.is_finite()) {
            return None;
        }
        let svd = m.thin_svd().ok()?;
        let s = svd.S().column_vector();
        let max = s.iter().copied().fold(0.0, f64::max);
        let cut = rcond * max;
        let (u, v) = (svd.U(), svd.V());
        let b = Col::from_fn(b.len(), |i| b[i]);
        // y = S⁺ U^T b, then x = V y.
        let utb = u.transpose() * &b;
        let y = Col::from_fn(s.nrows(), |k| if s[k] > cut { utb[k] / s[k] } else { 0.0 });
        let x = v * &y;
        finite((0..x.nrows()).map(|i| x[i]).collect())
    }

    /// [`super::damped_least_squares`] on faer: `x = A^T (A A^T + lambda^2 I)⁻¹ b` by a
    /// Cholesky factorisation.
    pub fn damped_least_squares(a: &[Vec<f64>], b: &[f64], lambda: f64) -> Option<Vec<f64>> {
        let m = to_matrix(a)?;
        if b.len() != m.nrows() {
            return None;
        }
        let n = m.nrows();
        let g = &m * m.transpose() + Mat::<f64>::identity(n, n) * faer::Scale(lambda * lambda);
        let y = g.llt(Side::Lower).ok()?.solve(Col::from_fn(n, |i| b[i]));
        let x = m.transpose() * &y;
        finite((0..x.nrows()).map(|i| x[i]).collect())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pseudo_inverse_of_a_wide_matrix_gives_the_minimum_norm_solution() {
        let a = vec![vec![1.0, 1.0]];
        let x = pseudo_inverse_solve(&a, &[2.0], 1e-12).unwrap();
        assert!((x[0] - 1.0).abs() < 1e-12 && (x[1] - 1.0).abs() < 1e-12);
        assert!(pseudo_inverse_solve(&a, &[1.0, 2.0], 1e-12).is_none());
        assert!(pseudo_inverse_solve(&[vec![1.0], vec![1.0, 2.0]], &[1.0, 2.0], 1e-12).is_none());
    }

    #[test]
    fn damping_shrinks_the_step() {
        let a = vec![vec![1.0, 0.0], vec![0.0, 1e-6]];
        let undamped = pseudo_inverse_solve(&a, &[1.0, 1.0], 1e-12).unwrap();
        let damped = damped_least_squares(&a, &[1.0, 1.0], 0.1).unwrap();
        assert!(undamped[1] > 1e5 && damped[1].abs() < 1e-3);
        assert!((damped[0] - 1.0 / 1.01).abs() < 1e-12);
    }

    /// faer's solves agree with nalgebra's on wide, tall and rank-deficient matrices, and
    /// refuse the same bad input.
    #[cfg(feature = "faer")]
    #[test]
    fn faer_and_nalgebra_solves_agree() {
        let cases: Vec<(Vec<Vec<f64>>, Vec<f64>)> = vec![
            (vec![vec![1.0, 1.0]], vec![2.0]),
            (
                vec![vec![1.0, 2.0, 3.0], vec![0.5, -1.0, 4.0]],
                vec![1.0, -2.0],
            ),
            (
                vec![vec![2.0, 0.0], vec![0.0, 3.0], vec![1.0, 1.0]],
                vec![1.0, 2.0, 3.0],
            ),
            // Rank 1: the second row is twice the first.
            (vec![vec![1.0, 2.0], vec![2.0, 4.0]], vec![1.0, 2.0]),
        ];
        for (a, b) in &cases {
            let (x, y) = (
                pseudo_inverse_solve(a, b, 1e-12).unwrap(),
                faer_dense::pseudo_inverse_solve(a, b, 1e-12).unwrap(),
            );
            assert!(
                x.iter().zip(&y).all(|(p, q)| (p - q).abs() < 1e-12),
                "{x:?} {y:?}"
            );
            let (x, y) = (
                damped_least_squares(a, b, 0.1).unwrap(),
                faer_dense::damped_least_squares(a, b, 0.1).unwrap(),
            );
            assert!(
                x.iter().zip(&y).all(|(p, q)| (p - q).abs() < 1e-12),
                "{x:?} {y:?}"
            );
        }
        // The minimum-norm solution of x1 + x1 = 2 is (1, 1).
        let x = faer_dense::pseudo_inverse_solve(&[vec![1.0, 1.0]], &[2.0], 1e-12).unwrap();
        assert!((x[0] - 1.0).abs() < 1e-12 && (x[1] - 1.0).abs() < 1e-12);
        assert!(
            faer_dense::pseudo_inverse_solve(&[vec![1.0], vec![1.0, 2.0]], &[1.0, 2.0], 1e-12)
                .is_none()
        );
        assert!(faer_dense::damped_least_squares(&[vec![1.0, 1.0]], &[1.0, 2.0], 0.1).is_none());
        assert!(faer_dense::pseudo_inverse_solve(&[vec![f64::NAN, 1.0]], &[1.0], 1e-12).is_none());
    }

    /// Both pseudo-inverses at their edges: rows with no entries; a cut between two singular
    /// values (1000 and 1e-3 with `rcond = 1e-5`: the cut is `rcond` times the largest,
    /// 1e-2, so the second is dropped and `x = (1, 0)` for `b = (1000, 1)`); a singular value
    /// of exactly 0 with `rcond = 0`, dropped rather than divided by; and an infinite,
    /// negative or NaN `rcond`, refused.
    #[cfg(feature = "faer")]
    #[test]
    fn the_pseudo_inverses_agree_at_their_edges() {
        type Solve = fn(&[Vec<f64>], &[f64], f64) -> Option<Vec<f64>>;
        let solves: [(&str, Solve); 2] = [
            ("nalgebra", pseudo_inverse_solve),
            ("faer", faer_dense::pseudo_inverse_solve),
        ];
        for (name, solve) in solves {
            assert!(
                solve(&[vec![], vec![]], &[1.0, 2.0], 1e-12).is_none(),
                "{name}"
            );
            let spread = vec![vec![1000.0, 0.0], vec![0.0, 1e-3]];
            let x = solve(&spread, &[1000.0, 1.0], 1e-5).unwrap();
            assert!(
                (x[0] - 1.0).abs() < 1e-12 && x[1].abs() < 1e-12,
                "{name}: {x:?}"
            );
            let x = solve(&spread, &[1000.0, 1.0], 1e-12).unwrap();
            assert!((x[1] - 1000.0).abs() < 1e-9, "{name}: {x:?}");
            let rank_one = vec![vec![1.0, 0.0], vec![0.0, 0.0]];
            let x = solve(&rank_one, &[3.0, 4.0], 0.0).unwrap();
            assert!((x[0] - 3.0).abs() < 1e-15 && x[1] == 0.0, "{name}: {x:?}");
            for rcond in [f64::INFINITY, -1.0, f64::NAN] {
                assert!(
                    solve(&rank_one, &[3.0, 4.0], rcond).is_none(),
                    "{name}: {rcond}"
                );
            }
        }
    }

    /// The Newton and DLS steps take nalgebra's solve below their crossovers and faer's from
    /// them, exactly (the two libraries round differently, so equality tells which ran).
    #[cfg(feature = "faer")]
    #[test]
    fn the_steps_take_the_library_measured_faster_for_the_size() {
        let wide = |n: usize| -> Vec<Vec<f64>> {
            (0..6)
                .map(|r| {
                    (0..n)
                        .map(|c| {
                            ((r * 7 + c * 13) % 17) as f64 / 17.0 - 0.4 + f64::from(r == c % 6)
                        })
                        .collect()
                })
                .collect()
        };
        let b = [1.0, -2.0, 0.5, 3.0, 0.25, -1.0];
        for n in [
            FAER_PSEUDO_INVERSE_FROM_COLUMNS - 1,
            FAER_PSEUDO_INVERSE_FROM_COLUMNS,
            FAER_DAMPED_FROM_COLUMNS - 1,
            FAER_DAMPED_FROM_COLUMNS,
        ] {
            let a = wide(n);
            let (na, fa) = (
                pseudo_inverse_solve(&a, &b, 1e-12).unwrap(),
                faer_dense::pseudo_inverse_solve(&a, &b, 1e-12).unwrap(),
            );
            // The check tells the libraries apart at this size: their answers differ in the
            // last bits.
            assert_ne!(na, fa, "{n} columns");
            let expected = if n >= FAER_PSEUDO_INVERSE_FROM_COLUMNS {
                &fa
            } else {
                &na
            };
            assert_eq!(
                &least_squares_step(&a, &b, 1e-12).unwrap(),
                expected,
                "{n} columns"
            );
            let (nd, fd) = (
                damped_least_squares(&a, &b, 0.1).unwrap(),
                faer_dense::damped_least_squares(&a, &b, 0.1).unwrap(),
            );
            assert_ne!(nd, fd, "{n} columns");
            let expected = if n >= FAER_DAMPED_FROM_COLUMNS {
                &fd
            } else {
                &nd
            };
            assert_eq!(&damped_step(&a, &b, 0.1).unwrap(), expected, "{n} columns");
        }
    }
}
