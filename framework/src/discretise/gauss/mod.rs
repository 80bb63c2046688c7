//! Gauss–Legendre collocation with `s = 2 … 7` points per interval
//! (Ascher, Christiansen & Russell's COLSYS/COLNEW; AUTO-07p's `NCOL`):
//! order `2s` at the mesh points for smooth problems, `s + 1` between them.
//!
//! The global unknowns stay the nodal values and the parameters. The stage
//! slopes of each interval are *condensed*: for given end values they are
//! the solution of the interval's own stage equations ([`stages`]), solved
//! by a local Newton method, and the interval's residual
//! `(y_b − y_a)/h − Σ b_j K_j` depends on `y_a`, `y_b` and `p` only. Its
//! Jacobian block follows from the implicit function theorem with the
//! factored stage matrix — the block COLNEW and AUTO obtain by eliminating
//! the stage unknowns from the linearised system, interval by interval. So
//! the global system keeps the two-node block structure of the other
//! schemes and its banded solver, and continuation, fold location and
//! adaptivity apply unchanged. (COLNEW updates the stages with the global
//! Newton step; here they are re-solved for each global iterate, started
//! from that same linear update ([`cache`]), which costs a chord iteration
//! or two and gives the same discrete solution.) States that nothing reads,
//! such as running integrals, are eliminated from the stage matrix
//! ([`stage_lu`]).
//!
//! The collocation points lie strictly inside each interval, so the
//! equations never evaluate `f` at a mesh node; a singular term's limit at
//! `x = 0` is needed only by what reads the nodes (the Hermite transfer of
//! a guess between meshes).

mod assemble;
mod cache;
mod local_lu;
mod stage_lu;
mod stages;
mod tableau;

pub(crate) use assemble::{jacobian_blocks, residuals, slopes};
pub(crate) use cache::StageCache;
pub(crate) use stages::Derivatives;
pub use tableau::POINTS;
pub(crate) use tableau::{gauss_legendre, Tableau};

use super::dense::{Interpolant, Nodal};
use crate::error::NonFiniteEstimate;
use crate::model::Model;

/// Per-interval RMS of the relative residual `(u' − f(x, u))/(1 + |f|)` of
/// the collocation polynomial `u` (which vanishes at the collocation
/// points), by the `(s + 1)`-point Gauss rule — exact for the leading
/// term of the residual, a multiple of `Π (t − c_j)`. The Gauss scheme's
/// counterpart of [`super::residual_estimate`]; it never evaluates `f` at a
/// node.
///
/// # Errors
/// [`NonFiniteEstimate`] for the first interval whose estimate is not finite.
pub(crate) fn residual_estimate<M: Model>(
    model: &M,
    nodal: &Nodal,
    params: &[f64],
    (points, interpolant): (usize, &Interpolant),
) -> Result<Vec<f64>, NonFiniteEstimate> {
    let (c, w) = gauss_legendre(points + 1);
    let m = nodal.states;
    let x = nodal.mesh.nodes();
    let (mut y, mut dy, mut f) = (vec![0.0; m], vec![0.0; m], vec![0.0; m]);
    (0..nodal.mesh.intervals())
        .map(|i| {
            let h = x[i + 1] - x[i];
            let mut sum = 0.0;
            for (&t, &weight) in c.iter().zip(&w) {
                let at = x[i] + t * h;
                interpolant.evaluate(nodal, at, &mut y, &mut dy);
                model.rhs(at, &y, params, &mut f);
                sum += weight
                    * (0..m)
                        .map(|j| ((dy[j] - f[j]) / (1.0 + f[j].abs())).powi(2))
                        .sum::<f64>();
            }
            let value = sum.sqrt();
            if value.is_finite() {
                Ok(value)
            } else {
                Err(NonFiniteEstimate {
                    interval: i,
                    a: x[i],
                    b: x[i + 1],
                    value,
                })
            }
        })
        .collect()
}
