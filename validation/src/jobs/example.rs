//! The built-in example (`tabor` with no arguments): the graphene pull-off
//! table, then its branch to `tabor-out/`; with `--bending`, then the same
//! film as a plate of graphene's measured bending stiffness (1.4 eV) and
//! the difference bending makes.

use std::path::PathBuf;

use tabor_models::app::{
    self, d_bar_of, graphene_example, Input, StructureChoice, GRAPHENE_BENDING,
};

use crate::exit::JobError;
use crate::jobs::{curve, pulloff};
use crate::{interrupt, output};

/// Run the example (both output files checked writable before the solve),
/// with `bending` also as a plate.
///
/// # Errors
/// [`JobError`] from the solves or the output.
pub fn run(bending: bool) -> Result<(), JobError> {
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
    if bending {
        with_bending(&input, &report)?;
    }
    match branch.failure("the curve's end") {
        Some(why) => Err(JobError::Solver(format!("the curve: {why}"))),
        None => Ok(()),
    }
}

/// The example as a plate of graphene's measured bending stiffness
/// (1.4 eV, not the continuum `E t³/12(1−ν²)`): its pull-off table and
/// how far its F_c lies from the membrane's `membrane`.
///
/// # Errors
/// [`JobError`] from the solve.
fn with_bending(input: &Input, membrane: &app::PullOffReport) -> Result<(), JobError> {
    let si = graphene_example();
    let d_bar = d_bar_of(GRAPHENE_BENDING, si.et, si.z0);
    let plate = input
        .clone()
        .with_structure(StructureChoice::plate(d_bar).map_err(app::AppError::from)?);
    println!();
    println!("with bending: the same film as a plate, D = 1.4 eV (graphene, measured)");
    let report = pulloff::table(&plate)?;
    let change = report.f_c - membrane.f_c;
    println!();
    println!(
        "bending changes F_c by {change:+.3e} ({:+.2e} relative; membrane {:.8} +- {:.1e}, plate {:.8} +- {:.1e})",
        change / membrane.f_c,
        membrane.f_c,
        membrane.f_c_error,
        report.f_c,
        report.f_c_error
    );
    Ok(())
}
