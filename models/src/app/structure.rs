//! The structure of a micro job: the Föppl membrane of the paper, or the
//! Föppl–von Kármán plate ([`Plate`](crate::structure::Plate),
//! docs/plates.md) with its rescaled bending stiffness `D̄ = D/(Et z0²)`;
//! and the SI conversions of a bending input.
//!
//! The jobs are generic over [`Structure`](crate::structure::Structure)
//! and run on the input's one through `on_structure!`, so the membrane's
//! path is the same monomorphized code as before plates existed.

use crate::error::{check_positive, ParameterError};
use crate::tabor::Dimensionless;
use crate::tabor_plate::{combined_lambda_with_bending, lambda_d};

/// One electronvolt in joules (bending stiffnesses are quoted in eV).
pub const ELECTRONVOLT: f64 = 1.602_176_634e-19;

/// The measured bending stiffness of monolayer graphene, 1.4 eV, in N·m.
/// (The continuum route `E t³/12(1−ν²)` with the interlayer spacing as
/// `t` is far off for a monolayer.)
pub const GRAPHENE_BENDING: f64 = 1.4 * ELECTRONVOLT;

/// The structure of a micro job.
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum StructureChoice {
    /// The Föppl membrane (no bending stiffness).
    #[default]
    Membrane,
    /// The Föppl–von Kármán plate.
    Plate {
        /// `D̄ = D/(Et z0²)` > 0.
        d_bar: f64,
    },
}

impl StructureChoice {
    /// The plate with rescaled bending stiffness `d_bar`.
    ///
    /// # Errors
    /// [`ParameterError`] named `d_bar` unless it is positive and finite.
    pub fn plate(d_bar: f64) -> Result<Self, ParameterError> {
        Ok(Self::Plate {
            d_bar: check_positive("d_bar", d_bar)?,
        })
    }

    /// `"membrane"` or `"plate"`.
    pub fn name(self) -> &'static str {
        match self {
            Self::Membrane => "membrane",
            Self::Plate { .. } => "plate",
        }
    }

    /// `D̄` of a plate.
    pub fn d_bar(self) -> Option<f64> {
        match self {
            Self::Membrane => None,
            Self::Plate { d_bar } => Some(d_bar),
        }
    }

    /// `λ_D = λ_E²/D̄` of a plate ([`lambda_d`]).
    pub fn lambda_d(self, lambda_e: f64) -> Option<f64> {
        self.d_bar().map(|d_bar| lambda_d(lambda_e, d_bar))
    }

    /// The combined λ of `d` on this structure: (4.18) for the membrane,
    /// [`combined_lambda_with_bending`] for a plate.
    pub fn lambda(self, d: &Dimensionless) -> f64 {
        match self.lambda_d(d.lambda_e) {
            None => d.lambda(),
            Some(l_d) => combined_lambda_with_bending(d.lambda_e, d.lambda_t, d.lambda_p, l_d),
        }
    }
}

/// The bending stiffness `D = E t³ / 12(1 − ν²)` (N·m) of an isotropic
/// plate of Young's modulus `young` (Pa), thickness `thickness` (m) and
/// Poisson ratio `nu`.
pub fn plate_bending(young: f64, thickness: f64, nu: f64) -> f64 {
    young * thickness.powi(3) / (12.0 * (1.0 - nu * nu))
}

/// The rescaled bending stiffness `D̄ = D/(Et z0²)` of `bending` = D (N·m)
/// for in-plane stiffness `et` (N/m) and interaction range `z0` (m).
pub fn d_bar_of(bending: f64, et: f64, z0: f64) -> f64 {
    bending / (et * z0 * z0)
}

/// `$body` with `$s` bound to the structure of the [`StructureChoice`]
/// `$choice` (a `Membrane` or a `Plate`, whose `D̄` is checked with `?`):
/// a job's generic code run on the input's structure.
macro_rules! on_structure {
    ($choice:expr, |$s:ident| $body:expr) => {
        match $choice {
            $crate::app::StructureChoice::Membrane => {
                let $s = $crate::structure::Membrane;
                $body
            }
            $crate::app::StructureChoice::Plate { d_bar } => {
                let $s = $crate::structure::Plate::new(d_bar)?;
                $body
            }
        }
    };
}
pub(crate) use on_structure;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn plate_bending_is_the_closed_form() {
        // E = 1 TPa, t = 0.335 nm, ν = 0.165: D = 1e12·0.335e-27/(12·(1 − 0.027225)).
        let d = plate_bending(1e12, 0.335e-9, 0.165);
        let expected = 1e12 * 0.335e-9_f64.powi(3) / (12.0 * 0.972_775);
        assert!((d - expected).abs() < 1e-14 * expected);
        // Graphene: D̄ = 2.243e-19/(340·1e-18) = 6.6e-4 (docs/plates.md).
        let d_bar = d_bar_of(GRAPHENE_BENDING, 340.0, 1e-9);
        assert!((d_bar - 6.597e-4).abs() < 1e-6, "{d_bar}");
    }

    #[test]
    fn plate_needs_a_positive_finite_d_bar() {
        for bad in [0.0, -1.0, f64::NAN, f64::INFINITY] {
            let e = StructureChoice::plate(bad).unwrap_err();
            assert_eq!(e.name, "d_bar");
        }
        assert_eq!(StructureChoice::plate(0.5).unwrap().d_bar(), Some(0.5));
        assert_eq!(StructureChoice::Membrane.lambda_d(1.0), None);
    }
}
