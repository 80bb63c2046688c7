//! The extended system as a [`Model`]: the inner model's states, their
//! variation along the null vector, and the normalisation accumulator.

use num_dual::Dual;

use crate::augmented::Augmented;
use crate::model::{Model, Parameter};
use crate::scalar::Scalar;

/// The Moore–Spence extended system of `inner` (see the [`fold`](super) module docs).
#[derive(Clone, Debug)]
pub struct FoldModel<M> {
    pub(super) inner: Augmented<M>,
    /// Inner parameters that are unknowns: each gets a null-vector component.
    pub(super) perturbed: Vec<usize>,
    pub(super) inner_parameters: Vec<Parameter>,
}

impl<M: Model> FoldModel<M> {
    /// The extended system of `inner`, whose parameters `perturbed` are unknowns.
    pub fn new(inner: Augmented<M>, perturbed: Vec<usize>) -> Self {
        let inner_parameters = inner.parameters();
        Self {
            inner,
            perturbed,
            inner_parameters,
        }
    }

    fn lift<D: Scalar>(&self, y: &[D], phi: &[D], p: &[D]) -> (Vec<Dual<D>>, Vec<Dual<D>>) {
        let n_inner = self.inner_parameters.len();
        let yd = y.iter().zip(phi).map(|(&v, &d)| Dual::new(v, d)).collect();
        let mut pd: Vec<Dual<D>> = p[..n_inner]
            .iter()
            .map(|&v| Dual::new(v, D::from(0.0)))
            .collect();
        for (s, &i) in self.perturbed.iter().enumerate() {
            pd[i].eps = p[n_inner + s];
        }
        (yd, pd)
    }
}

impl<M: Model> Model for FoldModel<M> {
    fn states(&self) -> usize {
        2 * self.inner.states() + 1
    }

    fn read_states(&self) -> usize {
        // (y, φ, ψ): ψ is an accumulator; ψ' = φ·φ reads all of φ.
        2 * self.inner.states()
    }

    fn domain(&self) -> (f64, f64) {
        self.inner.domain()
    }

    fn parameters(&self) -> Vec<Parameter> {
        let mut params = self.inner_parameters.clone();
        params.extend(
            self.perturbed
                .iter()
                .map(|&i| Parameter::new(format!("phi:{}", self.inner_parameters[i].name), 0.0)),
        );
        params
    }

    fn boundary_conditions(&self) -> usize {
        2 * self.inner.boundary_conditions() + 2
    }

    fn rhs<D: Scalar>(&self, x: f64, y: &[D], p: &[D], dy: &mut [D]) {
        let m = self.inner.states();
        let (yd, pd) = self.lift(&y[..m], &y[m..2 * m], p);
        let mut out = vec![Dual::new(D::from(0.0), D::from(0.0)); m];
        self.inner.rhs(x, &yd, &pd, &mut out);
        for j in 0..m {
            dy[j] = out[j].re;
            dy[m + j] = out[j].eps;
        }
        dy[2 * m] = y[m..2 * m].iter().fold(D::from(0.0), |acc, &v| acc + v * v);
    }

    fn rhs_derivatives(
        &self,
        x: f64,
        y: &[f64],
        p: &[f64],
        active: &[usize],
        value: &mut [f64],
        d: &mut [f64],
    ) -> bool {
        self.variational_derivatives(x, y, p, active, value, d)
    }

    fn boundary<D: Scalar>(&self, ya: &[D], yb: &[D], p: &[D], r: &mut [D]) {
        let m = self.inner.states();
        let nb = self.inner.boundary_conditions();
        let (ad, pd) = self.lift(&ya[..m], &ya[m..2 * m], p);
        let (bd, _) = self.lift(&yb[..m], &yb[m..2 * m], p);
        let mut out = vec![Dual::new(D::from(0.0), D::from(0.0)); nb];
        self.inner.boundary(&ad, &bd, &pd, &mut out);
        for j in 0..nb {
            r[j] = out[j].re;
            r[nb + j] = out[j].eps;
        }
        let n_inner = self.inner_parameters.len();
        let phi_p: D = p[n_inner..]
            .iter()
            .fold(D::from(0.0), |acc, &v| acc + v * v);
        r[2 * nb] = ya[2 * m];
        r[2 * nb + 1] = yb[2 * m] + phi_p - 1.0;
    }

    fn outputs(&self) -> Vec<String> {
        self.inner.outputs()
    }

    fn output<D: Scalar>(&self, ya: &[D], yb: &[D], p: &[D], integrals: &[D], o: &mut [D]) {
        let m = self.inner.states();
        self.inner.output(&ya[..m], &yb[..m], p, integrals, o);
    }
}
