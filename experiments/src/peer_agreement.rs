//! SE(3) exp, log, adjoint and Jacobians against the peers' reference vectors
//! (`proofs/reference/se3_vectors.json`, written by `proofs/reference/generate_vectors.py`
//! with Pinocchio, Modern Robotics and pytransform3d).
//!
//! Tangent orders: Pinocchio's vectors are `[v; w]` like screwkin's; Modern Robotics' and
//! pytransform3d's are `[w; v]` and are converted here.

use super::ExperimentError;
use screwkin::backend::Backend;
use screwkin::lie::{LieGroup, SquareMatrix, TangentVector, SE3};
use screwkin::twist::Twist;
use serde_json::Value;

/// The worst disagreement of one quantity with one peer, over all its reference cases.
#[derive(Clone, Debug, PartialEq)]
pub struct Agreement {
    /// What was compared, for example `"exp"` or `"right Jacobian"`.
    pub quantity: &'static str,
    /// The peer that wrote the reference value.
    pub peer: &'static str,
    /// The screwkin backend.
    pub backend: &'static str,
    /// How many cases were compared.
    pub cases: usize,
    /// The largest absolute entry-wise difference.
    pub max_abs_diff: f64,
}

/// Below this rotation angle Modern Robotics' `MatrixExp6` is not compared: it forms
/// `1 - cos(theta)` directly, keeping about `16 + 2 log10(theta)` digits, and at
/// `theta = 1e-6` differs from Pinocchio and pytransform3d (which agree with each other to
/// `2e-16`) by up to `1.1e-10`. Its `Adjoint` is built from that matrix.
pub const MODERN_ROBOTICS_MIN_ANGLE: f64 = 1e-3;

fn field<'a>(v: &'a Value, key: &str) -> Result<&'a Value, ExperimentError> {
    v.get(key)
        .ok_or_else(|| ExperimentError::Malformed(format!("missing field `{key}`")))
}

fn numbers<const N: usize>(v: &Value) -> Result<[f64; N], ExperimentError> {
    let bad = || ExperimentError::Malformed(format!("expected {N} numbers, found {v}"));
    let a = v.as_array().ok_or_else(bad)?;
    if a.len() != N {
        return Err(bad());
    }
    let mut out = [0.0; N];
    for (o, x) in out.iter_mut().zip(a) {
        *o = x.as_f64().ok_or_else(bad)?;
    }
    Ok(out)
}

fn matrix<const N: usize>(v: &Value) -> Result<[[f64; N]; N], ExperimentError> {
    let bad = || ExperimentError::Malformed(format!("expected {N} rows"));
    let rows = v.as_array().ok_or_else(bad)?;
    if rows.len() != N {
        return Err(bad());
    }
    let mut out = [[0.0; N]; N];
    for (o, r) in out.iter_mut().zip(rows) {
        *o = numbers::<N>(r)?;
    }
    Ok(out)
}

fn max_diff<M: SquareMatrix<Scalar = f64>, const N: usize>(
    m: &M,
    reference: &[[f64; N]; N],
) -> f64 {
    let mut d = 0.0f64;
    for (i, row) in reference.iter().enumerate() {
        for (j, x) in row.iter().enumerate() {
            d = d.max((m.entry(i, j) - x).abs());
        }
    }
    d
}

fn max_diff6(a: [f64; 6], b: [f64; 6]) -> f64 {
    a.iter()
        .zip(b)
        .fold(0.0f64, |m, (x, y)| m.max((x - y).abs()))
}

/// A `[v; w]` 6x6 matrix written in `[w; v]` order, or back (the swap is an involution).
pub fn swap_tangent_order(m: &[[f64; 6]; 6]) -> [[f64; 6]; 6] {
    let p = |i: usize| (i + 3) % 6;
    std::array::from_fn(|i| std::array::from_fn(|j| m[p(i)][p(j)]))
}

/// Accumulates the worst difference per (quantity, peer).
struct Table<B: Backend> {
    rows: Vec<Agreement>,
    _backend: std::marker::PhantomData<B>,
}

impl<B: Backend> Table<B> {
    fn record(&mut self, quantity: &'static str, peer: &'static str, diff: f64) {
        match self
            .rows
            .iter_mut()
            .find(|r| r.quantity == quantity && r.peer == peer)
        {
            Some(r) => {
                r.cases += 1;
                r.max_abs_diff = r.max_abs_diff.max(diff);
            }
            None => self.rows.push(Agreement {
                quantity,
                peer,
                backend: B::NAME,
                cases: 1,
                max_abs_diff: diff,
            }),
        }
    }
}

/// Compares screwkin on the backend `B` with every reference value in `json` (the text of
/// `se3_vectors.json`); one row per quantity and peer.
pub fn se3_peer_agreement<B: Backend<Scalar = f64>>(
    json: &str,
) -> Result<Vec<Agreement>, ExperimentError> {
    let data: Value = serde_json::from_str(json)?;
    let mut t = Table::<B> {
        rows: Vec::new(),
        _backend: std::marker::PhantomData,
    };
    let cases = field(&data, "cases")?
        .as_array()
        .ok_or_else(|| ExperimentError::Malformed("`cases` is not a list".into()))?;
    for case in cases {
        let xi = Twist::<B>::from_vw_array(numbers::<6>(field(case, "tangent_vw")?)?);
        let g = SE3::exp(&xi);
        let m = g.to_matrix();
        let theta = xi.to_vw_array()[3..]
            .iter()
            .map(|x| x * x)
            .sum::<f64>()
            .sqrt();
        t.record(
            "exp",
            "Pinocchio",
            max_diff(&m, &matrix::<4>(field(case, "exp_pinocchio")?)?),
        );
        t.record(
            "exp",
            "pytransform3d",
            max_diff(&m, &matrix::<4>(field(case, "exp_pytransform3d")?)?),
        );
        let mr_accurate = theta == 0.0 || theta >= MODERN_ROBOTICS_MIN_ANGLE;
        if mr_accurate {
            let mr = matrix::<4>(field(case, "exp_modern_robotics")?)?;
            t.record("exp", "Modern Robotics", max_diff(&m, &mr));
        }
        // The thesis's eq. [7] on the normalised twist: an independent closed form.
        let by_eq7 = if theta > 0.0 {
            xi.scale(1.0 / theta).exp(theta)
        } else {
            xi.exp(1.0)
        };
        let pin = matrix::<4>(field(case, "exp_pinocchio")?)?;
        t.record(
            "exp by eq. [7]",
            "Pinocchio",
            max_diff(&by_eq7.to_matrix(), &pin),
        );

        let ad = g.adjoint();
        t.record(
            "adjoint",
            "Pinocchio",
            max_diff(&ad, &matrix::<6>(field(case, "adjoint_vw_pinocchio")?)?),
        );
        if mr_accurate {
            let mr = swap_tangent_order(&matrix::<6>(field(case, "adjoint_wv_modern_robotics")?)?);
            t.record("adjoint", "Modern Robotics", max_diff(&ad, &mr));
        }
        let jr = SE3::<B>::right_jacobian(&xi);
        t.record(
            "right Jacobian",
            "Pinocchio",
            max_diff(
                &jr,
                &matrix::<6>(field(case, "right_jacobian_vw_pinocchio")?)?,
            ),
        );
        let jl = swap_tangent_order(&matrix::<6>(field(
            case,
            "left_jacobian_wv_pytransform3d",
        )?)?);
        t.record(
            "left Jacobian",
            "pytransform3d",
            max_diff(&SE3::<B>::left_jacobian(&xi), &jl),
        );
        let jli = swap_tangent_order(&matrix::<6>(field(
            case,
            "left_jacobian_inverse_wv_pytransform3d",
        )?)?);
        t.record(
            "inverse left Jacobian",
            "pytransform3d",
            max_diff(&SE3::<B>::left_jacobian_inverse(&xi), &jli),
        );
    }
    let logs = field(&data, "logs")?
        .as_array()
        .ok_or_else(|| ExperimentError::Malformed("`logs` is not a list".into()))?;
    for case in logs {
        let g = SE3::<B>::from_matrix(matrix::<4>(field(case, "matrix")?)?)?;
        let log = g.log();
        t.record(
            "log",
            "Pinocchio",
            max_diff6(
                log.to_vw_array(),
                numbers::<6>(field(case, "log_vw_pinocchio")?)?,
            ),
        );
        t.record(
            "log",
            "Modern Robotics",
            max_diff6(
                log.to_wv_array(),
                numbers::<6>(field(case, "log_wv_modern_robotics")?)?,
            ),
        );
        t.record(
            "log",
            "pytransform3d",
            max_diff6(
                log.to_wv_array(),
                numbers::<6>(field(case, "log_wv_pytransform3d")?)?,
            ),
        );
        let jlog = SE3::<B>::right_jacobian_inverse(&log);
        t.record(
            "inverse right Jacobian of log",
            "Pinocchio",
            max_diff(
                &jlog,
                &matrix::<6>(field(case, "log_jacobian_vw_pinocchio")?)?,
            ),
        );
    }
    Ok(t.rows)
}

/// The rows as CSV with the header `quantity,peer,backend,cases,max_abs_diff`.
pub fn to_csv(rows: &[Agreement]) -> String {
    let mut s = String::from("quantity,peer,backend,cases,max_abs_diff\n");
    for r in rows {
        s.push_str(&format!(
            "{},{},{},{},{:e}\n",
            r.quantity, r.peer, r.backend, r.cases, r.max_abs_diff
        ));
    }
    s
}
