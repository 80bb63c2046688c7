//! The retraction branch and the pull-off force of the micro model.
//!
//! The sphere starts pressed in (`H = Δ − 1 − W_c = −0.2`, as in the
//! authors' runs) with the membrane attached, and retracts: pseudo-arclength
//! continuation in `Δ` follows the branch through its folds (jump-out and
//! jump-in of a displacement-controlled test), with stability flags. The
//! pull-off force `F_c = max F` along the branch is located as the fold of
//! the force-controlled problem (force prescribed, `Δ` unknown), and its
//! error is estimated by re-locating it on the mesh with every interval
//! halved: `|F_h − F_{h/2}| / (2^p − 1)` for a scheme of order `p`.
//! Because the collocation solution varies smoothly with `Δ`, there are no
//! spurious force maxima each time the contact line crosses a node; if the
//! branch shows several located maxima, the largest is taken.

use tabor_framework::continuation::fold::{relocate, relocate_extremum, LocatedFold};
use tabor_framework::continuation::{Direction, Location};
use tabor_framework::prelude::*;

use super::checks::{self, MAX_CONTACT};
use super::model::{Geometry, Micro};
use super::parameters::MicroParameters;
use super::problem::{refinements_for, MicroProblem, MAX_REFINEMENTS};
use super::refined::refined_maximum;
use crate::error::{ModelError, Stage};
use crate::structure::Structure;
use crate::traction::TractionLaw;

/// Factor on the Richardson estimate `|F_h − F_{h/2}|/(2^p − 1)`: asymptotically
/// exact, it fell short of the true error (against meshes refined four and
/// eight times) by up to 15 % over the input box where convergence is not
/// yet clean.
const ESTIMATE_SAFETY: f64 = 2.0;

/// F_c below which the tolerance is absolute (in units of πγR_s).
const TOLERANCE_FLOOR: f64 = 1e-3;

/// Where along the retraction the pull-off force sits.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum PullOffKind {
    /// A smooth maximum of F on the attached branch: the fold of the
    /// force-controlled problem.
    ForceMaximum,
    /// The attached branch ends at its jump-out fold (in Δ) while F still
    /// rises: F_c is the force there (the authors' "last attached value").
    JumpOut,
}

/// The pull-off point.
#[derive(Clone, Debug, serde::Serialize)]
pub struct PullOff {
    /// Which kind of point F_c is.
    pub kind: PullOffKind,
    /// Pull-off force in units of πγR_s (on the refined mesh).
    pub f_c: f64,
    /// Error estimate of `f_c` from the two meshes.
    pub f_c_error: f64,
    /// Displacement Δ = δ/z0 at pull-off.
    pub delta_c: f64,
    /// The authors' displacement `H = Δ − 1 − W_c` at pull-off.
    pub h_c: f64,
    /// Apex height of the pressure bulge (0 without pressure).
    pub w_c: f64,
    /// Radius of the contact line at pull-off (refined mesh; see
    /// [`checks::contact_radius`]), in the model's unit of length.
    pub contact: f64,
    /// Nodes of the refined mesh.
    pub mesh_points: usize,
    /// Layout of the membrane's radius on the mesh.
    pub geometry: Geometry,
    /// Steps of the retraction branch.
    pub branch_steps: usize,
    /// The solution at pull-off (refined mesh).
    #[serde(skip)]
    pub solution: Solution,
    /// The located fold on the base mesh (the warm start of a sweep).
    #[serde(skip)]
    pub located: LocatedFold,
}

impl<L: TractionLaw, S: Structure> MicroProblem<L, S> {
    /// The pull-off force with its two-mesh error estimate: the largest
    /// force on the attached stable segment, either a located force maximum
    /// inside it or the force at the jump-out fold that ends it.
    ///
    ///
    /// Where a solve fails on this mesh (a clamp layer the start's large
    /// added tension makes thinner than the mesh resolves: a plate at
    /// λ_E = 1000, D̄ = 1), the pull-off is computed on the mesh of half the
    /// spacing, up to [`MAX_REFINEMENTS`] times. A region the base mesh
    /// cannot solve may also be one where its estimate is not yet
    /// asymptotic, so such a result is returned only once the next finer
    /// mesh's agrees with it within the two estimates (the finer one is
    /// returned).
    ///
    /// # Errors
    /// [`ModelError::NoPullOff`] if the branch shows neither;
    /// [`ModelError::Unverified`] if a result after a failed mesh disagrees
    /// with the next finer one; otherwise as [`MicroProblem::retraction`].
    pub fn pull_off<O: Observer>(&self, observer: &mut O) -> Result<PullOff, ModelError> {
        let mut level = self.clone();
        let mut refinements = 0;
        loop {
            match level.pull_off_on_this_mesh(observer) {
                Err(e) if e.is_solve() && refinements < MAX_REFINEMENTS => {
                    level = level.with_geometry(level.geometry(), level.spacing / 2.0)?;
                    refinements += 1;
                }
                Ok(pull) if refinements > 0 => return level.confirmed(pull, observer),
                result => return result,
            }
        }
    }

    /// `pull` (on this mesh) checked against the pull-off on the mesh of
    /// half the spacing: the finer one if they agree within their summed
    /// estimates.
    ///
    /// # Errors
    /// [`ModelError::Unverified`] with both values where they do not.
    fn confirmed<O: Observer>(
        &self,
        pull: PullOff,
        observer: &mut O,
    ) -> Result<PullOff, ModelError> {
        let finer = self
            .with_geometry(self.geometry(), self.spacing / 2.0)?
            .pull_off_on_this_mesh(observer)?;
        if (finer.f_c - pull.f_c).abs() <= pull.f_c_error + finer.f_c_error {
            return Ok(finer);
        }
        Err(ModelError::Unverified {
            check: "the estimate against the next finer mesh".into(),
            detail: format!(
                "after the base mesh failed, F_c = {} ± {:.1e} (spacing {}) and {} ± {:.1e} (spacing {}) differ by {:.1e}: the error estimate is not yet asymptotic",
                pull.f_c,
                pull.f_c_error,
                self.spacing,
                finer.f_c,
                finer.f_c_error,
                self.spacing / 2.0,
                (finer.f_c - pull.f_c).abs()
            ),
        })
    }

    /// [`MicroProblem::pull_off`] on this problem's mesh only.
    fn pull_off_on_this_mesh<O: Observer>(&self, observer: &mut O) -> Result<PullOff, ModelError> {
        let retraction = self.retraction(None, true, observer)?;
        let branch = &retraction.branch;
        let force = retraction.force;
        let contact_index = branch.free_names.iter().position(|n| n == "contact");
        // The jump-out fold borders the attached segment: stable before it
        // when retracting, stable after it when approaching from far.
        let jump_out_before = retraction.direction == Direction::Increasing;
        let best = branch
            .specials
            .iter()
            .filter(|s| matches!(s.location, Location::Converged { .. }))
            .filter_map(|s| {
                let kind = match &s.kind {
                    SpecialKind::OutputExtremum { output }
                        if output == "force" && s.stable_before == Some(true) =>
                    {
                        PullOffKind::ForceMaximum
                    }
                    SpecialKind::Fold if s.stable_before == Some(jump_out_before) => {
                        PullOffKind::JumpOut
                    }
                    _ => return None,
                };
                Some((kind, s.located.as_deref()?))
            })
            .max_by(|a, b| a.1.solution.outputs[force].total_cmp(&b.1.solution.outputs[force]));
        // Retracting, the attached segment starts at the first point: a
        // larger force there means the maximum lies at or before the start.
        let start_force = branch.points.first().map(|p| p.outputs[force]);
        let best = best.filter(|(_, located)| {
            retraction.direction != Direction::Increasing
                || start_force.is_none_or(|f| located.solution.outputs[force] >= f)
        });
        let Some((kind, coarse)) = best else {
            let rf = self.problem.model().inner.rf;
            let contact = branch
                .points
                .iter()
                .filter_map(|p| Some(p.free[contact_index?]))
                .fold(0.0, f64::max);
            if self.geometry() == Geometry::Split && contact >= MAX_CONTACT * rf {
                return Err(ModelError::ContactAtEdge { contact, rf });
            }
            let falls = |w: &[BranchPoint]| w[1].outputs[force] < w[0].outputs[force];
            if let Some(first) = branch.points.first() {
                if retraction.direction == Direction::Increasing
                    && branch.points.windows(2).take(3).all(falls)
                {
                    return Err(ModelError::PeakBeforeStart {
                        delta_start: first.parameter,
                        force: first.outputs[force],
                        contact: contact_index.map_or(0.0, |i| first.free[i]),
                        rf,
                    });
                }
            }
            return Err(ModelError::NoPullOff {
                delta_reached: branch
                    .points
                    .last()
                    .map(|p| p.parameter)
                    .unwrap_or(f64::NAN),
            });
        };
        self.complete(coarse.clone(), kind, branch.points.len())
    }

    /// A located pull-off point made a checked result: its value and
    /// estimate from the base and halved meshes, the spacing halved (up to
    /// [`refinements_for`] the tolerance times, the point re-located on
    /// each finer mesh) until the estimate meets the tolerance, then
    /// [`checks::check`].
    ///
    /// # Errors
    /// [`ModelError::ToleranceNotMet`], a failed check, or a failed solve.
    pub(crate) fn complete(
        &self,
        coarse: LocatedFold,
        kind: PullOffKind,
        branch_steps: usize,
    ) -> Result<PullOff, ModelError> {
        let mut level = self.clone();
        let mut pull = level.finish_pull_off(coarse, kind, branch_steps)?;
        let refinements = refinements_for(self.tolerance);
        for refinement in 0..=refinements {
            checks::check(&level, &pull)?;
            if relative_error(&pull) <= self.tolerance {
                return Ok(pull);
            }
            if refinement == refinements {
                break;
            }
            let finer = level.with_geometry(level.geometry(), level.spacing / 2.0)?;
            let located = Self::relocate(&finer.problem, kind, &pull.located, &level.newton)
                .map_err(|e| {
                    ModelError::from(e).during(Stage::Refinement {
                        nodes: finer.problem.mesh.nodes().len(),
                    })
                })?;
            pull = finer.finish_pull_off(located, kind, branch_steps)?;
            level = finer;
        }
        Err(ModelError::ToleranceNotMet {
            f_c: pull.f_c,
            estimate: relative_error(&pull),
            tolerance: self.tolerance,
            mesh_points: pull.mesh_points,
        })
    }

    /// Re-locate a pull-off point of `kind` on the mesh of `problem`,
    /// starting from `located` (another mesh or nearby parameters).
    ///
    /// # Errors
    /// [`SolveError`](tabor_framework::error::SolveError) if the extended Newton fails.
    pub(crate) fn relocate(
        problem: &BvpProblem<Micro<L, S>>,
        kind: PullOffKind,
        located: &LocatedFold,
        newton: &NewtonOptions,
    ) -> Result<LocatedFold, tabor_framework::error::SolveError> {
        match kind {
            PullOffKind::ForceMaximum => relocate_extremum(
                problem,
                "force",
                "delta",
                located,
                problem.mesh.clone(),
                newton,
            ),
            PullOffKind::JumpOut => relocate(problem, "delta", located, newton),
        }
    }

    /// Complete a located pull-off point on the base mesh into a [`PullOff`]:
    /// its force on the halved mesh gives the value and the error estimate.
    ///
    /// A force maximum is stationary in Δ: on the halved mesh it is found
    /// by plain solves at and next to the base mesh's Δ_c where those show
    /// the shift small, else re-located ([`refined_maximum`]); what the
    /// force at Δ_c may lie below the maximum widens the estimate. A
    /// jump-out is not stationary (the force there moves with the fold):
    /// it is re-located on the halved mesh.
    ///
    /// # Errors
    /// [`ModelError::SolveDuring`] the [`Stage::HalvedMesh`] if the refined
    /// solve fails.
    pub(crate) fn finish_pull_off(
        &self,
        coarse: LocatedFold,
        kind: PullOffKind,
        branch_steps: usize,
    ) -> Result<PullOff, ModelError> {
        // The bulge's apex on this problem's mesh (0 without pressure).
        let w_c = self.bulge_height();
        let mut refined = self.problem.clone();
        refined.mesh = self.problem.mesh.halved();
        // Under a high bulge the two meshes' bulge heights differ by more
        // than the width of the maximum (0.2 z0 at 2·10⁶ z0), so the same
        // configuration sits at another Δ on the halved mesh: there the
        // maximum is re-located with Δ free, as a jump-out always is.
        let stationary = kind == PullOffKind::ForceMaximum
            && !(self.bulge.is_some() && self.geometry() == Geometry::Disc);
        let during = |e| {
            ModelError::from(e).during(Stage::HalvedMesh {
                nodes: refined.mesh.nodes().len(),
            })
        };
        let (fine, gain) = if stationary {
            let maximum = refined_maximum(&refined, &coarse, w_c, &self.newton).map_err(during)?;
            (maximum.solution, maximum.gain)
        } else {
            let located = Self::relocate(&refined, kind, &coarse, &self.newton).map_err(during)?;
            (located.solution, 0.0)
        };
        let (f_coarse, f_fine) = (checks::force(&coarse.solution), checks::force(&fine));
        let order = self.problem.scheme.order() as i32;
        // Δ_c and so H_c from the mesh W_c came from: under a bulge the base.
        let delta_c = if stationary || self.bulge.is_none() {
            MicroParameters::of(&fine).delta
        } else {
            MicroParameters::of(&coarse.solution).delta
        };
        Ok(PullOff {
            kind,
            contact: checks::contact_radius(self, &fine),
            f_c: f_fine,
            f_c_error: ESTIMATE_SAFETY * ((f_fine - f_coarse).abs() + gain)
                / (2f64.powi(order) - 1.0)
                + gain,
            delta_c,
            h_c: delta_c - 1.0 - w_c,
            w_c,
            mesh_points: fine.mesh.nodes().len(),
            geometry: self.geometry(),
            branch_steps,
            solution: fine,
            located: coarse,
        })
    }
}

/// The estimate relative to F_c (to 1e-3 where F_c is smaller).
fn relative_error(pull: &PullOff) -> f64 {
    pull.f_c_error / pull.f_c.abs().max(TOLERANCE_FLOOR)
}
