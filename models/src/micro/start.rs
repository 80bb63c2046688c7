//! Getting the first solution of a slack membrane.
//!
//! A rough guess does not converge for a slack membrane: with little tension
//! Newton drives the gap through zero. Instead the membrane is first solved
//! nearly rigid, under a large artificial edge tension `h = eˢ − 1` (the
//! `homotopy` parameter `s`), and `s` is then lowered to zero in steps,
//! each solve warm-started from the last, halving the step on a failure.
//!
//! With strong adhesion that path meets folds (the membrane snaps around the
//! sphere as it softens); then it is followed through them by
//! pseudo-arclength continuation in `s`, and the last two points, which
//! bracket `s = 0`, start the final solve.

use tabor_framework::continuation::{Bounds, Direction, Folds, StepControl};
use tabor_framework::observe::OnPoint;
use tabor_framework::prelude::*;

use super::mesh::{clamp_tension, edge_layer};
use super::model::{Geometry, Micro};
use super::parameters::MicroParameters;
use crate::error::ModelError;
use crate::structure::Structure;
use crate::traction::TractionLaw;

/// Step in `s` (ln of the tension) of the first attempt; failures halve it.
/// 2 takes ⌈s0/2⌉ steps from `s0 = ln(1 + 10³·scale)` ≥ 6.9 where 1.5 took
/// ⌈s0/1.5⌉: 3–8 % fewer instructions per cold pull-off, the same F_c on
/// 80 sampled cold pull-offs (docs/notes.md).
const STEP: f64 = 2.0;
/// For a structure with a clamp layer, the added tension is at most this
/// multiple of the tension the clamp carries near pull-off
/// ([`clamp_tension`], which the mesh's grading there is sized for), where
/// that is above [`LAYER_TENSION_FLOOR`]. A larger one makes the
/// layer `√(D̄/h)` so thin that Newton's residual stalls above the
/// tolerance: a plate at λ_E = 363, 𝓡_f = 366, D̄ = 0.014 (`h` = 1.3·10⁸
/// from the adhesion scale) stalled at 5.8·10⁻⁷ in the first steps. Caps
/// of 10³ … 10⁶ all start it, to the same F_c; at 10² and below the film
/// is too slack for the flat guess (docs/notes.md).
const LAYER_TENSION_CAP: f64 = 1e4;
/// The cap leaves added tensions up to this alone (every start that
/// converged before the cap has its tension): lowering them only changed
/// the start's path (λ_E = 1, D̄ = 0.1: 2·10³ capped to 10³ took 11 % more
/// instructions, F_c the same).
const LAYER_TENSION_FLOOR: f64 = 1e4;
/// Weight of the states in the arclength of the homotopy continuation.
const THETA: f64 = 1e-3;
/// Smallest step before switching to pseudo-arclength.
const MIN_STEP: f64 = 0.3;
/// Pseudo-arclength steps allowed to bring `s` to zero. The starts that
/// reach it take 30–261 steps (membranes up to λ_E = 1000 and 𝓡_f = 500,
/// docs/notes.md); one that has not after this many is creeping and is
/// ended with [`ModelError::StartStalled`] instead of running for minutes.
const MAX_HOMOTOPY_STEPS: usize = 1000;

/// Solve `problem` (with its current parameters) from a flat membrane by the
/// tension homotopy; the result has `homotopy = 0`.
///
/// # Errors
/// [`ModelError`] with the Newton or continuation diagnostics.
pub fn solve_from_flat<L: TractionLaw, S: Structure>(
    problem: &mut BvpProblem<Micro<L, S>>,
    options: &NewtonOptions,
) -> Result<Solution, ModelError> {
    let values = MicroParameters::from_values(problem.parameter_values());
    let model = &problem.model().inner;
    let scale = 1.0 + values.adhesion + values.pressure * model.rf;
    let mut h0 = 1e3 * scale;
    if edge_layer(model).is_some() {
        // The tension the mesh's clamp grading was sized for.
        let expected = clamp_tension(&model.start, model.rf);
        h0 = h0.min((LAYER_TENSION_CAP * expected).max(LAYER_TENSION_FLOOR));
    }
    let s0 = h0.ln_1p();
    let sides = match model.geometry {
        Geometry::Disc => 1,
        Geometry::Split => 2,
    };
    let delta = values.delta;
    // The flat structure W = 0, i.e. V = −Δ, under the added tension.
    let flat_state = model.structure.flat(delta, values.pretension + h0);
    if model.geometry == Geometry::Split {
        // The flat structure meets the cut gap where Δ + a²/2 = G*.
        let depth = model.law.contact_gap() - delta;
        if depth <= 0.0 {
            return Err(ModelError::NoContact { delta });
        }
        problem.set("contact", (2.0 * depth).sqrt())?;
    }
    problem.set("homotopy", s0)?;
    let flat = move |_r: f64| flat_state.repeat(sides);
    let mut solution = problem.solve(&Guess::Function(&flat), options)?;
    let (mut s, mut step) = (s0, STEP);
    while s > 0.0 {
        let next = (s - step).max(0.0);
        // Free parameters (the contact radius) start from the last solution.
        problem.set_values(&solution.params);
        problem.set("homotopy", next)?;
        match problem.solve(&Guess::Solution(&solution), options) {
            Ok(found) => {
                solution = found;
                s = next;
                step = (step * 1.5).min(STEP);
            }
            Err(_) => {
                // Halve the step; halvings that still land on s = 0 would
                // repeat the solve that just failed, so they are skipped.
                loop {
                    if step <= MIN_STEP {
                        problem.set_values(&solution.params);
                        return through_folds(problem, solution, options);
                    }
                    step *= 0.5;
                    if s - step > 0.0 {
                        break;
                    }
                }
            }
        }
    }
    Ok(solution)
}

/// Lower `s` to zero by pseudo-arclength continuation (through the snap
/// folds), then solve exactly at zero from the two points that bracket it.
fn through_folds<L: TractionLaw, S: Structure>(
    problem: &mut BvpProblem<Micro<L, S>>,
    start: Solution,
    options: &NewtonOptions,
) -> Result<Solution, ModelError> {
    let continuation = ContinuationOptions {
        step: StepControl {
            initial: 0.05,
            max: f64::INFINITY,
            // Chord iterations are cheap next to the hundreds of steps a strongly
            // adhering membrane needs to wrap the sphere (docs/notes.md).
            target_iterations: 8,
            ..Default::default()
        },
        bounds: Bounds {
            parameter_min: 0.0,
            ..Default::default()
        },
        direction: Direction::Decreasing,
        max_steps: MAX_HOMOTOPY_STEPS,
        newton: NewtonOptions {
            max_iterations: 16,
            ..options.clone()
        },
        ..Default::default()
    };
    let palc = Palc {
        folds: Folds::Ignore,
        // The tension scales every N: weight the homotopy parameter, not the
        // (huge) state changes, so that steps are taken in s.
        theta: THETA,
        // The homotopy only brings the start to s = 0; its mesh is the
        // pull-off's, chosen by the model.
        mesh: MeshAdaptation::off(),
        ..Palc::default()
    };
    let (mut before, mut after) = (start.clone(), start.clone());
    let mut keep = OnPoint(|_: &BranchPoint, s: &Solution| {
        before = std::mem::replace(&mut after, s.clone());
        Flow::Continue
    });
    let branch = palc
        .run(problem, &start, "homotopy", &continuation, &mut keep)
        .map_err(|e| ModelError::Continuation(Box::new(e)))?;
    let s = |x: &Solution| MicroParameters::of(x).homotopy;
    if branch.stop == Some(StopReason::MaxSteps) {
        return Err(ModelError::StartStalled {
            from: s(&start),
            reached: s(&after),
            steps: MAX_HOMOTOPY_STEPS,
        });
    }
    let t = (s(&before) / (s(&before) - s(&after))).clamp(0.0, 1.0);
    let guess: Vec<f64> = before
        .values
        .iter()
        .zip(&after.values)
        .map(|(b, a)| b + t * (a - b))
        .collect();
    let params: Vec<f64> = before
        .params
        .iter()
        .zip(&after.params)
        .map(|(b, a)| b + t * (a - b))
        .collect();
    problem.set_values(&params);
    problem.set("homotopy", 0.0)?;
    Ok(problem.solve(&Guess::Values(&guess), options)?)
}
