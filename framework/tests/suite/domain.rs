//! The problem owns its domain: a model that suggests `[0, 1]` is posed on
//! another interval by `BvpProblem::on_mesh`, with no wrapper model.

use tabor_framework::error::{MeshError, SetupError};
use tabor_framework::prelude::*;

/// `y'' = −y`, `y(a) = 0`, `y'(a) = 1`, written for `[0, 1]`: on `[0, b]`
/// the solution is `sin x`.
#[derive(Debug)]
struct Sine;

impl Model for Sine {
    fn states(&self) -> usize {
        2
    }
    fn domain(&self) -> (f64, f64) {
        (0.0, 1.0)
    }
    fn parameters(&self) -> Vec<Parameter> {
        Vec::new()
    }
    fn rhs<D: Scalar>(&self, _x: f64, y: &[D], _p: &[D], dy: &mut [D]) {
        dy[0] = y[1];
        dy[1] = -y[0];
    }
    fn boundary<D: Scalar>(&self, ya: &[D], _yb: &[D], _p: &[D], r: &mut [D]) {
        r[0] = ya[0];
        r[1] = ya[1] - 1.0;
    }
}

#[test]
fn a_problem_on_another_interval_needs_no_wrapper() {
    let mesh = Mesh::uniform(0.0, 3.0, 60).unwrap();
    let refused = BvpProblem::new(Sine, Scheme::Collocation, mesh.clone()).unwrap_err();
    assert!(matches!(
        refused,
        SetupError::Mesh(MeshError::Domain { .. })
    ));
    let problem = BvpProblem::on_mesh(Sine, Scheme::Collocation, mesh).unwrap();
    assert_eq!(problem.model().domain(), (0.0, 3.0));
    let s = problem
        .solve(
            &Guess::Function(&|_| vec![0.0, 0.0]),
            &NewtonOptions::default(),
        )
        .unwrap();
    // Lobatto IIIA, h = 0.05: the error is O(h⁴) ≈ 1e-7 at x = 3.
    assert!((s.at(3.0)[0] - 3.0_f64.sin()).abs() < 1e-6);
    assert!((s.at(2.2)[0] - 2.2_f64.sin()).abs() < 1e-6);
}
