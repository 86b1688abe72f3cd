//! The experiments behind `screwkin reproduce`: each computes a table from the library and
//! committed reference data. Downstream of everything else; nothing imports from here.

/// `println!` that never panics: a closed or broken standard output ends the output quietly
/// (the command line must not exit 101 when its reader goes away).
macro_rules! outln {
    ($($t:tt)*) => {{
        use std::io::Write as _;
        let _ = writeln!(std::io::stdout(), $($t)*);
    }};
}

/// `print!` that never panics (see `outln!`).
macro_rules! out {
    ($($t:tt)*) => {{
        use std::io::Write as _;
        let _ = write!(std::io::stdout(), $($t)*);
    }};
}

/// `eprintln!` that never panics (see `outln!`).
macro_rules! errln {
    ($($t:tt)*) => {{
        use std::io::Write as _;
        let _ = writeln!(std::io::stderr(), $($t)*);
    }};
}

pub mod cli;
pub mod figures;
pub mod floors;
pub mod flops;
pub mod ik_bench;
pub mod ik_comparison;
pub mod peer_agreement;
pub mod real_robots;
pub mod reproduce;
pub mod robustness;
pub mod scenes;
pub mod thesis_data;
pub mod thesis_tables;
pub mod walk_table;

/// What can go wrong while running an experiment.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum ExperimentError {
    /// A file could not be read or written.
    #[error("{path}: {source}")]
    Io {
        /// The file.
        path: String,
        /// The I/O error.
        source: std::io::Error,
    },
    /// Reference data is not valid JSON.
    #[error("reference data is not valid JSON: {0}")]
    Json(#[from] serde_json::Error),
    /// Reference data lacks a field or has one of the wrong shape.
    #[error("reference data: {0}")]
    Malformed(String),
    /// A figure could not be drawn or written.
    #[error("figure: {0}")]
    Figure(String),
    /// An input of an experiment that a user gives (an option's value, a peer's file) is
    /// not valid: the message names it and says what would be.
    #[error("{0}")]
    Input(String),
    /// A library call rejected reference data.
    #[error("reference data rejected: {0}")]
    Rejected(#[from] screwkin::Error),
}
