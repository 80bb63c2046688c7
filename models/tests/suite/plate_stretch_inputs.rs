//! The macro Föppl–von Kármán plate's inputs: bending and stretching out
//! of range are parameter errors, and without pretension or pressure only
//! the rescaled groups matter.

use tabor_models::error::ModelError;
use tabor_models::jkr::{MacroInput, MacroPlate, MacroProblem, PlateMesh};

use crate::plate_stretch::{fig3, output, plate};

#[test]
fn bending_and_stretching_out_of_range_are_parameter_errors() {
    let mesh = PlateMesh {
        intervals: 50,
        a_max: 4.0,
    };
    for (bending, stretching, name) in [
        (0.0, 1.0, "bending"),
        (-1e-3, 1.0, "bending"),
        (f64::NAN, 1.0, "bending"),
        (f64::INFINITY, 1.0, "bending"),
        (1e-3, 1.5, "stretching"),
        (1e-3, f64::NAN, "stretching"),
    ] {
        let plate = MacroPlate {
            bending,
            stretching,
        };
        match MacroProblem::plate(fig3(0.0), plate, mesh) {
            Err(ModelError::Parameter(e)) => assert_eq!(e.name, name, "{e}"),
            other => panic!("{bending} {stretching}: {:?}", other.map(|_| ())),
        }
    }
}

#[test]
fn without_pretension_or_pressure_only_the_rescaled_groups_matter() {
    // With 𝒯_pre = P = 0 the macro plate, like the micro one, depends on
    // λ_E = √Γ R_s/z0, D̄ = D/(Et z0²) and 𝓡_f = R_f/√(z0R_s) only, not on Γ:
    // α = √(λ_E/√Γ)/𝓡_f and 𝒟 = D̄√Γ/λ_E² (κ̂ = λ_E√(2/D̄)). Two Γ a
    // decade apart give the same state to the solver's tolerance.
    let (lambda_e, bending, rf) = (10.0f64, 0.1, 100.0);
    let states = [0.05f64, 0.005].map(|gamma| {
        let input = MacroInput {
            gamma,
            t_pre: 0.0,
            pressure: 0.0,
            alpha: (lambda_e / gamma.sqrt()).sqrt() / rf,
            nu: 0.165,
        };
        let problem = plate(
            input,
            bending * gamma.sqrt() / (lambda_e * lambda_e),
            1.0,
            100,
        );
        let s = problem.solve_at(1.0, 1.0).unwrap();
        (output(&s, "force"), s.parameter("delta").unwrap())
    });
    let [(f1, d1), (f2, d2)] = states;
    assert!(
        (f1 - f2).abs() < 1e-9 && (d1 - d2).abs() < 1e-9 * d1.abs(),
        "{states:?}"
    );
}
