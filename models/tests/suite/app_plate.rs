//! The plate through the application layer: the app's pull-off of a plate
//! approaches the app's membrane pull-off as D̄ → 0, and its report names
//! the structure with λ_D and the combined λ with bending.

use tabor_models::app::{self, Input, StructureChoice};
use tabor_models::tabor::Dimensionless;
use tabor_models::tabor_plate::combined_lambda_with_bending;

fn input(lambda_e: f64) -> Input {
    Input::from_dimensionless(Dimensionless {
        lambda_e,
        lambda_t: f64::INFINITY,
        lambda_p: f64::INFINITY,
        rf_bar: 100.0,
        nu: 0.165,
    })
    .unwrap()
    .with_tolerance(1e-7)
    .unwrap()
}

#[test]
fn app_plate_approaches_the_app_membrane_as_d_bar_vanishes() {
    // docs/plates.md: at λ_E = 1, 𝓡_f = 100, F_c(D̄) − F_m ≈ −3.1 D̄:
    // 3e-5 and 3e-6 at D̄ = 1e-5 and 1e-6, above the error bars at a
    // tolerance of 1e-7 (~1e-7 each); at order D̄ the difference shrinks
    // tenfold (the test asks at least fivefold, the bars being 3 % of it).
    let (membrane, _) = app::pull_off(&input(1.0)).unwrap();
    assert_eq!(membrane.structure, "membrane");
    assert_eq!((membrane.lambda_d, membrane.d_bar), (None, None));
    let gap = |d_bar: f64| {
        let plate = input(1.0).with_structure(StructureChoice::plate(d_bar).unwrap());
        let (report, _) = app::pull_off(&plate).unwrap();
        assert_eq!((report.structure, report.d_bar), ("plate", Some(d_bar)));
        let lambda_d = 1.0 / d_bar;
        assert_eq!(report.lambda_d, Some(lambda_d));
        let combined = combined_lambda_with_bending(1.0, f64::INFINITY, f64::INFINITY, lambda_d);
        assert_eq!(report.lambda, combined);
        let bars = report.f_c_error + membrane.f_c_error;
        let gap = (report.f_c - membrane.f_c).abs();
        assert!(gap > 3.0 * bars, "D̄ = {d_bar}: gap {gap:e}, bars {bars:e}");
        gap
    };
    let (coarse, fine) = (gap(1e-5), gap(1e-6));
    assert!(fine < 0.2 * coarse, "{coarse:e} → {fine:e}");
}
