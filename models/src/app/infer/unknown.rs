//! Which SI input is inferred ([`Unknown`]), and the range of the unknown
//! that keeps every derived λ inside the accepted range.

use crate::app::field::Field;
use crate::tabor::{SiInput, LAMBDA_MAX, LAMBDA_MIN};

/// The quantity inferred from the measured force.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Unknown {
    /// The adhesion energy γ (J/m²).
    Gamma,
    /// The in-plane stiffness Et (N/m).
    Et,
    /// The pretension T_pre (N/m).
    TPre,
}

impl Unknown {
    /// Every unknown.
    pub const ALL: [Unknown; 3] = [Self::Gamma, Self::Et, Self::TPre];

    /// Its spelling on the command line (`gamma`, `et`, `t-pre`).
    pub fn flag(self) -> &'static str {
        match self {
            Self::Gamma => "gamma",
            Self::Et => "et",
            Self::TPre => "t-pre",
        }
    }

    /// The field it is.
    pub fn field(self) -> Field {
        match self {
            Self::Gamma => Field::Gamma,
            Self::Et => Field::Et,
            Self::TPre => Field::TPre,
        }
    }

    /// The search variable `x` of a value: `ln v` for γ and Et,
    /// `ln(T_pre + t_scale)` for the pretension, whose range starts at 0.
    pub fn to_x(self, value: f64, t_scale: f64) -> f64 {
        match self {
            Self::TPre => (value + t_scale).ln(),
            _ => value.ln(),
        }
    }

    /// The value of search variable `x` (inverse of [`Unknown::to_x`]).
    pub fn from_x(self, x: f64, t_scale: f64) -> f64 {
        match self {
            Self::TPre => (x.exp() - t_scale).max(0.0),
            _ => x.exp(),
        }
    }

    /// `dv/dx` at value `v`.
    pub fn dvalue_dx(self, value: f64, t_scale: f64) -> f64 {
        match self {
            Self::TPre => value + t_scale,
            _ => value,
        }
    }

    /// The range of the unknown over which every derived λ (4.15)–(4.17)
    /// stays within the accepted `[LAMBDA_MIN, LAMBDA_MAX]` (λ_T, λ_p open
    /// above), the other inputs as in `si`, shrunk by 1e-9 relative.
    pub fn range(self, si: &SiInput) -> (f64, f64) {
        let (lo_l, hi_l) = (LAMBDA_MIN * (1.0 + 1e-9), LAMBDA_MAX * (1.0 - 1e-9));
        let k = si.rs / si.z0;
        let pressure_scale = (si.et * si.p * si.p * si.rf * si.rf * si.z0.powi(3)).cbrt();
        match self {
            Self::Gamma => {
                // λ_E = √(γ/Et) R_s/z0, λ_T = γR_s/(T z0), λ_p = γR_s/(Et p² R_f² z0³)^⅓.
                let lo = (si.et * (lo_l / k).powi(2))
                    .max(lo_l * si.t_pre / k)
                    .max(lo_l * pressure_scale / si.rs);
                (lo, si.et * (hi_l / k).powi(2))
            }
            Self::Et => {
                let mut hi = si.gamma * (k / lo_l).powi(2);
                if si.p > 0.0 {
                    // λ_p ∝ Et^(−1/3) ≥ LAMBDA_MIN.
                    let g = si.gamma * si.rs / lo_l;
                    hi = hi.min(g.powi(3) / (si.p * si.p * si.rf * si.rf * si.z0.powi(3)));
                }
                (si.gamma * (k / hi_l).powi(2), hi)
            }
            Self::TPre => (0.0, si.gamma * k / lo_l),
        }
    }
}

impl std::str::FromStr for Unknown {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        Self::ALL
            .into_iter()
            .find(|u| u.flag() == s || u.field().name() == s)
            .ok_or_else(|| format!("{s:?} is not one of gamma, et, t-pre"))
    }
}
