//! The macroscopic (JKR-type) Föppl membrane model, paper eqs (3.14)–(3.18),
//! in the δ_macro scaling (3.23)–(3.25), as a [`Model`] with a free boundary.
//!
//! The non-contact annulus `A ≤ R̄ ≤ R̄_f` is mapped to `s ∈ [0, 1]` by
//! `R̄ = A (R̄_f/A)^s` (uniform in `s` is log-spaced in `R̄`, as the authors'
//! meshes), so the contact radius `A` is an ordinary parameter that can be
//! prescribed or solved for. States `y = (W̄, W̄', Φ̄, Φ̄')` (derivatives in `R̄`):
//!
//! ```text
//! W̄'' = −P R̄/Φ̄ − W̄'Φ̄'/Φ̄                       (3.14)
//! Φ̄'' = −Φ̄'/R̄ + Φ̄/R̄² − W̄'²/(2 R̄ R̄_s²)           (3.15 / R̄)
//! at A:   W̄'(A) = A − a R̄_s √(2ΓA/Φ̄(A))           (3.16, slope jump; a = 1, or 0 without adhesion)
//!         Φ̄(A) − A Φ̄'(A) = A³/(8 R̄_s²)            (3.16, in-plane continuity ×A)
//!         W̄(A) − A²/2 = Δ̄                           (3.16, deflection continuity)
//! at R̄_f: W̄ = 0,  Φ̄' − νΦ̄/R̄_f = (1 − ν) T_pre      (3.17)
//! force:  𝓕 = −2Φ̄(A)W̄'(A)/(ΓR̄_s²) − P A²/(ΓR̄_s²)  (3.18)
//! ```
//!
//! Five boundary rows for four states: one of `contact_radius`, `delta` is
//! free (or both, with the force prescribed).

use tabor_framework::{Model, Parameter, Scalar};

/// The macro model with fixed Γ, T_pre, P, ν and the derived R̄_s, R̄_f.
#[derive(Clone, Debug)]
pub struct Jkr {
    /// Γ = γ/Et.
    pub gamma: f64,
    /// 𝒯_pre = T_pre/Et.
    pub t_pre: f64,
    /// P = pR_s/Et.
    pub pressure: f64,
    /// Poisson ratio.
    pub nu: f64,
    /// R̄_s from (3.24).
    pub rs_bar: f64,
    /// R̄_f = R̄_s/α.
    pub rf_bar: f64,
    /// Starting values of the parameters.
    pub start: JkrParameters,
}

/// The macro model's parameters: `contact_radius` A, `delta` Δ̄ and
/// `adhesion` a (1, or 0 for the membrane without adhesion).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct JkrParameters {
    /// Contact radius A.
    pub contact_radius: f64,
    /// Displacement Δ̄.
    pub delta: f64,
    /// Adhesion switch a.
    pub adhesion: f64,
}

/// Position of each parameter in the model's parameter vector (the one
/// place the layout is written down; outside the model they go by name).
const CONTACT_RADIUS: usize = 0;
const DELTA: usize = 1;
const ADHESION: usize = 2;
/// Position of the force among the outputs.
const FORCE: usize = 0;

/// `R̄(s) = a (R̄_f/a)^s` and `dR̄/ds` for contact radius `a` and clamp
/// radius `rf` (the map of the non-contact annulus onto `s ∈ [0, 1]`).
pub(super) fn log_radius<D: Scalar>(s: f64, a: D, rf: f64) -> (D, D) {
    let log_ratio = -(a * rf.recip()).ln();
    let r = a * (log_ratio * s).exp();
    (r, r * log_ratio)
}

impl Model for Jkr {
    fn states(&self) -> usize {
        4
    }

    fn domain(&self) -> (f64, f64) {
        (0.0, 1.0)
    }

    fn parameters(&self) -> Vec<Parameter> {
        let s = &self.start;
        // In the order CONTACT_RADIUS, DELTA, ADHESION.
        vec![
            Parameter::new("contact_radius", s.contact_radius),
            Parameter::new("delta", s.delta),
            Parameter::new("adhesion", s.adhesion),
        ]
    }

    fn boundary_conditions(&self) -> usize {
        5
    }

    fn rhs<D: Scalar>(&self, s: f64, y: &[D], p: &[D], dy: &mut [D]) {
        let (r, dr) = log_radius(s, p[CONTACT_RADIUS], self.rf_bar);
        let (dw, phi, dphi) = (y[1], y[2], y[3]);
        // One reciprocal each of Φ̄ and R̄ instead of five divisions (each a
        // division of every dual component in the Jacobian).
        let (inv_phi, inv_r) = (phi.recip(), r.recip());
        let d2w = -(r * self.pressure + dw * dphi) * inv_phi;
        let curvature = dw * dw * (0.5 / (self.rs_bar * self.rs_bar));
        let d2phi = ((phi * inv_r - dphi) - curvature) * inv_r;
        dy[0] = dw * dr;
        dy[1] = d2w * dr;
        dy[2] = dphi * dr;
        dy[3] = d2phi * dr;
    }

    fn boundary<D: Scalar>(&self, ya: &[D], yb: &[D], p: &[D], res: &mut [D]) {
        let (a, delta, adhesion) = (p[CONTACT_RADIUS], p[DELTA], p[ADHESION]);
        let rs2 = self.rs_bar * self.rs_bar;
        res[0] = ya[1] - a + adhesion * self.rs_bar * (a * (2.0 * self.gamma) / ya[2]).sqrt();
        res[1] = ya[2] - a * ya[3] - a * a * a / (8.0 * rs2);
        res[2] = ya[0] - a * a * 0.5 - delta;
        res[3] = yb[0];
        res[4] = yb[3] - yb[2] * (self.nu / self.rf_bar) - (1.0 - self.nu) * self.t_pre;
    }

    fn state_names(&self) -> Vec<String> {
        ["W", "dW", "Phi", "dPhi"].map(String::from).to_vec()
    }

    fn outputs(&self) -> Vec<String> {
        vec!["force".into()]
    }

    fn output<D: Scalar>(&self, ya: &[D], _yb: &[D], p: &[D], _i: &[D], o: &mut [D]) {
        let a = p[CONTACT_RADIUS];
        let scale = self.gamma * self.rs_bar * self.rs_bar;
        o[FORCE] = -(ya[2] * ya[1] * 2.0) / scale - a * a * (self.pressure / scale);
    }
}
