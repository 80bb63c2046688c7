//! Continuation: pseudo-arclength ([`Palc`]) and natural-parameter
//! ([`Natural`]) continuation, fold detection and location
//! ([`fold`]), and two-parameter fold continuation ([`fold_curve`]).

mod adapt;
mod arclength;
mod branch;
mod event;
mod extremum;
pub mod fold;
pub mod fold_curve;
mod natural;
mod options;
mod palc;
mod run;

pub use branch::{
    Branch, BranchPoint, ContinuationError, ContinuationFailure, Location, SpecialKind,
    SpecialPoint, StopReason,
};
pub use event::{Event, Watched};
pub use natural::Natural;
pub use options::{Bounds, ContinuationOptions, Direction, Folds, MeshAdaptation, StepControl};
pub use palc::Palc;
