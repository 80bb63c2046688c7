//! The Greenwood-type membrane model (paper eqs 4.8–4.13) as a [`Model`].
//!
//! States `y = (W, W', N, N')` with `N = Ψ/R` the radial stress resultant,
//! which is regular at the centre where the Airy function `Ψ` vanishes:
//!
//! ```text
//! W'' = −W'/R − N'W'/N − q/N,     q = p + a·t(G),   G = Δ + R²/2 − W,
//! N'' = −3N'/R − c·W'²/(2R²),
//! W'(0) = 0,  N'(0) = 0,  W(𝓡_f) = 0,  (1−ν)N + 𝓡_f N' = (1−ν)(T + h)  at 𝓡_f,
//! ```
//!
//! (the first line is (4.8)/(B1) with `Φ = R N`, the second (4.9)/(B2)
//! divided by `R²`). At `R = 0` the model returns the regular limits
//! `W''(0) = −q(0)/(2N(0))` and `N''(0) = −c W''(0)²/8`. The centre condition
//! `RΨ' − νΨ → 0` of (4.11) holds identically for bounded `N`, and `N'(0) = 0`
//! is the symmetry condition that replaces it.
//!
//! Parameters: `adhesion` a (λ_E² in the rescaled form, Γ𝓡_s² in the
//! five-parameter form), `pretension` T (T_ψ = λ_E²/λ_T, or 𝒯_pre), `pressure`
//! p (p_ψ or P), `delta` Δ, `nu`, `compatibility` c (1, or 1/𝓡_s²) and the
//! homotopy parameter `homotopy` s, which adds the edge tension `h = eˢ − 1`
//! (s = 0 in every physical solution; the exponential lets one continuation
//! span the decades from a nearly rigid membrane to the real one).
//! Integrals: the force `𝓕 = 2∫ t(G) R dR` (4.13, in units of πγR_s) and the
//! adhesion energy `2∫ U(G) R dR` (in units of πγa_*², Fig 5d).

use tabor_framework::{Model, Parameter, Scalar};

use crate::traction::TractionLaw;

/// Index of each parameter in [`Micro::parameters`].
pub mod param {
    /// Traction prefactor a.
    pub const ADHESION: usize = 0;
    /// Pretension T.
    pub const PRETENSION: usize = 1;
    /// Pressure p.
    pub const PRESSURE: usize = 2;
    /// Displacement Δ.
    pub const DELTA: usize = 3;
    /// Poisson ratio.
    pub const NU: usize = 4;
    /// Compatibility factor c.
    pub const COMPATIBILITY: usize = 5;
    /// Homotopy parameter s (added edge tension eˢ − 1).
    pub const HOMOTOPY: usize = 6;
}

/// The micro model with traction law `L` on `0 ≤ R ≤ 𝓡_f`.
#[derive(Clone, Debug)]
pub struct Micro<L> {
    /// The traction law.
    pub law: L,
    /// Membrane radius 𝓡_f.
    pub rf: f64,
    /// Starting parameter values (see the module docs).
    pub start: [f64; 7],
}

impl<L: TractionLaw> Micro<L> {
    /// Gap `G = Δ + R²/2 − W`.
    #[inline]
    pub fn gap<D: Scalar>(r: f64, w: D, delta: D) -> D {
        delta + 0.5 * r * r - w
    }
}

impl<L: TractionLaw> Model for Micro<L> {
    fn states(&self) -> usize {
        4
    }

    fn domain(&self) -> (f64, f64) {
        (0.0, self.rf)
    }

    fn parameters(&self) -> Vec<Parameter> {
        [
            "adhesion",
            "pretension",
            "pressure",
            "delta",
            "nu",
            "compatibility",
            "homotopy",
        ]
        .iter()
        .zip(self.start)
        .map(|(n, v)| Parameter::new(*n, v))
        .collect()
    }

    fn rhs<D: Scalar>(&self, r: f64, y: &[D], p: &[D], dy: &mut [D]) {
        let (w, dw, n, dn) = (y[0], y[1], y[2], y[3]);
        let g = Self::gap(r, w, p[param::DELTA]);
        let q = p[param::PRESSURE] + p[param::ADHESION] * self.law.traction(g);
        let c = p[param::COMPATIBILITY];
        dy[0] = dw;
        dy[2] = dn;
        if r == 0.0 {
            let d2w = -q / (n * 2.0);
            dy[1] = d2w;
            dy[3] = -c * d2w * d2w / 8.0;
        } else {
            dy[1] = -dw / r - dn * dw / n - q / n;
            dy[3] = -dn * 3.0 / r - c * dw * dw / (2.0 * r * r);
        }
    }

    fn boundary<D: Scalar>(&self, ya: &[D], yb: &[D], p: &[D], res: &mut [D]) {
        let one_minus_nu = -p[param::NU] + 1.0;
        res[0] = ya[1];
        res[1] = ya[3];
        res[2] = yb[0];
        res[3] = one_minus_nu * yb[2] + yb[3] * self.rf
            - one_minus_nu * (p[param::PRETENSION] + p[param::HOMOTOPY].exp() - 1.0);
    }

    fn state_names(&self) -> Vec<String> {
        ["W", "dW", "N", "dN"].map(String::from).to_vec()
    }

    fn integrals(&self) -> usize {
        2
    }

    fn integrand<D: Scalar>(&self, r: f64, y: &[D], p: &[D], q: &mut [D]) {
        let g = Self::gap(r, y[0], p[param::DELTA]);
        q[0] = self.law.traction(g) * (2.0 * r);
        q[1] = self.law.potential(g) * (2.0 * r);
    }

    fn outputs(&self) -> Vec<String> {
        ["force", "adhesion_energy", "w_center", "gap_center"]
            .map(String::from)
            .to_vec()
    }

    fn output<D: Scalar>(&self, ya: &[D], _yb: &[D], p: &[D], integrals: &[D], o: &mut [D]) {
        o[0] = integrals[0];
        o[1] = integrals[1];
        o[2] = ya[0];
        o[3] = p[param::DELTA] - ya[0];
    }
}
