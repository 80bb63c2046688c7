//! Manufactured problems with exact solutions, for convergence orders.

use crate::model::{Model, Parameter};
use crate::scalar::Scalar;

/// Linear two-field system `u'' = v + s₁(x)`, `v'' = −u + s₂(x)` on `[0, 1]`
/// with exact solution `u = eˣ sin(πx)`, `v = cos(2x)`; Dirichlet data.
#[derive(Clone, Copy, Debug, Default)]
pub struct LinearPair;

impl LinearPair {
    /// Exact `(u, u', v, v')`.
    pub fn exact(x: f64) -> [f64; 4] {
        let pi = std::f64::consts::PI;
        let (s, c) = (pi * x).sin_cos();
        let e = x.exp();
        [
            e * s,
            e * (s + pi * c),
            (2.0 * x).cos(),
            -2.0 * (2.0 * x).sin(),
        ]
    }

    fn sources(x: f64) -> (f64, f64) {
        let pi = std::f64::consts::PI;
        let (s, c) = (pi * x).sin_cos();
        let e = x.exp();
        let u2 = e * (s + 2.0 * pi * c - pi * pi * s);
        let [u, _, v, _] = Self::exact(x);
        let v2 = -4.0 * (2.0 * x).cos();
        (u2 - v, v2 + u)
    }
}

impl Model for LinearPair {
    fn states(&self) -> usize {
        4
    }
    fn domain(&self) -> (f64, f64) {
        (0.0, 1.0)
    }
    fn parameters(&self) -> Vec<Parameter> {
        Vec::new()
    }
    fn rhs<D: Scalar>(&self, x: f64, y: &[D], _p: &[D], dy: &mut [D]) {
        let (s1, s2) = Self::sources(x);
        dy[0] = y[1];
        dy[1] = y[2] + s1;
        dy[2] = y[3];
        dy[3] = -y[0] + s2;
    }
    fn boundary<D: Scalar>(&self, ya: &[D], yb: &[D], _p: &[D], r: &mut [D]) {
        let (e0, e1) = (Self::exact(0.0), Self::exact(1.0));
        r[0] = ya[0] - e0[0];
        r[1] = ya[2] - e0[2];
        r[2] = yb[0] - e1[0];
        r[3] = yb[2] - e1[2];
    }
}

/// Nonlinear polar problem with a singular centre,
/// `u'' + u'/x + eᵘ = s(x)` on `[0, 1]`, `u'(0) = 0`, `u(1) = cos 1`, with
/// exact solution `u = cos x`. At `x = 0` the model returns the regular
/// limit `u''(0) = (s(0) − e^{u(0)})/2`.
#[derive(Clone, Copy, Debug, Default)]
pub struct PolarNonlinear;

impl PolarNonlinear {
    /// Exact `(u, u')`.
    pub fn exact(x: f64) -> [f64; 2] {
        [x.cos(), -x.sin()]
    }

    fn source(x: f64) -> f64 {
        let sinc = if x == 0.0 { 1.0 } else { x.sin() / x };
        -x.cos() - sinc + x.cos().exp()
    }
}

impl Model for PolarNonlinear {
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
        dy[0] = y[1];
        let forcing = -y[0].exp() + Self::source(x);
        dy[1] = if x == 0.0 {
            forcing * 0.5
        } else {
            -y[1] / x + forcing
        };
    }
    fn boundary<D: Scalar>(&self, ya: &[D], yb: &[D], _p: &[D], r: &mut [D]) {
        r[0] = ya[1];
        r[1] = yb[0] - 1.0_f64.cos();
    }
}

/// The eigenvalue problem `u'' + μ u = 0`, `u(0) = u(1) = 0`, `u'(0) = 1`
/// with `μ` an unknown parameter: the first eigenvalue is `μ = π²`.
#[derive(Clone, Copy, Debug, Default)]
pub struct Eigenvalue;

impl Model for Eigenvalue {
    fn states(&self) -> usize {
        2
    }
    fn domain(&self) -> (f64, f64) {
        (0.0, 1.0)
    }
    fn parameters(&self) -> Vec<Parameter> {
        vec![Parameter::new("mu", 9.0)]
    }
    fn boundary_conditions(&self) -> usize {
        3
    }
    fn rhs<D: Scalar>(&self, _x: f64, y: &[D], p: &[D], dy: &mut [D]) {
        dy[0] = y[1];
        dy[1] = -p[0] * y[0];
    }
    fn boundary<D: Scalar>(&self, ya: &[D], yb: &[D], _p: &[D], r: &mut [D]) {
        r[0] = ya[0];
        r[1] = yb[0];
        r[2] = ya[1] - 1.0;
    }
}

/// Nonlinear oscillator `u'' = −u³ + s(x)` on `[0, 1]` with exact solution
/// `u = sin(ω x)` and Dirichlet data: a solution with `ω/π` half-waves,
/// for measuring high orders above rounding on coarse meshes.
#[derive(Clone, Copy, Debug)]
pub struct Oscillator {
    /// The angular frequency ω.
    pub omega: f64,
}

impl Oscillator {
    /// Exact `(u, u')`.
    pub fn exact(&self, x: f64) -> [f64; 2] {
        let (s, c) = (self.omega * x).sin_cos();
        [s, self.omega * c]
    }
}

impl Model for Oscillator {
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
        let u = (self.omega * x).sin();
        dy[0] = y[1];
        dy[1] = -y[0].powi(3) + u * u * u - self.omega * self.omega * u;
    }
    fn boundary<D: Scalar>(&self, ya: &[D], yb: &[D], _p: &[D], r: &mut [D]) {
        r[0] = ya[0];
        r[1] = yb[0] - self.exact(1.0)[0];
    }
}
