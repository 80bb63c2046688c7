//! Natural-parameter continuation: step the parameter, correct with Newton
//! from the secant-extrapolated previous solution, halving the step on a
//! failure and sizing it by Newton effort after successes
//! ([`StepControl`](super::StepControl)), on the problem's mesh. It cannot
//! pass a fold; use [`crate::continuation::Palc`] for that.

use super::algorithm::Continuation;
use super::branch::{Branch, BranchPoint, ContinuationError, ContinuationFailure, StopReason};
use super::options::{ContinuationOptions, Direction};
use crate::error::SetupError;
use crate::model::Model;
use crate::observe::{Flow, Observer};
use crate::problem::{BvpProblem, Guess, Solution};

/// Natural-parameter continuation; the steps of `options.step` are
/// parameter steps. It has no settings of its own and refuses
/// `options.events` (landing on a value needs the arclength system: use
/// [`Palc`](super::Palc)); the run fails with the branch so far when the
/// step underflows (typically at a fold).
#[derive(Clone, Copy, Debug, Default)]
pub struct Natural;

impl Continuation for Natural {
    type Start = Solution;

    fn run<M: Model + Clone, O: Observer>(
        &self,
        problem: &BvpProblem<M>,
        start: &Solution,
        parameter: &str,
        options: &ContinuationOptions,
        observer: &mut O,
    ) -> Result<Branch, ContinuationError> {
        let mut branch = Branch::of(problem, parameter);
        let fail = |branch: Branch, reason: ContinuationFailure, ds: f64| ContinuationError {
            branch,
            reason,
            ds,
        };
        let refused = |option: &str, instead: &str| SetupError::Refused {
            algorithm: "Natural".into(),
            option: option.into(),
            instead: instead.into(),
        };
        let checked = options
            .validate()
            .and_then(|()| options.check_names(&branch.output_names))
            .and_then(|()| match options.events.is_empty() {
                true => Ok(()),
                false => Err(refused("events", "continue with Palc to land on a value")),
            })
            .and_then(|()| problem.index(parameter).map(|_| ()));
        if let Err(e) = checked {
            return Err(fail(branch, e.into(), 0.0));
        }
        let mut problem = problem.clone();
        problem.set_values(&start.params);
        let sign = if options.direction == Direction::Increasing {
            1.0
        } else {
            -1.0
        };
        let mut ds = options.step.initial;
        let corrector_newton = options.step.corrector(&options.newton);
        let mut previous: Option<Solution> = None;
        let mut current = start.clone();
        let free_indices = problem.free_parameters().to_vec();
        let point_of = |s: &Solution, ds: f64| -> BranchPoint {
            let free = free_indices.iter().map(|&i| s.params[i]).collect();
            BranchPoint {
                parameter: s.parameter(parameter).unwrap_or(f64::NAN),
                free,
                outputs: s.outputs.clone(),
                tangent_parameter: sign,
                ds,
                newton_iterations: s.newton_iterations,
                stable: options.start_stable,
                intervals: s.mesh.intervals(),
                estimate: None,
            }
        };
        let point = point_of(&current, 0.0);
        let mut flow = observer.on_point(&point, &current);
        branch.points.push(point);
        while flow == Flow::Continue && branch.points.len() <= options.max_steps {
            let value = current.parameter(parameter).unwrap_or(f64::NAN) + sign * ds;
            if let Err(e) = problem.set(parameter, value) {
                return Err(fail(branch, e.into(), ds));
            }
            let guess: Vec<f64> = match &previous {
                Some(p) if p.values.len() == current.values.len() => current
                    .values
                    .iter()
                    .zip(&p.values)
                    .map(|(c, p)| 2.0 * c - p)
                    .collect(),
                _ => current.values.clone(),
            };
            match problem.solve(&Guess::Values(&guess), &corrector_newton) {
                Ok(next) => {
                    let point = point_of(&next, ds);
                    flow = observer.on_point(&point, &next);
                    let bounds = &options.bounds;
                    let crossed =
                        bounds.crossed(point.parameter, &point.outputs, &branch.output_names);
                    branch.points.push(point);
                    ds = options.step.grown(ds, next.newton_iterations);
                    previous = Some(std::mem::replace(&mut current, next));
                    if let Some(reason) = crossed {
                        branch.stop = Some(reason);
                        observer.on_finish(&branch);
                        return Ok(branch);
                    }
                }
                Err(e) => {
                    ds *= 0.5;
                    previous = None;
                    if ds < options.step.min {
                        observer.on_finish(&branch);
                        return Err(fail(branch, ContinuationFailure::NaturalStep(e), ds));
                    }
                }
            }
        }
        branch.stop = Some(if flow == Flow::Stop {
            StopReason::StoppedByObserver
        } else {
            StopReason::MaxSteps
        });
        observer.on_finish(&branch);
        Ok(branch)
    }
}
