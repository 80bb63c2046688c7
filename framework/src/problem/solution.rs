//! [`Solution`]: nodal values on a mesh with the parameters and outputs.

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

    /// All states at `x`, linearly interpolated (a starting guess on another mesh).
    pub fn at(&self, x: f64) -> Vec<f64> {
        let i = self.mesh.locate(x);
        let nodes = self.mesh.nodes();
        let t = ((x - nodes[i]) / (nodes[i + 1] - nodes[i])).clamp(0.0, 1.0);
        let m = self.states;
        (0..m)
            .map(|j| (1.0 - t) * self.values[i * m + j] + t * self.values[(i + 1) * m + j])
            .collect()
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
