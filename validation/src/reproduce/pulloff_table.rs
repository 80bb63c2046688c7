//! The pull-off force tables of Figs 4a, 6a, 7 and 8a: one warm-started
//! sweep per reference file, compared point by point.
//!
//! Tolerances (relative, on F_c), from the authors' grids
//! (`reference/METHOD_NOTES.md` §3, §8–9):
//! * 5e-4 for their uniform n = 6000 runs (Fig 4a, 𝓡_f = 20 and 100), whose
//!   values sit up to 2e-4 above converged ones;
//! * 3e-3 for Fig 4a at 𝓡_f = 500 (dR = 0.05: 1.30364 against the converged
//!   1.30090 at λ_E = 1, 2.1e-3);
//! * 1e-2 for their dR = 0.1 runs (𝓡_f = 500 in Figs 6a and 7), "about
//!   0.5 % off" with a contact radius of ~10 nodes;
//! * 2e-3 (the default 0.2 %) everywhere else (n = 5000 with the
//!   first-order closure of Fig 7), plus, in Fig 8a, the sampling loss of
//!   their H step of 0.02 at the sharp Bradley-side peaks: 2.8e-3 (see
//!   [`FIG8_TOL`]).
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
use tabor_models::tabor::Dimensionless;
use tabor_models::traction::Lj39;

use super::part::TableFigure;
use super::report::Row;
use crate::exit::JobError;
use crate::plot::{line_plot, Axes, Series, Style};
use crate::reference::{reference_dir, Table};

/// Fig 8a tolerance: 0.2 % plus the sampling loss of their H step of 0.02
/// at the sharpest (Bradley) peak, |F''| ΔH²/8 = 32 · 0.02²/8 = 1.6e-3 of
/// F ≈ 2, i.e. 8e-4 relative (F'' = −2 t′(1) = −32 for the rigid membrane).
pub const FIG8_TOL: f64 = 2.8e-3;

/// Poisson ratio of every authors' run (graphene).
const NU: f64 = 0.165;

/// One reference file to reproduce.
#[derive(Clone, Debug)]
pub struct Spec {
    /// The figure.
    pub figure: TableFigure,
    /// Reference file name.
    pub file: String,
    /// Name of the plotted x quantity.
    pub x_name: &'static str,
    /// The plotted x of each point.
    pub x: Vec<f64>,
    /// Inputs of each point.
    pub inputs: Vec<Dimensionless>,
    /// Their F_c (NaN where not to be compared).
    pub theirs: Vec<f64>,
    /// Relative tolerance on F_c.
    pub tolerance: f64,
    /// Membrane radius 𝓡_f.
    pub rf_bar: f64,
    /// The authors' grid spacing dR (METHOD_NOTES §3).
    pub grid: f64,
}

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

/// The value after `_key_` in a file name, e.g. `Rf` in `..._Rf_100_...`.
fn name_value(file: &str, key: &str) -> Result<f64, JobError> {
    let stem = file.trim_end_matches(".csv");
    let parts: Vec<&str> = stem.split('_').collect();
    parts
        .windows(2)
        .find(|w| w[0] == key)
        .and_then(|w| w[1].parse().ok())
        .ok_or_else(|| JobError::Input(format!("{file}: no `{key}` value in the name")))
}

/// Reference files whose names start with `prefix`, sorted.
fn files(prefix: &str) -> Result<Vec<String>, JobError> {
    let dir = reference_dir();
    let mut names: Vec<String> = std::fs::read_dir(&dir)
        .map_err(|e| JobError::Input(format!("{}: {e}", dir.display())))?
        .filter_map(|e| e.ok()?.file_name().into_string().ok())
        .filter(|n| n.starts_with(prefix) && n.ends_with(".csv"))
        .collect();
    names.sort();
    Ok(names)
}

fn input(lambda_e: f64, lambda_t: f64, lambda_p: f64, rf_bar: f64) -> Dimensionless {
    Dimensionless {
        lambda_e,
        lambda_t,
        lambda_p,
        rf_bar,
        nu: NU,
    }
}

fn read(file: &str) -> Result<Table, JobError> {
    Table::read(file).map_err(JobError::Input)
}

fn column(table: &Table, file: &str, name: &str) -> Result<Vec<f64>, JobError> {
    table
        .column(name)
        .map_err(|e| JobError::Input(format!("{file}: {e}")))
}

/// What a reference file of `figure` gives: the plotted x (and its name),
/// the inputs of its points, and which are valid (1) for comparison.
type Columns = (&'static str, Vec<f64>, Vec<Dimensionless>, Vec<f64>);

/// The columns of `file` (a table of `figure`, membrane radius `rf`).
fn columns(figure: TableFigure, file: &str, table: &Table, rf: f64) -> Result<Columns, JobError> {
    let inf = f64::INFINITY;
    let col = |name: &str| column(table, file, name);
    Ok(match figure {
        TableFigure::Fig4a => {
            let le = col("lambda_E")?;
            let inputs = le.iter().map(|&l| input(l, inf, inf, rf)).collect();
            ("lambda_E", le, inputs, col("valid")?)
        }
        // One sub-parameter varied, λ_E from the file name.
        TableFigure::Fig6a => {
            let le = name_value(file, "lambdaE")?;
            let x = col("lambda_T")?;
            let inputs = x.iter().map(|&v| input(le, v, inf, rf)).collect();
            let n = x.len();
            ("lambda_T", x, inputs, vec![1.0; n])
        }
        TableFigure::Fig7 => {
            let le = name_value(file, "lambdaE")?;
            let x = col("lambda_p")?;
            let inputs = x.iter().map(|&v| input(le, inf, v, rf)).collect();
            let n = x.len();
            ("lambda_p", x, inputs, vec![1.0; n])
        }
        TableFigure::Fig8a => {
            let (le, lt, lp) = (col("lambda_E")?, col("lambda_T")?, col("lambda_p")?);
            let inputs = (0..le.len())
                .map(|k| input(le[k], lt[k], lp[k], rf))
                .collect();
            let n = le.len();
            ("lambda", col("lambda")?, inputs, vec![1.0; n])
        }
    })
}

/// The relative tolerance on F_c of a file of `figure` at 𝓡_f = `rf`
/// (see the module docs).
fn tolerance(figure: TableFigure, rf: f64) -> f64 {
    match (figure, rf >= 500.0) {
        (TableFigure::Fig4a, false) => 5e-4,
        (TableFigure::Fig4a, true) => 3e-3,
        (TableFigure::Fig6a | TableFigure::Fig7, false) => 2e-3,
        (TableFigure::Fig6a | TableFigure::Fig7, true) => 1e-2,
        (TableFigure::Fig8a, _) => FIG8_TOL,
    }
}

/// The authors' number of grid intervals n (METHOD_NOTES §3): 6000
/// (𝓡_f = 20, 100) and 10000 (500) in Fig 4a, the script's 14000 in Fig 6a
/// except 5000 at 𝓡_f = 500, 5000 in Figs 7, 8.
fn intervals(figure: TableFigure, rf: f64) -> f64 {
    match (figure, rf >= 500.0) {
        (TableFigure::Fig4a, false) => 6000.0,
        (TableFigure::Fig4a, true) => 10000.0,
        (TableFigure::Fig6a, false) => 14000.0,
        _ => 5000.0,
    }
}

/// The specs of one figure.
///
/// # Errors
/// [`JobError::Input`] for unreadable or unexpected reference files.
pub fn specs(figure: TableFigure) -> Result<Vec<Spec>, JobError> {
    files(figure.prefix())?
        .into_iter()
        .map(|file| {
            let table = read(&file)?;
            let rf = name_value(&file, "Rf")?;
            let theirs = column(&table, &file, "F_c")?;
            let (x_name, x, inputs, valid) = columns(figure, &file, &table, rf)?;
            let theirs = theirs
                .iter()
                .zip(&valid)
                .map(|(&f, &v)| if v == 1.0 { f } else { f64::NAN })
                .collect();
            Ok(Spec {
                figure,
                file,
                x_name,
                x,
                inputs,
                theirs,
                tolerance: tolerance(figure, rf),
                rf_bar: rf,
                grid: rf / intervals(figure, rf),
            })
        })
        .collect()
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
    for (color, r) in done.iter().enumerate() {
        let label = r
            .spec
            .file
            .trim_end_matches(".csv")
            .split("_vs_")
            .nth(1)
            .unwrap_or(&r.spec.file)
            .to_string();
        series.push(Series {
            label: format!("tabor {label}"),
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
    let x_name = done.first().map(|r| r.spec.x_name).unwrap_or("lambda");
    line_plot(
        &dir.join(name),
        &Axes {
            title,
            x_label: x_name,
            y_label: "F_c / (pi gamma R_s)",
            x_log: true,
        },
        &series,
        &[(2.0, "Bradley limit 2"), (1.0, "JKR-type limit 1")],
    )
    .map_err(JobError::Output)
}
