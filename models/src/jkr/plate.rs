//! The macroscopic (JKR-type) model of a clamped plate without stretching
//! (docs/plates.md): inside the contact radius the plate follows the
//! sphere, outside it is a free biharmonic plate, deflection and slope are
//! continuous at the contact line, and the radial curvature jumps by
//! `[κ] = √(2γ/D)` (energy release rate `G = D[κ]²/2 = γ`).
//!
//! Units: `r̂ = r/R_f`, `ŵ = w R_s/R_f²`, so the sphere is
//! `ŵ = δ̂ + r̂²/2` (apex `δ̂ = δR_s/R_f²`, pulling raises it) and the one
//! adhesion group is the curvature jump in units of the sphere's,
//! `κ̂ = R_s √(2γ/D)`. Outside, `ŵ = A + B r̂² + C ln r̂ + E r̂² ln r̂`; the
//! force is `F/(πγR_s) = 16E/κ̂²` (the shear `8πD E/R_s` of the
//! `r̂² ln r̂` term) and the energy `Π/(D R_f²/R_s²) = Û − πα²κ̂²/2`.

use crate::error::{check_positive, ModelError};
use crate::tabor::check_nu;

/// The macro plate with curvature jump `kappa` = κ̂ and Poisson ratio `nu`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PlateJkr {
    /// κ̂ = R_s √(2γ/D).
    pub kappa: f64,
    /// Poisson ratio (enters the energy, not the equilibrium).
    pub nu: f64,
}

/// The free plate `ŵ = A + B r̂² + C ln r̂ + E r̂² ln r̂` outside the contact
/// line `alpha = a/R_f` with the sphere's apex at `delta`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PlateState {
    /// Contact radius over R_f.
    pub alpha: f64,
    /// Apex height δ̂.
    pub delta: f64,
    /// `[A, B, C, E]`.
    pub coefficients: [f64; 4],
}

impl PlateState {
    /// `(ŵ, ŵ', ŵ'')` at `r`.
    pub fn at(&self, r: f64) -> (f64, f64, f64) {
        let [a, b, c, e] = self.coefficients;
        let l = r.ln();
        (
            a + b * r * r + c * l + e * r * r * l,
            2.0 * b * r + c / r + e * r * (2.0 * l + 1.0),
            2.0 * b - c / (r * r) + e * (2.0 * l + 3.0),
        )
    }
}

/// Gauss–Legendre panels of the outer bending energy.
const PANELS: usize = 64;

impl PlateJkr {
    /// # Errors
    /// [`ModelError::Parameter`] for `kappa ≤ 0` or ν out of range.
    pub fn new(kappa: f64, nu: f64) -> Result<Self, ModelError> {
        check_positive("kappa", kappa)?;
        check_nu(nu)?;
        Ok(Self { kappa, nu })
    }

    /// The free plate for contact radius `alpha` ∈ (0, 1) and apex `delta`:
    /// `ŵ(α) = δ̂ + α²/2`, `ŵ'(α) = α`, `ŵ(1) = ŵ'(1) = 0`.
    pub fn outer(&self, alpha: f64, delta: f64) -> PlateState {
        let row = |r: f64| {
            let l = r.ln();
            (
                [1.0, r * r, l, r * r * l],
                [0.0, 2.0 * r, 1.0 / r, r * (2.0 * l + 1.0)],
            )
        };
        let ((wa, sa), (w1, s1)) = (row(alpha), row(1.0));
        let m = [wa, sa, w1, s1];
        let rhs = [delta + 0.5 * alpha * alpha, alpha, 0.0, 0.0];
        PlateState {
            alpha,
            delta,
            coefficients: solve4(m, rhs),
        }
    }

    /// The equilibrium at contact radius `alpha`: `δ̂` from the contact-line
    /// condition `ŵ''(α⁺) = 1 − κ̂` (the free plate curves less than the
    /// sphere, so the gap opens outside), which is affine in `δ̂`.
    pub fn at_contact(&self, alpha: f64) -> PlateState {
        let curvature = |d: f64| self.outer(alpha, d).at(alpha).2;
        let (c0, c1) = (curvature(0.0), curvature(1.0));
        let delta = (1.0 - self.kappa - c0) / (c1 - c0);
        self.outer(alpha, delta)
    }

    /// Pulling force `F/(πγR_s)` of a state.
    pub fn force(&self, state: &PlateState) -> f64 {
        16.0 * state.coefficients[3] / (self.kappa * self.kappa)
    }

    /// Total energy `Π/(D R_f²/R_s²)`: bending inside (`(1+ν)πα²`, the
    /// sphere's curvature in both directions) and outside, less the
    /// adhesion `πα²κ̂²/2`.
    pub fn energy(&self, state: &PlateState) -> f64 {
        let alpha = state.alpha;
        let density = |r: f64| {
            let (_, s, c) = state.at(r);
            let hoop = s / r;
            0.5 * ((c + hoop).powi(2) - 2.0 * (1.0 - self.nu) * c * hoop)
                * 2.0
                * std::f64::consts::PI
                * r
        };
        let width = (1.0 - alpha) / PANELS as f64;
        let outer: f64 = (0..PANELS)
            .map(|k| {
                let mid = alpha + (k as f64 + 0.5) * width;
                GAUSS
                    .iter()
                    .map(|(x, w)| w * density(mid + 0.5 * width * x))
                    .sum::<f64>()
                    * 0.5
                    * width
            })
            .sum();
        let area = std::f64::consts::PI * alpha * alpha;
        (1.0 + self.nu) * area + outer - 0.5 * area * self.kappa * self.kappa
    }

    /// The force-controlled pull-off: the largest force along the
    /// equilibria, by golden section on `α` in `[lo, hi]` (where the force
    /// is unimodal), to `tol` in α; `None` if that maximum lies at an end of
    /// the bracket (no tensile maximum inside: for κ̂ ≤ 2 the force falls
    /// from 0 at α → 0, and for large κ̂ it still rises where the contact
    /// reaches the clamp) or is not tensile.
    pub fn pull_off(&self, lo: f64, hi: f64, tol: f64) -> Option<PlateState> {
        let f = |a: f64| self.force(&self.at_contact(a));
        let g = 0.5 * (5f64.sqrt() - 1.0);
        let (mut a, mut b) = (lo, hi);
        while b - a > tol {
            let (x1, x2) = (b - g * (b - a), a + g * (b - a));
            if f(x1) > f(x2) {
                b = x2;
            } else {
                a = x1;
            }
        }
        let alpha = 0.5 * (a + b);
        let state = self.at_contact(alpha);
        let inside = alpha - lo > 2.0 * tol && hi - alpha > 2.0 * tol;
        (inside && self.force(&state) > 0.0).then_some(state)
    }
}

/// 5-point Gauss–Legendre nodes and weights on [−1, 1].
const GAUSS: [(f64, f64); 5] = [
    (0.0, 0.568_888_888_888_888_9),
    (-0.538_469_310_105_683_1, 0.478_628_670_499_366_5),
    (0.538_469_310_105_683_1, 0.478_628_670_499_366_5),
    (-0.906_179_845_938_664, 0.236_926_885_056_189_08),
    (0.906_179_845_938_664, 0.236_926_885_056_189_08),
];

/// `m x = rhs` by Gaussian elimination with partial pivoting.
fn solve4(mut m: [[f64; 4]; 4], mut rhs: [f64; 4]) -> [f64; 4] {
    for col in 0..4 {
        let pivot = (col..4)
            .max_by(|&i, &j| m[i][col].abs().total_cmp(&m[j][col].abs()))
            .unwrap_or(col);
        m.swap(col, pivot);
        rhs.swap(col, pivot);
        for row in col + 1..4 {
            let factor = m[row][col] / m[col][col];
            for k in col..4 {
                m[row][k] -= factor * m[col][k];
            }
            rhs[row] -= factor * rhs[col];
        }
    }
    let mut x = [0.0; 4];
    for row in (0..4).rev() {
        let tail: f64 = (row + 1..4).map(|k| m[row][k] * x[k]).sum();
        x[row] = (rhs[row] - tail) / m[row][row];
    }
    x
}
