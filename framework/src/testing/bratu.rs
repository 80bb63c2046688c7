//! The Bratu problem `u'' + λ eᵘ = 0`, `u(0) = u(1) = 0`.

use crate::model::{Model, Parameter};
use crate::scalar::Scalar;

/// The fold of the Bratu branch: `λ* = 3.513830719125162` (the largest `λ`
/// with a solution; θ* solves `θ tanh(θ/4) = 4`).
pub const BRATU_FOLD: f64 = 3.513830719125162;

/// Bratu's problem as the first-order system `y = (u, u')`; parameter
/// `lambda`; outputs `slope_a = u'(0)` and `mean = ∫₀¹ u dx`.
#[derive(Clone, Copy, Debug, Default)]
pub struct Bratu;

impl Bratu {
    /// θ of the closed form on the lower (`upper = false`) or upper branch,
    /// from `θ = √(2λ) cosh(θ/4)`, for `0 < λ < λ*`.
    pub fn theta(lambda: f64, upper: bool) -> f64 {
        // g(θ) = θ − √(2λ) cosh(θ/4) has its maximum at θ* where tanh(θ*/4)·θ*... ;
        // bracket each root on its side of the maximiser of g.
        let s = (2.0 * lambda).sqrt();
        let g = |t: f64| t - s * (t / 4.0).cosh();
        // maximiser of g: 1 = (s/4) sinh(θ/4)  ⇒  θ_m = 4 asinh(4/s)
        let tm = 4.0 * (4.0 / s).asinh();
        let (mut lo, mut hi) = if upper { (tm, 64.0) } else { (0.0, tm) };
        for _ in 0..200 {
            let mid = 0.5 * (lo + hi);
            let same_as_lo = (g(mid) > 0.0) == (g(lo) > 0.0);
            if same_as_lo {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        0.5 * (lo + hi)
    }

    /// The exact solution `u(x) = −2 ln[cosh((x − ½)θ/2) / cosh(θ/4)]`.
    pub fn exact(x: f64, lambda: f64, upper: bool) -> f64 {
        let t = Self::theta(lambda, upper);
        -2.0 * (((x - 0.5) * t / 2.0).cosh() / (t / 4.0).cosh()).ln()
    }

    /// Exact `u'(0) = θ tanh(θ/4)`.
    pub fn exact_slope(lambda: f64, upper: bool) -> f64 {
        let t = Self::theta(lambda, upper);
        t * (t / 4.0).tanh()
    }
}

impl Model for Bratu {
    fn states(&self) -> usize {
        2
    }
    fn domain(&self) -> (f64, f64) {
        (0.0, 1.0)
    }
    fn parameters(&self) -> Vec<Parameter> {
        vec![Parameter::new("lambda", 1.0)]
    }
    fn rhs<D: Scalar>(&self, _x: f64, y: &[D], p: &[D], dy: &mut [D]) {
        dy[0] = y[1];
        dy[1] = -p[0] * y[0].exp();
    }
    fn boundary<D: Scalar>(&self, ya: &[D], yb: &[D], _p: &[D], r: &mut [D]) {
        r[0] = ya[0];
        r[1] = yb[0];
    }
    fn state_names(&self) -> Vec<String> {
        vec!["u".into(), "du".into()]
    }
    fn integrals(&self) -> usize {
        1
    }
    fn integrand<D: Scalar>(&self, _x: f64, y: &[D], _p: &[D], q: &mut [D]) {
        q[0] = y[0];
    }
    fn outputs(&self) -> Vec<String> {
        vec!["slope_a".into(), "mean".into()]
    }
    fn output<D: Scalar>(&self, ya: &[D], _yb: &[D], _p: &[D], integrals: &[D], o: &mut [D]) {
        o[0] = ya[1];
        o[1] = integrals[0];
    }
}
