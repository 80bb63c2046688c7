//! Lennard-Jones 3–9 law, paper eq. (2.3): `σ = (8γ/3z0)[(z0/g)³ − (z0/g)⁹]`.

use super::TractionLaw;
use tabor_framework::Scalar;

/// `t(G) = (8/3)(G⁻³ − G⁻⁹)`, `U(G) = (4/3)G⁻² − (1/3)G⁻⁸`.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Lj39;

impl TractionLaw for Lj39 {
    fn name(&self) -> String {
        "lj-3-9".into()
    }
    fn traction<D: Scalar>(&self, gap: D) -> D {
        let g3 = gap.powi(-3);
        (g3 - g3 * g3 * g3) * (8.0 / 3.0)
    }
    fn potential<D: Scalar>(&self, gap: D) -> D {
        let g2 = gap.powi(-2);
        g2 * (4.0 / 3.0) - g2.powi(4) * (1.0 / 3.0)
    }
    fn contact_gap(&self) -> f64 {
        3f64.powf(1.0 / 6.0)
    }
}

#[cfg(test)]
mod tests {
    /// Consistent, with intrinsic range `1/t(3^(1/6)) = 9√3/16`.
    #[test]
    fn consistent() {
        let report = crate::traction::testing::law_is_consistent(&super::Lj39).unwrap();
        approx::assert_relative_eq!(
            report.intrinsic_range,
            9.0 * 3f64.sqrt() / 16.0,
            max_relative = 1e-14
        );
    }
}
