//! The macro job: the JKR-type model's F–Δ̄ branch and pull-off (§3), from
//! its dimensionless groups (3.13), (3.25) or from SI quantities.

use super::AppError;
use crate::error::{check_non_negative, check_positive, ParameterError};
use crate::jkr::{MacroBranch, MacroInput, MacroProblem, MacroPullOff};
use crate::tabor::check_nu;

/// Collocation intervals of the macro problem (Δ to 6e-10, see the README).
pub const MACRO_INTERVALS: usize = 400;

/// SI input of the macro model: the micro model's without z0 (the macro
/// model has no interaction range).
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct MacroSi {
    /// In-plane stiffness Et (N/m).
    pub et: f64,
    /// Adhesion energy γ (J/m²).
    pub gamma: f64,
    /// Sphere radius R_s (m).
    pub rs: f64,
    /// Membrane radius R_f (m).
    pub rf: f64,
    /// Pretension T_pre (N/m), ≥ 0.
    pub t_pre: f64,
    /// Pressure p (Pa), ≥ 0.
    pub p: f64,
    /// Poisson ratio ν ∈ (−1, 0.5).
    pub nu: f64,
}

impl MacroSi {
    /// Validate every field.
    ///
    /// # Errors
    /// [`ParameterError`] naming the first field out of range.
    pub fn validate(&self) -> Result<(), ParameterError> {
        check_positive("et", self.et)?;
        check_positive("gamma", self.gamma)?;
        check_positive("rs", self.rs)?;
        check_positive("rf", self.rf)?;
        check_non_negative("t_pre", self.t_pre)?;
        check_non_negative("p", self.p)?;
        check_nu(self.nu)?;
        Ok(())
    }

    /// The groups of (3.13) and (3.25): Γ = γ/Et, 𝒯_pre = T_pre/Et,
    /// P = pR_s/Et, α = R_s/R_f.
    pub fn groups(&self) -> MacroInput {
        MacroInput {
            gamma: self.gamma / self.et,
            t_pre: self.t_pre / self.et,
            pressure: self.p * self.rs / self.et,
            alpha: self.rs / self.rf,
            nu: self.nu,
        }
    }
}

/// The input of a macro run: the dimensionless groups, with the SI
/// quantities they came from if given.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct MacroJob {
    /// Γ, 𝒯_pre, P, α, ν.
    pub dimensionless: MacroInput,
    /// SI input, if given.
    pub si: Option<MacroSi>,
}

impl MacroJob {
    /// From the dimensionless groups.
    ///
    /// # Errors
    /// [`AppError::Parameter`] named `gamma_bar`, `t_pre_bar`, `p_bar`,
    /// `alpha` or `nu`.
    pub fn from_dimensionless(d: MacroInput) -> Result<Self, AppError> {
        d.validate()?;
        Ok(Self {
            dimensionless: d,
            si: None,
        })
    }

    /// From SI quantities; `key` gives the caller's name of an SI input
    /// for the message of a derived group out of range.
    ///
    /// # Errors
    /// [`AppError::Parameter`] for an SI value out of range,
    /// [`AppError::Input`] for a group derived from them out of range.
    pub fn from_si_named(si: MacroSi, key: &dyn Fn(&str) -> String) -> Result<Self, AppError> {
        si.validate()?;
        let d = si.groups();
        d.validate().map_err(|p| {
            let from = match p.name.as_str() {
                "alpha" => [key("rs"), key("rf")].join(", "),
                _ => [key("et"), key("gamma"), key("rs"), key("t_pre"), key("p")].join(", "),
            };
            AppError::Input(
                ParameterError {
                    name: format!("{} (derived from {from})", p.name),
                    ..p
                }
                .to_string(),
            )
        })?;
        Ok(Self {
            dimensionless: d,
            si: Some(si),
        })
    }
}

/// A macro pull-off with the number of branch points, and the force in N
/// for SI input.
#[derive(Clone, Debug, serde::Serialize)]
pub struct MacroReport {
    /// The pull-off.
    #[serde(flatten)]
    pub pull_off: MacroPullOff,
    /// Points of the branch.
    pub points: usize,
    /// Pull-off force F_c πγR_s in N (SI input only).
    #[serde(rename = "pull_off_force_N")]
    pub pull_off_force_n: Option<f64>,
    /// Wall time in seconds.
    pub seconds: f64,
}

/// The largest contact radius of a branch for `problem`: `a_max`, or by
/// default min(4, 0.9 R̄_f).
///
/// # Errors
/// [`AppError::Parameter`] named `a_max` outside (0, R̄_f).
fn contact_bound(problem: &MacroProblem, a_max: Option<f64>) -> Result<f64, AppError> {
    let rf_bar = problem.problem.model().inner.rf_bar;
    let a_max = a_max.unwrap_or_else(|| 4.0_f64.min(0.9 * rf_bar));
    if !(a_max > 0.0 && a_max < rf_bar) {
        let range = format!("(0, {rf_bar}) (R_f bar)");
        return Err(ParameterError::new("a_max", a_max, range).into());
    }
    Ok(a_max)
}

/// The problem of `job` and the contact bound, checked before any solve.
///
/// # Errors
/// [`AppError`] for input out of range (`a_max` included).
pub fn macro_problem(job: &MacroJob, a_max: Option<f64>) -> Result<(MacroProblem, f64), AppError> {
    let problem = MacroProblem::new(job.dimensionless, MACRO_INTERVALS)?;
    let a_max = contact_bound(&problem, a_max)?;
    Ok((problem, a_max))
}

/// The macro branch of `job` up to contact radius `a_max` (default
/// min(4, 0.9 R̄_f)) with its pull-off.
///
/// # Errors
/// [`AppError`] for bad input or a failed solve.
pub fn macro_branch(
    job: &MacroJob,
    a_max: Option<f64>,
) -> Result<(MacroReport, MacroBranch), AppError> {
    let started = std::time::Instant::now();
    let (problem, a_max) = macro_problem(job, a_max)?;
    let branch = problem.branch(a_max)?;
    let force = job
        .si
        .map(|si| branch.pull_off.f_c * std::f64::consts::PI * si.gamma * si.rs);
    let report = MacroReport {
        pull_off: branch.pull_off.clone(),
        points: branch.points.len(),
        pull_off_force_n: force,
        seconds: started.elapsed().as_secs_f64(),
    };
    Ok((report, branch))
}
