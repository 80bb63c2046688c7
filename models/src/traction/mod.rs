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
mod morse;

pub use lj_3_9::Lj39;
pub use lj_nm::LjNm;
pub use morse::Morse;

use tabor_framework::Scalar;

/// A traction–separation law in the normalisation above.
pub trait TractionLaw: Clone + std::fmt::Debug + Send + Sync {
    /// Short name for output (`"lj-3-9"`).
    fn name(&self) -> String;
    /// Traction `t(G)`, attractive positive.
    fn traction<D: Scalar>(&self, gap: D) -> D;
    /// Potential `U(G) = ∫_G^∞ t dG`.
    fn potential<D: Scalar>(&self, gap: D) -> D;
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
