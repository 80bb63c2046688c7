//! Fig 3: the macro (JKR-type) model against the authors' bvp5c data, through
//! the same library API as `tabor reproduce fig3` (tolerances documented in
//! `validation/src/reproduce/fig3.rs`), and F_c = 1 without pressure.

use tabor_models::jkr::{MacroInput, MacroProblem};
use tabor_validation::reproduce::fig3;

#[test]
fn every_fig3_file_pull_off_and_curve() {
    let summary = fig3::summary().unwrap();
    assert_eq!(summary.len(), 13);
    for row in &summary {
        let case = fig3::case(row).unwrap();
        for r in case.rows() {
            eprintln!(
                "{}: ours {:.9}, theirs {:.9}, deviation {:.1e}",
                r.item, r.ours, r.theirs, r.deviation
            );
            assert!(r.pass, "{} fails: {:?}", r.item, r);
        }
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
