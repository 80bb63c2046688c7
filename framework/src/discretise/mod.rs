//! Discretisations of `y' = f(x, y, p)` on a mesh: one residual block per
//! interval, coupling only the two end nodes of the interval.
//!
//! Both schemes share this two-node stencil, so the Jacobian is almost block
//! diagonal (scipy's `construct_global_jac` pattern), with one dense column
//! per free parameter:
//!
//! ```text
//!            y_0  y_1  y_2  …  y_N   p
//! interval 0 [L₀   R₀                 P₀]
//! interval 1 [     L₁   R₁            P₁]
//!   …                  …   …          …
//! boundary   [B_a                B_b  B_p]
//! (extra)    [ ─── dense rows, e.g. the arclength condition ─── ]
//! ```
//!
//! Residuals are divided by the interval length so that their size does not
//! depend on the mesh.

mod collocation;
mod fd;

pub use collocation::residual_estimate;

use crate::model::Model;
use crate::scalar::Scalar;

/// A discretisation scheme, selectable per solve.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum Scheme {
    /// Second-order finite differences: the box (midpoint) scheme
    /// `(y_{i+1} − y_i)/h = f(x_{i+½}, (y_i + y_{i+1})/2)` (Keller 1970),
    /// second order on any mesh; never evaluates `f` at a node.
    FiniteDifference,
    /// Fourth-order collocation: 3-stage Lobatto IIIA (Hermite–Simpson), the
    /// scheme of MATLAB's bvp4c and scipy's solve_bvp (Kierzenka & Shampine 2001).
    Collocation,
}

impl Scheme {
    /// Order of accuracy at the nodes.
    pub fn order(self) -> usize {
        match self {
            Self::FiniteDifference => 2,
            Self::Collocation => 4,
        }
    }

    /// Scalars of scratch space needed by [`Scheme::interval_residual`] for `m` states.
    pub(crate) fn scratch(self, m: usize) -> usize {
        4 * m
    }

    /// The residual of one interval `[xa, xb]`, written to `out` (`m` values).
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn interval_residual<M: Model, D: Scalar>(
        self,
        model: &M,
        xa: f64,
        xb: f64,
        ya: &[D],
        yb: &[D],
        p: &[D],
        scratch: &mut [D],
        out: &mut [D],
    ) {
        match self {
            Self::FiniteDifference => fd::box_residual(model, xa, xb, ya, yb, p, scratch, out),
            Self::Collocation => {
                collocation::lobatto_residual(model, xa, xb, ya, yb, p, scratch, out)
            }
        }
    }
}
