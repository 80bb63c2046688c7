//! The input of `tabor infer` as the user gave it (flags or TOML keys,
//! each value possibly with an uncertainty and a unit, read by
//! [`units::uncertain`]) and its resolution into the app's [`InferSpec`].

use tabor_models::app::infer::Field;
use tabor_models::app::{InferSpec, Unknown, DEFAULT_NU, INFER_TOLERANCE};
use tabor_models::tabor::SiInput;
use tabor_models::traction::LawSpec;

use crate::exit::JobError;
use crate::naming::Naming;
use crate::units::{self, Uncertain, FORCE, LENGTH, PRESSURE, TENSION};

/// The units of each input.
pub fn units(field: Field) -> &'static [(&'static str, f64)] {
    match field {
        Field::Rs | Field::Rf | Field::Z0 => LENGTH,
        Field::P => PRESSURE,
        Field::Nu => &[],
        _ => TENSION,
    }
}

/// The texts of an inversion's inputs, each absent unless given.
#[derive(Clone, Debug, Default)]
pub struct RawInfer {
    /// The measured force (`"279.6 nN"`, `"2.796e-7 ± 1e-8"`).
    pub force: Option<String>,
    /// The SI inputs by field.
    pub values: Vec<(Field, String)>,
    /// What to infer (default γ).
    pub unknown: Option<Unknown>,
    /// The law's spelling.
    pub law: Option<String>,
    /// Relative tolerance on F_c.
    pub tol: Option<f64>,
    /// Whether a bare number is SI (the command line) or a unit is required (TOML).
    pub unit_optional: bool,
}

impl RawInfer {
    /// The value of `field` as given, parsed.
    ///
    /// # Errors
    /// [`JobError::Input`] for a malformed value or unit.
    pub fn get(&self, field: Field, naming: Naming) -> Result<Option<Uncertain>, JobError> {
        let Some((_, text)) = self.values.iter().find(|(f, _)| *f == field) else {
            return Ok(None);
        };
        let key = naming.key(field.name());
        if field == Field::Nu {
            return units::uncertain(&key, text, &[], true).map(Some);
        }
        units::uncertain(&key, text, units(field), self.unit_optional).map(Some)
    }

    /// The inversion, checked before any solve; `force_required` is false
    /// for a batch, whose forces come from its file (the spec's force is
    /// then a placeholder).
    ///
    /// # Errors
    /// [`JobError::Input`] for a missing, conflicting or malformed input,
    /// [`JobError::Parameter`] under the user's name for one out of range.
    pub fn resolve(&self, naming: Naming, force_required: bool) -> Result<InferSpec, JobError> {
        let n = |k: &str| naming.key(k);
        let unknown = self.unknown.unwrap_or(Unknown::Gamma);
        let law = match &self.law {
            Some(text) => naming.law(text).map_err(JobError::Input)?,
            None => LawSpec::default(),
        };
        let force = match &self.force {
            Some(text) => Some(units::uncertain(
                &n("force"),
                text,
                FORCE,
                self.unit_optional,
            )?),
            None if force_required => {
                return Err(JobError::Input(format!("{} is required", n("force"))))
            }
            None => None,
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
        for field in Field::ALL {
            let given = self.get(field, naming)?;
            if field == unknown.field() {
                if given.is_some() {
                    return Err(JobError::Input(format!(
                        "{} and {} = {} cannot be combined: it is the unknown",
                        n(field.name()),
                        n("unknown"),
                        unknown.flag()
                    )));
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
                    return Err(JobError::Input(format!(
                        "{} is required (or infer it: {} et)",
                        n("et"),
                        n("unknown")
                    )))
                }
                None => return Err(JobError::Input(format!("{} is required", n(field.name())))),
            }
        }
        let force = force.unwrap_or(Uncertain {
            value: 1.0,
            sigma: 0.0,
        });
        let spec = InferSpec {
            force: force.value,
            force_sigma: force.sigma,
            known,
            sigma,
            unknown,
            law,
            tolerance: self.tol.unwrap_or(INFER_TOLERANCE),
        };
        if force_required {
            spec.validate()
                .map_err(|e| JobError::from(e).named(naming))?;
        }
        Ok(spec)
    }
}
