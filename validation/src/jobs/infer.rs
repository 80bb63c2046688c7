//! `tabor infer --force F …` and a TOML file with `force`: one inversion,
//! printed as a table or one JSON object.

use std::path::PathBuf;

use tabor_models::app::{self, InferReport};

use crate::exit::JobError;
use crate::infer_input::RawInfer;
use crate::jobs::decimals::decimals;
use crate::jobs::pulloff::print_json;
use crate::naming::Naming;

/// Solve the inversion `raw` and print it; `(out, svg)` belong to a batch
/// and are refused here.
///
/// # Errors
/// [`JobError::Input`] for bad input (a force out of reach names the
/// reachable range), [`JobError::Solver`] for a failed pull-off.
pub fn run(
    raw: &RawInfer,
    (out, svg): (Option<PathBuf>, Option<PathBuf>),
    json: bool,
    naming: Naming,
) -> Result<(), JobError> {
    if out.is_some() || svg.is_some() {
        let flag = if out.is_some() { "--out" } else { "--svg" };
        return Err(JobError::Input(format!(
            "{flag} needs --batch FILE.csv (a single --force prints its result)"
        )));
    }
    let spec = raw.resolve(naming, true)?;
    let report = app::infer(&spec).map_err(|e| JobError::from(e).named(naming))?;
    if json {
        return print_json(&report);
    }
    table(&report);
    Ok(())
}

/// The human table of an inversion.
fn table(r: &InferReport) {
    let name = r.name();
    let unit = if name == "gamma" { "J/m2" } else { "N/m" };
    println!();
    println!(
        "  {name:<27}{:>14} {unit} +- {:.1e} (numerical), sigma {:.3e} (inputs)",
        decimals(r.value, 9),
        r.value_error,
        r.value_sigma
    );
    println!(
        "  d{name}/dz0                 {:>14.6e} {unit} per m",
        r.dvalue_dz0
    );
    println!(
        "  gamma DMT  F/(2 pi R_s)    {:>14} J/m2",
        decimals(r.gamma_dmt, 9)
    );
    println!(
        "  gamma JKR  F/(pi R_s)      {:>14} J/m2",
        decimals(r.gamma_jkr, 9)
    );
    println!("  Tabor parameter lambda     {:>14}", decimals(r.lambda, 6));
    println!("  regime                     {:>14}", r.regime);
    println!(
        "  F_c / (pi gamma R_s)       {:>14.10} +- {:.1e}",
        r.f_c, r.f_c_error
    );
    for s in r.sensitivities.iter().filter(|s| s.sigma > 0.0) {
        println!(
            "  from {:<22}{:>14.3e} {unit} (d{name}/d{} = {:.4e}, sigma {:.3e})",
            s.input, s.contribution, s.input, s.derivative, s.sigma
        );
    }
    println!(
        "  pull-offs                  {:>14} ({:.2} s)",
        r.pull_offs, r.seconds
    );
}
