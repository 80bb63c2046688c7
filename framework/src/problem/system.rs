//! [`Discretised`]: the discrete system of a [`BvpProblem`], the
//! [`NonlinearSystem`] that Newton solves.

use super::BvpProblem;
use crate::augmented::Augmented;
use crate::error::{ColumnLocation, NonFiniteResidual, RowLocation};
use crate::jacobian::{Assembly, Jacobian};
use crate::model::Model;
use crate::newton::NonlinearSystem;

/// The discrete system of a [`BvpProblem`] for a given set of active parameters.
pub struct Discretised<'a, M: Model> {
    pub(super) problem: &'a BvpProblem<M>,
    pub(super) assembly: Assembly<'a, Augmented<M>>,
}

impl<M: Model> Discretised<'_, M> {
    /// Hand the stage slopes of the last evaluation (the Gauss scheme's;
    /// nothing for the others) to the problem's dense output: called once
    /// the system's iterate has converged, whose solution is built next.
    pub(crate) fn keep_stages(&self) {
        self.problem.stages.adopt(&self.assembly.stages);
    }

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

    /// The first point of `interval`, in the order the scheme evaluates
    /// them (the two nodes for collocation, then the midpoint state), at
    /// which the right-hand side at the unknowns `u` is not finite, with
    /// its first non-finite component; `None` if it is finite at all of them.
    fn non_finite_point(&self, u: &[f64], interval: usize) -> Option<(f64, usize)> {
        let model = &self.problem.model;
        let m = model.states();
        let x = self.problem.mesh.nodes();
        let mut p = self.problem.values.clone();
        for (s, &i) in self.assembly.active.iter().enumerate() {
            p[i] = u[x.len() * m + s];
        }
        let (ya, yb) = (
            &u[interval * m..(interval + 1) * m],
            &u[(interval + 1) * m..(interval + 2) * m],
        );
        let (xa, xb) = (x[interval], x[interval + 1]);
        let (mut fa, mut fb, mut fm, mut ym) =
            (vec![0.0; m], vec![0.0; m], vec![0.0; m], vec![0.0; m]);
        model.rhs(xa, ya, &p, &mut fa);
        model.rhs(xb, yb, &p, &mut fb);
        let scheme = self.assembly.scheme;
        scheme.midpoint(xb - xa, ya, yb, &fa, &fb, &mut ym);
        let xm = 0.5 * (xa + xb);
        model.rhs(xm, &ym, &p, &mut fm);
        let points = if scheme.reads_nodes() {
            vec![(xa, &fa), (xb, &fb), (xm, &fm)]
        } else {
            vec![(xm, &fm)]
        };
        for (at, f) in points {
            if let Some(j) = f.iter().position(|v| !v.is_finite()) {
                return Some((at, j));
            }
        }
        None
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

    fn non_finite_residual(&self, u: &[f64], r: &[f64]) -> NonFiniteResidual {
        let first = r.iter().position(|v| !v.is_finite()).unwrap_or(0);
        let m = self.problem.model.states();
        let located = match self.row_location(first) {
            RowLocation::Interval { interval, .. } => self
                .non_finite_point(u, interval)
                .map(|(x, j)| (interval * m + j, x)),
            _ => None,
        };
        let row = located.map_or(first, |(row, _)| row);
        let location = self.row_location(row);
        let state = match location {
            RowLocation::Interval { equation, .. } => {
                self.problem.model.state_names().get(equation).cloned()
            }
            _ => None,
        };
        NonFiniteResidual {
            row: location,
            value: r[row],
            state,
            x: located.map(|(_, x)| x),
        }
    }

    fn step_scales(&self, u: &[f64], scales: &mut Vec<f64>) {
        let m = self.problem.model.states();
        let nodal = self.problem.mesh.nodes().len() * m;
        let mut largest = vec![0.0_f64; m];
        for node in u[..nodal].chunks_exact(m) {
            largest
                .iter_mut()
                .zip(node)
                .for_each(|(l, x)| *l = l.max(x.abs()));
        }
        scales.clear();
        scales.extend(largest.iter().cycle().take(nodal));
        scales.extend(u[nodal..].iter().map(|x| x.abs()));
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
