//! The experiments behind `screwkin reproduce`: each computes a table from the library and
//! committed reference data. Downstream of everything else; nothing imports from here.

pub mod cli;
pub mod figures;
pub mod ik_comparison;
pub mod peer_agreement;
pub mod reproduce;
pub mod robustness;
pub mod scenes;
pub mod thesis_data;
pub mod thesis_tables;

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
    /// A library call rejected reference data.
    #[error("reference data rejected: {0}")]
    Rejected(#[from] screwkin::Error),
}
