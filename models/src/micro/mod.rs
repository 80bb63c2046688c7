//! The microscopic (Greenwood-type) membrane adhesion model: the clamped
//! Föppl membrane under a traction law, its first solution, the retraction
//! branch and the pull-off force.

mod bulge;
mod checks;
mod equations;
mod mesh;
mod model;
mod problem;
mod pulloff;
mod retraction;
pub mod split;
mod start;
mod sweep;

pub use bulge::BulgeState;
pub use checks::contact_radius;
pub use mesh::{micro_mesh, DEFAULT_SPACING};
pub use model::{param, Geometry, Micro};
pub use problem::{
    MicroProblem, DEFAULT_TOLERANCE, FULL_SPLIT_LAMBDA, MAX_REFINEMENTS, SPLIT_LAMBDA, START_OFFSET,
};
pub use pulloff::{PullOff, PullOffKind};
pub use retraction::Retraction;
pub use start::solve_from_flat;
pub use sweep::{sweep, SweepPoint};
