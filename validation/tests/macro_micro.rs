//! Macro vs micro (Fig 4c): the micro (LJ) pull-off force approaches the
//! macro (JKR-type) value F_c = 1 as λ_E grows, and the micro F–Δ curve
//! approaches the macro one, compared as the authors plot them (Fig 4c):
//! micro against H/λ = (Δ − 1)/λ, macro against Δ̄. Measured: the largest
//! force gap along the attached branch falls from 0.085 (λ_E = 1) to 0.039
//! (λ_E = 10); λ_E = 100 is not yet reachable by the micro start (see README).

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
    let branch = problem.retraction(None, true, &mut ()).unwrap().branch;
    let curve = branch
        .points
        .iter()
        .take_while(|p| p.tangent_parameter > 0.0)
        .map(|p| ((p.parameter - 1.0) / lambda_e, p.outputs[0]))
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
    let branch = problem.branch(rs / 2.7).unwrap();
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
    let (fc_macro_10, macro_10) = macro_curve(10.0);
    assert!((fc_macro_1 - 1.0).abs() < 1e-6 && (fc_macro_10 - 1.0).abs() < 1e-6);
    let (fc_1, micro_1) = micro(1.0);
    let (fc_10, micro_10) = micro(10.0);
    let (dev_1, dev_10) = (
        deviation(&micro_1, &macro_1),
        deviation(&micro_10, &macro_10),
    );
    eprintln!("F_c micro {fc_1:.6} (lambda_E = 1), {fc_10:.6} (10); curve deviation {dev_1:.4}, {dev_10:.4}");
    // F_c moves towards 1: the excess shrinks by more than a factor 4 from λ_E = 1 to 10.
    assert!(fc_10 - 1.0 < (fc_1 - 1.0) / 4.0 && fc_10 > 1.0);
    // The curves come together: the deviation at λ_E = 10 is below half of that at 1.
    assert!(dev_10 < 0.5 * dev_1, "{dev_10} vs {dev_1}");
}
