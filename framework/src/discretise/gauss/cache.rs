//! The stage slopes each interval was last solved with, kept as the start
//! of its next stage solve.

use std::sync::{Arc, Mutex};

use super::stage_lu::StageLu;
use super::stages::{Solved, StageSolver, Start};

/// The stage slopes of the last solve on each interval of a mesh, the
/// factors of its last stage matrix and the slopes' sensitivities
/// `∂K/∂(y_a, p)` at the last Jacobian: the start of the next solve. The
/// slopes depend on the interval's left end and the parameters only, so a
/// global Newton step `Δ` moves them by `X Δ` to first order (COLNEW's
/// stage update), and the next residual starts from that prediction with a
/// chord iteration or two (no derivatives, no factorisation) instead of
/// three or four Newton iterations from the secant. A start only: the
/// results do not depend on it beyond the local tolerance, and a solve that
/// fails from it is retried from the secant.
///
/// Each discretised system (one continuation step's corrector, one solve)
/// has its own, so a failed corrector's iterates never become the next
/// step's start; it begins as a copy ([`StageCache::snapshot`]) of the
/// cache a problem keeps for its dense output, which holds the stages of
/// the last converged point (accepted by the step control or not), and a
/// converged system hands its own back ([`StageCache::adopt`]). A solve
/// from a guess that is no solution starts empty. Shared by clones; a
/// caller that finds it in use (another thread) works with a fresh one,
/// and a cache of another mesh is discarded.
#[derive(Clone, Debug, Default)]
pub(crate) struct StageCache(Arc<Mutex<Cached>>);

/// The entries of a [`StageCache`], interval by interval.
#[derive(Clone, Debug, Default)]
pub(crate) struct Cached {
    /// The mesh nodes the entries belong to.
    nodes: Vec<f64>,
    /// Interval-major slopes (`s × m` each).
    slopes: Vec<f64>,
    /// Whether interval `i`'s slopes are set.
    known: Vec<bool>,
    /// Interval `i`'s factored stage matrix.
    lu: Vec<Option<StageLu>>,
    /// Interval `i`'s left-end values, then all parameters, at which its
    /// slopes were solved.
    at: Vec<Vec<f64>>,
    /// Interval `i`'s `∂K/∂(y_a, p_active)` (row-major, `s m × (m + k)`)
    /// at the last Jacobian.
    sensitivity: Vec<Option<Vec<f64>>>,
    /// The indices of the `k` parameters the sensitivities are taken in.
    active: Vec<usize>,
}

impl Cached {
    fn for_mesh(nodes: &[f64], size: usize) -> Self {
        let intervals = nodes.len() - 1;
        Self {
            nodes: nodes.to_vec(),
            slopes: vec![0.0; intervals * size],
            known: vec![false; intervals],
            lu: vec![None; intervals],
            at: vec![Vec::new(); intervals],
            sensitivity: vec![None; intervals],
            active: Vec::new(),
        }
    }

    /// The start of interval `i`'s solve at left end `ya` and parameters
    /// `p`: its last slopes moved by their sensitivities (where known)
    /// times the change of `ya` and of the active parameters, written to
    /// `predicted`.
    pub fn start<'a>(
        &'a self,
        i: usize,
        (ya, p): (&[f64], &[f64]),
        predicted: &'a mut Vec<f64>,
    ) -> Option<Start<'a>> {
        if !self.known[i] {
            return None;
        }
        let size = self.slopes.len() / self.known.len();
        predicted.clear();
        predicted.extend_from_slice(&self.slopes[i * size..(i + 1) * size]);
        let (m, at) = (ya.len(), &self.at[i]);
        // Sensitivities apply to the parameters they were taken in (a clone
        // that has since gained a parameter starts from the slopes alone).
        let same_layout = at.len() == m + p.len() && self.active.iter().all(|&a| a < p.len());
        if let (Some(x), true) = (&self.sensitivity[i], same_layout) {
            let w = m + self.active.len();
            let change = |c: usize| match c < m {
                true => ya[c] - at[c],
                false => p[self.active[c - m]] - at[m + self.active[c - m]],
            };
            for c in (0..w).filter(|&c| change(c) != 0.0) {
                let d = change(c);
                for (k, row) in predicted.iter_mut().zip(x.chunks_exact(w)) {
                    *k += row[c] * d;
                }
            }
        }
        Some(Start {
            slopes: predicted,
            lu: self.lu[i].as_ref(),
        })
    }

    /// Keep what `solver` found for interval `i` at left end `ya` and
    /// parameters `p` (forget the interval if its solve failed).
    pub fn store(
        &mut self,
        i: usize,
        solver: &StageSolver,
        solved: Solved,
        (ya, p): (&[f64], &[f64]),
    ) {
        let size = solver.slopes.len();
        match solved {
            Solved::Failed => {
                self.known[i] = false;
                self.lu[i] = None;
                self.sensitivity[i] = None;
            }
            _ => {
                self.slopes[i * size..(i + 1) * size].copy_from_slice(&solver.slopes);
                self.known[i] = true;
                self.at[i].clear();
                self.at[i].extend_from_slice(ya);
                self.at[i].extend_from_slice(p);
                if solved == Solved::Newton {
                    self.lu[i] = Some(solver.lu.clone());
                }
            }
        }
    }

    /// Keep interval `i`'s sensitivities `x` in the parameters `active`
    /// (after [`Cached::store`] at the same point).
    pub fn store_sensitivity(&mut self, i: usize, x: Vec<f64>, active: &[usize]) {
        if self.active != active {
            self.active = active.to_vec();
            self.sensitivity.iter_mut().for_each(|s| *s = None);
        }
        self.sensitivity[i] = Some(x);
    }
}

impl StageCache {
    /// Run `body` with the cache for the mesh `nodes` and `size` slopes per
    /// interval (a fresh one if it is in use or belongs to another mesh).
    pub fn with<R>(
        &self,
        (nodes, size): (&[f64], usize),
        body: impl FnOnce(&mut Cached) -> R,
    ) -> R {
        let fits = |c: &Cached| c.nodes == nodes && c.slopes.len() == (nodes.len() - 1) * size;
        match self.0.try_lock() {
            Ok(mut cached) => {
                if !fits(&cached) {
                    *cached = Cached::for_mesh(nodes, size);
                }
                body(&mut cached)
            }
            Err(std::sync::TryLockError::Poisoned(poisoned)) => {
                let mut cached = poisoned.into_inner();
                *cached = Cached::for_mesh(nodes, size);
                body(&mut cached)
            }
            Err(std::sync::TryLockError::WouldBlock) => body(&mut Cached::for_mesh(nodes, size)),
        }
    }

    /// Take over a copy of `other`'s entries (nothing if either is in use):
    /// a converged system hands its stages to the dense output of the
    /// solution it found.
    pub fn adopt(&self, other: &StageCache) {
        if Arc::ptr_eq(&self.0, &other.0) {
            return;
        }
        if let (Ok(mut mine), Ok(theirs)) = (self.0.try_lock(), other.0.try_lock()) {
            mine.clone_from(&theirs);
        }
    }

    /// A cache of its own holding a copy of this one's entries (empty if
    /// this one is in use): a new system's start from the last solution's
    /// stages, which that system's iterates then never overwrite.
    pub fn snapshot(&self) -> Self {
        match self.0.try_lock() {
            Ok(cached) => Self(Arc::new(Mutex::new(cached.clone()))),
            Err(_) => Self::default(),
        }
    }
}
