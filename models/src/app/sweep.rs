//! The sweep job: F_c along a log-spaced range of one sub-parameter by
//! warm-started fold solves, rows handed over in order as they are done.

use std::collections::BTreeMap;
use std::str::FromStr;

use serde::ser::{SerializeStruct, Serializer};

use super::log_spaced::log_spaced;
use super::structure::on_structure;
use super::sweep_threads::sweep_parallel;
use super::{AppError, Cancel, StructureChoice};
use crate::error::ParameterError;
use crate::micro::SweepPoint;
use crate::tabor::Dimensionless;
use crate::traction::LawSpec;

/// A sweepable sub-parameter.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Swept {
    /// λ_E.
    LambdaE,
    /// λ_T.
    LambdaT,
    /// λ_p.
    LambdaP,
}

impl Swept {
    /// Every sweepable parameter.
    pub const ALL: [Swept; 3] = [Self::LambdaE, Self::LambdaT, Self::LambdaP];

    /// Its spelling (`lambda-e`), as [`FromStr`] reads it.
    pub fn flag(self) -> &'static str {
        match self {
            Self::LambdaE => "lambda-e",
            Self::LambdaT => "lambda-t",
            Self::LambdaP => "lambda-p",
        }
    }

    /// The CSV column (and the JSON key of the pull-off report).
    pub fn column(self) -> &'static str {
        match self {
            Self::LambdaE => "lambda_E",
            Self::LambdaT => "lambda_T",
            Self::LambdaP => "lambda_p",
        }
    }

    /// The library's name of the parameter (as in [`ParameterError`]s).
    pub fn name(self) -> &'static str {
        match self {
            Self::LambdaE => "lambda_e",
            Self::LambdaT => "lambda_t",
            Self::LambdaP => "lambda_p",
        }
    }

    /// The SI input that this parameter replaces when swept from SI input
    /// (`t_pre` for λ_T, `p` for λ_p; none for λ_E, which the sweep sets
    /// together with the others the SI input gives).
    pub fn si_name(self) -> Option<&'static str> {
        match self {
            Self::LambdaE => None,
            Self::LambdaT => Some("t_pre"),
            Self::LambdaP => Some("p"),
        }
    }

    /// Set it in `d`.
    pub fn set(self, d: &mut Dimensionless, v: f64) {
        match self {
            Self::LambdaE => d.lambda_e = v,
            Self::LambdaT => d.lambda_t = v,
            Self::LambdaP => d.lambda_p = v,
        }
    }

    /// Its value in `d`.
    pub fn get(self, d: &Dimensionless) -> f64 {
        match self {
            Self::LambdaE => d.lambda_e,
            Self::LambdaT => d.lambda_t,
            Self::LambdaP => d.lambda_p,
        }
    }
}

impl FromStr for Swept {
    type Err = String;

    fn from_str(text: &str) -> Result<Self, String> {
        Self::ALL
            .into_iter()
            .find(|s| s.flag() == text)
            .ok_or_else(|| format!("\"{text}\" is not one of lambda-e, lambda-t, lambda-p"))
    }
}

/// Allowed numbers of sweep points (more would only allocate).
pub const POINTS: std::ops::RangeInclusive<usize> = 2..=100_000;

/// Check a number of points.
///
/// # Errors
/// [`AppError::Input`] outside [`POINTS`], naming it `name`.
pub fn check_points(points: usize, name: &str) -> Result<(), AppError> {
    if POINTS.contains(&points) {
        return Ok(());
    }
    Err(AppError::Input(format!(
        "{name} = {points} is outside [{}, {}]",
        POINTS.start(),
        POINTS.end()
    )))
}

/// What to sweep: the base input, the structure, the law, the swept
/// parameter and its log-spaced range. Sweeps run at the default
/// tolerance; a plate's `D̄` is the same at every point.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct SweepSpec {
    /// The other parameters (the swept one is replaced).
    pub base: Dimensionless,
    /// The structure (default the membrane).
    #[serde(default)]
    pub structure: StructureChoice,
    /// The traction law.
    #[serde(default)]
    pub law: LawSpec,
    /// The swept parameter.
    pub parameter: Swept,
    /// First value.
    pub from: f64,
    /// Last value.
    pub to: f64,
    /// Number of points, in [`POINTS`].
    pub points: usize,
}

impl SweepSpec {
    /// The inputs of the sweep, from `from` to `to`.
    ///
    /// # Errors
    /// [`AppError::Input`] for a number of points outside [`POINTS`], an
    /// [`AppError::Parameter`] named `from` or `to` for an end that is not
    /// positive and finite or outside the parameter's range.
    pub fn inputs(&self) -> Result<Vec<Dimensionless>, AppError> {
        let (base, parameter, points) = (self.base, self.parameter, self.points);
        check_points(points, "points")?;
        for (name, v) in [("from", self.from), ("to", self.to)] {
            if !(v > 0.0 && v.is_finite()) {
                return Err(ParameterError::new(name, v, "(0, inf)").into());
            }
            let mut d = base;
            parameter.set(&mut d, v);
            d.validate().map_err(|p| {
                let own = p.name == parameter.name();
                ParameterError {
                    name: if own { name.to_string() } else { p.name },
                    ..p
                }
            })?;
        }
        let inputs: Vec<Dimensionless> = log_spaced(self.from, self.to, points)
            .into_iter()
            .map(|v| {
                let mut d = base;
                parameter.set(&mut d, v);
                d
            })
            .collect();
        for d in &inputs {
            d.validate()?;
        }
        Ok(inputs)
    }
}

/// One row of a sweep: `<swept>,lambda,F_c,F_c_error,H_c,warm` when
/// serialized, with the whole point beside.
#[derive(Clone, Debug)]
pub struct SweepRow {
    /// The swept parameter (names the first column).
    pub parameter: Swept,
    /// The point.
    pub point: SweepPoint,
}

impl serde::Serialize for SweepRow {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        let (p, pull) = (&self.point, &self.point.pull_off);
        let mut row = serializer.serialize_struct("SweepRow", 6)?;
        row.serialize_field(self.parameter.column(), &self.parameter.get(&p.input))?;
        row.serialize_field("lambda", &p.lambda)?;
        row.serialize_field("F_c", &pull.f_c)?;
        row.serialize_field("F_c_error", &pull.f_c_error)?;
        row.serialize_field("H_c", &pull.h_c)?;
        row.serialize_field("warm", &u8::from(p.warm))?;
        row.end()
    }
}

/// What a sweep computed.
#[derive(Debug)]
pub struct SweepOutcome {
    /// The rows in the order of the range, up to the first missing one.
    pub rows: Vec<SweepRow>,
    /// Points asked for.
    pub requested: usize,
    /// The first point that failed (its index in the range) and why; the
    /// rows before it are kept.
    pub failure: Option<(usize, AppError)>,
    /// Whether the sweep was cancelled (by the token or by the row callback).
    pub cancelled: bool,
}

/// Sweep `spec`, handing each row to `on_row` in the order of the range as
/// soon as all before it are done; `on_row` returns `false` to stop.
///
/// With `jobs > 1` the range is swept from both ends at once (the rows are
/// the same, see `sweep_threads`). Once `cancel` is raised or `on_row`
/// declines, every part stops after its current point and the rows so far
/// are returned.
///
/// # Errors
/// [`AppError`] for a bad range (before any solve); failures of points are
/// [`SweepOutcome::failure`].
pub fn sweep(
    spec: &SweepSpec,
    jobs: usize,
    cancel: &Cancel,
    on_row: &mut dyn FnMut(&SweepRow) -> bool,
) -> Result<SweepOutcome, AppError> {
    let inputs = spec.inputs()?;
    let law = spec.law.build()?;
    let declined = Cancel::new();
    let stop = || declined.is_cancelled() || cancel.is_cancelled();
    let mut rows: Vec<SweepRow> = Vec::with_capacity(inputs.len());
    let mut failure = None;
    let structure = spec.structure;
    let receive = |rx: std::sync::mpsc::Receiver<super::sweep_threads::Indexed>| {
        // Points come out of order (the upper part of the range is swept
        // downward); rows are handed over in order.
        let mut pending = BTreeMap::new();
        for (k, result) in rx {
            pending.insert(k, result);
            while failure.is_none() && !declined.is_cancelled() {
                let Some(result) = pending.remove(&rows.len()) else {
                    break;
                };
                match result {
                    Ok(mut point) => {
                        point.lambda = structure.lambda(&point.input);
                        let row = SweepRow {
                            parameter: spec.parameter,
                            point,
                        };
                        if !on_row(&row) {
                            declined.cancel();
                        }
                        rows.push(row);
                    }
                    Err(e) => {
                        failure = Some((rows.len(), AppError::from(e)));
                        declined.cancel();
                    }
                }
            }
        }
    };
    on_structure!(structure, |s| sweep_parallel(
        &law,
        &s,
        &inputs,
        jobs.max(1),
        &stop,
        receive
    ));
    let cancelled = failure.is_none() && rows.len() < inputs.len();
    Ok(SweepOutcome {
        rows,
        requested: inputs.len(),
        failure,
        cancelled,
    })
}
