//! Bratu's problem on its lower branch against the closed form (issue target 1e-8).

use tabor_framework::prelude::*;
use tabor_framework::testing::Bratu;

const BRATU_TOL: f64 = 1e-8; // issue target

fn max_error(scheme: Scheme, intervals: usize, lambda: f64) -> f64 {
    let mesh = Mesh::uniform(0.0, 1.0, intervals).unwrap();
    let mut problem = BvpProblem::new(Bratu, scheme, mesh).unwrap();
    problem.set("lambda", lambda).unwrap();
    let solution = problem
        .solve(
            &Guess::Function(&|_| vec![0.0, 0.0]),
            &NewtonOptions::default(),
        )
        .unwrap();
    solution
        .mesh
        .nodes()
        .iter()
        .zip(solution.state(0))
        .map(|(&x, u)| (u - Bratu::exact(x, lambda, false)).abs())
        .fold(0.0, f64::max)
}

#[test]
fn collocation_meets_closed_form_at_lambda_1_and_3() {
    // Lobatto IIIA is 4th order: h = 1/200 gives errors ~ 1e-10.
    for lambda in [1.0, 3.0] {
        let e = max_error(Scheme::Collocation, 200, lambda);
        assert!(e < BRATU_TOL, "lambda = {lambda}: error {e:e}");
    }
}

#[test]
fn finite_differences_meet_closed_form_at_lambda_1_and_3() {
    // Box scheme is 2nd order (error ≈ C h²); at λ = 3, C ≈ 0.1, so h = 1/20000
    // gives ~3e-10. The banded solver makes this cheap (40 002 unknowns).
    for lambda in [1.0, 3.0] {
        let e = max_error(Scheme::FiniteDifference, 20_000, lambda);
        assert!(e < BRATU_TOL, "lambda = {lambda}: error {e:e}");
    }
}

#[test]
fn no_solution_beyond_the_fold_is_a_diagnosed_newton_error() {
    // λ = 4 > λ* has no solution: Newton must fail with its report, not panic.
    let mesh = Mesh::uniform(0.0, 1.0, 50).unwrap();
    let mut problem = BvpProblem::new(Bratu, Scheme::Collocation, mesh).unwrap();
    problem.set("lambda", 4.0).unwrap();
    let err = problem
        .solve(
            &Guess::Function(&|_| vec![0.0, 0.0]),
            &NewtonOptions::default(),
        )
        .unwrap_err();
    let SolveError::Newton(newton) = err else {
        panic!("expected a Newton error, got {err}")
    };
    let report = newton.report();
    assert!(report.iterations >= 1);
    assert!(report.failure.is_some());
    assert!(report.worst_row.is_some());
    assert_eq!(report.last_iterate.len(), 51 * 3);
    assert!(
        !report.residual_norms.is_empty() && report.residual_norms.iter().all(|r| r.is_finite())
    );
    assert!(newton.to_string().starts_with("Newton did not converge"));
}
