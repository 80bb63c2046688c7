//! The Greenwood-type membrane model (paper eqs 4.8–4.13) as a [`Model`].
//!
//! States `y = (V, W', N, N')` with `V = W − Δ` the membrane's height
//! measured from the sphere's apex and `N = Ψ/R` the radial stress
//! resultant, which is regular at the centre where the Airy function `Ψ`
//! vanishes:
//!
//! ```text
//! W'' = −W'/R − N'W'/N − q/N,     q = p + a·t(G),   G = R²/2 − V,
//! N'' = −3N'/R − c·W'²/(2R²),
//! W'(0) = 0,  N'(0) = 0,  V(𝓡_f) = −Δ,  (1−ν)N + 𝓡_f N' = (1−ν)(T + h)  at 𝓡_f,
//! ```
//!
//! The gap is a difference of O(1) numbers even where the membrane and the
//! sphere are far above the clamp (a pressure bulge of 10⁶ z0): with `W`
//! as the state it would be `Δ − W` of two such heights, and Newton's
//! relative tolerance on `W` alone would blur the gap by 10⁻³.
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
//! Parameter `contact` is the contact radius `a`, an unknown of the
//! [`Geometry::Split`] layout (see [`super::split`]); the disc ignores it.
//! Integrals: the force `𝓕 = 2∫ t(G) R dR` (4.13, in units of πγR_s) and the
//! adhesion energy `2∫ U(G) R dR` (in units of πγa_*², Fig 5d).

use tabor_framework::{Model, Parameter, Scalar};

use super::equations::membrane;
use super::split;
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
    /// Contact radius a (unknown of the split geometry).
    pub const CONTACT: usize = 7;
}

/// How the membrane's radius is laid out on the computational interval.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Geometry {
    /// `0 ≤ R ≤ 𝓡_f` directly, states `(W, W', N, N')`.
    Disc,
    /// Cut at the contact line `R = a` and both sides mapped onto `[0, 1]`,
    /// states `(W, W', N, N')` inside then outside (see [`super::split`]).
    Split,
}

/// The micro model with traction law `L` on `0 ≤ R ≤ 𝓡_f`.
#[derive(Clone, Debug)]
pub struct Micro<L> {
    /// The traction law.
    pub law: L,
    /// Membrane radius 𝓡_f.
    pub rf: f64,
    /// Starting parameter values (see the module docs).
    pub start: [f64; 8],
    /// Layout of the radius.
    pub geometry: Geometry,
    /// Stretch of the split geometry's outer map (see [`split::outer_stretch`]; 0: cubic).
    pub outer_stretch: f64,
}

impl<L: TractionLaw> Micro<L> {
    /// The membrane `(R, W)` of a solution at its mesh nodes, in increasing `R`
    /// (both sides of the split geometry joined at the contact line).
    pub fn profile(&self, solution: &tabor_framework::problem::Solution) -> Vec<(f64, f64)> {
        let x = solution.mesh.nodes();
        let m = solution.values.len() / x.len();
        let at = |i: usize, j: usize| solution.values[i * m + j];
        // W = V + Δ.
        let delta = solution.params[param::DELTA];
        let w = |i: usize, j: usize| at(i, j) + delta;
        match self.geometry {
            Geometry::Disc => x.iter().enumerate().map(|(i, &r)| (r, w(i, 0))).collect(),
            Geometry::Split => {
                let a = solution.params[param::CONTACT];
                let inside = x
                    .iter()
                    .enumerate()
                    .map(|(i, &xi)| (split::inner(xi, a).0, w(i, 0)));
                let outside =
                    x.iter().enumerate().rev().skip(1).map(|(i, &xi)| {
                        (split::outer(xi, a, self.rf, self.outer_stretch).0, w(i, 4))
                    });
                inside.chain(outside).collect()
            }
        }
    }
}

impl<L: TractionLaw> Model for Micro<L> {
    fn states(&self) -> usize {
        match self.geometry {
            Geometry::Disc => 4,
            Geometry::Split => 8,
        }
    }

    fn domain(&self) -> (f64, f64) {
        match self.geometry {
            Geometry::Disc => (0.0, self.rf),
            Geometry::Split => (0.0, 1.0),
        }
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
            "contact",
        ]
        .iter()
        .zip(self.start)
        .map(|(n, v)| Parameter::new(*n, v))
        .collect()
    }

    fn rhs<D: Scalar>(&self, x: f64, y: &[D], p: &[D], dy: &mut [D]) {
        let mut q = [D::from(0.0); 2];
        self.rhs_and_integrand(x, y, p, dy, &mut q);
    }

    /// Both sides of the split geometry are mapped onto `[0, 1]`: their
    /// derivatives scale with `dR/dξ`, and the force integrand is the inner
    /// side's minus the outer's (the outer one runs from the clamp inwards).
    fn rhs_and_integrand<D: Scalar>(&self, x: f64, y: &[D], p: &[D], dy: &mut [D], q: &mut [D]) {
        match self.geometry {
            Geometry::Disc => membrane(&self.law, x, x == 0.0, y, p, dy, q),
            Geometry::Split => {
                let a = p[param::CONTACT];
                let (mut qi, mut qo) = ([D::from(0.0); 2], [D::from(0.0); 2]);
                let (r, dr) = split::inner(x, a);
                membrane(&self.law, r, x == 0.0, &y[..4], p, &mut dy[..4], &mut qi);
                let (r, dr_out) = split::outer(x, a, self.rf, self.outer_stretch);
                membrane(&self.law, r, false, &y[4..], p, &mut dy[4..], &mut qo);
                dy[..4].iter_mut().for_each(|d| *d *= dr);
                dy[4..].iter_mut().for_each(|d| *d *= dr_out);
                for j in 0..2 {
                    q[j] = qi[j] * dr - qo[j] * dr_out;
                }
            }
        }
    }

    fn boundary<D: Scalar>(&self, ya: &[D], yb: &[D], p: &[D], res: &mut [D]) {
        let one_minus_nu = -p[param::NU] + 1.0;
        let tension = p[param::PRETENSION] + p[param::HOMOTOPY].exp() - 1.0;
        let (centre, edge) = match self.geometry {
            Geometry::Disc => (ya, yb),
            Geometry::Split => (ya, &ya[4..]),
        };
        res[0] = centre[1];
        res[1] = centre[3];
        res[2] = edge[0] + p[param::DELTA];
        res[3] = one_minus_nu * edge[2] + edge[3] * self.rf - one_minus_nu * tension;
        if self.geometry == Geometry::Split {
            for j in 0..4 {
                res[4 + j] = yb[j] - yb[4 + j];
            }
        }
    }

    fn state_names(&self) -> Vec<String> {
        let names = ["V", "dW", "N", "dN"];
        match self.geometry {
            Geometry::Disc => names.map(String::from).to_vec(),
            Geometry::Split => names
                .iter()
                .map(|n| format!("{n}_in"))
                .chain(names.iter().map(|n| format!("{n}_out")))
                .collect(),
        }
    }

    fn integrals(&self) -> usize {
        2
    }

    fn integrand<D: Scalar>(&self, x: f64, y: &[D], p: &[D], q: &mut [D]) {
        let mut dy = vec![D::from(0.0); self.states()];
        self.rhs_and_integrand(x, y, p, &mut dy, q);
    }

    fn outputs(&self) -> Vec<String> {
        let mut names = vec!["force", "adhesion_energy", "w_center", "gap_center"];
        if self.geometry == Geometry::Split {
            names.extend(["contact_radius", "contact_gap"]);
        }
        names.into_iter().map(String::from).collect()
    }

    fn output<D: Scalar>(&self, ya: &[D], yb: &[D], p: &[D], integrals: &[D], o: &mut [D]) {
        o[0] = integrals[0];
        o[1] = integrals[1];
        o[2] = ya[0] + p[param::DELTA];
        o[3] = -ya[0];
        if self.geometry == Geometry::Split {
            let a = p[param::CONTACT];
            o[4] = a;
            o[5] = a * a * 0.5 - yb[0];
        }
    }
}
