//! Getting the first solution of a slack membrane.
//!
//! A rough guess does not converge for a slack membrane: with little tension
//! Newton drives the gap through zero. Instead the membrane is first solved
//! nearly rigid, under a large artificial edge tension `h` (the `homotopy`
//! parameter), and `h` is then lowered geometrically to zero, each solve
//! warm-started from the last; a failed step is retried with a gentler ratio.
//!
//! With strong adhesion the tension path of a pressed-in membrane can meet a
//! fold (it snaps around the sphere as it softens); the retraction then
//! starts instead from the far, weakly loaded membrane and follows the
//! approach branch through jump-in and jump-out (see `pulloff.rs`).

use tabor_framework::prelude::*;

use super::model::{param, Micro};
use crate::error::ModelError;
use crate::traction::TractionLaw;

/// Ratio by which the homotopy tension is lowered per step (retries go gentler).
const LOWERING: f64 = 0.15;

/// Lower parameter `name` geometrically from its current value to `target`
/// (`target = 0` is set once the value is below `floor`), warm-starting
/// each solve; a failed step is retried with a ratio closer to one.
fn geometric_path<L: TractionLaw>(
    problem: &mut BvpProblem<Micro<L>>,
    name: &str,
    target: f64,
    floor: f64,
    mut solution: Solution,
    options: &NewtonOptions,
) -> Result<Solution, ModelError> {
    let mut value = problem.get(name)?;
    let base = LOWERING;
    let mut ratio = base;
    while value != target {
        let mut next = value * ratio;
        if next <= target.max(floor) {
            next = target;
        }
        problem.set(name, next)?;
        match problem.solve(&Guess::Solution(&solution), options) {
            Ok(s) => {
                solution = s;
                value = next;
                ratio = (ratio * ratio.sqrt()).max(base);
            }
            Err(e) if (ratio - 1.0).abs() < 0.05 => {
                problem.set(name, value)?;
                return Err(e.into());
            }
            Err(_) => ratio = ratio.sqrt(),
        }
    }
    Ok(solution)
}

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
    let h = 1e3 * scale;
    problem.set("homotopy", h)?;
    let flat = move |_r: f64| vec![0.0, 0.0, tension + h, 0.0];
    let solution = problem.solve(&Guess::Function(&flat), options)?;
    geometric_path(
        problem,
        "homotopy",
        0.0,
        1e-10 * (tension + scale),
        solution,
        options,
    )
}
