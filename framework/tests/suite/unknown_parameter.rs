//! An unknown parameter solved with the states: the eigenvalue μ = π² of
//! `u'' + μu = 0` (issue target 1e-8).

use tabor_framework::prelude::*;
use tabor_framework::testing::manufactured::Eigenvalue;

#[test]
fn first_eigenvalue_is_pi_squared() {
    let mesh = Mesh::uniform(0.0, 1.0, 100).unwrap();
    let mut problem = BvpProblem::new(Eigenvalue, Scheme::Collocation, mesh).unwrap();
    problem.free("mu").unwrap();
    let guess = |x: f64| vec![(3.0 * x * (1.0 - x)).max(0.0), 1.0 - 2.0 * x];
    let solution = problem
        .solve(&Guess::Function(&guess), &NewtonOptions::default())
        .unwrap();
    let mu = solution.parameter("mu").unwrap();
    let exact = std::f64::consts::PI.powi(2);
    // Lobatto IIIA eigenvalue error ~ C h⁴ with C ≈ π⁶/720·…: h = 0.01 gives ~1e-9.
    assert!((mu - exact).abs() / exact < 1e-8, "mu = {mu}");
}

#[test]
fn wrong_number_of_free_parameters_is_a_typed_error() {
    let mesh = Mesh::uniform(0.0, 1.0, 10).unwrap();
    let problem = BvpProblem::new(Eigenvalue, Scheme::Collocation, mesh).unwrap();
    let err = problem
        .solve(
            &Guess::Function(&|_| vec![0.0, 1.0]),
            &NewtonOptions::default(),
        )
        .unwrap_err();
    assert!(
        matches!(
            err,
            SolveError::Setup(SetupError::Count {
                conditions: 3,
                states: 2,
                free: 0,
                prescribed: 0,
            })
        ),
        "{err}"
    );
}
