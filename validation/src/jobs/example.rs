//! The built-in example (`tabor` with no arguments): the graphene pull-off
//! table, then its branch to `tabor-out/`.

use std::path::PathBuf;

use tabor_models::app::{self, graphene_example, Input};

use crate::exit::JobError;
use crate::jobs::{curve, pulloff};
use crate::{interrupt, output};

/// Run the example (both output files checked writable before the solve).
///
/// # Errors
/// [`JobError`] from the solves or the output.
pub fn run() -> Result<(), JobError> {
    let si = graphene_example();
    let input = Input::from_si(si)?;
    let dir = PathBuf::from("tabor-out");
    output::check_dir(&dir, None)?;
    let csv = dir.join("graphene_force_displacement.csv");
    let svg = dir.join("graphene_force_displacement.svg");
    output::check_writable(&csv, None)?;
    output::check_writable(&svg, None)?;
    println!("tabor: graphene (Et = 340 N/m, nu = 0.165) over a 2 um-radius hole, 400 nm sphere, z0 = 1 nm, gamma = 0.2125 J/m2");
    let report = pulloff::table(&input)?;
    let h_max = 1.3 * report.h_c + 5.0;
    let branch = app::curve(&input, Some(h_max), interrupt::token(), &mut |_| ())?;
    let points = &branch.points;
    curve::write_csv(&csv, points)?;
    curve::write_svg(
        &svg,
        "Graphene (λ_E = 10) retracted from a 400 nm sphere",
        curve::Units::of(&input, &report),
        (report.h_c, report.f_c),
        points,
    )?;
    println!();
    println!("wrote {} and {}", csv.display(), svg.display());
    match branch.failure("the curve's end") {
        Some(why) => Err(JobError::Solver(format!("the curve: {why}"))),
        None => Ok(()),
    }
}
