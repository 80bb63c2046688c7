//! `tabor reproduce`: the figures, their files and the report.

use std::path::Path;

use crate::interrupt;
use crate::output::check_dir;
use crate::run::JobError;

/// A reproducible figure.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Figure {
    /// Fig 3, the macro model (13 runs).
    Fig3,
    /// Fig 4: F_c against λ_E (3 sweeps), F–H curves (b, c).
    Fig4,
    /// Fig 5: the membrane at pull-off for λ_E = 1, 10, 100.
    Fig5,
    /// Fig 6: F_c against λ_T (9 sweeps), F–H curves (b, c).
    Fig6,
    /// Fig 7, F_c against λ_p (3 sweeps).
    Fig7,
    /// Fig 8: F_c against λ (24 sweeps) and the experiments of Yu et al.
    Fig8,
    /// Every figure above.
    All,
}

impl Figure {
    fn parts(self) -> Vec<&'static str> {
        match self {
            Figure::Fig3 => vec!["3"],
            Figure::Fig4 => vec!["4a", "4"],
            Figure::Fig5 => vec!["5"],
            Figure::Fig6 => vec!["6a", "6"],
            Figure::Fig7 => vec!["7"],
            Figure::Fig8 => vec!["8a"],
            Figure::All => vec!["3", "4a", "4", "5", "6a", "6", "7", "8a"],
        }
    }
}

/// Reproduce `figure` into `dir` on `jobs` threads: curves as CSV as they
/// finish, SVG panels, `report.md`; fails (exit 1) if any row fails. Ctrl-C
/// stops after the current points, keeping what was written and reporting
/// [`JobError::Interrupted`] (exit 130).
///
/// # Errors
/// [`JobError::Input`] if `dir` cannot be created or written (before any
/// solve); [`JobError`] for unreadable data, a failed solve, a failing
/// comparison or an interruption.
pub fn reproduce_job(figure: Figure, dir: &Path, jobs: usize, json: bool) -> Result<(), JobError> {
    use crate::reproduce::{fig3, force_curves, pulloff_tables, table_panels, Progress};
    let started = std::time::Instant::now();
    check_dir(dir, None)?;
    let _stoppable = interrupt::Stoppable::begin();
    let bar = indicatif::ProgressBar::new(0);
    let progress = Progress {
        bar: &bar,
        stop: interrupt::flag(),
    };
    let mut rows = Vec::new();
    for part in figure.parts() {
        if part == "3" {
            let summary = fig3::summary()?;
            bar.inc_length(summary.len() as u64);
            let mut cases = Vec::new();
            for row in &summary {
                let case = fig3::case(row)?;
                fig3::write_case(dir, &case)?;
                cases.push(case);
                if !progress.tick() {
                    break;
                }
            }
            fig3::write_panels(dir, &cases)?;
            rows.extend(cases.iter().flat_map(|c| c.rows()));
        } else if part == "5" {
            use crate::reproduce::fig5;
            bar.inc_length(3);
            let states = [1.0, 10.0, 100.0]
                .iter()
                .map(|&le| {
                    let s = fig5::state(le);
                    progress.tick();
                    s
                })
                .collect::<Result<Vec<_>, _>>()?;
            fig5::write(dir, &states)?;
            rows.extend(fig5::rows(&states)?);
        } else if part == "4" || part == "6" {
            rows.extend(force_curves(part, dir, jobs, &progress)?);
        } else {
            let done = pulloff_tables(part, dir, jobs, &progress)?;
            table_panels(part, dir, &done)?;
            rows.extend(done.iter().map(|r| r.row()));
            if part == "8a" {
                rows.extend(crate::reproduce::fig8b::reproduce(dir, &done)?);
            }
        }
    }
    bar.finish_and_clear();
    let seconds = started.elapsed().as_secs_f64();
    crate::reproduce::write_report(dir, &rows, seconds)?;
    let failed = rows.iter().filter(|r| !r.pass).count();
    let report = dir.join("report.md").display().to_string();
    if json {
        let summary = serde_json::json!({
            "report": report,
            "rows": rows,
            "failing": failed,
            "seconds": seconds,
        });
        println!("{summary}");
    } else {
        println!(
            "wrote {report} ({} rows, {failed} failing, {seconds:.1} s)",
            rows.len()
        );
    }
    if interrupt::requested() {
        return Err(JobError::Interrupted(format!(
            "interrupted; {report} covers the curves finished before"
        )));
    }
    if failed > 0 {
        return Err(JobError::Solver(format!(
            "{failed} comparisons outside their tolerance, see report.md"
        )));
    }
    Ok(())
}
