//! The generalized Tabor parameter and its sub-parameters (paper §3c, §4b).
//!
//! * `δ_macro` (3.23): the adhesion-induced spontaneous deflection,
//! * `λ = δ_macro/z0` (4.14), with the sub-parameters
//! * `λ_E = √(γ/Et) R_s/z0` (4.15), `λ_T = γR_s/(T_pre z0)` (4.16),
//!   `λ_p = γR_s/(Et p² R_f² z0³)^{1/3}` (4.17),
//! * and the combined form (4.18)
//!   `λ = 2 / (√((1/λ_p + 1/λ_T)² + (2/λ_E)²) + 1/λ_p + 1/λ_T)`.
//! * A plate's bending parameter λ_D and its combined λ are in
//!   [`crate::tabor_plate`].
//!
//! An absent pretension or pressure means an infinite sub-parameter.

use crate::error::{check_non_negative, check_open, check_positive, ParameterError};

/// Physical (SI) inputs.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct SiInput {
    /// In-plane stiffness Et (N/m).
    pub et: f64,
    /// Adhesion energy γ (J/m²).
    pub gamma: f64,
    /// Sphere radius R_s (m).
    pub rs: f64,
    /// Membrane radius R_f (m).
    pub rf: f64,
    /// LJ equilibrium spacing z0 (m).
    pub z0: f64,
    /// Pretension T_pre (N/m), ≥ 0.
    pub t_pre: f64,
    /// Pressure p (Pa), ≥ 0.
    pub p: f64,
    /// Poisson ratio ν ∈ (−1, 0.5).
    pub nu: f64,
}

/// Dimensionless inputs of the rescaled micro model (Appendix B).
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Dimensionless {
    /// λ_E > 0.
    pub lambda_e: f64,
    /// λ_T > 0 (infinite: no pretension).
    pub lambda_t: f64,
    /// λ_p > 0 (infinite: no pressure).
    pub lambda_p: f64,
    /// 𝓡_f = R_f/√(z0 R_s) > 0.
    pub rf_bar: f64,
    /// Poisson ratio ν ∈ (−1, 0.5).
    pub nu: f64,
}

/// Largest λ_E accepted (λ_T and λ_p are open above). The box [1e-3, 1e3] is verified point by
/// point (README, "Trust"); out to 1e-4 and 1e4 results are still checked,
/// and λ_E = 1e6 took 33 s to fail: past these bounds F_c is within 1e-4
/// of its limit (2 or 1) anyway.
pub const LAMBDA_MAX: f64 = 1e4;
/// Largest 𝓡_f accepted (a millimetre hole under a micrometre tip is ~6·10⁴).
pub const RF_BAR_MAX: f64 = 1e5;
/// Smallest sub-parameter accepted (see [`LAMBDA_MAX`]).
pub const LAMBDA_MIN: f64 = 1e-4;

/// Validate a Poisson ratio.
///
/// # Errors
/// [`ParameterError`] unless `−1 < ν < 0.5`.
pub fn check_nu(nu: f64) -> Result<f64, ParameterError> {
    check_open("nu", nu, -1.0, 0.5)
}

/// λ_E must lie in `[LAMBDA_MIN, LAMBDA_MAX]`; λ_T and λ_p (`open_above`)
/// only from `LAMBDA_MIN` up, to ∞: a larger one is a weaker pretension or
/// pressure (a graphene film's 1e-3 N/m gives λ_T = 8.5e4), which only
/// brings the membrane closer to the one without.
fn check_lambda(name: &str, value: f64, open_above: bool) -> Result<f64, ParameterError> {
    let max = if open_above {
        f64::INFINITY
    } else {
        LAMBDA_MAX
    };
    if !(LAMBDA_MIN..=max).contains(&value) {
        let range = if open_above {
            format!("[{LAMBDA_MIN:e}, inf]")
        } else {
            format!("[{LAMBDA_MIN:e}, {LAMBDA_MAX:e}]")
        };
        return Err(ParameterError::new(name, value, range));
    }
    Ok(value)
}

impl SiInput {
    /// Validate every field.
    ///
    /// # Errors
    /// [`ParameterError`] naming the first field out of range.
    pub fn validate(&self) -> Result<(), ParameterError> {
        check_positive("et", self.et)?;
        check_positive("gamma", self.gamma)?;
        check_positive("rs", self.rs)?;
        check_positive("rf", self.rf)?;
        check_positive("z0", self.z0)?;
        check_non_negative("t_pre", self.t_pre)?;
        check_non_negative("p", self.p)?;
        check_nu(self.nu)?;
        if self.rs >= self.rf * 1e3 {
            return Err(ParameterError::new(
                "rs",
                self.rs,
                format!("(0, 1000 rf) = (0, {})", self.rf * 1e3),
            ));
        }
        Ok(())
    }

    /// Pressure-induced tension scale `(Et p² R_f²)^{1/3}` (3.20).
    pub fn pressure_tension(&self) -> f64 {
        (self.et * self.p * self.p * self.rf * self.rf).cbrt()
    }

    /// `δ_macro` (3.23).
    pub fn delta_macro(&self) -> f64 {
        let t = self.pressure_tension() + self.t_pre;
        ((t * t + 4.0 * self.et * self.gamma).sqrt() - t) / (2.0 * self.et / self.rs)
    }

    /// `λ = δ_macro/z0` (4.14).
    pub fn lambda(&self) -> f64 {
        self.delta_macro() / self.z0
    }

    /// `λ_E` (4.15).
    pub fn lambda_e(&self) -> f64 {
        (self.gamma / self.et).sqrt() * self.rs / self.z0
    }

    /// `λ_T` (4.16); infinite without pretension.
    pub fn lambda_t(&self) -> f64 {
        self.gamma * self.rs / (self.t_pre * self.z0)
    }

    /// `λ_p` (4.17); infinite without pressure.
    pub fn lambda_p(&self) -> f64 {
        self.gamma * self.rs
            / (self.et * self.p * self.p * self.rf * self.rf * self.z0.powi(3)).cbrt()
    }

    /// The dimensionless inputs.
    ///
    /// # Errors
    /// [`ParameterError`] if a field or a derived λ is out of range.
    pub fn to_dimensionless(&self) -> Result<Dimensionless, ParameterError> {
        self.validate()?;
        let d = Dimensionless {
            lambda_e: self.lambda_e(),
            lambda_t: self.lambda_t(),
            lambda_p: self.lambda_p(),
            rf_bar: self.rf / (self.z0 * self.rs).sqrt(),
            nu: self.nu,
        };
        d.validate()?;
        Ok(d)
    }
}

/// The combined λ (4.18) from the sub-parameters.
pub fn combined_lambda(lambda_e: f64, lambda_t: f64, lambda_p: f64) -> f64 {
    let s = 1.0 / lambda_p + 1.0 / lambda_t;
    2.0 / ((s * s + (2.0 / lambda_e).powi(2)).sqrt() + s)
}

/// Regime of a Tabor parameter (our classification, from Fig 4a: F_c > 1.76
/// below λ = 0.1, F_c < 1.05 above λ = 10).
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
pub enum Regime {
    /// λ < 0.1: close to the rigid Bradley limit (F_c → 2).
    BradleyLike,
    /// 0.1 ≤ λ ≤ 10: the transition.
    Transition,
    /// λ > 10: close to the JKR-type membrane limit (F_c → 1).
    JkrType,
}

impl Regime {
    /// The regime of `lambda`.
    pub fn of(lambda: f64) -> Self {
        if lambda < 0.1 {
            Self::BradleyLike
        } else if lambda <= 10.0 * (1.0 + 1e-9) {
            Self::Transition
        } else {
            Self::JkrType
        }
    }

    /// A readable label.
    pub fn label(self) -> &'static str {
        match self {
            Self::BradleyLike => "Bradley-like (rigid)",
            Self::Transition => "transition",
            Self::JkrType => "JKR-type (compliant)",
        }
    }
}

impl Dimensionless {
    /// Validate every field.
    ///
    /// # Errors
    /// [`ParameterError`] naming the first field out of range.
    pub fn validate(&self) -> Result<(), ParameterError> {
        check_lambda("lambda_e", self.lambda_e, false)?;
        check_lambda("lambda_t", self.lambda_t, true)?;
        check_lambda("lambda_p", self.lambda_p, true)?;
        if !(self.rf_bar > 1.0 && self.rf_bar <= RF_BAR_MAX) {
            return Err(ParameterError::new(
                "rf_bar",
                self.rf_bar,
                format!("(1, {RF_BAR_MAX:e}]"),
            ));
        }
        check_nu(self.nu)?;
        Ok(())
    }

    /// The combined λ (4.18).
    pub fn lambda(&self) -> f64 {
        combined_lambda(self.lambda_e, self.lambda_t, self.lambda_p)
    }

    /// Rescaled pretension `T_ψ = λ_E²/λ_T` (B4).
    pub fn t_psi(&self) -> f64 {
        self.lambda_e * self.lambda_e / self.lambda_t
    }

    /// Rescaled pressure `p_ψ = λ_E³/(λ_p^{3/2} 𝓡_f)` (B1).
    pub fn p_psi(&self) -> f64 {
        self.lambda_e.powi(3) / (self.lambda_p.powf(1.5) * self.rf_bar)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn graphene(t_pre: f64, p: f64) -> SiInput {
        SiInput {
            et: 340.0,
            gamma: 0.2125,
            rs: 400e-9,
            rf: 2000e-9,
            z0: 1e-9,
            t_pre,
            p,
            nu: 0.165,
        }
    }

    #[test]
    fn lambda_4_14_equals_combined_4_18() {
        for (t, p) in [
            (0.0, 0.0),
            (0.05, 0.0),
            (0.0, 2e5),
            (0.3, 1e6),
            (1e-3, 10.0),
        ] {
            let si = graphene(t, p);
            let d = si.to_dimensionless().unwrap();
            let (direct, combined) = (si.lambda(), d.lambda());
            assert!(
                (direct - combined).abs() < 1e-12 * direct,
                "{direct} vs {combined}"
            );
        }
    }

    #[test]
    fn paper_fig5_middle_case_has_lambda_e_10() {
        // Fig 5: Et = 340 N/m, R_s = 400 nm, z0 = 1 nm, γ = 0.2125 J/m² → λ_E = 10.
        let si = graphene(0.0, 0.0);
        assert!((si.lambda_e() - 10.0).abs() < 1e-9);
        assert_eq!(si.lambda_t(), f64::INFINITY);
        assert!((si.to_dimensionless().unwrap().rf_bar - 100.0).abs() < 1e-9);
    }

    #[test]
    fn rescaled_forcing_matches_five_parameter_form() {
        // p_ψ = P 𝓡_s² with P = p R_s/Et and 𝓡_s² = R_s/z0; T_ψ = (T_pre/Et) 𝓡_s².
        let si = graphene(0.01, 3e5);
        let d = si.to_dimensionless().unwrap();
        let rs2 = si.rs / si.z0;
        assert!((d.p_psi() - si.p * si.rs / si.et * rs2).abs() < 1e-9 * d.p_psi());
        assert!((d.t_psi() - si.t_pre / si.et * rs2).abs() < 1e-9 * d.t_psi());
    }

    #[test]
    fn bad_inputs_are_named() {
        let mut si = graphene(0.0, 0.0);
        si.nu = 0.7;
        assert_eq!(
            si.validate().unwrap_err().to_string(),
            "nu = 0.7 is outside (-1, 0.5)"
        );
        si.nu = 0.165;
        si.rs = -1.0;
        assert!(si
            .validate()
            .unwrap_err()
            .to_string()
            .starts_with("rs = -1"));
        let d = Dimensionless {
            lambda_e: 1e12,
            lambda_t: f64::INFINITY,
            lambda_p: f64::INFINITY,
            rf_bar: 100.0,
            nu: 0.165,
        };
        assert!(d
            .validate()
            .unwrap_err()
            .to_string()
            .starts_with("lambda_e = 1000000000000"));
    }
}
