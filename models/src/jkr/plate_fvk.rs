//! The macroscopic (JKR-type) Föppl–von Kármán plate: the membrane macro
//! model of [`Jkr`](super::Jkr) with bending stiffness (docs/plates.md,
//! "The macro plate with stretching").
//!
//! Units and groups are the membrane's (3.12)–(3.13) in the δ_macro scaling,
//! plus one: the bending stiffness `𝒟 = D/(Et a_*²)` (the `bending`
//! parameter), in which the curvature jump `√(2γ/D)` of the contact line is
//! `κ̂ = R̄_s √(2Γ/𝒟)` in units of the sphere's curvature. Inside the contact
//! radius `A` the plate follows the sphere and slides on it (its in-plane
//! state is the membrane's, which gives the continuity row (3.16)); outside,
//! on `R̄ = A (R̄_f/A)^s`, the states `y = (W̄, W̄', M, Q, Φ̄, Φ̄')` with
//! `M = 𝒟 ∇²W̄` and `Q = M'` obey
//!
//! ```text
//! W̄'' = M/𝒟 − W̄'/R̄,   M' = Q,   Q' = −Q/R̄ + (Φ̄'W̄' + Φ̄W̄'')/R̄ + P,
//! Φ̄'' = −Φ̄'/R̄ + Φ̄/R̄² − c W̄'²/(2 R̄ R̄_s²)
//! at A:   W̄' = A,  W̄''(A⁺) = 1 − a κ̂  (×𝒟: M − 𝒟(1 + W̄'/A) + a R̄_s√(2Γ𝒟) = 0),
//!         Φ̄ − AΦ̄' = c A³/(8 R̄_s²),  W̄ − A²/2 = Δ̄
//! at R̄_f: W̄ = 0,  W̄' = 0,  Φ̄' − νΦ̄/R̄_f = (1 − ν) 𝒯_pre
//! force:  𝓕 = 2 (A Q − Φ̄ W̄' − P A²/2)/(Γ R̄_s²)   at A (and at R̄_f)
//! ```
//!
//! (`c = 1`; `c = 0` switches stretching off, the plate of
//! [`PlateJkr`](super::PlateJkr) when there is no pretension or pressure;
//! `a` is the adhesion switch, and freeing it at fixed `A` and `Δ̄` gives
//! the constrained state with the jump `aκ̂`). Seven rows for six states:
//! one of `contact_radius`, `delta` is free.
//!
//! The outputs are the force at both ends (vertical equilibrium makes them
//! equal) and the potential `Π̄ = Π/(Et a_*²)` without the adhesion term:
//! bending, stretching (both sides) less the pressure's work, whose
//! derivative in `A` at fixed `Δ̄` is the energy release `2πΓA a²`.

use tabor_framework::scalar::lift;
use tabor_framework::{Model, Parameter, Scalar};

use super::model::log_radius;

/// The macro plate with fixed Γ, 𝒯_pre, P, ν, stretching `c` and the
/// derived R̄_s, R̄_f.
#[derive(Clone, Debug)]
pub struct PlateFvk {
    /// Γ = γ/Et.
    pub gamma: f64,
    /// 𝒯_pre = T_pre/Et.
    pub t_pre: f64,
    /// P = pR_s/Et.
    pub pressure: f64,
    /// Poisson ratio.
    pub nu: f64,
    /// Stretching factor `c` (1; 0 for the plate without stretching).
    pub stretching: f64,
    /// R̄_s from (3.24).
    pub rs_bar: f64,
    /// R̄_f = R̄_s/α.
    pub rf_bar: f64,
    /// Starting values of the parameters.
    pub start: PlateFvkParameters,
}

/// The macro plate's parameters.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PlateFvkParameters {
    /// Contact radius A.
    pub contact_radius: f64,
    /// Displacement Δ̄.
    pub delta: f64,
    /// Adhesion switch a (the jump is aκ̂).
    pub adhesion: f64,
    /// 𝒟 = D/(Et a_*²) > 0.
    pub bending: f64,
}

/// Position of each parameter in the parameter vector.
const CONTACT_RADIUS: usize = 0;
const DELTA: usize = 1;
const ADHESION: usize = 2;
const BENDING: usize = 3;
/// Positions of the outputs.
const FORCE: usize = 0;
const CLAMP_FORCE: usize = 1;
const ENERGY: usize = 2;

impl PlateFvk {
    /// The curvature jump κ̂ = R̄_s √(2Γ/𝒟) at bending `bending`.
    pub fn kappa(&self, bending: f64) -> f64 {
        self.rs_bar * (2.0 * self.gamma / bending).sqrt()
    }

    /// Energy density of the free plate per unit `R̄` (over π): bending,
    /// stretching, less twice the pressure's work.
    fn density<D: Scalar>(&self, r: D, y: &[D], bending: D) -> D {
        let (w, dw, m, phi, dphi) = (y[0], y[1], y[2], y[4], y[5]);
        let hoop = dw / r;
        let radial = m / bending - hoop;
        let rs2 = self.rs_bar * self.rs_bar;
        let bend = ((radial + hoop) * (radial + hoop) - radial * hoop * (2.0 * (1.0 - self.nu)))
            * bending
            / rs2;
        let n = phi / r;
        let stretch = n * n + dphi * dphi - n * dphi * (2.0 * self.nu);
        (bend + stretch - w * (2.0 * self.pressure / rs2)) * r
    }

    /// The contact zone's share of `Π̄` (over π) at contact radius `a` with
    /// `Φ̄(A) = phi` and apex `delta`: the sphere's bending `(1+ν)𝒟A²/R̄_s²`,
    /// the stretching of `Φ̄ = C R̄ + K R̄³` (`K = −c/(16R̄_s²)`, `C` from
    /// `Φ̄(A)`), less the pressure's work on `Δ̄ + R̄²/2`.
    fn contact_energy<D: Scalar>(&self, a: D, phi: D, delta: D, bending: D) -> D {
        let rs2 = self.rs_bar * self.rs_bar;
        let x = a * a;
        let k = -self.stretching / (16.0 * rs2);
        let c = phi / a - x * k;
        let nu = self.nu;
        let stretch = (c * c * (2.0 * (1.0 - nu)) * x
            + c * x * x * (4.0 * (1.0 - nu) * k)
            + x * x * x * ((10.0 - 6.0 * nu) * k * k / 3.0))
            * 0.5;
        let bend = bending * x * ((1.0 + nu) / rs2);
        let work = (delta * x + x * x * 0.25) * (self.pressure / rs2);
        bend + stretch - work
    }
}

impl Model for PlateFvk {
    fn states(&self) -> usize {
        6
    }

    fn domain(&self) -> (f64, f64) {
        (0.0, 1.0)
    }

    fn parameters(&self) -> Vec<Parameter> {
        let s = &self.start;
        // In the order CONTACT_RADIUS, DELTA, ADHESION, BENDING.
        vec![
            Parameter::new("contact_radius", s.contact_radius),
            Parameter::new("delta", s.delta),
            Parameter::new("adhesion", s.adhesion),
            Parameter::new("bending", s.bending),
        ]
    }

    fn boundary_conditions(&self) -> usize {
        7
    }

    fn rhs<D: Scalar>(&self, s: f64, y: &[D], p: &[D], dy: &mut [D]) {
        let (r, dr) = log_radius(s, p[CONTACT_RADIUS], self.rf_bar);
        let (dw, m, q, phi, dphi) = (y[1], y[2], y[3], y[4], y[5]);
        let inv_r = r.recip();
        let d2w = m / p[BENDING] - dw * inv_r;
        let curvature = dw * dw * (0.5 * self.stretching / (self.rs_bar * self.rs_bar));
        dy[0] = dw * dr;
        dy[1] = d2w * dr;
        dy[2] = q * dr;
        dy[3] = ((dphi * dw + phi * d2w - q) * inv_r + self.pressure) * dr;
        dy[4] = dphi * dr;
        dy[5] = ((phi * inv_r - dphi) - curvature) * inv_r * dr;
    }

    fn boundary<D: Scalar>(&self, ya: &[D], yb: &[D], p: &[D], res: &mut [D]) {
        let (a, delta, adhesion, bending) = (p[CONTACT_RADIUS], p[DELTA], p[ADHESION], p[BENDING]);
        let rs2 = self.rs_bar * self.rs_bar;
        res[0] = ya[1] - a;
        res[1] = ya[2] - bending * (ya[1] / a + 1.0)
            + adhesion * self.rs_bar * (bending * (2.0 * self.gamma)).sqrt();
        res[2] = ya[4] - a * ya[5] - a * a * a * (self.stretching / (8.0 * rs2));
        res[3] = ya[0] - a * a * 0.5 - delta;
        res[4] = yb[0];
        res[5] = yb[1];
        res[6] = yb[5] - yb[4] * (self.nu / self.rf_bar) - (1.0 - self.nu) * self.t_pre;
    }

    fn state_names(&self) -> Vec<String> {
        ["W", "dW", "M", "Q", "Phi", "dPhi"]
            .map(String::from)
            .to_vec()
    }

    fn integrals(&self) -> usize {
        1
    }

    fn integrand<D: Scalar>(&self, s: f64, y: &[D], p: &[D], q: &mut [D]) {
        let (r, dr) = log_radius(s, p[CONTACT_RADIUS], self.rf_bar);
        q[0] = self.density(r, y, p[BENDING]) * dr;
    }

    fn outputs(&self) -> Vec<String> {
        ["force", "clamp_force", "energy"]
            .map(String::from)
            .to_vec()
    }

    fn output<D: Scalar>(&self, ya: &[D], yb: &[D], p: &[D], integrals: &[D], o: &mut [D]) {
        let a = p[CONTACT_RADIUS];
        let scale = 2.0 / (self.gamma * self.rs_bar * self.rs_bar);
        let resultant = |r: D, y: &[D]| r * y[3] - y[4] * y[1] - r * r * (0.5 * self.pressure);
        o[FORCE] = resultant(a, ya) * scale;
        o[CLAMP_FORCE] = resultant(lift(self.rf_bar), yb) * scale;
        let inner = self.contact_energy(a, ya[4], p[DELTA], p[BENDING]);
        o[ENERGY] = (integrals[0] + inner) * std::f64::consts::PI;
    }
}
