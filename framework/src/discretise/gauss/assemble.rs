//! The Gauss scheme over a mesh: residuals, condensed Jacobian blocks and
//! the stage slopes of a solution, interval by interval.

use super::stages::{Derivatives, Interval, StageSolver};
use super::tableau::Tableau;
use crate::model::Model;
use crate::scalar::Scalar;

/// The interval `i` of the mesh `x` with `points` collocation points.
fn interval(x: &[f64], i: usize, points: usize) -> Interval {
    Interval {
        xa: x[i],
        h: x[i + 1] - x[i],
        tableau: Tableau::of(points),
    }
}

/// The residuals of every interval (`m` rows each) at the nodal `values`.
pub(crate) fn residuals<M: Model, D: Scalar>(
    model: &M,
    (x, points): (&[f64], usize),
    (values, p): (&[D], &[D]),
    derivatives: &mut Derivatives,
    out: &mut [D],
) {
    let m = model.states();
    let mut solver = StageSolver::new(points, m, 0);
    for (i, r) in out.chunks_exact_mut(m).enumerate() {
        let ends = (
            &values[i * m..(i + 1) * m],
            &values[(i + 1) * m..(i + 2) * m],
        );
        solver.residual(model, interval(x, i, points), ends, p, derivatives, r);
    }
}

/// The condensed Jacobian blocks `m × (2m + k)` of every interval at the
/// nodal `values`; `k` parameters are differentiated by `derivatives`.
/// An interval whose stage equations cannot be solved gets NaN entries
/// (reported by the linear solver as a non-finite pivot there).
pub(crate) fn jacobian_blocks(
    (x, points): (&[f64], usize),
    (m, k): (usize, usize),
    values: &[f64],
    derivatives: &mut Derivatives,
    blocks: &mut [f64],
) {
    let mut solver = StageSolver::new(points, m, k);
    for (i, block) in blocks.chunks_exact_mut(m * (2 * m + k)).enumerate() {
        let interval = interval(x, i, points);
        let ends = (
            &values[i * m..(i + 1) * m],
            &values[(i + 1) * m..(i + 2) * m],
        );
        match solver.solve(interval, ends, derivatives) {
            Ok(()) => solver.condensed_block(interval, block),
            Err(()) => block.iter_mut().for_each(|v| *v = f64::NAN),
        }
    }
}

/// The stage slopes of every interval (interval-major, `s × m` each) at the
/// nodal `values`; NaN for an interval whose stages cannot be solved.
pub(crate) fn slopes(
    (x, points): (&[f64], usize),
    m: usize,
    values: &[f64],
    derivatives: &mut Derivatives,
) -> Vec<f64> {
    let mut solver = StageSolver::new(points, m, 0);
    let mut out = Vec::with_capacity((x.len() - 1) * points * m);
    for i in 0..x.len() - 1 {
        let ends = (
            &values[i * m..(i + 1) * m],
            &values[(i + 1) * m..(i + 2) * m],
        );
        match solver.solve(interval(x, i, points), ends, derivatives) {
            Ok(()) => out.extend_from_slice(&solver.slopes),
            Err(()) => out.extend(std::iter::repeat_n(f64::NAN, points * m)),
        }
    }
    out
}
