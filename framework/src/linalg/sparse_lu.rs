//! faer's sparse LU for Jacobians with free-parameter columns, coupled
//! boundary rows or dense extra rows (the arclength condition).
//!
//! The sparsity pattern follows from the block layout alone, so the symbolic
//! analysis (`SymbolicLu`) is done once per layout and reused for every
//! numeric factorisation until the mesh or the number of unknowns changes.

use faer::linalg::solvers::Solve;
use faer::sparse::linalg::solvers::{Lu, SymbolicLu};
use faer::sparse::linalg::LuError;
use faer::sparse::{Argsort, CreationError, FaerError, Pair, SparseColMat, SymbolicSparseColMat};
use faer::MatMut;

use crate::error::{ColumnLocation, LinearSolveError};
use crate::jacobian::Jacobian;

type Shape = (usize, usize, usize, usize, usize);

/// Cached symbolic analysis and the current numeric factorisation.
#[derive(Default)]
pub struct SparseLu {
    shape: Option<Shape>,
    symbolic: Option<(
        SymbolicSparseColMat<usize>,
        Argsort<usize>,
        SymbolicLu<usize>,
    )>,
    values: Vec<f64>,
    lu: Option<Lu<usize, f64>>,
}

impl std::fmt::Debug for SparseLu {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("SparseLu")
            .field("shape", &self.shape)
            .finish()
    }
}

/// faer's errors in words (their `Display` is their `Debug`).
fn sparse_error(e: FaerError) -> LinearSolveError {
    let message = match e {
        FaerError::IndexOverflow => "an index overflowed",
        FaerError::OutOfMemory => "out of memory",
        _ => "faer reported an error",
    };
    LinearSolveError::Sparse {
        message: message.to_string(),
    }
}

/// A faer creation error (only its generic part can occur for a Jacobian's
/// own pattern) in words.
fn creation_error(e: CreationError) -> LinearSolveError {
    match e {
        CreationError::Generic(e) => sparse_error(e),
        CreationError::OutOfBounds { row, col } => LinearSolveError::Sparse {
            message: format!("entry ({row}, {col}) lies outside the matrix"),
        },
    }
}

impl SparseLu {
    /// Factorise `jac`, analysing its pattern first if the layout is new;
    /// `locate` names a column for the error message.
    ///
    /// # Errors
    /// [`LinearSolveError::Singular`] at the column without a pivot,
    /// [`LinearSolveError::Sparse`] when faer fails otherwise.
    pub fn factor(
        &mut self,
        jac: &Jacobian,
        locate: impl Fn(usize) -> ColumnLocation,
    ) -> Result<(), LinearSolveError> {
        let shape = (
            jac.states,
            jac.intervals,
            jac.params,
            jac.boundary_rows,
            jac.extra_rows,
        );
        let n = jac.columns();
        if self.shape != Some(shape) {
            let mut pairs = Vec::new();
            jac.for_each(|r, c, _| pairs.push(Pair::new(r, c)));
            let (symbolic, argsort) =
                SymbolicSparseColMat::try_new_from_indices(jac.rows(), n, &pairs)
                    .map_err(creation_error)?;
            let symbolic_lu = SymbolicLu::try_new(symbolic.as_ref()).map_err(sparse_error)?;
            self.symbolic = Some((symbolic, argsort, symbolic_lu));
            self.shape = Some(shape);
        }
        let Some((symbolic, argsort, symbolic_lu)) = &self.symbolic else {
            return Err(LinearSolveError::Sparse {
                message: "no symbolic factorisation".to_string(),
            });
        };
        self.values.clear();
        jac.for_each(|_, _, v| self.values.push(v));
        let matrix = SparseColMat::new_from_argsort(symbolic.clone(), argsort, &self.values)
            .map_err(sparse_error)?;
        let lu =
            Lu::try_new_with_symbolic(symbolic_lu.clone(), matrix.as_ref()).map_err(
                |e| match e {
                    LuError::SymbolicSingular { index } => LinearSolveError::Singular {
                        location: locate(index),
                    },
                    LuError::Generic(e) => sparse_error(e),
                },
            )?;
        self.lu = Some(lu);
        Ok(())
    }

    /// Solve `J x = b` in place with the last factorisation.
    ///
    /// # Errors
    /// [`LinearSolveError::Sparse`] if nothing is factorised or the result is not finite.
    pub fn solve(&self, b: &mut [f64]) -> Result<(), LinearSolveError> {
        let lu = self.lu.as_ref().ok_or_else(|| LinearSolveError::Sparse {
            message: "nothing is factorised".to_string(),
        })?;
        let n = b.len();
        lu.solve_in_place(MatMut::from_column_major_slice_mut(b, n, 1));
        if b.iter().all(|v| v.is_finite()) {
            Ok(())
        } else {
            Err(LinearSolveError::Sparse {
                message: "the matrix is singular (the solution is not finite)".to_string(),
            })
        }
    }
}
