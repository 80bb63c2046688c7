//! The application layer: typed inputs and results and the jobs behind
//! the `tabor` command line (and, later, the Python package). It neither
//! prints nor writes files; range checks and their wording live here, the
//! naming of a parameter as the user wrote it (a flag, a TOML key) is the
//! caller's.
//!
//! * [`Input`]: dimensionless or SI input, the structure
//!   ([`StructureChoice`]: the membrane, or the plate with its `D̄`), the
//!   traction law ([`LawSpec`](crate::traction::LawSpec)) and the tolerance;
//! * [`pull_off`] → [`PullOffReport`], with the physical [`Validity`] of
//!   SI input;
//! * [`sweep`] over a [`SweepSpec`] → [`SweepOutcome`], rows in order;
//! * [`curve`] → [`Curve`], the retraction branch F(H);
//! * [`macro_branch`] over a [`MacroJob`] → [`MacroReport`], the JKR-type model;
//! * [`map`] over a [`MapSpec`] → [`MapOutcome`], F_c on a log grid of
//!   two parameters, rows in parallel;
//! * [`bradley`] → [`BradleyReport`], the rigid and pressurized Bradley
//!   values and their curves.
//!
//! * [`infer()`] over an [`InferSpec`] → [`InferReport`], γ (or Et, T_pre)
//!   from a measured pull-off force; [`infer_batch`] over many.
//!
//! * [`given`]: the parameters as a caller was given them (flags, TOML
//!   keys, Python keywords) resolved into those inputs, in messages that
//!   spell them as the caller does.
//!
//! The long jobs ([`sweep`], [`curve`]) take a progress callback and a
//! [`Cancel`] token, and return what they computed when cancelled.

mod bradley;
mod cancel;
mod curve;
mod derived;
mod error;
mod field;
pub mod given;
pub mod infer;
mod input;
mod log_spaced;
mod macro_job;
mod map;
mod map_axis;
mod pulloff;
mod structure;
mod sweep;
mod sweep_threads;
mod validity;

pub use bradley::{bradley, BradleyPoint, BradleyReport, BradleyValue};
pub use cancel::Cancel;
pub use curve::{check_h_max, curve, Curve, CurvePoint, Ended, H_MAX_ABOVE};
pub use error::AppError;
pub use infer::{
    infer, infer_batch, BatchOutcome, BatchRow, BatchSpec, GroupSummary, InferReport, InferSpec,
    Measurement, Unknown, INFER_TOLERANCE,
};
pub use input::{graphene_example, Input, DEFAULT_NU, TOLERANCE_RANGE};
pub use macro_job::{macro_branch, macro_problem, MacroJob, MacroReport, MacroSi, MACRO_INTERVALS};
pub use map::{map, MapCsvRow, MapOutcome, MapPoint, MapRow, MapSpec};
pub use map_axis::{MapAxis, MapRange, MAP_POINTS};
pub use pulloff::{pull_off, PullOffReport};
pub use structure::{d_bar_of, plate_bending, StructureChoice, ELECTRONVOLT, GRAPHENE_BENDING};
pub use sweep::{check_points, sweep, SweepOutcome, SweepRow, SweepSpec, Swept, POINTS};
pub use validity::{Validity, MAX_CONTACT_OVER_RS, MAX_SLOPE, MAX_STRAIN};

/// The number of parallel jobs: `requested`, or every available core.
///
/// # Errors
/// [`AppError::Parameter`] named `jobs` for zero.
pub fn jobs(requested: Option<usize>) -> Result<usize, AppError> {
    match requested {
        Some(0) => Err(crate::error::ParameterError::new("jobs", 0.0, "[1, inf)").into()),
        Some(n) => Ok(n),
        None => Ok(std::thread::available_parallelism().map_or(1, |n| n.get())),
    }
}
