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

use super::structure::on_structure;
use super::{AppError, Cancel, Input};
use crate::error::{readable, ModelError, ParameterError};
use crate::micro::DEFAULT_SPACING;
use crate::structure::Structure;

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
    /// The film hangs free past the pull-off: the force fell below
    /// `DETACHED_FORCE` of the branch's largest. The curve ends there
    /// (or where the continuation could go no further: with no load and
    /// no pretension the film's tension vanishes with it, and the
    /// equations divide by it).
    Detached,
    /// The continuation failed: the points before the failure, and why.
    Failed(String),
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
            Self::Detached => "detached",
            Self::Failed(_) => "failed",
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

    /// Why the curve falls short of what was asked, if it does: a failed
    /// continuation, or the step limit short of a given `h_max` (named in
    /// the message as the caller's user wrote it, `h_max_name`).
    pub fn failure(&self, h_max_name: &str) -> Option<String> {
        match (&self.ended, self.h_max) {
            (Ended::Failed(reason), _) => Some(reason.clone()),
            (Ended::StepLimit { steps }, Some(h)) => Some(format!(
                "the branch reached only H = {} in {steps} steps (its step limit), short of {h_max_name} = {}",
                readable(self.h_last()),
                readable(h)
            )),
            _ => None,
        }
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
            Ended::Detached => {
                format!("the film hangs free at H = {h}, the force there below {DETACHED_FORCE:e} of the largest")
            }
            Ended::Failed(reason) => format!("failed after H = {h}: {reason}"),
        }
    }
}

/// Force, relative to the largest before it, at or below which the curve
/// ends as [`Ended::Detached`]: a short-ranged law (Morse, Rydberg) lets go of the film entirely within a
/// few z0 of the pull-off (2e-31 of it at λ_E = 1, `morse:0.5`).
pub const DETACHED_FORCE: f64 = 1e-12;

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
/// The curve ends as [`Ended::Detached`] at its first point whose force
/// has vanished (below `DETACHED_FORCE` of the largest before it): past
/// it the film hangs free and the branch carries no information. A
/// continuation that fails after its first point ends the curve there:
/// [`Ended::Detached`] where the force has vanished, else
/// [`Ended::Failed`], with the points before the failure, which the
/// caller reports as a failure.
///
/// # Errors
/// [`AppError`] for bad input, a continuation that fails before its first
/// point, or a failed landing solve.
pub fn curve(
    input: &Input,
    h_max: Option<f64>,
    cancel: &Cancel,
    progress: &mut dyn FnMut(usize),
) -> Result<Curve, AppError> {
    if let Some(h) = h_max {
        check_h_max(h)?;
    }
    on_structure!(input.structure, |structure| curve_on(
        input, structure, h_max, cancel, progress
    ))
}

/// [`curve`] on `structure`, the one `input` names.
fn curve_on<S: Structure>(
    input: &Input,
    structure: S,
    h_max: Option<f64>,
    cancel: &Cancel,
    progress: &mut dyn FnMut(usize),
) -> Result<Curve, AppError> {
    let problem = input
        .problem_on(structure)?
        .for_whole_branch(DEFAULT_SPACING)?;
    let w_c = problem.bulge_height();
    let delta_max = h_max.map(|h| h + 1.0 + w_c);
    // The solutions of the last two accepted points.
    let (mut before, mut last): (Option<Solution>, Option<Solution>) = (None, None);
    let mut traced = 0;
    // The largest force so far, and whether the film has let go at the
    // last point (the branch's last, also where its continuation failed).
    let (mut peak, mut let_go) = (0.0_f64, false);
    let mut keep = OnPoint(|_: &BranchPoint, s: &Solution| {
        before = last.replace(s.clone());
        traced += 1;
        progress(traced);
        let force = s.output("force").unwrap_or(f64::NAN).abs();
        peak = peak.max(force);
        let_go = peak > 0.0 && force <= DETACHED_FORCE * peak;
        if cancel.is_cancelled() || let_go {
            Flow::Stop
        } else {
            Flow::Continue
        }
    });
    let (branch, force, direction, failed) = match problem.retraction(delta_max, false, &mut keep) {
        Ok(r) => (r.branch, r.force, r.direction, None),
        Err(ModelError::Continuation(e)) if !e.branch.points.is_empty() => {
            let reason = e.to_string();
            let branch = e.branch;
            let force = branch
                .output_names
                .iter()
                .position(|n| n == "force")
                .ok_or_else(|| AppError::Solver(reason.clone()))?;
            // The way the branch went before it failed.
            let direction = match (branch.points.first(), branch.points.last()) {
                (Some(a), Some(b)) if b.parameter < a.parameter => Direction::Decreasing,
                _ => Direction::Increasing,
            };
            (branch, force, direction, Some(reason))
        }
        Err(e) => return Err(e.into()),
    };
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
    let ended = match (failed, branch.stop.clone()) {
        (Some(_), _) if let_go => Ended::Detached,
        (Some(reason), _) => Ended::Failed(reason),
        (None, Some(StopReason::ParameterBound)) if direction == Direction::Decreasing => {
            Ended::ReachedStart
        }
        (None, Some(StopReason::ParameterBound)) => match (delta_max, before, &branch.points[..]) {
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
        (None, Some(StopReason::MaxSteps)) => Ended::StepLimit { steps },
        (None, Some(StopReason::OutputBound { output })) if output == "contact_radius" => {
            Ended::ContactClosed
        }
        (None, Some(StopReason::OutputBound { output })) => Ended::OutputBound(output),
        (None, Some(StopReason::StoppedByObserver)) if let_go => Ended::Detached,
        // The curve sets no events.
        (None, Some(StopReason::StoppedByObserver | StopReason::Event { .. }) | None) => {
            Ended::Stopped
        }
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
