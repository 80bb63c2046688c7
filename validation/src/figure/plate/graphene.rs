//! Graphene: the main job's case (`app::graphene_example`, monolayer on a
//! 400 nm sphere) with and without bending, few-layer graphene between its
//! two bounds of D, and the Yu et al. tips of Fig 8b with λ_D.
//!
//! Monolayer `D₁ = 1.4 eV = 2.24e-19 J` (measured; the continuum
//! `Et³/12(1−ν²)` with t = 0.34 nm is far from it). `L` layers:
//! `Et = L·340 N/m`, `D = L·D₁` (layers slipping freely) … `L³·D₁` (fully
//! coupled).

use tabor_models::app::graphene_example;
use tabor_models::tabor::SiInput;
use tabor_models::tabor_plate::{lambda_d_si, PlateLambdas};

use super::points::Point;
use crate::exit::JobError;
use crate::reference::Table;

/// Monolayer bending stiffness, J (1.4 eV).
pub const D1: f64 = 2.24e-19;

/// Monolayer in-plane stiffness, N/m.
pub const ET1: f64 = 340.0;

/// How the layers of a few-layer sheet bend.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
pub enum Layers {
    /// `D = L·D₁`: slipping freely (the lower bound).
    Slipping,
    /// `D = L³·D₁`: fully coupled (the upper bound).
    Coupled,
}

impl Layers {
    /// D of `layers` layers, J.
    pub fn bending_stiffness(self, layers: f64) -> f64 {
        match self {
            Self::Slipping => layers * D1,
            Self::Coupled => layers.powi(3) * D1,
        }
    }
}

/// One sheet on the main job's sphere.
#[derive(Clone, Copy, Debug)]
pub struct Sheet {
    /// Layers L.
    pub layers: u32,
    /// The bound of D.
    pub bound: Layers,
    /// The SI inputs (the main job's, Et = L·340 N/m).
    pub si: SiInput,
    /// D, J.
    pub d: f64,
}

impl Sheet {
    /// The plate point (D̄ = D/(Et z0²)) and the membrane of the same inputs.
    ///
    /// # Errors
    /// [`JobError::Input`] if the inputs are out of range.
    pub fn points(&self) -> Result<(Point, Point), JobError> {
        let input = self
            .si
            .to_dimensionless()
            .map_err(|e| JobError::Input(e.to_string()))?;
        let bending = self.d / (self.si.et * self.si.z0 * self.si.z0);
        Ok((
            Point {
                input,
                bending: Some(bending),
            },
            Point {
                input,
                bending: None,
            },
        ))
    }

    /// λ_D = γR_s²/D.
    pub fn lambda_d(&self) -> f64 {
        lambda_d_si(self.si.gamma, self.si.rs, self.d)
    }
}

/// The monolayer and L = 2 … 5 at both bounds, on the main job's sphere.
pub fn sheets() -> Vec<Sheet> {
    let base = graphene_example();
    let mut sheets = Vec::new();
    for layers in 1..=5u32 {
        let si = SiInput {
            et: ET1 * layers as f64,
            ..base
        };
        let bounds: &[Layers] = if layers == 1 {
            &[Layers::Slipping]
        } else {
            &[Layers::Slipping, Layers::Coupled]
        };
        for &bound in bounds {
            sheets.push(Sheet {
                layers,
                bound,
                si,
                d: bound.bending_stiffness(layers as f64),
            });
        }
    }
    sheets
}

/// One used Yu et al. measurement with its λ's.
#[derive(Clone, Copy, Debug)]
pub struct Tip {
    /// Legend group 1–6.
    pub group: u32,
    /// Layers.
    pub layers: f64,
    /// Measured F_c = −F_out/(πγR_s).
    pub f_c: f64,
    /// λ_E, λ_T (from the measured strain), λ_D slipping / coupled.
    pub lambdas: [PlateLambdas; 2],
}

/// z0 of Fig 8b, m.
const Z0: f64 = 1e-9;

/// The used measurements of `fig8b_experiments_Yu.csv` (as Fig 8b).
///
/// # Errors
/// [`JobError::Input`] for unreadable data.
pub fn tips() -> Result<Vec<Tip>, JobError> {
    let t = Table::read("fig8b_experiments_Yu.csv").map_err(JobError::Input)?;
    let c = |n: &str| t.column(n).map_err(JobError::Input);
    let (used, group, layers, et, rs, tpre, gamma, fout) = (
        c("used")?,
        c("group")?,
        c("layers")?,
        c("Et_N_per_m")?,
        c("Rs_nm")?,
        c("tpre_N_per_m")?,
        c("gamma_N_per_m")?,
        c("Fout_nN")?,
    );
    Ok((0..used.len())
        .filter(|&k| used[k] == 1.0)
        .map(|k| {
            let rs_m = rs[k] * 1e-9;
            let base = PlateLambdas {
                lambda_e: (gamma[k] / et[k]).sqrt() * rs_m / Z0,
                lambda_t: gamma[k] * rs_m / (tpre[k] * Z0),
                lambda_p: f64::INFINITY,
                lambda_d: f64::INFINITY,
            };
            let with = |bound: Layers| PlateLambdas {
                lambda_d: lambda_d_si(gamma[k], rs_m, bound.bending_stiffness(layers[k])),
                ..base
            };
            Tip {
                group: group[k] as u32,
                layers: layers[k],
                f_c: -fout[k] * 1e-9 / (std::f64::consts::PI * gamma[k] * rs_m),
                lambdas: [with(Layers::Slipping), with(Layers::Coupled)],
            }
        })
        .collect())
}
