//! The microscopic (Greenwood-type) membrane adhesion model: the clamped
//! Föppl membrane under a traction law, its first solution, the retraction
//! branch and the pull-off force.

mod equations;
mod mesh;
mod model;
mod pulloff;
pub mod split;
mod start;
mod sweep;

pub use mesh::{micro_mesh, DEFAULT_SPACING};
pub use model::{param, Geometry, Micro};
pub use pulloff::{
    MicroProblem, PullOff, PullOffKind, Retraction, FULL_SPLIT_LAMBDA, SPLIT_LAMBDA,
};
pub use start::solve_from_flat;
pub use sweep::{sweep, SweepPoint};
