//! The bordered system of pseudo-arclength continuation and the tangent.
//!
//! ```text
//! [ F_u  F_λ ] [Δu]   [ −F                       ]
//! [   c^T    ] [Δλ] = [ ds − c·(u − u_prev)      ]
//! ```
//!
//! with `c = W τ` the weighted previous tangent. The same bordered matrix
//! gives the new tangent: `[F_u F_λ; c^T] τ = e_last`.

use crate::error::{ColumnLocation, LinearSolveError, RowLocation};
use crate::jacobian::Jacobian;
use crate::linalg::LinearSolver;
use crate::newton::NonlinearSystem;

/// `F(u) = 0` (one row short) bordered by `c·(u − anchor) = ds`.
pub(crate) struct Arclength<'a, S> {
    pub inner: &'a S,
    pub anchor: &'a [f64],
    pub direction: &'a [f64],
    pub ds: f64,
}

impl<S: NonlinearSystem> NonlinearSystem for Arclength<'_, S> {
    fn unknowns(&self) -> usize {
        self.inner.unknowns()
    }
    fn new_jacobian(&self) -> Jacobian {
        let mut jac = self.inner.new_jacobian();
        jac.set_extra_rows(&[self.direction]);
        jac
    }
    fn residual(&self, u: &[f64], r: &mut [f64]) {
        let n = u.len();
        self.inner.residual(u, &mut r[..n - 1]);
        r[n - 1] = u
            .iter()
            .zip(self.anchor)
            .zip(self.direction)
            .map(|((x, a), c)| c * (x - a))
            .sum::<f64>()
            - self.ds;
    }
    fn jacobian(&self, u: &[f64], jac: &mut Jacobian) {
        self.inner.jacobian(u, jac);
        jac.set_extra_rows(&[self.direction]);
    }
    fn row_location(&self, row: usize) -> RowLocation {
        self.inner.row_location(row)
    }
    fn column_location(&self, column: usize) -> ColumnLocation {
        self.inner.column_location(column)
    }
}

/// Weighted inner product `Σ w_j a_j b_j`.
pub(crate) fn dot(w: &[f64], a: &[f64], b: &[f64]) -> f64 {
    w.iter().zip(a).zip(b).map(|((w, a), b)| w * a * b).sum()
}

/// The unit tangent at `u` (weighted norm) with `c·τ > 0`, from the bordered system.
pub(crate) fn tangent<S: NonlinearSystem>(
    system: &S,
    u: &[f64],
    c: &[f64],
    weights: &[f64],
    solver: &mut LinearSolver,
) -> Result<Vec<f64>, LinearSolveError> {
    let bordered = Arclength {
        inner: system,
        anchor: u,
        direction: c,
        ds: 0.0,
    };
    let mut jac = bordered.new_jacobian();
    bordered.jacobian(u, &mut jac);
    solver.factor(&jac, |col| system.column_location(col))?;
    factored_tangent(solver, u.len(), weights)
}

/// The unit tangent from the bordered matrix `solver` already holds, e.g.
/// the last one of a converged corrector (at the last iterate but one, so
/// off by the last Newton correction, ~ the tolerance): saves one Jacobian
/// and one factorization per step.
pub(crate) fn factored_tangent(
    solver: &mut LinearSolver,
    n: usize,
    weights: &[f64],
) -> Result<Vec<f64>, LinearSolveError> {
    let mut tau = vec![0.0; n];
    tau[n - 1] = 1.0;
    solver.solve(&mut tau)?;
    let norm = dot(weights, &tau, &tau).sqrt();
    tau.iter_mut().for_each(|t| *t /= norm);
    Ok(tau)
}
