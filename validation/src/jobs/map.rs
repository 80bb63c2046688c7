//! `tabor map`: F_c over a log grid of two parameters ([`app::map`]) as
//! CSV, an SVG heatmap and a one-page HTML report.

use std::path::{Path, PathBuf};
use std::time::Instant;

use tabor_models::app::{self, MapAxis, MapCsvRow, MapOutcome, MapRange, MapSpec};
use tabor_models::error::ParameterError;

use crate::exit::JobError;
use crate::figure::heatmap::{heatmap_svg, Heatmap};
use crate::figure::html::{Figure, Report, Table, Verdict};
use crate::figure::write_text;
use crate::interrupt;
use crate::naming::Naming;
use crate::output::{check_writable, write_csv};
use tabor_models::app::given::RawInput;

/// The map's axes and outputs as given on the command line.
pub struct MapArgs {
    /// `--x`, `--x-range` (`FROM:TO`).
    pub x: (MapAxis, String),
    /// `--y`, `--y-range`.
    pub y: (MapAxis, String),
    /// `--points` (`NXxNY`).
    pub points: String,
    /// `--out` (CSV).
    pub out: PathBuf,
    /// `--svg`.
    pub svg: Option<PathBuf>,
    /// `--html` (default: `--out` with the extension `.html`).
    pub html: Option<PathBuf>,
    /// `--mark X,Y`.
    pub mark: Option<String>,
    /// `--jobs`.
    pub jobs: Option<usize>,
}

/// `FROM:TO` of `flag`.
fn range(flag: &str, text: &str) -> Result<(f64, f64), JobError> {
    let bad = || {
        JobError::Input(format!(
            "{flag} = \"{text}\" is not FROM:TO (e.g. 1e-3:1e3)"
        ))
    };
    let (a, b) = text.split_once(':').ok_or_else(bad)?;
    Ok((
        a.trim().parse().map_err(|_| bad())?,
        b.trim().parse().map_err(|_| bad())?,
    ))
}

/// `NXxNY` of `--points`.
fn points(text: &str) -> Result<(usize, usize), JobError> {
    let bad = || JobError::Input(format!("--points = \"{text}\" is not NXxNY (e.g. 41x41)"));
    let (a, b) = text.split_once('x').ok_or_else(bad)?;
    Ok((
        a.trim().parse().map_err(|_| bad())?,
        b.trim().parse().map_err(|_| bad())?,
    ))
}

/// `X,Y` of `--mark`.
fn mark(text: &str) -> Result<(f64, f64), JobError> {
    let bad = || JobError::Input(format!("--mark = \"{text}\" is not X,Y (e.g. 10,0.5)"));
    let (a, b) = text.split_once(',').ok_or_else(bad)?;
    let (x, y): (f64, f64) = (
        a.trim().parse().map_err(|_| bad())?,
        b.trim().parse().map_err(|_| bad())?,
    );
    if !(x > 0.0 && y > 0.0 && x.is_finite() && y.is_finite()) {
        return Err(JobError::Input(format!(
            "--mark = \"{text}\": both values must be positive and finite"
        )));
    }
    Ok((x, y))
}

/// A map error under the user's names: the axes' ranges and counts as
/// `--x-range`, `--points`, a point out of range as the axis' range.
fn named(e: app::AppError, (x, y): (MapAxis, MapAxis)) -> JobError {
    let rename = |p: ParameterError| {
        let name = match p.name.as_str() {
            "x_range" | "y_range" | "x_points" | "y_points" => {
                format!(
                    "--{}",
                    p.name.replace("_points", "-points").replace('_', "-")
                )
            }
            n if n == x.name() => format!("--x-range ({})", x.flag()),
            n if n == y.name() => format!("--y-range ({})", y.flag()),
            n => Naming::Cli.key(n),
        };
        let name = name
            .replace("--x-points", "--points (x)")
            .replace("--y-points", "--points (y)");
        JobError::Parameter(ParameterError { name, ..p })
    };
    match e {
        app::AppError::Parameter(p) => rename(p),
        e => JobError::from(e),
    }
}

/// Parse, check (before any solve: the grid, the outputs), map, and write
/// the CSV, SVG and HTML report.
///
/// # Errors
/// [`JobError`]: bad input (exit 2), failed points (exit 1, after writing
/// what was computed), [`JobError::Interrupted`] (the finished rows kept).
pub fn run(raw: &RawInput, args: &MapArgs) -> Result<(), JobError> {
    let (xr, yr) = (
        range("--x-range", &args.x.1)?,
        range("--y-range", &args.y.1)?,
    );
    let (nx, ny) = points(&args.points)?;
    let mark = args.mark.as_deref().map(mark).transpose()?;
    let raw = raw.with_axis(("x", args.x.0), xr.0, &Naming::Cli)?;
    let raw = raw.with_axis(("y", args.y.0), yr.0, &Naming::Cli)?;
    let axis = |(a, (from, to), n): (MapAxis, (f64, f64), usize)| MapRange {
        axis: a,
        from,
        to,
        points: n,
    };
    let x = axis((args.x.0, xr, nx));
    let y = axis((args.y.0, yr, ny));
    let axes = (x.axis, y.axis);
    // The ranges first, so that a bad end is named as the range.
    x.values("x").map_err(|e| named(e, axes))?;
    y.values("y").map_err(|e| named(e, axes))?;
    let base = raw.resolve(None, &Naming::Cli)?;
    let spec = MapSpec { base, x, y };
    spec.check().map_err(|e| named(e, axes))?;
    let jobs = app::jobs(args.jobs).map_err(|e| JobError::from(e).named(Naming::Cli))?;
    let html = args
        .html
        .clone()
        .unwrap_or_else(|| args.out.with_extension("html"));
    check_writable(&args.out, Some("--out"))?;
    if let Some(svg) = &args.svg {
        check_writable(svg, Some("--svg"))?;
    }
    check_writable(&html, Some("--html"))?;
    let started = Instant::now();
    let bar = indicatif::ProgressBar::new((nx * ny) as u64);
    let stoppable = interrupt::Stoppable::begin();
    let outcome =
        app::map(&spec, jobs, interrupt::token(), &|| bar.inc(1)).map_err(|e| named(e, axes))?;
    bar.finish_and_clear();
    drop(stoppable);
    let seconds = started.elapsed().as_secs_f64();
    write(&spec, &outcome, args, (&html, mark, seconds))
}

/// The fixed parameters as JSON, the mapped ones named by their axis.
fn fixed(spec: &MapSpec) -> String {
    let mut value = serde_json::to_value(&spec.base).unwrap_or_default();
    let part = if spec.base.si.is_some() {
        "si"
    } else {
        "dimensionless"
    };
    for (axis, name) in [(spec.x.axis, "x axis"), (spec.y.axis, "y axis")] {
        if let Some(v) = value.get_mut(part).and_then(|p| p.get_mut(axis.name())) {
            *v = serde_json::Value::String(name.into());
        }
    }
    value.to_string()
}

/// Write what `outcome` holds and say how it went.
fn write(
    spec: &MapSpec,
    outcome: &MapOutcome,
    args: &MapArgs,
    (html, mark, seconds): (&Path, Option<(f64, f64)>, f64),
) -> Result<(), JobError> {
    let requested = spec.x.points * spec.y.points;
    let computed = outcome
        .rows
        .iter()
        .flat_map(|r| &r.points)
        .filter_map(|p| p.as_ref().ok());
    let n_computed = computed.clone().count();
    let failures: Vec<(f64, f64, String)> = outcome
        .failures()
        .map(|(x, y, e)| (x, y, e.to_string()))
        .collect();
    if n_computed == 0 && failures.is_empty() {
        return Err(JobError::Interrupted(format!(
            "interrupted before the first row; {} left as it was",
            args.out.display()
        )));
    }
    write_csv(
        &args.out,
        computed.clone().map(|point| MapCsvRow { spec, point }),
    )?;
    let mut value = vec![vec![f64::NAN; outcome.xs.len()]; outcome.ys.len()];
    for row in &outcome.rows {
        for (c, p) in row.points.iter().enumerate() {
            if let Ok(p) = p {
                value[row.index][c] = p.point.pull_off.f_c;
            }
        }
    }
    let symbol = |a: MapAxis| crate::figure::symbol(a.column());
    let title = format!(
        "F_c / (πγR_s) over {} × {}",
        symbol(spec.x.axis),
        symbol(spec.y.axis)
    );
    let svg = heatmap_svg(&Heatmap {
        title: &title,
        x_label: spec.x.axis.label(),
        y_label: spec.y.axis.label(),
        value_label: "F_c / (πγR_s)",
        xs: &outcome.xs,
        ys: &outcome.ys,
        value: &value,
        lambda: &outcome.lambda,
        mark,
    });
    if let Some(path) = &args.svg {
        write_text(path, &svg)?;
    }
    let warm = computed.clone().filter(|p| p.point.warm).count();
    let worst = computed
        .map(|p| p.point.pull_off.f_c_error / p.point.pull_off.f_c.abs().max(1e-3))
        .fold(0.0, f64::max);
    let summary = vec![
        format!("{n_computed} of {requested} points computed ({warm} warm-started), {} failed, in {seconds:.1} s", failures.len()),
        format!("largest error estimate: {worst:.1e} relative to F_c; the CSV has every point's F_c_error"),
        format!("fixed parameters: {}", fixed(spec)),
        "regimes: Bradley-like λ < 0.1, transition 0.1–10, JKR-type λ > 10 (dashed lines)".into(),
    ];
    let table = Table {
        header: vec![
            spec.x.axis.column().into(),
            spec.y.axis.column().into(),
            "failure".into(),
        ],
        rows: failures
            .iter()
            .map(|(x, y, e)| {
                (
                    vec![format!("{x:e}"), format!("{y:e}"), e.clone()],
                    Verdict::Fail,
                )
            })
            .collect(),
    };
    let caption = args
        .svg
        .as_ref()
        .map_or("map".into(), |p| p.display().to_string());
    Report {
        title: format!("tabor map: {title}"),
        summary,
        figures: vec![Figure { caption, svg }],
        table,
    }
    .write(html)?;
    println!(
        "wrote {} ({n_computed} of {requested} points, {seconds:.1} s){}, {}",
        args.out.display(),
        args.svg
            .as_ref()
            .map_or(String::new(), |p| format!(", {}", p.display())),
        html.display()
    );
    if let Some((x, y, e)) = failures.first() {
        return Err(JobError::Solver(format!(
            "{} of {requested} points failed, the first at {} = {x:e}, {} = {y:e}: {e} (the others are in {})",
            failures.len(),
            spec.x.axis.column(),
            spec.y.axis.column(),
            args.out.display()
        )));
    }
    if outcome.cancelled {
        return Err(JobError::Interrupted(format!(
            "interrupted after {n_computed} of {requested} points (the finished rows kept in {})",
            args.out.display()
        )));
    }
    Ok(())
}
