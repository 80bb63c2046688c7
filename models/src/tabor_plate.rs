//! The bending Tabor parameter of a plate and the combined λ with bending
//! (docs/plates.md, "A bending Tabor parameter").
//!
//! The adhesive traction `~γ/z0` over the interaction zone of width
//! `√(R_s z0)` deflects a plate of bending stiffness `D` by
//! `w ~ (γ/z0)(R_s z0)²/D = z0 γR_s²/D`, so
//!
//! ```text
//! λ_D = w/z0 = γR_s²/D = λ_E²/D̄,        D̄ = D/(Et z0²).
//! ```
//!
//! Equivalently bending acts like a tension `N_D = D/(R_s z0)` over the
//! zone, and `λ_D = γR_s/(N_D z0)` has the form of λ_T (4.16). The macro
//! plate's one group is `κ̂ = R_s√(2γ/D) = √(2λ_D)`. The combined λ is
//! (4.18) with `1/λ_T → 1/λ_T + c/λ_D` (`c = 1` as derived; the study of
//! `tabor figure plate` fits `c`); it is (4.18) as `D → 0`.

use crate::tabor::combined_lambda;

/// `λ_D = λ_E²/D̄` (= γR_s²/D) from λ_E and the rescaled bending stiffness D̄.
pub fn lambda_d(lambda_e: f64, bending: f64) -> f64 {
    lambda_e * lambda_e / bending
}

/// `λ_D = γR_s²/D` from SI quantities (γ in J/m², R_s in m, D in N·m).
pub fn lambda_d_si(gamma: f64, rs: f64, bending_stiffness: f64) -> f64 {
    gamma * rs * rs / bending_stiffness
}

/// The rescaled bending stiffness `D̄ = λ_E²/λ_D` of a given λ_D (the
/// inverse of [`lambda_d`]).
pub fn d_bar_of_lambda_d(lambda_e: f64, lambda_d: f64) -> f64 {
    lambda_e * lambda_e / lambda_d
}

/// The weight `c` of bending in the combined λ: 1 as derived (bending as
/// the tension `N_D`); the fitted 1.396 gained 2 % of rms spread and lost
/// on the largest deviation (docs/plates.md), so it is not used.
pub const BENDING_WEIGHT: f64 = 1.0;

/// The combined λ of a plate: (4.18) with `1/λ_T → 1/λ_T + c/λ_D`,
/// `c = `[`BENDING_WEIGHT`]; (4.18) itself as `λ_D → ∞` (D → 0).
pub fn combined_lambda_with_bending(
    lambda_e: f64,
    lambda_t: f64,
    lambda_p: f64,
    lambda_d: f64,
) -> f64 {
    PlateLambdas {
        lambda_e,
        lambda_t,
        lambda_p,
        lambda_d,
    }
    .lambda(BENDING_WEIGHT)
}

/// The macro plate's group `κ̂ = √(2λ_D)` (= R_s√(2γ/D)).
pub fn kappa_hat(lambda_d: f64) -> f64 {
    (2.0 * lambda_d).sqrt()
}

/// λ_D of a macro plate's `κ̂` (the inverse of [`kappa_hat`]).
pub fn lambda_d_of_kappa(kappa: f64) -> f64 {
    kappa * kappa / 2.0
}

/// The sub-parameters of a plate's combined λ.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PlateLambdas {
    /// λ_E (4.15).
    pub lambda_e: f64,
    /// λ_T (4.16), infinite without pretension.
    pub lambda_t: f64,
    /// λ_p (4.17), infinite without pressure.
    pub lambda_p: f64,
    /// λ_D = γR_s²/D, infinite for a membrane.
    pub lambda_d: f64,
}

impl PlateLambdas {
    /// The combined λ: (4.18) with `1/λ_T → 1/λ_T + weight/λ_D`.
    pub fn lambda(&self, weight: f64) -> f64 {
        let t = 1.0 / (1.0 / self.lambda_t + weight / self.lambda_d);
        combined_lambda(self.lambda_e, t, self.lambda_p)
    }

    /// The membrane's λ (4.18), bending left out.
    pub fn membrane_lambda(&self) -> f64 {
        combined_lambda(self.lambda_e, self.lambda_t, self.lambda_p)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::tabor::SiInput;

    #[test]
    fn the_si_and_rescaled_forms_agree() {
        // λ_E²/D̄ = (γR_s²/(Et z0²)) / (D/(Et z0²)) = γR_s²/D.
        let si = SiInput {
            et: 340.0,
            gamma: 0.2125,
            rs: 400e-9,
            rf: 2e-6,
            z0: 1e-9,
            t_pre: 0.0,
            p: 0.0,
            nu: 0.165,
        };
        let d = 2.24e-19;
        let bending = d / (si.et * si.z0 * si.z0);
        let rescaled = lambda_d(si.lambda_e(), bending);
        let direct = lambda_d_si(si.gamma, si.rs, d);
        assert!(
            (rescaled / direct - 1.0).abs() < 1e-12,
            "{rescaled} {direct}"
        );
        let k = kappa_hat(direct);
        let expected = si.rs * (2.0 * si.gamma / d).sqrt();
        assert!((k / expected - 1.0).abs() < 1e-12);
        assert!((lambda_d_of_kappa(k) / direct - 1.0).abs() < 1e-12);
    }

    #[test]
    fn the_combined_lambda_is_the_membranes_without_bending() {
        let l = PlateLambdas {
            lambda_e: 3.0,
            lambda_t: 0.7,
            lambda_p: 5.0,
            lambda_d: f64::INFINITY,
        };
        assert_eq!(l.lambda(1.0), l.membrane_lambda());
        // A stiff plate: λ → λ_D/c, the bending "tension" dominating.
        let stiff = PlateLambdas {
            lambda_d: 1e-6,
            ..l
        };
        assert!((stiff.lambda(2.0) / 0.5e-6 - 1.0).abs() < 1e-5);
    }

    #[test]
    fn bending_lambda_reduces_to_4_18_and_round_trips() {
        // λ_D = ∞ (D = 0) is (4.18) exactly; a large λ_D approaches it as 1/λ_D.
        let (e, t, p) = (3.0, 20.0, 50.0);
        let membrane = combined_lambda(e, t, p);
        assert_eq!(
            combined_lambda_with_bending(e, t, p, f64::INFINITY),
            membrane
        );
        let gap = |d: f64| (combined_lambda_with_bending(e, t, p, d) - membrane).abs();
        assert!(gap(1e8) < 1e-6 && gap(1e9) < 0.11 * gap(1e8));
        // Bending acts as a tension: λ_T = λ_D gives the same combination.
        assert_eq!(
            combined_lambda_with_bending(e, f64::INFINITY, p, t),
            combined_lambda(e, t, p)
        );
        let d_bar = d_bar_of_lambda_d(e, lambda_d(e, 6.6e-4));
        assert!((d_bar - 6.6e-4).abs() < 1e-15);
    }
}
