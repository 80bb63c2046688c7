//! Adaptive mesh refinement of a single solve: [`BvpProblem::solve_adaptive`]
//! and its outcomes.

use thiserror::Error;

use super::{BvpProblem, Guess, Solution};
use crate::discretise::{gauss, residual_estimate, Scheme};
use crate::error::{NonFiniteEstimate, SolveError};
use crate::model::Model;
use crate::newton::NewtonOptions;

/// A solution whose residual estimate meets the tolerance on every interval.
#[derive(Clone, Debug)]
pub struct Refined {
    /// The solution on the refined mesh.
    pub solution: Solution,
    /// Its largest per-interval residual estimate (at most the tolerance).
    pub worst_estimate: f64,
}

/// Adaptive refinement did not reach its tolerance.
#[derive(Debug, Clone, Error)]
#[non_exhaustive]
pub enum AdaptiveError {
    /// Meeting the tolerance needs more nodes than allowed (scipy's status
    /// 1). The last solution is kept: it solves the discrete problem, but
    /// its residual estimate is above the tolerance.
    #[error("the residual estimate {worst_estimate:.3e} on interval {interval} (from x = {x}) is above the tolerance {tolerance:.3e}; the next refinement needs {needed} nodes, more than the {max_nodes} allowed")]
    NodeLimit {
        /// The last solution (on the mesh the problem now has).
        solution: Box<Solution>,
        /// Its largest per-interval estimate.
        worst_estimate: f64,
        /// The interval where it sits.
        interval: usize,
        /// The left end of that interval.
        x: f64,
        /// The tolerance asked for.
        tolerance: f64,
        /// The node limit.
        max_nodes: usize,
        /// Nodes of the next refined mesh.
        needed: usize,
    },
    /// An estimate is not finite, so refinement cannot act on it.
    #[error(transparent)]
    Estimate(#[from] NonFiniteEstimate),
    /// A solve on one of the meshes failed.
    #[error(transparent)]
    Solve(#[from] SolveError),
}

impl<M: Model> BvpProblem<M> {
    /// Per-interval residual error estimate of a solution on its own mesh
    /// (see [`residual_estimate`]; for the Gauss scheme the residual of its
    /// collocation polynomial, never evaluated at a node).
    ///
    /// # Errors
    /// [`NonFiniteEstimate`] for the first interval whose estimate is NaN or
    /// infinite (a right-hand side that is not finite at a node, such as a
    /// singular term at `x = 0` without its limit).
    pub fn residual_estimate(&self, solution: &Solution) -> Result<Vec<f64>, NonFiniteEstimate> {
        if let Scheme::Gauss { points } = self.scheme {
            return gauss::residual_estimate(
                &self.model,
                &solution.nodal(),
                &solution.params,
                (points, &solution.interpolant),
            );
        }
        residual_estimate(
            &self.model,
            &solution.mesh,
            &solution.values,
            &solution.params,
        )
    }

    /// Solve, then refine the mesh where the residual estimate exceeds
    /// `tolerance`, until it does nowhere. Intervals are split in two, or
    /// three where the estimate is above `100 × tolerance` (scipy's rule).
    /// The mesh of `self` is updated to the last one solved on.
    ///
    /// # Errors
    /// [`AdaptiveError::NodeLimit`] (with the last solution and its worst
    /// estimate) when the next refinement would need more than `max_nodes`
    /// nodes, [`AdaptiveError::Estimate`] for an estimate that is not
    /// finite, [`AdaptiveError::Solve`] as [`BvpProblem::solve`].
    pub fn solve_adaptive(
        &mut self,
        guess: &Guess,
        options: &NewtonOptions,
        tolerance: f64,
        max_nodes: usize,
    ) -> Result<Refined, AdaptiveError> {
        let mut solution = self.solve(guess, options)?;
        loop {
            let estimate = self.residual_estimate(&solution)?;
            let (interval, worst_estimate) =
                estimate
                    .iter()
                    .copied()
                    .enumerate()
                    .fold(
                        (0, 0.0),
                        |worst, (i, e)| if e > worst.1 { (i, e) } else { worst },
                    );
            let pieces: Vec<usize> = estimate
                .iter()
                .map(|&e| {
                    if e > 100.0 * tolerance {
                        3
                    } else if e > tolerance {
                        2
                    } else {
                        1
                    }
                })
                .collect();
            let added: usize = pieces.iter().map(|p| p - 1).sum();
            if added == 0 {
                return Ok(Refined {
                    solution,
                    worst_estimate,
                });
            }
            let needed = self.mesh.nodes().len() + added;
            if needed > max_nodes {
                return Err(AdaptiveError::NodeLimit {
                    x: self.mesh.nodes()[interval],
                    solution: Box::new(solution),
                    worst_estimate,
                    interval,
                    tolerance,
                    max_nodes,
                    needed,
                });
            }
            self.mesh = self.mesh.split(&pieces);
            solution = self.solve(&Guess::Solution(&solution), options)?;
        }
    }
}
