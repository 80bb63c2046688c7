//! [`SingularTerm`]: the form `y' = S y / (x − a) + f(x, y, p)` of scipy's
//! `solve_bvp`, with the singular point at the left end `a` of the domain.
//!
//! A model that declares `S` ([`crate::Model::singular_term`]) writes only
//! the regular part `f`; the framework adds `S y / (x − a)` away from `a` and
//! uses the limit at `a`. There, a solution that is regular has
//! `y(x) = y(a) + y'(a)(x − a) + …`, so `S y/(x − a) → S y'(a)` provided
//! `S y(a) = 0`, and `y'(a) = S y'(a) + f(a, y(a), p)` gives
//! `y'(a) = (I − S)⁻¹ f(a, y(a), p)`. The condition `S y(a) = 0` must follow
//! from the boundary rows (as in scipy, which projects the guess onto it);
//! [`SingularTerm::regularity_violation`] measures it on a solution.

use crate::error::SetupError;
use crate::scalar::Scalar;

/// `S` and `(I − S)⁻¹`, both `m × m` row-major, and the singular point `a`.
#[derive(Clone, Debug, PartialEq)]
pub struct SingularTerm {
    states: usize,
    s: Vec<f64>,
    limit: Vec<f64>,
    a: f64,
}

impl SingularTerm {
    /// The term for `states` states at `x = a`.
    ///
    /// # Errors
    /// [`SetupError::SingularTerm`] if `s` is not `states × states`, not
    /// finite, or `I − S` is singular (no limit at `a`).
    pub fn new(s: Vec<f64>, states: usize, a: f64) -> Result<Self, SetupError> {
        let refuse = |reason: String| Err(SetupError::SingularTerm { reason });
        if s.len() != states * states {
            return refuse(format!(
                "S has {} entries, a {states} x {states} matrix needs {}",
                s.len(),
                states * states
            ));
        }
        if let Some(k) = s.iter().position(|v| !v.is_finite()) {
            return refuse(format!(
                "S[{}][{}] = {} is not finite",
                k / states,
                k % states,
                s[k]
            ));
        }
        let mut i_minus_s: Vec<f64> = s.iter().map(|v| -v).collect();
        for j in 0..states {
            i_minus_s[j * states + j] += 1.0;
        }
        let Some(limit) = inverse(i_minus_s, states) else {
            return refuse(
                "I - S is singular, so y'(a) = (I - S)^-1 f(a, y(a), p) does not exist".into(),
            );
        };
        Ok(Self {
            states,
            s,
            limit,
            a,
        })
    }

    /// Add `S y / (x − a)` to the regular part `f` (the first `m` entries of
    /// `dy`), or replace it by the limit `(I − S)⁻¹ f` at `x = a`.
    pub fn apply<D: Scalar>(&self, x: f64, y: &[D], dy: &mut [D]) {
        let m = self.states;
        let (matrix, scale, from_f) = if x == self.a {
            (&self.limit, 1.0, true)
        } else {
            (&self.s, 1.0 / (x - self.a), false)
        };
        let source: Vec<D> = if from_f {
            dy[..m].to_vec()
        } else {
            y[..m].to_vec()
        };
        for i in 0..m {
            let row = &matrix[i * m..(i + 1) * m];
            let mut sum = D::from(0.0);
            for (k, &c) in row.iter().enumerate() {
                if c != 0.0 {
                    sum += source[k] * c;
                }
            }
            dy[i] = if from_f { sum } else { dy[i] + sum * scale };
        }
    }

    /// `max_i |(S y(a))_i|` relative to `1 + max_j |y_j(a)|`: zero for a
    /// solution that satisfies the regularity condition.
    pub fn regularity_violation(&self, ya: &[f64]) -> f64 {
        let m = self.states;
        let scale = 1.0 + ya[..m].iter().fold(0.0f64, |acc, v| acc.max(v.abs()));
        (0..m)
            .map(|i| {
                let row = &self.s[i * m..(i + 1) * m];
                row.iter().zip(ya).map(|(c, y)| c * y).sum::<f64>().abs()
            })
            .fold(0.0, f64::max)
            / scale
    }
}

/// The inverse of the `n × n` row-major matrix `a` by Gauss–Jordan with
/// partial pivoting (a constant matrix, inverted once per problem), or
/// `None` if a pivot is below `1e-14` of the matrix's largest entry.
fn inverse(mut a: Vec<f64>, n: usize) -> Option<Vec<f64>> {
    let mut inv = vec![0.0; n * n];
    for j in 0..n {
        inv[j * n + j] = 1.0;
    }
    let largest = a.iter().fold(0.0f64, |acc, v| acc.max(v.abs()));
    for col in 0..n {
        let pivot =
            (col..n).max_by(|&i, &k| a[i * n + col].abs().total_cmp(&a[k * n + col].abs()))?;
        if a[pivot * n + col].abs() <= 1e-14 * largest {
            return None;
        }
        for k in 0..n {
            a.swap(col * n + k, pivot * n + k);
            inv.swap(col * n + k, pivot * n + k);
        }
        let d = 1.0 / a[col * n + col];
        for k in 0..n {
            a[col * n + k] *= d;
            inv[col * n + k] *= d;
        }
        for i in (0..n).filter(|&i| i != col) {
            let factor = a[i * n + col];
            if factor != 0.0 {
                for k in 0..n {
                    a[i * n + k] -= factor * a[col * n + k];
                    inv[i * n + k] -= factor * inv[col * n + k];
                }
            }
        }
    }
    Some(inv)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Emden's `S = [[0, 0], [0, −2]]`: `(I − S)⁻¹ = diag(1, 1/3)`, so
    /// `y''(0) = f/3` as derived by hand.
    #[test]
    fn emden_limit_is_one_third() {
        let term = SingularTerm::new(vec![0.0, 0.0, 0.0, -2.0], 2, 0.0).unwrap();
        let mut dy = [1.0, -3.0];
        term.apply(0.0, &[1.0, 0.0], &mut dy);
        assert_eq!(dy, [1.0, -1.0]);
        let mut dy = [0.5, 1.0];
        term.apply(0.5, &[1.0, 0.25], &mut dy);
        assert_eq!(dy, [0.5, 1.0 - 2.0 * 0.25 / 0.5]);
    }

    #[test]
    fn singular_i_minus_s_is_refused() {
        let e = SingularTerm::new(vec![1.0, 0.0, 0.0, 0.0], 2, 0.0).unwrap_err();
        assert!(e.to_string().contains("I - S is singular"), "{e}");
        let e = SingularTerm::new(vec![0.0; 3], 2, 0.0).unwrap_err();
        assert!(e.to_string().contains("3 entries"), "{e}");
    }
}
