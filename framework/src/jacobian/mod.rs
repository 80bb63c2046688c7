//! The block Jacobian of a discretised BVP and its assembly by forward-mode
//! dual numbers.
//!
//! The model is differentiated where the schemes evaluate it: at every node
//! (shared by its two intervals) and at every interval midpoint, by one
//! evaluation of `f` with a vector dual number seeded on the states `f`
//! reads ([`Model::read_states`]) and the `k` active parameters there; the
//! scheme's own formula then gives the local block by the chain rule
//! (`Scheme::interval_jacobian`). The boundary rows are seeded directly on
//! `y(a)`, `y(b)` and the parameters. Widths are rounded up to a few size
//! classes (2, 4, 6, 8, 10, 12, 16, 24, 32) to bound monomorphisation; wider
//! ones are done in several passes. The derivative with respect to a
//! continued parameter is just one more seeded direction, and a product
//! `J v` is one residual evaluated in `Dual64` along `v`.

use num_dual::{Dual64, DualSVec64};

use crate::discretise::gauss;
use crate::discretise::Scheme;
use crate::mesh::Mesh;
use crate::model::Model;
use crate::scalar::Scalar;

mod seeds;

use seeds::rhs_derivatives;
pub(crate) use seeds::with_rhs_derivatives;
use seeds::Units;

/// Fraction of a state's largest magnitude over the mesh below which its
/// values count as rounding in the residual test's row magnitudes (with the
/// default residual tolerance 1e-9, rows are then met to 1e-15 of it).
pub const ROUNDOFF_SCALE: f64 = 1e-6;

/// The Jacobian of a discretised BVP in block form (see [`crate::discretise`]).
#[derive(Clone, Debug, Default)]
pub struct Jacobian {
    /// States per node `m`.
    pub states: usize,
    /// Number of intervals `N`.
    pub intervals: usize,
    /// Active (free or continued) parameters `k`.
    pub params: usize,
    /// Boundary rows.
    pub boundary_rows: usize,
    /// `N` row-major blocks of `m × (2m + k)`: `[∂r_i/∂y_i, ∂r_i/∂y_{i+1}, ∂r_i/∂p]`.
    pub blocks: Vec<f64>,
    /// Row-major `boundary_rows × (2m + k)`: `[∂g/∂y_0, ∂g/∂y_N, ∂g/∂p]`.
    pub boundary: Vec<f64>,
    /// Number of dense extra rows.
    pub extra_rows: usize,
    /// Row-major `extra_rows × columns()`.
    pub extra: Vec<f64>,
}

impl Jacobian {
    /// A zero Jacobian with the given shape.
    pub fn zeros(states: usize, intervals: usize, params: usize, boundary_rows: usize) -> Self {
        Self::default().reshaped(states, intervals, params, boundary_rows)
    }

    /// `self` brought to the given shape, keeping its storage; entries are
    /// left as they were (the assembly overwrites them all) and the extra
    /// rows are dropped.
    pub fn reshaped(
        mut self,
        states: usize,
        intervals: usize,
        params: usize,
        boundary_rows: usize,
    ) -> Self {
        let w = 2 * states + params;
        self.states = states;
        self.intervals = intervals;
        self.params = params;
        self.boundary_rows = boundary_rows;
        self.blocks.resize(intervals * states * w, 0.0);
        self.boundary.resize(boundary_rows * w, 0.0);
        self.extra_rows = 0;
        self.extra.clear();
        self
    }

    /// Width `2m + k` of a local block.
    pub fn local_width(&self) -> usize {
        2 * self.states + self.params
    }

    /// Number of unknowns (columns).
    pub fn columns(&self) -> usize {
        (self.intervals + 1) * self.states + self.params
    }

    /// Number of rows.
    pub fn rows(&self) -> usize {
        self.intervals * self.states + self.boundary_rows + self.extra_rows
    }

    /// Set the dense extra rows (each of length `columns()`).
    pub fn set_extra_rows(&mut self, rows: &[&[f64]]) {
        self.extra_rows = rows.len();
        self.extra.clear();
        for r in rows {
            self.extra.extend_from_slice(r);
        }
    }

    /// Global column of local column `c` of interval `i`.
    pub fn interval_column(&self, i: usize, c: usize) -> usize {
        let m = self.states;
        if c < 2 * m {
            i * m + c
        } else {
            (self.intervals + 1) * m + (c - 2 * m)
        }
    }

    /// Global column of local column `c` of the boundary block.
    pub fn boundary_column(&self, c: usize) -> usize {
        let m = self.states;
        if c < m {
            c
        } else if c < 2 * m {
            self.intervals * m + (c - m)
        } else {
            (self.intervals + 1) * m + (c - 2 * m)
        }
    }

    /// Calls `visit(row, column, value)` for every stored entry.
    pub fn for_each(&self, mut visit: impl FnMut(usize, usize, f64)) {
        let (m, w) = (self.states, self.local_width());
        for i in 0..self.intervals {
            for r in 0..m {
                for c in 0..w {
                    visit(
                        i * m + r,
                        self.interval_column(i, c),
                        self.blocks[(i * m + r) * w + c],
                    );
                }
            }
        }
        let base = self.intervals * m;
        for r in 0..self.boundary_rows {
            for c in 0..w {
                visit(base + r, self.boundary_column(c), self.boundary[r * w + c]);
            }
        }
        let base = base + self.boundary_rows;
        let n = self.columns();
        for r in 0..self.extra_rows {
            for c in 0..n {
                visit(base + r, c, self.extra[r * n + c]);
            }
        }
    }

    /// `out = J v`.
    pub fn apply(&self, v: &[f64], out: &mut [f64]) {
        out.iter_mut().for_each(|o| *o = 0.0);
        self.for_each(|r, c, a| out[r] += a * v[c]);
    }

    /// Row magnitudes `Σ_j |J_rj| (|u_j| + floor_j)`: the size of the terms
    /// that cancel in each residual row, used to make the residual test
    /// scale-free. A nodal unknown's floor is `floor` plus
    /// [`ROUNDOFF_SCALE`] times its state's largest magnitude over the mesh:
    /// a row whose terms are all near zero where the state is large
    /// elsewhere (a symmetry condition `y'(0) = 0` of a state that reaches
    /// 10⁵ further out) is met when it is zero to that state's rounding,
    /// not to `floor` (which no iterate reaches).
    pub fn row_magnitudes(&self, u: &[f64], floor: f64) -> Vec<f64> {
        let (m, w, n) = (self.states, self.local_width(), self.intervals);
        let mut largest = vec![0.0_f64; m];
        for node in u[..(n + 1) * m].chunks_exact(m) {
            for (l, v) in largest.iter_mut().zip(node) {
                *l = l.max(v.abs());
            }
        }
        let nodal_floor: Vec<f64> = largest.iter().map(|l| floor + ROUNDOFF_SCALE * l).collect();
        let mut weight: Vec<f64> = Vec::with_capacity(u.len());
        for node in u[..(n + 1) * m].chunks_exact(m) {
            weight.extend(node.iter().zip(&nodal_floor).map(|(v, f)| v.abs() + f));
        }
        weight.extend(u[(n + 1) * m..].iter().map(|v| v.abs() + floor));
        let params = &weight[(n + 1) * m..];
        let dot = |row: &[f64], weights: &[f64]| -> f64 {
            row.iter().zip(weights).map(|(a, b)| a.abs() * b).sum()
        };
        let mut out = Vec::with_capacity(self.rows());
        for (i, block) in self.blocks.chunks_exact(m * w).enumerate() {
            let local = &weight[i * m..(i + 2) * m];
            out.extend(
                block
                    .chunks_exact(w)
                    .map(|row| dot(&row[..2 * m], local) + dot(&row[2 * m..], params)),
            );
        }
        let (at_a, at_b) = (&weight[..m], &weight[n * m..(n + 1) * m]);
        out.extend(self.boundary.chunks_exact(w).map(|row| {
            dot(&row[..m], at_a) + dot(&row[m..2 * m], at_b) + dot(&row[2 * m..], params)
        }));
        if self.extra_rows > 0 {
            out.extend(
                self.extra
                    .chunks_exact(self.columns())
                    .map(|row| dot(row, &weight)),
            );
        }
        out
    }
}

/// What the assembler needs to know about a discretised problem.
pub(crate) struct Assembly<'a, M> {
    pub model: &'a M,
    pub mesh: &'a Mesh,
    pub scheme: Scheme,
    pub params: &'a [f64],
    pub active: &'a [usize],
    /// The Gauss stage slopes of the last evaluation, the next one's start.
    pub stages: gauss::StageCache,
}

impl<M: Model> Assembly<'_, M> {
    /// Fill `jac` (already shaped) at the unknowns `u`.
    pub fn jacobian(&self, u: &[f64], jac: &mut Jacobian) {
        match self.model.read_states() + jac.params {
            0..=2 => self.assemble::<2>(u, jac),
            3..=4 => self.assemble::<4>(u, jac),
            5..=6 => self.assemble::<6>(u, jac),
            7..=8 => self.assemble::<8>(u, jac),
            9..=10 => self.assemble::<10>(u, jac),
            11..=12 => self.assemble::<12>(u, jac),
            13..=16 => self.assemble::<16>(u, jac),
            17..=24 => self.assemble::<24>(u, jac),
            _ => self.assemble::<32>(u, jac),
        }
    }

    fn assemble<const N: usize>(&self, u: &[f64], jac: &mut Jacobian) {
        let m = self.model.states();
        let k = self.active.len();
        let (w, wd) = (2 * m + k, m + k);
        let n = self.mesh.intervals();
        let x = self.mesh.nodes();
        let pbase = (n + 1) * m;
        let mut derivatives =
            rhs_derivatives::<M, N>(self.model, self.params, (self.active, &u[pbase..]));
        if let Scheme::Gauss { points } = self.scheme {
            let mut p = self.params.to_vec();
            for (&i, &v) in self.active.iter().zip(&u[pbase..]) {
                p[i] = v;
            }
            gauss::jacobian_blocks(
                (x, points),
                (m, self.active),
                (&u[..pbase], &p),
                (&self.stages, &mut derivatives),
                &mut jac.blocks,
            );
            self.boundary_jacobian::<N>(u, jac);
            return;
        }
        // Each node's f and derivatives serve the two intervals that share
        // it: the right end of one interval is kept as the left end of the
        // next (the box scheme reads neither, and they stay zero).
        let nodes = self.scheme.reads_nodes();
        let (mut fa, mut fb) = (vec![0.0; m], vec![0.0; m]);
        let (mut da, mut db) = (vec![0.0; m * wd], vec![0.0; m * wd]);
        if nodes {
            derivatives(x[0], &u[..m], &mut fa, &mut da);
        }
        let mut ym = vec![0.0; m];
        let mut fm = vec![0.0; m];
        let mut dm = vec![0.0; m * wd];
        for (i, block) in jac.blocks.chunks_exact_mut(m * w).enumerate() {
            let h = x[i + 1] - x[i];
            let (ya, yb) = (&u[i * m..(i + 1) * m], &u[(i + 1) * m..(i + 2) * m]);
            if nodes {
                derivatives(x[i + 1], yb, &mut fb, &mut db);
            }
            self.scheme.midpoint(h, ya, yb, &fa, &fb, &mut ym);
            derivatives(0.5 * (x[i] + x[i + 1]), &ym, &mut fm, &mut dm);
            self.scheme.interval_jacobian(h, &da, &db, &dm, m, k, block);
            std::mem::swap(&mut fa, &mut fb);
            std::mem::swap(&mut da, &mut db);
        }
        self.boundary_jacobian::<N>(u, jac);
    }

    /// The boundary rows, seeding `y_0`, `y_N` and the active parameters.
    fn boundary_jacobian<const N: usize>(&self, u: &[f64], jac: &mut Jacobian) {
        let m = self.model.states();
        let w = 2 * m + self.active.len();
        let n = self.mesh.intervals();
        let zero = DualSVec64::<N>::from(0.0);
        let mut p: Vec<DualSVec64<N>> = self.params.iter().map(|&v| v.into()).collect();
        let (mut ya, mut yb) = (vec![zero; m], vec![zero; m]);
        let nb = jac.boundary_rows;
        let mut out = vec![zero; nb];
        let pbase = (n + 1) * m;
        let units = Units::<N>::new();
        for lo in (0..w).step_by(N) {
            for j in 0..m {
                units.seed(&mut ya[j], u[j], j, lo);
                units.seed(&mut yb[j], u[n * m + j], m + j, lo);
            }
            for (s, &idx) in self.active.iter().enumerate() {
                units.seed(&mut p[idx], u[pbase + s], 2 * m + s, lo);
            }
            self.model.boundary(&ya, &yb, &p, &mut out);
            for r in 0..nb {
                extract(&out[r], lo, w, &mut jac.boundary[r * w..(r + 1) * w]);
            }
        }
    }

    /// `J(u) v` without forming `J`: one evaluation of the residual in dual
    /// numbers along `v` (about three residuals' cost).
    pub fn jacobian_product(&self, u: &[f64], v: &[f64], out: &mut [f64]) {
        let along: Vec<Dual64> = u.iter().zip(v).map(|(&a, &b)| Dual64::new(a, b)).collect();
        let mut r = vec![Dual64::from(0.0); out.len()];
        self.residual(&along, &mut r);
        out.iter_mut().zip(&r).for_each(|(o, d)| *o = d.eps);
    }

    /// The residual at `u` (interval rows, then boundary rows), in any scalar type.
    pub fn residual<D: Scalar>(&self, u: &[D], r: &mut [D]) {
        let m = self.model.states();
        let n = self.mesh.intervals();
        let x = self.mesh.nodes();
        let base = (n + 1) * m;
        let mut p: Vec<D> = self.params.iter().map(|&v| D::from(v)).collect();
        for (s, &idx) in self.active.iter().enumerate() {
            p[idx] = u[base + s];
        }
        self.scheme.interval_residuals(
            self.model,
            x,
            &u[..base],
            &p,
            &self.stages,
            &mut r[..n * m],
        );
        let nb = self.model.boundary_conditions();
        self.model.boundary(
            &u[..m],
            &u[n * m..(n + 1) * m],
            &p,
            &mut r[n * m..n * m + nb],
        );
    }
}

#[inline]
fn extract<const N: usize>(d: &DualSVec64<N>, lo: usize, w: usize, row: &mut [f64]) {
    let hi = (lo + N).min(w);
    match &d.eps.0 {
        Some(v) => row[lo..hi].copy_from_slice(&v.as_slice()[..hi - lo]),
        None => row[lo..hi].iter_mut().for_each(|e| *e = 0.0),
    }
}
