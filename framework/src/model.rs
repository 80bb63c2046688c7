//! The [`Model`] trait: a boundary value problem on an interval, written once
//! and generic over the scalar.
//!
//! A model is the first-order system
//!
//! ```text
//! y'(x) = f(x, y, p),   a ≤ x ≤ b,        g(y(a), y(b), p) = 0,
//! ```
//!
//! with `m` states `y`, named scalar parameters `p`, and `m + k` boundary
//! residuals `g` when `k` of the parameters are unknowns solved for together
//! with `y` (a free boundary mapped to a fixed interval, an eigenvalue, an
//! unknown displacement). Optional integrals `∫ₐᵇ q(x, y, p) dx` and outputs
//! `o(y(a), y(b), p, ∫q)` are recorded with every solution; any output can be
//! *prescribed*, which adds the row `o = value` and frees one more parameter
//! (this is how a displacement-controlled problem becomes force-controlled).
//!
//! There is no Jacobian to write: the framework seeds dual numbers. A model
//! built on another one may route those duals more cheaply
//! ([`Model::rhs_derivatives`]; the fold system does).
//!
//! # Singular centre
//! Axisymmetric problems carry terms like `y'/x` at `x = 0`. tabor's choice is
//! that **the model supplies the regular limit**: `rhs` is called with `x`
//! exactly equal to the end point (the collocation scheme evaluates `f` at the
//! nodes), and the model returns the limit there (e.g. `y'' + y'/x → 2 y''`).
//! This keeps the framework free of a special singular-term matrix (bvp4c's
//! `S`), works for nonlinear singular terms (`w'²/x²`) that `S y / x` cannot
//! express, and costs the model one `if x == 0.0` branch. A linear singular
//! term can instead be declared as scipy's matrix `S`
//! ([`Model::singular_term`]), and the framework derives the limit. The
//! box and Gauss schemes never evaluate `f` at a node, but error estimates
//! and the transfer of a guess between meshes do, so the limit (or `S`) is
//! needed with every scheme.

use crate::scalar::Scalar;

/// A named scalar parameter and its starting value.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Parameter {
    /// Name used to address the parameter (`"lambda"`, `"delta"`).
    pub name: String,
    /// Starting value.
    pub value: f64,
}

impl Parameter {
    /// A parameter with the given name and value.
    pub fn new(name: impl Into<String>, value: f64) -> Self {
        Self {
            name: name.into(),
            value,
        }
    }
}

/// A boundary value problem `y' = f(x, y, p)`, `g(y(a), y(b), p) = 0`.
///
/// Required: [`states`](Model::states), [`domain`](Model::domain),
/// [`parameters`](Model::parameters), [`rhs`](Model::rhs) and
/// [`boundary`](Model::boundary). Everything else defaults to "none".
pub trait Model {
    /// Number of first-order states `m`.
    fn states(&self) -> usize;

    /// The interval `[a, b]` the model suggests. `BvpProblem::new` checks
    /// that the mesh spans it; `BvpProblem::on_mesh` poses the problem on the
    /// mesh's interval instead.
    fn domain(&self) -> (f64, f64);

    /// All parameters with their starting values. Their order is the order
    /// of the slice `p` passed to every other method.
    fn parameters(&self) -> Vec<Parameter>;

    /// Number of boundary residuals written by [`boundary`](Model::boundary):
    /// `m` plus the number of parameters the model expects to be unknown.
    fn boundary_conditions(&self) -> usize {
        self.states()
    }

    /// The right-hand side `dy = f(x, y, p)`. At a singular end point, return
    /// the regular limit (see the module docs), unless the singular term is
    /// declared by [`Model::singular_term`]: then return only the regular
    /// part `f`, at `x = a` too.
    fn rhs<D: Scalar>(&self, x: f64, y: &[D], p: &[D], dy: &mut [D]);

    /// scipy's singular term: the `m × m` matrix `S` (row-major) of
    /// `y' = S y / (x − a) + f(x, y, p)`, singular at the left end `a` of the
    /// problem's domain. The framework adds `S y / (x − a)` to what
    /// [`Model::rhs`] returns and uses `y'(a) = (I − S)⁻¹ f(a, y(a), p)` at
    /// `a`; the boundary rows must imply the regularity condition
    /// `S y(a) = 0` (a solve that ends without it is refused). Integral
    /// states are not affected. Default: none.
    fn singular_term(&self) -> Option<Vec<f64>> {
        None
    }

    /// How many leading states `rhs` (and `integrand`) read. The states after
    /// them — accumulators such as running integrals — feed nothing, so
    /// their columns of `∂f/∂y` are zero and the framework seeds no dual
    /// direction for them (a structural fact, checked against finite
    /// differences by `testing::check_jacobian`). Default: all states.
    fn read_states(&self) -> usize {
        self.states()
    }

    /// `f` and its derivatives at one point by a cheaper route than the
    /// framework's one dual direction per column, for a model built on
    /// another one (the fold system differentiates its variational equation
    /// with duals as wide as its inner model instead of twice that): `value
    /// = f(x, y, p)`, and `d` (row-major `m × (m + k)`, `k = active.len()`)
    /// gets `∂f/∂y_j` in column `j` for every `j < read_states()` and
    /// `∂f/∂p[active[s]]` in column `m + s`; its other columns are left as
    /// they are. Return `false` (the default) to have the framework seed the
    /// duals. The result must be the seeded one to rounding; it is checked
    /// like any Jacobian by `testing::check_jacobian`.
    fn rhs_derivatives(
        &self,
        _x: f64,
        _y: &[f64],
        _p: &[f64],
        _active: &[usize],
        _value: &mut [f64],
        _d: &mut [f64],
    ) -> bool {
        false
    }

    /// The boundary residuals `r = g(y(a), y(b), p)`, `boundary_conditions()` of them.
    fn boundary<D: Scalar>(&self, ya: &[D], yb: &[D], p: &[D], r: &mut [D]);

    /// Names of the states, for output columns.
    fn state_names(&self) -> Vec<String> {
        (0..self.states()).map(|j| format!("y{j}")).collect()
    }

    /// Number of integrals `∫ₐᵇ q_j(x, y, p) dx` this model needs.
    fn integrals(&self) -> usize {
        0
    }

    /// The integrands `q(x, y, p)`.
    fn integrand<D: Scalar>(&self, _x: f64, _y: &[D], _p: &[D], _q: &mut [D]) {}

    /// `f` and the integrands at one point, which is how the solver asks for
    /// them. Override it when they share work (a coefficient evaluated once for
    /// both the right-hand side and an integrand); by default it calls
    /// [`Model::rhs`] and [`Model::integrand`].
    fn rhs_and_integrand<D: Scalar>(&self, x: f64, y: &[D], p: &[D], dy: &mut [D], q: &mut [D]) {
        self.rhs(x, y, p, dy);
        self.integrand(x, y, p, q);
    }

    /// Names of the outputs (monitored scalar functionals).
    fn outputs(&self) -> Vec<String> {
        Vec::new()
    }

    /// The outputs `o(y(a), y(b), p, ∫q)`.
    fn output<D: Scalar>(&self, _ya: &[D], _yb: &[D], _p: &[D], _integrals: &[D], _o: &mut [D]) {}
}

/// Position of a parameter by name, or `None`.
pub fn parameter_index<M: Model>(model: &M, name: &str) -> Option<usize> {
    model.parameters().iter().position(|p| p.name == name)
}
