//! Micro → macro for plates: as z0 → 0 at fixed macro parameters (Γ, α,
//! κ̂; no pretension or pressure) the micro plate's F_c approaches the
//! macro FvK plate's (`MacroProblem::plate`). Holding them is λ_E → ∞
//! with 𝓡_f = √(λ_E/√Γ)/α and D̄ = 2λ_E²/κ̂² (λ_D = κ̂²/2 fixed).
//!
//! Measured (`tabor figure plate`, κ̂ = 100, Γ = 0.05, 𝓡_f = 30 at λ_E = 1):
//! gaps 0.3230, 0.1492, 0.0664, 0.0313 at λ_E = 1, 3.16, 10, 31.6, i.e.
//! `gap ∝ λ_E^{-p}` with local p = 0.67, 0.70, 0.65 (slower than the
//! membrane's ~1/λ_E); at κ̂ = 10, p = 0.51–0.54.

use tabor_framework::prelude::*;
use tabor_models::jkr::{MacroInput, MacroPlate, MacroProblem, PlateMesh};
use tabor_models::micro::{MicroProblem, DEFAULT_SPACING};
use tabor_models::structure::Plate;
use tabor_models::tabor::Dimensionless;
use tabor_models::traction::Lj39;

const GAMMA: f64 = 0.05;
const KAPPA: f64 = 100.0;

fn alpha() -> f64 {
    GAMMA.powf(-0.25) / 30.0
}

fn micro(lambda_e: f64) -> f64 {
    let input = Dimensionless {
        lambda_e,
        lambda_t: f64::INFINITY,
        lambda_p: f64::INFINITY,
        rf_bar: (lambda_e / GAMMA.sqrt()).sqrt() / alpha(),
        nu: 0.165,
    };
    let plate = Plate {
        bending: 2.0 * lambda_e * lambda_e / (KAPPA * KAPPA),
    };
    MicroProblem::rescaled_with(Lj39, plate, &input, DEFAULT_SPACING, Scheme::Collocation)
        .unwrap()
        .pull_off(&mut ())
        .unwrap()
        .f_c
}

#[test]
fn micro_plate_approaches_the_macro_plate_at_the_measured_rate() {
    let input = MacroInput {
        gamma: GAMMA,
        t_pre: 0.0,
        pressure: 0.0,
        alpha: alpha(),
        nu: 0.165,
    };
    let plate = MacroPlate {
        bending: 2.0 * GAMMA.sqrt() / (KAPPA * KAPPA),
        stretching: 1.0,
    };
    let a_max = 0.1 * input.rs_bar() / input.alpha;
    let mesh = PlateMesh {
        intervals: 100,
        a_max,
    };
    let problem = MacroProblem::plate(input, plate, mesh).unwrap();
    let kappa = problem.problem.model().inner.kappa(plate.bending);
    assert!((kappa / KAPPA - 1.0).abs() < 1e-12, "{kappa}");
    let macro_fc = problem.branch(a_max).unwrap().pull_off.f_c;
    // The macro pull-off is 1 − 2.35/κ̂ (docs/plates.md) to 1e-4 here.
    assert!((macro_fc - (1.0 - 2.35 / KAPPA)).abs() < 1e-4, "{macro_fc}");
    let gaps = [3.162_278, 10.0].map(|l| micro(l) - macro_fc);
    // The local exponent between these levels measured 0.70, and 0.65–0.70
    // over λ_E = 1 … 31.6: the gap must fall at p within that spread ± 0.05
    // (estimates ~1e-7 move p by < 1e-5).
    let p = 2.0 * (gaps[0] / gaps[1]).log10();
    assert!(
        gaps[1] > 0.0 && (0.60..0.75).contains(&p),
        "gaps {gaps:?}, p {p}"
    );
}
