//! `tabor sweep` and a file's `[sweep]`: the rows of [`app::sweep`]
//! streamed to a CSV that replaces its target only when the sweep ends.

use std::path::Path;

use tabor_models::app::{self, SweepRow, SweepSpec};

use crate::exit::JobError;
use crate::interrupt;
use crate::naming::Naming;
use crate::output::{check_writable, CsvOut};

/// Sweep `spec` on `jobs` threads and write
/// `swept,lambda,F_c,F_c_error,H_c,warm` row by row, with a progress bar on
/// a terminal. The rows go to a temporary beside `out` that replaces it
/// when the sweep ends, finished, interrupted or failed after some rows; a
/// sweep that ends before its first row leaves `out` as it was.
///
/// # Errors
/// [`JobError`] for bad input or an unwritable `out` (before any solve), a
/// failed point (the rows before it are kept), or
/// [`JobError::Interrupted`] after Ctrl-C (the summary is printed first).
pub fn run(spec: &SweepSpec, out: &Path, jobs: usize, json: bool) -> Result<(), JobError> {
    let requested = spec.inputs()?.len();
    let mut file = CsvOut::create(out, None)?;
    let stoppable = interrupt::Stoppable::begin();
    let bar = indicatif::ProgressBar::new(requested as u64);
    let mut write_error = None;
    let mut write = |row: &SweepRow| {
        let written = file.row(row).and_then(|()| file.flush());
        bar.inc(1);
        match written {
            Ok(()) => true,
            Err(e) => {
                write_error = Some(e);
                false
            }
        }
    };
    let outcome = app::sweep(spec, jobs, interrupt::token(), &mut write)?;
    bar.finish_and_clear();
    drop(stoppable);
    let written = outcome.rows.len() - usize::from(write_error.is_some());
    let failure = write_error.or_else(|| {
        outcome
            .failure
            .map(|(k, e)| JobError::Solver(format!("point {} of the sweep: {e}", k + 1)))
    });
    if written == 0 {
        // Nothing to keep: the temporary goes, `out` stays as it was.
        return Err(match failure {
            Some(JobError::Solver(m)) => {
                JobError::Solver(format!("{m} ({} left as it was)", out.display()))
            }
            Some(e) => e,
            None => JobError::Interrupted(format!(
                "interrupted before the first point; {} left as it was",
                out.display()
            )),
        });
    }
    file.commit()?;
    if let Some(e) = failure {
        return Err(match e {
            JobError::Solver(m) => JobError::Solver(format!(
                "{m} (the {written} rows before it are in {})",
                out.display()
            )),
            e => e,
        });
    }
    if json {
        let summary = serde_json::json!({
            "out": out.display().to_string(),
            "points": written,
            "requested": requested,
            "law": spec.law,
            "structure": spec.structure.name(),
            "D_bar": spec.structure.d_bar(),
        });
        println!("{summary}");
    } else {
        println!("wrote {} ({written} of {requested} points)", out.display());
    }
    if outcome.cancelled {
        return Err(JobError::Interrupted(format!(
            "interrupted after {written} of {requested} points (kept in {})",
            out.display()
        )));
    }
    Ok(())
}

/// [`run`] after checking, under the user's names (`--jobs` or
/// `sweep.jobs`, `--out` or `sweep.out`), the jobs and that `out` can be
/// written.
///
/// # Errors
/// As [`run`], bad input named as the user wrote it.
pub fn checked(
    spec: &SweepSpec,
    out: &Path,
    (jobs, json): (Option<usize>, bool),
    naming: Naming,
) -> Result<(), JobError> {
    let jobs = app::jobs(jobs).map_err(|e| JobError::from(e).named(naming))?;
    check_writable(out, Some(&naming.key("out")))?;
    run(spec, out, jobs, json)
}
