//! The factored stage matrix of one interval, with the states nothing reads
//! eliminated.
//!
//! The stage matrix `M = I − h [a_jl F_j]` (`s m × s m`, stage-major) has a
//! zero column block wherever a state's column of `∂f/∂y` vanishes at every
//! stage: accumulators such as running integrals, which feed nothing.
//! Ordered with the read unknowns first, `M` is block lower triangular,
//!
//! ```text
//! M = [ M_RR  0 ]      M⁻¹ b:  x_R = M_RR⁻¹ b_R,
//!     [ M_UR  I ]              x_U = b_U − M_UR x_R,
//! ```
//!
//! so only `M_RR` (`s r × s r` for `r` read states) is factored: a third of
//! the work for one accumulator among three states. The split is taken from
//! the entries of the matrix at hand, so it is exact for that matrix
//! whether or not the zeros are structural.

use super::local_lu::LocalLu;
use super::stages::Interval;
use crate::scalar::Scalar;

/// The factors of one interval's stage matrix (see the module docs).
#[derive(Clone, Debug, Default)]
pub(crate) struct StageLu {
    /// Stage-major indices (into `s m`) of the unknowns of read states.
    read: Vec<usize>,
    /// The indices of the others.
    unread: Vec<usize>,
    /// The factors of `M_RR`.
    lu: LocalLu,
    /// `M_UR`, row-major `unread × read`.
    coupling: Vec<f64>,
}

impl StageLu {
    /// Factor `I − h [a_jl F_j]` for `interval` from `derivatives`, the rows
    /// `[∂f/∂y | ∂f/∂p]` (width `w`) of each stage's `m` states.
    ///
    /// # Errors
    /// `Err(())` if `M_RR` is singular or not finite.
    pub fn factor(
        &mut self,
        interval: Interval,
        m: usize,
        derivatives: &[f64],
        w: usize,
    ) -> Result<(), ()> {
        let tableau = interval.tableau;
        let s = tableau.points();
        let n = s * m;
        let column_zero = |q: usize| (0..s * m).all(|row| derivatives[row * w + q] == 0.0);
        let read_state: Vec<bool> = (0..m).map(|q| !column_zero(q)).collect();
        self.read.clear();
        self.unread.clear();
        for i in 0..n {
            match read_state[i % m] {
                true => self.read.push(i),
                false => self.unread.push(i),
            }
        }
        let read_states: Vec<usize> = (0..m).filter(|&q| read_state[q]).collect();
        let (r, nr) = (read_states.len(), self.read.len());
        if r == 0 {
            // Nothing is read: M is the identity.
            self.coupling.clear();
            return Ok(());
        }
        // Row (j, q) of M over the read columns (l, r), in `read` order.
        let row_of = |j: usize, q: usize, out: &mut [f64]| {
            let fy = &derivatives[(j * m + q) * w..(j * m + q) * w + m];
            for (l, block) in out.chunks_exact_mut(r).enumerate() {
                let a = interval.h * tableau.a[j * s + l];
                if r == m {
                    block.iter_mut().zip(fy).for_each(|(e, &d)| *e = -a * d);
                } else {
                    block
                        .iter_mut()
                        .zip(&read_states)
                        .for_each(|(e, &c)| *e = -a * fy[c]);
                }
            }
            if let Some(t) = read_states.iter().position(|&c| c == q) {
                out[j * r + t] += 1.0;
            }
        };
        self.coupling.clear();
        self.coupling.resize(self.unread.len() * nr, 0.0);
        let matrix = self.lu.matrix(nr);
        let (mut read_row, mut unread_row) = (0, 0);
        for j in 0..s {
            for q in 0..m {
                if read_state[q] {
                    row_of(j, q, &mut matrix[read_row * nr..(read_row + 1) * nr]);
                    read_row += 1;
                } else {
                    row_of(
                        j,
                        q,
                        &mut self.coupling[unread_row * nr..(unread_row + 1) * nr],
                    );
                    unread_row += 1;
                }
            }
        }
        self.lu.factor().map_err(|_| ())
    }

    /// `b ← M⁻¹ b` for one right-hand side in any scalar type; `x` is
    /// working storage (kept by the caller between solves).
    pub fn solve<D: Scalar>(&self, b: &mut [D], x: &mut Vec<D>) {
        if self.read.is_empty() {
            return;
        }
        if self.unread.is_empty() {
            self.lu.solve(b);
            return;
        }
        x.clear();
        x.extend(self.read.iter().map(|&i| b[i]));
        self.lu.solve(x);
        for (&i, &v) in self.read.iter().zip(x.iter()) {
            b[i] = v;
        }
        for (&i, row) in self.unread.iter().zip(self.coupling.chunks_exact(x.len())) {
            let mut v = b[i];
            for (&c, &xr) in row.iter().zip(x.iter()) {
                v -= xr * c;
            }
            b[i] = v;
        }
    }

    /// `B ← M⁻¹ B` for the row-major `s m × w` matrix `B` (its columns at once).
    pub fn solve_columns(&self, b: &mut [f64], w: usize) {
        if self.read.is_empty() {
            return;
        }
        if self.unread.is_empty() {
            self.lu.solve_columns(b, w);
            return;
        }
        let mut x: Vec<f64> = self
            .read
            .iter()
            .flat_map(|&i| b[i * w..(i + 1) * w].to_vec())
            .collect();
        self.lu.solve_columns(&mut x, w);
        for (&i, xr) in self.read.iter().zip(x.chunks_exact(w)) {
            b[i * w..(i + 1) * w].copy_from_slice(xr);
        }
        let nr = self.read.len();
        for (&i, row) in self.unread.iter().zip(self.coupling.chunks_exact(nr)) {
            for (&c, xr) in row.iter().zip(x.chunks_exact(w)) {
                if c != 0.0 {
                    for (bv, &xv) in b[i * w..(i + 1) * w].iter_mut().zip(xr) {
                        *bv -= c * xv;
                    }
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::discretise::gauss::Tableau;

    fn interval(points: usize, h: f64) -> Interval {
        Interval {
            xa: 0.2,
            h,
            tableau: Tableau::of(points),
        }
    }

    /// With no state read the stage matrix is the identity.
    #[test]
    fn nothing_read_solves_as_the_identity() {
        let (s, m, w) = (2, 2, 3);
        let interval = interval(s, 0.5);
        let mut lu = StageLu::default();
        lu.factor(interval, m, &vec![0.0; s * m * w], w)
            .expect("identity");
        let b: Vec<f64> = (0..s * m).map(|i| i as f64 - 1.5).collect();
        let mut x = b.clone();
        lu.solve(&mut x, &mut Vec::new());
        assert_eq!(x, b);
        let mut columns = vec![0.25; s * m * 2];
        lu.solve_columns(&mut columns, 2);
        assert_eq!(columns, vec![0.25; s * m * 2]);
    }

    /// `M⁻¹ b` with and without an unread state agrees with a dense solve
    /// of the full matrix, for one vector and for columns.
    #[test]
    fn eliminated_states_solve_like_the_full_matrix() {
        let (s, m, w) = (3, 3, 4);
        let interval = interval(s, 0.3);
        for unread in [None, Some(2), Some(0)] {
            let mut derivatives = vec![0.0; s * m * w];
            for (i, d) in derivatives.iter_mut().enumerate() {
                let (q, col) = ((i / w) % m, i % w);
                if Some(col) != unread {
                    *d = ((i * 7919) % 23) as f64 / 7.0 - 1.5 + if q == col { 0.3 } else { 0.0 };
                }
            }
            let mut lu = StageLu::default();
            lu.factor(interval, m, &derivatives, w).expect("regular");
            assert_eq!(lu.unread.len(), if unread.is_some() { s } else { 0 });
            let n = s * m;
            let full: Vec<f64> = (0..n * n)
                .map(|e| {
                    let (row, col) = (e / n, e % n);
                    let (j, q, l, r) = (row / m, row % m, col / m, col % m);
                    let id = if row == col { 1.0 } else { 0.0 };
                    id - interval.h
                        * interval.tableau.a[j * s + l]
                        * derivatives[(j * m + q) * w + r]
                })
                .collect();
            let b: Vec<f64> = (0..n).map(|i| (i as f64 * 0.37).sin()).collect();
            let mut x = b.clone();
            lu.solve(&mut x, &mut Vec::new());
            for row in 0..n {
                let back: f64 = (0..n).map(|c| full[row * n + c] * x[c]).sum();
                assert!(
                    (back - b[row]).abs() < 1e-12,
                    "row {row}: {back} against {}",
                    b[row]
                );
            }
            let mut columns: Vec<f64> = (0..n * 2).map(|i| (i as f64 * 0.11).cos()).collect();
            let original = columns.clone();
            lu.solve_columns(&mut columns, 2);
            for row in 0..n {
                for c in 0..2 {
                    let back: f64 = (0..n).map(|k| full[row * n + k] * columns[k * 2 + c]).sum();
                    assert!((back - original[row * 2 + c]).abs() < 1e-12);
                }
            }
        }
    }
}
