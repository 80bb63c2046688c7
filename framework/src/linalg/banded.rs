//! Banded LU with partial pivoting (LAPACK `dgbtf2`), the structured fast
//! path for discretised BVPs with separated boundary conditions and no free
//! parameters.
//!
//! Rows are ordered `[boundary rows at a; interval rows; boundary rows at b]`,
//! which makes the matrix banded with `kl = n_a + m − 1` sub- and
//! `ku = max(2m − 1 − n_a, m − 1)` super-diagonals. Partial pivoting within
//! the band keeps the factorisation safe at the cost of `kl` extra
//! super-diagonals of fill, as in LAPACK.

use crate::jacobian::Jacobian;

/// A banded matrix factorised in place, with the row order it was built in.
#[derive(Clone, Debug, Default)]
pub struct BandedLu {
    n: usize,
    kl: usize,
    ku: usize,
    ldab: usize,
    ab: Vec<f64>,
    pivots: Vec<usize>,
    /// `row_order[band_row] = jacobian_row`.
    row_order: Vec<usize>,
}

impl BandedLu {
    /// Copy `jac` into band storage, or `None` if it has free parameters,
    /// extra rows or boundary rows that couple both ends.
    pub fn assemble(&mut self, jac: &Jacobian) -> Option<()> {
        if jac.params != 0 || jac.extra_rows != 0 || jac.boundary_rows != jac.states {
            return None;
        }
        let (m, n_int, w) = (jac.states, jac.intervals, jac.local_width());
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
        let na = at_a.len();
        let n = jac.columns();
        self.n = n;
        self.kl = na + m - 1;
        self.ku = (2 * m - 1 - na).max(m - 1);
        self.ldab = 2 * self.kl + self.ku + 1;
        self.ab.clear();
        self.ab.resize(self.ldab * n, 0.0);
        self.row_order.clear();
        let bc_base = n_int * m;
        for (band_row, &r) in at_a.iter().enumerate() {
            self.row_order.push(bc_base + r);
            for c in 0..m {
                self.set(band_row, c, jac.boundary[r * w + c]);
            }
        }
        for i in 0..n_int {
            for r in 0..m {
                let band_row = na + i * m + r;
                self.row_order.push(i * m + r);
                for c in 0..2 * m {
                    self.set(band_row, i * m + c, jac.blocks[(i * m + r) * w + c]);
                }
            }
        }
        for (pos, &r) in at_b.iter().enumerate() {
            let band_row = na + n_int * m + pos;
            self.row_order.push(bc_base + r);
            for c in 0..m {
                self.set(band_row, n_int * m + c, jac.boundary[r * w + m + c]);
            }
        }
        Some(())
    }

    #[inline]
    fn index(&self, i: usize, j: usize) -> usize {
        j * self.ldab + self.kl + self.ku + i - j
    }

    #[inline]
    fn set(&mut self, i: usize, j: usize, v: f64) {
        let k = self.index(i, j);
        self.ab[k] = v;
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
                return Err(j);
            }
            ju = ju.max((j + ku + p).min(n - 1));
            if p != 0 {
                for c in j..=ju {
                    let (a, b) = (self.index(j, c), self.index(j + p, c));
                    self.ab.swap(a, b);
                }
            }
            let pivot = self.ab[self.index(j, j)];
            for r in 1..=km {
                let k = self.index(j + r, j);
                self.ab[k] /= pivot;
            }
            for c in j + 1..=ju {
                let top = self.ab[self.index(j, c)];
                if top != 0.0 {
                    for r in 1..=km {
                        let l = self.ab[self.index(j + r, j)];
                        let k = self.index(j + r, c);
                        self.ab[k] -= l * top;
                    }
                }
            }
        }
        Ok(())
    }

    /// Solve `J x = b` in place (`b` in the Jacobian's row order).
    pub fn solve(&self, b: &mut [f64]) {
        let (n, kl) = (self.n, self.kl);
        let mut x: Vec<f64> = self.row_order.iter().map(|&r| b[r]).collect();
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
        b.copy_from_slice(&x);
    }
}
