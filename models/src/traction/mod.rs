//! Traction–separation laws behind one trait, each in its own small file.
//!
//! Laws are written in the paper's scaling: the gap `G = g/z0` is measured in
//! units of the equilibrium spacing, and the traction `t(G)` (attractive
//! positive) is normalised so that its work of separation is one,
//! `∫₁^∞ t(G) dG = 1` (the physical traction is `(γ/z0) t(g/z0)`), with
//! `t(1) = 0`. The potential is `U(G) = ∫_G^∞ t dG`, so `U(1) = 1` and the
//! Bradley force of a rigid membrane is `2 U(Δ)`, maximal (= 2) at `Δ = 1`.
//! Adding a law is one file and one line here.

mod lj_3_9;
mod lj_nm;
mod maximum;
mod morse;
mod spec;

pub use lj_3_9::Lj39;
pub use lj_nm::LjNm;
pub use morse::Morse;
pub use spec::{AnyLaw, LawSpec, LawSpecError, LAW_SPELLINGS};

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
        maximum::first_maximum(|g| {
            let t = self.traction(num_dual::Dual64::from_re(g).derivative());
            t.eps
        })
    }
    /// Intrinsic range `γ/σ_max` of the law in units of z0: the reciprocal
    /// of the largest traction `t(G*)`. λ built on z0 alone does not collapse
    /// results across laws; λ built on this range does.
    fn intrinsic_range(&self) -> f64 {
        self.traction(self.contact_gap()).recip()
    }
}

#[cfg(test)]
pub(crate) mod checks {
    //! Shared checks every law must pass.
    use super::TractionLaw;
    use num_dual::Dual64;

    /// `t = −dU/dG` (by a dual number), `t(1) = 0`, `U(1) = 1`, and `∫₁^∞ t = 1` by quadrature.
    pub fn law_is_consistent<L: TractionLaw>(law: &L) {
        for g in [0.8, 1.0, 1.3, 2.0, 5.0] {
            let u = law.potential(Dual64::from_re(g).derivative());
            let t = law.traction(g);
            assert!(
                (t + u.eps).abs() < 1e-12 * (1.0 + t.abs()),
                "{}: t != -U' at {g}",
                law.name()
            );
        }
        assert!(
            law.traction(1.0_f64).abs() < 1e-12,
            "{}: t(1) != 0",
            law.name()
        );
        assert!(
            (law.potential(1.0_f64) - 1.0).abs() < 1e-12,
            "{}: U(1) != 1",
            law.name()
        );
        // ∫₁^∞ t dG by the substitution G = 1/s, Simpson on s ∈ (0, 1].
        let n = 20_000;
        let f = |s: f64| {
            if s == 0.0 {
                0.0
            } else {
                law.traction(1.0 / s) / (s * s)
            }
        };
        let h = 1.0 / n as f64;
        let mut sum = f(0.0) + f(1.0);
        for i in 1..n {
            sum += if i % 2 == 1 { 4.0 } else { 2.0 } * f(i as f64 * h);
        }
        let work = sum * h / 3.0;
        assert!((work - 1.0).abs() < 1e-6, "{}: work {work}", law.name());
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The closed-form contact gaps equal the default numerical maximum.
    #[test]
    fn closed_form_maxima_match_the_numerical_default() {
        fn numerical<L: TractionLaw>(law: &L) -> f64 {
            maximum::first_maximum(|g| law.traction(num_dual::Dual64::from_re(g).derivative()).eps)
        }
        let laws: [(&str, f64, f64); 4] = [
            ("lj-3-9", Lj39.contact_gap(), numerical(&Lj39)),
            (
                "lj-4-10",
                LjNm::new(4, 10).unwrap().contact_gap(),
                numerical(&LjNm::new(4, 10).unwrap()),
            ),
            (
                "morse-0.5",
                Morse::new(0.5).unwrap().contact_gap(),
                numerical(&Morse::new(0.5).unwrap()),
            ),
            (
                "morse-3",
                Morse::new(3.0).unwrap().contact_gap(),
                numerical(&Morse::new(3.0).unwrap()),
            ),
        ];
        for (name, closed, found) in laws {
            approx::assert_relative_eq!(closed, found, max_relative = 1e-12);
            assert!(closed > 1.0, "{name}");
        }
        approx::assert_relative_eq!(
            LjNm::new(4, 10).unwrap().contact_gap(),
            2.5f64.powf(1.0 / 6.0),
            max_relative = 1e-15
        );
    }
}
