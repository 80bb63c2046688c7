//! The Bratu–Gelfand problem in the unit ball of ℝ³, radially symmetric:
//! `u'' + (2/r) u' + λ eᵘ = 0` on `[0, 1]`, `u'(0) = 0`, `u(1) = 0`.
//!
//! Its branch, followed in `λ` from 0, turns at infinitely many folds that
//! spiral onto `λ = 2` (the singular solution `u = −2 ln r`), with first
//! fold `λ ≈ 3.32`; the solution steepens into a spike of width about
//! `e^{−u(0)/2}` at the centre as `u(0)` grows, so a fixed mesh resolves
//! only the first folds.

use crate::model::{Model, Parameter};
use crate::scalar::Scalar;

/// The ball problem, `y = (u, u')`, parameter `lambda`; output
/// `u_centre = u(0)`. At `r = 0` the right-hand side is the regular limit
/// `u''(0) = −λ e^{u(0)}/3` (from `u'/r → u''(0)`).
#[derive(Clone, Copy, Debug, Default)]
pub struct BallBratu;

impl Model for BallBratu {
    fn states(&self) -> usize {
        2
    }
    fn domain(&self) -> (f64, f64) {
        (0.0, 1.0)
    }
    fn parameters(&self) -> Vec<Parameter> {
        vec![Parameter::new("lambda", 0.0)]
    }
    fn rhs<D: Scalar>(&self, r: f64, y: &[D], p: &[D], dy: &mut [D]) {
        let source = p[0] * y[0].exp();
        dy[0] = y[1];
        dy[1] = if r == 0.0 {
            source * (-1.0 / 3.0)
        } else {
            -(y[1] * (2.0 / r) + source)
        };
    }
    fn boundary<D: Scalar>(&self, ya: &[D], yb: &[D], _p: &[D], r: &mut [D]) {
        r[0] = ya[1];
        r[1] = yb[0];
    }
    fn state_names(&self) -> Vec<String> {
        vec!["u".into(), "du".into()]
    }
    fn outputs(&self) -> Vec<String> {
        vec!["u_centre".into()]
    }
    fn output<D: Scalar>(&self, ya: &[D], _yb: &[D], _p: &[D], _integrals: &[D], o: &mut [D]) {
        o[0] = ya[0];
    }
}
