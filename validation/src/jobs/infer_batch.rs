//! `tabor infer --batch FILE.csv --out FILE.csv [--svg FILE.svg]`: one
//! inversion per measurement ([`crate::infer_csv`]), streamed to a CSV that
//! replaces its target only at the end (finished or interrupted: the rows
//! done are kept; a batch stopped before its first row leaves the target
//! as it was), the group summary on stdout, an SVG of the unknown
//! against λ, and an HTML report (the group table and the SVG inline).

use std::path::Path;

use tabor_models::app::infer::Field;
use tabor_models::app::{self, BatchOutcome, BatchRow, BatchSpec};

use crate::exit::JobError;
use crate::figure::html::{Figure, Report, Table, Verdict};
use crate::infer_input::RawInfer;
use crate::interrupt;
use crate::jobs::pulloff::print_json;
use crate::naming::Naming;
use crate::output::{check_writable, CsvOut};
use crate::plot::{self, Axes, Series, Style};

/// The files of a batch.
pub struct Files<'a> {
    /// The measurements.
    pub batch: &'a Path,
    /// The CSV output (required).
    pub out: Option<&'a Path>,
    /// The SVG output.
    pub svg: Option<&'a Path>,
    /// The HTML report (default: `out` with the extension `.html`).
    pub html: Option<&'a Path>,
}

/// Run the batch.
///
/// # Errors
/// [`JobError::Input`] for bad input (flags, the file, unwritable outputs:
/// all before any solve); [`JobError::Solver`] if some rows failed (the
/// others are written); [`JobError::Interrupted`] after Ctrl-C.
pub fn run(raw: &RawInfer, files: &Files, json: bool) -> Result<(), JobError> {
    if raw.force.is_some() {
        return Err(JobError::Input(
            "--force and --batch cannot be combined: the forces come from the file".into(),
        ));
    }
    let Some(out) = files.out else {
        return Err(JobError::Input(
            "--out FILE.csv is required with --batch".into(),
        ));
    };
    let spec = raw.resolve(Naming::Cli, false)?;
    let given: Vec<Field> = raw.values.iter().map(|(f, _)| *f).collect();
    let measurements = crate::infer_csv::read(files.batch, spec.unknown, &spec.known, &given)?;
    check_writable(out, Some("--out"))?;
    if let Some(svg) = files.svg {
        check_writable(svg, Some("--svg"))?;
    }
    let html = files
        .html
        .map_or_else(|| out.with_extension("html"), Path::to_path_buf);
    check_writable(&html, Some("--html"))?;
    let name = spec.unknown.field().name();
    let mut file = CsvOut::create(out, Some("--out"))?;
    let header = [
        "index",
        "group",
        "force_N",
        name,
        &format!("{name}_error"),
        "gamma_dmt",
        "gamma_jkr",
        "lambda",
        "F_c",
        "F_c_error",
        "regime",
        &format!("{name}_assumed"),
        "error",
    ];
    file.row(&header)?;
    let total = measurements.len();
    let stoppable = interrupt::Stoppable::begin();
    let bar = indicatif::ProgressBar::new(total as u64);
    let mut write_error = None;
    let mut write = |row: &BatchRow| {
        let record = (
            row.index,
            &row.group,
            row.force,
            row.value,
            row.value_error,
            row.gamma_dmt,
            row.gamma_jkr,
            row.lambda,
            row.f_c,
            row.f_c_error,
            row.regime,
            row.assumed,
            row.error.as_deref().unwrap_or(""),
        );
        if let Err(e) = file.row(&record).and_then(|()| file.flush()) {
            write_error.get_or_insert(e);
        }
        bar.inc(1);
        if let Some(e) = &row.error {
            bar.suspend(|| eprintln!("row {} (line {}): {e}", row.index, row.index + 2));
        }
    };
    let batch = BatchSpec {
        unknown: spec.unknown,
        law: &spec.law,
        tolerance: spec.tolerance,
        bending_stiffness: spec.bending_stiffness,
    };
    let started = std::time::Instant::now();
    let outcome = app::infer_batch(&measurements, &batch, interrupt::token(), &mut write)?;
    bar.finish_and_clear();
    drop(stoppable);
    if let Some(e) = write_error {
        return Err(e);
    }
    if outcome.rows.is_empty() {
        return Err(JobError::Interrupted(format!(
            "interrupted before the first row; {} left as it was",
            out.display()
        )));
    }
    file.commit()?;
    let svg = match files.svg {
        Some(svg) => svg.to_path_buf(),
        // Drawn for the report only.
        None => std::env::temp_dir().join(format!("tabor-infer-{}.svg", std::process::id())),
    };
    draw(&svg, &outcome, name).map_err(JobError::Output)?;
    let figure = std::fs::read_to_string(&svg)
        .map_err(|e| JobError::Output(format!("{}: {e}", svg.display())));
    if files.svg.is_none() {
        let _ = std::fs::remove_file(&svg);
    }
    let figure = Figure {
        caption: files
            .svg
            .map_or("the inferred values against λ".into(), |p| {
                p.display().to_string()
            }),
        svg: figure?,
    };
    html_report(&outcome, (name, started), figure).write(&html)?;
    report(&outcome, (name, out, started), json)?;
    let failed = outcome.rows.iter().filter(|r| r.error.is_some()).count();
    if outcome.cancelled {
        return Err(JobError::Interrupted(format!(
            "interrupted after {} of {total} rows (kept in {})",
            outcome.rows.len(),
            out.display()
        )));
    }
    if failed > 0 {
        return Err(JobError::Solver(format!(
            "{failed} of {total} rows failed (their `error` column in {} says why)",
            out.display()
        )));
    }
    Ok(())
}

/// Print the group summary (a table, or one JSON object).
fn report(
    outcome: &BatchOutcome,
    (name, out, started): (&str, &Path, std::time::Instant),
    json: bool,
) -> Result<(), JobError> {
    if json {
        return print_json(&serde_json::json!({
            "unknown": name,
            "out": out.display().to_string(),
            "rows": outcome.rows.len(),
            "failed": outcome.rows.iter().filter(|r| r.error.is_some()).count(),
            "pull_offs": outcome.pull_offs,
            "seconds": started.elapsed().as_secs_f64(),
            "groups": outcome.groups,
        }));
    }
    println!(
        "{:>8} {:>5} {:>12} {:>10} {:>10} {:>10} {:>10} {:>8} {:>7}",
        "group", "rows", name, "spread", "assumed", "DMT", "JKR", "lambda", "F_c"
    );
    for g in &outcome.groups {
        let assumed = g.assumed.map_or("-".to_string(), |a| format!("{a:.4}"));
        println!(
            "{:>8} {:>5} {:>12.5} {:>10.5} {:>10} {:>10.5} {:>10.5} {:>8.3} {:>7.4}",
            g.group, g.rows, g.mean, g.spread, assumed, g.gamma_dmt, g.gamma_jkr, g.lambda, g.f_c
        );
    }
    println!(
        "wrote {} ({} rows, {} pull-offs, {:.1} s)",
        out.display(),
        outcome.rows.len(),
        outcome.pull_offs,
        started.elapsed().as_secs_f64()
    );
    Ok(())
}

/// The HTML page: what was run, the group table (the unknown's mean and
/// spread, the assumed value, the classical γ, λ and F_c), the figure.
fn html_report(
    outcome: &BatchOutcome,
    (name, started): (&str, std::time::Instant),
    figure: Figure,
) -> Report {
    let symbol = unknown_symbol(name);
    let failed: Vec<&BatchRow> = outcome.rows.iter().filter(|r| r.error.is_some()).collect();
    let mut summary = vec![format!(
        "{} rows, {} failed, {} pull-offs, {:.1} s{}",
        outcome.rows.len(),
        failed.len(),
        outcome.pull_offs,
        started.elapsed().as_secs_f64(),
        if outcome.cancelled {
            " (interrupted)"
        } else {
            ""
        }
    )];
    if let Some(first) = failed.first() {
        summary.push(format!(
            "first failure: row {} (line {}): {}",
            first.index,
            first.index + 2,
            first.error.as_deref().unwrap_or("")
        ));
    }
    summary.push(
        "γ_DMT = F/(2πR_s) and γ_JKR = F/(πR_s) invert the classical formulas for the same rows; \
         the spread is the standard deviation over the group's rows"
            .into(),
    );
    let table = Table {
        header: [
            "group",
            "rows",
            &format!("{symbol}, mean"),
            "spread",
            "assumed",
            "γ_DMT",
            "γ_JKR",
            "λ",
            "F_c / (πγR_s)",
        ]
        .map(String::from)
        .to_vec(),
        rows: outcome
            .groups
            .iter()
            .map(|g| {
                let cells = vec![
                    g.group.clone(),
                    g.rows.to_string(),
                    format!("{:.5}", g.mean),
                    format!("{:.5}", g.spread),
                    g.assumed.map_or("-".into(), |a| format!("{a:.4}")),
                    format!("{:.5}", g.gamma_dmt),
                    format!("{:.5}", g.gamma_jkr),
                    format!("{:.3}", g.lambda),
                    format!("{:.4}", g.f_c),
                ];
                (cells, Verdict::Plain)
            })
            .collect(),
    };
    Report {
        title: format!("tabor infer --batch: {symbol} from each pull-off force"),
        summary,
        figures: vec![figure],
        table,
    }
}

/// The unknown as the paper writes it.
fn unknown_symbol(name: &str) -> String {
    match name {
        "gamma" => "γ".into(),
        "et" => "Et".into(),
        "t_pre" => "T_pre".into(),
        other => other.into(),
    }
}

/// The SVG: each group's rows as markers (the unknown against λ, log λ),
/// its assumed value as a dashed line over the group's λ range.
fn draw(path: &Path, outcome: &BatchOutcome, name: &str) -> Result<(), String> {
    let symbol = unknown_symbol(name);
    let mut series = Vec::new();
    for (k, g) in outcome.groups.iter().enumerate() {
        let rows: Vec<&BatchRow> = outcome
            .rows
            .iter()
            .filter(|r| r.group == g.group && r.error.is_none())
            .collect();
        let points: Vec<(f64, f64)> = rows.iter().map(|r| (r.lambda, r.value)).collect();
        series.push(Series {
            label: format!("group {}: {:.4} ± {:.4}", g.group, g.mean, g.spread),
            segments: vec![points],
            style: Style::Markers,
            color: k,
        });
        if let Some(a) = g.assumed {
            let lo = rows.iter().map(|r| r.lambda).fold(f64::INFINITY, f64::min);
            let hi = rows
                .iter()
                .map(|r| r.lambda)
                .fold(f64::NEG_INFINITY, f64::max);
            // One grey legend entry for every group's dashed line.
            series.push(Series {
                label: format!("assumed {symbol} (dashed)"),
                segments: vec![vec![(lo, a), (hi, a)]],
                style: Style::Dashed,
                color: k,
            });
        }
    }
    let y_label = if name == "gamma" {
        "γ (J/m²)".to_string()
    } else {
        format!("{name} (N/m)")
    };
    let axes = Axes {
        title: &format!("{symbol} inferred from each pull-off force (full model)"),
        x_label: "Tabor parameter λ",
        y_label: &y_label,
        x_log: true,
        ..Default::default()
    };
    plot::line_plot(path, &axes, &series, &[])
}
