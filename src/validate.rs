//! Input validation, in one place: finite values, unit axes, the domain of lengths and
//! angles, and the tolerance the validating constructors accept. Every module that takes
//! numbers from a user checks them here, before any computation.
//!
//! # The domain
//!
//! - Lengths (points, translations, twists' linear parts, targets, distances, prismatic
//!   joint values): finite with `|x| <= MAX_LENGTH = 1e9` model units. Their products
//!   (norms, cross products, the Jacobians) then stay below `1e18`, far from overflow.
//! - Angles (joint values of revolute joints, rotation angles and rotation vectors):
//!   finite with `|theta| <= MAX_ANGLE = 1e6` rad (about 160,000 turns). The spacing of
//!   `f64` there is `1.2e-10` rad, so `sin` and `cos` still carry nine digits; at `1e300`
//!   they would carry none.
//!
//! A value outside is an [`Error::OutOfDomain`], never a silently meaningless result.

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

/// The largest magnitude of a length the library accepts (model units).
pub const MAX_LENGTH: f64 = 1e9;

/// The largest magnitude of an angle the library accepts (radians).
pub const MAX_ANGLE: f64 = 1e6;

/// The largest magnitude of a point the subproblems accept (model units): a thousand times
/// [`MAX_LENGTH`], since the IK methods hand them points derived from targets and joint
/// points that are each within [`MAX_LENGTH`] (a target's distance plus a leg's offsets).
pub const SUBPROBLEM_MAX_LENGTH: f64 = 1e12;

/// Checks that every value is a finite length within [`MAX_LENGTH`].
pub fn check_lengths<T: Real>(what: &'static str, values: &[T]) -> Result<()> {
    check_lengths_within(what, values, MAX_LENGTH)
}

/// Whether every value is finite with magnitude at most `limit`: the common case of
/// [`check_lengths_within`] and [`check_angles`], told without a branch per value (those then
/// return at once; otherwise they look for the value to report, as before).
#[inline]
fn all_finite_within<T: Real>(values: &[T], limit: T) -> bool {
    values
        .iter()
        .fold(true, |ok, x| ok & x.is_finite_within(limit))
}

/// Checks that every value is a finite length within `limit`.
pub fn check_lengths_within<T: Real>(what: &'static str, values: &[T], limit: f64) -> Result<()> {
    if all_finite_within(values, T::lit(limit)) {
        return Ok(());
    }
    check_finite(what, values)?;
    match values.iter().find(|x| x.abs() > T::lit(limit)) {
        Some(x) => Err(Error::OutOfDomain {
            what,
            value: x.to_f64_lossless(),
            limit,
            unit: "length units",
            why: "larger lengths make products of lengths overflow or lose their digits",
        }),
        None => Ok(()),
    }
}

/// Checks that every value is a finite angle within [`MAX_ANGLE`] (radians).
pub fn check_angles<T: Real>(what: &'static str, values: &[T]) -> Result<()> {
    if all_finite_within(values, T::lit(MAX_ANGLE)) {
        return Ok(());
    }
    check_finite(what, values)?;
    match values.iter().find(|x| x.abs() > T::lit(MAX_ANGLE)) {
        Some(x) => Err(Error::OutOfDomain {
            what,
            value: x.to_f64_lossless(),
            limit: MAX_ANGLE,
            unit: "rad",
            why: "the sine and cosine of a larger angle keep too few digits",
        }),
        None => Ok(()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_domain_is_checked_at_its_edges() {
        assert!(check_lengths("x", &[MAX_LENGTH, -MAX_LENGTH, 0.0]).is_ok());
        let next = f64::from_bits(MAX_LENGTH.to_bits() + 1);
        assert!(matches!(
            check_lengths("x", &[next]),
            Err(Error::OutOfDomain { .. })
        ));
        assert!(matches!(
            check_lengths("x", &[f64::NAN]),
            Err(Error::NonFinite { .. })
        ));
        assert!(check_angles("t", &[MAX_ANGLE, -MAX_ANGLE]).is_ok());
        assert!(matches!(
            check_angles("t", &[-1e300]),
            Err(Error::OutOfDomain { .. })
        ));
        assert!(check_angles::<f32>("t", &[1e6f32]).is_ok());
        assert!(check_angles::<f32>("t", &[2e6f32]).is_err());
        // Tiny values are fine.
        assert!(check_lengths("x", &[1e-300, -5e-324]).is_ok());
    }

    /// The fast test itself (its `false` only sends a check down the slow path, which gives
    /// the same answer, so the checks' results alone could not tell a wrong one).
    #[test]
    fn the_fast_test_tells_each_value_that_is_not_a_finite_one_within_the_limit() {
        assert!(all_finite_within(&[1.0, -2.0, 2.0], 2.0));
        assert!(all_finite_within::<f64>(&[], 2.0));
        for bad in [
            f64::NAN,
            f64::INFINITY,
            -f64::INFINITY,
            2.0f64.next_up(),
            -3.0,
        ] {
            for at in 0..3 {
                let mut values = [0.5, -1.0, 2.0];
                values[at] = bad;
                assert!(!all_finite_within(&values, 2.0), "{values:?}");
            }
        }
    }
}
