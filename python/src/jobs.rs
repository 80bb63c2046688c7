//! The jobs as Python calls them: the app's job on the keyword arguments,
//! its result serialized as the command line's JSON (the Python layer
//! turns it into result objects with NumPy columns).

use std::sync::atomic::{AtomicUsize, Ordering};

use serde_json::{json, Value};
use tabor_models::app::{self, Cancel, Input, SweepSpec, Swept};
use tabor_models::error::readable;
use tabor_models::tabor::{Regime, SiInput};

use crate::args::{Keyword, Keywords};
use crate::errors::Failure;

/// `value` as JSON text.
pub fn text(value: &impl serde::Serialize) -> Result<String, Failure> {
    serde_json::to_string(value).map_err(|e| Failure::Panic(format!("serializing a result: {e}")))
}

/// The micro input of `kw` with `law` and tolerance `tol`.
///
/// # Errors
/// [`Failure`] for bad input.
pub fn input(kw: &Keywords, law: Option<&str>, tol: Option<f64>) -> Result<Input, Failure> {
    let input = kw.micro(law).resolve(None, &Keyword)?;
    Ok(match tol {
        Some(tol) => input.with_tolerance(tol)?,
        None => input,
    })
}

/// The pull-off report of `input` as JSON.
pub fn pull_off(input: &Input) -> Result<String, Failure> {
    text(&app::pull_off(input)?.0)
}

/// The Tabor parameters (4.14)–(4.18) of SI input, without solving.
pub fn tabor_parameters(si: &SiInput) -> Result<String, Failure> {
    let finite = |v: f64| v.is_finite().then_some(v);
    text(&json!({
        "lambda": si.lambda(),
        "lambda_E": si.lambda_e(),
        "lambda_T": finite(si.lambda_t()),
        "lambda_p": finite(si.lambda_p()),
        "rf_bar": si.rf / (si.z0 * si.rs).sqrt(),
        "delta_macro_m": si.delta_macro(),
        "regime": Regime::of(si.lambda()).label(),
    }))
}

/// The swept parameter spelled `name` (`lambda_e` or `lambda-e`).
///
/// # Errors
/// [`Failure::Input`] naming `parameter`.
pub fn swept(name: &str) -> Result<Swept, Failure> {
    Swept::ALL
        .into_iter()
        .find(|s| s.name() == name || s.flag() == name)
        .ok_or_else(|| {
            Failure::Input(
                format!(
                    "parameter = {name:?} is not one of \"lambda_e\", \"lambda_t\", \"lambda_p\""
                ),
                Some("parameter".into()),
            )
        })
}

/// The sweep of `parameter` over `values` (log-spaced: the app's points
/// from `values[0]` to `values[-1]`), checked before any solve.
///
/// # Errors
/// [`Failure`] for bad input, `values` not log-spaced among them.
pub fn sweep_spec(
    parameter: Swept,
    values: &[f64],
    kw: &Keywords,
    law: Option<&str>,
) -> Result<SweepSpec, Failure> {
    let ends = (values.first(), values.last());
    let (from, to) = (*ends.0.unwrap_or(&f64::NAN), *ends.1.unwrap_or(&f64::NAN));
    let spec = kw
        .micro(law)
        .sweep(parameter, (from, to, values.len()), &Keyword)?;
    let inputs = spec.inputs()?;
    for (k, (d, &v)) in inputs.iter().zip(values).enumerate() {
        let expected = parameter.get(d);
        if (v - expected).abs() > 1e-9 * expected || v.is_nan() {
            return Err(Failure::Input(
                format!(
                    "values[{k}] = {} is not log-spaced (expected {}): a sweep runs on numpy.geomspace(values[0], values[-1], len(values))",
                    readable(v),
                    readable(expected)
                ),
                Some("values".into()),
            ));
        }
    }
    Ok(spec)
}

/// Sweep `spec` on `jobs` threads until `cancel`; `done` counts the rows.
/// The JSON has the rows, `requested`, `cancelled` and the `failure` (the
/// point that failed and why; the rows before it are kept).
pub fn sweep(
    spec: &SweepSpec,
    jobs: Option<usize>,
    cancel: &Cancel,
    done: &AtomicUsize,
) -> Result<String, Failure> {
    let jobs = app::jobs(jobs)?;
    let mut count = |_: &app::SweepRow| {
        done.fetch_add(1, Ordering::SeqCst);
        true
    };
    let outcome = app::sweep(spec, jobs, cancel, &mut count)?;
    let failure = outcome
        .failure
        .map(|(k, e)| format!("point {} of the sweep: {e}", k + 1));
    text(&json!({
        "parameter": spec.parameter.name(),
        "law": spec.law,
        "structure": spec.structure.name(),
        "D_bar": spec.structure.d_bar(),
        "rows": outcome.rows,
        "requested": outcome.requested,
        "cancelled": outcome.cancelled,
        "failure": failure,
    }))
}

/// The retraction branch of `input` up to `h_max` until `cancel`; `done`
/// counts its points. The JSON has the points, `ended`, `h_last`, `steps`,
/// `description` and the `failure` of a curve short of what was asked
/// ([`app::Curve::failure`]).
pub fn curve(
    input: &Input,
    h_max: Option<f64>,
    cancel: &Cancel,
    done: &AtomicUsize,
) -> Result<String, Failure> {
    let curve = app::curve(input, h_max, cancel, &mut |n| {
        done.store(n, Ordering::SeqCst)
    })?;
    let failure = curve.failure("h_max");
    text(&json!({
        "points": curve.points,
        "ended": curve.ended.label(),
        "description": curve.describe(),
        "h_last": curve.h_last(),
        "steps": curve.steps,
        "h_max": h_max,
        "law": input.law,
        "structure": input.structure.name(),
        "D_bar": input.structure.d_bar(),
        "failure": failure,
    }))
}

/// The macro pull-off and branch of `kw` up to contact radius `a_max`.
pub fn macro_job(kw: &Keywords, a_max: Option<f64>) -> Result<String, Failure> {
    let job = kw.macro_input().resolve(&Keyword)?;
    let (report, branch) = app::macro_branch(&job, a_max)?;
    let mut value = serde_json::to_value(&report).map_err(|e| Failure::Panic(e.to_string()))?;
    value["branch"] =
        serde_json::to_value(&branch.points).map_err(|e| Failure::Panic(e.to_string()))?;
    text(&value)
}

/// The Bradley values of `input` and their curves at `points` values of H
/// from −0.2 to `h_max`.
pub fn bradley(input: &Input, h_max: f64, points: usize) -> Result<String, Failure> {
    app::check_h_max(h_max)?;
    let report = app::bradley(input)?;
    let mut value: Value =
        serde_json::to_value(&report).map_err(|e| Failure::Panic(e.to_string()))?;
    value["curve"] = serde_json::to_value(report.curve(h_max, points)?)
        .map_err(|e| Failure::Panic(e.to_string()))?;
    text(&value)
}
