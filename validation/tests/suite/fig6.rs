//! Fast subset of Fig 6a (pretension): F_c against λ_T at λ_E = 1,
//! 𝓡_f = 100, within the authors' documented accuracy (5e-4 relative, as
//! for Fig 4a).

use tabor_framework::prelude::*;
use tabor_models::micro::MicroProblem;
use tabor_models::tabor::Dimensionless;
use tabor_models::traction::Lj39;
use tabor_validation::reference::Table;

#[test]
fn fig6a_pretension_subset() {
    let table = Table::read("fig6a_Fc_vs_lambdaT_lambdaE_1_Rf_100_Rs_20.csv").unwrap();
    let (lt, lambda, fc) = (
        table.column("lambda_T").unwrap(),
        table.column("lambda").unwrap(),
        table.column("F_c").unwrap(),
    );
    for target in [0.01, 1.0, 100.0] {
        let i = lt
            .iter()
            .position(|v| (v / target - 1.0).abs() < 1e-6)
            .unwrap();
        let d = Dimensionless {
            lambda_e: 1.0,
            lambda_t: target,
            lambda_p: f64::INFINITY,
            rf_bar: 100.0,
            nu: 0.165,
        };
        assert!(
            (d.lambda() - lambda[i]).abs() < 1e-9 * lambda[i],
            "combined lambda"
        );
        let ours = MicroProblem::rescaled(Lj39, &d, 0.05, Scheme::Collocation)
            .unwrap()
            .pull_off(&mut ())
            .unwrap()
            .f_c;
        let rel = (ours - fc[i]).abs() / fc[i];
        eprintln!(
            "lambda_T = {target}: F_c {ours:.7} ({:.7}), rel {rel:.1e}",
            fc[i]
        );
        assert!(rel < 5e-4, "lambda_T = {target}: {ours} vs {}", fc[i]);
    }
}
