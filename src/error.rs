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
        "{what} contains a non-finite value ({value}); every component must be a finite number"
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
    #[error("{what} has norm {norm}, not 1 (allowed deviation {tolerance:e}); pass a unit vector")]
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
    /// An orthonormal matrix with determinant -1: a reflection, not a rotation.
    #[error(
        "the matrix is a reflection (determinant {determinant}); a rotation has determinant +1"
    )]
    Reflection {
        /// Its determinant.
        determinant: f64,
    },
    /// The bottom row of a homogeneous transform is not `[0, 0, 0, 1]`.
    #[error("the bottom row of a homogeneous transform must be [0, 0, 0, 1], found {row:?}")]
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
    #[error("joint {joint} ({name}) at {value:.4} {unit} is outside its limits [{lower:.4}, {upper:.4}] {unit}")]
    JointLimit {
        /// The joint's number, from 1.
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
    #[error("joint {joint} has invalid limits [{lower}, {upper}]; they must be finite with lower <= upper")]
    InvalidLimits {
        /// The joint's number, from 1.
        joint: usize,
        /// The lower limit.
        lower: f64,
        /// The upper limit.
        upper: f64,
    },
    /// A number outside the range it must lie in.
    #[error("{what} is {value}; it must be {valid}")]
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
}

/// Shorthand for results whose error is [`Error`].
pub type Result<T> = std::result::Result<T, Error>;
