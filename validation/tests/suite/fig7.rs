//! Fast subset of Fig 7 (pressure): pull-off force, bulge height and the
//! pressurized Bradley model against the authors' data at λ_E = 1, 𝓡_f = 100.
//!
//! Tolerances: F_c 5e-4 relative (the authors' documented accuracy, 1e-6 to
//! 4e-4, with a first-order centre closure in Fig 7); the bulge apex 1e-4
//! (their dR = 0.02 with W_0 = W_1); the pressurized Bradley maximum 1e-3
//! (their H scan in steps of 0.01 on a rectangle-rule force sum).

use tabor_framework::prelude::*;
use tabor_models::bradley::pressurized_pull_off;
use tabor_models::micro::MicroProblem;
use tabor_models::tabor::Dimensionless;
use tabor_models::traction::Lj39;
use tabor_validation::reference::Table;

#[test]
fn fig7_pressure_subset() {
    let table = Table::read("fig7_Fc_vs_lambdap_lambdaE_1_Rf_100_Rs_20.csv").unwrap();
    let col = |name: &str| table.column(name).unwrap();
    let (lp, wc, fc, fpb) = (
        col("lambda_p"),
        col("W_center"),
        col("F_c"),
        col("F_c_pressurized_bradley"),
    );
    for target in [0.1, 1.0] {
        let i = lp
            .iter()
            .position(|v| (v / target - 1.0).abs() < 1e-6)
            .unwrap();
        let d = Dimensionless {
            lambda_e: 1.0,
            lambda_t: f64::INFINITY,
            lambda_p: target,
            rf_bar: 100.0,
            nu: 0.165,
        };
        let problem = MicroProblem::rescaled(Lj39, &d, 0.05, Scheme::Collocation).unwrap();
        let bulge = problem.bulge.clone().unwrap();
        let w = bulge.apex;
        assert!(
            (w - wc[i]).abs() / wc[i] < 1e-4,
            "lambda_p = {target}: W_c {w} vs {}",
            wc[i]
        );
        let (bradley, _) = pressurized_pull_off(&Lj39, &bulge.shape);
        let rel_b = (bradley - fpb[i]).abs() / fpb[i];
        let pull_off = problem.pull_off(&mut ()).unwrap();
        let rel = (pull_off.f_c - fc[i]).abs() / fc[i];
        eprintln!("lambda_p = {target}: W_c {w:.6} ({:.6}), F_c {:.7} ({:.7}, rel {rel:.1e}), pressurized Bradley {bradley:.6} ({:.6}, rel {rel_b:.1e})",
            wc[i], pull_off.f_c, fc[i], fpb[i]);
        assert!(
            rel < 5e-4,
            "lambda_p = {target}: F_c {} vs {}",
            pull_off.f_c,
            fc[i]
        );
        assert!(
            rel_b < 1e-3,
            "lambda_p = {target}: pressurized Bradley {bradley} vs {}",
            fpb[i]
        );
        // The numerical F_c lies below the pressurized Bradley (rigid bulge) value.
        assert!(pull_off.f_c < bradley);
    }
}
