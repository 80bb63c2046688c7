//! Getting the first solution of a slack membrane.
//!
//! A rough guess does not converge for a slack membrane: with little tension
//! Newton drives the gap through zero. Instead the membrane is first solved
//! nearly rigid, under a large artificial edge tension `h` (the `homotopy`
//! parameter), and `h` is then lowered geometrically to zero, each solve
//! warm-started from the last; a failed step is retried with a gentler ratio.

use tabor_framework::prelude::*;

use super::model::{param, Micro};
use crate::error::ModelError;
use crate::traction::TractionLaw;

/// Ratio by which the homotopy tension is lowered per step (retries go gentler).
const LOWERING: f64 = 0.15;

/// Solve `problem` (with its current parameters) from a flat membrane by the
/// tension homotopy; the result has `homotopy = 0`.
///
/// # Errors
/// [`ModelError::Solve`] with the Newton diagnostics if even the gentlest
/// homotopy step fails.
pub fn solve_from_flat<L: TractionLaw>(
    problem: &mut BvpProblem<Micro<L>>,
    options: &NewtonOptions,
) -> Result<Solution, ModelError> {
    let values = problem.parameter_values().to_vec();
    let scale = 1.0 + values[param::ADHESION] + values[param::PRESSURE] * problem.mesh.domain().1;
    let tension = values[param::PRETENSION];
    let mut h = 1e3 * scale;
    problem.set("homotopy", h)?;
    let flat = move |_r: f64| vec![0.0, 0.0, tension + h, 0.0];
    let mut solution = problem.solve(&Guess::Function(&flat), options)?;
    let floor = 1e-10 * (tension + scale);
    let mut ratio = LOWERING;
    while h > 0.0 {
        let next = if h * ratio < floor { 0.0 } else { h * ratio };
        problem.set("homotopy", next)?;
        match problem.solve(&Guess::Solution(&solution), options) {
            Ok(s) => {
                solution = s;
                h = next;
                ratio = (ratio * ratio.sqrt()).max(LOWERING);
            }
            Err(e) if ratio > 0.95 => {
                problem.set("homotopy", h)?;
                return Err(e.into());
            }
            Err(_) => ratio = ratio.sqrt(),
        }
    }
    Ok(solution)
}
