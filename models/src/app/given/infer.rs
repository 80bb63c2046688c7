//! The inversion's inputs as given ([`RawInfer`]: values with their
//! uncertainties, already in SI units) and their resolution into an
//! [`InferSpec`].

use super::table::table_scales;
use super::{at, law, Spelling};
use crate::app::infer::Field;
use crate::app::{AppError, InferSpec, Unknown, DEFAULT_NU, INFER_TOLERANCE};
use crate::tabor::SiInput;

/// A value with its standard uncertainty (0: exact), SI.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Uncertain {
    /// The value.
    pub value: f64,
    /// Its standard uncertainty.
    pub sigma: f64,
}

/// The inputs of an inversion as given, each absent unless given.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct RawInfer {
    /// The measured pull-off force, N.
    pub force: Option<Uncertain>,
    /// The SI inputs given, by field.
    pub values: Vec<(Field, Uncertain)>,
    /// What to infer (default γ).
    pub unknown: Option<Unknown>,
    /// The law's spelling (default `lj-3-9`).
    pub law: Option<String>,
    /// Relative tolerance on F_c (default [`INFER_TOLERANCE`]).
    pub tol: Option<f64>,
    /// A plate's bending stiffness D, N·m (exact; `None`: the membrane).
    pub bending_stiffness: Option<f64>,
}

impl RawInfer {
    /// The value of `field` as given.
    fn get(&self, field: Field) -> Option<Uncertain> {
        self.values
            .iter()
            .find(|(f, _)| *f == field)
            .map(|(_, q)| *q)
    }

    /// The inversion, checked before any solve; `force_required` is false
    /// for a batch, whose forces come from its file (the spec's force is
    /// then a placeholder, and the inputs are not checked here).
    ///
    /// # Errors
    /// [`AppError::Named`] for a missing or conflicting input or a bad
    /// law, [`AppError::Parameter`] (spelled) for one out of range.
    pub fn resolve(
        &self,
        spelling: &dyn Spelling,
        force_required: bool,
    ) -> Result<InferSpec, AppError> {
        let n = |k: &str| spelling.key(k);
        let unknown = self.unknown.unwrap_or(Unknown::Gamma);
        let law = law(self.law.as_deref(), spelling)?;
        let force = match self.force {
            Some(force) => force,
            None if force_required => {
                return Err(at("force", format!("{} is required", n("force"))))
            }
            None => Uncertain {
                value: 1.0,
                sigma: 0.0,
            },
        };
        let mut known = SiInput {
            et: 0.0,
            gamma: 0.0,
            rs: 0.0,
            rf: 0.0,
            z0: 0.0,
            t_pre: 0.0,
            p: 0.0,
            nu: DEFAULT_NU,
        };
        let mut sigma = SiInput { nu: 0.0, ..known };
        let table = table_scales(&law, spelling)?;
        for field in Field::ALL {
            let mut given = self.get(field);
            if let (Some(own), Field::Gamma | Field::Z0) = (&table, field) {
                given = self.table_value(own, field, unknown, spelling)?;
            }
            let name = field.name();
            if field == unknown.field() {
                if given.is_some() {
                    return Err(at(
                        name,
                        format!(
                            "{} and {} = {} cannot be combined: it is the unknown",
                            n(name),
                            n("unknown"),
                            unknown.flag()
                        ),
                    ));
                }
                continue;
            }
            let optional = matches!(field, Field::TPre | Field::P | Field::Nu);
            match given {
                Some(q) => {
                    known = field.with(&known, q.value);
                    sigma = field.with(&sigma, q.sigma);
                }
                None if optional || !force_required => {}
                None if field == Field::Et => {
                    return Err(at(
                        name,
                        format!("{} is required (or infer it: {} et)", n("et"), n("unknown")),
                    ))
                }
                None => return Err(at(name, format!("{} is required", n(name)))),
            }
        }
        let spec = InferSpec {
            force: force.value,
            force_sigma: force.sigma,
            known,
            sigma,
            unknown,
            law,
            tolerance: self.tol.unwrap_or(INFER_TOLERANCE),
            bending_stiffness: self.bending_stiffness,
        };
        if force_required {
            spec.validate().map_err(|e| spelling.named(e))?;
        }
        Ok(spec)
    }

    /// z0 or γ (`field`) of an SI table, refusing it given or inferred.
    ///
    /// # Errors
    /// [`AppError::Named`] naming the field given, or `unknown`.
    fn table_value(
        &self,
        own: &super::table::TableScales,
        field: Field,
        unknown: Unknown,
        spelling: &dyn Spelling,
    ) -> Result<Option<Uncertain>, AppError> {
        let name = field.name();
        if self.get(field).is_some() {
            own.refuse(name, &spelling.key(name), name)?;
        }
        if unknown.field() == field {
            let what = format!("{} {}", spelling.key("unknown"), unknown.flag());
            own.refuse(name, &what, "unknown")?;
        }
        let value = if field == Field::Z0 {
            own.z0
        } else {
            own.gamma
        };
        Ok(Some(Uncertain { value, sigma: 0.0 }))
    }
}
