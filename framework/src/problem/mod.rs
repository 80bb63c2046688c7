//! [`BvpProblem`]: a model, a discretisation scheme and a mesh, with the
//! parameters split into fixed and free; its discrete system
//! ([`Discretised`]), its [`Solution`]s and adaptive mesh refinement
//! ([`BvpProblem::solve_adaptive`]).

mod adaptive;
mod cache;
mod parameters;
mod solution;
mod system;

pub use adaptive::{AdaptiveError, Refined};
pub use solution::Solution;
pub use system::Discretised;

pub(crate) use cache::SolverCache;

use crate::augmented::Augmented;
use crate::discretise::{gauss, Interpolant, Nodal, Scheme, GAUSS_POINTS};
use crate::error::{MeshError, SetupError, SolveError};
use crate::jacobian::with_rhs_derivatives;
use crate::jacobian::Assembly;
use crate::mesh::Mesh;
use crate::model::Model;
use crate::newton::{self, NewtonOptions};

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
    /// The linear solver kept between solves and continuation runs (see `cache`).
    pub(crate) solver: SolverCache,
    /// The Gauss scheme's stage slopes of the last solution: the start of
    /// its dense output and of the next system's stage solves, and where a
    /// converged system leaves its own (see `gauss::StageCache`); shared
    /// like `solver`.
    pub(crate) stages: gauss::StageCache,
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
    /// [`SetupError::Mesh`] if the mesh does not span the model's domain,
    /// and the errors of [`BvpProblem::on_mesh`].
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
        Self::on_mesh(model, scheme, mesh)
    }

    /// A problem posed on the mesh's interval, whatever the model's
    /// [`Model::domain`] suggests (the same equations on another interval
    /// need no wrapper model). A singular term sits at the mesh's first node.
    ///
    /// # Errors
    /// [`SetupError::OutOfRange`] for a Gauss scheme with a number of points
    /// outside [`GAUSS_POINTS`], [`SetupError::SingularTerm`] for a singular
    /// term that cannot be used.
    pub fn on_mesh(model: M, scheme: Scheme, mesh: Mesh) -> Result<Self, SetupError> {
        if let Scheme::Gauss { points } = scheme {
            if !(GAUSS_POINTS.0..=GAUSS_POINTS.1).contains(&points) {
                return Err(SetupError::OutOfRange {
                    name: "Gauss collocation points".to_string(),
                    value: points as f64,
                    range: format!("{} ..= {}", GAUSS_POINTS.0, GAUSS_POINTS.1),
                });
            }
        }
        let model = Augmented::new(model, mesh.domain())?;
        let params = model.parameters();
        Ok(Self {
            names: params.iter().map(|p| p.name.clone()).collect(),
            values: params.iter().map(|p| p.value).collect(),
            model,
            free: Vec::new(),
            scheme,
            mesh,
            solver: SolverCache::default(),
            stages: gauss::StageCache::default(),
        })
    }

    /// The model (with its integrals as states).
    pub fn model(&self) -> &Augmented<M> {
        &self.model
    }

    /// Check that boundary rows and unknowns balance: the model's boundary
    /// rows and one per prescribed output against its states and the free
    /// parameters (integrals add a state and a row each, which balance).
    ///
    /// # Errors
    /// [`SetupError::Count`].
    pub fn check(&self) -> Result<(), SetupError> {
        let inner = &self.model.inner;
        let (conditions, states) = (inner.boundary_conditions(), inner.states());
        let prescribed = self.model.prescribed.len();
        if conditions + prescribed != states + self.free.len() {
            return Err(SetupError::Count {
                conditions,
                states,
                free: self.free.len(),
                prescribed,
            });
        }
        Ok(())
    }

    /// The discrete system with the given active parameters (free ones and,
    /// for continuation, the continued one last). Its Gauss stages start
    /// from those of the problem's last solution (see `gauss::StageCache`).
    pub fn discretised<'a>(&'a self, active: &'a [usize]) -> Discretised<'a, M> {
        self.discretised_from(active, self.stages.snapshot())
    }

    /// [`BvpProblem::discretised`] with the Gauss stages starting from `stages`.
    fn discretised_from<'a>(
        &'a self,
        active: &'a [usize],
        stages: gauss::StageCache,
    ) -> Discretised<'a, M> {
        Discretised {
            problem: self,
            assembly: Assembly {
                model: &self.model,
                mesh: &self.mesh,
                scheme: self.scheme,
                params: &self.values,
                active,
                stages,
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
        let transfer = match guess {
            Guess::Solution(s) if s.states == m => {
                Some(Interpolant::hermite(&self.model, &s.nodal(), &s.params))
            }
            _ => None,
        };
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
                    if let Some(transfer) = &transfer {
                        let (mut y, mut dy) = (vec![0.0; m], vec![0.0; m]);
                        transfer.evaluate(&s.nodal(), x, &mut y, &mut dy);
                        values.extend(y);
                    }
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

    /// The scheme's interpolant of nodal `values` (see `discretise::dense`).
    fn interpolant(&self, values: &[f64], params: &[f64]) -> Interpolant {
        let nodal = Nodal {
            mesh: &self.mesh,
            values,
            states: self.model.states(),
        };
        match self.scheme {
            Scheme::Gauss { points } => {
                let slopes = with_rhs_derivatives(&self.model, params, (&[], &[]), |d| {
                    gauss::slopes(
                        &self.model,
                        (self.mesh.nodes(), points),
                        (values, params),
                        (&self.stages, d),
                    )
                });
                Interpolant::Collocation { points, slopes }
            }
            _ => Interpolant::hermite(&self.model, &nodal, params),
        }
    }

    /// The unknown vector (nodal values, then the given active parameters).
    pub fn unknowns(&self, values: &[f64], active: &[usize]) -> Vec<f64> {
        let mut u = values.to_vec();
        u.extend(active.iter().map(|&i| self.values[i]));
        u
    }

    /// Solve by damped Newton from `guess`. The linear solver, with its
    /// analysis of the Jacobian's layout, is kept for the next solve of this
    /// problem (or of a clone); a change of layout is re-analysed.
    ///
    /// # Errors
    /// [`SolveError::Setup`] for an inconsistent set-up, [`SolveError::Newton`]
    /// (with the report and last iterate) if Newton fails,
    /// [`SolveError::Irregular`] if the model declares a singular term and
    /// the solution violates `S y(a) = 0`.
    pub fn solve(&self, guess: &Guess, options: &NewtonOptions) -> Result<Solution, SolveError> {
        self.check()?;
        options.validate()?;
        let values = self.nodal_values(guess)?;
        let u0 = self.unknowns(&values, &self.free);
        // A guess function is no solution: its stages start from the
        // secant, not from an unrelated solution's.
        let system = match guess {
            Guess::Function(_) => self.discretised_from(&self.free, Default::default()),
            _ => self.discretised(&self.free),
        };
        let report = self.solver.with(options.linear_algebra, |solver| {
            newton::solve(&system, u0, options, solver)
        })?;
        system.keep_stages();
        let mut solution = self.solution_from(&report.last_iterate, &self.free);
        solution.newton_iterations = report.iterations;
        solution.newton_residual = report.residual_norms.last().copied().unwrap_or(f64::NAN);
        if let Some(term) = self.model.singular() {
            // Boundary rows that imply `S y(a) = 0` meet it to the residual
            // tolerance; an O(1) violation means they do not.
            let allowed = 1e3 * options.residual_tolerance;
            let violation = term.regularity_violation(&solution.values);
            if violation > allowed || violation.is_nan() {
                return Err(SolveError::Irregular { violation, allowed });
            }
        }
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
        let interpolant = self.interpolant(&values, &params);
        Solution {
            interpolant,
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
}
