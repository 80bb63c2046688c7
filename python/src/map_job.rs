//! `tabor.map`: the axes and fixed keywords → the app's [`MapSpec`]
//! (checked before any solve, as `tabor map` checks it), and the map as
//! JSON: the axes' values and, per grid point, the CSV's columns as
//! `[row][column]` grids (`null` where a point failed or was not reached).

use std::sync::atomic::{AtomicUsize, Ordering};

use serde_json::json;
use tabor_models::app::given::Spelling;
use tabor_models::app::{self, AppError, Cancel, MapAxis, MapOutcome, MapRange, MapSpec};
use tabor_models::error::ParameterError;

use crate::args::{Keyword, Keywords};
use crate::errors::Failure;
use crate::jobs::text;

/// The Python spelling of `axis` (`lambda_e`, `t_pre`).
fn spelled(axis: MapAxis) -> String {
    axis.flag().replace('-', "_")
}

/// The axis `which` (`x` or `y`) spelled `text`.
///
/// # Errors
/// [`Failure::Input`] naming `which` with the accepted names.
fn axis(which: &str, text: &str) -> Result<MapAxis, Failure> {
    MapAxis::ALL
        .into_iter()
        .find(|a| spelled(*a) == text || a.flag() == text)
        .ok_or_else(|| {
            let all: Vec<String> = MapAxis::ALL.into_iter().map(spelled).collect();
            Failure::Input(
                format!("{which} = {text:?} is not one of {}", all.join(", ")),
                Some(which.into()),
            )
        })
}

/// A map error under the keywords: the ranges as `x_range`, `y_range`
/// (also a grid point out of range), the counts as `points[0]`, `points[1]`.
fn named(e: AppError, (x, y): (MapAxis, MapAxis)) -> Failure {
    match e {
        AppError::Parameter(p) => {
            let name = match p.name.as_str() {
                "x_points" => "points[0]".into(),
                "y_points" => "points[1]".into(),
                n if n == x.name() || n == "x_range" => "x_range".into(),
                n if n == y.name() || n == "y_range" => "y_range".into(),
                n => Keyword.key(n),
            };
            Failure::App(ParameterError { name, ..p }.into())
        }
        e => Failure::App(e),
    }
}

/// The map of `kw` over the axes `(name, (from, to))` at `points` =
/// (nx, ny), checked before any solve.
///
/// # Errors
/// [`Failure`] for a bad axis, range, count or fixed parameter.
pub fn spec(
    kw: &Keywords,
    law: Option<&str>,
    axes: [(&str, (f64, f64)); 2],
    (nx, ny): (usize, usize),
) -> Result<MapSpec, Failure> {
    let [(xa, xr), (ya, yr)] = axes;
    let (xa, ya) = (axis("x", xa)?, axis("y", ya)?);
    let raw = kw
        .micro(law)
        .with_axis(("x", xa), xr.0, &Keyword)?
        .with_axis(("y", ya), yr.0, &Keyword)?;
    let range = |axis, (from, to), points| MapRange {
        axis,
        from,
        to,
        points,
    };
    let (x, y) = (range(xa, xr, nx), range(ya, yr, ny));
    // The ranges first, so that a bad end is named as the range.
    x.values("x").map_err(|e| named(e, (xa, ya)))?;
    y.values("y").map_err(|e| named(e, (xa, ya)))?;
    let spec = MapSpec {
        base: raw.resolve(None, &Keyword)?,
        x,
        y,
    };
    spec.check().map_err(|e| named(e, (xa, ya)))?;
    Ok(spec)
}

/// `f` of every computed point as a `[row][column]` grid, `None` elsewhere.
fn grid<T>(outcome: &MapOutcome, f: impl Fn(&app::MapPoint) -> Option<T>) -> Vec<Vec<Option<T>>> {
    let mut grid: Vec<Vec<Option<T>>> = outcome
        .ys
        .iter()
        .map(|_| outcome.xs.iter().map(|_| None).collect())
        .collect();
    for row in &outcome.rows {
        for (c, p) in row.points.iter().enumerate() {
            grid[row.index][c] = p.as_ref().ok().and_then(&f);
        }
    }
    grid
}

/// Map `spec` on `jobs` threads until `cancel`; `done` counts the points.
/// The JSON has the axes, the grids, `requested`, `computed`, `cancelled`,
/// the `failures` (x, y, why) and the `failure` summary of the CLI.
pub fn run(
    spec: &MapSpec,
    jobs: Option<usize>,
    cancel: &Cancel,
    done: &AtomicUsize,
) -> Result<String, Failure> {
    let axes = (spec.x.axis, spec.y.axis);
    let jobs = app::jobs(jobs)?;
    let count = || {
        done.fetch_add(1, Ordering::SeqCst);
    };
    let outcome = app::map(spec, jobs, cancel, &count).map_err(|e| named(e, axes))?;
    let failures: Vec<_> = outcome
        .failures()
        .map(|(x, y, e)| json!({"x": x, "y": y, "error": e.to_string()}))
        .collect();
    let requested = spec.x.points * spec.y.points;
    let failure = failures.first().map(|f| {
        format!(
            "{} of {requested} points failed, the first at {} = {:e}, {} = {:e}: {}",
            failures.len(),
            spec.x.axis.column(),
            f["x"].as_f64().unwrap_or(f64::NAN),
            spec.y.axis.column(),
            f["y"].as_f64().unwrap_or(f64::NAN),
            f["error"].as_str().unwrap_or_default()
        )
    });
    let computed = grid(&outcome, |_| Some(()))
        .iter()
        .flatten()
        .flatten()
        .count();
    let si = spec.base.si.is_some();
    text(&json!({
        "x": spelled(spec.x.axis),
        "y": spelled(spec.y.axis),
        "x_column": spec.x.axis.column(),
        "y_column": spec.y.axis.column(),
        "xs": outcome.xs,
        "ys": outcome.ys,
        "lambda": outcome.lambda,
        "F_c": grid(&outcome, |p| Some(p.point.pull_off.f_c)),
        "F_c_error": grid(&outcome, |p| Some(p.point.pull_off.f_c_error)),
        "warm": grid(&outcome, |p| Some(p.point.warm)),
        "pull_off_force_N": si.then(|| grid(&outcome, |p| p.force_n)),
        "law": spec.base.law,
        "requested": requested,
        "computed": computed,
        "cancelled": outcome.cancelled,
        "failures": failures,
        "failure": failure,
    }))
}
