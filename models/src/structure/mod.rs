//! Structures: what the membrane (or a plate) contributes to the micro
//! model, behind one trait, so that the shared parts (the two geometries,
//! the start, the retraction, the pull-off, the sweep) run on any of them.
//!
//! A structure is an axisymmetric thin body clamped at `R = 𝓡_f` and loaded
//! by `q(R) = p + a·t(G)` (pressure plus traction). It owns its state
//! layout, its equations `dy/dR`, their regular limit at the centre, and
//! its centre and edge rows. The shared parts rely on two conventions only:
//!
//! * state 0 is the height `V = W − Δ` below the sphere's apex (the gap is
//!   `G = R²/2 − V`) and state 1 is the slope `W'`;
//! * the first [`Structure::centre_rows`] boundary rows hold at the centre,
//!   the others at the clamp, so that every condition is separated (the
//!   split geometry then puts the centre and the clamp at the same end).
//!
//! Adding a structure is one file implementing [`Structure`]; see the
//! README's "Adding a structure".

mod membrane;
mod plate;

pub use membrane::Membrane;
pub use plate::{Plate, BENDING};

use std::ops::{Add, Div, Mul};

use tabor_framework::{Parameter, Scalar};

use crate::error::ParameterError;

/// What a structure's field equations see besides the state and the load.
#[derive(Clone, Copy, Debug)]
pub struct Field<'a, D> {
    /// Compatibility factor `c` (1 in the rescaled form, `1/𝓡_s²` in the
    /// five-parameter form): the stretching term of the in-plane equation.
    pub compatibility: D,
    /// The structure's own parameters, in [`Structure::parameters`] order.
    pub own: &'a [D],
}

/// What a structure's rows at the clamp see besides the state there.
#[derive(Clone, Copy, Debug)]
pub struct Edge<'a, D> {
    /// Clamp radius `𝓡_f`.
    pub radius: f64,
    /// Displacement `Δ` (the clamp's height is `V = −Δ`).
    pub delta: D,
    /// Poisson ratio.
    pub nu: D,
    /// Radial stress resultant imposed at the clamp (pretension, plus the
    /// start's artificial tension while it is on).
    pub tension: D,
    /// The structure's own parameters, in [`Structure::parameters`] order.
    pub own: &'a [D],
}

/// An axisymmetric clamped structure loaded by pressure and traction.
pub trait Structure: Clone + std::fmt::Debug + Send + Sync {
    /// Short name for output (`"membrane"`).
    fn name(&self) -> String;

    /// Names of the states, in order; the first two are the height `V` and
    /// the slope `W'` (module docs).
    fn state_names(&self) -> Vec<String>;

    /// Number of boundary rows at the centre; the remaining
    /// `states − centre_rows` hold at the clamp.
    fn centre_rows(&self) -> usize;

    /// The structure's own parameters (e.g. a bending stiffness), appended
    /// to the model's shared ones; none by default.
    fn parameters(&self) -> Vec<Parameter> {
        Vec::new()
    }

    /// `dy/dR` at radius `r` under load `load`; `centre` asks for the
    /// regular limit at `R = 0`. The radius is `f64` on a fixed mesh and a
    /// dual number where it depends on an unknown (the split geometry).
    fn rhs<D, X>(&self, r: X, centre: bool, y: &[D], load: D, field: &Field<D>, dy: &mut [D])
    where
        D: Scalar + Add<X, Output = D> + Mul<X, Output = D> + Div<X, Output = D>,
        X: Copy + Mul<Output = X> + Mul<f64, Output = X>;

    /// The [`Structure::centre_rows`] residuals at `R = 0`.
    fn centre<D: Scalar>(&self, y: &[D], field: &Field<D>, res: &mut [D]);

    /// The clamp's residuals (`states − centre_rows` of them).
    fn edge<D: Scalar>(&self, y: &[D], edge: &Edge<D>, res: &mut [D]);

    /// Vertical load the clamp carries in state `y`, in the units of
    /// `a·𝓕/2 + p𝓡_f²/2` (the applied load over 2π): vertical equilibrium
    /// of the whole structure, checked on every pull-off.
    fn clamp_load(&self, y: &[f64], edge: &Edge<f64>) -> f64;

    /// The flat, unloaded state at displacement `delta` under radial
    /// tension `tension` (where the start's homotopy begins).
    fn flat(&self, delta: f64, tension: f64) -> Vec<f64>;

    /// Width in `R` of a boundary layer the structure has at the clamp
    /// under radial tension `tension` with its own parameters `own`, which
    /// the shared meshes then resolve there; `None` (the default) for none.
    fn edge_layer(&self, own: &[f64], tension: f64) -> Option<f64> {
        let _ = (own, tension);
        None
    }

    /// Check the structure's own inputs; none by default.
    ///
    /// # Errors
    /// [`ParameterError`] naming the parameter, its value and its range.
    fn validate(&self) -> Result<(), ParameterError> {
        Ok(())
    }

    /// Number of states (the length of [`Structure::state_names`]).
    fn states(&self) -> usize {
        self.state_names().len()
    }
}
