//! The Gauss scheme over a mesh: residuals, condensed Jacobian blocks and
//! the stage slopes of a solution, interval by interval.

use std::sync::Mutex;

use super::local_lu::LocalLu;
use super::stages::{Derivatives, Interval, Solved, StageSolver, Start};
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

/// The stage slopes of the last solve on each interval of one discrete
/// system and the factors of its last stage matrix, the start of the next
/// solve: a global Newton step moves the slopes little, so the residual
/// needs a few chord iterations (no derivatives, no factorisation) instead
/// of three or four Newton iterations from the secant. A start only: the
/// results do not depend on it beyond the local tolerance.
#[derive(Debug, Default)]
pub(crate) struct StageCache(Mutex<Cached>);

#[derive(Debug, Default)]
struct Cached {
    /// Interval-major slopes (`s × m` each).
    slopes: Vec<f64>,
    /// Whether interval `i`'s slopes are set.
    known: Vec<bool>,
    /// Interval `i`'s factored stage matrix.
    lu: Vec<Option<LocalLu>>,
}

impl Cached {
    fn start(&self, i: usize, size: usize) -> Option<Start<'_>> {
        self.known[i].then(|| Start {
            slopes: &self.slopes[i * size..(i + 1) * size],
            lu: self.lu[i].as_ref(),
        })
    }

    fn store(&mut self, i: usize, solver: &StageSolver, solved: Solved) {
        let size = solver.slopes.len();
        match solved {
            Solved::Failed => {
                self.known[i] = false;
                self.lu[i] = None;
            }
            _ => {
                self.slopes[i * size..(i + 1) * size].copy_from_slice(&solver.slopes);
                self.known[i] = true;
                if solved == Solved::Newton {
                    self.lu[i] = Some(solver.lu.clone());
                }
            }
        }
    }
}

impl StageCache {
    /// Run `body` with the cache for `intervals` intervals of `size` slopes
    /// (a cache of another shape is discarded).
    fn with<R>(&self, (intervals, size): (usize, usize), body: impl FnOnce(&mut Cached) -> R) -> R {
        let mut cached = self.0.lock().unwrap_or_else(|e| e.into_inner());
        if cached.slopes.len() != intervals * size || cached.known.len() != intervals {
            *cached = Cached {
                slopes: vec![0.0; intervals * size],
                known: vec![false; intervals],
                lu: vec![None; intervals],
            };
        }
        body(&mut cached)
    }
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
    cache.with((x.len() - 1, size), |cache| {
        for (i, r) in out.chunks_exact_mut(m).enumerate() {
            let ends = (
                &values[i * m..(i + 1) * m],
                &values[(i + 1) * m..(i + 2) * m],
            );
            let start = cache.start(i, size);
            let solved = solver.residual(
                model,
                interval(x, i, points),
                ends,
                p,
                (start, derivatives),
                r,
            );
            cache.store(i, &solver, solved);
        }
    });
}

/// The condensed Jacobian blocks `m × (2m + k)` of every interval at the
/// nodal `values`; `k` parameters are differentiated by `derivatives`.
/// An interval whose stage equations cannot be solved gets NaN entries
/// (reported by the linear solver as a non-finite pivot there).
pub(crate) fn jacobian_blocks(
    (x, points): (&[f64], usize),
    (m, k): (usize, usize),
    values: &[f64],
    (cache, derivatives): (&StageCache, &mut Derivatives),
    blocks: &mut [f64],
) {
    let size = points * m;
    let mut solver = StageSolver::new(points, m, k);
    cache.with((x.len() - 1, size), |cache| {
        for (i, block) in blocks.chunks_exact_mut(m * (2 * m + k)).enumerate() {
            let interval = interval(x, i, points);
            let ends = (
                &values[i * m..(i + 1) * m],
                &values[(i + 1) * m..(i + 2) * m],
            );
            let start = cache.start(i, size).map(|s| s.slopes);
            match solver.solve(interval, ends, start, derivatives) {
                Ok(()) => {
                    solver.condensed_block(interval, block);
                    cache.store(i, &solver, Solved::Newton);
                }
                Err(()) => {
                    block.iter_mut().for_each(|v| *v = f64::NAN);
                    cache.store(i, &solver, Solved::Failed);
                }
            }
        }
    });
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
        match solver.solve(interval(x, i, points), ends, None, derivatives) {
            Ok(()) => out.extend_from_slice(&solver.slopes),
            Err(()) => out.extend(std::iter::repeat_n(f64::NAN, points * m)),
        }
    }
    out
}
