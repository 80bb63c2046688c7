//! Linear algebra for Newton: factor once per iteration, solve several times,
//! never invert.
//!
//! [`LinearSolver`] picks the structured banded path when the Jacobian allows
//! it (no free parameters, no dense rows, separated boundary conditions) and
//! faer's sparse LU otherwise, unless [`LinearAlgebra`] forces one of them.

mod banded;
mod sparse_lu;

pub use banded::BandedLu;
pub use sparse_lu::SparseLu;

use crate::error::{ColumnLocation, LinearSolveError};
use crate::jacobian::Jacobian;

/// Which linear solver Newton uses.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum LinearAlgebra {
    /// Banded LU when the structure allows it, sparse LU otherwise.
    #[default]
    Auto,
    /// Always faer's sparse LU.
    Sparse,
}

/// A reusable linear solver workspace (keeps the symbolic analysis).
#[derive(Debug, Default)]
pub struct LinearSolver {
    /// Policy.
    pub policy: LinearAlgebra,
    banded: BandedLu,
    sparse: SparseLu,
    using_banded: bool,
}

impl LinearSolver {
    /// A workspace with the given policy.
    pub fn new(policy: LinearAlgebra) -> Self {
        Self {
            policy,
            ..Self::default()
        }
    }

    /// Whether the last factorisation used the banded path.
    pub fn used_banded(&self) -> bool {
        self.using_banded
    }

    /// Factorise `jac`. `locate` turns a column index into a location for
    /// the error message.
    ///
    /// # Errors
    /// [`LinearSolveError`] if the matrix is singular.
    pub fn factor(
        &mut self,
        jac: &Jacobian,
        locate: impl Fn(usize) -> ColumnLocation,
    ) -> Result<(), LinearSolveError> {
        self.using_banded =
            self.policy == LinearAlgebra::Auto && self.banded.assemble(jac).is_some();
        if self.using_banded {
            self.banded
                .factor()
                .map_err(|column| LinearSolveError::Singular {
                    location: locate(column),
                })
        } else {
            self.sparse.factor(jac)
        }
    }

    /// Solve with the last factorisation.
    ///
    /// # Errors
    /// [`LinearSolveError`] if the solution is not finite.
    pub fn solve(&self, b: &mut [f64]) -> Result<(), LinearSolveError> {
        if self.using_banded {
            self.banded.solve(b);
            Ok(())
        } else {
            self.sparse.solve(b)
        }
    }
}
