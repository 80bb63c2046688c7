//! The graphene part of `tabor figure plate`: the main job's sphere with
//! one to five layers (both bounds of D) solved as plate and membrane, and
//! the Yu et al. tips of Fig 8b re-plotted on the bending-aware λ.

use std::fmt::Write;

use super::draw::{draw, line, markers, Plot};
use super::graphene::{sheets, tips, Layers, D1};
use super::master::Master;
use super::parts::Context;
use super::points::solve_all;
use crate::exit::JobError;
use crate::output::write_csv;

#[derive(serde::Serialize)]
struct SheetRow {
    layers: u32,
    bound: Layers,
    et: f64,
    d_joule: f64,
    lambda_e: f64,
    d_bar: f64,
    lambda_d: f64,
    kappa: f64,
    lambda_membrane: f64,
    lambda_c1: f64,
    f_c_membrane: f64,
    f_c_plate: f64,
    relative_change: f64,
}

#[derive(serde::Serialize)]
struct TipRow {
    group: u32,
    layers: f64,
    lambda: f64,
    lambda_d_slipping: f64,
    lambda_d_coupled: f64,
    lambda_slipping: f64,
    lambda_coupled: f64,
    f_c: f64,
}

/// Graphene on the main job's sphere and the Yu et al. tips.
///
/// # Errors
/// [`JobError`] for unreadable data or unwritable output.
pub fn graphene_part(
    ctx: &Context,
    master: &Master,
    weight: f64,
    report: &mut String,
) -> Result<(), JobError> {
    let sheets = sheets();
    let mut points = Vec::new();
    for s in &sheets {
        let (plate, membrane) = s.points()?;
        points.extend([plate, membrane]);
    }
    let done = solve_all(&points, ctx.jobs, ctx.progress)?;
    let _ = writeln!(
        report,
        "## Graphene on the main job's sphere (R_s = 400 nm, R_f = 2 µm, γ = 0.2125 J/m², z0 = 1 nm)\n\nD₁ = 1.4 eV = {D1:e} J; L layers: Et = L·340 N/m, D = L·D₁ (slipping) … L³·D₁ (coupled).\n\n| L | D | D/D₁ | λ_E | D̄ | λ_D | κ̂ | λ (4.18) | λ(c=1) | F_c membrane | F_c plate | change |\n|---|---|---|---|---|---|---|---|---|---|---|---|"
    );
    let mut rows = Vec::new();
    for (k, s) in sheets.iter().enumerate() {
        let (plate, membrane) = (&done[2 * k], &done[2 * k + 1]);
        let l = plate.point.lambdas();
        let (fp, fm) = (
            plate.f_c().unwrap_or(f64::NAN),
            membrane.f_c().unwrap_or(f64::NAN),
        );
        let row = SheetRow {
            layers: s.layers,
            bound: s.bound,
            et: s.si.et,
            d_joule: s.d,
            lambda_e: l.lambda_e,
            d_bar: plate.point.bending.unwrap_or(f64::NAN),
            lambda_d: s.lambda_d(),
            kappa: (2.0 * s.lambda_d()).sqrt(),
            lambda_membrane: l.membrane_lambda(),
            lambda_c1: l.lambda(1.0),
            f_c_membrane: fm,
            f_c_plate: fp,
            relative_change: fp / fm - 1.0,
        };
        let _ = writeln!(
            report,
            "| {} | {:?} | {} | {:.3} | {:.2e} | {:.4e} | {:.1} | {:.4} | {:.4} | {:.6} | {:.6} | {:+.2e} |",
            row.layers,
            row.bound,
            row.d_joule / D1,
            row.lambda_e,
            row.d_bar,
            row.lambda_d,
            row.kappa,
            row.lambda_membrane,
            row.lambda_c1,
            fm,
            fp,
            row.relative_change
        );
        rows.push(row);
    }
    write_csv(&ctx.dir.join("plate_graphene.csv"), rows)?;
    yu_part(ctx, master, weight, report)
}

/// The Yu et al. tips: λ_D per group and Fig 8b on the bending-aware λ.
fn yu_part(
    ctx: &Context,
    master: &Master,
    weight: f64,
    report: &mut String,
) -> Result<(), JobError> {
    let tips = tips()?;
    let _ = writeln!(
        report,
        "\n## The Yu et al. tips (Fig 8b, {} measurements)\n\n| group | layers | λ (4.18) | λ_T | λ_D slipping | λ_D coupled | largest λ shift, coupled, c = 1 |\n|---|---|---|---|---|---|---|",
        tips.len()
    );
    let range = |v: Vec<f64>| {
        let (lo, hi) = v
            .iter()
            .fold((f64::INFINITY, 0.0f64), |(a, b), &x| (a.min(x), b.max(x)));
        format!("{lo:.3}–{hi:.3}")
    };
    for g in 1..=6 {
        let group: Vec<_> = tips.iter().filter(|t| t.group == g).collect();
        if group.is_empty() {
            continue;
        }
        let shift = group
            .iter()
            .map(|t| 1.0 - t.lambdas[1].lambda(1.0) / t.lambdas[1].membrane_lambda())
            .fold(0.0, f64::max);
        let _ = writeln!(
            report,
            "| {g} | {} | {} | {} | {} | {} | {:.2e} |",
            group[0].layers,
            range(
                group
                    .iter()
                    .map(|t| t.lambdas[0].membrane_lambda())
                    .collect()
            ),
            range(group.iter().map(|t| t.lambdas[0].lambda_t).collect()),
            range(group.iter().map(|t| t.lambdas[0].lambda_d).collect()),
            range(group.iter().map(|t| t.lambdas[1].lambda_d).collect()),
            shift
        );
    }
    let on = |f: &dyn Fn(&super::graphene::Tip) -> f64| -> Vec<(f64, f64)> {
        tips.iter().map(|t| (f(t), t.f_c)).collect()
    };
    let membrane = on(&|t| t.lambdas[0].membrane_lambda());
    let slipping = on(&|t| t.lambdas[0].lambda(1.0));
    let coupled = on(&|t| t.lambdas[1].lambda(1.0));
    let coupled_fit = on(&|t| t.lambdas[1].lambda(weight));
    let _ = writeln!(
        report,
        "\nDistance of the measured F_c to the master curve:\n"
    );
    for (name, pts) in [
        ("λ (4.18)", &membrane),
        ("λ(c = 1), D slipping", &slipping),
        ("λ(c = 1), D coupled", &coupled),
        ("λ(c fitted), D coupled", &coupled_fit),
    ] {
        let _ = writeln!(report, "* on {name}: {}", master.spread(pts).text());
    }
    let rows = tips.iter().map(|t| TipRow {
        group: t.group,
        layers: t.layers,
        lambda: t.lambdas[0].membrane_lambda(),
        lambda_d_slipping: t.lambdas[0].lambda_d,
        lambda_d_coupled: t.lambdas[1].lambda_d,
        lambda_slipping: t.lambdas[0].lambda(1.0),
        lambda_coupled: t.lambdas[1].lambda(1.0),
        f_c: t.f_c,
    });
    write_csv(&ctx.dir.join("plate_yu_tips.csv"), rows)?;
    let every = |p: &[(f64, f64)]| p.iter().copied().step_by(5).collect::<Vec<_>>();
    let series = [
        markers("Yu et al. on λ (4.18)".into(), every(&membrane), 0),
        markers("on λ(c = 1), D = L³D₁".into(), every(&coupled), 1),
        line(
            "membrane F_c(λ), 𝓡_f = 100".into(),
            master.points.clone(),
            5,
        ),
    ];
    let plot = Plot {
        file: "plate_fig8b_bending.svg",
        title: "Fig 8b on the bending-aware λ (shift < 1 %: the sets coincide)",
        x_label: "λ",
        y_label: "F_c / (πγR_s)",
        x_log: true,
        limits: true,
    };
    draw(ctx.dir, &plot, &series)
}
