//! The bordered system of pseudo-arclength continuation and the tangent.
//!
//! ```text
//! [ F_u  F_λ ] [Δu]   [ −F                       ]
//! [   c^T    ] [Δλ] = [ ds − c·(u − u_prev)      ]
//! ```
//!
//! with `c = W τ` the weighted previous tangent. The same bordered matrix
//! gives the new tangent: `[F_u F_λ; c^T] τ = e_last`.

use crate::error::{ColumnLocation, LinearSolveError, NonFiniteResidual, RowLocation};
use crate::jacobian::Jacobian;
use crate::linalg::LinearSolver;
use crate::mesh::Mesh;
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
        self.reshape_jacobian(Jacobian::default())
    }
    fn reshape_jacobian(&self, spare: Jacobian) -> Jacobian {
        let mut jac = self.inner.reshape_jacobian(spare);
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
    fn jacobian_product(&self, u: &[f64], v: &[f64], out: &mut [f64]) {
        let n = u.len();
        self.inner.jacobian_product(u, v, &mut out[..n - 1]);
        out[n - 1] = self.direction.iter().zip(v).map(|(c, x)| c * x).sum();
    }
    fn row_location(&self, row: usize) -> RowLocation {
        self.inner.row_location(row)
    }
    fn column_location(&self, column: usize) -> ColumnLocation {
        self.inner.column_location(column)
    }
    fn step_scales(&self, u: &[f64], scales: &mut Vec<f64>) {
        self.inner.step_scales(u, scales);
    }
    fn non_finite_residual(&self, u: &[f64], r: &[f64]) -> NonFiniteResidual {
        self.inner.non_finite_residual(u, r)
    }
}

/// Weights of the arclength norm for `m` states on `mesh` and `k` active
/// parameters: the nodal values share `theta` as the trapezoidal rule of
/// the mean square `∫ |y|² dx / (m (b − a))` does (node `i` weighs
/// `(h_{i−1} + h_i) / 2`), the parameters share `1 − theta` equally. The
/// norm is then that of the functions, not of the node values: clustering
/// nodes (a graded or adapted mesh) does not make the region they cover
/// weigh more, as AUTO-07p's integral norm.
pub(crate) fn weights(mesh: &Mesh, m: usize, k: usize, theta: f64) -> Vec<f64> {
    let x = mesh.nodes();
    let (a, b) = mesh.domain();
    let scale = theta / (m as f64 * (b - a));
    let last = x.len() - 1;
    let mut w = Vec::with_capacity(x.len() * m + k);
    for i in 0..=last {
        let left = if i > 0 { x[i] - x[i - 1] } else { 0.0 };
        let right = if i < last { x[i + 1] - x[i] } else { 0.0 };
        w.extend(std::iter::repeat_n(0.5 * (left + right) * scale, m));
    }
    w.extend(std::iter::repeat_n((1.0 - theta) / k as f64, k));
    w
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
    let tau = last_column(solver, u.len())?;
    Ok(normalised(tau, weights))
}

/// `A⁻¹ e_n` with the factorisation `solver` holds.
pub(super) fn last_column(solver: &LinearSolver, n: usize) -> Result<Vec<f64>, LinearSolveError> {
    let mut tau = vec![0.0; n];
    tau[n - 1] = 1.0;
    solver.solve(&mut tau)?;
    Ok(tau)
}

/// `τ / ‖τ‖` in the weighted norm.
pub(super) fn normalised(mut tau: Vec<f64>, weights: &[f64]) -> Vec<f64> {
    let norm = dot(weights, &tau, &tau).sqrt();
    tau.iter_mut().for_each(|t| *t /= norm);
    tau
}

/// Refinement steps of a tangent taken from a nearby factorisation.
const TANGENT_REFINEMENTS: usize = 2;

/// The unit tangent at `u` from the bordered matrix `solver` already holds,
/// factorised at a nearby point (the corrector's last fresh Jacobian, which
/// Newton may have kept for later iterates): saves a Jacobian and a
/// factorisation per step. The nearby matrix `Ã` gives `τ₀ = Ã⁻¹ e_n`, then
/// iterative refinement `τ ← τ + Ã⁻¹ (e_n − A(u) τ)` with the true product
/// `A(u) τ` (one dual evaluation of the residual) removes the offset — each
/// step by the contraction of `Ã` — so that slope signs near an extremum
/// come out right (without it, slopes near zero came out with the wrong sign
/// and gave spurious extrema).
pub(crate) fn factored_tangent<S: NonlinearSystem>(
    bordered: &Arclength<'_, S>,
    u: &[f64],
    solver: &LinearSolver,
    weights: &[f64],
) -> Result<Vec<f64>, LinearSolveError> {
    let n = u.len();
    let mut tau = last_column(solver, n)?;
    let mut correction = vec![0.0; n];
    for _ in 0..TANGENT_REFINEMENTS {
        bordered.jacobian_product(u, &tau, &mut correction);
        correction.iter_mut().for_each(|c| *c = -*c);
        correction[n - 1] += 1.0;
        solver.solve(&mut correction)?;
        tau.iter_mut().zip(&correction).for_each(|(t, c)| *t += c);
    }
    Ok(normalised(tau, weights))
}
