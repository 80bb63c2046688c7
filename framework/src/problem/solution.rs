//! [`Solution`]: nodal values on a mesh with the parameters and outputs,
//! and its dense output between the nodes.

use crate::discretise::{Interpolant, Nodal};
use crate::mesh::Mesh;

/// A solution on a mesh.
#[derive(Clone, Debug, serde::Serialize)]
pub struct Solution {
    /// The mesh.
    pub mesh: Mesh,
    /// States per node (model states and integrals).
    pub states: usize,
    /// Node-major values: `values[i * states + j]` is state `j` at node `i`.
    pub values: Vec<f64>,
    /// Parameter names.
    pub parameter_names: Vec<String>,
    /// All parameter values (free ones as solved).
    pub params: Vec<f64>,
    /// Output names.
    pub output_names: Vec<String>,
    /// Output values.
    pub outputs: Vec<f64>,
    /// Newton iterations used.
    pub newton_iterations: usize,
    /// Final scaled residual norm of the Newton run.
    pub newton_residual: f64,
    /// The scheme's interpolant, made with the solution from its values.
    #[serde(skip)]
    pub(crate) interpolant: Interpolant,
}

impl Solution {
    /// State `j` at every node.
    pub fn state(&self, j: usize) -> Vec<f64> {
        self.values
            .iter()
            .skip(j)
            .step_by(self.states)
            .copied()
            .collect()
    }

    /// All states at `x` (clamped to the mesh) by the interpolant of the
    /// scheme that computed the solution — dense output as accurate as the
    /// scheme between its nodes: the cubic Hermite interpolant of Lobatto
    /// IIIA (order 4; also used for the box scheme), the collocation
    /// polynomial of Gauss with `s` points (order `s + 1`). Intervals with a
    /// non-finite nodal slope fall back to linear interpolation.
    ///
    /// The interpolant is made from the values when the solution is; edit
    /// `values` and it no longer matches them.
    pub fn at(&self, x: f64) -> Vec<f64> {
        self.evaluate(x).0
    }

    /// The derivatives of all states at `x`: the derivative of the
    /// interpolant of [`Solution::at`] (one order lower).
    pub fn slope_at(&self, x: f64) -> Vec<f64> {
        self.evaluate(x).1
    }

    fn evaluate(&self, x: f64) -> (Vec<f64>, Vec<f64>) {
        let (mut y, mut dy) = (vec![0.0; self.states], vec![0.0; self.states]);
        self.interpolant.evaluate(&self.nodal(), x, &mut y, &mut dy);
        (y, dy)
    }

    /// The nodes and values the interpolant completes.
    pub(crate) fn nodal(&self) -> Nodal<'_> {
        Nodal {
            mesh: &self.mesh,
            values: &self.values,
            states: self.states,
        }
    }

    /// A parameter by name.
    pub fn parameter(&self, name: &str) -> Option<f64> {
        self.parameter_names
            .iter()
            .position(|n| n == name)
            .map(|i| self.params[i])
    }

    /// An output by name.
    pub fn output(&self, name: &str) -> Option<f64> {
        self.output_names
            .iter()
            .position(|n| n == name)
            .map(|i| self.outputs[i])
    }
}
