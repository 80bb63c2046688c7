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
mod dense;
mod fd;
pub(crate) mod gauss;

pub use collocation::residual_estimate;
pub(crate) use dense::{Interpolant, Nodal};
pub use gauss::POINTS as GAUSS_POINTS;

use crate::jacobian::with_rhs_derivatives;
use crate::model::Model;
use crate::scalar::Scalar;
use crate::unroll::with_constant;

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
    /// Gauss–Legendre collocation with `points` points per interval
    /// (`2 ≤ points ≤ 7`, [`GAUSS_POINTS`]): order `2 points` at the nodes,
    /// `points + 1` between them, the scheme of COLNEW and AUTO-07p. The
    /// stage unknowns are condensed interval by interval (see
    /// `discretise::gauss`), so the global system has the same block
    /// structure as the other schemes; `f` is never evaluated at a node.
    Gauss {
        /// Collocation points per interval.
        points: usize,
    },
}

impl Scheme {
    /// Order of accuracy at the nodes.
    pub fn order(self) -> usize {
        match self {
            Self::FiniteDifference => 2,
            Self::Collocation => 4,
            Self::Gauss { points } => 2 * points,
        }
    }

    /// Whether the scheme evaluates `f` at the nodes (collocation) or only
    /// at the interval midpoints (the box scheme).
    pub(crate) fn reads_nodes(self) -> bool {
        self == Self::Collocation
    }

    /// The midpoint state at which `f` is evaluated inside the interval:
    /// `(y_a + y_b)/2`, plus `h (f_a − f_b)/8` for collocation.
    pub(crate) fn midpoint(
        self,
        h: f64,
        ya: &[f64],
        yb: &[f64],
        fa: &[f64],
        fb: &[f64],
        ym: &mut [f64],
    ) {
        for j in 0..ya.len() {
            ym[j] = 0.5 * (ya[j] + yb[j]);
            if self == Self::Collocation {
                ym[j] += h / 8.0 * (fa[j] - fb[j]);
            }
        }
    }

    /// The local Jacobian block `[∂r/∂y_a, ∂r/∂y_b, ∂r/∂p]` (row-major,
    /// `m × (2m + k)`) of one interval from the model derivatives at its
    /// ends and midpoint — the chain rule through the scheme's own formula
    /// (as scipy's `construct_global_jac`); the model derivatives themselves
    /// come from dual numbers. `da = [∂f/∂y | ∂f/∂p]` at `a` (`m × (m + k)`
    /// row-major), likewise `db`, `dm` at the midpoint.
    ///
    /// With `F = ∂f/∂y`, `P = ∂f/∂p`, `c = h/8` and the weights `w_a, w_m`
    /// of the ends and the midpoint (`0, 1` for the box scheme):
    ///
    /// ```text
    /// ∂r/∂y_a = −I/h − w_a F_a − w_m F_m (I/2 + c F_a)
    /// ∂r/∂y_b =  I/h − w_a F_b − w_m F_m (I/2 − c F_b)
    /// ∂r/∂p   = −w_a (P_a + P_b) − w_m (P_m + c F_m (P_a − P_b))
    /// ```
    ///
    /// The product `F_m [F_a, −F_b, P_a − P_b]` is added row by row, skipping
    /// the structural zeros of `F_m` (it vanishes for the box scheme).
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn interval_jacobian(
        self,
        h: f64,
        da: &[f64],
        db: &[f64],
        dm: &[f64],
        m: usize,
        k: usize,
        block: &mut [f64],
    ) {
        // The product's loops are `m` long (see `crate::unroll`).
        with_constant!(m, [1, 2, 3, 4, 5, 6, 7, 8] => |m| {
            self.interval_kernel(h, [da, db, dm], (m, k), block)
        })
    }

    /// [`Scheme::interval_jacobian`] for the (constant) sizes `(m, k)`.
    #[inline(always)]
    fn interval_kernel(
        self,
        h: f64,
        [da, db, dm]: [&[f64]; 3],
        (m, k): (usize, usize),
        block: &mut [f64],
    ) {
        let wd = m + k;
        let w = 2 * m + k;
        let (wa, wm, c) = match self {
            Self::Collocation => (1.0 / 6.0, 4.0 / 6.0, h / 8.0),
            // The box scheme; Gauss blocks come from `gauss::jacobian_blocks`.
            _ => (0.0, 1.0, 0.0),
        };
        let (inv_h, scale) = (1.0 / h, -wm * c);
        let rows = da
            .chunks_exact(wd)
            .zip(db.chunks_exact(wd))
            .zip(dm.chunks_exact(wd));
        for (r, (out, ((fa, fb), fm))) in block.chunks_exact_mut(w).zip(rows).enumerate() {
            let (left, rest) = out.split_at_mut(m);
            let (right, params) = rest.split_at_mut(m);
            for j in 0..m {
                left[j] = -wa * fa[j] - 0.5 * wm * fm[j];
                right[j] = -wa * fb[j] - 0.5 * wm * fm[j];
            }
            for l in 0..k {
                params[l] = -wa * (fa[m + l] + fb[m + l]) - wm * fm[m + l];
            }
            left[r] -= inv_h;
            right[r] += inv_h;
            if c == 0.0 {
                continue;
            }
            let sources = da.chunks_exact(wd).zip(db.chunks_exact(wd));
            for (&coefficient, (ga, gb)) in fm[..m].iter().zip(sources) {
                // ∂f/∂y is mostly structural zeros (`W' = dW`, unread states).
                if coefficient == 0.0 {
                    continue;
                }
                let a = scale * coefficient;
                for q in 0..m {
                    left[q] += a * ga[q];
                    right[q] -= a * gb[q];
                }
                for l in 0..k {
                    params[l] += a * (ga[m + l] - gb[m + l]);
                }
            }
        }
    }

    /// The residuals of every interval of the mesh `x` (`m` rows each, in
    /// interval order) at the nodal `values`, written to `out`.
    ///
    /// Collocation evaluates `f` once per node (each node's value serves the
    /// two intervals that share it) and once per midpoint: `2N + 1`
    /// evaluations of `f` instead of `3N`. The box scheme needs only the
    /// midpoints; the Gauss scheme solves each interval's stage equations.
    #[inline]
    pub(crate) fn interval_residuals<M: Model, D: Scalar>(
        self,
        model: &M,
        x: &[f64],
        values: &[D],
        p: &[D],
        stages: &gauss::StageCache,
        out: &mut [D],
    ) {
        let m = model.states();
        let zero = D::from(0.0);
        let mut scratch = vec![zero; 2 * m];
        match self {
            Self::FiniteDifference => {
                for (i, (xs, r)) in x.windows(2).zip(out.chunks_exact_mut(m)).enumerate() {
                    let (ya, yb) = (
                        &values[i * m..(i + 1) * m],
                        &values[(i + 1) * m..(i + 2) * m],
                    );
                    fd::box_residual(model, xs[0], xs[1], ya, yb, p, &mut scratch, r);
                }
            }
            Self::Collocation => {
                let mut f = vec![zero; x.len() * m];
                for (i, (&xi, fi)) in x.iter().zip(f.chunks_exact_mut(m)).enumerate() {
                    model.rhs(xi, &values[i * m..(i + 1) * m], p, fi);
                }
                for (i, (xs, r)) in x.windows(2).zip(out.chunks_exact_mut(m)).enumerate() {
                    let ends = (&values[i * m..(i + 2) * m], &f[i * m..(i + 2) * m]);
                    collocation::lobatto_residual(model, (xs[0], xs[1]), ends, p, &mut scratch, r);
                }
            }
            Self::Gauss { points } => {
                let real: Vec<f64> = p.iter().map(|v| v.re()).collect();
                with_rhs_derivatives(model, &real, (&[], &[]), |derivatives| {
                    gauss::residuals(model, (x, points), (values, p), (stages, derivatives), out)
                });
            }
        }
    }
}
