//! The jobs behind the CLI, as a library so that tests call them directly.

use std::path::Path;

use tabor_framework::prelude::*;
use tabor_models::error::ParameterError;
use tabor_models::micro::{MicroProblem, PullOff, DEFAULT_SPACING, DEFAULT_TOLERANCE};
use tabor_models::tabor::{Dimensionless, Regime, SiInput};
use tabor_models::traction::Lj39;

pub use crate::curve::{
    curve, curve_job, write_curve_csv, write_curve_svg, Curve, CurvePoint, Ended,
};
pub use crate::exit::JobError;
pub use crate::reproduce::job::{reproduce_job, Figure};
pub use crate::sweep::{sweep_inputs, sweep_job, Swept};
pub use crate::validity::Validity;

/// The input of a pull-off job: dimensionless, optionally with the SI
/// quantities it came from.
#[derive(Clone, Copy, Debug, serde::Serialize)]
pub struct Input {
    /// Dimensionless parameters.
    pub dimensionless: Dimensionless,
    /// SI input, if given.
    pub si: Option<SiInput>,
    /// Relative tolerance on F_c (default [`DEFAULT_TOLERANCE`]).
    pub tolerance: f64,
}

/// Tolerances on F_c accepted: below 1e-10 the two-mesh difference is
/// rounding, above 1e-2 it no longer estimates the error.
pub const TOLERANCE_RANGE: (f64, f64) = (1e-10, 1e-2);

/// The built-in example: monolayer graphene over a 2 µm-radius hole, probed
/// by a 400 nm sphere, with the γ of the paper's Fig 5 middle case (λ_E = 10).
pub fn graphene_example() -> SiInput {
    SiInput {
        et: 340.0,
        gamma: 0.2125,
        rs: 400e-9,
        rf: 2000e-9,
        z0: 1e-9,
        t_pre: 0.0,
        p: 0.0,
        nu: 0.165,
    }
}

impl Input {
    /// From SI quantities.
    ///
    /// # Errors
    /// [`JobError::Parameter`] naming the parameter out of range.
    pub fn from_si(si: SiInput) -> Result<Self, JobError> {
        let dimensionless = si.to_dimensionless()?;
        Ok(Self {
            dimensionless,
            si: Some(si),
            tolerance: DEFAULT_TOLERANCE,
        })
    }

    /// From dimensionless quantities.
    ///
    /// # Errors
    /// [`JobError::Parameter`] naming the parameter out of range.
    pub fn from_dimensionless(d: Dimensionless) -> Result<Self, JobError> {
        d.validate()?;
        Ok(Self {
            dimensionless: d,
            si: None,
            tolerance: DEFAULT_TOLERANCE,
        })
    }

    /// The same input with relative tolerance `tolerance` on F_c, named
    /// `name` in messages.
    ///
    /// # Errors
    /// [`JobError::Parameter`] outside `[1e-10, 1e-2]`.
    pub fn with_tolerance(self, name: &str, tolerance: f64) -> Result<Self, JobError> {
        if !(TOLERANCE_RANGE.0..=TOLERANCE_RANGE.1).contains(&tolerance) {
            return Err(JobError::Parameter(ParameterError::new(
                name,
                tolerance,
                format!("[{:e}, {:e}]", TOLERANCE_RANGE.0, TOLERANCE_RANGE.1),
            )));
        }
        Ok(Self { tolerance, ..self })
    }

    pub(crate) fn problem(&self) -> Result<MicroProblem<Lj39>, JobError> {
        let mut problem = MicroProblem::rescaled(
            Lj39,
            &self.dimensionless,
            DEFAULT_SPACING,
            Scheme::Collocation,
        )?;
        problem.tolerance = self.tolerance;
        Ok(problem)
    }
}

/// A pull-off result with the Tabor parameters and SI conversions.
#[derive(Clone, Debug, serde::Serialize)]
pub struct PullOffReport {
    /// Combined λ (4.18).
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
    /// Regime label.
    pub regime: &'static str,
    /// F_c in units of πγR_s.
    #[serde(rename = "F_c")]
    pub f_c: f64,
    /// Error estimate of F_c.
    #[serde(rename = "F_c_error")]
    pub f_c_error: f64,
    /// Force maximum or jump-out fold.
    pub kind: tabor_models::micro::PullOffKind,
    /// Layout of the mesh (disc, or split at the contact line).
    pub geometry: tabor_models::micro::Geometry,
    /// The authors' displacement at pull-off, H = Δ − 1 − W_c.
    #[serde(rename = "H_c")]
    pub h_c: f64,
    /// Δ = δ/z0 at pull-off.
    #[serde(rename = "Delta_c")]
    pub delta_c: f64,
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

fn finite(v: f64) -> Option<f64> {
    v.is_finite().then_some(v)
}

/// Compute the pull-off force.
///
/// # Errors
/// [`JobError`] for bad input or a failed solve.
pub fn pull_off(input: &Input) -> Result<(PullOffReport, PullOff), JobError> {
    let started = std::time::Instant::now();
    let d = input.dimensionless;
    let problem = input.problem()?;
    let result = problem.pull_off(&mut ())?;
    let validity = input
        .si
        .map(|si| Validity::of(&problem, &result.solution, &si));
    let (force, disp) = match input.si {
        Some(si) => (
            Some(result.f_c * std::f64::consts::PI * si.gamma * si.rs),
            Some(result.delta_c * si.z0),
        ),
        None => (None, None),
    };
    let report = PullOffReport {
        lambda: d.lambda(),
        lambda_e: d.lambda_e,
        lambda_t: finite(d.lambda_t),
        lambda_p: finite(d.lambda_p),
        regime: Regime::of(d.lambda()).label(),
        f_c: result.f_c,
        f_c_error: result.f_c_error,
        kind: result.kind,
        geometry: result.geometry,
        h_c: result.h_c,
        delta_c: result.delta_c,
        mesh_points: result.mesh_points,
        branch_steps: result.branch_steps,
        pull_off_force_n: force,
        pull_off_displacement_m: disp,
        max_slope: validity.map(|v| v.max_slope),
        max_strain: validity.map(|v| v.max_strain),
        contact_over_rs: validity.map(|v| v.contact_over_rs),
        warnings: validity.map_or_else(Vec::new, |v| v.warnings()),
        tolerance: input.tolerance,
        seconds: started.elapsed().as_secs_f64(),
    };
    Ok((report, result))
}

/// `true` as 1, `false` as 0 (the CSV columns `stable`, `warm`).
pub(crate) fn as_digit<S: serde::Serializer>(v: &bool, s: S) -> Result<S::Ok, S::Error> {
    s.serialize_u8(u8::from(*v))
}

/// One CSV row of the macro branch.
#[derive(serde::Serialize)]
struct MacroRow {
    #[serde(rename = "A")]
    a: f64,
    #[serde(rename = "Delta")]
    delta: f64,
    #[serde(rename = "F")]
    f: f64,
    #[serde(serialize_with = "as_digit")]
    stable: bool,
}

/// The macro job: branch, pull-off, optional CSV (checked writable before
/// the solve, replaced only once complete), printed summary or JSON.
///
/// # Errors
/// [`JobError`] for bad input, a failed solve or unwritable output.
pub fn macro_job(
    input: tabor_models::jkr::MacroInput,
    a_max: Option<f64>,
    json: bool,
    out: Option<&Path>,
) -> Result<(), JobError> {
    let started = std::time::Instant::now();
    let problem = tabor_models::jkr::MacroProblem::new(input, 400)?;
    let rf_bar = problem.problem.model().inner.rf_bar;
    let a_max = a_max.unwrap_or_else(|| 4.0_f64.min(0.9 * rf_bar));
    if !(a_max > 0.0 && a_max < rf_bar) {
        let range = format!("(0, {rf_bar}) (R_f bar)");
        return Err(ParameterError::new("a_max", a_max, range).into());
    }
    if let Some(path) = out {
        crate::output::check_writable(path, None)?;
    }
    let branch = problem.branch(a_max)?;
    if let Some(path) = out {
        crate::output::write_csv(
            path,
            branch.points.iter().map(|p| MacroRow {
                a: p.a,
                delta: p.delta,
                f: p.f,
                stable: p.stable,
            }),
        )?;
    }
    let pull = &branch.pull_off;
    if json {
        let mut value = serde_json::to_value(pull).map_err(|e| JobError::Output(e.to_string()))?;
        value["points"] = branch.points.len().into();
        value["seconds"] = started.elapsed().as_secs_f64().into();
        println!("{value}");
    } else {
        println!(
            "F_c = {:.9} +- {:.1e}, A_c = {:.6}, Delta_c = {:.6} (R_s bar = {:.6}, R_f bar = {:.6}, delta0 = {:.6})",
            pull.f_c, pull.f_c_error, pull.a_c, pull.delta_c, pull.rs_bar, pull.rf_bar, pull.delta0
        );
    }
    Ok(())
}

/// The number of parallel jobs: `requested`, or every available core.
///
/// # Errors
/// [`JobError::Parameter`] named `jobs` for zero.
pub fn jobs(requested: Option<usize>) -> Result<usize, JobError> {
    match requested {
        Some(0) => Err(ParameterError::new("jobs", 0.0, "[1, inf)").into()),
        Some(n) => Ok(n),
        None => Ok(std::thread::available_parallelism().map_or(1, |n| n.get())),
    }
}
