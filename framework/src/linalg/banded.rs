//! Banded LU with partial pivoting (LAPACK `dgbtf2`), the structured fast
//! path for discretised BVPs, including bordered ones (free parameters, the
//! arclength row) and boundary rows coupling both ends; how the block
//! Jacobian is embedded is in [`super::embedding`]. Partial pivoting within
//! the band keeps the factorisation safe, as in LAPACK.

use super::embedding::{Pattern, ZERO_RHS};
use crate::jacobian::Jacobian;

/// A banded matrix factorised in place, and how it embeds the Jacobian.
#[derive(Clone, Debug, Default)]
pub struct BandedLu {
    pattern: Option<Pattern>,
    ab: Vec<f64>,
    pivots: Vec<usize>,
}

impl BandedLu {
    /// Embed `jac` in band storage (the symbolic pattern is reused while
    /// the shape stays the same).
    pub fn assemble(&mut self, jac: &Jacobian) {
        if !self.pattern.as_ref().is_some_and(|p| p.fits(jac)) {
            self.pattern = Some(Pattern::new(jac));
        }
        if let Some(pattern) = &self.pattern {
            pattern.fill(jac, &mut self.ab);
        }
    }

    /// Factorise in place.
    ///
    /// # Errors
    /// The column whose pivot is zero (or not finite).
    pub fn factor(&mut self) -> Result<(), usize> {
        let Some(pattern) = &self.pattern else {
            return Ok(());
        };
        let (n, kl, ku) = (pattern.n, pattern.kl, pattern.ku);
        let ldab = pattern.ldab();
        // Entry (i, j) of the matrix lives at `j·ldab + kl + ku + i − j`, so
        // column j below the diagonal is contiguous, and so is the part of
        // every later column that the update of step j touches.
        let at = |i: usize, j: usize| j * ldab + kl + ku + i - j;
        let ab = &mut self.ab;
        self.pivots.clear();
        self.pivots.resize(n, 0);
        let mut ju = 0usize;
        let mut multipliers = vec![0.0; kl];
        for j in 0..n {
            let km = kl.min(n - 1 - j);
            let diag = at(j, j);
            let (p, best) =
                ab[diag..=diag + km]
                    .iter()
                    .enumerate()
                    .fold((0, -1.0), |(p, best), (r, v)| {
                        if v.abs() > best {
                            (r, v.abs())
                        } else {
                            (p, best)
                        }
                    });
            self.pivots[j] = j + p;
            if best == 0.0 || !best.is_finite() {
                return Err(pattern.original_column(j));
            }
            ju = ju.max((j + ku + p).min(n - 1));
            if p != 0 {
                for c in j..=ju {
                    ab.swap(at(j, c), at(j + p, c));
                }
            }
            let pivot = ab[diag];
            for (l, v) in multipliers[..km]
                .iter_mut()
                .zip(&mut ab[diag + 1..=diag + km])
            {
                *v /= pivot;
                *l = *v;
            }
            for c in j + 1..=ju {
                let top = at(j, c);
                let value = ab[top];
                if value != 0.0 {
                    ab[top + 1..=top + km]
                        .iter_mut()
                        .zip(&multipliers[..km])
                        .for_each(|(t, l)| *t -= l * value);
                }
            }
        }
        Ok(())
    }

    /// Solve `J x = b` in place (`b` and `x` in the Jacobian's order).
    pub fn solve(&self, b: &mut [f64]) {
        let Some(pattern) = &self.pattern else {
            return;
        };
        let (n, kl, ku) = (pattern.n, pattern.kl, pattern.ku);
        let ldab = pattern.ldab();
        let at = |i: usize, j: usize| j * ldab + kl + ku + i - j;
        let ab = &self.ab;
        let mut x: Vec<f64> = pattern
            .rhs_row
            .iter()
            .map(|&r| if r == ZERO_RHS { 0.0 } else { b[r] })
            .collect();
        for j in 0..n {
            let p = self.pivots[j];
            if p != j {
                x.swap(j, p);
            }
            let xj = x[j];
            let km = kl.min(n - 1 - j);
            let diag = at(j, j);
            x[j + 1..=j + km]
                .iter_mut()
                .zip(&ab[diag + 1..=diag + km])
                .for_each(|(xi, l)| *xi -= l * xj);
        }
        let reach = kl + ku;
        for j in (0..n).rev() {
            let diag = at(j, j);
            x[j] /= ab[diag];
            let xj = x[j];
            let top = j.saturating_sub(reach);
            // Column j from row `top` down to the diagonal is contiguous.
            x[top..j]
                .iter_mut()
                .zip(&ab[diag - (j - top)..diag])
                .for_each(|(xi, u)| *xi -= u * xj);
        }
        pattern.gather(&x, b);
    }
}
