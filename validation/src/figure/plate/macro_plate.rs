//! The macro plate (`jkr::PlateFvk` through `MacroProblem::plate`, and the
//! linear `jkr::PlateJkr`) against κ̂, and the micro plate approaching it
//! as z0 → 0 at fixed macro parameters.
//!
//! Without pretension or pressure both plates depend on λ_E, D̄ and 𝓡_f
//! only: the macro inputs are `α = √(λ_E/√Γ)/𝓡_f` and `𝒟 = D̄√Γ/λ_E²` for
//! any Γ, and `κ̂ = λ_E√(2/D̄)`. Holding Γ, α and κ̂ while z0 falls is
//! `λ_E → ∞` with `𝓡_f = √(λ_E/√Γ)/α` and `D̄ = 2λ_E²/κ̂²`: λ_D = κ̂²/2
//! stays fixed.

use tabor_models::jkr::{MacroInput, MacroPlate, MacroProblem, PlateJkr, PlateMesh};

use super::points::{Point, NU};
use crate::exit::JobError;

/// The macro branches run to this fraction of the clamp radius (the
/// pull-off contact is at A_c/R̄_f ≤ 0.011 for κ̂ ≥ 2.2 on 𝓡_f = 100, and
/// the same branches to 0.9 gave the same F_c to 1e-7).
pub const REACH: f64 = 0.1;

/// Γ of the macro runs (the results do not depend on it, see the module).
pub const GAMMA: f64 = 0.05;

/// The macro inputs of the micro plate (λ_E, D̄, 𝓡_f), without pretension
/// or pressure: `(input, 𝒟)`.
pub fn macro_of(lambda_e: f64, bending: f64, rf_bar: f64) -> (MacroInput, f64) {
    let input = MacroInput {
        gamma: GAMMA,
        t_pre: 0.0,
        pressure: 0.0,
        alpha: (lambda_e / GAMMA.sqrt()).sqrt() / rf_bar,
        nu: NU,
    };
    (input, bending * GAMMA.sqrt() / (lambda_e * lambda_e))
}

/// The macro plate's pull-off `(F_c, F_c error, A_c/R̄_f)` with stretching
/// (the branch up to `reach` of the clamp radius).
///
/// # Errors
/// [`JobError`] for a failed solve or no force maximum on the branch.
pub fn fvk_pull_off(
    input: MacroInput,
    bending: f64,
    reach: f64,
) -> Result<(f64, f64, f64), JobError> {
    let rf = input.rs_bar() / input.alpha;
    let a_max = reach * rf;
    let plate = MacroPlate {
        bending,
        stretching: 1.0,
    };
    let mesh = PlateMesh {
        intervals: 100,
        a_max,
    };
    let p = MacroProblem::plate(input, plate, mesh)?
        .branch(a_max)?
        .pull_off;
    Ok((p.f_c, p.f_c_error, p.a_c / rf))
}

/// The linear plate's pull-off `(F_c, α_c)` inside α < 0.95, if it has one.
pub fn linear_pull_off(kappa: f64) -> Option<(f64, f64)> {
    let plate = PlateJkr::new(kappa, NU).ok()?;
    plate
        .pull_off(1e-3, 0.95, 1e-7)
        .map(|s| (plate.force(&s), s.alpha))
}

/// The κ̂ of the macro curve (λ_E = 1, 𝓡_f = 100).
pub const KAPPAS: [f64; 12] = [
    2.2, 2.5, 3.0, 4.0, 6.0, 10.0, 20.0, 44.72, 100.0, 300.0, 1000.0, 3000.0,
];

/// One macro point: κ̂, the FvK plate's pull-off (λ_E = 1, 𝓡_f = 100) and
/// the linear plate's.
#[derive(Clone, Debug, serde::Serialize)]
pub struct MacroRow {
    /// κ̂ = √(2λ_D).
    pub kappa: f64,
    /// λ_D = κ̂²/2.
    pub lambda_d: f64,
    /// F_c of the FvK plate (NaN: none found).
    pub f_c_fvk: f64,
    /// Its estimate.
    pub f_c_fvk_error: f64,
    /// A_c/R̄_f of the FvK plate.
    pub alpha_c_fvk: f64,
    /// F_c of the linear plate (NaN: no pull-off inside α < 0.95).
    pub f_c_linear: f64,
    /// α_c of the linear plate.
    pub alpha_c_linear: f64,
}

/// The macro plate against κ̂.
pub fn macro_row(kappa: f64) -> MacroRow {
    let bending = 2.0 / (kappa * kappa);
    let (input, script_d) = macro_of(1.0, bending, 100.0);
    let (f, e, a) = fvk_pull_off(input, script_d, REACH).unwrap_or((f64::NAN, f64::NAN, f64::NAN));
    let (fl, al) = linear_pull_off(kappa).unwrap_or((f64::NAN, f64::NAN));
    MacroRow {
        kappa,
        lambda_d: kappa * kappa / 2.0,
        f_c_fvk: f,
        f_c_fvk_error: e,
        alpha_c_fvk: a,
        f_c_linear: fl,
        alpha_c_linear: al,
    }
}

/// α of the micro → macro runs: 𝓡_f = 30 at λ_E = 1.
pub fn limit_alpha() -> f64 {
    GAMMA.powf(-0.25) / 30.0
}

/// The micro plate of level λ_E at fixed Γ = [`GAMMA`], α, κ̂.
pub fn limit_point(lambda_e: f64, alpha: f64, kappa: f64) -> Point {
    let rf = (lambda_e / GAMMA.sqrt()).sqrt() / alpha;
    Point::new(
        lambda_e,
        f64::INFINITY,
        rf,
        Some(2.0 * lambda_e * lambda_e / (kappa * kappa)),
    )
}

/// The macro plate of the micro → macro runs at κ̂: `(F_c, estimate)`.
///
/// # Errors
/// As [`fvk_pull_off`] (for κ̂ ≤ 2: no force maximum on the branch).
pub fn limit_macro(alpha: f64, kappa: f64) -> Result<(f64, f64), JobError> {
    let input = MacroInput {
        gamma: GAMMA,
        t_pre: 0.0,
        pressure: 0.0,
        alpha,
        nu: NU,
    };
    let bending = 2.0 * GAMMA.sqrt() / (kappa * kappa);
    fvk_pull_off(input, bending, REACH).map(|(f, e, _)| (f, e))
}

/// The rate of a sequence of gaps a decade of λ_E apart: `log10` of the
/// ratio of successive gaps (1: the gap falls like 1/λ_E).
pub fn decade_rates(gaps: &[f64]) -> Vec<f64> {
    gaps.windows(2).map(|w| (w[0] / w[1]).log10()).collect()
}
