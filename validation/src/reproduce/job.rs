//! `tabor reproduce`: the figures, their files and the report.

use std::path::Path;

use super::part::{CurveFigure, Part, TableFigure};
use super::{fig3, fig5, fig8b, force_curves, pulloff_tables, table_panels, Progress, Row};
use crate::exit::JobError;
use crate::interrupt;
use crate::output::check_dir;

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
    /// Its parts, in the order they run.
    fn parts(self) -> Vec<Part> {
        use {CurveFigure as C, Part::*, TableFigure as T};
        match self {
            Figure::Fig3 => vec![Macro],
            Figure::Fig4 => vec![Table(T::Fig4a), Curves(C::Fig4)],
            Figure::Fig5 => vec![Profiles],
            Figure::Fig6 => vec![Table(T::Fig6a), Curves(C::Fig6)],
            Figure::Fig7 => vec![Table(T::Fig7)],
            Figure::Fig8 => vec![Table(T::Fig8a)],
            Figure::All => [Figure::Fig3, Figure::Fig4, Figure::Fig5, Figure::Fig6]
                .into_iter()
                .chain([Figure::Fig7, Figure::Fig8])
                .flat_map(Figure::parts)
                .collect(),
        }
    }
}

/// Fig 3: every run of the summary, its CSV and the panels.
fn macro_part(dir: &Path, progress: &Progress) -> Result<Vec<Row>, JobError> {
    let summary = fig3::summary()?;
    progress.bar.inc_length(summary.len() as u64);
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
    Ok(cases.iter().flat_map(|c| c.rows()).collect())
}

/// Fig 5: the pull-off states at λ_E = 1, 10, 100.
fn profiles_part(dir: &Path, progress: &Progress) -> Result<Vec<Row>, JobError> {
    progress.bar.inc_length(3);
    let states = [1.0, 10.0, 100.0]
        .iter()
        .map(|&le| {
            let s = fig5::state(le);
            progress.tick();
            s
        })
        .collect::<Result<Vec<_>, _>>()?;
    fig5::write(dir, &states)?;
    fig5::rows(&states)
}

/// The rows of one part.
fn part_rows(
    part: Part,
    dir: &Path,
    jobs: usize,
    progress: &Progress,
) -> Result<Vec<Row>, JobError> {
    match part {
        Part::Macro => macro_part(dir, progress),
        Part::Profiles => profiles_part(dir, progress),
        Part::Curves(figure) => force_curves(figure, dir, jobs, progress),
        Part::Table(figure) => {
            let done = pulloff_tables(figure, dir, jobs, progress)?;
            table_panels(figure, dir, &done)?;
            let mut rows: Vec<Row> = done.iter().map(|r| r.row()).collect();
            if figure == TableFigure::Fig8a {
                rows.extend(fig8b::reproduce(dir, &done)?);
            }
            Ok(rows)
        }
    }
}

/// Reproduce `figure` into `dir` on `jobs` threads: curves as CSV as they
/// finish, SVG panels, `report.md` and `report.html` (the panels of this
/// run inline, the rows coloured pass or fail); fails (exit 1) if any row fails. Ctrl-C
/// stops after the current points, keeping what was written and reporting
/// [`JobError::Interrupted`] (exit 130).
///
/// # Errors
/// [`JobError::Input`] if `dir` cannot be created or written (before any
/// solve); [`JobError`] for unreadable data, a failed solve, a failing
/// comparison or an interruption.
pub fn run(figure: Figure, dir: &Path, jobs: usize, json: bool) -> Result<(), JobError> {
    let started = std::time::Instant::now();
    let since = std::time::SystemTime::now();
    check_dir(dir, None)?;
    let _stoppable = interrupt::Stoppable::begin();
    let bar = indicatif::ProgressBar::new(0);
    let progress = Progress {
        bar: &bar,
        stop: interrupt::token(),
    };
    let mut rows = Vec::new();
    for part in figure.parts() {
        rows.extend(part_rows(part, dir, jobs, &progress)?);
    }
    bar.finish_and_clear();
    let seconds = started.elapsed().as_secs_f64();
    super::write_report(dir, &rows, seconds)?;
    super::write_html(dir, &rows, (since, seconds))?;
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
