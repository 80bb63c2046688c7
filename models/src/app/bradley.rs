//! The Bradley job: the rigid membrane's pull-off (flat, F_c → 2) and the
//! pressurized Bradley value (the rigid membrane frozen in its pressure
//! bulge, §4c(iii)), on the micro model's input, with their
//! force–displacement curves.

use super::structure::on_structure;
use super::{AppError, Input};
use crate::bradley::{bulged_force, pressurized_pull_off, rigid_force, rigid_pull_off, Bulge};
use crate::error::ParameterError;
use crate::traction::{AnyLaw, LawSpec};

/// One rigid pull-off.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct BradleyValue {
    /// F_c in units of πγR_s.
    #[serde(rename = "F_c")]
    pub f_c: f64,
    /// Δ = δ/z0 at pull-off.
    #[serde(rename = "Delta_c")]
    pub delta_c: f64,
    /// H = Δ − 1 − W_c at pull-off.
    #[serde(rename = "H_c")]
    pub h_c: f64,
    /// Pull-off force in N (SI input only).
    #[serde(rename = "pull_off_force_N")]
    pub pull_off_force_n: Option<f64>,
}

/// The rigid and pressurized Bradley values of one input.
#[derive(Clone, Debug, serde::Serialize)]
pub struct BradleyReport {
    /// The traction law.
    pub law: LawSpec,
    /// 𝓡_f.
    pub rf_bar: f64,
    /// The flat rigid membrane over the same hole: `max 2[U(Δ) − U(Δ + 𝓡_f²/2)]`.
    pub rigid: BradleyValue,
    /// The rigid membrane in its pressure bulge (the flat one without pressure).
    pub pressurized: BradleyValue,
    /// The bulge's apex height W_c (0 without pressure).
    #[serde(rename = "W_c")]
    pub w_c: f64,
    /// The bulge shape (`None` without pressure).
    #[serde(skip)]
    pub bulge: Option<Bulge>,
    /// The law, built.
    #[serde(skip)]
    built: AnyLaw,
}

/// One point of the Bradley force–displacement curves, at the same apex
/// gap H + 1 for the flat and the bulged membrane.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct BradleyPoint {
    /// H = Δ − 1 − W_c.
    #[serde(rename = "H")]
    pub h: f64,
    /// Force on the flat rigid membrane.
    #[serde(rename = "F_rigid")]
    pub f_rigid: f64,
    /// Force on the rigid bulge.
    #[serde(rename = "F_pressurized")]
    pub f_pressurized: f64,
}

/// The rigid and pressurized Bradley pull-offs of `input` (its law and 𝓡_f;
/// the bulge from its λ_E, λ_T, λ_p).
///
/// # Errors
/// [`AppError`] for bad input or a failed bulge solve.
pub fn bradley(input: &Input) -> Result<BradleyReport, AppError> {
    let law = input.law.build()?;
    let rf = input.dimensionless.rf_bar;
    let force = |f_c: f64| {
        input
            .si
            .map(|si| f_c * std::f64::consts::PI * si.gamma * si.rs)
    };
    let (f_c, delta_c) = rigid_pull_off(&law, rf);
    let rigid = BradleyValue {
        f_c,
        delta_c,
        h_c: delta_c - 1.0,
        pull_off_force_n: force(f_c),
    };
    let bulge = match input.dimensionless.lambda_p.is_finite() {
        true => on_structure!(input.structure, |s| input
            .problem_on(s)?
            .bulge
            .map(|b| b.shape)),
        false => None,
    };
    let (pressurized, w_c) = match &bulge {
        Some(shape) => {
            let (f_c, delta_c) = pressurized_pull_off(&law, shape);
            let w_c = shape.apex();
            let value = BradleyValue {
                f_c,
                delta_c,
                h_c: delta_c - 1.0 - w_c,
                pull_off_force_n: force(f_c),
            };
            (value, w_c)
        }
        None => (rigid, 0.0),
    };
    Ok(BradleyReport {
        law: input.law.clone(),
        rf_bar: rf,
        rigid,
        pressurized,
        w_c,
        bulge,
        built: law,
    })
}

impl BradleyReport {
    /// Both forces at `points` values of H evenly spaced from −0.2 to `h_max`.
    ///
    /// # Errors
    /// [`AppError::Parameter`] named `h_max` unless finite and above −0.2,
    /// or `points` below 2.
    pub fn curve(&self, h_max: f64, points: usize) -> Result<Vec<BradleyPoint>, AppError> {
        let h_max = super::curve::check_h_max(h_max)?;
        if points < 2 {
            return Err(ParameterError::new("points", points as f64, "[2, inf)").into());
        }
        let law = &self.built;
        let h0 = super::curve::H_MAX_ABOVE;
        Ok((0..points)
            .map(|k| {
                let h = h0 + (h_max - h0) * k as f64 / (points - 1) as f64;
                let f_rigid = rigid_force(law, h + 1.0, self.rf_bar);
                let f_pressurized = match &self.bulge {
                    // Δ = reference + offset and W_c = reference + height[0].
                    Some(shape) => bulged_force(law, shape, h + 1.0 + shape.height[0]),
                    None => f_rigid,
                };
                BradleyPoint {
                    h,
                    f_rigid,
                    f_pressurized,
                }
            })
            .collect())
    }
}
