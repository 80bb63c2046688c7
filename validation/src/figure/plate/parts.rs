//! The parts of `tabor figure plate`, in the order they run: each solves,
//! writes its CSV and SVG, and adds its numbers to the report.

use std::fmt::Write;
use std::path::Path;

use rayon::prelude::*;

use super::draw::{self, dashed, draw, line, markers, Plot};
use super::macro_plate::{self, decade_rates, limit_alpha, limit_macro, limit_point, MacroRow};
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
    let rows = master.points.iter().map(|&(l, f)| MasterRow { lambda: l, f_c: f });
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
        "## The collapse on the combined λ\n\n{} plates and {} membranes ({} failed); spread of F_c around the membrane's master curve F_c(λ) (𝓡_f = 100, `master.csv`):\n",
        plates.len(),
        done.len() - plates.len(),
        failed
    );
    let _ = writeln!(report, "| points on | spread |\n|---|---|");
    let _ = writeln!(report, "| membranes on λ (4.18) (the paper's own spread) | {} |", collapse.membranes.text());
    let _ = writeln!(report, "| plates on the membrane's λ (bending ignored) | {} |", collapse.ignored.text());
    let _ = writeln!(report, "| plates on λ(c = 1) (derived) | {} |", collapse.derived.text());
    let _ = writeln!(report, "| plates on λ(c = {c:.3}) (fitted) | {} |\n", collapse.fitted.1.text());
    for (file, title, weight) in [
        ("plate_collapse.svg", "Micro plate F_c on λ(c = 1)", 1.0),
        ("plate_collapse_fitted.svg", "Micro plate F_c on λ(c fitted)", c),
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
    let classes = [(0.0, 0.1), (0.1, 1.0), (1.0, 10.0), (10.0, 100.0), (100.0, f64::INFINITY)];
    let mut series: Vec<_> = classes
        .iter()
        .enumerate()
        .map(|(k, &(lo, hi))| {
            let inside: Vec<&Done> = plates
                .iter()
                .copied()
                .filter(|d| (lo..hi).contains(&d.point.lambdas().lambda_d))
                .collect();
            markers(format!("λ_D in [{lo}, {hi})"), study::on_lambda(&inside, weight), k)
        })
        .collect();
    series.push(line("membrane F_c(λ), 𝓡_f = 100".into(), master.points.clone(), 5));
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
fn map_part(dir: &Path, map: &MapRows, master: &Master, report: &mut String) -> Result<(), JobError> {
    let mut series = Vec::new();
    for (k, (le, row)) in map.iter().enumerate() {
        series.push(line(format!("λ_E = {le:.3}"), row.clone(), k));
        if let (Some(f_m), Some(first), Some(last)) = (master.at(*le), row.first(), row.last()) {
            series.push(dashed(String::new(), vec![(first.0, f_m), (last.0, f_m)], k));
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
        .map(|&ld| MAP_LAMBDA_E.iter().map(|&le| Point::new(le, f64::INFINITY, 100.0, Some(le * le / ld)).lambdas().lambda(1.0)).collect())
        .collect();
    draw::map(dir, (&MAP_LAMBDA_E, &lds), &value, &lambda)?;
    let _ = writeln!(
        report,
        "## Where bending matters (𝓡_f = 100, no pretension)\n\nThe largest λ_D at which the plate's F_c differs from the membrane's by 1 % and 10 % (`plate_fc_vs_lambda_d.svg`, `plate_map.svg`):\n\n| λ_E | membrane F_c | F_c at the smallest λ_D | min F_c (at λ_D) | λ_D at 1 % | λ_D at 10 % |\n|---|---|---|---|---|---|"
    );
    let (mut one_percent, mut ten_percent) = (Vec::new(), Vec::new());
    for (le, row) in map {
        let Some(f_m) = master.at(*le) else { continue };
        let min = row.iter().copied().fold((f64::NAN, f64::INFINITY), |a, p| if p.1 < a.1 { p } else { a });
        let at = |fr: f64| where_bending_matters(row, f_m, fr).map_or("—".into(), |x| format!("{x:.3}"));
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
    draw(dir, &plot, &[line("1 % change of F_c".into(), one_percent, 0), line("10 % change".into(), ten_percent, 1)])
}

/// The macro plate against κ̂, with the micro rows of the map on κ̂ = √(2λ_D).
fn macro_part(ctx: &Context, map: &MapRows, report: &mut String) -> Result<(), JobError> {
    ctx.progress.bar.inc_length(macro_plate::KAPPAS.len() as u64);
    let rows: Vec<MacroRow> = macro_plate::KAPPAS
        .par_iter()
        .map(|&k| {
            let row = macro_plate::macro_row(k);
            ctx.progress.tick();
            row
        })
        .collect();
    write_csv(&ctx.dir.join("plate_macro_kappa.csv"), &rows)?;
    let _ = writeln!(
        report,
        "## The macro plate against κ̂ = √(2λ_D)\n\nλ_E = 1, 𝓡_f = 100 (F_c depends on κ̂ alone to 1e-4 there); FvK: with stretching, linear: `PlateJkr` (α < 0.95):\n\n| κ̂ | FvK F_c | A_c/R̄_f | linear F_c | α_c | 1 − 2.35/κ̂ |\n|---|---|---|---|---|---|"
    );
    for r in &rows {
        let _ = writeln!(
            report,
            "| {} | {:.5} | {:.4} | {:.5} | {:.3} | {:.5} |",
            r.kappa,
            r.f_c_fvk,
            r.alpha_c_fvk,
            r.f_c_linear,
            r.alpha_c_linear,
            1.0 - 2.35 / r.kappa
        );
    }
    let pick = |f: fn(&MacroRow) -> f64| -> Vec<(f64, f64)> {
        rows.iter().filter(|r| f(r).is_finite()).map(|r| (r.kappa, f(r))).collect()
    };
    let mut series = vec![
        line("macro FvK plate".into(), pick(|r| r.f_c_fvk), 0),
        markers("macro linear plate (no stretching)".into(), pick(|r| r.f_c_linear), 1),
        dashed(
            "1 − 2.35/κ̂".into(),
            rows.iter().filter(|r| r.kappa >= 10.0).map(|r| (r.kappa, 1.0 - 2.35 / r.kappa)).collect(),
            2,
        ),
    ];
    for (k, (le, row)) in map.iter().step_by(2).enumerate() {
        let on_kappa = row.iter().map(|&(ld, f)| ((2.0 * ld).sqrt(), f)).collect();
        series.push(line(format!("micro, λ_E = {le:.3}"), on_kappa, 3 + k));
    }
    let plot = Plot {
        file: "plate_macro_kappa.svg",
        title: "Pull-off against κ̂ = R_s√(2γ/D) (𝓡_f = 100)",
        x_label: "κ̂ = √(2λ_D)",
        y_label: "F_c / (πγR_s)",
        x_log: true,
        limits: true,
    };
    draw(ctx.dir, &plot, &series)
}

#[derive(serde::Serialize)]
struct LimitRow {
    kappa: f64,
    lambda_e: f64,
    rf_bar: f64,
    d_bar: f64,
    f_c_micro: f64,
    f_c_macro: f64,
    gap: f64,
}

/// The κ̂ and λ_E levels of the micro → macro runs (Γ = 0.05, α: 𝓡_f = 30 at λ_E = 1).
pub const LIMIT_KAPPAS: [f64; 3] = [100.0, 10.0, 1.5];
/// The λ_E levels (half decades; the micro plate's pull-off does not
/// converge at λ_E = 100 on these meshes).
pub const LIMIT_LAMBDA_E: [f64; 4] = [1.0, 3.162_278, 10.0, 31.622_78];

/// Micro → macro at fixed Γ, α, κ̂.
fn limit_part(ctx: &Context, report: &mut String) -> Result<(), JobError> {
    let alpha = limit_alpha();
    let points: Vec<Point> = LIMIT_KAPPAS
        .iter()
        .flat_map(|&k| LIMIT_LAMBDA_E.map(|le| limit_point(le, alpha, k)))
        .collect();
    let done = solve_all(&points, ctx.jobs, ctx.progress)?;
    let macros: Vec<Result<(f64, f64), JobError>> =
        LIMIT_KAPPAS.par_iter().map(|&k| limit_macro(alpha, k)).collect();
    let _ = writeln!(
        report,
        "## Micro → macro (Γ = 0.05, α = {alpha:.4}, 𝓡_f = 30√λ_E, D̄ = 2λ_E²/κ̂²)\n\n| κ̂ | macro F_c | micro F_c at λ_E = 1, 3.16, 10, 31.6 | gap micro − macro | log₁₀ ratio per half decade ×2 (1 = gap ∝ 1/λ_E) |\n|---|---|---|---|---|"
    );
    let mut rows = Vec::new();
    for (i, &k) in LIMIT_KAPPAS.iter().enumerate() {
        let f: Vec<f64> = (0..LIMIT_LAMBDA_E.len())
            .map(|j| done[i * LIMIT_LAMBDA_E.len() + j].f_c().unwrap_or(f64::NAN))
            .collect();
        let m = match &macros[i] {
            Ok((f, _)) => *f,
            Err(e) => {
                let _ = writeln!(report, "| {k} | none: {e} | | | |");
                f64::NAN
            }
        };
        let gaps: Vec<f64> = f.iter().map(|x| x - m).collect();
        let rates: Vec<String> = decade_rates(&gaps).iter().map(|r| format!("{:.2}", 2.0 * r)).collect();
        let fmt = |v: &[f64]| v.iter().map(|x| format!("{x:.5}")).collect::<Vec<_>>().join(", ");
        let _ = writeln!(report, "| {k} | {m:.5} | {} | {} | {} |", fmt(&f), fmt(&gaps), rates.join(", "));
        for (j, &le) in LIMIT_LAMBDA_E.iter().enumerate() {
            let p = done[i * LIMIT_LAMBDA_E.len() + j].point;
            rows.push(LimitRow {
                kappa: k,
                lambda_e: le,
                rf_bar: p.input.rf_bar,
                d_bar: p.bending.unwrap_or(f64::NAN),
                f_c_micro: f[j],
                f_c_macro: m,
                gap: gaps[j],
            });
        }
    }
    report.push('\n');
    write_csv(&ctx.dir.join("plate_micro_macro.csv"), rows)
}

/// The pull-off profiles of a plate (λ_E = 1, D̄ = 1) and the membrane of
/// the same λ(1) (λ_E = λ).
fn profiles_part(ctx: &Context, master: &Master, report: &mut String) -> Result<(), JobError> {
    let plate = Point::new(1.0, f64::INFINITY, 100.0, Some(1.0));
    let lambda = plate.lambdas().lambda(1.0);
    let membrane = Point::new(lambda, f64::INFINITY, 100.0, None);
    let solved: Vec<_> = [plate, membrane].par_iter().map(Point::pull_off).collect();
    let mut series = Vec::new();
    let mut rows = Vec::new();
    for (k, (result, name)) in solved.into_iter().zip(["plate λ_E = 1, D̄ = 1", "membrane λ_E = λ"]).enumerate() {
        let (pull, profile) = result?;
        let _ = writeln!(report, "* {name} (λ = {lambda:.4}): F_c = {:.5} ± {:.1e}, Δ_c = {:.3}, W(0) = {:.3}", pull.f_c, pull.f_c_error, pull.delta_c, profile.first().map_or(f64::NAN, |p| p.1));
        rows.extend(profile.iter().map(|&(r, w)| ProfileRow { structure: name.into(), r, w, gap: pull.delta_c + 0.5 * r * r - w }));
        series.push(line(format!("{name}: F_c = {:.3}", pull.f_c), profile, k));
    }
    let _ = writeln!(report, "* the master curve at that λ: {:.5}\n", master.at(lambda).unwrap_or(f64::NAN));
    write_csv(&ctx.dir.join("plate_profiles.csv"), rows)?;
    let title = format!("Deflection at pull-off, same λ = {lambda:.3} (𝓡_f = 100)");
    let plot = Plot {
        file: "plate_profiles.svg",
        title: &title,
        x_label: "R = r/√(z0R_s)",
        y_label: "W = w/z0",
        x_log: false,
        limits: false,
    };
    draw(ctx.dir, &plot, &series)
}

#[derive(serde::Serialize)]
struct ProfileRow {
    structure: String,
    r: f64,
    w: f64,
    gap: f64,
}
