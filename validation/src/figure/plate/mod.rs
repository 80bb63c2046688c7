//! `tabor figure plate`: the micro plate's F_c against the bending Tabor
//! parameter λ_D (docs/plates.md), the macro plate against κ̂, the
//! collapse on the combined λ and the (λ_E, λ_D) map, the micro → macro
//! limit, the profiles at pull-off of a plate and a membrane of the same
//! λ, and graphene (the main job's sphere, few layers, the Yu et al. tips).
//! CSV and SVG per part, `report.md` with the numbers; Ctrl-C stops after
//! the points running and keeps the parts finished.

pub mod draw;
pub mod graphene;
mod macro_parts;
pub mod macro_plate;
pub mod master;
mod parts;
pub mod points;
pub mod study;
mod tips;

use std::fmt::Write;
use std::path::Path;

use crate::exit::JobError;
use crate::figure::write_text;
use crate::interrupt;
use crate::output::check_dir;
use crate::reproduce::Progress;

/// The figures `tabor figure` draws.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Which {
    /// The Föppl–von Kármán plate (issue 17): λ_D, κ̂, the collapse, graphene.
    Plate,
}

/// Draw `which` into `dir` on `jobs` threads.
///
/// # Errors
/// [`JobError::Input`] for an unwritable `dir`; [`JobError::Output`];
/// [`JobError::Interrupted`] after Ctrl-C (the parts finished written).
pub fn run(which: Which, dir: &Path, jobs: usize) -> Result<(), JobError> {
    match which {
        Which::Plate => plate(dir, jobs),
    }
}

/// The plate figure.
fn plate(dir: &Path, jobs: usize) -> Result<(), JobError> {
    let started = std::time::Instant::now();
    check_dir(dir, None)?;
    let _stoppable = interrupt::Stoppable::begin();
    let bar = indicatif::ProgressBar::new(0);
    bar.set_style(
        indicatif::ProgressStyle::with_template("{msg} [{bar:30}] {pos}/{len} {elapsed}")
            .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
    );
    let progress = Progress {
        bar: &bar,
        stop: interrupt::token(),
    };
    let mut report = String::from("# tabor figure plate\n\n");
    let ctx = parts::Context {
        dir,
        jobs,
        progress: &progress,
    };
    let outcome = parts::all(&ctx, &mut report);
    bar.finish_and_clear();
    let seconds = started.elapsed().as_secs_f64();
    let _ = writeln!(report, "\nRun time {seconds:.1} s on {jobs} threads.");
    let path = dir.join("report.md");
    write_text(&path, &report)?;
    // A part cut short may fail on what it lacks: the interruption is the news.
    if interrupt::requested() {
        return Err(JobError::Interrupted(format!(
            "interrupted; {} covers the parts finished before",
            path.display()
        )));
    }
    outcome?;
    println!("wrote {} ({seconds:.1} s)", path.display());
    Ok(())
}
