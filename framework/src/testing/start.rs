//! The common start of continuation tests and benches.

use crate::discretise::Scheme;
use crate::error::SolveError;
use crate::mesh::Mesh;
use crate::model::Model;
use crate::newton::NewtonOptions;
use crate::problem::{BvpProblem, Guess, Solution};

/// `model` on `intervals` uniform intervals with `parameter` set to 0, and
/// its solution from the zero guess (the trivial branch point of Bratu- and
/// Gelfand-type problems).
///
/// # Errors
/// [`SolveError`] for an inconsistent model or a failed solve.
pub fn at_zero<M: Model>(
    model: M,
    scheme: Scheme,
    intervals: usize,
    parameter: &str,
) -> Result<(BvpProblem<M>, Solution), SolveError> {
    let (a, b) = model.domain();
    let m = model.states();
    let mesh = Mesh::uniform(a, b, intervals).map_err(crate::error::SetupError::from)?;
    let mut problem = BvpProblem::new(model, scheme, mesh)?;
    problem.set(parameter, 0.0)?;
    let zero = move |_x: f64| vec![0.0; m];
    let start = problem.solve(&Guess::Function(&zero), &NewtonOptions::default())?;
    Ok((problem, start))
}
