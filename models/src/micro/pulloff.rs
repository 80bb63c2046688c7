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
use tabor_framework::continuation::{Bounds, ContinuationError, Direction, Location, StepControl};
use tabor_framework::prelude::*;

use super::mesh::{micro_mesh, DEFAULT_SPACING};
use super::model::{param, Geometry, Micro};
use super::split::{cut_gap, split_mesh};
use super::start::solve_from_flat;
use crate::error::{check_non_negative, check_positive, ModelError};
use crate::tabor::{check_nu, combined_lambda, Dimensionless};
use crate::traction::TractionLaw;

/// Displacement below contact at which retraction starts (`H = −0.2`).
pub const START_OFFSET: f64 = 0.8;

/// Combined λ from which the contact line of an unpressurised membrane is
/// tracked by the split geometry. Below it (the Bradley-like regime) the
/// disc's fixed mesh serves. From it on the two agree in F_c within their
/// error estimates (a few 1e-8 at λ_E = 0.1 … 10, see the tests), and the
/// split geometry, which never crosses a node, takes a half to a quarter of
/// the time.
pub const SPLIT_LAMBDA: f64 = 0.1;

/// Combined λ from which every run uses the split geometry. Below it two
/// kinds stay on the disc: membranes under pressure, whose bulge can be far
/// more curved than the sphere (the split start then fails, e.g. at
/// λ_E = 1000, λ_p = 1), and whole branches
/// ([`MicroProblem::for_whole_branch`]), since the split geometry ends
/// where the contact closes while the disc goes on along the detached branch.
pub const FULL_SPLIT_LAMBDA: f64 = 10.0;

/// Corrector iterations per retraction step aimed at (chord iterations are
/// cheap next to a step).
const TARGET_ITERATIONS: usize = 7;

/// Smallest contact radius the split geometry follows.
const MIN_CONTACT: f64 = 0.05;
/// Largest contact radius, as a fraction of 𝓡_f, before the contact line
/// is taken to have reached the clamp.
const MAX_CONTACT: f64 = 0.95;

/// A micro-model problem ready for retraction runs.
#[derive(Clone, Debug)]
pub struct MicroProblem<L: TractionLaw> {
    /// The BVP (parameters as in [`param`]).
    pub problem: BvpProblem<Micro<L>>,
    /// The combined Tabor parameter λ (4.18).
    pub lambda: f64,
    /// Newton options for every solve.
    pub newton: NewtonOptions,
}

/// A computed retraction branch.
#[derive(Clone, Debug)]
pub struct Retraction {
    /// The branch in `delta`; outputs as in [`Micro`].
    pub branch: Branch,
    /// Apex height of the pressure-only bulge (0 without pressure); `H = Δ − 1 − W_c`.
    pub w_c: f64,
    /// Direction in which the branch was traced (decreasing: approached
    /// from far, see [`MicroProblem::retraction`]).
    pub direction: Direction,
}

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

impl<L: TractionLaw> MicroProblem<L> {
    /// The rescaled problem of Appendix B from dimensionless inputs.
    ///
    /// # Errors
    /// [`ModelError::Parameter`] for inputs out of range.
    pub fn rescaled(
        law: L,
        d: &Dimensionless,
        spacing: f64,
        scheme: Scheme,
    ) -> Result<Self, ModelError> {
        d.validate()?;
        check_positive("spacing", spacing)?;
        let l2 = d.lambda_e * d.lambda_e;
        let start = [l2, d.t_psi(), d.p_psi(), START_OFFSET, d.nu, 1.0, 0.0];
        Self::build(law, d.rf_bar, start, d.lambda(), spacing, scheme)
    }

    /// The five-parameter problem (4.7)–(4.13): Γ, 𝓡_s, 𝓡_f, P, 𝒯_pre.
    ///
    /// # Errors
    /// [`ModelError::Parameter`] for inputs out of range.
    #[allow(clippy::too_many_arguments)]
    pub fn five_parameter(
        law: L,
        gamma: f64,
        rs_bar: f64,
        rf_bar: f64,
        pressure: f64,
        t_pre: f64,
        nu: f64,
        spacing: f64,
        scheme: Scheme,
    ) -> Result<Self, ModelError> {
        check_positive("gamma", gamma)?;
        check_positive("rs_bar", rs_bar)?;
        check_positive("rf_bar", rf_bar)?;
        check_non_negative("pressure", pressure)?;
        check_non_negative("t_pre", t_pre)?;
        check_nu(nu)?;
        let rs2 = rs_bar * rs_bar;
        let lambda_e = gamma.sqrt() * rs2;
        let lambda_t = gamma * rs2 / t_pre;
        let lambda_p = gamma * rs_bar.powf(8.0 / 3.0) / (pressure * rf_bar).powf(2.0 / 3.0);
        let start = [
            gamma * rs2,
            t_pre,
            pressure,
            START_OFFSET,
            nu,
            1.0 / rs2,
            0.0,
        ];
        Self::build(
            law,
            rf_bar,
            start,
            combined_lambda(lambda_e, lambda_t, lambda_p),
            spacing,
            scheme,
        )
    }

    fn build(
        law: L,
        rf: f64,
        start: [f64; 7],
        lambda: f64,
        spacing: f64,
        scheme: Scheme,
    ) -> Result<Self, ModelError> {
        let split_from = if start[param::PRESSURE] == 0.0 {
            SPLIT_LAMBDA
        } else {
            FULL_SPLIT_LAMBDA
        };
        let geometry = if lambda >= split_from {
            Geometry::Split
        } else {
            Geometry::Disc
        };
        let mut all = [0.0; 8];
        all[..7].copy_from_slice(&start);
        let model = Micro {
            law,
            rf,
            start: all,
            geometry,
        };
        Self::assemble(model, lambda, spacing, scheme)
    }

    fn assemble(
        model: Micro<L>,
        lambda: f64,
        spacing: f64,
        scheme: Scheme,
    ) -> Result<Self, ModelError> {
        let mesh = match model.geometry {
            Geometry::Disc => micro_mesh(model.rf, lambda, spacing),
            Geometry::Split => split_mesh(lambda, spacing),
        }
        .map_err(tabor_framework::error::SetupError::from)?;
        let split = model.geometry == Geometry::Split;
        let mut problem = BvpProblem::new(model, scheme, mesh)?;
        if split {
            problem.prescribe("contact_gap", cut_gap())?;
            problem.free("contact")?;
        }
        Ok(Self {
            problem,
            lambda,
            newton: NewtonOptions::default(),
        })
    }

    /// The same problem in another [`Geometry`] with fine spacing `spacing`
    /// (the default choice: see [`SPLIT_LAMBDA`] and [`FULL_SPLIT_LAMBDA`]).
    ///
    /// # Errors
    /// [`ModelError::Parameter`] for a bad spacing.
    pub fn with_geometry(&self, geometry: Geometry, spacing: f64) -> Result<Self, ModelError> {
        check_positive("spacing", spacing)?;
        let mut model = self.problem.model().inner.clone();
        model.geometry = geometry;
        model
            .start
            .copy_from_slice(&self.problem.parameter_values()[..8]);
        Self::assemble(model, self.lambda, spacing, self.problem.scheme)
    }

    /// This problem laid out to follow a whole branch past pull-off (fine
    /// spacing `spacing` if the layout changes): the disc below
    /// λ = [`FULL_SPLIT_LAMBDA`], else as it is.
    ///
    /// # Errors
    /// [`ModelError::Parameter`] for a bad spacing.
    pub fn for_whole_branch(&self, spacing: f64) -> Result<Self, ModelError> {
        if self.geometry() == Geometry::Split && self.lambda < FULL_SPLIT_LAMBDA {
            self.with_geometry(Geometry::Disc, spacing)
        } else {
            Ok(self.clone())
        }
    }

    /// The layout in use.
    pub fn geometry(&self) -> Geometry {
        self.problem.model().inner.geometry
    }

    /// Apex height `W_c` of the membrane bulged by pressure alone (adhesion
    /// off); 0 without pressure.
    ///
    /// # Errors
    /// [`ModelError::Solve`] if the bulge does not converge.
    pub fn bulge_height(&self) -> Result<f64, ModelError> {
        Ok(self.bulge()?.map(|s| s.values[0]).unwrap_or(0.0))
    }

    /// The pressure-only bulge (adhesion off), or `None` without pressure.
    ///
    /// # Errors
    /// [`ModelError::Solve`] if it does not converge.
    pub fn bulge(&self) -> Result<Option<Solution>, ModelError> {
        if self.problem.parameter_values()[param::PRESSURE] == 0.0 {
            return Ok(None);
        }
        // No contact line without adhesion: always on the disc.
        let mut bulge = self.with_geometry(Geometry::Disc, DEFAULT_SPACING)?.problem;
        bulge.set("adhesion", 0.0)?;
        // Sphere far away, so that the (unused) traction integrals stay finite.
        bulge.set("delta", 1e6)?;
        Ok(Some(solve_from_flat(&mut bulge, &self.newton)?))
    }

    /// The attached state at `Δ = delta`.
    ///
    /// # Errors
    /// [`ModelError::Solve`] if the homotopy fails.
    pub fn attached(&self, delta: f64) -> Result<Solution, ModelError> {
        let mut problem = self.problem.clone();
        problem.set("delta", delta)?;
        solve_from_flat(&mut problem, &self.newton)
    }

    /// The force–displacement branch through the pull-off: retraction from
    /// `H = −0.2` up to `Δ = delta_max`, or (with `stop_after_pull_off`) until
    /// the force has passed its maximum on a stable segment and dropped below
    /// 90 % of it or the branch has folded (jump-out).
    ///
    /// When the pressed-in attached state cannot be reached by the tension
    /// homotopy (strong adhesion: the path folds), the branch is traced the
    /// other way, as the authors' approach: from the weakly loaded membrane at
    /// `Δ = W_c + 10λ + 40`, down through jump-in and jump-out onto the
    /// attached branch; points then come in order of decreasing `Δ`.
    ///
    /// # Errors
    /// [`ModelError`] with the branch so far if the continuation fails.
    pub fn retraction<O: Observer>(
        &self,
        delta_max: Option<f64>,
        stop_after_pull_off: bool,
        observer: &mut O,
    ) -> Result<Retraction, ModelError> {
        let w_c = self.bulge_height()?;
        let near = match self.geometry() {
            Geometry::Disc => w_c + START_OFFSET,
            // The flat start of the homotopy must touch the cut gap.
            Geometry::Split => (w_c + START_OFFSET).min(START_OFFSET),
        };
        let far = w_c + 10.0 * self.lambda + 40.0;
        let (start, direction, bounds) = match self.attached(near) {
            Ok(start) => (
                start,
                Direction::Increasing,
                Bounds {
                    parameter_max: delta_max.unwrap_or(w_c + 40.0 * self.lambda + 60.0),
                    outputs: match self.geometry() {
                        Geometry::Disc => Vec::new(),
                        // The cut degenerates as the contact closes.
                        Geometry::Split => {
                            vec![("contact_radius".into(), MIN_CONTACT, f64::INFINITY)]
                        }
                    },
                    ..Default::default()
                },
            ),
            Err(e) if self.geometry() == Geometry::Split => return Err(e),
            Err(_) => (
                self.attached(delta_max.unwrap_or(far).max(far))?,
                Direction::Decreasing,
                Bounds {
                    parameter_min: near,
                    ..Default::default()
                },
            ),
        };
        let options = ContinuationOptions {
            step: StepControl {
                initial: 0.05,
                // Binding only at small λ, where the branch is gentle: 2 + λ
                // takes λ_E = 1 to its pull-off in 17 steps instead of 22
                // (1 + λ/2); larger caps cost corrector iterations instead.
                max: 2.0 + self.lambda,
                target_iterations: TARGET_ITERATIONS,
                max_angle: 0.8,
                max_output_change: 0.3,
                // A jump to another branch shows in the force or, on the
                // split geometry, in the contact radius (λ_E = 10.8, λ_T =
                // 117, λ_p = 2525: a from 4.2 to 1.6 while F moved by 17 %);
                // the centre deflection follows Δ and would cap the steps at
                // 0.3 of it.
                guarded_outputs: match self.geometry() {
                    Geometry::Disc => vec!["force".into()],
                    Geometry::Split => vec!["force".into(), "contact_radius".into()],
                },
                ..Default::default()
            },
            bounds,
            direction,
            extrema: vec!["force".into()],
            start_stable: Some(true),
            max_steps: 5000,
            newton: NewtonOptions {
                // A corrector that needs more has most likely left the
                // branch (the case above took 31): halve the step instead.
                max_iterations: 3 * TARGET_ITERATIONS,
                ..self.newton.clone()
            },
            ..Default::default()
        };
        let mut stopper = PullOffStop {
            enabled: stop_after_pull_off,
            direction,
            peak: None,
            folded_after_peak: false,
        };
        let mut both = (&mut stopper, observer);
        let branch = Palc
            .run(&self.problem, &start, "delta", &options, &mut both)
            .map_err(|e: ContinuationError| ModelError::Continuation(Box::new(e)))?;
        Ok(Retraction {
            branch,
            w_c,
            direction,
        })
    }

    /// The pull-off force with its two-mesh error estimate: the largest
    /// force on the attached stable segment, either a located force maximum
    /// inside it or the force at the jump-out fold that ends it.
    ///
    /// # Errors
    /// [`ModelError::NoPullOff`] if the branch shows neither; otherwise as
    /// [`MicroProblem::retraction`].
    pub fn pull_off<O: Observer>(&self, observer: &mut O) -> Result<PullOff, ModelError> {
        let retraction = self.retraction(None, true, observer)?;
        let branch = &retraction.branch;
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
            .max_by(|a, b| a.1.solution.outputs[0].total_cmp(&b.1.solution.outputs[0]));
        // Retracting, the attached segment starts at the first point: a
        // larger force there means the maximum lies at or before the start.
        let start_force = branch.points.first().map(|p| p.outputs[0]);
        let best = best.filter(|(_, located)| {
            retraction.direction != Direction::Increasing
                || start_force.is_none_or(|f| located.solution.outputs[0] >= f)
        });
        let Some((kind, coarse)) = best else {
            let rf = self.problem.model().inner.rf;
            let contact = branch
                .points
                .iter()
                .filter_map(|p| p.free.first().copied())
                .fold(0.0, f64::max);
            if self.geometry() == Geometry::Split && contact >= MAX_CONTACT * rf {
                return Err(ModelError::ContactAtEdge { contact, rf });
            }
            let falls = |w: &[BranchPoint]| w[1].outputs[0] < w[0].outputs[0];
            if let Some(first) = branch.points.first() {
                if retraction.direction == Direction::Increasing
                    && branch.points.windows(2).take(3).all(falls)
                {
                    return Err(ModelError::PeakBeforeStart {
                        delta_start: first.parameter,
                        force: first.outputs[0],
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
        self.finish_pull_off(coarse.clone(), kind, retraction.w_c, branch.points.len())
    }

    /// Re-locate a pull-off point of `kind` on the mesh of `problem`,
    /// starting from `located` (another mesh or nearby parameters).
    ///
    /// # Errors
    /// [`SolveError`](tabor_framework::error::SolveError) if the extended Newton fails.
    pub(crate) fn relocate(
        problem: &BvpProblem<Micro<L>>,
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
            PullOffKind::JumpOut => relocate(problem, param::DELTA, located, newton),
        }
    }

    /// Complete a located pull-off point on the base mesh into a [`PullOff`]:
    /// its force on the halved mesh gives the value and the error estimate.
    ///
    /// A force maximum is stationary in Δ, so the halved mesh's maximum is
    /// its force at the base mesh's Δ_c up to `F'' δΔ²/2`, with `δΔ` the
    /// shift of Δ_c between the meshes: a plain solve there, 9e-9 below the
    /// refined fold at λ_E = 1 and under 2e-10 from λ_E = 10 (𝓡_f = 100),
    /// against error estimates of 3e-7 and 1e-8, at a fraction of the cost
    /// (the fold system has twice the states and nested dual numbers; the
    /// Fig 4a sweep takes 1.02 → 0.79 s). A jump-out is
    /// not stationary (the force there moves with the fold): it is
    /// re-located on the halved mesh.
    ///
    /// # Errors
    /// [`ModelError::Solve`] if the refined solve fails.
    pub(crate) fn finish_pull_off(
        &self,
        coarse: LocatedFold,
        kind: PullOffKind,
        w_c: f64,
        branch_steps: usize,
    ) -> Result<PullOff, ModelError> {
        let mut refined = self.problem.clone();
        refined.mesh = self.problem.mesh.halved();
        let fine = match kind {
            PullOffKind::ForceMaximum => {
                let n = refined.parameter_values().len();
                refined.set_values(&coarse.solution.params[..n]);
                refined.solve(&Guess::Solution(&coarse.solution), &self.newton)?
            }
            PullOffKind::JumpOut => Self::relocate(&refined, kind, &coarse, &self.newton)?.solution,
        };
        let (f_coarse, f_fine) = (coarse.solution.outputs[0], fine.outputs[0]);
        let order = self.problem.scheme.order() as i32;
        let delta_c = fine.params[param::DELTA];
        Ok(PullOff {
            kind,
            f_c: f_fine,
            f_c_error: (f_fine - f_coarse).abs() / (2f64.powi(order) - 1.0),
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

/// Stops a branch once the pull-off is behind it: a force maximum located on
/// a stable segment, then the force below 90 % of it or a fold; or, when
/// retracting, the jump-out fold that ends the attached segment.
struct PullOffStop {
    enabled: bool,
    direction: Direction,
    peak: Option<f64>,
    folded_after_peak: bool,
}

impl Observer for PullOffStop {
    /// A fold past a located peak, with less force at both bracketing
    /// points, cannot be the pull-off and ends the run: not worth locating.
    fn wants_location(&mut self, kind: &SpecialKind, bracket: [&[f64]; 2]) -> bool {
        match (kind, self.peak) {
            (SpecialKind::Fold, Some(peak)) if self.enabled => bracket
                .iter()
                .any(|outputs| outputs.first().is_none_or(|&force| force >= peak)),
            _ => true,
        }
    }

    fn on_point(&mut self, point: &BranchPoint, _: &Solution) -> Flow {
        match self.peak {
            Some(peak)
                if self.enabled && (self.folded_after_peak || point.outputs[0] < 0.9 * peak) =>
            {
                Flow::Stop
            }
            _ => Flow::Continue,
        }
    }

    fn on_special(&mut self, special: &SpecialPoint) {
        match &special.kind {
            SpecialKind::OutputExtremum { output }
                if output == "force" && special.stable_before == Some(true) =>
            {
                self.peak = Some(
                    self.peak
                        .unwrap_or(f64::NEG_INFINITY)
                        .max(special.outputs[0]),
                );
            }
            SpecialKind::Fold
                if self.direction == Direction::Increasing
                    && special.stable_before == Some(true) =>
            {
                let f = special.outputs[0];
                self.peak = Some(self.peak.unwrap_or(f64::NEG_INFINITY).max(f));
                self.folded_after_peak = true;
            }
            SpecialKind::Fold if self.peak.is_some() => self.folded_after_peak = true,
            _ => {}
        }
    }
}
