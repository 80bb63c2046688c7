//! The axisymmetric Föppl–von Kármán plate: the membrane of
//! [`Membrane`](super::Membrane) with bending stiffness (docs/plates.md).
//!
//! In the rescaled form of Appendix B the out-of-plane equation (B1) gains
//! the bending term `D̄ ∇⁴W` with `D̄ = D/(Et z0²)` (the `bending`
//! parameter), and the compatibility equation (B2) is the membrane's:
//!
//! ```text
//! D̄ ∇⁴W = N ∇²W + N'W' + q,      N'' = −3N'/R − c·W'²/(2R²),
//! ```
//!
//! with `N = Ψ/R` as for the membrane (`N∇²W + N'W' = (ΨW')'/R`). States
//! `y = (V, W', M, Q, N, N')` with `M = D̄ ∇²W` (the moment sum
//! `(M_r + M_θ)/(1 + ν)`) and `Q = M'` (the transverse shear resultant),
//! both bounded at the centre and as `D̄ → 0`:
//!
//! ```text
//! W'' = M/D̄ − W'/R,   M' = Q,   Q' = −Q/R + N M/D̄ + N'W' + q,
//! W'(0) = 0, Q(0) = 0, N'(0) = 0,
//! V(𝓡_f) = −Δ, W'(𝓡_f) = 0, (1−ν)N + 𝓡_f N' = (1−ν)T  at 𝓡_f.
//! ```
//!
//! At `R = 0` the `1/R` terms have the regular limits `W''(0) = M/(2D̄)`,
//! `Q'(0) = (N M/D̄ + q)/2` and `N''(0) = −c W''(0)²/8` (the membrane's).

use std::ops::{Add, Div, Mul};

use tabor_framework::{Parameter, Scalar};

use super::{Edge, Field, Structure};
use crate::error::{check_positive, ParameterError};

/// Name of the plate's own parameter, the rescaled bending stiffness D̄.
pub const BENDING: &str = "bending";

/// The clamped plate with rescaled bending stiffness `bending` = D̄ > 0.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Plate {
    /// D̄ = D/(Et z0²) (its starting value; the model's `bending`
    /// parameter can be changed or continued by name).
    pub bending: f64,
}

impl Plate {
    /// The plate with bending stiffness `bending`.
    ///
    /// # Errors
    /// [`ParameterError`] unless `bending` is positive and finite.
    pub fn new(bending: f64) -> Result<Self, ParameterError> {
        let plate = Self { bending };
        plate.validate()?;
        Ok(plate)
    }
}

impl Structure for Plate {
    fn name(&self) -> String {
        "plate".into()
    }

    fn state_names(&self) -> Vec<String> {
        ["V", "dW", "M", "Q", "N", "dN"].map(String::from).to_vec()
    }

    fn centre_rows(&self) -> usize {
        3
    }

    fn parameters(&self) -> Vec<Parameter> {
        vec![Parameter::new(BENDING, self.bending)]
    }

    #[inline]
    fn rhs<D, X>(&self, r: X, centre: bool, y: &[D], load: D, field: &Field<D>, dy: &mut [D])
    where
        D: Scalar + Add<X, Output = D> + Mul<X, Output = D> + Div<X, Output = D>,
        X: Copy + Mul<Output = X> + Mul<f64, Output = X>,
    {
        let (dw, m, q, n, dn) = (y[1], y[2], y[3], y[4], y[5]);
        let c = field.compatibility;
        let laplacian = m * field.own[0].recip();
        dy[0] = dw;
        dy[2] = q;
        dy[4] = dn;
        if centre {
            let d2w = laplacian * 0.5;
            dy[1] = d2w;
            dy[3] = (n * laplacian + load) * 0.5;
            dy[5] = -c * d2w * d2w / 8.0;
        } else {
            dy[1] = laplacian - dw / r;
            dy[3] = -(q / r) + n * laplacian + dn * dw + load;
            dy[5] = -dn * 3.0 / r - c * dw * dw / (r * r * 2.0);
        }
    }

    fn centre<D: Scalar>(&self, y: &[D], _: &Field<D>, res: &mut [D]) {
        res[0] = y[1];
        res[1] = y[3];
        res[2] = y[5];
    }

    fn edge<D: Scalar>(&self, y: &[D], edge: &Edge<D>, res: &mut [D]) {
        let one_minus_nu = -edge.nu + 1.0;
        res[0] = y[0] + edge.delta;
        res[1] = y[1];
        res[2] = one_minus_nu * y[4] + y[5] * edge.radius - one_minus_nu * edge.tension;
    }

    /// The plate's vertical resultant `𝓡_f (Q − N W')` at the clamp (the
    /// equation times `R`, integrated: `R(Q − N W') = ∫₀ᴿ q R dR`).
    fn clamp_load(&self, y: &[f64], edge: &Edge<f64>) -> f64 {
        edge.radius * (y[3] - y[4] * y[1])
    }

    fn flat(&self, delta: f64, tension: f64) -> Vec<f64> {
        vec![-delta, 0.0, 0.0, 0.0, tension, 0.0]
    }

    /// `bending` = D̄ must be positive and finite.
    fn validate(&self) -> Result<(), ParameterError> {
        check_positive(BENDING, self.bending).map(|_| ())
    }

    /// The clamp's bending layer `√(D̄/N)`: outside it the plate is the
    /// membrane, inside it bending brings the slope to zero.
    fn edge_layer(&self, own: &[f64], tension: f64) -> Option<f64> {
        Some((own[0] / tension).sqrt())
    }
}
