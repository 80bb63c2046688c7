//! The limits beside the micro curves of Figs 4b/c and 6b/c: the rigid
//! (Bradley) curve against its closed form and the macro (JKR-type) curves
//! of 4c/6c against the authors' bvp5c runs.
//!
//! Tolerances:
//! * the rigid curve: the closed form 2[U(H+1) − U(H+1+𝓡_f²/2)] against their
//!   rectangle-rule sum over dR = 𝓡_f/n, whose error is O(dR²) ≈ 3e-4 of the
//!   peak: 1e-3 absolute;
//! * the macro F(Δ̄) on the stable branch (A ≥ A_c): our branch, dense (steps of
//!   2e-3 of A_max), interpolated at their Δ̄: 1e-4 absolute (their bvp5c at
//!   RelTol 1e-9; the interpolation dominates).

use tabor_models::bradley::rigid_force;
use tabor_models::jkr::{MacroInput, MacroProblem};
use tabor_models::traction::Lj39;

use super::curves::{col, interpolate, read};
use super::report::Row;
use crate::exit::JobError;
use crate::plot::{Series, Style};

/// Rigid-curve tolerance.
pub const RIGID_TOL: f64 = 1e-3;
/// Macro-curve tolerance.
pub const MACRO_TOL: f64 = 1e-4;

/// The rigid curve against `file` (`H,Delta,F`): `(row, ours, theirs)`.
///
/// # Errors
/// [`JobError::Input`] for unreadable data.
pub fn rigid_curve(figure: &str, file: &str) -> Result<(Row, Series), JobError> {
    let table = read(file)?;
    let (h, f) = (col(&table, file, "H")?, col(&table, file, "F")?);
    let ours: Vec<(f64, f64)> = h
        .iter()
        .map(|&h| (h, rigid_force(&Lj39, h + 1.0, 100.0)))
        .collect();
    let deviation = ours
        .iter()
        .zip(&f)
        .map(|(o, t)| (o.1 - t).abs())
        .fold(0.0, f64::max);
    let row = Row {
        figure: figure.into(),
        item: format!("{file}: rigid F(H), closed form"),
        ours: ours.iter().map(|p| p.1).fold(f64::NAN, f64::max),
        theirs: f.iter().copied().fold(f64::NAN, f64::max),
        deviation,
        tolerance: format!("{RIGID_TOL:.0e} absolute"),
        pass: deviation <= RIGID_TOL,
    };
    let series = Series {
        label: "rigid membrane (Bradley)".into(),
        segments: vec![ours],
        style: Style::Dashed,
        color: 9,
    };
    Ok((row, series))
}

/// The macro curve for Fig 4c/6c against `file` (`A_reconstructed,Delta_bar,F`).
///
/// # Errors
/// [`JobError`] for unreadable data or a failed branch.
pub fn macro_curve(
    figure: &str,
    file: &str,
    input: MacroInput,
    color: usize,
) -> Result<(Row, Vec<Series>), JobError> {
    let table = read(file)?;
    let (d, f) = (col(&table, file, "Delta_bar")?, col(&table, file, "F")?);
    let problem = MacroProblem::new(input, 400)?;
    let rs = problem.problem.model().inner.rs_bar;
    // Beyond the script's R̄_s/2.7: at large λ_E the peak lies further out.
    let a_max = rs / 1.2;
    let branch = problem.branch_with_step(a_max, 2e-3 * a_max)?;
    // Their samples after the peak (A ≥ A_c) against our dense stable branch
    // interpolated at their Δ̄.
    let peak = f
        .iter()
        .enumerate()
        .max_by(|a, b| a.1.total_cmp(b.1))
        .map_or(0, |m| m.0);
    let mut stable: Vec<(f64, f64)> = branch
        .points
        .iter()
        .filter(|p| p.stable)
        .map(|p| (p.delta, p.f))
        .collect();
    stable.sort_by(|a, b| a.0.total_cmp(&b.0));
    let deviation = (peak..d.len())
        .filter_map(|k| Some((interpolate(&stable, d[k])? - f[k]).abs()))
        .fold(0.0, f64::max);
    let row = Row {
        figure: figure.into(),
        item: format!("{file}: macro F(Delta_bar), stable part"),
        ours: branch.pull_off.f_c,
        theirs: f[peak],
        deviation,
        tolerance: format!("{MACRO_TOL:.0e} absolute"),
        pass: deviation <= MACRO_TOL && branch.pull_off.f_c >= f[peak] - 1e-9,
    };
    let all: Vec<(f64, f64)> = branch.points.iter().map(|p| (p.delta, p.f)).collect();
    let series = vec![
        Series {
            label: format!("macro, Γ = {:.3e}", input.gamma),
            segments: vec![all],
            style: Style::Dashed,
            color,
        },
        Series {
            label: "authors macro".into(),
            segments: vec![d
                .iter()
                .zip(&f)
                .step_by(10)
                .map(|(&x, &y)| (x, y))
                .collect()],
            style: Style::Markers,
            color,
        },
    ];
    Ok((row, series))
}
