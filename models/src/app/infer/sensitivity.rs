//! Derivatives of the inferred unknown `v` with respect to the known
//! inputs, and the uncertainty they propagate.
//!
//! By the implicit function theorem on `F(v, q) = F_meas`,
//! `dv/dq = −(∂F/∂q)/(∂F/∂v)` and `dv/dF_meas = 1/(∂F/∂v)`; the partial
//! derivatives of the checked pull-off force are central differences with
//! the relative step [`STEP`] (one-sided where the step would leave the
//! range of `q`; for a zero-valued input, the secant over one σ). The step
//! is chosen well above the pull-offs' error bars: at the inversion's
//! tolerance (1e-10 relative) a difference of two forces carries at most
//! 2e-10 of noise against a change of order 1e-3, so the derivative's
//! relative noise is ~1e-7, and its truncation error `h²F'''/6F'` is of the
//! same order. At the default tolerance 1e-6 it is 1e-3, still far below
//! what an uncertainty needs. The linearised σ is checked by sampling
//! (`cargo run --release -p tabor-validation --example infer_sampling`).

use super::forward::Forward;
use crate::app::field::Field;
use crate::app::AppError;
use crate::tabor::SiInput;

/// Relative finite-difference step (absolute for ν).
pub const STEP: f64 = 1e-3;

/// The derivative of the unknown with respect to one input.
#[derive(Clone, Copy, Debug, serde::Serialize)]
pub struct Sensitivity {
    /// The input (`et`, `z0`, …, `force`).
    pub input: &'static str,
    /// `dv/dq`, in the unknown's unit per the input's.
    pub derivative: f64,
    /// The input's σ.
    pub sigma: f64,
    /// `|dv/dq| σ_q`, its share of the propagated σ (in quadrature).
    pub contribution: f64,
}

/// `∂F/∂q` at `si` for `field`, with step `sigma` where `q = 0`.
///
/// # Errors
/// [`AppError`] if a pull-off fails, or neither side of the step is valid.
pub fn force_derivative(
    forward: &mut Forward,
    si: &SiInput,
    field: Field,
    sigma: f64,
) -> Result<f64, AppError> {
    let q = field.get(si);
    let h = match field {
        Field::Nu => STEP,
        _ if q == 0.0 => sigma,
        _ => STEP * q.abs(),
    };
    let mut force = |v: f64| forward.eval(&field.with(si, v)).map(|e| (v, e.force));
    let below = if field != Field::Nu && q - h <= 0.0 {
        None
    } else {
        force(q - h).ok()
    };
    let above = force(q + h);
    let ((a, fa), (b, fb)) = match (below, above) {
        (Some(lo), Ok(hi)) => (lo, hi),
        (Some(lo), Err(_)) => (lo, force(q)?),
        (None, Ok(hi)) => (force(q)?, hi),
        (None, Err(e)) => return Err(e),
    };
    Ok((fb - fa) / (b - a))
}

/// The sensitivities of the unknown `unknown` at the root `si` to each
/// input in `inputs` (with their σ), and `∂F/∂v` (stepped by `zero_step`
/// if `v = 0`).
///
/// # Errors
/// As [`force_derivative`].
pub fn sensitivities(
    forward: &mut Forward,
    si: &SiInput,
    unknown: Field,
    inputs: &[(Field, f64)],
    zero_step: f64,
) -> Result<(f64, Vec<Sensitivity>), AppError> {
    let dfdv = force_derivative(forward, si, unknown, zero_step)?;
    let mut out = Vec::with_capacity(inputs.len());
    for &(field, sigma) in inputs {
        let derivative = -force_derivative(forward, si, field, sigma)? / dfdv;
        out.push(Sensitivity {
            input: field.name(),
            derivative,
            sigma,
            contribution: derivative.abs() * sigma,
        });
    }
    Ok((dfdv, out))
}
