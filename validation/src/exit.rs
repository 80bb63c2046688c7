//! What went wrong, and the process exit code that says so.
//!
//! | code | meaning |
//! |---|---|
//! | 0 | success |
//! | 1 | the computation failed: a solve, a reproduction outside its tolerance, or writing output that had been opened |
//! | 2 | bad input: a value out of range, conflicting or missing parameters, a malformed file, an output path that cannot be written (checked before solving) |
//! | 130 | interrupted by Ctrl-C (a sweep keeps the rows computed so far) |

use tabor_models::app::AppError;
use tabor_models::error::{ModelError, ParameterError};

/// Exit code of a successful run.
pub const SUCCESS: u8 = 0;
/// Exit code of a failed computation.
pub const FAILURE: u8 = 1;
/// Exit code of bad input.
pub const BAD_INPUT: u8 = 2;
/// Exit code after Ctrl-C (128 + SIGINT, what a shell reports for a process the signal killed).
pub const INTERRUPTED: u8 = 130;

/// What went wrong, split by exit code (see the module table).
#[derive(Debug, thiserror::Error)]
pub enum JobError {
    /// Bad input (exit 2).
    #[error("{0}")]
    Input(String),
    /// A parameter out of range (exit 2), under the library's name until
    /// [`JobError::named`] gives it the user's.
    #[error(transparent)]
    Parameter(#[from] ParameterError),
    /// The solver failed (exit 1).
    #[error("{0}")]
    Solver(String),
    /// Output that had been opened could not be written (exit 1).
    #[error("{0}")]
    Output(String),
    /// Stopped by Ctrl-C (exit 130); the message says what was kept.
    #[error("{0}")]
    Interrupted(String),
}

impl JobError {
    /// Process exit code.
    pub fn exit_code(&self) -> i32 {
        i32::from(match self {
            Self::Input(_) | Self::Parameter(_) => BAD_INPUT,
            Self::Solver(_) | Self::Output(_) => FAILURE,
            Self::Interrupted(_) => INTERRUPTED,
        })
    }

    /// The same error with a parameter's name as the user wrote it.
    pub fn named(self, naming: crate::naming::Naming) -> Self {
        match self {
            Self::Parameter(p) => Self::Parameter(naming.parameter(p)),
            other => other,
        }
    }
}

impl From<AppError> for JobError {
    fn from(e: AppError) -> Self {
        match e {
            AppError::Input(m) | AppError::Named { message: m, .. } => Self::Input(m),
            AppError::Parameter(p) => Self::Parameter(p),
            AppError::Solver(m) => Self::Solver(m),
        }
    }
}

impl From<ModelError> for JobError {
    fn from(e: ModelError) -> Self {
        AppError::from(e).into()
    }
}
