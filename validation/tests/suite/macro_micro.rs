//! Macro vs micro (Fig 4c): the micro (LJ) pull-off force approaches the
//! macro (JKR-type) value F_c = 1 as λ_E grows, and the micro F–Δ curve
//! approaches the macro one, compared as the authors plot them (Fig 4c):
//! micro against H/λ = (Δ − 1)/λ, macro against Δ̄. Measured: the largest
//! force gap along the attached branch falls from 0.094 (λ_E = 1) to 0.039
//! (λ_E = 10) and 0.005 (λ_E = 100); the Fig 4c macro branch is taken to
//! A = R̄_s/1.2 (see `macro_curve`).

use tabor_framework::prelude::*;
use tabor_models::jkr::{MacroInput, MacroProblem};
use tabor_models::micro::MicroProblem;
use tabor_models::tabor::Dimensionless;
use tabor_models::traction::Lj39;

/// Micro pull-off and its retraction branch `(H/λ, F)` on the attached part.
fn micro(lambda_e: f64) -> (f64, Vec<(f64, f64)>) {
    let d = Dimensionless {
        lambda_e,
        lambda_t: f64::INFINITY,
        lambda_p: f64::INFINITY,
        rf_bar: 100.0,
        nu: 0.165,
    };
    let problem = MicroProblem::rescaled(Lj39, &d, 0.05, Scheme::Collocation).unwrap();
    let fc = problem.pull_off(&mut ()).unwrap().f_c;
    let retraction = problem.retraction(None, true, &mut ()).unwrap();
    let (branch, force) = (retraction.branch, retraction.force);
    let curve = branch
        .points
        .iter()
        .take_while(|p| p.tangent_parameter > 0.0)
        .map(|p| ((p.parameter - 1.0) / lambda_e, p.outputs[force]))
        .collect();
    (fc, curve)
}

/// Macro branch `(Δ̄, F)` for the same Γ = λ_E²/𝓡_s⁴ (𝓡_s = 20), α = 𝓡_s/𝓡_f = 0.2.
fn macro_curve(lambda_e: f64) -> (f64, Vec<(f64, f64)>) {
    let input = MacroInput {
        gamma: lambda_e * lambda_e / 20f64.powi(4),
        t_pre: 0.0,
        pressure: 0.0,
        alpha: 0.2,
        nu: 0.165,
    };
    let problem = MacroProblem::new(input, 400).unwrap();
    let rs = problem.problem.model().inner.rs_bar;
    // A_c/R̄_s grows with λ_E (0.16 at λ_E = 1, 0.54 at 100), past the
    // script's A_max = R̄_s/2.7 for Fig 4c; their λ_E = 100 data reach the
    // peak, so their run went further. We take Fig 6c's R̄_s/1.2.
    let branch = problem.branch(rs / 1.2).unwrap();
    let curve = branch
        .points
        .iter()
        .filter(|p| p.stable)
        .map(|p| (p.delta, p.f))
        .collect();
    (branch.pull_off.f_c, curve)
}

/// Largest |F_micro − F_macro| at the micro points inside the macro Δ̄ range
/// (linear interpolation of the macro curve, sorted by Δ̄).
fn deviation(micro: &[(f64, f64)], macro_curve: &[(f64, f64)]) -> f64 {
    let mut m = macro_curve.to_vec();
    m.sort_by(|a, b| a.0.total_cmp(&b.0));
    micro
        .iter()
        .filter(|(d, _)| *d > m[0].0 && *d < m[m.len() - 1].0)
        .map(|&(d, f)| {
            let k = m.partition_point(|p| p.0 < d).clamp(1, m.len() - 1);
            let t = (d - m[k - 1].0) / (m[k].0 - m[k - 1].0);
            (f - ((1.0 - t) * m[k - 1].1 + t * m[k].1)).abs()
        })
        .fold(0.0, f64::max)
}

#[test]
fn micro_approaches_macro_as_lambda_e_grows() {
    let (fc_macro_1, macro_1) = macro_curve(1.0);
    let (fc_macro_100, macro_100) = macro_curve(100.0);
    assert!((fc_macro_1 - 1.0).abs() < 1e-6 && (fc_macro_100 - 1.0).abs() < 1e-6);
    let (fc_1, micro_1) = micro(1.0);
    let (fc_10, _) = micro(10.0);
    let (fc_100, micro_100) = micro(100.0);
    let (fc_1000, _) = micro(1000.0);
    let (dev_1, dev_100) = (
        deviation(&micro_1, &macro_1),
        deviation(&micro_100, &macro_100),
    );
    eprintln!(
        "F_c micro {fc_1:.6} (lambda_E = 1), {fc_10:.6} (10), {fc_100:.6} (100), {fc_1000:.6} (1000); \
         curve deviation {dev_1:.4} (1), {dev_100:.4} (100)"
    );
    // F_c moves towards 1 from above; the excess falls roughly like 1/λ_E
    // (measured 0.30, 0.047, 0.0052, 0.0005): by more than 4× per decade.
    for (a, b) in [(fc_1, fc_10), (fc_10, fc_100), (fc_100, fc_1000)] {
        assert!(b > 1.0 && b - 1.0 < (a - 1.0) / 4.0, "{a} -> {b}");
    }
    // At λ_E = 100 the micro curve lies on the macro one: within 0.01 πγR_s
    // of force along the attached branch, where the LJ contact line's
    // finite width (~1/√λ of a contact radius ~√λ) shifts it by ~1/λ.
    assert!(dev_100 < MACRO_MICRO_TOL, "{dev_100}");
    assert!(dev_100 < 0.2 * dev_1, "{dev_100} vs {dev_1}");
}

/// Largest force gap allowed between the micro and macro curves at λ_E = 100.
const MACRO_MICRO_TOL: f64 = 0.01;
