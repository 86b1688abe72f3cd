//! Small dense matrices of any size, for the IK methods' Jacobians (row-major `Vec`s in,
//! `Vec`s out), on nalgebra's SVD and Cholesky.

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
/// ragged input, a wrong length of `b`, or a non-finite result.
pub fn pseudo_inverse_solve(a: &[Vec<f64>], b: &[f64], rcond: f64) -> Option<Vec<f64>> {
    let m = to_matrix(a)?;
    if b.len() != m.nrows() {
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
}
