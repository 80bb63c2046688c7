//! What `tabor pulloff`, `tabor run` and the built-in example print.

use tabor_models::app::{self, Input, PullOffReport};

use crate::exit::JobError;
use crate::jobs::decimals::decimals;

/// The pull-off report of `input`, each of its warnings printed as one
/// stderr line (`warning: largest membrane slope …`).
fn solve(input: &Input) -> Result<PullOffReport, JobError> {
    let (report, _) = app::pull_off(input)?;
    for warning in &report.warnings {
        eprintln!("warning: {warning}");
    }
    Ok(report)
}

/// Print the pull-off table for `input` (the SI force and displacement
/// only for SI input, where they are defined) and return the report.
///
/// # Errors
/// [`JobError`] from the solve.
pub fn table(input: &Input) -> Result<PullOffReport, JobError> {
    let report = solve(input)?;
    let show = |v: Option<f64>| v.map_or("inf".to_string(), |v| format!("{v:.6}"));
    println!();
    println!("  structure                  {:>14}", report.structure);
    if let (Some(d_bar), Some(lambda_d)) = (report.d_bar, report.lambda_d) {
        if let Some(d) = report.bending_stiffness {
            println!("  bending stiffness D        {:>11.4e} N m", d);
        }
        println!("  D_bar = D/(Et z0^2)        {:>14.6e}", d_bar);
        println!("  lambda_D = gamma Rs^2/D    {:>14.6e}", lambda_d);
    }
    println!("  Tabor parameter lambda     {:>14.6}", report.lambda);
    println!("  lambda_E                   {:>14.6}", report.lambda_e);
    println!("  lambda_T                   {:>14}", show(report.lambda_t));
    println!("  lambda_p                   {:>14}", show(report.lambda_p));
    println!("  regime                     {:>14}", report.regime);
    println!(
        "  traction law               {:>14}",
        report.law.to_string()
    );
    println!(
        "  F_c / (pi gamma R_s)       {:>14.8} +- {:.1e}",
        report.f_c, report.f_c_error
    );
    if let Some(force) = report.pull_off_force_n {
        println!("  pull-off force             {:>11.3} nN", force * 1e9);
    }
    if let Some(displacement) = report.pull_off_displacement_m {
        println!(
            "  displacement at pull-off   {:>11.3} nm",
            displacement * 1e9
        );
    }
    println!("  mesh points                {:>14}", report.mesh_points);
    Ok(report)
}

/// Print `value` as one JSON object.
///
/// # Errors
/// [`JobError::Output`] if it cannot be serialized.
pub fn print_json(value: &impl serde::Serialize) -> Result<(), JobError> {
    let text = serde_json::to_string(value).map_err(|e| JobError::Output(e.to_string()))?;
    println!("{text}");
    Ok(())
}

/// The pull-off report of `input` as one JSON object.
///
/// # Errors
/// [`JobError`] from the solve.
pub fn json(input: &Input) -> Result<(), JobError> {
    print_json(&solve(input)?)
}

/// `tabor pulloff`: one line (with the SI force and displacement for SI
/// input), or the JSON object.
///
/// # Errors
/// [`JobError`] from the solve.
pub fn line(input: &Input, json: bool) -> Result<(), JobError> {
    if json {
        return self::json(input);
    }
    let report = solve(input)?;
    let plate = match (report.d_bar, report.lambda_d) {
        (Some(d_bar), Some(lambda_d)) => {
            format!("plate, D_bar = {d_bar:.4e}, lambda_D = {lambda_d:.4e}, ")
        }
        _ => String::new(),
    };
    // The SI force and displacement at pull-off, for SI input only.
    let si = match (report.pull_off_force_n, report.pull_off_displacement_m) {
        (Some(force), Some(displacement)) => format!(
            ", pull-off force {:.4} nN at displacement {:.4} nm",
            force * 1e9,
            displacement * 1e9
        ),
        _ => String::new(),
    };
    println!(
        "F_c = {:.9} +- {:.1e} ({plate}lambda = {}, {}), H_c = {:.4}{si}",
        report.f_c,
        report.f_c_error,
        decimals(report.lambda, 6),
        report.regime,
        report.h_c
    );
    Ok(())
}
