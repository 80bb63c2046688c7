//! `BvpProblem::solve_adaptive` on Emden's equation (one of scipy's
//! `solve_bvp` test problems): `y'' + (2/x) y' + y⁵ = 0`, `y'(0) = 0`,
//! `y(1) = √(3/4)`, exact `y = (1 + x²/3)^(−1/2)`. Its outcome is typed: a
//! tolerance met, a node limit reached (with the worst estimate), a failure;
//! a non-finite estimate is a failure, never skipped.

use approx::{assert_abs_diff_eq, assert_relative_eq};
use tabor_framework::error::NonFiniteEstimate;
use tabor_framework::prelude::*;
use tabor_framework::problem::{AdaptiveError, Refined};

/// Emden's equation as `y₀' = y₁`, `y₁' = −2y₁/x − y₀⁵`; with `limit`, the
/// regular limit `y₁' = −y₀⁵/3` at `x = 0`.
struct Emden {
    limit: bool,
}

impl Model for Emden {
    fn states(&self) -> usize {
        2
    }
    fn domain(&self) -> (f64, f64) {
        (0.0, 1.0)
    }
    fn parameters(&self) -> Vec<Parameter> {
        Vec::new()
    }
    fn rhs<D: Scalar>(&self, x: f64, y: &[D], _p: &[D], dy: &mut [D]) {
        let y5 = y[0] * y[0] * y[0] * y[0] * y[0];
        dy[0] = y[1];
        dy[1] = if self.limit && x == 0.0 {
            -y5 / 3.0
        } else {
            -y[1] * (2.0 / x) - y5
        };
    }
    fn boundary<D: Scalar>(&self, ya: &[D], yb: &[D], _p: &[D], r: &mut [D]) {
        r[0] = ya[1];
        r[1] = yb[0] - 0.75_f64.sqrt();
    }
}

fn exact(x: f64) -> f64 {
    (1.0 + x * x / 3.0).powf(-0.5)
}

fn adaptive(
    limit: bool,
    scheme: Scheme,
    tolerance: f64,
    max_nodes: usize,
) -> (BvpProblem<Emden>, Result<Refined, AdaptiveError>) {
    let mesh = Mesh::uniform(0.0, 1.0, 5).unwrap();
    let mut problem = BvpProblem::new(Emden { limit }, scheme, mesh).unwrap();
    let guess = |_: f64| vec![0.9, 0.0];
    let outcome = problem.solve_adaptive(
        &Guess::Function(&guess),
        &NewtonOptions::default(),
        tolerance,
        max_nodes,
    );
    (problem, outcome)
}

#[test]
fn a_nan_estimate_is_an_error_naming_its_interval() {
    // The box scheme solves without the x = 0 limit (it never evaluates f
    // at a node), but the estimate does: interval 0's estimate is NaN.
    let (_, outcome) = adaptive(false, Scheme::FiniteDifference, 1e-3, 1000);
    match outcome {
        Err(AdaptiveError::Estimate(NonFiniteEstimate { interval, a, .. })) => {
            assert_eq!(interval, 0);
            assert_eq!(a, 0.0);
        }
        other => panic!("a NaN estimate was not refused: {other:?}"),
    }
    let (_, outcome) = adaptive(false, Scheme::FiniteDifference, 1e-3, 1000);
    let message = outcome.unwrap_err().to_string();
    assert!(message.contains("is NaN"), "{message}");
    assert!(message.contains("regular limit"), "{message}");
}

#[test]
fn with_the_limit_the_tolerance_is_met_and_the_solution_is_right() {
    // scipy's tolerance and its assertion on this problem (rtol 1e-5).
    let tolerance = 1e-3;
    let (problem, outcome) = adaptive(true, Scheme::Collocation, tolerance, 1000);
    let refined = outcome.unwrap();
    assert!(refined.worst_estimate <= tolerance);
    let estimate = problem.residual_estimate(&refined.solution).unwrap();
    let worst = estimate.iter().copied().fold(0.0, f64::max);
    assert_abs_diff_eq!(refined.worst_estimate, worst, epsilon = 0.0);
    let s = &refined.solution;
    for (&x, y) in s.mesh.nodes().iter().zip(s.state(0)) {
        assert_relative_eq!(y, exact(x), max_relative = 1e-5);
    }
}

#[test]
fn running_out_of_nodes_is_reported_with_the_worst_estimate() {
    let (tolerance, max_nodes) = (1e-10, 30);
    let (problem, outcome) = adaptive(true, Scheme::Collocation, tolerance, max_nodes);
    match outcome {
        Err(AdaptiveError::NodeLimit {
            solution,
            worst_estimate,
            interval,
            needed,
            ..
        }) => {
            let estimate = problem.residual_estimate(&solution).unwrap();
            assert_eq!(estimate.len() + 1, problem.mesh.nodes().len());
            assert!(worst_estimate > tolerance);
            assert_abs_diff_eq!(worst_estimate, estimate[interval], epsilon = 0.0);
            assert!(estimate.iter().all(|&e| e <= worst_estimate));
            assert!(needed > max_nodes && problem.mesh.nodes().len() <= max_nodes);
        }
        other => panic!("the node limit was not reported: {other:?}"),
    }
}
