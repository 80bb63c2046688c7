//! Failures of Newton's method and of the linear solves inside it, with the
//! report of a run.

use std::fmt;

use thiserror::Error;

use super::location::{ColumnLocation, RowLocation};

/// The linear solve inside Newton failed.
#[derive(Debug, Clone, PartialEq, Error, serde::Serialize)]
#[non_exhaustive]
pub enum LinearSolveError {
    /// A zero pivot: the Jacobian is singular (to working precision) there.
    #[error("singular Jacobian: zero pivot at {location}")]
    Singular {
        /// The unknown whose pivot vanished.
        location: ColumnLocation,
    },
    /// The sparse LU reported an error or produced non-finite values.
    #[error("sparse LU failed: {message}")]
    Sparse {
        /// What went wrong.
        message: String,
    },
}

/// The first residual row that is not finite at Newton's starting point, and
/// where the model's right-hand side is not finite in it.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct NonFiniteResidual {
    /// The row.
    pub row: RowLocation,
    /// Its value (NaN or infinite).
    pub value: f64,
    /// For an interval row: the name of the state whose equation it is.
    pub state: Option<String>,
    /// For an interval row: the first point of the interval at which that
    /// component of the right-hand side is not finite.
    pub x: Option<f64>,
}

impl fmt::Display for NonFiniteResidual {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "the residual of {} is {}", self.row, self.value)?;
        if let Some(state) = &self.state {
            write!(f, " (the equation of state `{state}`)")?;
        }
        match self.x {
            Some(0.0) => write!(
                f,
                "; the right-hand side is not finite at x = 0: a singular term (y/x) \
                 needs its regular limit there, returned when x == 0.0 (y'/x -> y'')"
            ),
            Some(x) => write!(f, "; the right-hand side is not finite at x = {x}"),
            None => Ok(()),
        }
    }
}

/// Why Newton stopped without converging.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
#[non_exhaustive]
pub enum NewtonFailure {
    /// Iteration limit reached.
    MaxIterations,
    /// The damping factor fell below its minimum (no acceptable step).
    DampingUnderflow,
    /// The residual at the starting point is not finite.
    NonFiniteStart(NonFiniteResidual),
    /// A row of the Jacobian is identically zero (the model never writes
    /// it, or it depends on no unknown) or not finite.
    DegenerateRow {
        /// The row.
        row: RowLocation,
        /// Whether it holds NaN or infinite entries (else it is all zero).
        non_finite: bool,
    },
    /// The linear solve failed.
    Linear(LinearSolveError),
}

impl fmt::Display for NewtonFailure {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::MaxIterations => write!(f, "the iteration limit was reached"),
            Self::DampingUnderflow => write!(f, "no damped step reduced the correction"),
            Self::NonFiniteStart(at) => write!(f, "at the starting point {at}"),
            Self::DegenerateRow {
                row,
                non_finite: true,
            } => write!(
                f,
                "the Jacobian row of {row} is not finite (a derivative of the model is NaN or infinite)"
            ),
            Self::DegenerateRow {
                row: row @ RowLocation::Boundary { .. },
                non_finite: false,
            } => write!(
                f,
                "the Jacobian row of {row} is identically zero: `boundary` does not write it \
                 or it depends on no unknown (does the model declare more boundary rows than it writes?)"
            ),
            Self::DegenerateRow { row, .. } => write!(
                f,
                "the Jacobian row of {row} is identically zero: it depends on no unknown"
            ),
            Self::Linear(e) => write!(f, "{e}"),
        }
    }
}

/// Diagnostics of a Newton run (converged or not).
#[derive(Clone, PartialEq, serde::Serialize)]
pub struct NewtonReport {
    /// Iterations performed.
    pub iterations: usize,
    /// Jacobians evaluated and factorised (fewer than the iterations when
    /// they were reused, see [`crate::newton`]).
    pub jacobians: usize,
    /// Scaled residual norm (max over rows) before each iteration and at the end.
    pub residual_norms: Vec<f64>,
    /// Scaled step norms of the Newton corrections.
    pub step_norms: Vec<f64>,
    /// Damping factors used.
    pub damping: Vec<f64>,
    /// The row with the largest scaled residual at the end.
    pub worst_row: Option<RowLocation>,
    /// Why it stopped (for a failure).
    pub failure: Option<NewtonFailure>,
    /// The last iterate (the solution when converged).
    pub last_iterate: Vec<f64>,
}

impl fmt::Debug for NewtonReport {
    /// Everything but the last iterate, which is summarised by its length.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("NewtonReport")
            .field("iterations", &self.iterations)
            .field("residual_norms", &self.residual_norms)
            .field("step_norms", &self.step_norms)
            .field("damping", &self.damping)
            .field("worst_row", &self.worst_row)
            .field("failure", &self.failure)
            .field(
                "last_iterate",
                &format_args!("[{} values]", self.last_iterate.len()),
            )
            .finish()
    }
}

/// Newton did not converge.
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum NewtonError {
    /// No convergence; the report says why and holds the last iterate.
    #[error("Newton did not converge after {} iterations: {}", .0.iterations, Outcome(.0))]
    NotConverged(Box<NewtonReport>),
}

impl NewtonError {
    /// The report behind the error.
    pub fn report(&self) -> &NewtonReport {
        match self {
            Self::NotConverged(report) => report,
        }
    }
}

/// The failure of a report and, when one was measured, its last residual and row.
struct Outcome<'a>(&'a NewtonReport);

impl fmt::Display for Outcome<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let report = self.0;
        match &report.failure {
            Some(failure) => write!(f, "{failure}")?,
            None => write!(f, "no reason recorded")?,
        }
        if let (Some(residual), Some(row)) = (report.residual_norms.last(), &report.worst_row) {
            write!(f, " (scaled residual {residual:.3e}, largest in {row})")?;
        }
        Ok(())
    }
}
