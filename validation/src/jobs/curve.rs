//! `tabor curve` and the built-in example's branch: the curve of
//! [`app::curve`] as CSV and SVG, and why it ended.

use std::path::Path;

use tabor_models::app::{self, CurvePoint, Ended, Input};
use tabor_models::error::readable;

use crate::exit::JobError;
use crate::interrupt;
use crate::plot::{line_plot, Axes, Series, Style};

/// `tabor curve`: the curve to `out` (checked writable before the solve)
/// and the summary (`wrote c.csv (57 points, ended: reached H = 0)`), or
/// one JSON object with `ended` and `h_last`.
///
/// # Errors
/// [`JobError`] as [`app::curve`]; a step limit short of a given `h_max` is a
/// [`JobError::Solver`] saying how far it got, after the CSV of what was
/// computed is written.
pub fn run(input: &Input, h_max: Option<f64>, out: &Path, json: bool) -> Result<(), JobError> {
    if let Some(h) = h_max {
        app::check_h_max(h).map_err(|e| JobError::from(e).named(crate::naming::Naming::Cli))?;
    }
    crate::output::check_writable(out, Some("--out"))?;
    let curve = app::curve(input, h_max, interrupt::token(), &mut |_| ())?;
    write_csv(out, &curve.points)?;
    if json {
        let value = serde_json::json!({
            "out": out.display().to_string(),
            "points": curve.points.len(),
            "steps": curve.steps,
            "ended": curve.ended.label(),
            "h_last": curve.h_last(),
            "law": input.law,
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
pub fn write_csv(path: &Path, points: &[CurvePoint]) -> Result<(), JobError> {
    crate::output::write_csv(path, points)
}

/// Write a curve as SVG: stable parts and unstable parts as separate series,
/// with the Bradley (2) and JKR-type (1) limits as dashed lines.
///
/// # Errors
/// [`JobError::Output`].
pub fn write_svg(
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
