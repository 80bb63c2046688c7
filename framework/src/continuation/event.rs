//! Events: points of a branch where the continued parameter or an output
//! takes a given value, located exactly (by Newton on the problem with that
//! value imposed, like a fold on its extended system) and reported as
//! [`SpecialKind::Event`]; an event may end the run there.
//!
//! On a fold curve ([`crate::continuation::fold_curve`]) an event of the
//! continued parameter is the fold at that value of the second parameter.

use super::branch::{
    BranchPoint, ContinuationFailure, Location, SpecialKind, SpecialPoint, StopReason,
};
use super::fold::LocatedFold;
use super::run::Run;
use crate::model::Model;
use crate::observe::Observer;
use crate::problem::{Guess, Solution};

/// What an event watches.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub enum Watched {
    /// The continued parameter.
    Parameter,
    /// The output of this name.
    Output(String),
}

/// A value of the continued parameter or of an output to land on.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Event {
    /// The quantity watched.
    pub watched: Watched,
    /// The value it must take.
    pub value: f64,
    /// Whether the run ends at the event (its last point is the event).
    pub stop: bool,
}

impl Event {
    /// The run ends where the continued parameter equals `value`.
    pub fn parameter(value: f64) -> Self {
        Self {
            watched: Watched::Parameter,
            value,
            stop: true,
        }
    }

    /// The run ends where the output `name` equals `value`.
    pub fn output(name: &str, value: f64) -> Self {
        Self {
            watched: Watched::Output(name.to_string()),
            value,
            stop: true,
        }
    }

    /// The same event, reported without ending the run.
    pub fn passing(self) -> Self {
        Self {
            stop: false,
            ..self
        }
    }

    /// The watched quantity's name on a branch in `parameter`.
    pub fn name<'a>(&'a self, parameter: &'a str) -> &'a str {
        match &self.watched {
            Watched::Parameter => parameter,
            Watched::Output(name) => name,
        }
    }
}

/// One end of a step, for an event: the unknowns and the watched value.
pub(super) struct EventEnd<'a> {
    pub u: &'a [f64],
    pub value: f64,
}

impl<M: Model + Clone> Run<'_, M> {
    /// The watched quantity of `event` at a point with continued parameter
    /// `parameter` and outputs `outputs`.
    pub(super) fn watched_value(&self, event: &Event, parameter: f64, outputs: &[f64]) -> f64 {
        match &event.watched {
            Watched::Parameter => parameter,
            Watched::Output(name) => self
                .branch
                .output_names
                .iter()
                .position(|o| o == name)
                .map_or(f64::NAN, |j| outputs[j]),
        }
    }

    /// Locate `event` inside the step between `ends` (whose watched values
    /// bracket its value): from the linear interpolant between them, Newton
    /// with the continued parameter fixed at the value (a parameter event)
    /// or the output prescribed and the parameter free (an output event),
    /// with the location's Newton options.
    pub(super) fn locate_event(
        &self,
        event: &Event,
        index: usize,
        ends: [EventEnd<'_>; 2],
    ) -> SpecialPoint {
        let [a, b] = ends;
        let t = ((event.value - a.value) / (b.value - a.value)).clamp(0.0, 1.0);
        let guess: Vec<f64> = a.u.iter().zip(b.u).map(|(x, y)| x + t * (y - x)).collect();
        let here = self.problem.solution_from(&guess, &self.active);
        let n_nodal = guess.len() - self.active.len();
        let parameter = &self.branch.parameter_name;
        let attempt = || -> Result<LocatedFold, String> {
            let mut problem = self.problem.clone();
            problem.set_values(&here.params);
            match &event.watched {
                Watched::Parameter => {
                    problem
                        .set(parameter, event.value)
                        .map_err(|e| e.to_string())?;
                }
                Watched::Output(name) => {
                    problem
                        .prescribe(name, event.value)
                        .map_err(|e| e.to_string())?;
                    problem.free(parameter).map_err(|e| e.to_string())?;
                }
            }
            let solution = problem
                .solve(&Guess::Values(&guess[..n_nodal]), &self.options.location)
                .map_err(|e| e.to_string())?;
            let lambda = self.lambda;
            let mut u = solution.values.clone();
            u.extend(self.active.iter().map(|&i| solution.params[i]));
            let mut inner = self.problem.solution_from(&u, &self.active);
            inner.newton_iterations = solution.newton_iterations;
            inner.newton_residual = solution.newton_residual;
            Ok(LocatedFold {
                parameter: inner.params[lambda],
                iterations: solution.newton_iterations,
                residual: solution.newton_residual,
                solution: inner,
                extended: solution,
            })
        };
        self.special(
            SpecialKind::Event {
                watched: event.name(parameter).to_string(),
                value: event.value,
            },
            index,
            &guess,
            attempt(),
        )
    }
}

/// The step an accepted point ends, for its events.
pub(super) struct Step<'a> {
    /// Index of the new point in the branch.
    pub index: usize,
    /// The unknowns at its start and end.
    pub u: [&'a [f64]; 2],
    /// The new point.
    pub point: &'a BranchPoint,
}

impl<M: Model + Clone> Run<'_, M> {
    /// Locate every event whose value the step crosses (reported to
    /// `observer` and recorded); returns the stopping event met first along
    /// the step, as the branch point and solution that end the run.
    ///
    /// # Errors
    /// [`ContinuationFailure::Event`] if a stopping event cannot be located.
    pub(super) fn events_in<O: Observer>(
        &mut self,
        step: &Step<'_>,
        observer: &mut O,
    ) -> Result<Option<(BranchPoint, Solution, StopReason)>, ContinuationFailure> {
        let Some(last) = self.branch.points.last().cloned() else {
            return Ok(None);
        };
        let mut first: Option<(f64, SpecialPoint, StopReason)> = None;
        for event in &self.options.events {
            let before = self.watched_value(event, last.parameter, &last.outputs);
            let after = self.watched_value(event, step.point.parameter, &step.point.outputs);
            let (ga, gb) = (before - event.value, after - event.value);
            if ga == 0.0 || ga.signum() == gb.signum() {
                continue;
            }
            let ends = [
                EventEnd {
                    u: step.u[0],
                    value: before,
                },
                EventEnd {
                    u: step.u[1],
                    value: after,
                },
            ];
            let special = self.locate_event(event, step.index, ends);
            observer.on_special(&special);
            if event.stop {
                if let Location::Bracketed { reason } = &special.location {
                    let failure = ContinuationFailure::Event {
                        watched: event.name(&self.branch.parameter_name).to_string(),
                        value: event.value,
                        reason: reason.clone(),
                    };
                    self.branch.specials.push(special);
                    return Err(failure);
                }
                let t = ga / (ga - gb);
                if first.as_ref().is_none_or(|(t0, ..)| t < *t0) {
                    let reason = StopReason::Event {
                        watched: event.name(&self.branch.parameter_name).to_string(),
                        value: event.value,
                    };
                    first = Some((t, special.clone(), reason));
                }
            }
            self.branch.specials.push(special);
        }
        Ok(first.and_then(|(t, special, reason)| {
            let located = special.located?;
            let estimate = step.point.estimate.and_then(|_| {
                self.problem
                    .residual_estimate(&located.solution)
                    .ok()
                    .map(|e| super::adapt::worst(&e).1)
            });
            let point = BranchPoint {
                parameter: special.parameter,
                free: special.free,
                outputs: special.outputs,
                tangent_parameter: last.tangent_parameter
                    + t * (step.point.tangent_parameter - last.tangent_parameter),
                ds: t * step.point.ds,
                newton_iterations: located.iterations,
                estimate,
                ..step.point.clone()
            };
            Some((point, located.solution, reason))
        }))
    }
}
