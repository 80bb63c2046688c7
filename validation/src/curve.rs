//! `tabor curve`: the retraction branch F(H), landed exactly on `--h-max`
//! when that bound is what ended it, and the reason it ended.
//!
//! The continuation stops at the first point past its parameter bound, one
//! step beyond `H = h_max`. That point is dropped and replaced by a plain
//! solve at exactly `Δ = h_max + 1 + W_c`, warm-started from the solution of
//! the last point before the bound, with that point's stability. When the
//! two points bracketing the bound differ in stability a fold lies between
//! them and the warm start could land on either branch: the curve is then
//! left as computed and [`Ended::FoldAtHMax`] says so.

use std::path::Path;

use tabor_framework::continuation::{Direction, StopReason};
use tabor_framework::observe::OnPoint;
use tabor_framework::prelude::*;
use tabor_models::error::ModelError;
use tabor_models::micro::DEFAULT_SPACING;

use crate::input::readable;
use crate::plot::{line_plot, Axes, Series, Style};
use crate::run::{Input, JobError};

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
    #[serde(serialize_with = "crate::run::as_digit")]
    pub stable: bool,
}

/// Why a curve ended.
#[derive(Clone, Debug, PartialEq)]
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
#[derive(Clone, Debug)]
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

/// The whole retraction branch F(H), through jump-out and jump-in, up to
/// `h_max` (default: past the pull-off, see `MicroProblem::retraction`),
/// landed on `h_max` as the module describes.
///
/// # Errors
/// [`JobError`] for bad input, a failed continuation or landing solve.
pub fn curve(input: &Input, h_max: Option<f64>) -> Result<Curve, JobError> {
    let problem = input.problem()?.for_whole_branch(DEFAULT_SPACING)?;
    let w_c = problem.bulge_height();
    let delta_max = h_max.map(|h| h + 1.0 + w_c);
    // The solutions of the last two accepted points.
    let (mut before, mut last): (Option<Solution>, Option<Solution>) = (None, None);
    let mut keep = OnPoint(|_: &BranchPoint, s: &Solution| {
        before = last.replace(s.clone());
        Flow::Continue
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
        Some(StopReason::StoppedByObserver) | None => Ended::Stopped,
    };
    Ok(Curve {
        points,
        ended,
        steps,
        h_max,
    })
}

/// `tabor curve`: the curve to `out` (checked writable before the solve)
/// and the summary (`wrote c.csv (57 points, ended: reached H = 0)`), or
/// one JSON object with `ended` and `h_last`.
///
/// # Errors
/// [`JobError`] as [`curve`]; a step limit short of a given `h_max` is a
/// [`JobError::Solver`] saying how far it got, after the CSV of what was
/// computed is written.
pub fn curve_job(
    input: &Input,
    h_max: Option<f64>,
    out: &Path,
    json: bool,
) -> Result<(), JobError> {
    crate::output::check_writable(out, Some("--out"))?;
    let curve = curve(input, h_max)?;
    write_curve_csv(out, &curve.points)?;
    if json {
        let value = serde_json::json!({
            "out": out.display().to_string(),
            "points": curve.points.len(),
            "steps": curve.steps,
            "ended": curve.ended.label(),
            "h_last": curve.h_last(),
        });
        println!("{value}");
    } else {
        println!(
            "wrote {} ({} points, ended: {})",
            out.display(),
            curve.points.len(),
            curve.describe()
        );
    }
    match (&curve.ended, h_max) {
        (Ended::StepLimit { steps }, Some(h)) => Err(JobError::Solver(format!(
            "the branch reached only H = {} in {steps} steps (its step limit), short of --h-max = {}; {} keeps the {} points computed",
            readable(curve.h_last()),
            readable(h),
            out.display(),
            curve.points.len()
        ))),
        _ => Ok(()),
    }
}

/// Write a curve as CSV (`H,F,stable`), replacing `path` only once complete.
///
/// # Errors
/// [`JobError::Input`] for an unwritable path, [`JobError::Output`] for a failed write.
pub fn write_curve_csv(path: &Path, points: &[CurvePoint]) -> Result<(), JobError> {
    crate::output::write_csv(path, points)
}

/// Write a curve as SVG: stable parts and unstable parts as separate series,
/// with the Bradley (2) and JKR-type (1) limits as dashed lines.
///
/// # Errors
/// [`JobError::Output`].
pub fn write_curve_svg(
    path: &Path,
    title: &str,
    x_label: &str,
    x_scale: f64,
    points: &[CurvePoint],
) -> Result<(), JobError> {
    // Runs of equal stability, so that no line joins the two stable branches.
    let mut runs: Vec<(bool, Vec<(f64, f64)>)> = Vec::new();
    for p in points {
        match runs.last_mut() {
            Some((stable, run)) if *stable == p.stable => run.push((p.h * x_scale, p.f)),
            _ => runs.push((p.stable, vec![(p.h * x_scale, p.f)])),
        }
    }
    let pick = |want: bool| -> Vec<Vec<(f64, f64)>> {
        runs.iter()
            .filter(|(s, _)| *s == want)
            .map(|(_, r)| r.clone())
            .collect()
    };
    let mut series = vec![Series {
        label: "stable".into(),
        segments: pick(true),
        style: Style::Line,
        color: 0,
    }];
    let unstable = pick(false);
    if !unstable.is_empty() {
        series.push(Series {
            label: "unstable (between jump-out and jump-in)".into(),
            segments: unstable,
            style: Style::Dashed,
            color: 1,
        });
    }
    line_plot(
        path,
        &Axes {
            title,
            x_label,
            y_label: "F / (pi gamma R_s)",
            x_log: false,
        },
        &series,
        &[(2.0, "Bradley limit 2"), (1.0, "JKR-type limit 1")],
    )
    .map_err(JobError::Output)
}
