//! Typed errors. Each `Display` is one line that names the quantity and its
//! value; reports carry the diagnosis (where the residual sits, the last
//! iterate) so that a failure can be understood without a debugger.

use thiserror::Error;

/// A mesh that cannot be used.
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum MeshError {
    /// Fewer than two nodes.
    #[error("a mesh needs at least 2 nodes, got {nodes}")]
    TooFewNodes {
        /// Number of nodes given.
        nodes: usize,
    },
    /// A node is NaN or infinite.
    #[error("mesh node {index} is not finite")]
    NonFinite {
        /// Index of the node.
        index: usize,
    },
    /// Nodes not strictly increasing.
    #[error("mesh node {index} (x = {x}) is not greater than the node before it")]
    NotIncreasing {
        /// Index of the offending node.
        index: usize,
        /// Its position.
        x: f64,
    },
    /// Grading parameters out of range.
    #[error(
        "graded mesh: ratio = {ratio} must be in (0, 1] and focus = {focus} inside the domain"
    )]
    Grading {
        /// The focus point.
        focus: f64,
        /// The spacing ratio.
        ratio: f64,
    },
    /// The mesh does not span the model's domain.
    #[error("the mesh spans [{mesh_a}, {mesh_b}] but the model is posed on [{a}, {b}]")]
    Domain {
        /// Mesh start.
        mesh_a: f64,
        /// Mesh end.
        mesh_b: f64,
        /// Model start.
        a: f64,
        /// Model end.
        b: f64,
    },
}

/// A problem set up inconsistently.
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum SetupError {
    /// No parameter of that name.
    #[error("unknown parameter `{name}` (the model has: {known})")]
    UnknownParameter {
        /// The name asked for.
        name: String,
        /// The names the model has.
        known: String,
    },
    /// No output of that name.
    #[error("unknown output `{name}` (the model has: {known})")]
    UnknownOutput {
        /// The name asked for.
        name: String,
        /// The names the model has.
        known: String,
    },
    /// Conditions and unknowns do not balance.
    #[error("{conditions} boundary rows for {states} states need {needed} free parameters, but {free} are free")]
    Count {
        /// Boundary rows (model rows, integral rows, prescribed outputs).
        conditions: usize,
        /// States (model states and integrals).
        states: usize,
        /// Free parameters needed.
        needed: usize,
        /// Free parameters given.
        free: usize,
    },
    /// An option or parameter outside its allowed range.
    #[error("{name} = {value} is outside {range}")]
    OutOfRange {
        /// What is out of range.
        name: String,
        /// Its value.
        value: f64,
        /// The allowed range.
        range: String,
    },
    /// A parameter value is NaN or infinite.
    #[error("parameter `{name}` = {value} is not finite")]
    NonFinite {
        /// The parameter.
        name: String,
        /// Its value.
        value: f64,
    },
    /// An initial guess of the wrong shape.
    #[error("initial guess has {got} values, expected {expected}")]
    GuessShape {
        /// Values given.
        got: usize,
        /// Values expected.
        expected: usize,
    },
    /// A mesh problem.
    #[error(transparent)]
    Mesh(#[from] MeshError),
}

/// Where a row of the discrete system comes from.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub enum RowLocation {
    /// Equation `equation` of the collocation/difference equations on interval `interval`.
    Interval {
        /// Interval index.
        interval: usize,
        /// Left end of the interval.
        x: f64,
        /// State equation within the interval.
        equation: usize,
    },
    /// Boundary row `index`.
    Boundary {
        /// Row within the boundary conditions.
        index: usize,
    },
    /// A row added by the caller (e.g. the arclength condition).
    Extra {
        /// Index among the extra rows.
        index: usize,
    },
}

/// Where a column (unknown) of the discrete system lives.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub enum ColumnLocation {
    /// State `state` at node `node`.
    Node {
        /// Node index.
        node: usize,
        /// Node position.
        x: f64,
        /// State index.
        state: usize,
    },
    /// A free (or continued) parameter.
    Parameter {
        /// Parameter name.
        name: String,
    },
}

/// The linear solve inside Newton failed.
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum LinearSolveError {
    /// A zero pivot: the Jacobian is singular (to working precision) there.
    #[error("singular Jacobian: zero pivot at {location:?}")]
    Singular {
        /// The unknown whose pivot vanished.
        location: ColumnLocation,
    },
    /// The sparse LU reported an error or produced non-finite values.
    #[error("sparse LU failed: {message}")]
    Sparse {
        /// faer's message.
        message: String,
    },
}

/// Why Newton stopped without converging.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub enum NewtonFailure {
    /// Iteration limit reached.
    MaxIterations,
    /// The damping factor fell below its minimum (no acceptable step).
    DampingUnderflow,
    /// The residual at the starting point is not finite.
    NonFiniteStart,

    /// The linear solve failed.
    Linear(String),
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

impl std::fmt::Debug for NewtonReport {
    /// Everything but the last iterate, which is summarised by its length.
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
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
    #[error("Newton did not converge after {} iterations: {:?} (residual {:.3e} at {:?})",
        .0.iterations, .0.failure, .0.residual_norms.last().copied().unwrap_or(f64::NAN), .0.worst_row)]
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

/// A solve failed.
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum SolveError {
    /// Inconsistent set-up.
    #[error(transparent)]
    Setup(#[from] SetupError),
    /// Newton failed.
    #[error(transparent)]
    Newton(#[from] NewtonError),
}
