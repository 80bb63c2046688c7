//! The parts of `tabor figure plate`, in the order they run: each solves,
//! writes its CSV and SVG, and adds its numbers to the report.

use std::fmt::Write;
use std::path::Path;

use super::draw::{self, dashed, draw, line, markers, Plot};
use super::macro_parts::{limit_part, macro_part, profiles_part};
use super::master::{self, Master};
use super::points::{solve_all, Done, Point};
use super::study::{self, map_lambda_d, where_bending_matters, MAP_LAMBDA_E};
use crate::exit::JobError;
use crate::output::write_csv;
use crate::reproduce::Progress;

/// Where and how the parts run.
pub struct Context<'a> {
    /// Output directory.
    pub dir: &'a Path,
    /// Threads.
    pub jobs: usize,
    /// Progress bar and Ctrl-C.
    pub progress: &'a Progress<'a>,
}

/// Every part; stops (`Ok`) after the first one Ctrl-C interrupted.
///
/// # Errors
/// [`JobError`] for unwritable output or unreadable data.
pub fn all(ctx: &Context, report: &mut String) -> Result<(), JobError> {
    let stopped = || ctx.progress.stop.is_cancelled();
    ctx.progress.bar.set_message("membrane master curve");
    let master = Master::new(&solve_all(&master::grid(), ctx.jobs, ctx.progress)?);
    let rows = master
        .points
        .iter()
        .map(|&(l, f)| MasterRow { lambda: l, f_c: f });
    write_csv(&ctx.dir.join("master.csv"), rows)?;
    if stopped() {
        return Ok(());
    }
    ctx.progress.bar.set_message("plate study and map");
    let (collapse_weight, map) = study_part(ctx, &master, report)?;
    if stopped() {
        return Ok(());
    }
    ctx.progress.bar.set_message("macro plate");
    macro_part(ctx, &map, report)?;
    if stopped() {
        return Ok(());
    }
    ctx.progress.bar.set_message("micro → macro");
    limit_part(ctx, report)?;
    if stopped() {
        return Ok(());
    }
    ctx.progress.bar.set_message("profiles");
    profiles_part(ctx, &master, report)?;
    if stopped() {
        return Ok(());
    }
    ctx.progress.bar.set_message("graphene");
    super::tips::graphene_part(ctx, &master, collapse_weight, report)
}

#[derive(serde::Serialize)]
struct MasterRow {
    lambda: f64,
    f_c: f64,
}

/// One computed point of the study, as written.
#[derive(serde::Serialize)]
struct StudyRow {
    lambda_e: f64,
    lambda_t: f64,
    lambda_p: f64,
    rf_bar: f64,
    d_bar: f64,
    lambda_d: f64,
    lambda_membrane: f64,
    lambda_c1: f64,
    lambda_fitted: f64,
    f_c: f64,
    f_c_error: f64,
    failure: String,
}

/// The map's rows: λ_E and `(λ_D, F_c)` (used by the later parts).
pub type MapRows = Vec<(f64, Vec<(f64, f64)>)>;

/// The study: collapse on λ(c), the fitted c, the map, F_c against λ_D.
/// Returns the fitted weight and the map's rows.
fn study_part(
    ctx: &Context,
    master: &Master,
    report: &mut String,
) -> Result<(f64, MapRows), JobError> {
    let mut points = study::map_points();
    points.extend(study::combination_points());
    let done = solve_all(&points, ctx.jobs, ctx.progress)?;
    let collapse = study::collapse(master, &done);
    let c = collapse.fitted.0;
    let rows = done.iter().map(|d| {
        let l = d.point.lambdas();
        let (f, e, failure) = match &d.outcome {
            Some(Ok((f, e))) => (*f, *e, String::new()),
            Some(Err(msg)) => (f64::NAN, f64::NAN, msg.clone()),
            None => (f64::NAN, f64::NAN, "not run (interrupted)".into()),
        };
        StudyRow {
            lambda_e: l.lambda_e,
            lambda_t: l.lambda_t,
            lambda_p: l.lambda_p,
            rf_bar: d.point.input.rf_bar,
            d_bar: d.point.bending.unwrap_or(0.0),
            lambda_d: l.lambda_d,
            lambda_membrane: l.membrane_lambda(),
            lambda_c1: l.lambda(1.0),
            lambda_fitted: l.lambda(c),
            f_c: f,
            f_c_error: e,
            failure,
        }
    });
    write_csv(&ctx.dir.join("plate_study.csv"), rows)?;
    let failed = done
        .iter()
        .filter(|d| matches!(d.outcome, Some(Err(_))))
        .count();
    let plates: Vec<&Done> = done.iter().filter(|d| d.point.bending.is_some()).collect();
    let _ = writeln!(
        report,
        "## The collapse on the combined λ\n\n{} plates and {} membranes ({} failed, {} not run); spread of F_c around the membrane's master curve F_c(λ) (𝓡_f = 100, `master.csv`):\n",
        plates.len(),
        done.len() - plates.len(),
        failed,
        done.iter().filter(|d| d.outcome.is_none()).count()
    );
    let _ = writeln!(report, "| points on | spread |\n|---|---|");
    let _ = writeln!(
        report,
        "| membranes on λ (4.18) (the paper's own spread) | {} |",
        collapse.membranes.text()
    );
    let _ = writeln!(
        report,
        "| plates on the membrane's λ (bending ignored) | {} |",
        collapse.ignored.text()
    );
    let _ = writeln!(
        report,
        "| plates on λ(c = 1) (derived) | {} |",
        collapse.derived.text()
    );
    let _ = writeln!(
        report,
        "| plates on λ(c = {c:.3}) (fitted) | {} |\n",
        collapse.fitted.1.text()
    );
    for (file, title, weight) in [
        ("plate_collapse.svg", "Micro plate F_c on λ(c = 1)", 1.0),
        (
            "plate_collapse_fitted.svg",
            "Micro plate F_c on λ(c fitted)",
            c,
        ),
    ] {
        collapse_plot(ctx.dir, (file, title), &plates, weight, master)?;
    }
    let map = study::map_rows(&done);
    map_part(ctx.dir, &map, master, report)?;
    Ok((c, map))
}

/// Markers of the plates on λ(weight), by decade of λ_D, over the master curve.
fn collapse_plot(
    dir: &Path,
    (file, title): (&str, &str),
    plates: &[&Done],
    weight: f64,
    master: &Master,
) -> Result<(), JobError> {
    let classes = [
        (0.0, 0.1),
        (0.1, 1.0),
        (1.0, 10.0),
        (10.0, 100.0),
        (100.0, f64::INFINITY),
    ];
    let mut series: Vec<_> = classes
        .iter()
        .enumerate()
        .map(|(k, &(lo, hi))| {
            let inside: Vec<&Done> = plates
                .iter()
                .copied()
                .filter(|d| (lo..hi).contains(&d.point.lambdas().lambda_d))
                .collect();
            markers(
                format!("λ_D in [{lo}, {hi})"),
                study::on_lambda(&inside, weight),
                k,
            )
        })
        .collect();
    series.push(line(
        "membrane F_c(λ), 𝓡_f = 100".into(),
        master.points.clone(),
        5,
    ));
    let label = format!("λ(c), c = {weight:.3}: (4.18) with 1/λ_T + c/λ_D");
    let plot = Plot {
        file,
        title,
        x_label: &label,
        y_label: "F_c / (πγR_s)",
        x_log: true,
        limits: true,
    };
    draw(dir, &plot, &series)
}

/// F_c against λ_D per λ_E, the map, and where bending matters.
fn map_part(
    dir: &Path,
    map: &MapRows,
    master: &Master,
    report: &mut String,
) -> Result<(), JobError> {
    let mut series = Vec::new();
    for (k, (le, row)) in map.iter().enumerate() {
        series.push(line(format!("λ_E = {le:.3}"), row.clone(), k));
        if let (Some(f_m), Some(first), Some(last)) = (master.at(*le), row.first(), row.last()) {
            series.push(dashed(
                String::new(),
                vec![(first.0, f_m), (last.0, f_m)],
                k,
            ));
        }
    }
    let plot = Plot {
        file: "plate_fc_vs_lambda_d.svg",
        title: "Micro plate F_c against λ_D (𝓡_f = 100; dashed: the membrane)",
        x_label: "λ_D = γR_s²/D = λ_E²/D̄",
        y_label: "F_c / (πγR_s)",
        x_log: true,
        limits: true,
    };
    draw(dir, &plot, &series)?;
    let lds = map_lambda_d();
    let value: Vec<Vec<f64>> = lds
        .iter()
        .map(|&ld| {
            map.iter()
                .map(|(_, row)| {
                    let same = |p: &&(f64, f64)| (p.0 / ld - 1.0).abs() < 1e-9;
                    row.iter().find(same).map_or(f64::NAN, |p| p.1)
                })
                .collect()
        })
        .collect();
    let lambda: Vec<Vec<f64>> = lds
        .iter()
        .map(|&ld| {
            MAP_LAMBDA_E
                .iter()
                .map(|&le| {
                    Point::new(le, f64::INFINITY, 100.0, Some(le * le / ld))
                        .lambdas()
                        .lambda(1.0)
                })
                .collect()
        })
        .collect();
    draw::map(dir, (&MAP_LAMBDA_E, &lds), &value, &lambda)?;
    let _ = writeln!(
        report,
        "## Where bending matters (𝓡_f = 100, no pretension)\n\nThe largest λ_D at which the plate's F_c differs from the membrane's by 1 % and 10 % (`plate_fc_vs_lambda_d.svg`, `plate_map.svg`):\n\n| λ_E | membrane F_c | F_c at the smallest λ_D | min F_c (at λ_D) | λ_D at 1 % | λ_D at 10 % |\n|---|---|---|---|---|---|"
    );
    let (mut one_percent, mut ten_percent) = (Vec::new(), Vec::new());
    for (le, row) in map {
        let Some(f_m) = master.at(*le) else { continue };
        let min =
            row.iter().copied().fold(
                (f64::NAN, f64::INFINITY),
                |a, p| if p.1 < a.1 { p } else { a },
            );
        let at = |fr: f64| {
            where_bending_matters(row, f_m, fr).map_or("—".into(), |x| format!("{x:.3}"))
        };
        let _ = writeln!(
            report,
            "| {le:.3} | {f_m:.5} | {:.5} | {:.5} ({:.3}) | {} | {} |",
            row.first().map_or(f64::NAN, |p| p.1),
            min.1,
            min.0,
            at(0.01),
            at(0.1)
        );
        for (fraction, curve) in [(0.01, &mut one_percent), (0.1, &mut ten_percent)] {
            if let Some(x) = where_bending_matters(row, f_m, fraction) {
                curve.push((*le, x.log10()));
            }
        }
    }
    let plot = Plot {
        file: "plate_bending_matters.svg",
        title: "Where bending changes F_c by 1 % and 10 % (𝓡_f = 100)",
        x_label: "λ_E",
        y_label: "log₁₀ λ_D below which F_c changes more",
        x_log: true,
        limits: false,
    };
    draw(
        dir,
        &plot,
        &[
            line("1 % change of F_c".into(), one_percent, 0),
            line("10 % change".into(), ten_percent, 1),
        ],
    )
}
