//! The inverse problem: the adhesion energy γ (or the stiffness Et, or the
//! pretension T_pre) from a measured pull-off force and the other inputs,
//! with the full micro model: `F_c(λ(γ)) πγR_s = F_meas`, a scalar root
//! in γ since λ depends on γ ([`solve`]).
//!
//! **Sign convention**: forces are tensile magnitudes in newtons (> 0);
//! files that store pulling as negative (the Yu et al. data's `Fout_nN`)
//! are negated by the caller.
//!
//! Every number reported is checked: the root is bracketed between
//! checked pull-offs and closed by Brent's method; its numerical error
//! (`*_error`) is F_c's error bar through `dF/dv` plus the last bracket;
//! the propagated uncertainty (`*_sigma`) is linearised with derivatives of
//! checked pull-offs (`sensitivity`); the classical γ of the same force,
//! `F/(2πR_s)` (DMT/Bradley) and `F/(πR_s)` (JKR-type), show the bias.

mod batch;
mod forward;
mod report;
mod root;
mod sensitivity;
mod solve;
mod unknown;

pub use super::field::Field;
pub use batch::{
    infer_batch, summarise, BatchOutcome, BatchRow, BatchSpec, GroupSummary, Measurement,
};
pub use forward::{Evaluation, Forward};
pub use report::InferReport;
pub use root::{brent, Bracket, Root};
pub use sensitivity::{Sensitivity, STEP};
pub use solve::{solve, Guess, Solved, Target};
pub use unknown::Unknown;

use super::AppError;
use crate::error::{check_non_negative, check_positive};
use crate::tabor::SiInput;
use crate::traction::LawSpec;

/// Default relative tolerance on F_c of an inversion: the pull-offs'
/// default. A tighter one is not what makes the root exact: F(v) is
/// increasing, so Brent's method closes on the one crossing of F_meas
/// whatever the steps of size ~ the error bar where the refinement level
/// or the mesh layout changes with v, and a force computed at v is
/// inverted back to v to the root's own tolerance (tested to 1e-8 over
/// the box). 1e-10 is not reachable everywhere: at λ_E = 10 the estimate
/// stalls near 1e-8 (3 halvings, 423 nodes).
pub const INFER_TOLERANCE: f64 = crate::micro::DEFAULT_TOLERANCE;

/// One inversion.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct InferSpec {
    /// The measured pull-off force, N (tensile magnitude, > 0).
    pub force: f64,
    /// Its standard uncertainty, N.
    pub force_sigma: f64,
    /// The known inputs; the unknown's field is ignored.
    pub known: SiInput,
    /// The standard uncertainty of each known input (0: exact); the
    /// unknown's field is ignored.
    pub sigma: SiInput,
    /// What to infer.
    pub unknown: Unknown,
    /// The traction law.
    pub law: LawSpec,
    /// Relative tolerance on every F_c (default [`INFER_TOLERANCE`]).
    pub tolerance: f64,
    /// A plate's bending stiffness D, N·m (exact; `None`: the membrane).
    #[serde(default)]
    pub bending_stiffness: Option<f64>,
}

impl InferSpec {
    /// The known inputs with the unknown's field at a placeholder, checked.
    ///
    /// # Errors
    /// [`AppError::Parameter`] for a force, input or σ out of range.
    pub fn validate(&self) -> Result<(), AppError> {
        check_positive("force", self.force)?;
        check_non_negative("force_sigma", self.force_sigma)?;
        if let Some(d) = self.bending_stiffness {
            check_positive("bending_stiffness", d)?;
        }
        let placeholder = match self.unknown {
            Unknown::TPre => 0.0,
            _ => 1.0,
        };
        let field = self.unknown.field();
        field.with(&self.known, placeholder).validate()?;
        for f in Field::ALL.into_iter().filter(|f| *f != field) {
            check_non_negative(&format!("{}_sigma", f.name()), f.get(&self.sigma))?;
        }
        super::Input::from_dimensionless(crate::tabor::Dimensionless {
            lambda_e: 1.0,
            lambda_t: f64::INFINITY,
            lambda_p: f64::INFINITY,
            rf_bar: self.known.rf / (self.known.z0 * self.known.rs).sqrt(),
            nu: self.known.nu,
        })?
        .with_tolerance(self.tolerance)?;
        Ok(())
    }

    /// The inputs whose derivative is reported: each with a σ, and z0.
    fn inputs(&self) -> Vec<(Field, f64)> {
        let unknown = self.unknown.field();
        Field::ALL
            .into_iter()
            .filter(|f| *f != unknown)
            .map(|f| (f, f.get(&self.sigma)))
            .filter(|(f, s)| *s > 0.0 || *f == Field::Z0)
            .collect()
    }
}

/// Infer the unknown of `spec`.
///
/// # Errors
/// [`AppError::Parameter`] for input out of range, named `force` for a
/// force out of reach (with the reachable range); [`AppError`] for a failed
/// pull-off.
pub fn infer(spec: &InferSpec) -> Result<InferReport, AppError> {
    let started = std::time::Instant::now();
    spec.validate()?;
    let mut forward = Forward::with_bending(&spec.law, spec.tolerance, spec.bending_stiffness)?;
    let target = Target {
        unknown: spec.unknown,
        known: &spec.known,
        force: spec.force,
    };
    let solved = solve(&mut forward, &target, None, spec.tolerance)?;
    let (dfdv, mut sens) = sensitivity::sensitivities(
        &mut forward,
        &solved.at.si,
        spec.unknown.field(),
        &spec.inputs(),
        target.t_scale(),
    )?;
    let force_derivative = 1.0 / dfdv;
    sens.push(Sensitivity {
        input: "force",
        derivative: force_derivative,
        sigma: spec.force_sigma,
        contribution: force_derivative.abs() * spec.force_sigma,
    });
    Ok(InferReport::new(
        spec,
        &solved,
        sens,
        forward.evaluations,
        started,
    ))
}
