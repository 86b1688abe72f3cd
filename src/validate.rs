//! Input validation, in one place: finite values, unit axes, and the tolerance the
//! validating constructors accept. Every module that takes numbers from a user checks them
//! here, before any computation.

use crate::backend::{Backend, Real};
use crate::error::{Error, Result};
use num_traits::{Float, One};

/// The default tolerance of the validating constructors: `sqrt(epsilon)` (about `1.5e-8`
/// for `f64`, `3.5e-4` for `f32`). Inputs within it are accepted and re-normalised.
pub fn default_tolerance<T: Real>() -> T {
    T::EPSILON.sqrt()
}

/// Checks that every value is finite; names `what` in the error.
pub fn check_finite<T: Real>(what: &'static str, values: &[T]) -> Result<()> {
    match values.iter().find(|x| !x.is_finite()) {
        Some(x) => Err(Error::NonFinite {
            what,
            value: x.to_f64_lossless(),
        }),
        None => Ok(()),
    }
}

/// Checks that `axis` is finite and of unit length within `tolerance`, and returns it
/// re-normalised.
pub fn unit_axis<B: Backend>(
    what: &'static str,
    axis: [B::Scalar; 3],
    tolerance: B::Scalar,
) -> Result<B::Vec3> {
    check_finite(what, &axis)?;
    let v = B::vec3(axis[0], axis[1], axis[2]);
    let n = B::norm(&v);
    if n <= B::Scalar::EPSILON {
        return Err(Error::ZeroAxis { what });
    }
    if (n - B::Scalar::one()).abs() > tolerance {
        return Err(Error::NonUnitAxis {
            what,
            norm: n.to_f64_lossless(),
            tolerance: tolerance.to_f64_lossless(),
        });
    }
    Ok(B::scale3(&v, B::Scalar::one() / n))
}
