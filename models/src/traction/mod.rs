//! Traction–separation laws behind one trait, each in its own small file.
//!
//! Laws are written in the paper's scaling: the gap `G = g/z0` is measured in
//! units of the equilibrium spacing, and the traction `t(G)` (attractive
//! positive) is normalised so that its work of separation is one,
//! `∫₁^∞ t(G) dG = 1` (the physical traction is `(γ/z0) t(g/z0)`), with
//! `t(1) = 0`. The potential is `U(G) = ∫_G^∞ t dG`, so `U(1) = 1` and the
//! Bradley force of a rigid membrane is `2 U(Δ)`, maximal (= 2) at `Δ = 1`.
//! Adding a law is one file and one line here (and a [`LawSpec`] variant to
//! choose it by name); [`testing::law_is_consistent`] checks it.

mod lj_3_9;
mod lj_nm;
mod maximum;
mod morse;
mod rydberg;
mod spec;
pub mod table;
pub mod testing;

pub use lj_3_9::Lj39;
pub use lj_nm::LjNm;
pub use maximum::numerical_contact_gap;
pub use morse::Morse;
pub use rydberg::Rydberg;
pub use spec::{AnyLaw, LawSpec, LawSpecError, LAW_SPELLINGS};
pub use table::Table;

use tabor_framework::Scalar;

/// A traction–separation law in the normalisation above.
pub trait TractionLaw: Clone + std::fmt::Debug + Send + Sync {
    /// Short name for output (`"lj-3-9"`).
    fn name(&self) -> String;
    /// Traction `t(G)`, attractive positive.
    fn traction<D: Scalar>(&self, gap: D) -> D;
    /// Potential `U(G) = ∫_G^∞ t dG`.
    fn potential<D: Scalar>(&self, gap: D) -> D;
    /// Gap `G*` of the traction maximum: where the split geometry cuts the
    /// membrane and the contact radius is measured. The default finds the
    /// first sign change of `t'` beyond `G = 1` (bisection on a dual-number
    /// derivative, to machine precision); override it with a closed form.
    fn contact_gap(&self) -> f64 {
        numerical_contact_gap(self)
    }
    /// Intrinsic range `γ/σ_max` of the law in units of z0: the reciprocal
    /// of the largest traction `t(G*)`. λ built on z0 alone does not collapse
    /// results across laws; λ built on this range does.
    fn intrinsic_range(&self) -> f64 {
        self.traction(self.contact_gap()).recip()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The closed-form contact gaps equal the default numerical maximum.
    #[test]
    fn closed_form_maxima_match_the_numerical_default() {
        let lj410 = LjNm::new(4, 10).unwrap();
        let (morse_short, morse_long) = (Morse::new(0.5).unwrap(), Morse::new(3.0).unwrap());
        let laws = [
            (Lj39.contact_gap(), numerical_contact_gap(&Lj39)),
            (lj410.contact_gap(), numerical_contact_gap(&lj410)),
            (
                morse_short.contact_gap(),
                numerical_contact_gap(&morse_short),
            ),
            (morse_long.contact_gap(), numerical_contact_gap(&morse_long)),
        ];
        for (closed, found) in laws {
            approx::assert_relative_eq!(closed, found, max_relative = 1e-12);
            assert!(closed > 1.0);
        }
        approx::assert_relative_eq!(
            lj410.contact_gap(),
            2.5f64.powf(1.0 / 6.0),
            max_relative = 1e-15
        );
    }
}
