//! One micro pull-off per parameter set, plate or membrane, many at once
//! on a thread pool; Ctrl-C stops after the points running.

use rayon::prelude::*;
use tabor_framework::prelude::Scheme;
use tabor_models::micro::{MicroProblem, PullOff, DEFAULT_SPACING};
use tabor_models::structure::{Plate, Structure};
use tabor_models::tabor::Dimensionless;
use tabor_models::tabor_plate::{lambda_d, PlateLambdas};
use tabor_models::traction::Lj39;

use crate::exit::JobError;
use crate::reproduce::Progress;

/// Poisson ratio of every run (graphene's, as the paper's).
pub const NU: f64 = 0.165;

/// The inputs of one micro pull-off: the membrane's and D̄.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Point {
    /// λ_E, λ_T, λ_p, 𝓡_f (ν = [`NU`]).
    pub input: Dimensionless,
    /// D̄ = D/(Et z0²); `None`: the membrane.
    pub bending: Option<f64>,
}

impl Point {
    /// A plate (or, with `bending = None`, a membrane) without pressure.
    pub fn new(lambda_e: f64, lambda_t: f64, rf_bar: f64, bending: Option<f64>) -> Self {
        Self {
            input: Dimensionless {
                lambda_e,
                lambda_t,
                lambda_p: f64::INFINITY,
                rf_bar,
                nu: NU,
            },
            bending,
        }
    }

    /// The sub-parameters, λ_D infinite for a membrane.
    pub fn lambdas(&self) -> PlateLambdas {
        PlateLambdas {
            lambda_e: self.input.lambda_e,
            lambda_t: self.input.lambda_t,
            lambda_p: self.input.lambda_p,
            lambda_d: self
                .bending
                .map_or(f64::INFINITY, |b| lambda_d(self.input.lambda_e, b)),
        }
    }

    /// Its pull-off (LJ 3–9, the default spacing and tolerance) and the
    /// deflection `(R, W)` there.
    ///
    /// # Errors
    /// [`JobError`] for inputs out of range or a failed solve.
    pub fn pull_off(&self) -> Result<(PullOff, Vec<(f64, f64)>), JobError> {
        let spacing = DEFAULT_SPACING;
        let scheme = Scheme::Collocation;
        match self.bending {
            None => solved(&MicroProblem::rescaled(Lj39, &self.input, spacing, scheme)?),
            Some(bending) => {
                let plate = Plate { bending };
                solved(&MicroProblem::rescaled_with(
                    Lj39,
                    plate,
                    &self.input,
                    spacing,
                    scheme,
                )?)
            }
        }
    }
}

/// The pull-off of `problem` and its deflection there.
fn solved<S: Structure>(
    problem: &MicroProblem<Lj39, S>,
) -> Result<(PullOff, Vec<(f64, f64)>), JobError> {
    let pull = problem.pull_off(&mut ())?;
    let profile = problem.problem.model().inner.profile(&pull.solution);
    Ok((pull, profile))
}

/// A point and how its pull-off went (`None`: not run, Ctrl-C came first).
pub struct Done {
    /// The inputs.
    pub point: Point,
    /// F_c and its estimate, or why it failed.
    pub outcome: Option<Result<(f64, f64), String>>,
}

impl Done {
    /// F_c if it was computed.
    pub fn f_c(&self) -> Option<f64> {
        match self.outcome {
            Some(Ok((f, _))) => Some(f),
            _ => None,
        }
    }
}

/// Solve every point on `jobs` threads, in input order, ticking `progress`.
///
/// # Errors
/// [`JobError::Input`] if the thread pool cannot be built.
pub fn solve_all(
    points: &[Point],
    jobs: usize,
    progress: &Progress,
) -> Result<Vec<Done>, JobError> {
    progress.bar.inc_length(points.len() as u64);
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(jobs.max(1))
        .build()
        .map_err(|e| JobError::Input(format!("jobs = {jobs}: {e}")))?;
    Ok(pool.install(|| {
        points
            .par_iter()
            .map(|&point| {
                if progress.stop.is_cancelled() {
                    return Done {
                        point,
                        outcome: None,
                    };
                }
                let outcome = point
                    .pull_off()
                    .map(|(p, _)| (p.f_c, p.f_c_error))
                    .map_err(|e| e.to_string());
                progress.tick();
                Done {
                    point,
                    outcome: Some(outcome),
                }
            })
            .collect()
    }))
}
