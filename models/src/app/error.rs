//! What a job can fail with, split the way a caller reports it: bad input
//! (the user can fix it) or a failed computation.

use crate::error::{ModelError, ParameterError};
use crate::traction::LawSpecError;

/// Why a job produced no result.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum AppError {
    /// Conflicting or missing input, or input outside the range where the
    /// model holds (the contact line at the clamp, the force largest at the
    /// pressed-in start).
    #[error("{0}")]
    Input(String),
    /// Conflicting, missing or malformed input that names one parameter:
    /// `message` spells the parameters as the caller does
    /// ([`Spelling`](super::given::Spelling)), `parameter` is the library's
    /// name of the one at fault (a caller reports it as its own).
    #[error("{message}")]
    Named {
        /// The parameter at fault, under the library's name.
        parameter: String,
        /// The message, as the caller spells the parameters.
        message: String,
    },
    /// A parameter out of range, under the library's name (`lambda_e`,
    /// `gamma_bar`); a caller renames it to what its user wrote.
    #[error(transparent)]
    Parameter(#[from] ParameterError),
    /// The computation failed.
    #[error("{0}")]
    Solver(String),
}

impl AppError {
    /// Whether the user's input is at fault (rather than the solver).
    pub fn is_bad_input(&self) -> bool {
        !matches!(self, Self::Solver(_))
    }
}

impl From<ModelError> for AppError {
    fn from(e: ModelError) -> Self {
        match e {
            ModelError::Parameter(p) => Self::Parameter(p),
            // Out of the range where the model holds: bad input, not a failure.
            e @ (ModelError::ContactAtEdge { .. } | ModelError::PeakBeforeStart { .. }) => {
                Self::Input(e.to_string())
            }
            other => Self::Solver(other.to_string()),
        }
    }
}

/// A law that cannot be built (a parameter out of range, an unreadable or
/// inconsistent table) is bad input.
impl From<LawSpecError> for AppError {
    fn from(e: LawSpecError) -> Self {
        match e {
            LawSpecError::Parameter(p) => Self::Parameter(p),
            other => Self::Input(other.to_string()),
        }
    }
}
