//! Banded LU with partial pivoting (LAPACK `dgbtf2`), the structured fast
//! path for discretised BVPs with separated boundary conditions, including
//! bordered ones (free parameters, the arclength row).
//!
//! The block Jacobian is embedded, exactly, in a larger banded system whose
//! unknowns per node are `[y_i (m), p_i (k), s_i (e)]`:
//!
//! * each interval row uses its own copy `p_i` of the parameters, and
//!   `p_{i+1} − p_i = 0` ties the copies together (the Ascher–Russell trick
//!   of parameters as constant states);
//! * each dense extra row `c·x = g` becomes the running sum
//!   `s_0 = c_0·y_0`, `s_{i+1} − s_i = c_{i+1}·y_{i+1}` (+ the parameter
//!   part at the last node), `s_N = g`;
//! * boundary rows at `a` use `p_0`, those at `b` use `p_N`.
//!
//! Rows are ordered node by node, which makes the system banded with width
//! about `4(m + k + e)`; it is nonsingular exactly when the original is, and
//! partial pivoting within the band keeps the factorisation safe, as in
//! LAPACK. Boundary rows coupling both ends fall back to sparse LU.

use crate::jacobian::Jacobian;

/// A banded matrix factorised in place, and how it embeds the Jacobian.
#[derive(Clone, Debug, Default)]
pub struct BandedLu {
    n: usize,
    kl: usize,
    ku: usize,
    ldab: usize,
    ab: Vec<f64>,
    pivots: Vec<usize>,
    layout: Embedding,
}

/// Where the rows and unknowns of the Jacobian sit in the banded system.
#[derive(Clone, Debug, Default)]
struct Embedding {
    /// Unknowns per node `M = m + k + e`.
    per_node: usize,
    states: usize,
    params: usize,
    intervals: usize,
    /// `rhs_row[band_row] = Some(jacobian_row)`, or `None` for a zero right-hand side.
    rhs_row: Vec<Option<usize>>,
}

impl Embedding {
    /// Original column of banded column `c`, for error messages.
    fn original_column(&self, c: usize) -> usize {
        let (node, v) = (c / self.per_node, c % self.per_node);
        if v < self.states {
            node * self.states + v
        } else {
            (self.intervals + 1) * self.states
                + (v - self.states).min(self.params.saturating_sub(1))
        }
    }
}

impl BandedLu {
    /// Embed `jac` in band storage, or `None` if a boundary row couples both ends.
    pub fn assemble(&mut self, jac: &Jacobian) -> Option<()> {
        let (m, k, e, n_int, w) = (
            jac.states,
            jac.params,
            jac.extra_rows,
            jac.intervals,
            jac.local_width(),
        );
        let big_m = m + k + e;
        let touches = |r: usize, range: std::ops::Range<usize>| {
            jac.boundary[r * w..(r + 1) * w][range]
                .iter()
                .any(|&v| v != 0.0)
        };
        let (mut at_a, mut at_b) = (Vec::new(), Vec::new());
        for r in 0..jac.boundary_rows {
            match (touches(r, 0..m), touches(r, m..2 * m)) {
                (true, true) => return None,
                (_, false) => at_a.push(r),
                (false, true) => at_b.push(r),
            }
        }
        let cols = jac.columns();
        let n = (n_int + 1) * big_m;
        let mut entries: Vec<(usize, usize, f64)> = Vec::with_capacity(jac.blocks.len() * 2);
        let mut rhs_row: Vec<Option<usize>> = Vec::with_capacity(n);
        let bc_base = n_int * m;
        let extra_base = bc_base + jac.boundary_rows;
        let push_boundary = |rows: &[usize],
                             node: usize,
                             offset: usize,
                             entries: &mut Vec<(usize, usize, f64)>,
                             rhs_row: &mut Vec<Option<usize>>| {
            for &r in rows {
                let row = rhs_row.len();
                rhs_row.push(Some(bc_base + r));
                for c in 0..m {
                    entries.push((row, node * big_m + c, jac.boundary[r * w + offset + c]));
                }
                for l in 0..k {
                    entries.push((row, node * big_m + m + l, jac.boundary[r * w + 2 * m + l]));
                }
            }
        };
        push_boundary(&at_a, 0, 0, &mut entries, &mut rhs_row);
        for x in 0..e {
            let row = rhs_row.len();
            rhs_row.push(None);
            entries.push((row, m + k + x, 1.0));
            for c in 0..m {
                entries.push((row, c, -jac.extra[x * cols + c]));
            }
        }
        for i in 0..n_int {
            for r in 0..m {
                let row = rhs_row.len();
                rhs_row.push(Some(i * m + r));
                let block = &jac.blocks[(i * m + r) * w..(i * m + r + 1) * w];
                for c in 0..2 * m {
                    entries.push((row, (i + c / m) * big_m + c % m, block[c]));
                }
                for l in 0..k {
                    entries.push((row, i * big_m + m + l, block[2 * m + l]));
                }
            }
            for l in 0..k {
                let row = rhs_row.len();
                rhs_row.push(None);
                entries.push((row, (i + 1) * big_m + m + l, 1.0));
                entries.push((row, i * big_m + m + l, -1.0));
            }
            for x in 0..e {
                let row = rhs_row.len();
                rhs_row.push(None);
                let s = m + k + x;
                entries.push((row, (i + 1) * big_m + s, 1.0));
                entries.push((row, i * big_m + s, -1.0));
                for c in 0..m {
                    entries.push((
                        row,
                        (i + 1) * big_m + c,
                        -jac.extra[x * cols + (i + 1) * m + c],
                    ));
                }
                if i + 1 == n_int {
                    for l in 0..k {
                        entries.push((
                            row,
                            n_int * big_m + m + l,
                            -jac.extra[x * cols + (n_int + 1) * m + l],
                        ));
                    }
                }
            }
        }
        push_boundary(&at_b, n_int, m, &mut entries, &mut rhs_row);
        for x in 0..e {
            let row = rhs_row.len();
            rhs_row.push(Some(extra_base + x));
            entries.push((row, n_int * big_m + m + k + x, 1.0));
        }
        if rhs_row.len() != n {
            return None;
        }
        let (mut kl, mut ku) = (0usize, 0usize);
        for &(r, c, _) in &entries {
            if r > c {
                kl = kl.max(r - c);
            } else {
                ku = ku.max(c - r);
            }
        }
        self.n = n;
        self.kl = kl;
        self.ku = ku;
        self.ldab = 2 * kl + ku + 1;
        self.ab.clear();
        self.ab.resize(self.ldab * n, 0.0);
        for (r, c, v) in entries {
            let i = self.index(r, c);
            self.ab[i] += v;
        }
        self.layout = Embedding {
            per_node: big_m,
            states: m,
            params: k,
            intervals: n_int,
            rhs_row,
        };
        Some(())
    }

    #[inline]
    fn index(&self, i: usize, j: usize) -> usize {
        j * self.ldab + self.kl + self.ku + i - j
    }

    /// Factorise in place.
    ///
    /// # Errors
    /// The column whose pivot is zero (or not finite).
    pub fn factor(&mut self) -> Result<(), usize> {
        let (n, kl, ku) = (self.n, self.kl, self.ku);
        self.pivots.clear();
        self.pivots.resize(n, 0);
        let mut ju = 0usize;
        for j in 0..n {
            let km = kl.min(n - 1 - j);
            let mut p = 0;
            let mut best = self.ab[self.index(j, j)].abs();
            for r in 1..=km {
                let v = self.ab[self.index(j + r, j)].abs();
                if v > best {
                    best = v;
                    p = r;
                }
            }
            self.pivots[j] = j + p;
            if best == 0.0 || !best.is_finite() {
                return Err(self.layout.original_column(j));
            }
            ju = ju.max((j + ku + p).min(n - 1));
            if p != 0 {
                for c in j..=ju {
                    let (a, b) = (self.index(j, c), self.index(j + p, c));
                    self.ab.swap(a, b);
                }
            }
            // Column j below the diagonal is contiguous in band storage, and so
            // is the part of every later column that the update touches.
            let diag = self.index(j, j);
            let pivot = self.ab[diag];
            let mut multipliers = [0.0; 64];
            let use_stack = km <= multipliers.len();
            for r in 1..=km {
                self.ab[diag + r] /= pivot;
                if use_stack {
                    multipliers[r - 1] = self.ab[diag + r];
                }
            }
            for c in j + 1..=ju {
                let top_index = self.index(j, c);
                let top = self.ab[top_index];
                if top == 0.0 {
                    continue;
                }
                if use_stack {
                    let target = &mut self.ab[top_index + 1..top_index + 1 + km];
                    for (t, l) in target.iter_mut().zip(&multipliers[..km]) {
                        *t -= l * top;
                    }
                } else {
                    for r in 1..=km {
                        let l = self.ab[diag + r];
                        self.ab[top_index + r] -= l * top;
                    }
                }
            }
        }
        Ok(())
    }

    /// Solve `J x = b` in place (`b` and `x` in the Jacobian's order).
    pub fn solve(&self, b: &mut [f64]) {
        let (n, kl) = (self.n, self.kl);
        let mut x: Vec<f64> = self
            .layout
            .rhs_row
            .iter()
            .map(|r| r.map_or(0.0, |r| b[r]))
            .collect();
        for j in 0..n {
            let p = self.pivots[j];
            if p != j {
                x.swap(j, p);
            }
            let xj = x[j];
            for r in 1..=kl.min(n - 1 - j) {
                x[j + r] -= self.ab[self.index(j + r, j)] * xj;
            }
        }
        let reach = self.kl + self.ku;
        for j in (0..n).rev() {
            x[j] /= self.ab[self.index(j, j)];
            let xj = x[j];
            for i in j.saturating_sub(reach)..j {
                x[i] -= self.ab[self.index(i, j)] * xj;
            }
        }
        let Embedding {
            per_node,
            states,
            params,
            intervals,
            ..
        } = self.layout;
        for node in 0..=intervals {
            b[node * states..(node + 1) * states]
                .copy_from_slice(&x[node * per_node..node * per_node + states]);
        }
        let p0 = (intervals + 1) * states;
        b[p0..p0 + params].copy_from_slice(&x[states..states + params]);
    }
}
