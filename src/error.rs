//! The typed errors of screwkin: every invalid input gets one, and its message says what was
//! wrong and what would be valid.

/// Everything that can be wrong with an input to screwkin.
///
/// Values are reported as `f64` whatever the scalar type, so that the error type does not
/// depend on it.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// A component is NaN or infinite.
    #[error(
        "{what} contains a non-finite value ({}); every component must be a finite number", Readable(*.value)
    )]
    NonFinite {
        /// Which input.
        what: &'static str,
        /// The offending value.
        value: f64,
    },
    /// A direction vector is zero (or too short to normalise).
    #[error("{what} is the zero vector; it must be a unit vector (norm 1)")]
    ZeroAxis {
        /// Which input.
        what: &'static str,
    },
    /// A direction vector is not of unit length.
    #[error("{what} has norm {}, not 1 (allowed deviation {tolerance:e}); pass a unit vector", Readable(*.norm))]
    NonUnitAxis {
        /// Which input.
        what: &'static str,
        /// Its norm.
        norm: f64,
        /// The allowed `|norm - 1|`.
        tolerance: f64,
    },
    /// A matrix that should be a rotation is not orthonormal.
    #[error(
        "the matrix is not a rotation: max |R^T R - I| = {deviation:e} exceeds {tolerance:e}; \
         a rotation matrix has orthonormal columns"
    )]
    NotOrthonormal {
        /// The largest entry of `|R^T R - I|`.
        deviation: f64,
        /// The allowed deviation.
        tolerance: f64,
    },
    /// A matrix with determinant at most 0: a reflection (determinant -1), or a singular
    /// matrix that a loose orthonormality tolerance let through; not a rotation.
    #[error(
        "the matrix is not a rotation (determinant {}, a reflection or singular); a rotation has determinant +1", Readable(*.determinant)
    )]
    Reflection {
        /// Its determinant.
        determinant: f64,
    },
    /// The bottom row of a homogeneous transform is not `[0, 0, 0, 1]`.
    #[error("the bottom row of a homogeneous transform must be [0, 0, 0, 1], found [{}, {}, {}, {}]", Readable(.row[0]), Readable(.row[1]), Readable(.row[2]), Readable(.row[3]))]
    NotHomogeneous {
        /// The bottom row found.
        row: [f64; 4],
    },
    /// A list has the wrong number of entries.
    #[error("expected {expected} {what}, got {got}")]
    WrongCount {
        /// What was counted.
        what: &'static str,
        /// How many are needed.
        expected: usize,
        /// How many were given.
        got: usize,
    },
    /// A subproblem of two rotations was given parallel axes.
    #[error("the two rotation axes are parallel (|w1 x w2| = {sine:e}); the subproblem needs axes that intersect at one point")]
    ParallelAxes {
        /// `|w1 x w2|`.
        sine: f64,
    },
    /// A subproblem of two rotations was given axes that do not meet.
    #[error("the two rotation axes do not intersect (they pass {distance:e} apart); the subproblem needs axes that meet at a point")]
    AxesDoNotIntersect {
        /// The distance between the two lines.
        distance: f64,
    },
    /// A rotation subproblem was given a twist without rotation.
    #[error("the twist has no rotation (w = 0); a rotation subproblem needs a revolute twist with a unit axis")]
    NotRevolute,
    /// A joint angle outside its limits.
    #[error("joint {joint} ({name}) at {} {unit} is outside its limits [{lower:.4}, {upper:.4}] {unit}", Fixed4(*.value))]
    JointLimit {
        /// The joint's index in the chain, from 0 (as everywhere in the library).
        joint: usize,
        /// The joint's name.
        name: String,
        /// The joint's value, in `unit`.
        value: f64,
        /// The lower limit, in `unit`.
        lower: f64,
        /// The upper limit, in `unit`.
        upper: f64,
        /// `"deg"` for a revolute joint (angles shown in degrees), `"length units"` for a
        /// prismatic one (displacements in the model's length unit).
        unit: &'static str,
    },
    /// Joint limits with the lower limit above the upper one, or not finite.
    #[error("joint {joint} has invalid limits [{}, {}]; they must be finite with lower <= upper", Readable(*.lower), Readable(*.upper))]
    InvalidLimits {
        /// The joint's index in the chain, from 0.
        joint: usize,
        /// The lower limit.
        lower: f64,
        /// The upper limit.
        upper: f64,
    },
    /// A length or angle so large that the computation would overflow or lose all precision
    /// (see [`crate::validate`] for the domain).
    #[error("{what} contains {}, beyond the domain |x| <= {limit:e} {unit}; {why}", Readable(*.value))]
    OutOfDomain {
        /// Which input.
        what: &'static str,
        /// The offending value.
        value: f64,
        /// The largest magnitude accepted.
        limit: f64,
        /// The unit of the limit.
        unit: &'static str,
        /// Why the domain is bounded.
        why: &'static str,
    },
    /// A number outside the range it must lie in.
    #[error("{what} is {}; it must be {valid}", Readable(*.value))]
    OutOfRange {
        /// Which input.
        what: &'static str,
        /// The value given.
        value: f64,
        /// The valid range, in words.
        valid: &'static str,
    },
    /// A numerical solver failed (a singular step, or the QP solver's failure status).
    #[error("the solver failed: {status}")]
    SolverFailed {
        /// What the solver reported.
        status: String,
    },
    /// A name that is not one of the known ones.
    #[error("unknown {what} `{name}`; valid: {valid}")]
    UnknownName {
        /// What was named.
        what: &'static str,
        /// The name given.
        name: String,
        /// The valid names.
        valid: String,
    },
    /// A target that no solution reaches within the joint limits.
    #[error("{what}")]
    NoSolution {
        /// What could not be reached, and where.
        what: String,
    },
    /// A robot description (URDF) that cannot be made into a serial chain.
    #[error("URDF {element}: {problem}")]
    Urdf {
        /// The element at fault, for example `joint "knee"` or `link "foot"`.
        element: String,
        /// What is wrong with it.
        problem: String,
    },
}

/// Shorthand for results whose error is [`Error`].
pub type Result<T> = std::result::Result<T, Error>;

/// A number as error messages print it: plainly when it has few digits, in scientific
/// notation when it is very large or very small (so that 1e300 prints as `1e300`, not as
/// 301 digits).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Readable(pub f64);

impl std::fmt::Display for Readable {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let x = self.0;
        if x == 0.0 || !x.is_finite() || (1e-4..1e9).contains(&x.abs()) {
            write!(f, "{x}")
        } else {
            write!(f, "{x:e}")
        }
    }
}

/// A value with four decimals when it is of ordinary size, in scientific notation otherwise.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Fixed4(pub f64);

impl std::fmt::Display for Fixed4 {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        if self.0.is_finite() && self.0.abs() < 1e9 {
            write!(f, "{:.4}", self.0)
        } else {
            write!(f, "{:.4e}", self.0)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_in_messages_are_short() {
        assert_eq!(Readable(1e300).to_string(), "1e300");
        assert_eq!(Readable(-2.5).to_string(), "-2.5");
        assert_eq!(Readable(1e-300).to_string(), "1e-300");
        assert_eq!(Readable(f64::NAN).to_string(), "NaN");
        assert_eq!(Fixed4(90.0).to_string(), "90.0000");
        assert_eq!(Fixed4(1e300).to_string(), "1.0000e300");
        let e = Error::OutOfRange {
            what: "x",
            value: 1e200,
            valid: "small",
        };
        assert!(e.to_string().len() < 40, "{e}");
    }
}
