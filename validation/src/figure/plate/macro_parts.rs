//! The macro parts of `tabor figure plate`: the macro plate against κ̂
//! (with the micro rows of the map on κ̂), micro → macro at fixed macro
//! parameters, and the profiles at pull-off of a plate and a membrane of
//! the same λ.

use std::fmt::Write;

use rayon::prelude::*;

use super::draw::{dashed, draw, line, markers, Plot};
use super::macro_plate::{self, decade_rates, limit_alpha, limit_macro, limit_point, MacroRow};
use super::master::Master;
use super::parts::{Context, MapRows};
use super::points::{solve_all, Point};
use crate::exit::JobError;
use crate::output::write_csv;

/// The macro plate against κ̂, with the micro rows of the map on κ̂ = √(2λ_D).
pub fn macro_part(ctx: &Context, map: &MapRows, report: &mut String) -> Result<(), JobError> {
    ctx.progress
        .bar
        .inc_length(macro_plate::KAPPAS.len() as u64);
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
        rows.iter()
            .filter(|r| f(r).is_finite())
            .map(|r| (r.kappa, f(r)))
            .collect()
    };
    let mut series = vec![
        line("macro FvK plate".into(), pick(|r| r.f_c_fvk), 0),
        markers(
            "macro linear plate (no stretching)".into(),
            pick(|r| r.f_c_linear),
            1,
        ),
        dashed(
            "1 − 2.35/κ̂".into(),
            rows.iter()
                .filter(|r| r.kappa >= 10.0)
                .map(|r| (r.kappa, 1.0 - 2.35 / r.kappa))
                .collect(),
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
pub fn limit_part(ctx: &Context, report: &mut String) -> Result<(), JobError> {
    let alpha = limit_alpha();
    let points: Vec<Point> = LIMIT_KAPPAS
        .iter()
        .flat_map(|&k| LIMIT_LAMBDA_E.map(|le| limit_point(le, alpha, k)))
        .collect();
    let done = solve_all(&points, ctx.jobs, ctx.progress)?;
    let macros: Vec<Result<(f64, f64), JobError>> = LIMIT_KAPPAS
        .par_iter()
        .map(|&k| limit_macro(alpha, k))
        .collect();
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
        let rates: Vec<String> = decade_rates(&gaps)
            .iter()
            .map(|r| format!("{:.2}", 2.0 * r))
            .collect();
        let fmt = |v: &[f64]| {
            v.iter()
                .map(|x| format!("{x:.5}"))
                .collect::<Vec<_>>()
                .join(", ")
        };
        let _ = writeln!(
            report,
            "| {k} | {m:.5} | {} | {} | {} |",
            fmt(&f),
            fmt(&gaps),
            rates.join(", ")
        );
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
pub fn profiles_part(ctx: &Context, master: &Master, report: &mut String) -> Result<(), JobError> {
    let plate = Point::new(1.0, f64::INFINITY, 100.0, Some(1.0));
    let lambda = plate.lambdas().lambda(1.0);
    let membrane = Point::new(lambda, f64::INFINITY, 100.0, None);
    let solved: Vec<_> = [plate, membrane].par_iter().map(Point::pull_off).collect();
    let mut series = Vec::new();
    let mut rows = Vec::new();
    for (k, (result, name)) in solved
        .into_iter()
        .zip(["plate λ_E = 1, D̄ = 1", "membrane λ_E = λ"])
        .enumerate()
    {
        let (pull, profile) = result?;
        let _ = writeln!(
            report,
            "* {name} (λ = {lambda:.4}): F_c = {:.5} ± {:.1e}, Δ_c = {:.3}, W(0) = {:.3}",
            pull.f_c,
            pull.f_c_error,
            pull.delta_c,
            profile.first().map_or(f64::NAN, |p| p.1)
        );
        rows.extend(profile.iter().map(|&(r, w)| ProfileRow {
            structure: name.into(),
            r,
            w,
            gap: pull.delta_c + 0.5 * r * r - w,
        }));
        series.push(line(format!("{name}: F_c = {:.3}", pull.f_c), profile, k));
    }
    let _ = writeln!(
        report,
        "* the master curve at that λ: {:.5}\n",
        master.at(lambda).unwrap_or(f64::NAN)
    );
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
