//! Options of a continuation run. Each field documents meaning and range; the
//! defaults are written only in the `Default` impls right below each struct.

use super::branch::StopReason;
use super::event::{Event, Watched};
use crate::error::SetupError;
use crate::newton::NewtonOptions;

/// Step-size control, shared by every algorithm: after an accepted step
/// the step grows or shrinks by `target_iterations / iterations` (clamped to
/// [1/2, 2], at most `max`); a failed step is halved. A corrector that
/// would damp its Newton step below `corrector_min_damping` has failed.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct StepControl {
    /// First step (> 0): arclength in the weighted norm of
    /// [`Palc::theta`](super::Palc::theta), or the parameter step of
    /// [`Natural`](super::Natural).
    pub initial: f64,
    /// Smallest step before the run fails (> 0).
    pub min: f64,
    /// Largest step (≥ `initial`).
    pub max: f64,
    /// Newton iterations per step aimed at (≥ 1): fewer grow the step, more shrink it.
    pub target_iterations: usize,
    /// Smallest damping factor a step's corrector may take, in (0, 1] (the
    /// larger of this and `newton.min_damping` applies). A predictor that
    /// needs its correction damped further is far from the branch: the
    /// step is halved instead, which brings the predictor closer for the
    /// price of one step, where each damped iteration costs a Jacobian.
    pub corrector_min_damping: f64,
}

impl Default for StepControl {
    fn default() -> Self {
        Self {
            initial: 1e-2,
            min: 1e-10,
            max: 1.0,
            target_iterations: 4,
            corrector_min_damping: 0.5,
        }
    }
}

/// Which way the parameter moves first.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum Direction {
    /// The parameter increases at the start.
    #[default]
    Increasing,
    /// The parameter decreases at the start.
    Decreasing,
}

/// Bounds that end a run normally. Unbounded by default.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Bounds {
    /// Smallest parameter value.
    pub parameter_min: f64,
    /// Largest parameter value.
    pub parameter_max: f64,
    /// `(output, min, max)`: the run stops when an output leaves its range.
    pub outputs: Vec<(String, f64, f64)>,
}

impl Default for Bounds {
    fn default() -> Self {
        Self {
            parameter_min: f64::NEG_INFINITY,
            parameter_max: f64::INFINITY,
            outputs: Vec::new(),
        }
    }
}

/// The settings every continuation algorithm honours; what only one
/// algorithm uses is a field of that algorithm ([`Palc`](super::Palc)),
/// and an option an algorithm cannot honour is refused by its `run`.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ContinuationOptions {
    /// The corrector's Newton options.
    pub newton: NewtonOptions,
    /// Newton options of every located point (events, and [`Palc`](super::Palc)'s
    /// folds, extrema and bifurcation points), separate from the
    /// corrector's: a located point should be that of the discrete problem
    /// to rounding, not to the corrector's tolerance. The default takes a
    /// fresh Jacobian every iteration (`jacobian_reuse = 0`), so that
    /// convergence stays quadratic and the last step (below
    /// `relative_tolerance = 1e-10`) leaves an error near its square, with a
    /// budget of 40 iterations for starts a long step from the point.
    pub location: NewtonOptions,
    /// Step-size control.
    pub step: StepControl,
    /// Bounds that end the run.
    pub bounds: Bounds,
    /// Maximum number of accepted steps (≥ 1).
    pub max_steps: usize,
    /// Initial direction of the parameter.
    pub direction: Direction,
    /// Stability of the starting point if known; it flips at every fold.
    pub start_stable: Option<bool>,
    /// Values of the continued parameter or of outputs to land on exactly
    /// (located by Newton with the location options); a stopping event
    /// ends the run on it.
    pub events: Vec<Event>,
}

impl Default for ContinuationOptions {
    fn default() -> Self {
        Self {
            newton: NewtonOptions {
                max_iterations: 10,
                ..NewtonOptions::default()
            },
            location: NewtonOptions {
                max_iterations: 40,
                relative_tolerance: 1e-10,
                jacobian_reuse: 0.0,
                ..NewtonOptions::default()
            },
            step: StepControl::default(),
            bounds: Bounds::default(),
            max_steps: 500,
            direction: Direction::Increasing,
            start_stable: None,
            events: Vec::new(),
        }
    }
}

/// Fail on the first `(field, value, ok, range)` that is not `ok` (or NaN).
///
/// # Errors
/// [`SetupError::OutOfRange`] naming the field, its value and the range.
pub(super) fn check_ranges(checks: &[(&str, f64, bool, &str)]) -> Result<(), SetupError> {
    match checks
        .iter()
        .find(|(_, value, ok, _)| !ok || value.is_nan())
    {
        Some(&(field, value, _, range)) => Err(SetupError::OutOfRange {
            name: field.to_string(),
            value,
            range: range.to_string(),
        }),
        None => Ok(()),
    }
}

/// Fail on the first `(option, name)` whose name is not among `outputs`.
///
/// # Errors
/// [`SetupError::UnknownOutputIn`] naming the option, the name and the
/// valid names.
pub(super) fn check_output_names<'a>(
    named: impl IntoIterator<Item = (&'a str, &'a String)>,
    outputs: &[String],
) -> Result<(), SetupError> {
    match named.into_iter().find(|(_, name)| !outputs.contains(name)) {
        Some((option, name)) => Err(SetupError::UnknownOutputIn {
            option: option.to_string(),
            name: name.clone(),
            known: outputs.join(", "),
        }),
        None => Ok(()),
    }
}

impl Bounds {
    /// Why a point at `parameter` with `outputs` (named `names`) ends the
    /// run, if it has left a bound.
    pub(super) fn crossed(
        &self,
        parameter: f64,
        outputs: &[f64],
        names: &[String],
    ) -> Option<StopReason> {
        if parameter < self.parameter_min || parameter > self.parameter_max {
            return Some(StopReason::ParameterBound);
        }
        self.outputs.iter().find_map(|(name, lo, hi)| {
            let i = names.iter().position(|n| n == name)?;
            let v = outputs[i];
            (v < *lo || v > *hi).then(|| StopReason::OutputBound {
                output: name.clone(),
            })
        })
    }
}

impl StepControl {
    /// The step after an accepted one of `ds` that took `iterations`.
    pub(super) fn grown(&self, ds: f64, iterations: usize) -> f64 {
        let factor = (self.target_iterations as f64 / iterations.max(1) as f64).clamp(0.5, 2.0);
        (ds * factor).min(self.max)
    }

    /// The Newton options of a step's corrector: `newton` with its damping
    /// floor raised to [`StepControl::corrector_min_damping`].
    pub(super) fn corrector(&self, newton: &NewtonOptions) -> NewtonOptions {
        NewtonOptions {
            min_damping: newton.min_damping.max(self.corrector_min_damping),
            ..newton.clone()
        }
    }
}

impl ContinuationOptions {
    /// Check every field against its documented range.
    ///
    /// # Errors
    /// A [`SetupError`] naming the field, its value and the range.
    pub fn validate(&self) -> Result<(), SetupError> {
        let s = &self.step;
        check_ranges(&[
            ("step.initial", s.initial, s.initial > 0.0, "(0, inf)"),
            (
                "step.min",
                s.min,
                s.min > 0.0 && s.min <= s.initial,
                "(0, step.initial]",
            ),
            ("step.max", s.max, s.max >= s.initial, "[step.initial, inf)"),
            (
                "step.target_iterations",
                s.target_iterations as f64,
                s.target_iterations >= 1,
                "[1, inf)",
            ),
            (
                "step.corrector_min_damping",
                s.corrector_min_damping,
                s.corrector_min_damping > 0.0 && s.corrector_min_damping <= 1.0,
                "(0, 1]",
            ),
            (
                "max_steps",
                self.max_steps as f64,
                self.max_steps >= 1,
                "[1, inf)",
            ),
        ])?;
        if let Some(e) = self.events.iter().find(|e| !e.value.is_finite()) {
            check_ranges(&[("events.value", e.value, false, "(-inf, inf)")])?;
        }
        self.newton.validate()?;
        self.location.validate_as("location")
    }

    /// Check every output name in the options (`bounds.outputs`, `events`)
    /// against the model's `outputs`.
    ///
    /// # Errors
    /// [`SetupError::UnknownOutputIn`] naming the option, the name and the
    /// valid names.
    pub fn check_names(&self, outputs: &[String]) -> Result<(), SetupError> {
        let bounds = self
            .bounds
            .outputs
            .iter()
            .map(|(name, _, _)| ("bounds.outputs", name));
        let events = self.events.iter().filter_map(|e| match &e.watched {
            Watched::Output(name) => Some(("events", name)),
            Watched::Parameter => None,
        });
        check_output_names(bounds.chain(events), outputs)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn documented_defaults_are_valid_and_pinned() {
        let o = ContinuationOptions::default();
        o.validate().unwrap();
        assert_eq!(o.max_steps, 500);
        assert_eq!(o.bounds.parameter_max, f64::INFINITY);
        assert_eq!(o.step.target_iterations, 4);
        assert_eq!(o.step.corrector_min_damping, 0.5);
    }

    #[test]
    fn corrector_damping_floor_is_the_larger_one() {
        let step = StepControl::default();
        let mut newton = NewtonOptions::default();
        assert_eq!(step.corrector(&newton).min_damping, 0.5);
        newton.min_damping = 0.75;
        assert_eq!(step.corrector(&newton).min_damping, 0.75);
        assert_eq!(
            step.corrector(&newton).max_iterations,
            newton.max_iterations
        );
    }

    #[test]
    fn invalid_field_is_named() {
        let mut o = ContinuationOptions::default();
        o.step.max = 0.5 * o.step.initial;
        let e = o.validate().unwrap_err().to_string();
        assert!(
            e.contains("step.max = 0.005 is outside [step.initial, inf)"),
            "{e}"
        );
        let mut o = ContinuationOptions::default();
        o.newton.jacobian_reuse = 1.0;
        let e = o.validate().unwrap_err().to_string();
        assert!(
            e.contains("newton.jacobian_reuse = 1 is outside [0, 1)"),
            "{e}"
        );
        let mut o = ContinuationOptions::default();
        o.step.corrector_min_damping = 0.0;
        let e = o.validate().unwrap_err().to_string();
        assert!(
            e.contains("step.corrector_min_damping = 0 is outside (0, 1]"),
            "{e}"
        );
    }

    #[test]
    fn bounds_name_the_output_that_left() {
        let bounds = Bounds {
            outputs: vec![("force".into(), -1.0, 1.0)],
            ..Bounds::default()
        };
        let names = ["gap".to_string(), "force".to_string()];
        assert_eq!(bounds.crossed(0.0, &[9.0, 0.5], &names), None);
        assert_eq!(
            bounds.crossed(0.0, &[9.0, 1.5], &names),
            Some(StopReason::OutputBound {
                output: "force".into()
            })
        );
    }
}
