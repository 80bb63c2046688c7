//! Inversions of many measurements (one pull-off force each) in order,
//! each warm-started from the last (pull-offs and root guess), with a
//! summary per group: mean and spread of the unknown against the
//! classical values.

use super::forward::Forward;
use super::solve::{solve, Guess, Target};
use super::unknown::Unknown;
use crate::app::{AppError, Cancel};
use crate::tabor::{Regime, SiInput};
use crate::traction::LawSpec;

/// One measurement: the force and the inputs taken as known for it.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct Measurement {
    /// Its group (rows of one sample or tip).
    pub group: String,
    /// The measured force, N (tensile magnitude, > 0).
    pub force: f64,
    /// The known inputs (the unknown's field ignored).
    pub known: SiInput,
    /// The unknown's value assumed elsewhere (the paper's γ), if given.
    pub assumed: Option<f64>,
}

/// The inversion of one measurement.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct BatchRow {
    /// Position in the input, from 0.
    pub index: usize,
    /// Its group.
    pub group: String,
    /// The force, N.
    pub force: f64,
    /// The inferred unknown (NaN where `error` is set).
    pub value: f64,
    /// Its numerical error.
    pub value_error: f64,
    /// `F/(2πR_s)`.
    pub gamma_dmt: f64,
    /// `F/(πR_s)`.
    pub gamma_jkr: f64,
    /// λ at the root.
    pub lambda: f64,
    /// F_c at the root.
    pub f_c: f64,
    /// Its error estimate.
    pub f_c_error: f64,
    /// The regime label.
    pub regime: &'static str,
    /// The assumed value of the unknown, if given.
    pub assumed: Option<f64>,
    /// Why the row has no value (a force out of reach, a failed solve).
    pub error: Option<String>,
}

/// The rows of one group, summarised.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct GroupSummary {
    /// The group.
    pub group: String,
    /// Rows inverted.
    pub rows: usize,
    /// Rows that failed.
    pub failed: usize,
    /// Mean of the unknown.
    pub mean: f64,
    /// Sample standard deviation (n − 1) of the unknown over the rows.
    pub spread: f64,
    /// Smallest and largest value.
    pub min: f64,
    /// Largest value.
    pub max: f64,
    /// Mean DMT γ.
    pub gamma_dmt: f64,
    /// Mean JKR-type γ.
    pub gamma_jkr: f64,
    /// Mean λ.
    pub lambda: f64,
    /// Mean F_c.
    #[serde(rename = "F_c")]
    pub f_c: f64,
    /// Mean assumed value, if given.
    pub assumed: Option<f64>,
}

/// The rows computed (all, unless cancelled) and their groups.
#[derive(Clone, Debug, serde::Serialize)]
pub struct BatchOutcome {
    /// One row per measurement, in order.
    pub rows: Vec<BatchRow>,
    /// One summary per group, in order of first appearance.
    pub groups: Vec<GroupSummary>,
    /// Whether the batch was cancelled before its end.
    pub cancelled: bool,
    /// Pull-offs computed.
    pub pull_offs: usize,
}

/// Settings of a batch.
pub struct BatchSpec<'a> {
    /// The unknown.
    pub unknown: Unknown,
    /// The law.
    pub law: &'a LawSpec,
    /// Relative tolerance on F_c.
    pub tolerance: f64,
    /// A plate's bending stiffness D, N·m (`None`: the membrane).
    pub bending_stiffness: Option<f64>,
}

/// Invert `measurements` in order; `on_row` gets each row as it is done
/// (for streaming output and progress); `cancel` stops after the current row.
///
/// # Errors
/// [`AppError`] for a law that cannot be built; a row's own failure is its
/// `error`.
pub fn infer_batch(
    measurements: &[Measurement],
    spec: &BatchSpec,
    cancel: &Cancel,
    on_row: &mut dyn FnMut(&BatchRow),
) -> Result<BatchOutcome, AppError> {
    let mut forward = Forward::with_bending(spec.law, spec.tolerance, spec.bending_stiffness)?;
    let mut rows = Vec::with_capacity(measurements.len());
    let mut last: Option<(Guess, f64)> = None;
    for (index, m) in measurements.iter().enumerate() {
        if cancel.is_cancelled() {
            break;
        }
        let target = Target {
            unknown: spec.unknown,
            known: &m.known,
            force: m.force,
        };
        // Newton's predictor from the last root: x + ln(F/F_last)/slope.
        let guess = last.map(|(g, f)| Guess {
            x: g.x + (m.force / f).ln() / g.slope,
            slope: g.slope,
        });
        let classical = m.force / (std::f64::consts::PI * m.known.rs);
        let mut row = BatchRow {
            index,
            group: m.group.clone(),
            force: m.force,
            value: f64::NAN,
            value_error: f64::NAN,
            gamma_dmt: classical / 2.0,
            gamma_jkr: classical,
            lambda: f64::NAN,
            f_c: f64::NAN,
            f_c_error: f64::NAN,
            regime: "",
            assumed: m.assumed,
            error: None,
        };
        match solve(&mut forward, &target, guess, spec.tolerance) {
            Ok(s) => {
                last = Some((s.guess, m.force));
                row.value = s.value;
                row.value_error = s.value_error;
                row.lambda = s.at.lambda;
                row.f_c = s.at.f_c;
                row.f_c_error = s.at.f_c_error;
                row.regime = Regime::of(s.at.lambda).label();
            }
            Err(e) => row.error = Some(e.to_string()),
        }
        on_row(&row);
        rows.push(row);
    }
    Ok(BatchOutcome {
        groups: summarise(&rows),
        cancelled: rows.len() < measurements.len(),
        rows,
        pull_offs: forward.evaluations,
    })
}

/// Mean of `values` (NaN if empty).
fn mean(values: impl Iterator<Item = f64>) -> f64 {
    let (sum, n) = values.fold((0.0, 0usize), |(s, n), v| (s + v, n + 1));
    sum / n as f64
}

/// One summary per group, in order of first appearance.
pub fn summarise(rows: &[BatchRow]) -> Vec<GroupSummary> {
    let mut names: Vec<&str> = Vec::new();
    for r in rows {
        if !names.contains(&r.group.as_str()) {
            names.push(&r.group);
        }
    }
    names
        .into_iter()
        .map(|name| {
            let all: Vec<&BatchRow> = rows.iter().filter(|r| r.group == name).collect();
            let ok: Vec<&BatchRow> = all.iter().copied().filter(|r| r.error.is_none()).collect();
            let m = mean(ok.iter().map(|r| r.value));
            let var = ok.iter().map(|r| (r.value - m).powi(2)).sum::<f64>()
                / (ok.len().max(2) - 1) as f64;
            let assumed: Vec<f64> = all.iter().filter_map(|r| r.assumed).collect();
            GroupSummary {
                group: name.to_string(),
                rows: ok.len(),
                failed: all.len() - ok.len(),
                mean: m,
                spread: var.sqrt(),
                min: ok.iter().map(|r| r.value).fold(f64::INFINITY, f64::min),
                max: ok.iter().map(|r| r.value).fold(f64::NEG_INFINITY, f64::max),
                gamma_dmt: mean(ok.iter().map(|r| r.gamma_dmt)),
                gamma_jkr: mean(ok.iter().map(|r| r.gamma_jkr)),
                lambda: mean(ok.iter().map(|r| r.lambda)),
                f_c: mean(ok.iter().map(|r| r.f_c)),
                assumed: (!assumed.is_empty()).then(|| mean(assumed.into_iter())),
            }
        })
        .collect()
}
