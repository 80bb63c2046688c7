//! Reproduction of the paper's figures against the authors' data: per figure,
//! every curve as CSV (written as it finishes), SVG panels, and rows of the
//! deviation report.

pub mod curves;
pub mod fig3;
pub mod fig5;
pub mod fig8b;
pub mod job;
pub mod limit_curves;
pub mod part;
pub mod pulloff_table;
mod report;
mod table_specs;

use std::path::Path;

use rayon::prelude::*;

pub use report::{write_html, write_report, Row};

use part::{CurveFigure, TableFigure};
use pulloff_table::Reproduced;
use tabor_models::app::Cancel;
use tabor_models::tabor::Dimensionless;

use crate::exit::JobError;

/// Shared by the runs of one reproduction: the progress bar and the stop flag.
pub struct Progress<'a> {
    /// Progress bar (hidden when not on a terminal).
    pub bar: &'a indicatif::ProgressBar,
    /// Cancelled by Ctrl-C: finish the current point, then stop.
    pub stop: &'a Cancel,
}

impl Progress<'_> {
    /// Count one finished point; `false` once a stop was asked for.
    pub fn tick(&self) -> bool {
        self.bar.inc(1);
        !self.stop.is_cancelled()
    }
}

/// Reproduce the pull-off tables of one figure on
/// `jobs` threads, one file per task, results in file order; each file's
/// CSV is written as soon as it is done.
///
/// # Errors
/// [`JobError`] for unreadable reference data or unwritable output.
pub fn pulloff_tables(
    figure: TableFigure,
    dir: &Path,
    jobs: usize,
    progress: &Progress,
) -> Result<Vec<Reproduced>, JobError> {
    let specs = pulloff_table::specs(figure)?;
    progress
        .bar
        .inc_length(specs.iter().map(|s| s.inputs.len() as u64).sum());
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(jobs.max(1))
        .build()
        .map_err(|e| JobError::Input(format!("jobs = {jobs}: {e}")))?;
    let tick = || progress.tick();
    pool.install(|| {
        specs
            .into_par_iter()
            .map(|spec| {
                let done = pulloff_table::reproduce(spec, &tick);
                done.write_csv(dir)?;
                Ok(done)
            })
            .collect()
    })
}

/// The panels of a table figure: `(svg name, title, files in it)`, grouping
/// the files as the paper does (one panel per λ_E in Fig 6a, per 𝓡_f and
/// 𝓡_s in Fig 8a).
///
/// # Errors
/// [`JobError::Output`].
pub fn table_panels(figure: TableFigure, dir: &Path, done: &[Reproduced]) -> Result<(), JobError> {
    let group = |file: &str| -> String {
        let stem = file.trim_end_matches(".csv");
        match figure {
            TableFigure::Fig6a => stem
                .split("_lambdaE_")
                .nth(1)
                .and_then(|s| s.split('_').next())
                .map(|le| format!("lambdaE_{le}"))
                .unwrap_or_default(),
            TableFigure::Fig8a => stem
                .split("_vs_lambda_")
                .nth(1)
                .map(|s| s.split("_T_").next().unwrap_or(s).to_string())
                .unwrap_or_default(),
            TableFigure::Fig4a | TableFigure::Fig7 => String::new(),
        }
    };
    let mut groups: Vec<String> = done.iter().map(|r| group(&r.spec.file)).collect();
    groups.dedup();
    groups.sort();
    groups.dedup();
    let figure = figure.label();
    for g in groups {
        let members: Vec<&Reproduced> = done.iter().filter(|r| group(&r.spec.file) == g).collect();
        let (name, title) = if g.is_empty() {
            (
                format!("fig{figure}.svg"),
                format!("Fig {figure}: pull-off force"),
            )
        } else {
            (
                format!("fig{figure}_{g}.svg"),
                format!(
                    "Fig {figure}: pull-off force, {}",
                    crate::figure::pairs_label(&g)
                ),
            )
        };
        pulloff_table::plot(dir, &name, &title, &members)?;
    }
    Ok(())
}

/// One micro retraction of a force–displacement figure.
struct Run {
    /// Panel `b` or `c`.
    panel: &'static str,
    /// Reference file.
    file: String,
    /// λ_E.
    lambda_e: f64,
    /// λ_T.
    lambda_t: f64,
}

/// The micro runs of `figure`: panel b, then panel c.
fn runs(figure: CurveFigure) -> Vec<Run> {
    let run = |panel, file: String, lambda_e, lambda_t| Run {
        panel,
        file,
        lambda_e,
        lambda_t,
    };
    let inf = f64::INFINITY;
    let (b, c): (Vec<Run>, Vec<Run>) = match figure {
        CurveFigure::Fig4 => (
            [0.001, 0.01, 0.1]
                .map(|le| run("b", format!("fig4b_FH_lambdaE_{le}_Rf_100.csv"), le, inf))
                .into(),
            [1.0, 10.0, 100.0]
                .map(|le| {
                    let file = format!("fig4c_micro_FH_retract_lambdaE_{le}_Rf_100.csv");
                    run("c", file, le, inf)
                })
                .into(),
        ),
        CurveFigure::Fig6 => (
            [0.01, 0.1, 1.0]
                .map(|lt| {
                    let file = format!("fig6b_FH_lambdaE_1000_lambdaT_{lt}_Rf_100.csv");
                    run("b", file, 1000.0, lt)
                })
                .into(),
            [1.0, 10.0, 100.0]
                .map(|lt| {
                    let file =
                        format!("fig6c_micro_FH_retract_lambdaE_1000_lambdaT_{lt}_Rf_100.csv");
                    run("c", file, 1000.0, lt)
                })
                .into(),
        ),
    };
    b.into_iter().chain(c).collect()
}

/// The macro reference file beside the micro run `run` of panel c.
fn macro_file(figure: CurveFigure, run: &Run) -> String {
    match figure {
        CurveFigure::Fig4 => format!("fig4c_macro_FD_lambdaE_{}.csv", run.lambda_e),
        CurveFigure::Fig6 => format!("fig6c_macro_FD_lambdaE_1000_lambdaT_{}.csv", run.lambda_t),
    }
}

/// The macro input of the micro run `run` (𝓡_s = 20, α = 0.2, no pressure):
/// Γ = λ_E²/𝓡_s⁴, 𝒯_pre = λ_E²/(λ_T 𝓡_s²).
fn macro_input(run: &Run) -> tabor_models::jkr::MacroInput {
    let rs: f64 = 20.0;
    let le = run.lambda_e;
    tabor_models::jkr::MacroInput {
        gamma: le * le / rs.powi(4),
        t_pre: if run.lambda_t.is_finite() {
            le * le / (run.lambda_t * rs * rs)
        } else {
            0.0
        },
        pressure: 0.0,
        alpha: 0.2,
        nu: 0.165,
    }
}

/// The force–displacement panels of Fig 4 (b, c) or Fig 6 (b, c): micro
/// retractions in parallel on `jobs` threads, the rigid curve, the macro
/// curves; CSVs, SVGs and report rows.
///
/// # Errors
/// [`JobError`] for unreadable data, a failed branch or unwritable output.
pub fn force_curves(
    figure: CurveFigure,
    dir: &Path,
    jobs: usize,
    progress: &Progress,
) -> Result<Vec<Row>, JobError> {
    let runs = runs(figure);
    progress.bar.inc_length(runs.len() as u64);
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(jobs.max(1))
        .build()
        .map_err(|e| JobError::Input(format!("jobs = {jobs}: {e}")))?;
    // A failed curve becomes a failing row; the others still run.
    let done: Vec<Result<curves::MicroCurve, JobError>> = pool.install(|| {
        runs.par_iter()
            .map(|r| {
                let c = curves::micro_curve(&r.file, &fh_input(r.lambda_e, r.lambda_t));
                progress.tick();
                let c = c?;
                c.write_csv(dir)?;
                Ok(c)
            })
            .collect()
    });
    let label = figure.label();
    let ok: Vec<&curves::MicroCurve> = done.iter().filter_map(|c| c.as_ref().ok()).collect();
    let mut rows: Vec<Row> = done
        .iter()
        .zip(&runs)
        .map(|(c, r)| match c {
            Ok(c) => {
                let siblings: Vec<&curves::MicroCurve> =
                    ok.iter().copied().filter(|s| c.same_run(s)).collect();
                c.row(&format!("{label}b/c"), &siblings)
            }
            Err(e) => failed_row(&format!("{label}{}", r.panel), &r.file, e),
        })
        .collect();
    let done: Vec<Option<curves::MicroCurve>> = done.into_iter().map(Result::ok).collect();
    rows.push(panel_b(label, dir, &done, &runs)?);
    rows.extend(panel_c(figure, dir, &done, &runs)?);
    Ok(rows)
}

/// Panel b: F against H with the rigid curve; the rigid curve's row.
fn panel_b(
    label: &str,
    dir: &Path,
    done: &[Option<curves::MicroCurve>],
    runs: &[Run],
) -> Result<Row, JobError> {
    let (rigid_row, rigid) = limit_curves::rigid_curve(
        &format!("{label}b"),
        &format!("fig{label}b_rigid_bradley_Rf_100.csv"),
    )?;
    let mut series: Vec<_> = done
        .iter()
        .zip(runs)
        .filter(|(_, r)| r.panel == "b")
        .enumerate()
        .filter_map(|(k, (c, _))| Some(c.as_ref()?.series(k, 1.0)))
        .flatten()
        .collect();
    series.push(rigid);
    curves::panel(
        dir,
        &format!("fig{label}b.svg"),
        &format!("Fig {label}b: force-displacement, towards the Bradley limit"),
        "H = Δ − 1",
        &series,
    )?;
    Ok(rigid_row)
}

/// Panel c: micro against H/λ beside the macro curves against Δ̄; the
/// macro curves' rows.
fn panel_c(
    figure: CurveFigure,
    dir: &Path,
    done: &[Option<curves::MicroCurve>],
    runs: &[Run],
) -> Result<Vec<Row>, JobError> {
    let label = figure.label();
    let (mut rows, mut series) = (Vec::new(), Vec::new());
    let panel_runs = done.iter().zip(runs).filter(|(_, r)| r.panel == "c");
    for (k, (c, r)) in panel_runs.enumerate() {
        if let Some(c) = c {
            series.extend(c.series(k, 1.0 / fh_input(r.lambda_e, r.lambda_t).lambda()));
        }
        let file = macro_file(figure, r);
        match limit_curves::macro_curve(&format!("{label}c"), &file, macro_input(r), k) {
            Ok((row, s)) => {
                rows.push(row);
                series.extend(s);
            }
            Err(e) => rows.push(failed_row(&format!("{label}c"), &file, &e)),
        }
    }
    curves::panel(
        dir,
        &format!("fig{label}c.svg"),
        &format!("Fig {label}c: micro (against H/λ) and macro (against Δ̄)"),
        "H/λ (micro), Δ̄ (macro)",
        &series,
    )?;
    Ok(rows)
}

/// The row of a curve that could not be computed.
fn failed_row(figure: &str, file: &str, e: &JobError) -> Row {
    Row {
        figure: figure.into(),
        item: format!("{file} (FAILED: {e})"),
        ours: f64::NAN,
        theirs: f64::NAN,
        deviation: f64::NAN,
        tolerance: "-".into(),
        pass: false,
    }
}

/// λ_E and λ_T at 𝓡_f = 100 without pressure (the F–H runs).
pub fn fh_input(lambda_e: f64, lambda_t: f64) -> Dimensionless {
    Dimensionless {
        lambda_e,
        lambda_t,
        lambda_p: f64::INFINITY,
        rf_bar: 100.0,
        nu: 0.165,
    }
}
