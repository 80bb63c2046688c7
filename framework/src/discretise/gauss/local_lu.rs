//! Dense LU with partial pivoting of one interval's stage system
//! (`s m × s m`, at most a few hundred unknowns), solving for real or dual
//! right-hand sides.

use crate::scalar::Scalar;

/// The factors `P A = L U` of a square matrix, in place.
#[derive(Clone, Debug, Default)]
pub(crate) struct LocalLu {
    n: usize,
    lu: Vec<f64>,
    pivots: Vec<usize>,
}

impl LocalLu {
    /// Factor the row-major `n × n` matrix held in `self.matrix(n)`.
    ///
    /// # Errors
    /// The column whose pivot is zero or not finite.
    pub fn factor(&mut self) -> Result<(), usize> {
        let n = self.n;
        self.pivots.clear();
        for k in 0..n {
            let (p, best) = (k..n)
                .map(|r| (r, self.lu[r * n + k].abs()))
                .fold((k, -1.0), |a, b| if b.1 > a.1 { b } else { a });
            if best == 0.0 || !best.is_finite() {
                return Err(k);
            }
            self.pivots.push(p);
            if p != k {
                for c in 0..n {
                    self.lu.swap(k * n + c, p * n + c);
                }
            }
            let inverse = 1.0 / self.lu[k * n + k];
            for r in k + 1..n {
                let l = self.lu[r * n + k] * inverse;
                self.lu[r * n + k] = l;
                if l != 0.0 {
                    for c in k + 1..n {
                        self.lu[r * n + c] -= l * self.lu[k * n + c];
                    }
                }
            }
        }
        Ok(())
    }

    /// The storage for an `n × n` row-major matrix to be factored (zeroed).
    pub fn matrix(&mut self, n: usize) -> &mut [f64] {
        self.n = n;
        self.lu.clear();
        self.lu.resize(n * n, 0.0);
        &mut self.lu
    }

    /// `b ← A⁻¹ b` for one right-hand side in any scalar type.
    pub fn solve<D: Scalar>(&self, b: &mut [D]) {
        let n = self.n;
        for (k, &p) in self.pivots.iter().enumerate() {
            b.swap(k, p);
        }
        for r in 0..n {
            let mut v = b[r];
            for c in 0..r {
                v -= b[c] * self.lu[r * n + c];
            }
            b[r] = v;
        }
        for r in (0..n).rev() {
            let mut v = b[r];
            for c in r + 1..n {
                v -= b[c] * self.lu[r * n + c];
            }
            b[r] = v / self.lu[r * n + r];
        }
    }

    /// `B ← A⁻¹ B` for the row-major `n × w` matrix `B` (its columns at once).
    pub fn solve_columns(&self, b: &mut [f64], w: usize) {
        let n = self.n;
        for (k, &p) in self.pivots.iter().enumerate() {
            if p != k {
                for c in 0..w {
                    b.swap(k * w + c, p * w + c);
                }
            }
        }
        for r in 0..n {
            for c in 0..r {
                let l = self.lu[r * n + c];
                if l != 0.0 {
                    for q in 0..w {
                        b[r * w + q] -= l * b[c * w + q];
                    }
                }
            }
        }
        for r in (0..n).rev() {
            for c in r + 1..n {
                let u = self.lu[r * n + c];
                if u != 0.0 {
                    for q in 0..w {
                        b[r * w + q] -= u * b[c * w + q];
                    }
                }
            }
            let inverse = 1.0 / self.lu[r * n + r];
            b[r * w..(r + 1) * w].iter_mut().for_each(|v| *v *= inverse);
        }
    }
}
