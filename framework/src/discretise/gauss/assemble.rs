//! The Gauss scheme over a mesh: residuals, condensed Jacobian blocks and
//! the stage slopes of a solution, interval by interval.

use super::cache::StageCache;
use super::stages::{Derivatives, Interval, Solved, StageSolver};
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

/// Interval `i`'s end values among the nodal `values` of `m` states.
fn ends<D>(values: &[D], i: usize, m: usize) -> (&[D], &[D]) {
    (
        &values[i * m..(i + 1) * m],
        &values[(i + 1) * m..(i + 2) * m],
    )
}

/// The residuals of every interval (`m` rows each) at the nodal `values`.
pub(crate) fn residuals<M: Model, D: Scalar>(
    model: &M,
    (x, points): (&[f64], usize),
    (values, p): (&[D], &[D]),
    (cache, derivatives): (&StageCache, &mut Derivatives),
    out: &mut [D],
) {
    let m = model.states();
    let size = points * m;
    let mut solver = StageSolver::new(points, m, 0);
    let p_real: Vec<f64> = p.iter().map(|v| v.re()).collect();
    let mut predicted = Vec::with_capacity(size);
    let mut ya = Vec::with_capacity(m);
    cache.with((x, size), |cache| {
        for (i, r) in out.chunks_exact_mut(m).enumerate() {
            let ends = ends(values, i, m);
            ya.clear();
            ya.extend(ends.0.iter().map(|v| v.re()));
            let start = cache.start(i, (&ya, &p_real), &mut predicted);
            let solved = solver.residual(
                model,
                interval(x, i, points),
                ends,
                p,
                (start, derivatives),
                r,
            );
            cache.store(i, &solver, solved, (&ya, &p_real));
        }
    });
}

/// The condensed Jacobian blocks `m × (2m + k)` of every interval at the
/// nodal `values` and parameters `p`; the `k` parameters `active` are
/// differentiated by `derivatives`. An interval whose stage equations
/// cannot be solved gets NaN entries (reported by the linear solver as a
/// non-finite pivot there).
pub(crate) fn jacobian_blocks(
    (x, points): (&[f64], usize),
    (m, active): (usize, &[usize]),
    (values, p): (&[f64], &[f64]),
    (cache, derivatives): (&StageCache, &mut Derivatives),
    blocks: &mut [f64],
) {
    let size = points * m;
    let k = active.len();
    let mut solver = StageSolver::new(points, m, k);
    let mut predicted = Vec::with_capacity(size);
    cache.with((x, size), |cache| {
        for (i, block) in blocks.chunks_exact_mut(m * (2 * m + k)).enumerate() {
            let interval = interval(x, i, points);
            let ends = ends(values, i, m);
            let start = cache
                .start(i, (ends.0, p), &mut predicted)
                .map(|s| s.slopes);
            match solver.solve_or_restart(interval, ends, start, derivatives) {
                Ok(()) => {
                    let sensitivity = solver.condensed_block(interval, block);
                    cache.store(i, &solver, Solved::Newton, (ends.0, p));
                    cache.store_sensitivity(i, sensitivity, active);
                }
                Err(()) => {
                    block.iter_mut().for_each(|v| *v = f64::NAN);
                    cache.store(i, &solver, Solved::Failed, (ends.0, p));
                }
            }
        }
    });
}

/// The stage slopes of every interval (interval-major, `s × m` each) at the
/// nodal `values` and real parameters `p`: chord iterations from the cached
/// slopes where they are known (one iteration for a converged solution),
/// else Newton's method; NaN for an interval whose stages cannot be solved.
pub(crate) fn slopes<M: Model>(
    model: &M,
    (x, points): (&[f64], usize),
    (values, p): (&[f64], &[f64]),
    (cache, derivatives): (&StageCache, &mut Derivatives),
) -> Vec<f64> {
    let m = model.states();
    let size = points * m;
    let mut solver = StageSolver::new(points, m, 0);
    let mut out = vec![0.0; (x.len() - 1) * size];
    let mut predicted = Vec::with_capacity(size);
    cache.with((x, size), |cache| {
        for (i, slopes) in out.chunks_exact_mut(size).enumerate() {
            let ends = ends(values, i, m);
            let solved = solver.solve_real(
                model,
                interval(x, i, points),
                (ends, p),
                (cache.start(i, (ends.0, p), &mut predicted), derivatives),
                true,
            );
            match solved {
                Solved::Failed => slopes.iter_mut().for_each(|k| *k = f64::NAN),
                _ => slopes.copy_from_slice(&solver.slopes),
            }
            cache.store(i, &solver, solved, (ends.0, p));
        }
    });
    out
}
