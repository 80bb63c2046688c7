//! [`Run`]: the state of one pseudo-arclength run and what each step does
//! with a new point (its branch point, output slopes, special points,
//! stopping).

use num_dual::Dual64;

use super::branch::{
    Branch, BranchPoint, ContinuationError, ContinuationFailure, Location, SpecialKind,
    SpecialPoint, StopReason,
};
use super::fold::{locate_fold, LocatedFold};
use super::options::ContinuationOptions;
use super::palc::{Folds, Palc};
use crate::model::Model;
use crate::problem::{BvpProblem, Solution};

/// Share of a guarded output's allowed change that a step is sized to
/// predict ([`Run::guarded_step`]), leaving room for the branch's curvature.
const PREDICTED_SHARE: f64 = 0.8;

/// State shared by the steps of one run.
pub(super) struct Run<'a, M: Model + Clone> {
    /// The problem, its parameters set from the start.
    pub problem: BvpProblem<M>,
    /// Index of the continued parameter.
    pub lambda: usize,
    /// The active parameters: the free ones, then the continued one.
    pub active: Vec<usize>,
    /// Weights of the arclength norm.
    pub weights: Vec<f64>,
    /// The run's options.
    pub options: &'a ContinuationOptions,
    /// The algorithm's settings.
    pub palc: &'a Palc,
    /// The branch so far.
    pub branch: Branch,
}

impl<M: Model + Clone> Run<'_, M> {
    pub(super) fn fail(mut self, reason: ContinuationFailure, ds: f64) -> ContinuationError {
        self.branch.stop = None;
        ContinuationError {
            branch: self.branch,
            reason,
            ds,
        }
    }

    /// The branch point at `u` (tangent `tau`, reached by a step `ds` in
    /// `iterations`) with its solution; `estimate` is its worst residual
    /// estimate, if computed.
    pub(super) fn point(
        &self,
        (u, tau): (&[f64], &[f64]),
        ds: f64,
        iterations: usize,
        stable: Option<bool>,
        estimate: Option<f64>,
    ) -> (BranchPoint, Solution) {
        let solution = self.problem.solution_from(u, &self.active);
        let k = self.active.len();
        let tail = &u[u.len() - k..];
        let point = BranchPoint {
            parameter: tail[k - 1],
            free: tail[..k - 1].to_vec(),
            outputs: solution.outputs.clone(),
            tangent_parameter: tau[u.len() - 1],
            ds,
            newton_iterations: iterations,
            stable,
            intervals: self.problem.mesh.intervals(),
            estimate,
        };
        (point, solution)
    }

    /// `d(output)/ds` along `tau`, by one dual-number evaluation of the outputs.
    pub(super) fn output_slopes(&self, u: &[f64], tau: &[f64]) -> Vec<f64> {
        let model = self.problem.model();
        let m = model.states();
        let nodes = self.problem.mesh.nodes().len();
        let lift = |range: std::ops::Range<usize>| -> Vec<Dual64> {
            range.map(|j| Dual64::new(u[j], tau[j])).collect()
        };
        let ya = lift(0..m);
        let yb = lift((nodes - 1) * m..nodes * m);
        let mut p: Vec<Dual64> = self
            .problem
            .parameter_values()
            .iter()
            .map(|&v| Dual64::from(v))
            .collect();
        for (s, &i) in self.active.iter().enumerate() {
            p[i] = Dual64::new(u[nodes * m + s], tau[nodes * m + s]);
        }
        let mut o = vec![Dual64::from(0.0); model.outputs().len()];
        model.output(&ya, &yb, &p, &[], &mut o);
        o.iter().map(|d| d.eps).collect()
    }

    pub(super) fn locate_fold_between(
        &self,
        index: usize,
        candidates: [(&[f64], &[f64]); 2],
        wanted: bool,
    ) -> SpecialPoint {
        let pick = if candidates[0].1.last().unwrap_or(&0.0).abs()
            <= candidates[1].1.last().unwrap_or(&0.0).abs()
        {
            0
        } else {
            1
        };
        let (u, tau) = candidates[pick];
        let located = match self.palc.folds {
            Folds::Locate if wanted => {
                let parameter = &self.branch.parameter_name;
                locate_fold(&self.problem, parameter, u, tau, &self.options.location)
                    .map_err(|e| e.to_string())
            }
            Folds::Locate => Err("location declined by the observer".to_string()),
            _ => Err("location not requested".to_string()),
        };
        self.special(SpecialKind::Fold, index, u, located)
    }

    pub(super) fn locate_extremum(
        &self,
        output: &str,
        index: usize,
        u: &[f64],
        tau: &[f64],
    ) -> SpecialPoint {
        let nodes_values = u.len() - self.active.len();
        // The extremum is the fold of the problem with `output` prescribed
        // (a parameter named like it) and the continued parameter freed.
        let attempt = || -> Result<LocatedFold, String> {
            let mut prescribed = self.problem.clone();
            let here = self.problem.solution_from(u, &self.active);
            let value = here.output(output).unwrap_or(f64::NAN);
            prescribed.set_values(&here.params);
            prescribed
                .prescribe(output, value)
                .map_err(|e| e.to_string())?;
            prescribed
                .free(&self.branch.parameter_name)
                .map_err(|e| e.to_string())?;
            let mut v = u.to_vec();
            v.push(value);
            let mut t = tau.to_vec();
            t.push(0.0);
            debug_assert_eq!(v.len(), nodes_values + self.active.len() + 1);
            locate_fold(&prescribed, output, &v, &t, &self.options.location)
                .map_err(|e| e.to_string())
        };
        self.special(
            SpecialKind::OutputExtremum {
                output: output.to_string(),
            },
            index,
            u,
            attempt(),
        )
    }

    pub(super) fn special(
        &self,
        kind: SpecialKind,
        index: usize,
        u: &[f64],
        located: Result<LocatedFold, String>,
    ) -> SpecialPoint {
        let names = self.problem.parameter_names();
        let stable_before = self.branch.points.last().and_then(|p| p.stable);
        match located {
            Ok(fold) => {
                let s = fold.solution.clone();
                SpecialPoint {
                    kind,
                    index,
                    parameter: s.params[self.lambda],
                    free: self.active[..self.active.len() - 1]
                        .iter()
                        .map(|&i| s.parameter(&names[i]).unwrap_or(f64::NAN))
                        .collect(),
                    outputs: s.outputs.clone(),
                    location: Location::Converged {
                        residual: fold.residual,
                        iterations: fold.iterations,
                    },
                    stable_before,
                    located: Some(Box::new(fold)),
                    bifurcation: None,
                }
            }
            Err(reason) => {
                let k = self.active.len();
                let tail = &u[u.len() - k..];
                SpecialPoint {
                    kind,
                    index,
                    parameter: tail[k - 1],
                    free: tail[..k - 1].to_vec(),
                    outputs: self.problem.solution_from(u, &self.active).outputs,
                    location: Location::Bracketed { reason },
                    stable_before,
                    located: None,
                    bifurcation: None,
                }
            }
        }
    }

    /// Whether a step to `point` turns too far (`cos` of the angle between
    /// the tangents) or jumps in a guarded output from `last`, while the
    /// step `ds` can still be halved.
    pub(super) fn rejected(&self, point: &BranchPoint, last: &[f64], cos: f64, ds: f64) -> bool {
        let jump = self
            .guarded(last)
            .any(|(j, allowed)| (point.outputs[j] - last[j]).abs() > allowed);
        (cos.acos() > self.palc.guards.max_angle || jump) && ds > self.options.step.min * 2.0
    }

    /// The guarded outputs' indices, each with the change of it from
    /// `last` that a step may make.
    fn guarded<'b>(&'b self, last: &'b [f64]) -> impl Iterator<Item = (usize, f64)> + 'b {
        let guards = &self.palc.guards;
        self.branch
            .output_names
            .iter()
            .zip(last)
            .enumerate()
            .filter(|(_, (name, _))| {
                guards.guarded_outputs.is_empty() || guards.guarded_outputs.contains(name)
            })
            .map(|(j, (_, b))| (j, guards.max_output_change * b.abs().max(1.0)))
    }

    /// `ds` shortened so that no guarded output, moving along its `slopes`
    /// from `last`, is predicted to change by more than [`PREDICTED_SHARE`]
    /// of what the guard allows: a step the guard rejects costs a corrector.
    /// Never below the smallest step the guard applies to.
    pub(super) fn guarded_step(&self, ds: f64, slopes: &[f64], last: &[f64]) -> f64 {
        let floor = self.options.step.min * 2.0;
        self.guarded(last)
            .map(|(j, allowed)| PREDICTED_SHARE * allowed / slopes[j].abs())
            .fold(ds, f64::min)
            .max(floor.min(ds))
    }

    pub(super) fn stop_reason(&self, point: &BranchPoint) -> Option<StopReason> {
        let names = &self.branch.output_names;
        self.options
            .bounds
            .crossed(point.parameter, &point.outputs, names)
    }
}
