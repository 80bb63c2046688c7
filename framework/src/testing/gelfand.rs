//! The Gelfand (perturbed Bratu) problem `u'' + λ exp(u/(1 + εu)) = 0`,
//! `u(0) = u(1) = 0`: for small `ε` the branch is S-shaped with two folds,
//! which merge at a cusp as `ε` grows (near `ε ≈ 0.25`).

use crate::model::{Model, Parameter};
use crate::scalar::Scalar;

/// Gelfand's problem, `y = (u, u')`, parameters `lambda`, `epsilon`;
/// output `slope_a = u'(0)`.
#[derive(Clone, Copy, Debug, Default)]
pub struct Gelfand;

impl Model for Gelfand {
    fn states(&self) -> usize {
        2
    }
    fn domain(&self) -> (f64, f64) {
        (0.0, 1.0)
    }
    fn parameters(&self) -> Vec<Parameter> {
        vec![
            Parameter::new("lambda", 1.0),
            Parameter::new("epsilon", 0.2),
        ]
    }
    fn rhs<D: Scalar>(&self, _x: f64, y: &[D], p: &[D], dy: &mut [D]) {
        dy[0] = y[1];
        dy[1] = -p[0] * (y[0] / (y[0] * p[1] + 1.0)).exp();
    }
    fn boundary<D: Scalar>(&self, ya: &[D], yb: &[D], _p: &[D], r: &mut [D]) {
        r[0] = ya[0];
        r[1] = yb[0];
    }
    fn outputs(&self) -> Vec<String> {
        vec!["slope_a".into()]
    }
    fn output<D: Scalar>(&self, ya: &[D], _yb: &[D], _p: &[D], _integrals: &[D], o: &mut [D]) {
        o[0] = ya[1];
    }
}
