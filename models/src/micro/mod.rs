//! The microscopic (Greenwood-type) adhesion model: a clamped structure
//! ([`crate::structure`], the Föppl membrane by default) under a traction
//! law, its first solution, the retraction branch, the pull-off force and
//! sweeps of it. Everything here works for any structure.

mod bulge;
mod checks;
mod mesh;
mod model;
mod parameters;
mod problem;
mod pulloff;
mod refined;
mod retraction;
mod side;
pub mod split;
mod start;
mod sweep;

pub use bulge::BulgeState;
pub use checks::contact_radius;
pub use mesh::{micro_mesh, DEFAULT_SPACING};
pub use model::{Geometry, Micro};
pub use parameters::MicroParameters;
pub use problem::{
    refinements_for, MicroProblem, DEFAULT_TOLERANCE, FULL_SPLIT_LAMBDA, MAX_REFINEMENTS,
    SPLIT_LAMBDA, START_OFFSET,
};
pub use pulloff::{PullOff, PullOffKind};
pub use retraction::Retraction;
pub use start::solve_from_flat;
pub use sweep::{sweep, sweep_with, SweepPoint, WarmStart};
