//! Morse-type exponential law with range `ρ` (in units of z0).

use super::TractionLaw;
use crate::error::ParameterError;
use tabor_framework::Scalar;

/// `U(G) = 2e^{−(G−1)/ρ} − e^{−2(G−1)/ρ}`, `t = −U'`; `U(1) = 1`, `t(1) = 0`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Morse {
    range: f64,
}

impl Morse {
    /// A Morse law of range `ρ > 0`.
    ///
    /// # Errors
    /// [`ParameterError`] if `range` is not positive and finite.
    pub fn new(range: f64) -> Result<Self, ParameterError> {
        if !(range > 0.0 && range.is_finite()) {
            return Err(ParameterError::new("range", range, "(0, inf)"));
        }
        Ok(Self { range })
    }
}

impl TractionLaw for Morse {
    fn name(&self) -> String {
        format!("morse-{}", self.range)
    }
    fn traction<D: Scalar>(&self, gap: D) -> D {
        let e = ((gap - 1.0) * (-1.0 / self.range)).exp();
        (e - e * e) * (2.0 / self.range)
    }
    fn potential<D: Scalar>(&self, gap: D) -> D {
        let e = ((gap - 1.0) * (-1.0 / self.range)).exp();
        e * 2.0 - e * e
    }
    /// `e − e²` is largest at `e = 1/2`: `G = 1 + ρ ln 2`.
    fn contact_gap(&self) -> f64 {
        1.0 + self.range * std::f64::consts::LN_2
    }
}

#[cfg(test)]
mod tests {
    /// Consistent, with intrinsic range `1/t(G*) = 2ρ`.
    #[test]
    fn consistent() {
        let law = super::Morse::new(0.5).unwrap();
        let report = crate::traction::testing::law_is_consistent(&law).unwrap();
        approx::assert_relative_eq!(report.intrinsic_range, 1.0, max_relative = 1e-14);
    }
}
