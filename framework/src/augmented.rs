//! [`Augmented`]: a model with its integrals turned into states and its
//! prescribed outputs turned into boundary rows.
//!
//! Every integral `I_j = ∫ₐᵇ q_j dx` becomes a state `Q_j' = q_j`, `Q_j(a) = 0`,
//! so `I_j = Q_j(b)` is integrated to the order of the discretisation. A
//! prescribed output `o_i = v_i` adds the row `o_i − v_i = 0` and a parameter
//! named like the output that holds `v_i` (so it can be continued), and it
//! needs one more free parameter. The wrapper also holds the problem's
//! domain (which the model only suggests) and adds a declared singular term
//! `S y / (x − a)` (see [`crate::singular`]). The solvers only ever see this
//! wrapper, so a model with no integrals, no prescribed outputs and no
//! singular term passes through unchanged.

use crate::error::SetupError;
use crate::model::{Model, Parameter};
use crate::scalar::Scalar;
use crate::singular::SingularTerm;

/// A model with integrals as extra states and prescribed outputs as extra rows.
#[derive(Clone, Debug)]
pub struct Augmented<M> {
    /// The wrapped model.
    pub inner: M,
    /// Indices into `inner.outputs()` of the prescribed outputs, in order.
    pub prescribed: Vec<usize>,
    /// The interval the problem is posed on.
    domain: (f64, f64),
    /// The model's singular term at the left end of `domain`, if it declares one.
    singular: Option<SingularTerm>,
}

impl<M: Model> Augmented<M> {
    /// Wrap a model posed on `domain`, with no output prescribed.
    ///
    /// # Errors
    /// [`SetupError::SingularTerm`] if the model's singular term is malformed
    /// or has no limit at the left end.
    pub fn new(inner: M, domain: (f64, f64)) -> Result<Self, SetupError> {
        let singular = inner
            .singular_term()
            .map(|s| SingularTerm::new(s, inner.states(), domain.0))
            .transpose()?;
        Ok(Self {
            inner,
            prescribed: Vec::new(),
            domain,
            singular,
        })
    }

    /// The singular term, if the model declares one.
    pub fn singular(&self) -> Option<&SingularTerm> {
        self.singular.as_ref()
    }

    /// Number of parameters of the inner model.
    pub fn inner_parameters(&self) -> usize {
        self.inner.parameters().len()
    }

    fn inner_outputs<D: Scalar>(&self, ya: &[D], yb: &[D], p: &[D]) -> Vec<D> {
        let m = self.inner.states();
        let mut o = vec![D::from(0.0); self.inner.outputs().len()];
        // `Q(a) = 0` is a boundary row, so `I = Q(b)`; not `Q(b) − Q(a)`, which
        // would couple both ends and force the general sparse solver.
        self.inner
            .output(&ya[..m], &yb[..m], p, &yb[m..self.states()], &mut o);
        o
    }
}

impl<M: Model> Model for Augmented<M> {
    fn states(&self) -> usize {
        self.inner.states() + self.inner.integrals()
    }

    fn read_states(&self) -> usize {
        // The integral states come after the inner ones and feed nothing.
        self.inner.read_states()
    }

    fn domain(&self) -> (f64, f64) {
        self.domain
    }

    fn parameters(&self) -> Vec<Parameter> {
        let names = self.inner.outputs();
        let mut params = self.inner.parameters();
        params.extend(
            self.prescribed
                .iter()
                .map(|&i| Parameter::new(names[i].clone(), 0.0)),
        );
        params
    }

    fn boundary_conditions(&self) -> usize {
        self.inner.boundary_conditions() + self.inner.integrals() + self.prescribed.len()
    }

    fn rhs<D: Scalar>(&self, x: f64, y: &[D], p: &[D], dy: &mut [D]) {
        let m = self.inner.states();
        let (f, q) = dy.split_at_mut(m);
        self.inner.rhs_and_integrand(x, &y[..m], p, f, q);
        if let Some(term) = &self.singular {
            term.apply(x, y, f);
        }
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
        // Only a wrapper that adds nothing to `f` passes the inner route on.
        self.inner.integrals() == 0
            && self.singular.is_none()
            && self.prescribed.is_empty()
            && self.inner.rhs_derivatives(x, y, p, active, value, d)
    }

    fn boundary<D: Scalar>(&self, ya: &[D], yb: &[D], p: &[D], r: &mut [D]) {
        let m = self.inner.states();
        let nb = self.inner.boundary_conditions();
        let ni = self.inner.integrals();
        self.inner.boundary(&ya[..m], &yb[..m], p, &mut r[..nb]);
        r[nb..nb + ni].copy_from_slice(&ya[m..m + ni]);
        if !self.prescribed.is_empty() {
            let o = self.inner_outputs(ya, yb, p);
            let first_target = self.inner_parameters();
            for (i, &which) in self.prescribed.iter().enumerate() {
                r[nb + ni + i] = o[which] - p[first_target + i];
            }
        }
    }

    fn state_names(&self) -> Vec<String> {
        let mut names = self.inner.state_names();
        names.extend((0..self.inner.integrals()).map(|j| format!("integral{j}")));
        names
    }

    fn outputs(&self) -> Vec<String> {
        self.inner.outputs()
    }

    fn output<D: Scalar>(&self, ya: &[D], yb: &[D], p: &[D], _integrals: &[D], o: &mut [D]) {
        o.copy_from_slice(&self.inner_outputs(ya, yb, p));
    }
}
