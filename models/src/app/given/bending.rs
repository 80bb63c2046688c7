//! A plate's bending as given, resolved into the input's
//! [`StructureChoice`]: at most one of the SI bending stiffness `D`
//! (`bending_stiffness`, N·m), a thickness with Young's modulus
//! (`thickness`, `young`: `D = E t³/12(1−ν²)` and `Et = E t`), the
//! rescaled `D̄` (`d_bar`) or the bending Tabor parameter λ_D (`lambda_d`,
//! `D̄ = λ_E²/λ_D`); none gives the membrane.
//!
//! A sweep or a map holds `D̄` fixed, so a λ_D given with a λ_E sweep or
//! axis, and an SI bending with an `et` or `z0` axis, are refused (their
//! `D̄` would change from point to point).

use super::micro::RawInput;
use super::{at, Spelling};
use crate::app::{d_bar_of, plate_bending, AppError, Input, MapAxis, StructureChoice, Swept};
use crate::error::{check_positive, readable};

/// Relative mismatch of `et` and `young × thickness` refused as inconsistent.
const ET_MISMATCH: f64 = 1e-6;

impl RawInput {
    /// The bending inputs under their library names, in the order they
    /// are listed in messages.
    fn bending_keys(&self) -> [(&'static str, Option<f64>); 4] {
        [
            ("bending_stiffness", self.bending_stiffness),
            ("thickness", self.thickness),
            ("d_bar", self.d_bar),
            ("lambda_d", self.lambda_d),
        ]
    }

    /// The one bending input given, if any, its value checked positive.
    ///
    /// # Errors
    /// [`AppError::Named`] for two of them, or `young` and `thickness`
    /// without the other; [`AppError::Parameter`] (spelled) for a value
    /// that is not positive and finite.
    fn bending_input(&self, spelling: &dyn Spelling) -> Result<Option<&'static str>, AppError> {
        let keys = self.bending_keys();
        let mut given = keys.iter().filter(|(_, v)| v.is_some()).map(|(k, _)| *k);
        let first = given.next();
        if let (Some(a), Some(b)) = (first, given.next()) {
            let list: Vec<String> = keys.iter().map(|(k, _)| spelling.key(k)).collect();
            return Err(at(
                b,
                format!(
                    "{} and {} cannot be combined: give one bending input ({})",
                    spelling.key(a),
                    spelling.key(b),
                    list.join(", ")
                ),
            ));
        }
        match (self.thickness, self.young) {
            (Some(_), None) => {
                let why = format!("is required with {}", spelling.key("thickness"));
                return Err(at("young", format!("{} {why}", spelling.key("young"))));
            }
            (None, Some(_)) => {
                let why = format!("is required with {}", spelling.key("young"));
                return Err(at(
                    "thickness",
                    format!("{} {why}", spelling.key("thickness")),
                ));
            }
            _ => {}
        }
        let positive = |name: &str, v: Option<f64>| {
            v.map_or(Ok(()), |v| check_positive(name, v).map(drop))
                .map_err(|p| AppError::Parameter(spelling.parameter(p)))
        };
        for (name, v) in keys.into_iter().chain([("young", self.young)]) {
            positive(name, v)?;
        }
        Ok(first)
    }

    /// Et as given, or `young × thickness` (refused when both are given
    /// and differ).
    ///
    /// # Errors
    /// As [`RawInput::bending_input`]; [`AppError::Named`] `et` for an
    /// inconsistent Et.
    pub(super) fn in_plane_stiffness(
        &self,
        spelling: &dyn Spelling,
    ) -> Result<Option<f64>, AppError> {
        self.bending_input(spelling)?;
        let (Some(t), Some(e)) = (self.thickness, self.young) else {
            return Ok(self.et);
        };
        let et = e * t;
        match self.et {
            Some(given) if (given - et).abs() > ET_MISMATCH * et => Err(at(
                "et",
                format!(
                    "{} = {} and {} × {} = {} N/m cannot be combined: give either Et or E and t",
                    spelling.key("et"),
                    readable(given),
                    spelling.key("young"),
                    spelling.key("thickness"),
                    readable(et)
                ),
            )),
            _ => Ok(Some(et)),
        }
    }

    /// The structure of `input` (resolved from these parameters, `swept`
    /// the sweep's parameter if any): the plate of the bending input
    /// given, else the membrane.
    ///
    /// # Errors
    /// As [`RawInput::bending_input`]; [`AppError::Named`] for an SI
    /// bending with dimensionless input or a λ_D with a λ_E sweep.
    pub(super) fn structure(
        &self,
        input: &Input,
        swept: Option<Swept>,
        spelling: &dyn Spelling,
    ) -> Result<StructureChoice, AppError> {
        let Some(key) = self.bending_input(spelling)? else {
            return Ok(StructureChoice::Membrane);
        };
        let d = &input.dimensionless;
        let d_bar = match (key, input.si) {
            ("d_bar", _) => self.d_bar.unwrap_or(f64::NAN),
            ("lambda_d", _) if swept == Some(Swept::LambdaE) => {
                return Err(at(
                    key,
                    format!(
                        "{} and {} cannot be combined: a sweep holds D̄ = λ_E²/λ_D fixed; give {}",
                        spelling.key(key),
                        spelling.swept(Swept::LambdaE),
                        spelling.key("d_bar")
                    ),
                ))
            }
            ("lambda_d", _) => crate::tabor_plate::d_bar_of_lambda_d(d.lambda_e, self.lambda_d.unwrap_or(f64::NAN)),
            (_, None) => {
                return Err(at(
                    key,
                    format!(
                        "{} needs the SI input (D̄ = D/(Et z0²)); with dimensionless input give {} or {}",
                        spelling.key(key),
                        spelling.key("d_bar"),
                        spelling.key("lambda_d")
                    ),
                ))
            }
            (_, Some(si)) => {
                let bending = match (self.bending_stiffness, self.thickness, self.young) {
                    (Some(b), ..) => b,
                    (None, Some(t), Some(e)) => plate_bending(e, t, si.nu),
                    _ => f64::NAN,
                };
                d_bar_of(bending, si.et, si.z0)
            }
        };
        StructureChoice::plate(d_bar).map_err(|p| {
            let p = crate::error::ParameterError {
                name: format!("d_bar (derived from {})", spelling.key(key)),
                ..p
            };
            AppError::Parameter(p)
        })
    }

    /// Refuse a map `axis` (`which`: `x` or `y`) along which the plate's
    /// `D̄` of these parameters would change: λ_E or λ with a λ_D, `et`
    /// or `z0` with an SI bending, and the λ axis (the membrane's λ_E)
    /// with any bending.
    ///
    /// # Errors
    /// [`AppError::Named`] naming the bending input.
    pub(super) fn check_bending_axis(
        &self,
        (which, axis): (&str, MapAxis),
        spelling: &dyn Spelling,
    ) -> Result<(), AppError> {
        let Some(key) = self.bending_input(spelling)? else {
            return Ok(());
        };
        let fixed = |why: &'static str| (why, spelling.key("d_bar"));
        let (why, instead) = match (axis, key) {
            (MapAxis::Lambda, _) => (
                "the λ axis is the membrane's λ_E",
                format!("--{which} {}", MapAxis::LambdaE.flag()),
            ),
            (MapAxis::LambdaE, "lambda_d") => fixed("a map holds D̄ = λ_E²/λ_D fixed"),
            (MapAxis::Et | MapAxis::Z0, "bending_stiffness" | "thickness") => {
                fixed("a map holds D̄ = D/(Et z0²) fixed")
            }
            _ => return Ok(()),
        };
        Err(at(
            key,
            format!(
                "{} and {} cannot be combined: {why}; give {instead}",
                spelling.axis(which, axis),
                spelling.key(key),
            ),
        ))
    }
}
