//! Fast subset of `tabor reproduce`: a few points of every figure module
//! through the same library code the command runs, failing when a
//! reproduced value leaves its tolerance.

use tabor_validation::reproduce::{curves, fig5, fig8b, limit_curves, pulloff_table};

#[test]
fn fig5_pull_off_states_match_the_authors() {
    let states: Vec<fig5::State> = [1.0, 10.0]
        .iter()
        .map(|&le| fig5::state(le).unwrap())
        .collect();
    let rows = fig5::rows(&states).unwrap();
    assert_eq!(rows.len(), 8);
    for r in &rows {
        eprintln!(
            "{}: {} vs {} ({:.1e})",
            r.item, r.ours, r.theirs, r.deviation
        );
        assert!(r.pass, "{}: {} vs {}", r.item, r.ours, r.theirs);
    }
}

#[test]
fn fig8b_lambda_and_force_of_the_experiments() {
    let m = fig8b::measurements().unwrap();
    // 2026 rows, of which entry 8 (192 rows) is unused.
    assert_eq!(m.len(), 2026 - 192);
    for (_, l, f, lt, ft) in &m {
        assert!((l / lt - 1.0).abs() < 1e-9 && (f / ft - 1.0).abs() < 1e-9);
    }
    // The report rows of the two closed forms (no Fig 8a curves: no envelope).
    let dir = std::env::temp_dir().join(format!("tabor-fig8b-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let rows = fig8b::reproduce(&dir, &[]).unwrap();
    assert!(rows[0].pass && rows[1].pass, "{:?}", &rows[..2]);
}

#[test]
fn fig8a_first_points_of_two_files() {
    for k in [0, 5] {
        let mut spec = pulloff_table::specs(tabor_validation::reproduce::part::TableFigure::Fig8a)
            .unwrap()
            .remove(k);
        spec.inputs.truncate(3);
        spec.x.truncate(3);
        spec.theirs.truncate(3);
        let done = pulloff_table::reproduce(spec, &|| true);
        let row = done.row();
        eprintln!("{}: {:.2e}", row.item, row.deviation);
        assert!(row.pass, "{}: {:.2e}", row.item, row.deviation);
    }
}

#[test]
fn rigid_and_macro_curves() {
    let (rigid, _) = limit_curves::rigid_curve("4b", "fig4b_rigid_bradley_Rf_100.csv").unwrap();
    eprintln!("{}: {:.2e}", rigid.item, rigid.deviation);
    assert!(rigid.pass);
    // Fig 6c, λ_E = 1000, λ_T = 10: Γ = λ_E²/𝓡_s⁴, 𝒯_pre = λ_E²/(λ_T 𝓡_s²).
    let input = tabor_models::jkr::MacroInput {
        gamma: 1e6 / 20f64.powi(4),
        t_pre: 1e6 / (10.0 * 400.0),
        pressure: 0.0,
        alpha: 0.2,
        nu: 0.165,
    };
    let (row, _) =
        limit_curves::macro_curve("6c", "fig6c_macro_FD_lambdaE_1000_lambdaT_10.csv", input, 0)
            .unwrap();
    eprintln!("{}: {:.2e}", row.item, row.deviation);
    assert!(row.pass, "{}: {:.2e}", row.item, row.deviation);
}

#[test]
fn fig6b_retraction_lambda_e_1000_lambda_t_0_1() {
    let c = curves::micro_curve(
        "fig6b_FH_lambdaE_1000_lambdaT_0.1_Rf_100.csv",
        &tabor_validation::reproduce::fh_input(1000.0, 0.1),
    )
    .unwrap();
    let row = c.row("6b", &[]);
    eprintln!("{}: {:.2e}", row.item, row.deviation);
    assert!(row.pass, "{:.2e}", row.deviation);
}
