//! Fig 3: the macro (JKR-type) model against the authors' bvp5c data.
//!
//! Tolerances: their curves are accurate to about 1e-8 (bvp5c, RelTol 1e-9),
//! so along the curve we compare F and Δ̄ at their 300 A values to 1e-6
//! (relative to max(1, |value|)) — this also pins our F at their sampled
//! maximum. Their stored F_c is the largest of those samples, below the true
//! peak by the sampling loss (up to 5e-5 where the peak is sharp), so our
//! located F_c must be at least theirs; A_c is the sampled argument, so ours
//! must lie within one step of their log-spaced A grid (ratio ≈ 1.03).

use tabor_models::jkr::{MacroInput, MacroProblem};
use tabor_validation::reference::Table;

const CURVE_TOL: f64 = 1e-6;

/// Numbers as in the authors' file names (`0.0001`, `5e-05`, `1`).
fn g(v: f64) -> String {
    if v >= 1e-4 {
        format!("{v}")
    } else {
        let e = format!("{v:e}");
        let (mantissa, exponent) = e.split_once('e').unwrap_or((&e, "0"));
        let exponent: i32 = exponent.parse().unwrap_or(0);
        format!("{mantissa}e-{:02}", -exponent)
    }
}

#[test]
fn every_fig3_file_pull_off_and_curve() {
    let summary = Table::read("fig3_macro_pulloff_summary.csv").unwrap();
    let col = |row: &[f64], n: &str| row[summary.columns.iter().position(|c| c == n).unwrap()];
    assert_eq!(summary.rows.len(), 13);
    for row in &summary.rows {
        let (p, t, gamma, alpha) = (
            col(row, "P"),
            col(row, "T_pre"),
            col(row, "Gamma"),
            col(row, "alpha"),
        );
        let name = format!(
            "fig3_macro_P_{}_T_{}_Gamma_{}_alpha_{}.csv",
            g(p),
            g(t),
            g(gamma),
            g(alpha)
        );
        let input = MacroInput {
            gamma,
            t_pre: t,
            pressure: p,
            alpha,
            nu: 0.165,
        };
        let problem = MacroProblem::new(input, 400).unwrap();
        assert!(
            (problem.problem.model().inner.rs_bar / col(row, "Rs_bar") - 1.0).abs() < 1e-9,
            "{name}: Rs_bar"
        );
        let table = Table::read(&name).unwrap();
        let a = table.column("A").unwrap();
        let pull = problem.branch(*a.last().unwrap()).unwrap().pull_off;
        let theirs = col(row, "F_c");
        eprintln!(
            "{name}: F_c {:.8} ({theirs:.8}) ± {:.0e}, A_c {:.5} ({:.5}), Delta_c {:.5} ({:.5})",
            pull.f_c,
            pull.f_c_error,
            pull.a_c,
            col(row, "A_c"),
            pull.delta_c,
            col(row, "Delta_bar_c")
        );
        assert!(
            pull.f_c >= theirs - 1e-9 && pull.f_c - theirs < 1e-3,
            "{name}: F_c {} vs {theirs}",
            pull.f_c
        );
        // Their A_c is the sampled argmax: within one grid step of the true one.
        let k = a
            .iter()
            .position(|&v| (v / col(row, "A_c") - 1.0).abs() < 1e-9)
            .unwrap();
        let step = (a[k + 1] / a[k]).ln();
        assert!(
            (pull.a_c / col(row, "A_c")).ln().abs() <= step,
            "{name}: A_c {}",
            pull.a_c
        );
        assert!(
            (pull.delta0 - col(row, "delta0_bar")).abs()
                < 1e-6 * col(row, "delta0_bar").abs().max(1.0),
            "{name}: delta0"
        );
        let (d, f) = (
            table.column("Delta_bar").unwrap(),
            table.column("F").unwrap(),
        );
        let ours = problem.at_radii(&a).unwrap();
        let mut worst: f64 = 0.0;
        for (k, q) in ours.iter().enumerate() {
            worst = worst.max((q.f - f[k]).abs() / f[k].abs().max(1.0));
            worst = worst.max((q.delta - d[k]).abs() / d[k].abs().max(1.0));
        }
        eprintln!("  largest curve deviation {worst:.1e}");
        assert!(worst < CURVE_TOL, "{name}: curve deviation {worst}");
    }
}

#[test]
fn no_pressure_pull_off_is_one() {
    // Fig 4c macro cases (α = 0.2, P = T = 0, Γ = λ_E²/𝓡_s⁴ with 𝓡_s = 20):
    // the JKR-type membrane limit F_c = 1 (3.26).
    for lambda_e in [1.0_f64, 10.0] {
        let gamma = lambda_e * lambda_e / 20f64.powi(4);
        let problem = MacroProblem::new(
            MacroInput {
                gamma,
                t_pre: 0.0,
                pressure: 0.0,
                alpha: 0.2,
                nu: 0.165,
            },
            400,
        )
        .unwrap();
        let rs = problem.problem.model().inner.rs_bar;
        let pull = problem.branch(rs / 2.7).unwrap().pull_off;
        eprintln!(
            "lambda_E = {lambda_e}: F_c = {:.10} ± {:.1e}, A_c {:.5}, Delta_c {:.4}",
            pull.f_c, pull.f_c_error, pull.a_c, pull.delta_c
        );
        assert!((pull.f_c - 1.0).abs() < 1e-6, "F_c = {}", pull.f_c);
    }
}
