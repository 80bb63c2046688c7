//! Why a traction table was refused: the defect, with the row it is in.

use std::path::PathBuf;

/// A table that cannot be a traction law. Rows are counted from 1 among the
/// data rows (row `r` is line `r + 1` of a file with one header line and
/// no comment lines).
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum TableDefect {
    /// The file could not be read.
    #[error("cannot be read: {0}")]
    Io(String),
    /// The header names no known pair of columns.
    #[error("header {found:?} is not `G,t` (the paper's scaling) or `g_m,traction_Pa` (SI)")]
    Header {
        /// The header as read.
        found: String,
    },
    /// A row is not two numbers.
    #[error("row {row}: {text:?} is not two numbers")]
    Parse {
        /// The row.
        row: usize,
        /// What it holds.
        text: String,
    },
    /// A value is NaN or infinite.
    #[error("row {row}: {column} = {value} is not finite")]
    NotFinite {
        /// The row.
        row: usize,
        /// Its column's name.
        column: &'static str,
        /// The value.
        value: f64,
    },
    /// Too few rows for the interpolant.
    #[error("{rows} rows; a table needs at least {min}")]
    TooFewRows {
        /// Rows found.
        rows: usize,
        /// Rows needed.
        min: usize,
    },
    /// The gaps do not increase strictly, or the first is not positive.
    #[error("row {row}: gap {gap} does not increase from the row before ({previous}), from 0 for the first")]
    NotIncreasing {
        /// The row.
        row: usize,
        /// Its gap.
        gap: f64,
        /// The gap of the row before (0 for the first row).
        previous: f64,
    },
    /// The traction is never repulsive, or never turns attractive.
    #[error("the traction does not change sign from repulsive (negative) to attractive: no zero crossing to define z0")]
    NoZeroCrossing,
    /// The traction turns repulsive again after its zero crossing.
    #[error("row {row}: traction {traction} is not attractive after the zero crossing at row {crossing}")]
    SecondZeroCrossing {
        /// The row.
        row: usize,
        /// Its traction.
        traction: f64,
        /// The first attractive row.
        crossing: usize,
    },
    /// The attractive traction has no maximum before the last row.
    #[error("the traction has no maximum: it rises to the last row")]
    NoMaximum,
    /// The tail matched to the last rows does not make the work finite.
    #[error("the tail matched to the last rows falls like G^-{exponent}; the work of separation needs an exponent above 1 (extend the table)")]
    TailDiverges {
        /// The tail's exponent (NaN if no tail matches).
        exponent: f64,
    },
}

/// A [`TableDefect`] of the file `file`.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error("traction table {}: {defect}", file.display())]
pub struct TableError {
    /// The file.
    pub file: PathBuf,
    /// What is wrong with it.
    pub defect: TableDefect,
}
