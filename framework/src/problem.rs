//! [`BvpProblem`]: a model, a discretisation scheme and a mesh, with the
//! parameters split into fixed and free; its discrete system; [`Solution`].

use crate::augmented::Augmented;
use crate::discretise::{residual_estimate, Scheme};
use crate::error::{ColumnLocation, MeshError, RowLocation, SetupError, SolveError};
use crate::jacobian::{Assembly, Jacobian};
use crate::linalg::LinearSolver;
use crate::mesh::Mesh;
use crate::model::Model;
use crate::newton::{self, NewtonOptions, NonlinearSystem};

/// A boundary value problem ready to be solved or continued.
#[derive(Clone, Debug)]
pub struct BvpProblem<M: Model> {
    model: Augmented<M>,
    names: Vec<String>,
    values: Vec<f64>,
    free: Vec<usize>,
    /// The discretisation.
    pub scheme: Scheme,
    /// The mesh.
    pub mesh: Mesh,
}

/// Where a solve starts.
pub enum Guess<'a> {
    /// The model states as a function of `x` (integral states start at 0).
    Function(&'a dyn Fn(f64) -> Vec<f64>),
    /// A previous solution, interpolated onto the current mesh.
    Solution(&'a Solution),
    /// Node-major values of all states on the current mesh.
    Values(&'a [f64]),
}

impl<M: Model> BvpProblem<M> {
    /// A problem with every parameter fixed at the model's starting value.
    ///
    /// # Errors
    /// [`SetupError::Mesh`] if the mesh does not span the model's domain.
    pub fn new(model: M, scheme: Scheme, mesh: Mesh) -> Result<Self, SetupError> {
        let (a, b) = model.domain();
        let (mesh_a, mesh_b) = mesh.domain();
        let tol = 1e-12 * (b - a).abs().max(1.0);
        if (mesh_a - a).abs() > tol || (mesh_b - b).abs() > tol {
            return Err(MeshError::Domain {
                mesh_a,
                mesh_b,
                a,
                b,
            }
            .into());
        }
        let model = Augmented::new(model);
        let params = model.parameters();
        Ok(Self {
            names: params.iter().map(|p| p.name.clone()).collect(),
            values: params.iter().map(|p| p.value).collect(),
            model,
            free: Vec::new(),
            scheme,
            mesh,
        })
    }

    /// The model (with its integrals as states).
    pub fn model(&self) -> &Augmented<M> {
        &self.model
    }

    /// Parameter names (model parameters, then prescribed output targets).
    pub fn parameter_names(&self) -> &[String] {
        &self.names
    }

    /// All parameter values.
    pub fn parameter_values(&self) -> &[f64] {
        &self.values
    }

    /// Indices of the free parameters.
    pub fn free_parameters(&self) -> &[usize] {
        &self.free
    }

    /// Index of a parameter.
    ///
    /// # Errors
    /// [`SetupError::UnknownParameter`].
    pub fn index(&self, name: &str) -> Result<usize, SetupError> {
        self.names
            .iter()
            .position(|n| n == name)
            .ok_or_else(|| SetupError::UnknownParameter {
                name: name.to_string(),
                known: self.names.join(", "),
            })
    }

    /// Current value of a parameter.
    ///
    /// # Errors
    /// [`SetupError::UnknownParameter`].
    pub fn get(&self, name: &str) -> Result<f64, SetupError> {
        Ok(self.values[self.index(name)?])
    }

    /// Set a parameter value.
    ///
    /// # Errors
    /// [`SetupError::UnknownParameter`], [`SetupError::NonFinite`].
    pub fn set(&mut self, name: &str, value: f64) -> Result<(), SetupError> {
        let i = self.index(name)?;
        if !value.is_finite() {
            return Err(SetupError::NonFinite {
                name: name.to_string(),
                value,
            });
        }
        self.values[i] = value;
        Ok(())
    }

    /// Set all parameter values at once (e.g. from a solution).
    pub fn set_values(&mut self, values: &[f64]) {
        self.values.copy_from_slice(values);
    }

    /// Make a parameter an unknown.
    ///
    /// # Errors
    /// [`SetupError::UnknownParameter`].
    pub fn free(&mut self, name: &str) -> Result<(), SetupError> {
        let i = self.index(name)?;
        if !self.free.contains(&i) {
            self.free.push(i);
        }
        Ok(())
    }

    /// Fix a parameter at its current value.
    ///
    /// # Errors
    /// [`SetupError::UnknownParameter`].
    pub fn fix(&mut self, name: &str) -> Result<(), SetupError> {
        let i = self.index(name)?;
        self.free.retain(|&j| j != i);
        Ok(())
    }

    /// Prescribe an output: adds the row `output = value` and a parameter
    /// named like the output holding `value`. One more parameter must then
    /// be free.
    ///
    /// # Errors
    /// [`SetupError::UnknownOutput`].
    pub fn prescribe(&mut self, output: &str, value: f64) -> Result<(), SetupError> {
        let outputs = self.model.outputs();
        let which =
            outputs
                .iter()
                .position(|o| o == output)
                .ok_or_else(|| SetupError::UnknownOutput {
                    name: output.to_string(),
                    known: outputs.join(", "),
                })?;
        if let Ok(i) = self.index(output) {
            self.values[i] = value;
            return Ok(());
        }
        self.model.prescribed.push(which);
        self.names.push(output.to_string());
        self.values.push(value);
        Ok(())
    }

    /// Check that boundary rows and unknowns balance.
    ///
    /// # Errors
    /// [`SetupError::Count`].
    pub fn check(&self) -> Result<(), SetupError> {
        let conditions = self.model.boundary_conditions();
        let states = self.model.states();
        let needed = conditions.saturating_sub(states);
        if conditions < states || needed != self.free.len() {
            return Err(SetupError::Count {
                conditions,
                states,
                needed,
                free: self.free.len(),
            });
        }
        Ok(())
    }

    /// The discrete system with the given active parameters (free ones and,
    /// for continuation, the continued one last).
    pub fn discretised<'a>(&'a self, active: &'a [usize]) -> Discretised<'a, M> {
        Discretised {
            problem: self,
            assembly: Assembly {
                model: &self.model,
                mesh: &self.mesh,
                scheme: self.scheme,
                params: &self.values,
                active,
            },
        }
    }

    /// Nodal values (all states) for a guess on the current mesh.
    ///
    /// # Errors
    /// [`SetupError::GuessShape`] if a guess function returns the wrong number of states.
    pub fn nodal_values(&self, guess: &Guess) -> Result<Vec<f64>, SetupError> {
        let m = self.model.states();
        let m_inner = self.model.inner.states();
        let mut values = Vec::with_capacity(m * self.mesh.nodes().len());
        for &x in self.mesh.nodes() {
            match guess {
                Guess::Function(f) => {
                    let y = f(x);
                    if y.len() != m_inner {
                        return Err(SetupError::GuessShape {
                            got: y.len(),
                            expected: m_inner,
                        });
                    }
                    values.extend_from_slice(&y);
                    values.extend(std::iter::repeat_n(0.0, m - m_inner));
                }
                Guess::Solution(s) => {
                    if s.states != m {
                        return Err(SetupError::GuessShape {
                            got: s.states,
                            expected: m,
                        });
                    }
                    values.extend(self.interpolate(s, x));
                }
                Guess::Values(v) => {
                    if v.len() != m * self.mesh.nodes().len() {
                        return Err(SetupError::GuessShape {
                            got: v.len(),
                            expected: m * self.mesh.nodes().len(),
                        });
                    }
                    return Ok(v.to_vec());
                }
            }
        }
        Ok(values)
    }

    /// All states of `solution` at `x` by the C¹ cubic Hermite interpolant
    /// (slopes from this problem's right-hand side): fourth-order accurate,
    /// so a solution moved to a refined mesh stays a good Newton start even
    /// across sharp layers. Falls back to linear interpolation where the
    /// right-hand side is not finite.
    fn interpolate(&self, solution: &Solution, x: f64) -> Vec<f64> {
        let m = solution.states;
        let nodes = solution.mesh.nodes();
        let i = solution.mesh.locate(x);
        let (ya, yb) = (
            &solution.values[i * m..(i + 1) * m],
            &solution.values[(i + 1) * m..(i + 2) * m],
        );
        let (mut fa, mut fb) = (vec![0.0; m], vec![0.0; m]);
        self.model.rhs(nodes[i], ya, &solution.params, &mut fa);
        self.model.rhs(nodes[i + 1], yb, &solution.params, &mut fb);
        if fa.iter().chain(&fb).any(|v| !v.is_finite()) {
            return solution.at(x);
        }
        let h = nodes[i + 1] - nodes[i];
        let t = ((x - nodes[i]) / h).clamp(0.0, 1.0);
        let (mut y, mut dy) = (vec![0.0; m], vec![0.0; m]);
        crate::discretise::hermite(ya, yb, &fa, &fb, h, t, &mut y, &mut dy);
        y
    }

    /// The unknown vector (nodal values, then the given active parameters).
    pub fn unknowns(&self, values: &[f64], active: &[usize]) -> Vec<f64> {
        let mut u = values.to_vec();
        u.extend(active.iter().map(|&i| self.values[i]));
        u
    }

    /// Solve by damped Newton from `guess`.
    ///
    /// # Errors
    /// [`SolveError::Setup`] for an inconsistent set-up, [`SolveError::Newton`]
    /// (with the report and last iterate) if Newton fails.
    pub fn solve(&self, guess: &Guess, options: &NewtonOptions) -> Result<Solution, SolveError> {
        self.check()?;
        options.validate()?;
        let values = self.nodal_values(guess)?;
        let u0 = self.unknowns(&values, &self.free);
        let system = self.discretised(&self.free);
        let mut solver = LinearSolver::new(options.linear_algebra);
        let report = newton::solve(&system, u0, options, &mut solver)?;
        let mut solution = self.solution_from(&report.last_iterate, &self.free);
        solution.newton_iterations = report.iterations;
        solution.newton_residual = report.residual_norms.last().copied().unwrap_or(f64::NAN);
        Ok(solution)
    }

    /// Build a [`Solution`] from an unknown vector `u` of the system with the given active parameters.
    /// (`newton_iterations` is 0 and `newton_residual` NaN until a solver fills them.)
    pub fn solution_from(&self, u: &[f64], active: &[usize]) -> Solution {
        let m = self.model.states();
        let nodes = self.mesh.nodes().len();
        let mut params = self.values.clone();
        for (s, &i) in active.iter().enumerate() {
            params[i] = u[nodes * m + s];
        }
        let values = u[..nodes * m].to_vec();
        let mut outputs = vec![0.0; self.model.outputs().len()];
        self.model.output(
            &values[..m],
            &values[(nodes - 1) * m..],
            &params,
            &[],
            &mut outputs,
        );
        Solution {
            mesh: self.mesh.clone(),
            states: m,
            values,
            parameter_names: self.names.clone(),
            params,
            output_names: self.model.outputs(),
            outputs,
            newton_iterations: 0,
            newton_residual: f64::NAN,
        }
    }

    /// Per-interval residual error estimate of a solution on its own mesh.
    pub fn residual_estimate(&self, solution: &Solution) -> Vec<f64> {
        residual_estimate(
            &self.model,
            &solution.mesh,
            &solution.values,
            &solution.params,
        )
    }

    /// Solve, then refine the mesh where the residual estimate exceeds
    /// `tolerance`, until it does nowhere (or `max_nodes` would be exceeded).
    /// Intervals are split in two, or three where the estimate is above
    /// `100 × tolerance` (scipy's rule). Returns the solution and its final
    /// maximal estimate; the mesh of `self` is updated.
    ///
    /// # Errors
    /// As [`BvpProblem::solve`].
    pub fn solve_adaptive(
        &mut self,
        guess: &Guess,
        options: &NewtonOptions,
        tolerance: f64,
        max_nodes: usize,
    ) -> Result<(Solution, f64), SolveError> {
        let mut solution = self.solve(guess, options)?;
        loop {
            let estimate = self.residual_estimate(&solution);
            let worst = estimate.iter().cloned().fold(0.0, f64::max);
            let pieces: Vec<usize> = estimate
                .iter()
                .map(|&e| {
                    if e > 100.0 * tolerance {
                        3
                    } else if e > tolerance {
                        2
                    } else {
                        1
                    }
                })
                .collect();
            let added: usize = pieces.iter().map(|p| p - 1).sum();
            if added == 0 || self.mesh.nodes().len() + added > max_nodes {
                return Ok((solution, worst));
            }
            self.mesh = self.mesh.split(&pieces);
            solution = self.solve(&Guess::Solution(&solution), options)?;
        }
    }
}

/// The discrete system of a [`BvpProblem`] for a given set of active parameters.
pub struct Discretised<'a, M: Model> {
    problem: &'a BvpProblem<M>,
    assembly: Assembly<'a, Augmented<M>>,
}

impl<M: Model> Discretised<'_, M> {
    /// Number of residual rows (interval rows and boundary rows).
    pub fn equations(&self) -> usize {
        let m = self.problem.model.states();
        self.problem.mesh.intervals() * m + self.problem.model.boundary_conditions()
    }

    /// Number of unknowns (nodal values and active parameters).
    pub fn columns(&self) -> usize {
        (self.problem.mesh.intervals() + 1) * self.problem.model.states()
            + self.assembly.active.len()
    }
}

impl<M: Model> NonlinearSystem for Discretised<'_, M> {
    fn unknowns(&self) -> usize {
        self.columns()
    }

    fn new_jacobian(&self) -> Jacobian {
        self.reshape_jacobian(Jacobian::default())
    }
    fn reshape_jacobian(&self, spare: Jacobian) -> Jacobian {
        spare.reshaped(
            self.problem.model.states(),
            self.problem.mesh.intervals(),
            self.assembly.active.len(),
            self.problem.model.boundary_conditions(),
        )
    }

    fn residual(&self, u: &[f64], r: &mut [f64]) {
        self.assembly.residual(u, r);
    }

    fn jacobian(&self, u: &[f64], jac: &mut Jacobian) {
        self.assembly.jacobian(u, jac);
    }

    fn jacobian_product(&self, u: &[f64], v: &[f64], out: &mut [f64]) {
        self.assembly.jacobian_product(u, v, out);
    }

    fn row_location(&self, row: usize) -> RowLocation {
        let m = self.problem.model.states();
        let n = self.problem.mesh.intervals();
        if row < n * m {
            RowLocation::Interval {
                interval: row / m,
                x: self.problem.mesh.nodes()[row / m],
                equation: row % m,
            }
        } else if row < self.equations() {
            RowLocation::Boundary { index: row - n * m }
        } else {
            RowLocation::Extra {
                index: row - self.equations(),
            }
        }
    }

    fn column_location(&self, column: usize) -> ColumnLocation {
        let m = self.problem.model.states();
        let nodes = self.problem.mesh.nodes();
        if column < nodes.len() * m {
            ColumnLocation::Node {
                node: column / m,
                x: nodes[column / m],
                state: column % m,
            }
        } else {
            let s = column - nodes.len() * m;
            let name = self
                .assembly
                .active
                .get(s)
                .map(|&i| self.problem.names[i].clone())
                .unwrap_or_default();
            ColumnLocation::Parameter { name }
        }
    }
}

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
