//! `tabor bradley`: the rigid and pressurized Bradley values of
//! [`app::bradley`], and with `--out` their force–displacement curves.

use std::path::Path;

use tabor_models::app::{self, Input};

use crate::exit::JobError;
use crate::jobs::pulloff::print_json;

/// The values (one line each, or one JSON object) and, with `out`, the
/// curves `H,F_rigid,F_pressurized` at `points` values of H from −0.2 to
/// `h_max` (checked, and `out` checked writable, before the solve).
///
/// # Errors
/// [`JobError`] for bad input, a failed bulge solve or unwritable output.
pub fn run(
    input: &Input,
    (h_max, points): (f64, usize),
    out: Option<&Path>,
    json: bool,
) -> Result<(), JobError> {
    if let Some(path) = out {
        app::check_h_max(h_max)?;
        crate::output::check_writable(path, Some("--out"))?;
    }
    let report = app::bradley(input)?;
    if let Some(path) = out {
        crate::output::write_csv(path, report.curve(h_max, points)?)?;
    }
    if json {
        return print_json(&report);
    }
    for (name, v) in [("rigid", report.rigid), ("pressurized", report.pressurized)] {
        println!(
            "{name:<12} F_c = {:.9} at H = {:.6} (Delta = {:.6})",
            v.f_c, v.h_c, v.delta_c
        );
    }
    if report.bulge.is_some() {
        println!("bulge apex W_c = {:.6}", report.w_c);
    }
    Ok(())
}
