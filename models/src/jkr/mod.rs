//! The macroscopic (JKR-type) membrane adhesion model with a free contact
//! radius, its F–Δ̄ and F–A branches and the pull-off fold.

mod branch;
mod model;
mod plate;

pub use branch::{MacroBranch, MacroInput, MacroProblem, MacroPullOff};
pub use model::{Jkr, JkrParameters};
pub use plate::{PlateJkr, PlateState};
