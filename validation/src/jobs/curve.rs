//! `tabor curve` and the built-in example's branch: the curve of
//! [`app::curve`] as CSV and SVG, and why it ended.

use std::path::Path;

use tabor_models::app::{self, CurvePoint, Input};

use crate::exit::JobError;
use crate::interrupt;
use crate::plot::{line_plot, Axes, Mark, Series, Style};

/// `tabor curve`: the curve to `out` (checked writable before the solve)
/// and the summary (`wrote c.csv (57 points, ended: reached H = 0)`), or
/// one JSON object with `ended` and `h_last`.
///
/// # Errors
/// [`JobError`] as [`app::curve`]; a curve short of what was asked
/// ([`app::Curve::failure`]: a failed continuation, or the step limit short
/// of a given `h_max`) is a [`JobError::Solver`] saying how far it got,
/// after the CSV of what was computed is written.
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
            "structure": input.structure.name(),
            "D_bar": input.structure.d_bar(),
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
    match curve.failure("--h-max") {
        Some(why) => Err(JobError::Solver(format!(
            "{}; {} keeps the {} points computed",
            why,
            out.display(),
            curve.points.len()
        ))),
        None => Ok(()),
    }
}

/// Write a curve as CSV (`H,F,stable`), replacing `path` only once complete.
///
/// # Errors
/// [`JobError::Input`] for an unwritable path, [`JobError::Output`] for a failed write.
pub fn write_csv(path: &Path, points: &[CurvePoint]) -> Result<(), JobError> {
    crate::output::write_csv(path, points)
}

/// The units a curve is drawn in: the paper's dimensionless H and
/// F/(πγR_s), or, for SI input, the displacement δ in nm and the force in nN.
#[derive(Clone, Copy, Debug)]
pub enum Units {
    /// H = Δ − 1 − W_c and F/(πγR_s).
    Dimensionless,
    /// δ = (H + offset) z0 in nm and F πγR_s in nN.
    Si {
        /// z0, m.
        z0: f64,
        /// Δ − H = 1 + W_c.
        offset: f64,
        /// πγR_s, N.
        force: f64,
    },
}

impl Units {
    /// The units of `input` at pull-off `report` (SI when the input is).
    pub fn of(input: &Input, report: &app::PullOffReport) -> Self {
        match input.si {
            Some(si) => Self::Si {
                z0: si.z0,
                offset: report.delta_c - report.h_c,
                force: std::f64::consts::PI * si.gamma * si.rs,
            },
            None => Self::Dimensionless,
        }
    }

    /// `(H, F)` in these units.
    fn point(self, h: f64, f: f64) -> (f64, f64) {
        match self {
            Self::Dimensionless => (h, f),
            Self::Si { z0, offset, force } => ((h + offset) * z0 / 1e-9, f * force / 1e-9),
        }
    }

    /// The axis labels.
    fn labels(self) -> (&'static str, &'static str) {
        match self {
            Self::Dimensionless => ("H = Δ − 1 − W_c (dimensionless)", "F / (πγR_s)"),
            Self::Si { .. } => ("sphere displacement δ (nm)", "force F (nN)"),
        }
    }
}

/// Write a curve as SVG: stable parts and unstable parts as separate
/// series, the pull-off point `(H_c, F_c)` marked and labelled, and in
/// dimensionless units the Bradley (2) and JKR-type (1) limits dashed.
///
/// # Errors
/// [`JobError::Output`].
pub fn write_svg(
    path: &Path,
    title: &str,
    units: Units,
    pull_off: (f64, f64),
    points: &[CurvePoint],
) -> Result<(), JobError> {
    // Runs of equal stability, so that no line joins the two stable branches.
    let mut runs: Vec<(bool, Vec<(f64, f64)>)> = Vec::new();
    for p in points {
        let at = units.point(p.h, p.f);
        match runs.last_mut() {
            Some((stable, run)) if *stable == p.stable => run.push(at),
            _ => runs.push((p.stable, vec![at])),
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
            label: "unstable (jump-out to jump-in)".into(),
            segments: unstable,
            style: Style::Dashed,
            color: 1,
        });
    }
    let at = units.point(pull_off.0, pull_off.1);
    let label = match units {
        Units::Dimensionless => format!("pull-off F_c = {:.4}", at.1),
        Units::Si { .. } => format!("pull-off {:.1} nN at δ = {:.1} nm", at.1, at.0),
    };
    let marks = [Mark { at, label }];
    let (x_label, y_label) = units.labels();
    let levels: &[(f64, &str)] = match units {
        Units::Dimensionless => &[(2.0, "Bradley limit 2"), (1.0, "JKR-type limit 1")],
        Units::Si { .. } => &[],
    };
    line_plot(
        path,
        &Axes {
            title,
            x_label,
            y_label,
            marks: &marks,
            ..Default::default()
        },
        &series,
        levels,
    )
    .map_err(JobError::Output)
}
