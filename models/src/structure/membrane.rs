//! The Föppl membrane (paper eqs 4.8–4.13, Appendix B).
//!
//! States `y = (V, W', N, N')` with `V = W − Δ` the height below the
//! sphere's apex and `N = Ψ/R` the radial stress resultant, which is
//! regular at the centre where the Airy function `Ψ` vanishes:
//!
//! ```text
//! W'' = −W'/R − N'W'/N − q/N,
//! N'' = −3N'/R − c·W'²/(2R²),
//! W'(0) = 0,  N'(0) = 0,  V(𝓡_f) = −Δ,  (1−ν)N + 𝓡_f N' = (1−ν)T  at 𝓡_f,
//! ```
//!
//! (the first line is (4.8)/(B1) with `Φ = R N`, the second (4.9)/(B2)
//! divided by `R²`). At `R = 0` the regular limits are
//! `W''(0) = −q(0)/(2N(0))` and `N''(0) = −c W''(0)²/8`. The centre condition
//! `RΨ' − νΨ → 0` of (4.11) holds identically for bounded `N`, and `N'(0) = 0`
//! is the symmetry condition that replaces it.

use std::ops::{Add, Div, Mul};

use tabor_framework::Scalar;

use super::{Edge, Field, Structure};

/// The membrane: no parameters of its own.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Membrane;

impl Structure for Membrane {
    fn name(&self) -> String {
        "membrane".into()
    }

    fn state_names(&self) -> Vec<String> {
        ["V", "dW", "N", "dN"].map(String::from).to_vec()
    }

    fn centre_rows(&self) -> usize {
        2
    }

    #[inline]
    fn rhs<D, X>(&self, r: X, centre: bool, y: &[D], load: D, field: &Field<D>, dy: &mut [D])
    where
        D: Scalar + Add<X, Output = D> + Mul<X, Output = D> + Div<X, Output = D>,
        X: Copy + Mul<Output = X> + Mul<f64, Output = X>,
    {
        let (dw, n, dn) = (y[1], y[2], y[3]);
        let c = field.compatibility;
        dy[0] = dw;
        dy[2] = dn;
        if centre {
            let d2w = -load / (n * 2.0);
            dy[1] = d2w;
            dy[3] = -c * d2w * d2w / 8.0;
        } else {
            // One reciprocal of N instead of two divisions by it.
            dy[1] = -(dw / r) - (dn * dw + load) * n.recip();
            dy[3] = -dn * 3.0 / r - c * dw * dw / (r * r * 2.0);
        }
    }

    fn centre<D: Scalar>(&self, y: &[D], _: &Field<D>, res: &mut [D]) {
        res[0] = y[1];
        res[1] = y[3];
    }

    fn edge<D: Scalar>(&self, y: &[D], edge: &Edge<D>, res: &mut [D]) {
        let one_minus_nu = -edge.nu + 1.0;
        res[0] = y[0] + edge.delta;
        res[1] = one_minus_nu * y[2] + y[3] * edge.radius - one_minus_nu * edge.tension;
    }

    /// The membrane's vertical stress resultant `−𝓡_f N W'` at the clamp.
    fn clamp_load(&self, y: &[f64], edge: &Edge<f64>) -> f64 {
        -edge.radius * y[2] * y[1]
    }

    fn flat(&self, delta: f64, tension: f64) -> Vec<f64> {
        vec![-delta, 0.0, tension, 0.0]
    }
}
