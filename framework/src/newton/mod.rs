//! Damped Newton with Deuflhard's natural monotonicity test.
//!
//! Each iteration factorises the Jacobian once, takes the correction
//! `Δ = −J⁻¹R`, and accepts the damped trial `u + λΔ` when the simplified
//! correction `Δ̄ = −J⁻¹R(u + λΔ)` (same factorisation) is smaller:
//! `‖Δ̄‖ ≤ (1 − λ/4)‖Δ‖` (Deuflhard 2004, NLEQ-ERR). Trials with a
//! non-finite residual (a gap driven through zero) are damped too. The run
//! has converged when the scaled step is below one (relative tolerance
//! `relative_tolerance`, absolute floor `absolute_tolerance`) **and** every
//! residual row is below `residual_tolerance` times the magnitude of the
//! terms that cancel in it. Steps are scaled by each unknown's typical
//! magnitude ([`NonlinearSystem::step_scales`]): for a discretised BVP the
//! largest magnitude of its state over the mesh, so a state passing through
//! zero is held to `relative_tolerance` of its size, not to the absolute
//! floor at the nodes where it is small (the monotonicity test is then not
//! ruled by those nodes' rounding).
//!
//! **Jacobian reuse**: after a full step whose simplified correction shows a
//! contraction `Θ = ‖Δ̄‖/‖Δ‖` below `jacobian_reuse`, the next iteration keeps
//! the Jacobian and its factorisation (a chord step, costing one residual and
//! one solve instead of a Jacobian and a factorisation), provided such steps
//! can reach the tolerance within the iteration budget; the simplified
//! correction already computed is that step. If a reused Jacobian's full
//! step fails the monotonicity test, the iteration is redone with a fresh
//! one, so damping always works with a current Jacobian.

mod options;

pub use options::NewtonOptions;

use crate::error::{
    ColumnLocation, NewtonError, NewtonFailure, NewtonReport, NonFiniteResidual, RowLocation,
};
use crate::jacobian::Jacobian;
use crate::linalg::LinearSolver;

/// A square nonlinear system `R(u) = 0` with a block Jacobian.
pub trait NonlinearSystem {
    /// Number of unknowns (= equations).
    fn unknowns(&self) -> usize;
    /// An empty Jacobian of the right shape.
    fn new_jacobian(&self) -> Jacobian;
    /// `spare` (a Jacobian of an earlier solve) brought to this system's
    /// shape, reusing its storage: large Jacobians then cost no allocation
    /// and zeroing per solve. Every entry is overwritten by
    /// [`NonlinearSystem::jacobian`] before it is read. Default: a new one.
    fn reshape_jacobian(&self, spare: Jacobian) -> Jacobian {
        drop(spare);
        self.new_jacobian()
    }
    /// `r = R(u)`.
    fn residual(&self, u: &[f64], r: &mut [f64]);
    /// `jac = R'(u)`.
    fn jacobian(&self, u: &[f64], jac: &mut Jacobian);
    /// `out = R'(u) v`, without forming the Jacobian.
    fn jacobian_product(&self, u: &[f64], v: &[f64], out: &mut [f64]);
    /// Where row `row` comes from.
    fn row_location(&self, row: usize) -> RowLocation;
    /// Which unknown column `column` is.
    fn column_location(&self, column: usize) -> ColumnLocation;
    /// `scales` = the typical magnitude of each unknown at `u`: a step is
    /// measured against `absolute_tolerance + relative_tolerance · scale`.
    /// Default `|u_i|`. A discretised BVP gives each state its largest
    /// magnitude over the mesh, so that a state passing through zero is not
    /// held to the absolute floor there (as COLNEW's tolerances are per
    /// component, not per node).
    fn step_scales(&self, u: &[f64], scales: &mut Vec<f64>) {
        scales.clear();
        scales.extend(u.iter().map(|x| x.abs()));
    }
    /// The residual `r` at `u` has a non-finite row: which one and why.
    /// Default: the first such row. A discretised BVP names the row whose
    /// state's right-hand side is not finite first, and where.
    fn non_finite_residual(&self, u: &[f64], r: &[f64]) -> NonFiniteResidual {
        let _ = u;
        let row = r.iter().position(|v| !v.is_finite()).unwrap_or(0);
        NonFiniteResidual {
            row: self.row_location(row),
            value: r[row],
            state: None,
            x: None,
        }
    }
}

/// Scaled RMS norm `sqrt(mean((v_j / (atol + rtol s_j))²))`, with the
/// scales `s` of the iterate ([`NonlinearSystem::step_scales`]).
fn scaled_norm(v: &[f64], scales: &[f64], options: &NewtonOptions) -> f64 {
    let sum: f64 = v
        .iter()
        .zip(scales)
        .map(|(d, x)| {
            let w = options.absolute_tolerance + options.relative_tolerance * x;
            (d / w).powi(2)
        })
        .sum();
    (sum / v.len().max(1) as f64).sqrt()
}

/// Largest `|r_i| / magnitude_i` and its row.
fn worst_scaled_row(r: &[f64], magnitudes: &[f64]) -> (f64, usize) {
    r.iter()
        .zip(magnitudes)
        .map(|(ri, mi)| ri.abs() / (mi + f64::MIN_POSITIVE))
        .enumerate()
        .fold((0.0, 0), |(best, at), (i, v)| {
            if v > best || v.is_nan() {
                (v, i)
            } else {
                (best, at)
            }
        })
}

/// Solve `R(u) = 0` from `u0`.
///
/// # Errors
/// [`NewtonError::NotConverged`] with the report (iterations, residual and
/// step history, the worst row and the last iterate).
pub fn solve<S: NonlinearSystem>(
    system: &S,
    u0: Vec<f64>,
    options: &NewtonOptions,
    solver: &mut LinearSolver,
) -> Result<NewtonReport, NewtonError> {
    let mut jac = match solver.spare_jacobian.take() {
        Some(spare) => system.reshape_jacobian(spare),
        None => system.new_jacobian(),
    };
    let result = iterate(system, u0, options, solver, &mut jac);
    solver.spare_jacobian = Some(jac);
    result
}

/// The iteration of [`solve`], with the Jacobian storage given.
fn iterate<S: NonlinearSystem>(
    system: &S,
    u0: Vec<f64>,
    options: &NewtonOptions,
    solver: &mut LinearSolver,
    jac: &mut Jacobian,
) -> Result<NewtonReport, NewtonError> {
    let n = system.unknowns();
    let mut u = u0;
    let mut r = vec![0.0; n];
    let mut report = NewtonReport {
        iterations: 0,
        jacobians: 0,
        residual_norms: Vec::new(),
        step_norms: Vec::new(),
        damping: Vec::new(),
        worst_row: None,
        failure: None,
        last_iterate: Vec::new(),
    };
    let fail = |mut report: NewtonReport, u: Vec<f64>, why: NewtonFailure| {
        report.failure = Some(why);
        report.last_iterate = u;
        Err(NewtonError::NotConverged(Box::new(report)))
    };
    system.residual(&u, &mut r);
    if r.iter().any(|v| !v.is_finite()) {
        let at = system.non_finite_residual(&u, &r);
        return fail(report, u, NewtonFailure::NonFiniteStart(at));
    }
    let mut damping: f64 = 1.0;
    let mut trial = vec![0.0; n];
    let mut r_trial = vec![0.0; n];
    let mut simplified = vec![0.0; n];
    let mut magnitudes = Vec::new();
    let mut scales = Vec::with_capacity(n);
    let mut reuse = false;
    let mut previous_step = f64::NAN;
    let mut chord_step: Option<Vec<f64>> = None;
    // An iteration whose reused Jacobian failed the monotonicity test is
    // redone with a fresh one and not counted: at most one redo per iteration.
    let mut iteration = 0;
    while iteration < options.max_iterations {
        report.iterations = iteration + 1;
        iteration += 1;
        if !reuse {
            system.jacobian(&u, jac);
            report.jacobians += 1;
            // The row scales while this Jacobian is in use. They weight
            // every entry by a positive factor, so a zero scale is a zero
            // row and a non-finite one a row with a NaN or infinite entry.
            magnitudes = jac.row_magnitudes(&u, options.absolute_tolerance);
            if let Some(row) = magnitudes.iter().position(|v| !v.is_finite() || *v == 0.0) {
                let failure = NewtonFailure::DegenerateRow {
                    row: system.row_location(row),
                    non_finite: !magnitudes[row].is_finite(),
                };
                return fail(report, u, failure);
            }
            if let Err(e) = solver.factor(jac, |c| system.column_location(c)) {
                return fail(report, u, NewtonFailure::Linear(e));
            }
        }
        let (res_norm, worst) = worst_scaled_row(&r, &magnitudes);
        report.residual_norms.push(res_norm);
        report.worst_row = Some(system.row_location(worst));
        // With the Jacobian kept, the simplified correction of the last
        // monotonicity test is already this iteration's step.
        let step = match chord_step.take() {
            Some(step) if reuse => step,
            _ => {
                let mut step: Vec<f64> = r.iter().map(|v| -v).collect();
                if let Err(e) = solver.solve(&mut step) {
                    return fail(report, u, NewtonFailure::Linear(e));
                }
                step
            }
        };
        system.step_scales(&u, &mut scales);
        let step_norm = scaled_norm(&step, &scales, options);
        report.step_norms.push(step_norm);
        if step_norm <= 1.0 && res_norm <= options.residual_tolerance.sqrt() {
            // In the region of quadratic convergence: take the full step and test the residual.
            u.iter_mut().zip(&step).for_each(|(x, d)| *x += d);
            system.residual(&u, &mut r);
            let (res_norm, worst) = worst_scaled_row(&r, &magnitudes);
            report.residual_norms.push(res_norm);
            report.worst_row = Some(system.row_location(worst));
            report.damping.push(1.0);
            if res_norm <= options.residual_tolerance {
                report.last_iterate = u;
                return Ok(report);
            }
            // Keep the Jacobian only if this correction was well below the last.
            reuse = step_norm < options.jacobian_reuse * previous_step;
            previous_step = step_norm;
            continue;
        }
        damping = if reuse { 1.0 } else { (damping * 2.0).min(1.0) };
        let mut contraction = f64::INFINITY;
        let mut accepted = false;
        loop {
            if damping < options.min_damping {
                // No damped step reduces the (scaled) correction: either the
                // iterate is already a solution to rounding level (the residual
                // test passes; the step norm is then rounding noise of an
                // ill-conditioned solve) or Newton has truly failed.
                if res_norm <= options.residual_tolerance {
                    report.last_iterate = u;
                    return Ok(report);
                }
                return fail(report, u, NewtonFailure::DampingUnderflow);
            }
            trial
                .iter_mut()
                .zip(&u)
                .zip(&step)
                .for_each(|((t, x), d)| *t = x + damping * d);
            system.residual(&trial, &mut r_trial);
            if r_trial.iter().all(|v| v.is_finite()) {
                simplified
                    .iter_mut()
                    .zip(&r_trial)
                    .for_each(|(s, v)| *s = -v);
                if solver.solve(&mut simplified).is_ok() {
                    // Scaled at `u`, like the step it is compared with
                    // (NLEQ-ERR): scaled at the trial, a state passing
                    // near zero there would change the weights and fail
                    // good steps (the Fig 4a sweep: 1.57 → 1.2 s).
                    let simplified_norm = scaled_norm(&simplified, &scales, options);
                    contraction = simplified_norm / step_norm;
                    accepted =
                        simplified_norm <= (1.0 - damping / 4.0) * step_norm || step_norm <= 1.0;
                    if accepted {
                        break;
                    }
                }
            }
            if reuse {
                // A stale Jacobian is no ground for damping: refresh it.
                break;
            }
            damping *= 0.5;
        }
        if reuse && !accepted {
            reuse = false;
            iteration -= 1;
            report.residual_norms.pop();
            report.step_norms.pop();
            continue;
        }
        report.damping.push(damping);
        std::mem::swap(&mut u, &mut trial);
        std::mem::swap(&mut r, &mut r_trial);
        // Chord steps from here shrink the correction (now Θ·‖Δ‖) by Θ each:
        // reuse only if they can reach the tolerance within the budget.
        let needed = (contraction * step_norm).max(1.0).ln() / -contraction.ln();
        reuse = damping == 1.0
            && contraction < options.jacobian_reuse
            && (iteration as f64) + needed < options.max_iterations as f64;
        if reuse {
            chord_step = Some(simplified.clone());
        }
        previous_step = step_norm;
        log::trace!("newton {iteration}: |R| = {res_norm:.3e}, |step| = {step_norm:.3e}, damping = {damping}");
    }
    fail(report, u, NewtonFailure::MaxIterations)
}
