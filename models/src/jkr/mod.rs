//! The macroscopic (JKR-type) adhesion models with a free contact radius —
//! the membrane's and the Föppl–von Kármán plate's — their F–Δ̄ and F–A
//! branches and the pull-off fold, and the plate without stretching in
//! closed form.

mod branch;
mod macro_model;
mod model;
mod plate;
mod plate_fvk;
mod plate_problem;

pub use branch::{MacroBranch, MacroInput, MacroPoint, MacroProblem, MacroPullOff};
pub use macro_model::MacroModel;
pub use model::{Jkr, JkrParameters};
pub use plate::{PlateJkr, PlateState};
pub use plate_fvk::{PlateFvk, PlateFvkParameters};
pub use plate_problem::{MacroPlate, PlateMesh};
