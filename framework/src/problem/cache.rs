//! [`SolverCache`]: the linear solver a [`super::BvpProblem`] keeps between
//! its solves.
//!
//! A [`LinearSolver`] holds the analysis of the Jacobian's layout (the
//! banded embedding, the sparse LU's column ordering and symbolic
//! factorisation) and the storage of the last Jacobian. Both depend only on
//! the block layout — states, intervals, active parameters, boundary and
//! extra rows — and the solver re-analyses by itself when that layout
//! changes (a new mesh with another number of intervals, another set of free
//! parameters); a mesh with new nodes but the same number of intervals has
//! the same layout. Keeping the solver therefore never changes a result,
//! only what repeated solves cost.

use std::sync::{Arc, Mutex};

use crate::linalg::{LinearAlgebra, LinearSolver};

/// A linear solver kept between solves, shared by a problem's clones (a
/// continuation run works on a clone). A solve that finds it in use — by
/// another thread, or by the run that called it — works with a solver of
/// its own.
#[derive(Clone, Default)]
pub(crate) struct SolverCache(Arc<Mutex<Option<LinearSolver>>>);

impl std::fmt::Debug for SolverCache {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("SolverCache")
    }
}

impl SolverCache {
    /// Run `work` with the kept solver set to `policy` (or a fresh one if
    /// it is in use).
    pub(crate) fn with<R>(
        &self,
        policy: LinearAlgebra,
        work: impl FnOnce(&mut LinearSolver) -> R,
    ) -> R {
        match self.0.try_lock() {
            Ok(mut kept) => {
                let solver = kept.get_or_insert_with(|| LinearSolver::new(policy));
                solver.policy = policy;
                work(solver)
            }
            Err(_) => work(&mut LinearSolver::new(policy)),
        }
    }
}
