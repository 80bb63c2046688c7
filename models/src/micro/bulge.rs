//! The membrane bulged by pressure alone (adhesion off): the shape the
//! sphere meets, whose apex height `W_c` offsets the displacement
//! (`H = Δ − 1 − W_c`) and whose apex curvature sets how fine the mesh
//! must be where the sphere touches.

use tabor_framework::prelude::*;

use super::mesh::{edge_layer, micro_mesh, DEFAULT_SPACING};
use super::model::{Geometry, Micro};
use super::parameters::{index, MicroParameters};
use super::start::solve_from_flat;
use crate::bradley::Bulge;
use crate::error::ModelError;
use crate::structure::{Field, Structure};
use crate::traction::TractionLaw;

/// The bulge of a pressurised membrane, as the micro problem keeps it.
#[derive(Clone, Debug)]
pub struct BulgeState {
    /// The rigid shape (for the pressurized Bradley value).
    pub shape: Bulge,
    /// Apex height `W_c`.
    pub apex: f64,
    /// Apex curvature `−W''(0)` relative to the sphere's (1 in these units).
    pub curvature: f64,
    /// The solution it came from (sphere at `shape.reference`, adhesion off).
    pub solution: Solution,
}

impl BulgeState {
    /// Apex height of the same bulge solved on the mesh of the disc problem
    /// `problem`: `H = Δ − 1 − W_c` must take `W_c` from the mesh that gave
    /// `Δ`, since a bulge 10⁶ z0 high carries a discretisation error of
    /// order 0.1 z0 in its height, which shifts `Δ` alike.
    ///
    /// # Errors
    /// [`ModelError`] if the solve fails.
    pub fn apex_on<L: TractionLaw, S: Structure>(
        &self,
        problem: &BvpProblem<Micro<L, S>>,
        newton: &NewtonOptions,
    ) -> Result<f64, ModelError> {
        let mut bulge = problem.clone();
        let n = bulge.parameter_values().len();
        bulge.set_values(&self.solution.params[..n]);
        let solution = bulge.solve(&Guess::Solution(&self.solution), newton)?;
        Ok(solution.output("w_center").unwrap_or(f64::NAN))
    }
}

/// Solve the bulge of `model` (its parameters, adhesion switched off) on
/// the disc, or `None` without pressure.
///
/// The sphere is first put far above an estimate of the apex (Hencky's
/// `W_c ≈ 0.65 (p 𝓡_f⁴/c)^{1/3}` bounds it by twice), so that every gap
/// stays positive, then just above the apex found, so that the state
/// `V = W − Δ` is O(1) there and Newton resolves the apex shape to its
/// tolerance, not to the tolerance times the bulge height.
///
/// # Errors
/// [`ModelError`] if a solve fails.
pub(crate) fn solve_bulge<L: TractionLaw, S: Structure>(
    model: &Micro<L, S>,
    lambda: f64,
    newton: &NewtonOptions,
) -> Result<Option<BulgeState>, ModelError> {
    let pressure = model.start.pressure;
    if pressure == 0.0 {
        return Ok(None);
    }
    let mut disc = model.clone();
    disc.geometry = Geometry::Disc;
    let layer = edge_layer(&disc);
    let mesh = micro_mesh(disc.rf, lambda, DEFAULT_SPACING, 0.0, layer)
        .map_err(tabor_framework::error::SetupError::from)?;
    let estimate = (pressure * disc.rf.powi(4) / disc.start.compatibility).cbrt();
    let mut problem = BvpProblem::new(disc, Scheme::Collocation, mesh)?;
    problem.set("adhesion", 0.0)?;
    let far = 2.0 * estimate + 1e3;
    problem.set("delta", far)?;
    let first = solve_from_flat(&mut problem, newton)?;
    let apex = first.output("w_center").unwrap_or(f64::NAN);
    // The same shape with the sphere one unit above the apex: V shifts by
    // `far − reference`.
    let reference = apex + 1.0;
    let m = first.states;
    let mut shifted = first.values.clone();
    for node in shifted.chunks_mut(m) {
        node[0] += far - reference;
    }
    problem.set("delta", reference)?;
    let coarse = problem.solve(&Guess::Values(&shifted), newton)?;
    // Again on a mesh as fine at the apex as the pull-off's, so that the
    // shape the pressurized Bradley value integrates is resolved there.
    let curvature = apex_curvature(&problem.model().inner, &coarse);
    problem.mesh = micro_mesh(
        problem.model().inner.rf,
        lambda,
        DEFAULT_SPACING,
        curvature,
        layer,
    )
    .map_err(tabor_framework::error::SetupError::from)?;
    let solution = problem.solve(&Guess::Solution(&coarse), newton)?;
    let apex = solution.output("w_center").unwrap_or(f64::NAN);
    let at =
        |j: usize| -> Vec<f64> { solution.values.iter().skip(j).step_by(m).copied().collect() };
    let height = at(0);
    let slope = at(1);
    Ok(Some(BulgeState {
        shape: Bulge {
            radius: solution.mesh.nodes().to_vec(),
            height,
            slope,
            reference,
        },
        apex,
        curvature: apex_curvature(&problem.model().inner, &solution),
        solution,
    }))
}

/// Apex curvature `−W''(0)` of the bulge `solution` (adhesion off): the
/// structure's centre limit under the pressure alone.
fn apex_curvature<L: TractionLaw, S: Structure>(model: &Micro<L, S>, solution: &Solution) -> f64 {
    let s = model.structure.states();
    let centre = &solution.values[..s];
    let params = MicroParameters::of(solution);
    let field = Field {
        compatibility: params.compatibility,
        own: &solution.params[index::SHARED..],
    };
    let mut dy = vec![0.0; s];
    model
        .structure
        .rhs(0.0, true, centre, params.pressure, &field, &mut dy);
    -dy[1]
}
