//! The parameters a map can span and the grid of inputs they give.

use std::str::FromStr;

use super::field::Field;
use super::log_spaced::log_spaced;
use super::{AppError, Input};
use crate::error::ParameterError;
use crate::tabor::{Dimensionless, SiInput};

/// A parameter of a map axis: a dimensionless one (the input then has to
/// be dimensionless) or an SI quantity of a given material (SI input).
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum MapAxis {
    /// λ_E (4.15).
    LambdaE,
    /// λ_T (4.16).
    LambdaT,
    /// λ_p (4.17).
    LambdaP,
    /// The combined λ (4.14) of a membrane without pretension or pressure,
    /// where it equals λ_E: the axis sets λ_E and refuses a λ_T or λ_p.
    /// (λ is not an input of the model; with pretension or pressure many
    /// sub-parameter sets share one λ.)
    Lambda,
    /// 𝓡_f = R_f/√(z0 R_s).
    RfBar,
    /// Et, N/m.
    Et,
    /// γ, J/m².
    Gamma,
    /// R_s, m.
    Rs,
    /// R_f, m.
    Rf,
    /// z0, m.
    Z0,
    /// T_pre, N/m.
    TPre,
    /// p, Pa.
    P,
}

impl MapAxis {
    /// Every axis parameter.
    pub const ALL: [MapAxis; 12] = [
        Self::LambdaE,
        Self::LambdaT,
        Self::LambdaP,
        Self::Lambda,
        Self::RfBar,
        Self::Et,
        Self::Gamma,
        Self::Rs,
        Self::Rf,
        Self::Z0,
        Self::TPre,
        Self::P,
    ];

    /// Its spelling (`lambda-e`, `rs`), as [`FromStr`] reads it.
    pub fn flag(self) -> &'static str {
        match self {
            Self::LambdaE => "lambda-e",
            Self::LambdaT => "lambda-t",
            Self::LambdaP => "lambda-p",
            Self::Lambda => "lambda",
            Self::RfBar => "rf-bar",
            Self::Et => "et",
            Self::Gamma => "gamma",
            Self::Rs => "rs",
            Self::Rf => "rf",
            Self::Z0 => "z0",
            Self::TPre => "t-pre",
            Self::P => "p",
        }
    }

    /// The SI input it sets, for an SI axis.
    pub fn field(self) -> Option<Field> {
        match self {
            Self::Et => Some(Field::Et),
            Self::Gamma => Some(Field::Gamma),
            Self::Rs => Some(Field::Rs),
            Self::Rf => Some(Field::Rf),
            Self::Z0 => Some(Field::Z0),
            Self::TPre => Some(Field::TPre),
            Self::P => Some(Field::P),
            Self::LambdaE | Self::LambdaT | Self::LambdaP | Self::Lambda | Self::RfBar => None,
        }
    }

    /// The library's name of the parameter it sets (`lambda_e`, `t_pre`;
    /// the λ axis sets `lambda_e`).
    pub fn name(self) -> &'static str {
        match self {
            Self::LambdaE | Self::Lambda => "lambda_e",
            Self::LambdaT => "lambda_t",
            Self::LambdaP => "lambda_p",
            Self::RfBar => "rf_bar",
            si => si.field().map_or("", Field::name),
        }
    }

    /// The CSV column (`lambda_E`, `lambda`, `rs`).
    pub fn column(self) -> &'static str {
        match self {
            Self::LambdaE => "lambda_E",
            Self::LambdaT => "lambda_T",
            Self::Lambda => "lambda",
            _ => self.name(),
        }
    }

    /// The axis label of a plot, with the unit of an SI quantity.
    pub fn label(self) -> &'static str {
        match self {
            Self::LambdaE => "λ_E",
            Self::LambdaT => "λ_T",
            Self::LambdaP => "λ_p",
            Self::Lambda => "λ (no pretension or pressure: λ = λ_E)",
            Self::RfBar => "𝓡_f",
            Self::Et => "Et (N/m)",
            Self::Gamma => "γ (J/m²)",
            Self::Rs => "R_s (m)",
            Self::Rf => "R_f (m)",
            Self::Z0 => "z0 (m)",
            Self::TPre => "T_pre (N/m)",
            Self::P => "p (Pa)",
        }
    }

    /// Whether it is an SI quantity.
    pub fn is_si(self) -> bool {
        self.field().is_some()
    }

    /// Set a dimensionless axis in `d` (SI axes are set by [`Self::set_si`]).
    fn set(self, d: &mut Dimensionless, v: f64) {
        match self {
            Self::LambdaE | Self::Lambda => d.lambda_e = v,
            Self::LambdaT => d.lambda_t = v,
            Self::LambdaP => d.lambda_p = v,
            Self::RfBar => d.rf_bar = v,
            _ => {}
        }
    }

    /// Set an SI axis in `si`.
    fn set_si(self, si: &mut SiInput, v: f64) {
        if let Some(field) = self.field() {
            *si = field.with(si, v);
        }
    }
}

impl FromStr for MapAxis {
    type Err = String;

    fn from_str(text: &str) -> Result<Self, String> {
        Self::ALL
            .into_iter()
            .find(|a| a.flag() == text)
            .ok_or_else(|| {
                let all: Vec<&str> = Self::ALL.iter().map(|a| a.flag()).collect();
                format!("\"{text}\" is not one of {}", all.join(", "))
            })
    }
}

/// Allowed points per axis.
pub const MAP_POINTS: std::ops::RangeInclusive<usize> = 2..=1000;

/// One axis: its parameter and a log-spaced range.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct MapRange {
    /// The parameter.
    pub axis: MapAxis,
    /// First value (> 0).
    pub from: f64,
    /// Last value (> 0).
    pub to: f64,
    /// Number of log-spaced points, in [`MAP_POINTS`].
    pub points: usize,
}

impl MapRange {
    /// The values from `from` to `to`, each computed from the lower end
    /// (a range and its reverse hold the same numbers).
    ///
    /// # Errors
    /// [`AppError::Parameter`] named `<name>_range` for an end that is not
    /// positive and finite, `<name>_points` for a count outside [`MAP_POINTS`].
    pub fn values(&self, name: &str) -> Result<Vec<f64>, AppError> {
        if !MAP_POINTS.contains(&self.points) {
            let range = format!("[{}, {}]", MAP_POINTS.start(), MAP_POINTS.end());
            return Err(
                ParameterError::new(format!("{name}_points"), self.points as f64, range).into(),
            );
        }
        for v in [self.from, self.to] {
            if !(v > 0.0 && v.is_finite()) {
                return Err(ParameterError::new(format!("{name}_range"), v, "(0, inf)").into());
            }
        }
        Ok(log_spaced(self.from, self.to, self.points))
    }
}

/// A point of a map's grid: its dimensionless input and, for SI input,
/// the force unit πγR_s in newtons.
#[derive(Clone, Copy, Debug)]
pub(super) struct GridPoint {
    /// The dimensionless input.
    pub input: Dimensionless,
    /// πγR_s (N) of the SI input there.
    pub force_unit: Option<f64>,
}

/// The grid point at `(x, y)` of a map over `base`.
///
/// # Errors
/// [`AppError::Input`] for an axis that does not fit the base (an SI axis
/// with dimensionless input or the reverse; the λ axis with a pretension
/// or pressure), [`AppError::Parameter`] (under the axis parameter's name)
/// for a point out of range.
pub(super) fn point(
    base: &Input,
    (x, vx): (MapAxis, f64),
    (y, vy): (MapAxis, f64),
) -> Result<GridPoint, AppError> {
    let (input, force_unit) = match base.si {
        Some(si) => {
            let mut si = si;
            x.set_si(&mut si, vx);
            y.set_si(&mut si, vy);
            let unit = std::f64::consts::PI * si.gamma * si.rs;
            (Input::from_si(si)?.dimensionless, Some(unit))
        }
        None => {
            let mut d = base.dimensionless;
            x.set(&mut d, vx);
            y.set(&mut d, vy);
            (d, None)
        }
    };
    input.validate()?;
    Ok(GridPoint { input, force_unit })
}

/// Check that the axes fit `base`: both SI with SI input, both
/// dimensionless with dimensionless input, distinct, the λ axis only
/// without pretension and pressure and without a λ_E axis beside it.
///
/// # Errors
/// [`AppError::Input`] saying which axis does not fit and why.
pub(super) fn check_axes(base: &Input, x: MapAxis, y: MapAxis) -> Result<(), AppError> {
    if x.name() == y.name() {
        return Err(AppError::Input(format!(
            "x = {} and y = {} set the same parameter ({})",
            x.flag(),
            y.flag(),
            x.name()
        )));
    }
    for axis in [x, y] {
        let si = base.si.is_some();
        if axis.is_si() != si {
            let (needs, given) = if si {
                ("dimensionless", "SI")
            } else {
                ("SI", "dimensionless")
            };
            return Err(AppError::Input(format!(
                "the axis {} needs {needs} input, the parameters given are {given}",
                axis.flag()
            )));
        }
        let d = base.dimensionless;
        let other = if axis == x { y } else { x };
        let pretension_or_pressure = (d.lambda_t.is_finite() && other != MapAxis::LambdaT)
            || (d.lambda_p.is_finite() && other != MapAxis::LambdaP)
            || matches!(other, MapAxis::LambdaT | MapAxis::LambdaP);
        if axis == MapAxis::Lambda && pretension_or_pressure {
            return Err(AppError::Input(
                "the axis lambda is lambda_E of a membrane without pretension or pressure: \
                 give no lambda_t or lambda_p (or map lambda-e)"
                    .into(),
            ));
        }
    }
    Ok(())
}
