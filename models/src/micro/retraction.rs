//! The retraction branch: the sphere starts pressed in (`H = Δ − 1 − W_c =
//! −0.2`, as in the authors' runs) with the membrane attached and retracts;
//! pseudo-arclength continuation in `Δ` follows the branch through its folds
//! (jump-out and jump-in of a displacement-controlled test), with stability
//! flags, and locates the force maxima on the way.

use tabor_framework::continuation::{Bounds, ContinuationError, Direction, StepControl};
use tabor_framework::prelude::*;

use super::model::{Geometry, Micro};
use super::parameters::MicroParameters;
use super::problem::{MicroProblem, START_OFFSET};
use super::start::solve_from_flat;
use crate::error::{ModelError, Stage};
use crate::structure::Structure;
use crate::traction::TractionLaw;

/// Corrector iterations per retraction step aimed at (chord iterations are
/// cheap next to a step).
const TARGET_ITERATIONS: usize = 7;

/// Jacobian reuse of the fold and force-maximum location (the framework's
/// default is none): the extended system's Jacobian needs nested dual
/// numbers, and a chord step that contracts by 4 or more meets the same
/// tolerance (1e-10) for less.
const LOCATION_JACOBIAN_REUSE: f64 = 0.25;

/// Smallest contact radius the split geometry follows.
const MIN_CONTACT: f64 = 0.05;

/// How far out (in Δ) the split geometry's start is tried again where the
/// homotopy ended on a non-positive contact radius
/// ([`MicroProblem::attached`]).
const FURTHER_OUT: [f64; 3] = [0.1, 0.2, 0.3];

/// A computed retraction branch.
#[derive(Clone, Debug)]
pub struct Retraction {
    /// The branch in `delta`; outputs as in [`Micro`](super::Micro).
    pub branch: Branch,
    /// Position of the force `𝓕` among the outputs of the branch's points.
    pub force: usize,
    /// Apex height of the pressure-only bulge (0 without pressure); `H = Δ − 1 − W_c`.
    pub w_c: f64,
    /// Direction in which the branch was traced (decreasing: approached
    /// from far, see [`MicroProblem::retraction`]).
    pub direction: Direction,
}

impl<L: TractionLaw, S: Structure> MicroProblem<L, S> {
    /// Deflection of the membrane under the largest pull-off force, 2πγR_s,
    /// as a point load: `(π a 𝓕 𝓡_f²/c)^{1/3}` with `𝓕 = 2` (Föppl's
    /// point-loaded membrane, `W ~ (load 𝓡_f²/c)^{1/3}`, whose coefficient
    /// is near one; it gives H_c = 101 at λ_E = 1, 𝓡_f = 500, where the
    /// pull-off sits at 100.98). Large holes deflect this far before they
    /// let go, so the retraction's reach and step scale with it.
    pub fn point_load_deflection(&self) -> f64 {
        let values = MicroParameters::from_values(self.problem.parameter_values());
        let rf = self.problem.model().inner.rf;
        let load = std::f64::consts::PI * values.adhesion * 2.0;
        (load * rf * rf / values.compatibility).cbrt()
    }

    /// The attached state at `Δ = delta`: on the disc under pressure first
    /// by Newton from the bulge with the sphere moved to `delta` (where the
    /// adhesion deflects the stiff bulge little, as in the Bradley-like
    /// regime, this is one solve, and the tension homotopy from a flat
    /// membrane cannot climb a bulge 10⁷ z0 high), else by the homotopy.
    ///
    /// # Errors
    /// [`ModelError::SolveDuring`] the [`Stage::Start`] if the homotopy fails.
    pub fn attached(&self, delta: f64) -> Result<Solution, ModelError> {
        let mut problem = self.problem.clone();
        problem.set("delta", delta)?;
        if let (Some(bulge), Geometry::Disc) = (&self.bulge, self.geometry()) {
            let mut start = bulge.solution.clone();
            let shift = MicroParameters::of(&start).delta - delta;
            let m = start.states;
            start.values.iter_mut().step_by(m).for_each(|v| *v += shift);
            start.params[problem.index("delta")?] = delta;
            if let Ok(solution) = problem.solve(&Guess::Solution(&start), &self.newton) {
                return Ok(solution);
            }
        }
        let start =
            solve_from_flat(&mut problem, &self.newton).map_err(|e| e.during(Stage::Start))?;
        if self.geometry() == Geometry::Disc || MicroParameters::of(&start).contact > 0.0 {
            return Ok(start);
        }
        self.attached_from_further_out(problem, &start)
    }

    /// The split geometry's attached state at the Δ of `problem` where the
    /// homotopy there ended on a contact radius `a ≤ 0` (`wrong`): the outer
    /// side's map then passes through the centre, a solution of the
    /// equations but not of the film (a plate at λ_E = 274, 𝓡_f = 99,
    /// D̄ = 8905: a = −1.85 at Δ = 0.8, where Δ = 0.9 gives a = 21.3). The
    /// homotopy is run at Δ moved out by [`FURTHER_OUT`] steps (while the
    /// sphere still reaches the cut gap), and Newton brings a positive
    /// result back to Δ.
    ///
    /// # Errors
    /// [`ModelError::Unverified`] if no such start gives a positive contact
    /// radius at Δ.
    fn attached_from_further_out(
        &self,
        mut problem: BvpProblem<Micro<L, S>>,
        wrong: &Solution,
    ) -> Result<Solution, ModelError> {
        let delta = MicroParameters::of(wrong).delta;
        let gap = self.problem.model().inner.law.contact_gap();
        for step in FURTHER_OUT {
            if delta + step >= gap {
                break;
            }
            let mut out = problem.clone();
            out.set("delta", delta + step)?;
            let Ok(further) = solve_from_flat(&mut out, &self.newton) else {
                continue;
            };
            if MicroParameters::of(&further).contact <= 0.0 {
                continue;
            }
            problem.set_values(&further.params);
            problem.set("delta", delta)?;
            if let Ok(back) = problem.solve(&Guess::Solution(&further), &self.newton) {
                if MicroParameters::of(&back).contact > 0.0 {
                    return Ok(back);
                }
            }
        }
        Err(ModelError::Unverified {
            check: "the start's contact radius is positive".into(),
            detail: format!(
                "the tension homotopy at delta = {delta} ended at contact radius {:.4}, and starts further out did not give a positive one",
                MicroParameters::of(wrong).contact
            ),
        })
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
        let w_c = self.bulge_height();
        let near = match self.geometry() {
            Geometry::Disc => w_c + START_OFFSET,
            // The flat start of the homotopy must touch the cut gap.
            Geometry::Split => (w_c + START_OFFSET).min(START_OFFSET),
        };
        let reach = self.point_load_deflection();
        let far = w_c + 10.0 * self.lambda + 40.0 + reach;
        let (start, direction, bounds) = match self.attached(near) {
            Ok(start) => (
                start,
                Direction::Increasing,
                Bounds {
                    parameter_max: delta_max
                        .unwrap_or(w_c + 40.0 * self.lambda + 60.0 + 2.0 * reach),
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
                max: (2.0 + self.lambda).max(reach / 50.0),
                target_iterations: TARGET_ITERATIONS,
                ..Default::default()
            },
            bounds,
            direction,
            start_stable: Some(true),
            max_steps: 5000,
            newton: NewtonOptions {
                // A corrector that needs more has most likely left the
                // branch (the case above took 31): halve the step instead.
                max_iterations: 3 * TARGET_ITERATIONS,
                ..self.newton.clone()
            },
            location: NewtonOptions {
                jacobian_reuse: LOCATION_JACOBIAN_REUSE,
                ..ContinuationOptions::default().location
            },
            ..Default::default()
        };
        let palc = Palc {
            guards: StepGuards {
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
            },
            extrema: vec!["force".into()],
            // The model grades its own mesh to the contact line and bounds the
            // pull-off's error by a halved mesh (docs/notes.md: measured).
            mesh: MeshAdaptation::off(),
            ..Palc::default()
        };
        let force = self.output_index("force")?;
        let mut stopper = PullOffStop {
            force,
            enabled: stop_after_pull_off,
            direction,
            peak: None,
            folded_after_peak: false,
        };
        let mut both = (&mut stopper, observer);
        let branch = palc
            .run(&self.problem, &start, "delta", &options, &mut both)
            .map_err(|e: ContinuationError| ModelError::Continuation(Box::new(e)))?;
        Ok(Retraction {
            branch,
            force,
            w_c,
            direction,
        })
    }
}

/// Stops a branch once the pull-off is behind it: a force maximum located on
/// a stable segment, then the force below 90 % of it or a fold; or, when
/// retracting, the jump-out fold that ends the attached segment.
struct PullOffStop {
    /// Position of the force among the outputs.
    force: usize,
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
                .any(|outputs| outputs.get(self.force).is_none_or(|&force| force >= peak)),
            _ => true,
        }
    }

    fn on_point(&mut self, point: &BranchPoint, _: &Solution) -> Flow {
        match self.peak {
            Some(peak)
                if self.enabled
                    && (self.folded_after_peak || point.outputs[self.force] < 0.9 * peak) =>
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
                        .max(special.outputs[self.force]),
                );
            }
            SpecialKind::Fold
                if self.direction == Direction::Increasing
                    && special.stable_before == Some(true) =>
            {
                let f = special.outputs[self.force];
                self.peak = Some(self.peak.unwrap_or(f64::NEG_INFINITY).max(f));
                self.folded_after_peak = true;
            }
            SpecialKind::Fold if self.peak.is_some() => self.folded_after_peak = true,
            _ => {}
        }
    }
}
