//! `tabor macro`: the macro branch of [`app::macro_branch`], its CSV and
//! the printed summary or JSON.

use std::path::Path;

use tabor_models::app::{self, MacroJob};

use crate::exit::JobError;
use crate::jobs::pulloff::print_json;

/// Branch and pull-off, the CSV (`A,Delta,F,stable`, checked writable
/// before the solve, replaced only once complete), the summary or JSON.
///
/// # Errors
/// [`JobError`] for bad input, a failed solve or unwritable output.
pub fn run(
    job: &MacroJob,
    a_max: Option<f64>,
    json: bool,
    out: Option<&Path>,
) -> Result<(), JobError> {
    app::macro_problem(job, a_max)?;
    if let Some(path) = out {
        crate::output::check_writable(path, Some("--out"))?;
    }
    let (report, branch) = app::macro_branch(job, a_max)?;
    if let Some(path) = out {
        crate::output::write_csv(path, &branch.points)?;
    }
    if json {
        return print_json(&report);
    }
    let pull = &report.pull_off;
    println!(
        "F_c = {:.9} +- {:.1e}, A_c = {:.6}, Delta_c = {:.6} (R_s bar = {:.6}, R_f bar = {:.6}, delta0 = {:.6})",
        pull.f_c, pull.f_c_error, pull.a_c, pull.delta_c, pull.rs_bar, pull.rf_bar, pull.delta0
    );
    if let Some(force) = report.pull_off_force_n {
        println!("pull-off force {:.3} nN", force * 1e9);
    }
    Ok(())
}
