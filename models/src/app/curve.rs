//! The curve job: the retraction branch F(H), landed exactly on `h_max`
//! when that bound is what ended it, and the reason it ended.
//!
//! The continuation stops at the first point past its parameter bound, one
//! step beyond `H = h_max`. That point is dropped and replaced by a plain
//! solve at exactly `Δ = h_max + 1 + W_c`, warm-started from the solution of
//! the last point before the bound, with that point's stability. When the
//! two points bracketing the bound differ in stability a fold lies between
//! them and the warm start could land on either branch: the curve is then
//! left as computed and [`Ended::FoldAtHMax`] says so.

use tabor_framework::continuation::{Direction, Location, StopReason};
use tabor_framework::observe::OnPoint;
use tabor_framework::prelude::*;

use super::{AppError, Cancel, Input};
use crate::error::{readable, ModelError, ParameterError};
use crate::micro::DEFAULT_SPACING;

/// One point of a force–displacement curve.
#[derive(Clone, Copy, Debug, serde::Serialize)]
pub struct CurvePoint {
    /// The authors' displacement H = Δ − 1 − W_c.
    #[serde(rename = "H")]
    pub h: f64,
    /// Force in units of πγR_s.
    #[serde(rename = "F")]
    pub f: f64,
    /// Stable under displacement control (1, or 0).
    #[serde(serialize_with = "crate::digit::as_digit")]
    pub stable: bool,
}

/// Why a curve ended.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Ended {
    /// At `H = h_max`, its last point solved there.
    ReachedHMax,
    /// One step past `h_max`, not landed: the last two points straddle a fold.
    FoldAtHMax,
    /// At the default end past the pull-off (no `h_max` given).
    DefaultEnd,
    /// Traced from far (strong adhesion, see `MicroProblem::retraction`):
    /// at the pressed-in start `H = −0.2`.
    ReachedStart,
    /// At the continuation's step limit.
    StepLimit {
        /// Continuation steps taken.
        steps: usize,
    },
    /// The contact closed: the split geometry ends where the contact radius
    /// falls below its bound.
    ContactClosed,
    /// Another output left its bound.
    OutputBound(String),
    /// Stopped by an observer.
    Stopped,
}

impl Ended {
    /// The reason as a JSON label (`reached_h_max`, `step_limit`, …).
    pub fn label(&self) -> &'static str {
        match self {
            Self::ReachedHMax => "reached_h_max",
            Self::FoldAtHMax => "fold_at_h_max",
            Self::DefaultEnd => "default_end",
            Self::ReachedStart => "reached_start",
            Self::StepLimit { .. } => "step_limit",
            Self::ContactClosed => "contact_closed",
            Self::OutputBound(_) => "output_bound",
            Self::Stopped => "stopped",
        }
    }
}

/// A computed curve and how it ended.
#[derive(Clone, Debug, serde::Serialize)]
pub struct Curve {
    /// The points in the order traced.
    pub points: Vec<CurvePoint>,
    /// Why it ended.
    pub ended: Ended,
    /// Continuation steps taken (the landing solve is not one).
    pub steps: usize,
    /// The bound asked for, if any.
    pub h_max: Option<f64>,
}

impl Curve {
    /// H of the last point.
    pub fn h_last(&self) -> f64 {
        self.points.last().map_or(f64::NAN, |p| p.h)
    }

    /// Why it ended, in words (`reached H = 0`).
    pub fn describe(&self) -> String {
        let h = readable(self.h_last());
        let h_max = readable(self.h_max.unwrap_or(f64::NAN));
        match &self.ended {
            Ended::ReachedHMax => format!("reached H = {h_max}"),
            Ended::FoldAtHMax => {
                format!("a fold lies between the last two points, around H = {h_max}; last point at H = {h}, not landed")
            }
            Ended::DefaultEnd => format!("the default end past the pull-off, H = {h}"),
            Ended::ReachedStart => format!("traced from far down to the pressed-in start H = {h}"),
            Ended::StepLimit { steps } => format!("step limit ({steps} steps) at H = {h}"),
            Ended::ContactClosed => format!("the contact closed at H = {h}"),
            Ended::OutputBound(name) => format!("{name} left its bound at H = {h}"),
            Ended::Stopped => format!("stopped at H = {h}"),
        }
    }
}

/// Smallest `h_max` accepted, exclusive: the branch starts at `H = −0.2`.
pub const H_MAX_ABOVE: f64 = -0.2;

/// Check a bound on H for [`curve`].
///
/// # Errors
/// [`AppError::Parameter`] named `h_max` unless finite and above [`H_MAX_ABOVE`].
pub fn check_h_max(h_max: f64) -> Result<f64, AppError> {
    if h_max.is_finite() && h_max > H_MAX_ABOVE {
        return Ok(h_max);
    }
    let range = "(-0.2, inf) (the branch starts at H = -0.2)";
    Err(ParameterError::new("h_max", h_max, range).into())
}

/// The whole retraction branch F(H), through jump-out and jump-in, up to
/// `h_max` (default: past the pull-off, see `MicroProblem::retraction`),
/// landed on `h_max` as the module describes. `progress` is told the number
/// of points traced after each; once `cancel` is raised the branch ends
/// after its current point ([`Ended::Stopped`]) and what was traced is returned.
///
/// # Errors
/// [`AppError`] for bad input, a failed continuation or landing solve.
pub fn curve(
    input: &Input,
    h_max: Option<f64>,
    cancel: &Cancel,
    progress: &mut dyn FnMut(usize),
) -> Result<Curve, AppError> {
    if let Some(h) = h_max {
        check_h_max(h)?;
    }
    let problem = input.problem()?.for_whole_branch(DEFAULT_SPACING)?;
    let w_c = problem.bulge_height();
    let delta_max = h_max.map(|h| h + 1.0 + w_c);
    // The solutions of the last two accepted points.
    let (mut before, mut last): (Option<Solution>, Option<Solution>) = (None, None);
    let mut traced = 0;
    let mut keep = OnPoint(|_: &BranchPoint, s: &Solution| {
        before = last.replace(s.clone());
        traced += 1;
        progress(traced);
        if cancel.is_cancelled() {
            Flow::Stop
        } else {
            Flow::Continue
        }
    });
    let retraction = problem.retraction(delta_max, false, &mut keep)?;
    let (branch, force) = (retraction.branch, retraction.force);
    let as_point = |delta: f64, f: f64, stable: Option<bool>| CurvePoint {
        h: delta - 1.0 - w_c,
        f,
        stable: stable.unwrap_or(true),
    };
    let mut points: Vec<CurvePoint> = branch
        .points
        .iter()
        .map(|p| as_point(p.parameter, p.outputs[force], p.stable))
        .collect();
    let steps = branch.points.len().saturating_sub(1);
    let ended = match branch.stop {
        Some(StopReason::ParameterBound) if retraction.direction == Direction::Decreasing => {
            Ended::ReachedStart
        }
        Some(StopReason::ParameterBound) => match (delta_max, before, &branch.points[..]) {
            (None, ..) => Ended::DefaultEnd,
            (Some(delta), Some(solution), [.., inside, beyond])
                if inside.stable == beyond.stable =>
            {
                let mut bvp = problem.problem.clone();
                bvp.set_values(&solution.params);
                bvp.set("delta", delta).map_err(ModelError::from)?;
                let landed = bvp
                    .solve(&Guess::Solution(&solution), &problem.newton)
                    .map_err(ModelError::from)?;
                let force = landed.output("force").unwrap_or(f64::NAN);
                points.pop();
                points.push(as_point(delta, force, inside.stable));
                Ended::ReachedHMax
            }
            _ => Ended::FoldAtHMax,
        },
        Some(StopReason::MaxSteps) => Ended::StepLimit { steps },
        Some(StopReason::OutputBound { output }) if output == "contact_radius" => {
            Ended::ContactClosed
        }
        Some(StopReason::OutputBound { output }) => Ended::OutputBound(output),
        // The curve sets no events.
        Some(StopReason::StoppedByObserver | StopReason::Event { .. }) | None => Ended::Stopped,
    };
    // The located folds and force maxima in their places along the branch,
    // so that the curve passes through its pull-off and turning points
    // rather than only near them (those beyond a landed `h_max` dropped).
    let mut located: Vec<_> = branch
        .specials
        .iter()
        .filter(|s| matches!(s.location, Location::Converged { .. }))
        .filter(|s| delta_max.is_none_or(|d| ended != Ended::ReachedHMax || s.parameter <= d))
        .collect();
    located.sort_by_key(|s| s.index);
    for special in located.iter().rev() {
        let point = as_point(
            special.parameter,
            special.outputs[force],
            special.stable_before,
        );
        points.insert(special.index.min(points.len()), point);
    }
    Ok(Curve {
        points,
        ended,
        steps,
        h_max,
    })
}
