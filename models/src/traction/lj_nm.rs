//! General Lennard-Jones n–m law `t ∝ G⁻ⁿ − G⁻ᵐ` (m > n > 1); n = 3, m = 9 is eq. (2.3).

use super::TractionLaw;
use crate::error::ParameterError;
use tabor_framework::Scalar;

/// `t(G) = C (G⁻ⁿ − G⁻ᵐ)` with `C = 1/(1/(n−1) − 1/(m−1))` so that `∫₁^∞ t = 1`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LjNm {
    n: i32,
    m: i32,
}

impl LjNm {
    /// A law with exponents `1 < n < m`.
    ///
    /// # Errors
    /// [`ParameterError`] naming the exponent out of range.
    pub fn new(n: i32, m: i32) -> Result<Self, ParameterError> {
        if n < 2 {
            return Err(ParameterError::new("n", n as f64, format!("[2, {m})")));
        }
        if m <= n {
            return Err(ParameterError::new("m", m as f64, format!("({n}, inf)")));
        }
        Ok(Self { n, m })
    }

    fn scale(&self) -> f64 {
        1.0 / (1.0 / (self.n - 1) as f64 - 1.0 / (self.m - 1) as f64)
    }
}

impl TractionLaw for LjNm {
    fn name(&self) -> String {
        format!("lj-{}-{}", self.n, self.m)
    }
    fn traction<D: Scalar>(&self, gap: D) -> D {
        (gap.powi(-self.n) - gap.powi(-self.m)) * self.scale()
    }
    fn potential<D: Scalar>(&self, gap: D) -> D {
        let (n, m) = ((self.n - 1) as f64, (self.m - 1) as f64);
        (gap.powi(1 - self.n) / n - gap.powi(1 - self.m) / m) * self.scale()
    }
    /// `t' = 0` at `G^{m−n} = m/n`.
    fn contact_gap(&self) -> f64 {
        (self.m as f64 / self.n as f64).powf(1.0 / (self.m - self.n) as f64)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn consistent_and_validated() {
        crate::traction::testing::law_is_consistent(&LjNm::new(4, 10).unwrap()).unwrap();
        assert!(LjNm::new(5, 5).is_err());
    }
}
