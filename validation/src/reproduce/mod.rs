//! Reproduction of the paper's figures against the authors' data: per figure,
//! every curve as CSV (written as it finishes), SVG panels, and rows of the
//! deviation report.

pub mod curves;
pub mod fig3;
pub mod fig5;
pub mod fig8b;
pub mod job;
pub mod pulloff_table;
mod report;

use std::path::Path;
use std::sync::atomic::{AtomicBool, Ordering};

use rayon::prelude::*;

pub use report::{write_report, Row};

use tabor_models::tabor::Dimensionless;

use crate::run::JobError;
use pulloff_table::Reproduced;

/// Shared by the runs of one reproduction: the progress bar and the stop flag.
pub struct Progress<'a> {
    /// Progress bar (hidden when not on a terminal).
    pub bar: &'a indicatif::ProgressBar,
    /// Set by Ctrl-C: finish the current point, then stop.
    pub stop: &'a AtomicBool,
}

impl Progress<'_> {
    /// Count one finished point; `false` once a stop was asked for.
    pub fn tick(&self) -> bool {
        self.bar.inc(1);
        !self.stop.load(Ordering::SeqCst)
    }
}

/// Reproduce the pull-off tables of one figure (`4a`, `6a`, `7`, `8a`) on
/// `jobs` threads, one file per task, results in file order; each file's
/// CSV is written as soon as it is done.
///
/// # Errors
/// [`JobError`] for unreadable reference data or unwritable output.
pub fn pulloff_tables(
    figure: &'static str,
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
pub fn table_panels(figure: &str, dir: &Path, done: &[Reproduced]) -> Result<(), JobError> {
    let group = |file: &str| -> String {
        let stem = file.trim_end_matches(".csv");
        match figure {
            "6a" => stem
                .split("_lambdaE_")
                .nth(1)
                .and_then(|s| s.split('_').next())
                .map(|le| format!("lambdaE_{le}"))
                .unwrap_or_default(),
            "8a" => stem
                .split("_vs_lambda_")
                .nth(1)
                .map(|s| s.split("_T_").next().unwrap_or(s).to_string())
                .unwrap_or_default(),
            _ => String::new(),
        }
    };
    let mut groups: Vec<String> = done.iter().map(|r| group(&r.spec.file)).collect();
    groups.dedup();
    groups.sort();
    groups.dedup();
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
                format!("Fig {figure}: pull-off force, {}", g.replace('_', " ")),
            )
        };
        pulloff_table::plot(dir, &name, &title, &members)?;
    }
    Ok(())
}

/// The force–displacement panels of Fig 4 (b, c) or Fig 6 (b, c): micro
/// retractions in parallel on `jobs` threads, the rigid curve, the macro
/// curves; CSVs, SVGs and report rows.
///
/// # Errors
/// [`JobError`] for unreadable data, a failed branch or unwritable output.
pub fn force_curves(
    figure: &str,
    dir: &Path,
    jobs: usize,
    progress: &Progress,
) -> Result<Vec<Row>, JobError> {
    use curves::{macro_curve, micro_curve, panel, rigid_curve};
    use tabor_models::jkr::MacroInput;
    let inf = f64::INFINITY;
    let rs: f64 = 20.0;
    // (panel, reference file, λ_E, λ_T) of each micro run.
    let runs: Vec<(&str, String, f64, f64)> = if figure == "4" {
        let b = [0.001, 0.01, 0.1]
            .map(|le| ("b", format!("fig4b_FH_lambdaE_{le}_Rf_100.csv"), le, inf));
        let c = [1.0, 10.0, 100.0].map(|le| {
            (
                "c",
                format!("fig4c_micro_FH_retract_lambdaE_{le}_Rf_100.csv"),
                le,
                inf,
            )
        });
        b.into_iter().chain(c).collect()
    } else {
        let b = [0.01, 0.1, 1.0].map(|lt| {
            (
                "b",
                format!("fig6b_FH_lambdaE_1000_lambdaT_{lt}_Rf_100.csv"),
                1000.0,
                lt,
            )
        });
        let c = [1.0, 10.0, 100.0].map(|lt| {
            let file = format!("fig6c_micro_FH_retract_lambdaE_1000_lambdaT_{lt}_Rf_100.csv");
            ("c", file, 1000.0, lt)
        });
        b.into_iter().chain(c).collect()
    };
    progress.bar.inc_length(runs.len() as u64);
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(jobs.max(1))
        .build()
        .map_err(|e| JobError::Input(format!("jobs = {jobs}: {e}")))?;
    // A failed curve becomes a failing row; the others still run.
    let done: Vec<Result<curves::MicroCurve, JobError>> = pool.install(|| {
        runs.par_iter()
            .map(|(_, file, le, lt)| {
                let c = micro_curve(file, &fh_input(*le, *lt));
                progress.tick();
                let c = c?;
                c.write_csv(dir)?;
                Ok(c)
            })
            .collect()
    });
    let ok: Vec<&curves::MicroCurve> = done.iter().filter_map(|c| c.as_ref().ok()).collect();
    let mut rows: Vec<Row> = done
        .iter()
        .zip(&runs)
        .map(|(c, r)| match c {
            Ok(c) => {
                let siblings: Vec<&curves::MicroCurve> =
                    ok.iter().copied().filter(|s| c.same_run(s)).collect();
                c.row(&format!("{figure}b/c"), &siblings)
            }
            Err(e) => failed_row(&format!("{figure}{}", r.0), &r.1, e),
        })
        .collect();
    let done: Vec<Option<curves::MicroCurve>> = done.into_iter().map(Result::ok).collect();
    // Panel b: F against H with the rigid curve.
    let (rigid_row, rigid) = rigid_curve(
        &format!("{figure}b"),
        &format!("fig{figure}b_rigid_bradley_Rf_100.csv"),
    )?;
    rows.push(rigid_row);
    let mut b: Vec<_> = done
        .iter()
        .zip(&runs)
        .filter(|(_, r)| r.0 == "b")
        .enumerate()
        .filter_map(|(k, (c, _))| Some(c.as_ref()?.series(k, 1.0)))
        .flatten()
        .collect();
    b.push(rigid);
    panel(
        dir,
        &format!("fig{figure}b.svg"),
        &format!("Fig {figure}b: force-displacement, towards the Bradley limit"),
        "H = Delta - 1",
        &b,
    )?;
    // Panel c: micro against H/λ beside the macro curves against Δ̄.
    let mut c_series = Vec::new();
    for (k, (c, r)) in done
        .iter()
        .zip(&runs)
        .filter(|(_, r)| r.0 == "c")
        .enumerate()
    {
        let d = fh_input(r.2, r.3);
        if let Some(c) = c {
            c_series.extend(c.series(k, 1.0 / d.lambda()));
        }
        let input = MacroInput {
            gamma: r.2 * r.2 / rs.powi(4),
            t_pre: if r.3.is_finite() {
                r.2 * r.2 / (r.3 * rs * rs)
            } else {
                0.0
            },
            pressure: 0.0,
            alpha: 0.2,
            nu: 0.165,
        };
        let file = if figure == "4" {
            format!("fig4c_macro_FD_lambdaE_{}.csv", r.2)
        } else {
            format!("fig6c_macro_FD_lambdaE_1000_lambdaT_{}.csv", r.3)
        };
        match macro_curve(&format!("{figure}c"), &file, input, k) {
            Ok((row, series)) => {
                rows.push(row);
                c_series.extend(series);
            }
            Err(e) => rows.push(failed_row(&format!("{figure}c"), &file, &e)),
        }
    }
    panel(
        dir,
        &format!("fig{figure}c.svg"),
        &format!("Fig {figure}c: micro (against H/lambda) and macro (against Delta bar)"),
        "H / lambda (micro), Delta bar (macro)",
        &c_series,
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
