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
}

/// Shorthand for results whose error is [`Error`].
pub type Result<T> = std::result::Result<T, Error>;
