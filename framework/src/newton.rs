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
//! terms that cancel in it.

use crate::error::{ColumnLocation, NewtonError, NewtonFailure, NewtonReport, RowLocation};
use crate::jacobian::Jacobian;
use crate::linalg::{LinearAlgebra, LinearSolver};

/// A square nonlinear system `R(u) = 0` with a block Jacobian.
pub trait NonlinearSystem {
    /// Number of unknowns (= equations).
    fn unknowns(&self) -> usize;
    /// An empty Jacobian of the right shape.
    fn new_jacobian(&self) -> Jacobian;
    /// `r = R(u)`.
    fn residual(&self, u: &[f64], r: &mut [f64]);
    /// `jac = R'(u)`.
    fn jacobian(&self, u: &[f64], jac: &mut Jacobian);
    /// Where row `row` comes from.
    fn row_location(&self, row: usize) -> RowLocation;
    /// Which unknown column `column` is.
    fn column_location(&self, column: usize) -> ColumnLocation;
}

/// Newton options. Defaults are in the `Default` impl right below.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(default)]
pub struct NewtonOptions {
    /// Maximum number of iterations (≥ 1).
    pub max_iterations: usize,
    /// Relative step tolerance (> 0).
    pub relative_tolerance: f64,
    /// Absolute step tolerance, the floor of the step weights (> 0).
    pub absolute_tolerance: f64,
    /// Residual tolerance relative to the size of the terms in each row (> 0).
    pub residual_tolerance: f64,
    /// Smallest damping factor tried before giving up, in (0, 1].
    pub min_damping: f64,
    /// Linear solver policy.
    pub linear_algebra: LinearAlgebra,
}

impl Default for NewtonOptions {
    fn default() -> Self {
        Self {
            max_iterations: 40,
            relative_tolerance: 1e-9,
            absolute_tolerance: 1e-12,
            residual_tolerance: 1e-9,
            min_damping: 1e-5,
            linear_algebra: LinearAlgebra::Banded,
        }
    }
}

/// Scaled RMS norm `sqrt(mean((v_j / (atol + rtol |u_j|))²))`.
fn scaled_norm(v: &[f64], u: &[f64], options: &NewtonOptions) -> f64 {
    let sum: f64 = v
        .iter()
        .zip(u)
        .map(|(d, x)| {
            let w = options.absolute_tolerance + options.relative_tolerance * x.abs();
            (d / w).powi(2)
        })
        .sum();
    (sum / v.len().max(1) as f64).sqrt()
}

/// Largest scaled residual and its row.
fn residual_test(r: &[f64], jac: &Jacobian, u: &[f64], options: &NewtonOptions) -> (f64, usize) {
    let magnitudes = jac.row_magnitudes(u, options.absolute_tolerance);
    r.iter()
        .zip(&magnitudes)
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
    let n = system.unknowns();
    let mut u = u0;
    let mut r = vec![0.0; n];
    let mut jac = system.new_jacobian();
    let mut report = NewtonReport {
        iterations: 0,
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
        return fail(report, u, NewtonFailure::NonFiniteStart);
    }
    let mut damping: f64 = 1.0;
    let mut trial = vec![0.0; n];
    let mut r_trial = vec![0.0; n];
    let mut simplified = vec![0.0; n];
    for iteration in 0..options.max_iterations {
        report.iterations = iteration + 1;
        system.jacobian(&u, &mut jac);
        let (res_norm, worst) = residual_test(&r, &jac, &u, options);
        report.residual_norms.push(res_norm);
        report.worst_row = Some(system.row_location(worst));
        if let Err(e) = solver.factor(&jac, |c| system.column_location(c)) {
            return fail(report, u, NewtonFailure::Linear(e.to_string()));
        }
        let mut step: Vec<f64> = r.iter().map(|v| -v).collect();
        if let Err(e) = solver.solve(&mut step) {
            return fail(report, u, NewtonFailure::Linear(e.to_string()));
        }
        let step_norm = scaled_norm(&step, &u, options);
        report.step_norms.push(step_norm);
        if step_norm <= 1.0 && res_norm <= options.residual_tolerance.sqrt() {
            // In the region of quadratic convergence: take the full step and test the residual.
            u.iter_mut().zip(&step).for_each(|(x, d)| *x += d);
            system.residual(&u, &mut r);
            let (res_norm, worst) = residual_test(&r, &jac, &u, options);
            report.residual_norms.push(res_norm);
            report.worst_row = Some(system.row_location(worst));
            report.damping.push(1.0);
            if res_norm <= options.residual_tolerance {
                report.last_iterate = u;
                return Ok(report);
            }
            continue;
        }
        damping = (damping * 2.0).min(1.0);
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
                    let simplified_norm = scaled_norm(&simplified, &trial, options);
                    if simplified_norm <= (1.0 - damping / 4.0) * step_norm || step_norm <= 1.0 {
                        break;
                    }
                }
            }
            damping *= 0.5;
        }
        report.damping.push(damping);
        std::mem::swap(&mut u, &mut trial);
        std::mem::swap(&mut r, &mut r_trial);
        log::trace!("newton {iteration}: |R| = {res_norm:.3e}, |step| = {step_norm:.3e}, damping = {damping}");
    }
    fail(report, u, NewtonFailure::MaxIterations)
}
