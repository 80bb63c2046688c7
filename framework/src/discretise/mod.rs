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

pub(crate) use collocation::hermite;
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
    /// row-major), likewise `db`, `dm` at the midpoint; `dymat` is scratch.
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn interval_jacobian(
        self,
        h: f64,
        da: &[f64],
        db: &[f64],
        dm: &[f64],
        m: usize,
        k: usize,
        dymat: &mut Vec<f64>,
        block: &mut [f64],
    ) {
        let wd = m + k;
        let w = 2 * m + k;
        let c = if self == Self::Collocation {
            h / 8.0
        } else {
            0.0
        };
        // The local block is assembled in `block` in three steps:
        // 1. block ← ∂y_m/∂(y_a, y_b, p) = [I/2 + c Fa, I/2 − c Fb, c (Fpa − Fpb)] (m × w);
        for j in 0..m {
            let row = &mut block[j * w..(j + 1) * w];
            for col in 0..m {
                row[col] = c * da[j * wd + col];
                row[m + col] = -c * db[j * wd + col];
            }
            for l in 0..k {
                row[2 * m + l] = c * (da[j * wd + m + l] - db[j * wd + m + l]);
            }
            row[j] += 0.5;
            row[m + j] += 0.5;
        }
        // 2. d f_m = Fm · (∂y_m/∂·) + [0, 0, Fpm], row by row into a small buffer;
        // 3. r = (y_b − y_a)/h − weights·(f_a, f_m, f_b).
        let (wa, wm) = match self {
            Self::FiniteDifference => (0.0, 1.0),
            Self::Collocation => (1.0 / 6.0, 4.0 / 6.0),
        };
        dymat.clear();
        dymat.extend_from_slice(&block[..m * w]);
        for r in 0..m {
            let out = &mut block[r * w..(r + 1) * w];
            for col in 0..w {
                let mut dfm = 0.0;
                for j in 0..m {
                    dfm += dm[r * wd + j] * dymat[j * w + col];
                }
                out[col] = -wm * dfm;
            }
            for l in 0..k {
                out[2 * m + l] -=
                    wm * dm[r * wd + m + l] + wa * (da[r * wd + m + l] + db[r * wd + m + l]);
            }
            for col in 0..m {
                out[col] -= wa * da[r * wd + col];
                out[m + col] -= wa * db[r * wd + col];
            }
            out[r] -= 1.0 / h;
            out[m + r] += 1.0 / h;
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
