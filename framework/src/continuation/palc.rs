//! Pseudo-arclength continuation (Keller 1977) with a tangent predictor,
//! step control by Newton effort and tangent angle, branch-switch guards,
//! fold detection and location, and located output extrema.

use num_dual::Dual64;

use super::arclength::{dot, factored_tangent, tangent, Arclength};
use super::branch::{
    Branch, BranchPoint, ContinuationError, Location, SpecialKind, SpecialPoint, StopReason,
};
use super::fold::locate_fold;
use super::options::{ContinuationOptions, Direction, Folds};
use crate::linalg::LinearSolver;
use crate::model::Model;
use crate::newton;
use crate::observe::{Flow, Observer};
use crate::problem::{BvpProblem, Solution};

/// Pseudo-arclength continuation; all settings live in [`ContinuationOptions`].
#[derive(Clone, Copy, Debug, Default)]
pub struct Palc;

/// State shared by the steps of one run.
struct Run<'a, M: Model + Clone> {
    problem: BvpProblem<M>,
    lambda: usize,
    active: Vec<usize>,
    weights: Vec<f64>,
    options: &'a ContinuationOptions,
    branch: Branch,
}

impl<M: Model + Clone> Run<'_, M> {
    fn fail(mut self, reason: String, ds: f64) -> ContinuationError {
        self.branch.stop = None;
        ContinuationError {
            branch: self.branch,
            reason,
            ds,
        }
    }

    fn point(
        &self,
        u: &[f64],
        tau: &[f64],
        ds: f64,
        iterations: usize,
        stable: Option<bool>,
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
        };
        (point, solution)
    }

    /// `d(output)/ds` along `tau`, by one dual-number evaluation of the outputs.
    fn output_slopes(&self, u: &[f64], tau: &[f64]) -> Vec<f64> {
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

    fn locate_fold_between(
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
        let located = match self.options.folds {
            Folds::Locate if wanted => {
                locate_fold(&self.problem, self.lambda, u, tau, &self.options.newton)
                    .map_err(|e| e.to_string())
            }
            Folds::Locate => Err("location declined by the observer".to_string()),
            _ => Err("location not requested".to_string()),
        };
        self.special(SpecialKind::Fold, index, u, located)
    }

    fn locate_extremum(&self, output: &str, index: usize, u: &[f64], tau: &[f64]) -> SpecialPoint {
        let nodes_values = u.len() - self.active.len();
        let attempt = || -> Result<super::fold::LocatedFold, String> {
            let mut prescribed = self.problem.clone();
            let value = self
                .problem
                .solution_from(u, &self.active)
                .output(output)
                .unwrap_or(f64::NAN);
            prescribed.set_values(&self.problem.solution_from(u, &self.active).params);
            prescribed
                .prescribe(output, value)
                .map_err(|e| e.to_string())?;
            let lambda_name = self.problem.parameter_names()[self.lambda].clone();
            prescribed.free(&lambda_name).map_err(|e| e.to_string())?;
            let target = prescribed.index(output).map_err(|e| e.to_string())?;
            let mut v = u.to_vec();
            v.push(value);
            let mut t = tau.to_vec();
            t.push(0.0);
            debug_assert_eq!(v.len(), nodes_values + self.active.len() + 1);
            locate_fold(&prescribed, target, &v, &t, &self.options.newton)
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

    fn special(
        &self,
        kind: SpecialKind,
        index: usize,
        u: &[f64],
        located: Result<super::fold::LocatedFold, String>,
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
                }
            }
        }
    }

    fn stop_reason(&self, point: &BranchPoint) -> Option<StopReason> {
        let b = &self.options.bounds;
        if point.parameter < b.parameter_min || point.parameter > b.parameter_max {
            return Some(StopReason::ParameterBound);
        }
        for (name, lo, hi) in &b.outputs {
            if let Some(i) = self.branch.output_names.iter().position(|n| n == name) {
                let v = point.outputs[i];
                if v < *lo || v > *hi {
                    return Some(StopReason::OutputBound {
                        output: name.clone(),
                    });
                }
            }
        }
        None
    }
}

/// One end of a step across which an output's slope changes sign.
struct Bracket {
    u: Vec<f64>,
    tau: Vec<f64>,
    slope: f64,
}

/// Halvings of a bracketing step when the extended Newton fails from both ends.
const EXTREMUM_HALVINGS: usize = 4;

impl Palc {
    /// Locate the extremum of output `j` inside the step between `ends` (of
    /// arclength `ds`): by Newton on the extended system from the end with
    /// the smaller slope, then from the other; if both fail (a sharp peak
    /// far from both ends), the step is halved by a corrector solve at its
    /// middle and the half that keeps the sign change is tried again.
    #[allow(clippy::too_many_arguments)]
    fn extremum_in<M: Model + Clone>(
        &self,
        run: &Run<'_, M>,
        system: &crate::problem::Discretised<'_, M>,
        solver: &mut LinearSolver,
        (name, j): (&str, usize),
        index: usize,
        ends: [Bracket; 2],
        ds: f64,
    ) -> SpecialPoint {
        let [mut a, mut b] = ends;
        let mut h = ds;
        let mut special = None;
        for _ in 0..=EXTREMUM_HALVINGS {
            let (first, second) = if a.slope.abs() <= b.slope.abs() {
                (&a, &b)
            } else {
                (&b, &a)
            };
            for end in [first, second] {
                let found = run.locate_extremum(name, index, &end.u, &end.tau);
                if matches!(found.location, Location::Converged { .. }) {
                    return found;
                }
                special = Some(found);
            }
            h *= 0.5;
            let direction: Vec<f64> = a.tau.iter().zip(&run.weights).map(|(t, w)| t * w).collect();
            let corrector = Arclength {
                inner: system,
                anchor: &a.u,
                direction: &direction,
                ds: h,
            };
            let predicted: Vec<f64> = a.u.iter().zip(&a.tau).map(|(x, t)| x + h * t).collect();
            let Ok(report) = newton::solve(&corrector, predicted, &run.options.newton, solver)
            else {
                break;
            };
            let u_mid = report.last_iterate;
            let Ok(tau_mid) = tangent(system, &u_mid, &direction, &run.weights, solver) else {
                break;
            };
            let slope = run.output_slopes(&u_mid, &tau_mid)[j];
            let mid = Bracket {
                u: u_mid,
                tau: tau_mid,
                slope,
            };
            if slope.signum() == a.slope.signum() {
                a = mid;
            } else {
                b = mid;
            }
        }
        special.unwrap_or_else(|| {
            run.special(
                SpecialKind::OutputExtremum {
                    output: name.to_string(),
                },
                index,
                &a.u,
                Err("no location attempted".into()),
            )
        })
    }

    /// Follow the branch through `start` in `parameter`.
    ///
    /// # Errors
    /// [`ContinuationError`] with the branch computed so far if the options
    /// are invalid, the start is not a solution, or the step size underflows.
    pub fn run<M: Model + Clone, O: Observer>(
        &self,
        problem: &BvpProblem<M>,
        start: &Solution,
        parameter: &str,
        options: &ContinuationOptions,
        observer: &mut O,
    ) -> Result<Branch, ContinuationError> {
        let free_names: Vec<String> = problem
            .free_parameters()
            .iter()
            .map(|&i| problem.parameter_names()[i].clone())
            .collect();
        let mut run = Run {
            problem: problem.clone(),
            lambda: 0,
            active: Vec::new(),
            weights: Vec::new(),
            options,
            branch: Branch::new(parameter.to_string(), free_names, problem.model().outputs()),
        };
        if let Err(e) = options.validate() {
            return Err(run.fail(e.to_string(), options.step.initial));
        }
        run.problem.set_values(&start.params);
        run.lambda = match run.problem.index(parameter) {
            Ok(i) if !problem.free_parameters().contains(&i) => i,
            Ok(_) => {
                return Err(run.fail(
                    format!("`{parameter}` is free; continue in a fixed parameter"),
                    0.0,
                ))
            }
            Err(e) => return Err(run.fail(e.to_string(), 0.0)),
        };
        let names = &run.branch.output_names;
        if let Some(unknown) = options
            .step
            .guarded_outputs
            .iter()
            .find(|g| !names.contains(g))
        {
            let why = format!(
                "step.guarded_outputs names `{unknown}`, which is not an output (outputs: {names:?})"
            );
            return Err(run.fail(why, 0.0));
        }
        run.active = problem.free_parameters().to_vec();
        run.active.push(run.lambda);
        let n_nodal = start.values.len();
        let k = run.active.len();
        run.weights = (0..n_nodal + k)
            .map(|j| {
                if j < n_nodal {
                    options.theta / n_nodal as f64
                } else {
                    (1.0 - options.theta) / k as f64
                }
            })
            .collect();
        let result = self.follow(&mut run, start, observer);
        observer.on_finish(&run.branch);
        match result {
            Ok(()) => Ok(run.branch),
            Err((reason, ds)) => Err(run.fail(reason, ds)),
        }
    }

    fn follow<M: Model + Clone, O: Observer>(
        &self,
        run: &mut Run<'_, M>,
        start: &Solution,
        observer: &mut O,
    ) -> Result<(), (String, f64)> {
        let options = run.options;
        let problem = run.problem.clone();
        let active = run.active.clone();
        let system = problem.discretised(&active);
        let mut solver = LinearSolver::new(options.newton.linear_algebra);
        let mut u = problem.unknowns(&start.values, &active);
        let n = u.len();
        let sign = if options.direction == Direction::Increasing {
            1.0
        } else {
            -1.0
        };
        let mut e_lambda = vec![0.0; n];
        e_lambda[n - 1] = sign;
        let mut tau = tangent(&system, &u, &e_lambda, &run.weights, &mut solver)
            .map_err(|e| (format!("no tangent at the start: {e}"), 0.0))?;
        let mut ds = options.step.initial;
        let mut stable = options.start_stable;
        let (first, solution) = run.point(&u, &tau, 0.0, start.newton_iterations, stable);
        let mut slopes = run.output_slopes(&u, &tau);
        let flow = observer.on_point(&first, &solution);
        run.branch.points.push(first);
        if flow == Flow::Stop {
            run.branch.stop = Some(StopReason::StoppedByObserver);
            return Ok(());
        }
        let mut direction: Vec<f64> = tau.iter().zip(&run.weights).map(|(t, w)| t * w).collect();
        while run.branch.points.len() <= options.max_steps {
            let predicted: Vec<f64> = u.iter().zip(&tau).map(|(x, t)| x + ds * t).collect();
            let corrector = Arclength {
                inner: &system,
                anchor: &u,
                direction: &direction,
                ds,
            };
            let corrected = newton::solve(&corrector, predicted, &options.newton, &mut solver);
            let (u_new, iterations) = match corrected {
                Ok(report) => (report.last_iterate.clone(), report.iterations),
                Err(e) => {
                    ds *= 0.5;
                    if ds < options.step.min {
                        return Err((format!("corrector failed: {e}"), ds));
                    }
                    continue;
                }
            };
            // The corrector's last factorisation is the bordered matrix at an
            // iterate near u_new; a fresh one only if that solve fails.
            let tau_new = match factored_tangent(&corrector, &u_new, &solver, &run.weights)
                .or_else(|_| tangent(&system, &u_new, &direction, &run.weights, &mut solver))
            {
                Ok(t) => t,
                Err(e) => return Err((format!("no tangent: {e}"), ds)),
            };
            let cos = dot(&run.weights, &tau_new, &tau).clamp(-1.0, 1.0);
            let (point, solution) = run.point(&u_new, &tau_new, ds, iterations, stable);
            let last = run
                .branch
                .points
                .last()
                .map(|p| p.outputs.clone())
                .unwrap_or_default();
            let jump = point
                .outputs
                .iter()
                .zip(&last)
                .zip(&run.branch.output_names)
                .filter(|(_, name)| {
                    options.step.guarded_outputs.is_empty()
                        || options.step.guarded_outputs.contains(name)
                })
                .any(|((a, b), _)| {
                    (a - b).abs() > options.step.max_output_change * b.abs().max(1.0)
                });
            if (cos.acos() > options.step.max_angle || jump) && ds > options.step.min * 2.0 {
                ds *= 0.5;
                continue;
            }
            let index = run.branch.points.len();
            if tau_new[n - 1].signum() != tau[n - 1].signum() && options.folds != Folds::Ignore {
                let wanted = observer.wants_location(&SpecialKind::Fold, [&last, &point.outputs]);
                let special =
                    run.locate_fold_between(index, [(&u, &tau), (&u_new, &tau_new)], wanted);
                observer.on_special(&special);
                run.branch.specials.push(special);
                stable = stable.map(|s| !s);
            }
            let point = BranchPoint { stable, ..point };
            let new_slopes = run.output_slopes(&u_new, &tau_new);
            for name in &options.extrema {
                if let Some(j) = run.branch.output_names.iter().position(|o| o == name) {
                    if new_slopes[j].signum() != slopes[j].signum() {
                        let ends = [
                            Bracket {
                                u: u.clone(),
                                tau: tau.clone(),
                                slope: slopes[j],
                            },
                            Bracket {
                                u: u_new.clone(),
                                tau: tau_new.clone(),
                                slope: new_slopes[j],
                            },
                        ];
                        let special =
                            self.extremum_in(run, &system, &mut solver, (name, j), index, ends, ds);
                        observer.on_special(&special);
                        run.branch.specials.push(special);
                    }
                }
            }
            let flow = observer.on_point(&point, &solution);
            let stop = run.stop_reason(&point);
            run.branch.points.push(point);
            u = u_new;
            tau = tau_new;
            slopes = new_slopes;
            direction = tau.iter().zip(&run.weights).map(|(t, w)| t * w).collect();
            if flow == Flow::Stop {
                run.branch.stop = Some(StopReason::StoppedByObserver);
                return Ok(());
            }
            if let Some(reason) = stop {
                run.branch.stop = Some(reason);
                return Ok(());
            }
            let factor =
                (options.step.target_iterations as f64 / iterations.max(1) as f64).clamp(0.5, 2.0);
            ds = (ds * factor).min(options.step.max);
        }
        run.branch.stop = Some(StopReason::MaxSteps);
        Ok(())
    }
}
