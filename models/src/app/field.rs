//! The SI inputs of the micro model by name: reading and setting any of
//! them ([`Field`]), for the inversion's unknowns and sensitivities and the
//! map's SI axes.

use crate::tabor::SiInput;

/// One SI input of the micro model.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Field {
    /// Et (N/m).
    Et,
    /// γ (J/m²).
    Gamma,
    /// R_s (m).
    Rs,
    /// R_f (m).
    Rf,
    /// z0 (m).
    Z0,
    /// T_pre (N/m).
    TPre,
    /// p (Pa).
    P,
    /// ν.
    Nu,
}

impl Field {
    /// Every field.
    pub const ALL: [Field; 8] = [
        Self::Et,
        Self::Gamma,
        Self::Rs,
        Self::Rf,
        Self::Z0,
        Self::TPre,
        Self::P,
        Self::Nu,
    ];

    /// The library's name (`t_pre`), as in [`SiInput`] and messages.
    pub fn name(self) -> &'static str {
        match self {
            Self::Et => "et",
            Self::Gamma => "gamma",
            Self::Rs => "rs",
            Self::Rf => "rf",
            Self::Z0 => "z0",
            Self::TPre => "t_pre",
            Self::P => "p",
            Self::Nu => "nu",
        }
    }

    /// Its value in `si`.
    pub fn get(self, si: &SiInput) -> f64 {
        match self {
            Self::Et => si.et,
            Self::Gamma => si.gamma,
            Self::Rs => si.rs,
            Self::Rf => si.rf,
            Self::Z0 => si.z0,
            Self::TPre => si.t_pre,
            Self::P => si.p,
            Self::Nu => si.nu,
        }
    }

    /// `si` with this field set to `v`.
    pub fn with(self, si: &SiInput, v: f64) -> SiInput {
        let mut out = *si;
        match self {
            Self::Et => out.et = v,
            Self::Gamma => out.gamma = v,
            Self::Rs => out.rs = v,
            Self::Rf => out.rf = v,
            Self::Z0 => out.z0 = v,
            Self::TPre => out.t_pre = v,
            Self::P => out.p = v,
            Self::Nu => out.nu = v,
        }
        out
    }
}
