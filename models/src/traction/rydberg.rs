//! Rydberg law, the universal binding-energy relation of Rose, Smith and
//! Ferrante (Phys. Rev. B 29, 2963, 1984), with range `ℓ` (in units of z0).

use super::TractionLaw;
use crate::error::ParameterError;
use tabor_framework::Scalar;

/// `U(G) = (1 + x) e^{−x}` with `x = (G − 1)/ℓ`, and `t = −U' = (x/ℓ) e^{−x}`:
/// `U(1) = 1`, `t(1) = 0`, `U(∞) = 0`, so `∫₁^∞ t = 1`. The repulsion is
/// finite, `t(0) = −e^{1/ℓ}/ℓ²` at zero gap.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Rydberg {
    range: f64,
}

impl Rydberg {
    /// A Rydberg law of range `ℓ > 0`.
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

impl TractionLaw for Rydberg {
    fn name(&self) -> String {
        format!("rydberg-{}", self.range)
    }
    fn traction<D: Scalar>(&self, gap: D) -> D {
        let x = (gap - 1.0) * self.range.recip();
        x * (-x).exp() * self.range.recip()
    }
    fn potential<D: Scalar>(&self, gap: D) -> D {
        let x = (gap - 1.0) * self.range.recip();
        (x + 1.0) * (-x).exp()
    }
    /// `x e^{−x}` is largest at `x = 1`: `G = 1 + ℓ`.
    fn contact_gap(&self) -> f64 {
        1.0 + self.range
    }
}

#[cfg(test)]
mod tests {
    /// Consistent, with intrinsic range `1/t(G*) = e ℓ`.
    #[test]
    fn consistent() {
        let law = super::Rydberg::new(0.5).unwrap();
        let report = crate::traction::testing::law_is_consistent(&law).unwrap();
        approx::assert_relative_eq!(
            report.intrinsic_range,
            0.5 * std::f64::consts::E,
            max_relative = 1e-14
        );
        assert!(super::Rydberg::new(0.0).is_err());
    }
}
