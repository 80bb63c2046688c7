//! `tabor sweep`: F_c along a log-spaced range of one sub-parameter, rows
//! streamed to a CSV that replaces its target only when the sweep ends.

use std::path::Path;
use std::sync::atomic::Ordering;

use serde::ser::{SerializeStruct, Serializer};
use tabor_models::error::ParameterError;
use tabor_models::micro::SweepPoint;
use tabor_models::tabor::Dimensionless;

use crate::input::Naming;
use crate::interrupt;
use crate::output::{check_writable, CsvOut};
use crate::run::JobError;

/// A sweepable sub-parameter.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Swept {
    /// λ_E.
    LambdaE,
    /// λ_T.
    LambdaT,
    /// λ_p.
    LambdaP,
}

impl Swept {
    /// As written on the command line and in `[sweep] parameter`.
    pub fn flag(self) -> &'static str {
        match self {
            Self::LambdaE => "lambda-e",
            Self::LambdaT => "lambda-t",
            Self::LambdaP => "lambda-p",
        }
    }

    /// The CSV column (and the JSON key of the pull-off report).
    pub fn column(self) -> &'static str {
        match self {
            Self::LambdaE => "lambda_E",
            Self::LambdaT => "lambda_T",
            Self::LambdaP => "lambda_p",
        }
    }

    /// The library's name of the parameter (as in [`ParameterError`]s).
    fn name(self) -> &'static str {
        match self {
            Self::LambdaE => "lambda_e",
            Self::LambdaT => "lambda_t",
            Self::LambdaP => "lambda_p",
        }
    }

    fn set(self, d: &mut Dimensionless, v: f64) {
        match self {
            Self::LambdaE => d.lambda_e = v,
            Self::LambdaT => d.lambda_t = v,
            Self::LambdaP => d.lambda_p = v,
        }
    }

    fn get(self, d: &Dimensionless) -> f64 {
        match self {
            Self::LambdaE => d.lambda_e,
            Self::LambdaT => d.lambda_t,
            Self::LambdaP => d.lambda_p,
        }
    }
}

/// Allowed numbers of sweep points (more would only allocate).
pub const POINTS: std::ops::RangeInclusive<usize> = 2..=100_000;

/// Check a number of points, reported under `name`.
///
/// # Errors
/// [`JobError::Input`] outside [`POINTS`].
pub fn check_points(points: usize, name: &str) -> Result<(), JobError> {
    if POINTS.contains(&points) {
        return Ok(());
    }
    Err(JobError::Input(format!(
        "{name} = {points} is outside [{}, {}]",
        POINTS.start(),
        POINTS.end()
    )))
}

/// The inputs of a log-spaced sweep of `parameter` from `from` to `to`.
///
/// # Errors
/// [`JobError::Input`] for a number of points outside [`POINTS`], a
/// [`JobError::Parameter`] named `from` or `to` for an end that is not
/// positive and finite or outside the parameter's range.
pub fn sweep_inputs(
    base: Dimensionless,
    parameter: Swept,
    from: f64,
    to: f64,
    points: usize,
) -> Result<Vec<Dimensionless>, JobError> {
    check_points(points, "points")?;
    for (name, v) in [("from", from), ("to", to)] {
        if !(v > 0.0 && v.is_finite()) {
            return Err(ParameterError::new(name, v, "(0, inf)").into());
        }
        let mut d = base;
        parameter.set(&mut d, v);
        d.validate().map_err(|p| {
            let own = p.name == parameter.name();
            ParameterError {
                name: if own { name.to_string() } else { p.name },
                ..p
            }
        })?;
    }
    // Each value from the lower end, so that a range and its reverse hold
    // the same numbers.
    let (lo, hi) = (from.min(to), from.max(to));
    let value = |j: usize| lo * (hi / lo).powf(j as f64 / (points - 1) as f64);
    let inputs: Vec<Dimensionless> = (0..points)
        .map(|k| {
            let mut d = base;
            let j = if from <= to { k } else { points - 1 - k };
            parameter.set(&mut d, value(j));
            d
        })
        .collect();
    for d in &inputs {
        d.validate()?;
    }
    Ok(inputs)
}

/// One CSV row: `<swept>,lambda,F_c,F_c_error,H_c,warm`.
struct Row<'a> {
    parameter: Swept,
    point: &'a SweepPoint,
}

impl serde::Serialize for Row<'_> {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        let (p, pull) = (self.point, &self.point.pull_off);
        let mut row = serializer.serialize_struct("Row", 6)?;
        row.serialize_field(self.parameter.column(), &self.parameter.get(&p.input))?;
        row.serialize_field("lambda", &p.lambda)?;
        row.serialize_field("F_c", &pull.f_c)?;
        row.serialize_field("F_c_error", &pull.f_c_error)?;
        row.serialize_field("H_c", &pull.h_c)?;
        row.serialize_field("warm", &u8::from(p.warm))?;
        row.end()
    }
}

/// Sweep and write `swept,lambda,F_c,F_c_error,H_c,warm` row by row (in
/// order, each as soon as all before it are done), with a progress bar on a
/// terminal. The rows go to a temporary beside `out` that replaces it when
/// the sweep ends, finished, interrupted or failed after some rows; a sweep
/// that ends before its first row leaves `out` as it was.
///
/// With `jobs > 1` the range is swept from both ends at once (in `jobs / 2`
/// contiguous pieces, see `sweep_threads`).
///
/// # Errors
/// [`JobError`] for bad input or an unwritable `out` (before any solve), a
/// failed point (the rows before it are kept), or
/// [`JobError::Interrupted`] after Ctrl-C (the summary is printed first).
pub fn sweep_job(
    base: Dimensionless,
    parameter: Swept,
    (from, to, points): (f64, f64, usize),
    out: &Path,
    jobs: usize,
    json: bool,
) -> Result<(), JobError> {
    let inputs = sweep_inputs(base, parameter, from, to, points)?;
    let mut file = CsvOut::create(out, None)?;
    let stoppable = interrupt::Stoppable::begin();
    let stop = interrupt::flag();
    let bar = indicatif::ProgressBar::new(inputs.len() as u64);
    let mut written = 0;
    let mut failure: Option<JobError> = None;
    crate::sweep_threads::sweep_parallel(&inputs, jobs, stop, |rx| {
        let mut pending = std::collections::BTreeMap::new();
        for (k, result) in rx {
            // Points come out of order (the upper part of the range is swept
            // downward); rows are written in order.
            pending.insert(k, result);
            while failure.is_none() {
                let Some(result) = pending.remove(&written) else {
                    break;
                };
                let row = result
                    .map_err(|e| {
                        JobError::Solver(format!("point {} of the sweep: {e}", written + 1))
                    })
                    .and_then(|point| {
                        file.row(&Row {
                            parameter,
                            point: &point,
                        })?;
                        file.flush()
                    });
                match row {
                    Ok(()) => {
                        written += 1;
                        bar.inc(1);
                    }
                    Err(e) => {
                        stop.store(true, Ordering::SeqCst);
                        failure = Some(e);
                    }
                }
            }
        }
    });
    bar.finish_and_clear();
    let interrupted = failure.is_none() && written < inputs.len() && interrupt::requested();
    drop(stoppable);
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
            "requested": inputs.len(),
        });
        println!("{summary}");
    } else {
        println!(
            "wrote {} ({} of {} points)",
            out.display(),
            written,
            inputs.len()
        );
    }
    if interrupted {
        return Err(JobError::Interrupted(format!(
            "interrupted after {written} of {} points (kept in {})",
            inputs.len(),
            out.display()
        )));
    }
    Ok(())
}

/// [`sweep_job`] after checking, under the user's names (`--points` or
/// `sweep.points`, …), the number of points, the range, the jobs and that
/// `out` can be written.
///
/// # Errors
/// As [`sweep_job`], bad input named as the user wrote it.
pub fn checked_sweep_job(
    base: Dimensionless,
    parameter: Swept,
    (from, to, points): (f64, f64, usize),
    out: &Path,
    (jobs, json): (Option<usize>, bool),
    naming: Naming,
) -> Result<(), JobError> {
    let named = |e: JobError| e.named(naming);
    check_points(points, &naming.key("points"))?;
    sweep_inputs(base, parameter, from, to, points).map_err(named)?;
    let jobs = crate::run::jobs(jobs).map_err(named)?;
    check_writable(out, Some(&naming.key("out")))?;
    sweep_job(base, parameter, (from, to, points), out, jobs, json)
}
