//! What the branch driver ([`MacroProblem`](super::MacroProblem)) needs of
//! a macro model besides the [`Model`] itself: the membrane's
//! [`Jkr`](super::Jkr) and the plate's [`PlateFvk`](super::PlateFvk) both
//! map the non-contact annulus `A ≤ R̄ ≤ R̄_f` onto `s ∈ [0, 1]` and share
//! the parameter names `contact_radius`, `delta`, `adhesion` and the output
//! `force`.

use tabor_framework::Model;

use super::model::Jkr;
use super::plate_fvk::PlateFvk;

/// A macro model with a free contact radius.
pub trait MacroModel: Model + Clone + std::fmt::Debug {
    /// R̄_s from (3.24).
    fn rs_bar(&self) -> f64;

    /// R̄_f = R̄_s/α.
    fn rf_bar(&self) -> f64;

    /// A starting profile at `s` for contact radius `a` (Newton's guess).
    fn guess(&self, a: f64, s: f64) -> Vec<f64>;
}

/// The guess both models share: a shallow cap `W̄ = 0.01(1 − R̄²/R̄_f²)` under
/// the tension `𝒯_pre + 10⁻³`, as `(R̄, W̄, W̄', Φ̄, Φ̄')`.
fn cap(a: f64, s: f64, rf: f64, t_pre: f64) -> [f64; 5] {
    let r = a * ((rf / a).ln() * s).exp();
    let t = t_pre + 1e-3;
    [
        r,
        0.01 * (1.0 - (r / rf).powi(2)),
        -0.02 * r / (rf * rf),
        t * r,
        t,
    ]
}

impl MacroModel for Jkr {
    fn rs_bar(&self) -> f64 {
        self.rs_bar
    }

    fn rf_bar(&self) -> f64 {
        self.rf_bar
    }

    fn guess(&self, a: f64, s: f64) -> Vec<f64> {
        let [_, w, dw, phi, dphi] = cap(a, s, self.rf_bar, self.t_pre);
        vec![w, dw, phi, dphi]
    }
}

impl MacroModel for PlateFvk {
    fn rs_bar(&self) -> f64 {
        self.rs_bar
    }

    fn rf_bar(&self) -> f64 {
        self.rf_bar
    }

    /// The cap with its moment `M = 𝒟∇²W̄` and no shear.
    fn guess(&self, a: f64, s: f64) -> Vec<f64> {
        let [_, w, dw, phi, dphi] = cap(a, s, self.rf_bar, self.t_pre);
        let m = -0.04 * self.start.bending / (self.rf_bar * self.rf_bar);
        vec![w, dw, m, 0.0, phi, dphi]
    }
}
