//! The stepping loop of [`Palc`]: predict along the tangent, correct on
//! the arclength, guard, adapt the mesh, detect and locate what the settings
//! ask for, grow or shrink the step.

use super::super::adapt::worst;
use super::super::arclength::{dot, factored_tangent, tangent, Arclength};
use super::super::branch::{BranchPoint, ContinuationFailure, SpecialKind, StopReason};
use super::super::branch_point::{tangent_and_determinant, BranchPointMode, SignChange};
use super::super::event::Step;
use super::super::extremum::Bracket;
use super::super::options::Direction;
use super::super::run::Run;
use super::{Folds, Palc};
use crate::linalg::LinearSolver;
use crate::model::Model;
use crate::newton;
use crate::observe::{Flow, Observer};
use crate::problem::Solution;

/// Re-meshings of one step before it is halved instead: a step whose end
/// keeps outgrowing a mesh adapted to both its ends is too long.
const MAX_REMESHES_PER_STEP: usize = 2;

impl Palc {
    pub(super) fn follow<M: Model + Clone, O: Observer>(
        &self,
        run: &mut Run<'_, M>,
        start: &Solution,
        observer: &mut O,
        solver: &mut LinearSolver,
        orientation: Option<&[f64]>,
    ) -> Result<(), (ContinuationFailure, f64)> {
        let options = run.options;
        let active = run.active.clone();
        let adapt = self.mesh.enabled;
        let mut u = run.problem.unknowns(&start.values, &active);
        let sign = if options.direction == Direction::Increasing {
            1.0
        } else {
            -1.0
        };
        let mut e_lambda = vec![0.0; u.len()];
        e_lambda[u.len() - 1] = sign;
        if let Some(c) = orientation {
            e_lambda = c.to_vec();
        }
        let detect = self.branch_points.mode != BranchPointMode::Ignore;
        let system = run.problem.discretised(&active);
        let mut tau = tangent(&system, &u, &e_lambda, &run.weights, solver)
            .map_err(|e| (ContinuationFailure::NoTangent(e), 0.0))?;
        let fail = |e: ContinuationFailure| (e, 0.0);
        // The estimate at `u` on the current mesh (adaptation on).
        let mut estimate = Vec::new();
        if adapt {
            estimate = run.estimate(&u).map_err(fail)?;
            if worst(&estimate).1 > self.mesh.tolerance {
                let moved = run.remeshed(&u, &tau, &[&estimate], solver).map_err(fail)?;
                (u, tau, estimate) = (moved.u, moved.tau, moved.estimate);
            }
        }
        let worst_of = |e: &[f64]| adapt.then(|| worst(e).1);
        // The bifurcation test function at `u` (on the current mesh).
        let mut determinant = match detect {
            true => Some(
                run.determinant_here(&u, &tau, solver)
                    .map_err(|e| fail(ContinuationFailure::NoTangent(e)))?,
            ),
            false => None,
        };
        let mut ds = options.step.initial;
        let mut stable = options.start_stable;
        let (first, solution) = run.point(
            (&u, &tau),
            0.0,
            start.newton_iterations,
            stable,
            worst_of(&estimate),
        );
        let mut slopes = run.output_slopes(&u, &tau);
        let flow = observer.on_point(&first, &solution);
        run.branch.points.push(first);
        if flow == Flow::Stop {
            run.branch.stop = Some(StopReason::StoppedByObserver);
            return Ok(());
        }
        let mut direction: Vec<f64> = tau.iter().zip(&run.weights).map(|(t, w)| t * w).collect();
        let mut remeshes = 0;
        let corrector_newton = options.step.corrector(&options.newton);
        while run.branch.points.len() <= options.max_steps {
            if let Some(last) = run.branch.points.last() {
                ds = run.guarded_step(ds, &slopes, &last.outputs);
            }
            let system = run.problem.discretised(&active);
            let predicted: Vec<f64> = u.iter().zip(&tau).map(|(x, t)| x + ds * t).collect();
            let corrector = Arclength {
                inner: &system,
                anchor: &u,
                direction: &direction,
                ds,
            };
            let corrected = newton::solve(&corrector, predicted, &corrector_newton, solver);
            let (u_new, iterations) = match corrected {
                Ok(report) => (report.last_iterate.clone(), report.iterations),
                Err(e) => {
                    ds *= 0.5;
                    if ds < options.step.min {
                        return Err((ContinuationFailure::Corrector(e), ds));
                    }
                    continue;
                }
            };
            // The corrector's last factorisation is the bordered matrix at an
            // iterate near u_new; a fresh one only if that solve fails.
            // With branch points detected, a fresh factorisation at u_new
            // gives the tangent and the test function together.
            let fresh = detect.then(|| {
                tangent_and_determinant(&system, &u_new, &direction, &run.weights, solver)
            });
            let found = match fresh {
                Some(found) => found.map(|(t, d)| (t, Some(d))),
                None => factored_tangent(&corrector, &u_new, solver, &run.weights)
                    .or_else(|_| tangent(&system, &u_new, &direction, &run.weights, solver))
                    .map(|t| (t, None)),
            };
            let (tau_new, determinant_new) = match found {
                Ok(found) => found,
                Err(e) => return Err((ContinuationFailure::NoTangent(e), ds)),
            };
            system.keep_stages();
            let cos = dot(&run.weights, &tau_new, &tau).clamp(-1.0, 1.0);
            let estimate_new = if adapt {
                run.estimate(&u_new).map_err(|e| (e, ds))?
            } else {
                Vec::new()
            };
            let (point, solution) = run.point(
                (&u_new, &tau_new),
                ds,
                iterations,
                stable,
                worst_of(&estimate_new),
            );
            let last = run
                .branch
                .points
                .last()
                .map(|p| p.outputs.clone())
                .unwrap_or_default();
            if run.rejected(&point, &last, cos, ds) {
                ds *= 0.5;
                continue;
            }
            if adapt && worst(&estimate_new).1 > self.mesh.tolerance {
                // Retry the step from its start moved onto a mesh that
                // resolves both its ends; halve it if that keeps failing.
                remeshes += 1;
                if remeshes > MAX_REMESHES_PER_STEP {
                    ds *= 0.5;
                    if ds < options.step.min {
                        let intervals = run.problem.mesh.intervals();
                        return Err((run.mesh_limit(&[&estimate_new], intervals), ds));
                    }
                    continue;
                }
                let moved = run
                    .remeshed(&u, &tau, &[&estimate, &estimate_new], solver)
                    .map_err(|e| (e, ds))?;
                (u, tau, estimate) = (moved.u, moved.tau, moved.estimate);
                if detect {
                    let d = run.determinant_here(&u, &tau, solver);
                    determinant = Some(d.map_err(|e| (ContinuationFailure::NoTangent(e), ds))?);
                }
                slopes = run.output_slopes(&u, &tau);
                direction = tau.iter().zip(&run.weights).map(|(t, w)| t * w).collect();
                continue;
            }
            remeshes = 0;
            let index = run.branch.points.len();
            let n = u.len();
            if tau_new[n - 1].signum() != tau[n - 1].signum() && self.folds != Folds::Ignore {
                let wanted = observer.wants_location(&SpecialKind::Fold, [&last, &point.outputs]);
                let special =
                    run.locate_fold_between(index, [(&u, &tau), (&u_new, &tau_new)], wanted);
                observer.on_special(&special);
                run.branch.specials.push(special);
                stable = stable.map(|s| !s);
            }
            if let (Some(before), Some(after)) = (determinant, determinant_new) {
                if before.0 != 0.0 && before.0 * after.0 <= 0.0 {
                    let change = SignChange {
                        index,
                        u: [&u, &u_new],
                        tau: [&tau, &tau_new],
                        direction: &direction,
                        ds,
                        determinant: [before, after],
                    };
                    let wanted =
                        observer.wants_location(&SpecialKind::Bifurcation, [&last, &point.outputs]);
                    let special = run.bifurcation_in(&system, solver, &change, wanted);
                    observer.on_special(&special);
                    run.branch.specials.push(special);
                }
            }
            let point = BranchPoint { stable, ..point };
            let new_slopes = run.output_slopes(&u_new, &tau_new);
            for name in &self.extrema {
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
                        let special = run.extremum_in(&system, solver, (name, j), index, ends, ds);
                        observer.on_special(&special);
                        run.branch.specials.push(special);
                    }
                }
            }
            let step = Step {
                index,
                u: [&u, &u_new],
                point: &point,
            };
            let event = run.events_in(&step, observer).map_err(|e| (e, ds))?;
            if let Some((point, solution, reason)) = event {
                observer.on_point(&point, &solution);
                run.branch.points.push(point);
                run.branch.stop = Some(reason);
                return Ok(());
            }
            let flow = observer.on_point(&point, &solution);
            let stop = run.stop_reason(&point);
            run.branch.points.push(point);
            u = u_new;
            tau = tau_new;
            estimate = estimate_new;
            determinant = determinant_new;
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
            ds = options.step.grown(ds, iterations);
        }
        run.branch.stop = Some(StopReason::MaxSteps);
        Ok(())
    }
}
