//! The pull-off job: F_c of one input, with the Tabor parameters, the SI
//! force and displacement and the physical validity at pull-off.

use super::structure::on_structure;
use super::validity::Validity;
use super::{AppError, Input};
use crate::error::{readable, ModelError};
use crate::micro::{Geometry, PullOff, PullOffKind};
use crate::structure::Structure;
use crate::tabor::{Dimensionless, Regime};
use crate::traction::LawSpec;

/// A pull-off result with the Tabor parameters and SI conversions.
#[derive(Clone, Debug, serde::Serialize)]
pub struct PullOffReport {
    /// `"membrane"` or `"plate"`.
    pub structure: &'static str,
    /// Combined λ: (4.18), for a plate with bending
    /// ([`combined_lambda_with_bending`](crate::tabor_plate::combined_lambda_with_bending)).
    pub lambda: f64,
    /// λ_E.
    #[serde(rename = "lambda_E")]
    pub lambda_e: f64,
    /// λ_T (null when infinite).
    #[serde(rename = "lambda_T")]
    pub lambda_t: Option<f64>,
    /// λ_p (null when infinite).
    #[serde(rename = "lambda_p")]
    pub lambda_p: Option<f64>,
    /// λ_D = λ_E²/D̄ of a plate (null for a membrane).
    #[serde(rename = "lambda_D")]
    pub lambda_d: Option<f64>,
    /// D̄ = D/(Et z0²) of a plate (null for a membrane).
    #[serde(rename = "D_bar")]
    pub d_bar: Option<f64>,
    /// The plate's bending stiffness D in N·m (SI input only).
    #[serde(rename = "bending_stiffness_N_m")]
    pub bending_stiffness: Option<f64>,
    /// Regime label.
    pub regime: &'static str,
    /// The traction law.
    pub law: LawSpec,
    /// F_c in units of πγR_s.
    #[serde(rename = "F_c")]
    pub f_c: f64,
    /// Error estimate of F_c.
    #[serde(rename = "F_c_error")]
    pub f_c_error: f64,
    /// Force maximum or jump-out fold.
    pub kind: PullOffKind,
    /// Layout of the mesh (disc, or split at the contact line).
    pub geometry: Geometry,
    /// The authors' displacement at pull-off, H = Δ − 1 − W_c.
    #[serde(rename = "H_c")]
    pub h_c: f64,
    /// Δ = δ/z0 at pull-off.
    #[serde(rename = "Delta_c")]
    pub delta_c: f64,
    /// Contact radius at pull-off in units of √(z0 R_s) (the radius where
    /// the gap is the law's contact gap, its traction maximum).
    #[serde(rename = "A_c")]
    pub a_c: f64,
    /// Mesh nodes used (refined mesh).
    pub mesh_points: usize,
    /// Steps of the retraction branch.
    pub branch_steps: usize,
    /// Pull-off force in N (SI input only).
    #[serde(rename = "pull_off_force_N")]
    pub pull_off_force_n: Option<f64>,
    /// Displacement at pull-off in m (SI input only).
    pub pull_off_displacement_m: Option<f64>,
    /// Largest membrane slope |dw/dr| at pull-off, rad (SI input only, see [`Validity`]).
    pub max_slope: Option<f64>,
    /// Largest radial strain at pull-off (SI input only).
    pub max_strain: Option<f64>,
    /// Contact radius at pull-off over R_s (SI input only).
    pub contact_over_rs: Option<f64>,
    /// The approximations the pull-off oversteps, one line each (SI input only).
    pub warnings: Vec<String>,
    /// The relative tolerance on F_c that the estimate met.
    pub tolerance: f64,
    /// Wall time in seconds.
    pub seconds: f64,
}

/// `Some(v)` for finite `v` (an infinite λ is written as null).
fn finite(v: f64) -> Option<f64> {
    v.is_finite().then_some(v)
}

/// Compute the pull-off force: the report, and the model's result with
/// its solution.
///
/// # Errors
/// [`AppError`] for bad input or a failed solve.
pub fn pull_off(input: &Input) -> Result<(PullOffReport, PullOff), AppError> {
    on_structure!(input.structure, |structure| pull_off_on(input, structure))
}

/// A model limit (the contact line at the clamp, the force largest at the
/// pressed-in start) as bad input that names the dimensionless input
/// which put the pull-off there; other errors as they are.
fn beyond_the_model(e: ModelError, d: &Dimensionless) -> AppError {
    match AppError::from(e) {
        AppError::Input(m) => {
            let optional = |name: &str, v: f64| {
                if v.is_finite() {
                    format!(", {name} = {}", readable(v))
                } else {
                    String::new()
                }
            };
            AppError::Input(format!(
                "{m} (the input: λ_E = {}{}{}, 𝓡_f = {}; a larger 𝓡_f or a smaller λ_E keeps the contact inside the hole)",
                readable(d.lambda_e),
                optional("λ_T", d.lambda_t),
                optional("λ_p", d.lambda_p),
                readable(d.rf_bar),
            ))
        }
        other => other,
    }
}

/// [`pull_off`] on `structure`, the one `input` names.
fn pull_off_on<S: Structure>(
    input: &Input,
    structure: S,
) -> Result<(PullOffReport, PullOff), AppError> {
    let started = std::time::Instant::now();
    let d = input.dimensionless;
    let problem = input.problem_on(structure)?;
    let result = problem
        .pull_off(&mut ())
        .map_err(|e| beyond_the_model(e, &d))?;
    let validity = input.si.map(|si| Validity::of(&problem, &result, &si));
    let (force, displacement) = match input.si {
        Some(si) => (
            Some(result.f_c * std::f64::consts::PI * si.gamma * si.rs),
            Some(result.delta_c * si.z0),
        ),
        None => (None, None),
    };
    let d_bar = input.structure.d_bar();
    let report = PullOffReport {
        structure: input.structure.name(),
        lambda: input.lambda(),
        lambda_e: d.lambda_e,
        lambda_t: finite(d.lambda_t),
        lambda_p: finite(d.lambda_p),
        lambda_d: input.structure.lambda_d(d.lambda_e),
        d_bar,
        bending_stiffness: d_bar.zip(input.si).map(|(b, si)| b * si.et * si.z0 * si.z0),
        regime: Regime::of(input.lambda()).label(),
        law: input.law.clone(),
        f_c: result.f_c,
        f_c_error: result.f_c_error,
        kind: result.kind,
        geometry: result.geometry,
        h_c: result.h_c,
        delta_c: result.delta_c,
        a_c: result.contact,
        mesh_points: result.mesh_points,
        branch_steps: result.branch_steps,
        pull_off_force_n: force,
        pull_off_displacement_m: displacement,
        max_slope: validity.map(|v| v.max_slope),
        max_strain: validity.map(|v| v.max_strain),
        contact_over_rs: validity.map(|v| v.contact_over_rs),
        warnings: validity.map_or_else(Vec::new, |v| v.warnings()),
        tolerance: input.tolerance,
        seconds: started.elapsed().as_secs_f64(),
    };
    Ok((report, result))
}
