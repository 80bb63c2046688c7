//! Fold location by Newton on the Moore–Spence extended system, built as a
//! [`Model`] so that the same discretisation, Jacobian seeding and Newton
//! solve it.
//!
//! For `F(u, λ) = 0` the extended system is
//!
//! ```text
//! F(u, λ) = 0,   F_u(u, λ) φ = 0,   ⟨φ, φ⟩ = 1,
//! ```
//!
//! posed at the level of the BVP: states `(y, φ, ψ)` with `φ' = f_y φ + f_p φ_p`
//! (the variational equation, obtained by evaluating the model once with a
//! nested dual number), linearised boundary rows, and `ψ' = φ·φ`,
//! `ψ(a) = 0`, `ψ(b) + |φ_p|² = 1`. Collocation and the box scheme commute
//! with linearisation, so the discrete solution is exactly the fold of the
//! discretised problem. Applied to a fold curve it locates cusps.

use crate::error::{SetupError, SolveError};
use crate::model::Model;
use crate::newton::NewtonOptions;
use crate::problem::{BvpProblem, Guess, Solution};

mod derivatives;
mod model;

pub use model::FoldModel;

/// A located fold.
#[derive(Clone, Debug)]
pub struct LocatedFold {
    /// The solution of the original problem at the fold (the fold parameter set).
    pub solution: Solution,
    /// Value of the fold parameter.
    pub parameter: f64,
    /// Newton iterations on the extended system.
    pub iterations: usize,
    /// Final scaled residual.
    pub residual: f64,
    /// The solution of the extended system (states, null vector, normalisation).
    pub extended: Solution,
}

/// The extended problem of `problem` for a fold in the parameter named
/// `parameter`: the free parameters of `problem`, `parameter` and one
/// null-vector component per free parameter (named `phi:<name>`) are its
/// unknowns, all at the values of `problem` (the components at 0).
///
/// # Errors
/// [`SetupError::UnknownParameter`] if `problem` has no parameter `parameter`.
pub fn extended_problem<M: Model + Clone>(
    problem: &BvpProblem<M>,
    parameter: &str,
) -> Result<BvpProblem<FoldModel<M>>, SetupError> {
    let lambda = problem.index(parameter)?;
    let free = problem.free_parameters().to_vec();
    let fold = FoldModel::new(problem.model().clone(), free.clone());
    let mut extended = BvpProblem::new(fold, problem.scheme, problem.mesh.clone())?;
    let names = problem.parameter_names().to_vec();
    let n_inner = names.len();
    extended.set_values(
        &problem
            .parameter_values()
            .iter()
            .copied()
            .chain(std::iter::repeat_n(0.0, free.len()))
            .collect::<Vec<_>>(),
    );
    for &i in &free {
        extended.free(&names[i])?;
    }
    extended.free(&names[lambda])?;
    for s in 0..free.len() {
        let name = extended.parameter_names()[n_inner + s].clone();
        extended.free(&name)?;
    }
    Ok(extended)
}

/// Nodal values of the extended system from the original nodal values and a
/// null-vector guess, normalised so that `∫φ·φ + |φ_p|² = 1`; returns the
/// values and the normalised `φ_p`.
pub fn extended_guess(
    mesh_nodes: &[f64],
    m: usize,
    values: &[f64],
    phi: &[f64],
    phi_p: &[f64],
) -> (Vec<f64>, Vec<f64>) {
    let nodes = mesh_nodes.len();
    let sq = |i: usize| -> f64 { phi[i * m..(i + 1) * m].iter().map(|v| v * v).sum() };
    let mut cumulative = vec![0.0; nodes];
    for i in 1..nodes {
        cumulative[i] =
            cumulative[i - 1] + 0.5 * (sq(i - 1) + sq(i)) * (mesh_nodes[i] - mesh_nodes[i - 1]);
    }
    let norm2 = cumulative[nodes - 1] + phi_p.iter().map(|v| v * v).sum::<f64>();
    let scale = 1.0 / norm2.sqrt().max(f64::MIN_POSITIVE);
    let mut out = Vec::with_capacity(nodes * (2 * m + 1));
    for i in 0..nodes {
        out.extend_from_slice(&values[i * m..(i + 1) * m]);
        out.extend(phi[i * m..(i + 1) * m].iter().map(|v| v * scale));
        out.push(cumulative[i] * scale * scale);
    }
    (out, phi_p.iter().map(|v| v * scale).collect())
}

/// Locate a fold of `problem` in the parameter named `parameter` by Newton
/// on the extended system, from a nearby point `u` of the branch (nodal
/// values, free parameters, then `parameter`, as in the continuation's
/// unknown vector) and the tangent `tangent` there (same layout; its last
/// component is ignored). `options` are those of the location (see
/// [`ContinuationOptions::location`](super::ContinuationOptions::location)).
///
/// # Errors
/// [`SolveError`] for an unknown name or if the extended Newton fails.
pub fn locate_fold<M: Model + Clone>(
    problem: &BvpProblem<M>,
    parameter: &str,
    u: &[f64],
    tangent: &[f64],
    options: &NewtonOptions,
) -> Result<LocatedFold, SolveError> {
    let m = problem.model().states();
    let nodes = problem.mesh.nodes();
    let n_nodal = nodes.len() * m;
    let k = problem.free_parameters().len();
    let lambda = problem.index(parameter)?;
    let mut extended = extended_problem(problem, parameter)?;
    let n_inner = problem.parameter_names().len();
    let (values, phi_p) = extended_guess(
        nodes,
        m,
        &u[..n_nodal],
        &tangent[..n_nodal],
        &tangent[n_nodal..n_nodal + k],
    );
    let names = extended.parameter_names().to_vec();
    for (s, &i) in problem.free_parameters().iter().enumerate() {
        extended.set(&names[i], u[n_nodal + s])?;
        extended.set(&names[n_inner + s], phi_p[s])?;
    }
    extended.set(&names[lambda], u[n_nodal + k])?;
    let solution = extended.solve(&Guess::Values(&values), options)?;
    Ok(from_extended(problem, lambda, solution))
}

/// Re-solve a fold in the parameter named `parameter`, located on another
/// mesh or at nearby parameters, on the mesh of `problem` (e.g. a refined
/// mesh), starting from the extended solution of `located` interpolated
/// onto it: the second mesh of a two-mesh error estimate.
///
/// # Errors
/// [`SolveError`] for an unknown name or if the extended Newton fails.
pub fn relocate<M: Model + Clone>(
    problem: &BvpProblem<M>,
    parameter: &str,
    located: &LocatedFold,
    options: &NewtonOptions,
) -> Result<LocatedFold, SolveError> {
    let lambda = problem.index(parameter)?;
    let mut extended = extended_problem(problem, parameter)?;
    extended.set_values(&located.extended.params);
    let solution = extended.solve(&Guess::Solution(&located.extended), options)?;
    Ok(from_extended(problem, lambda, solution))
}

/// The located fold of `problem` in its parameter `lambda` from a
/// solution of its extended problem (on any mesh).
pub(crate) fn from_extended<M: Model + Clone>(
    problem: &BvpProblem<M>,
    lambda: usize,
    solution: Solution,
) -> LocatedFold {
    let mut problem = problem.clone();
    problem.mesh = solution.mesh.clone();
    let n_inner = problem.parameter_values().len();
    problem.set_values(&solution.params[..n_inner]);
    let m = problem.model().states();
    let nodes = problem.mesh.nodes().len();
    let mut inner_u: Vec<f64> = (0..nodes)
        .flat_map(|i| solution.values[i * (2 * m + 1)..i * (2 * m + 1) + m].to_vec())
        .collect();
    let mut active = problem.free_parameters().to_vec();
    active.push(lambda);
    inner_u.extend(active.iter().map(|&i| solution.params[i]));
    let mut inner = problem.solution_from(&inner_u, &active);
    inner.newton_iterations = solution.newton_iterations;
    inner.newton_residual = solution.newton_residual;
    LocatedFold {
        parameter: solution.params[lambda],
        iterations: solution.newton_iterations,
        residual: solution.newton_residual,
        solution: inner,
        extended: solution,
    }
}

/// Re-locate an output extremum found on a branch of `problem` (continued
/// in `parameter`) on the mesh `mesh`, e.g. the halved mesh of a two-mesh
/// error estimate: the problem with `output` prescribed and `parameter`
/// freed is the one whose fold the extremum is.
///
/// # Errors
/// [`SolveError`] for an unknown name or a failed extended Newton.
pub fn relocate_extremum<M: Model + Clone>(
    problem: &BvpProblem<M>,
    output: &str,
    parameter: &str,
    located: &LocatedFold,
    mesh: crate::mesh::Mesh,
    options: &NewtonOptions,
) -> Result<LocatedFold, SolveError> {
    let mut prescribed = problem.clone();
    prescribed.mesh = mesh;
    let n = prescribed.parameter_values().len();
    prescribed.set_values(&located.solution.params[..n]);
    let value = located.solution.output(output).unwrap_or(f64::NAN);
    prescribed.prescribe(output, value)?;
    prescribed.free(parameter)?;
    relocate(&prescribed, output, located, options)
}
