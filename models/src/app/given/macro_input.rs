//! The macro-model parameters as given ([`RawMacro`]) and their
//! resolution into a [`MacroJob`].

use super::{exclusive, need, Spelling};
use crate::app::{AppError, MacroJob, MacroSi, DEFAULT_NU};
use crate::jkr::MacroInput;

/// The parameters of a macro job as given: the dimensionless groups
/// (`gamma_bar`, `t_pre_bar`, `p_bar`, `alpha`) or SI quantities.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct RawMacro {
    /// Γ = γ/Et.
    pub gamma_bar: Option<f64>,
    /// 𝒯_pre = T_pre/Et.
    pub t_pre_bar: Option<f64>,
    /// P = pR_s/Et.
    pub p_bar: Option<f64>,
    /// α = R_s/R_f.
    pub alpha: Option<f64>,
    /// Et, N/m.
    pub et: Option<f64>,
    /// γ, J/m².
    pub gamma: Option<f64>,
    /// R_s, m.
    pub rs: Option<f64>,
    /// R_f, m.
    pub rf: Option<f64>,
    /// T_pre, N/m.
    pub t_pre: Option<f64>,
    /// p, Pa.
    pub p: Option<f64>,
    /// ν (default 0.165).
    pub nu: Option<f64>,
}

impl RawMacro {
    /// The macro job.
    ///
    /// # Errors
    /// [`AppError::Named`] for conflicting or missing parameters,
    /// [`AppError::Parameter`] (spelled) for a value out of range.
    pub fn resolve(&self, spelling: &dyn Spelling) -> Result<MacroJob, AppError> {
        let n = |k: &str| spelling.key(k);
        let dimensionless = [
            ("gamma_bar", self.gamma_bar),
            ("alpha", self.alpha),
            ("t_pre_bar", self.t_pre_bar),
            ("p_bar", self.p_bar),
        ];
        let si = [
            ("et", self.et),
            ("gamma", self.gamma),
            ("rs", self.rs),
            ("rf", self.rf),
            ("t_pre", self.t_pre),
            ("p", self.p),
        ];
        let nu = self.nu.unwrap_or(DEFAULT_NU);
        if let Some(d) = exclusive(&si, &dimensionless, spelling)? {
            let with = format!("with {}", n(d));
            let need = |v, key| need(v, key, &with, spelling);
            let input = MacroInput {
                gamma: need(self.gamma_bar, "gamma_bar")?,
                t_pre: self.t_pre_bar.unwrap_or(0.0),
                pressure: self.p_bar.unwrap_or(0.0),
                alpha: need(self.alpha, "alpha")?,
                nu,
            };
            return MacroJob::from_dimensionless(input).map_err(|e| spelling.named(e));
        }
        let why = format!("(or give {} and {})", n("gamma_bar"), n("alpha"));
        let need = |v, key| need(v, key, &why, spelling);
        let si = MacroSi {
            et: need(self.et, "et")?,
            gamma: need(self.gamma, "gamma")?,
            rs: need(self.rs, "rs")?,
            rf: need(self.rf, "rf")?,
            t_pre: self.t_pre.unwrap_or(0.0),
            p: self.p.unwrap_or(0.0),
            nu,
        };
        MacroJob::from_si_named(si, &n).map_err(|e| spelling.named(e))
    }
}
