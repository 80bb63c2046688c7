//! The pull-off force tables of Figs 4a, 6a, 7 and 8a: one warm-started
//! sweep per reference file (see [`table_specs`](super::table_specs) for
//! the files and tolerances), compared point by point.
//!
//! Points the authors mark invalid (`valid = 0`) or store as NaN (failed
//! Newton runs) are computed but not compared, and so are points outside
//! what their grid can resolve (counted in the report):
//! * where the contact-line layer, of width ~1/√λ (in a_*), is narrower
//!   than their spacing dR, i.e. λ > 1/dR²: their 𝓡_f = 500, dR = 0.1 runs
//!   of Fig 6a drift 1e-2 off ours beyond λ = 100 and then fail (NaN);
//! * where our contact radius at pull-off exceeds 𝓡_f/2: their values
//!   degrade just before their runs fail (Fig 4a, 𝓡_f = 20, λ_E = 79: 1.3e-3
//!   below ours, then garbage; Fig 6a, 𝓡_f = 20, λ_T = 251: 3e-3, then NaN),
//!   while ours are unchanged to 1e-6 at half our spacing.
//!
//! Points where our model reports that it does not apply (the contact line
//! reaching the clamp, or, on a small pressurized membrane, the force
//! already falling from the pressed-in start, so that the maximum lies
//! deeper; the authors' "first decrease" then returns their first step) are
//! counted in the report instead of compared.

use std::path::Path;

use tabor_framework::prelude::Scheme;
use tabor_models::error::ModelError;
use tabor_models::micro::{sweep, SweepPoint, DEFAULT_SPACING};
use tabor_models::traction::Lj39;

pub use super::table_specs::{specs, Spec, FIG8_TOL};

use super::report::Row;
use crate::exit::JobError;
use crate::plot::{line_plot, Axes, Series, Style};

/// A reproduced file: our pull-off per point (`None` where it failed).
#[derive(Clone, Debug)]
pub struct Reproduced {
    /// What was asked.
    pub spec: Spec,
    /// Ours, point by point.
    pub ours: Vec<Option<SweepPoint>>,
    /// First failure message, if any.
    pub failure: Option<String>,
    /// Points outside the model's range: the contact line at the clamp, or
    /// the force maximum deeper than the pressed-in start.
    pub beyond_model: usize,
}

/// Run one spec: a warm-started sweep, restarted after a failed point
/// (which is kept as `None`). `on_point` is called per finished point and
/// may return `false` to stop.
pub fn reproduce(spec: Spec, on_point: &(dyn Fn() -> bool + Sync)) -> Reproduced {
    let mut ours: Vec<Option<SweepPoint>> = Vec::with_capacity(spec.inputs.len());
    let mut failure = None;
    let mut beyond_model = 0;
    let mut stopped = false;
    while ours.len() < spec.inputs.len() && !stopped {
        let from = ours.len();
        let result = sweep(
            &Lj39,
            &spec.inputs[from..],
            DEFAULT_SPACING,
            Scheme::Collocation,
            |p| {
                ours.push(Some(p.clone()));
                stopped = !on_point();
                !stopped
            },
        );
        match result {
            Ok(_) => continue,
            Err(ModelError::ContactAtEdge { .. } | ModelError::PeakBeforeStart { .. }) => {
                beyond_model += 1
            }
            Err(e) => {
                failure.get_or_insert_with(|| {
                    format!("{} = {}: {e}", spec.x_name, spec.x[ours.len()])
                });
            }
        }
        ours.push(None);
        stopped = !on_point();
    }
    Reproduced {
        spec,
        ours,
        failure,
        beyond_model,
    }
}

impl Reproduced {
    /// Whether their grid resolves point `p` (see the module docs).
    fn resolved(&self, p: &SweepPoint) -> bool {
        let contact = p.pull_off.solution.parameter("contact").unwrap_or(0.0);
        p.lambda <= self.spec.grid.powi(-2) && contact <= 0.5 * self.spec.rf_bar
    }

    /// Largest relative deviation over the compared points, how many were
    /// compared and how many their grid does not resolve.
    pub fn deviation(&self) -> (f64, usize, usize) {
        let mut worst: f64 = 0.0;
        let (mut compared, mut unresolved) = (0, 0);
        for (p, &theirs) in self.ours.iter().zip(&self.spec.theirs) {
            if let (Some(p), true) = (p, theirs.is_finite()) {
                if !self.resolved(p) {
                    unresolved += 1;
                    continue;
                }
                worst = worst.max((p.pull_off.f_c - theirs).abs() / theirs.abs());
                compared += 1;
            }
        }
        (worst, compared, unresolved)
    }

    /// The report row: largest deviation; fails on a failed or missing point.
    pub fn row(&self) -> Row {
        let (worst, compared, unresolved) = self.deviation();
        let complete = self.ours.len() == self.spec.inputs.len() && self.failure.is_none();
        let peak = |v: &mut dyn Iterator<Item = f64>| v.fold(f64::NAN, f64::max);
        let item = match &self.failure {
            Some(why) => format!("{} (FAILED: {why})", self.spec.file),
            None if !complete => format!("{} (stopped)", self.spec.file),
            None => format!(
                "{}: F_c at {compared} points ({unresolved} beyond their grid, {} beyond the model's range)",
                self.spec.file, self.beyond_model
            ),
        };
        Row {
            figure: self.spec.figure.label().into(),
            item,
            ours: peak(&mut self.ours.iter().flatten().map(|p| p.pull_off.f_c)),
            theirs: peak(&mut self.spec.theirs.iter().copied().filter(|v| v.is_finite())),
            deviation: worst,
            tolerance: format!("{:.0e} relative", self.spec.tolerance),
            pass: complete && compared > 0 && worst <= self.spec.tolerance,
        }
    }

    /// Write `x, lambda, F_c, F_c_error, H_c, F_c_authors` as CSV in `dir`.
    ///
    /// # Errors
    /// [`JobError`] for an unwritable file.
    pub fn write_csv(&self, dir: &Path) -> Result<(), JobError> {
        let path = dir.join(self.spec.file.replacen("_Fc_", "_tabor_Fc_", 1));
        let rows = self.ours.iter().enumerate().map(|(k, p)| {
            let nan = f64::NAN;
            let (lambda, f_c, f_c_error, h_c) = match p {
                Some(p) => (
                    p.lambda,
                    p.pull_off.f_c,
                    p.pull_off.f_c_error,
                    p.pull_off.h_c,
                ),
                None => (self.spec.inputs[k].lambda(), nan, nan, nan),
            };
            TableRow {
                x_name: self.spec.x_name,
                x: self.spec.x[k],
                lambda,
                f_c,
                f_c_error,
                h_c,
                f_c_authors: self.spec.theirs[k],
            }
        });
        crate::output::write_csv(&path, rows)
    }
}

/// One CSV row of a reproduced table: `<x>,lambda,F_c,F_c_error,H_c,F_c_authors`.
struct TableRow {
    /// Name of the first column.
    x_name: &'static str,
    x: f64,
    lambda: f64,
    f_c: f64,
    f_c_error: f64,
    h_c: f64,
    f_c_authors: f64,
}

impl serde::Serialize for TableRow {
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        use serde::ser::SerializeStruct;
        let mut row = serializer.serialize_struct("TableRow", 6)?;
        row.serialize_field(self.x_name, &self.x)?;
        row.serialize_field("lambda", &self.lambda)?;
        row.serialize_field("F_c", &self.f_c)?;
        row.serialize_field("F_c_error", &self.f_c_error)?;
        row.serialize_field("H_c", &self.h_c)?;
        row.serialize_field("F_c_authors", &self.f_c_authors)?;
        row.end()
    }
}

/// One SVG of F_c against the x quantity (log axis) for `done`, our lines
/// over the authors' markers, with the Bradley and JKR-type limits.
///
/// # Errors
/// [`JobError::Output`].
pub fn plot(dir: &Path, name: &str, title: &str, done: &[&Reproduced]) -> Result<(), JobError> {
    let mut series = Vec::new();
    let files: Vec<&str> = done.iter().map(|r| r.spec.file.as_str()).collect();
    let labels = crate::figure::distinguishing_labels(&files);
    for (color, (r, label)) in done.iter().zip(labels).enumerate() {
        series.push(Series {
            label,
            segments: vec![r
                .ours
                .iter()
                .zip(&r.spec.x)
                .filter_map(|(p, &x)| Some((x, p.as_ref()?.pull_off.f_c)))
                .collect()],
            style: Style::Line,
            color,
        });
        series.push(Series {
            label: "authors".into(),
            segments: vec![r
                .spec
                .x
                .iter()
                .zip(&r.spec.theirs)
                .filter(|(_, f)| f.is_finite())
                .map(|(&x, &f)| (x, f))
                .collect()],
            style: Style::Markers,
            color,
        });
    }
    let x_name = crate::figure::symbol(done.first().map(|r| r.spec.x_name).unwrap_or("lambda"));
    line_plot(
        &dir.join(name),
        &Axes {
            title,
            x_label: &x_name,
            y_label: "F_c / (πγR_s)",
            x_log: true,
            ..Default::default()
        },
        &series,
        &[(2.0, "Bradley limit 2"), (1.0, "JKR-type limit 1")],
    )
    .map_err(JobError::Output)
}
