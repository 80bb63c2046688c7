//! The input of `tabor infer` as the user gave it (flags or TOML keys,
//! each value possibly with an uncertainty and a unit, read by
//! [`units::uncertain`]), parsed into the app's [`given::RawInfer`].

use tabor_models::app::infer::Field;
use tabor_models::app::{given, InferSpec, Unknown};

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
    /// A plate's bending stiffness (`"1.4 eV"`, N·m; exact).
    pub bending_stiffness: Option<String>,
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

    /// The inputs parsed from their texts.
    ///
    /// # Errors
    /// [`JobError::Input`] for a malformed value or unit.
    pub fn parsed(&self, naming: Naming) -> Result<given::RawInfer, JobError> {
        let force = self
            .force
            .as_ref()
            .map(|text| units::uncertain(&naming.key("force"), text, FORCE, self.unit_optional))
            .transpose()?;
        let mut values = Vec::new();
        for field in Field::ALL {
            if let Some(q) = self.get(field, naming)? {
                values.push((field, q));
            }
        }
        let key = naming.key("bending_stiffness");
        let bending = self
            .bending_stiffness
            .as_ref()
            .map(|text| {
                let q = units::uncertain(&key, text, units::BENDING, self.unit_optional)?;
                match q.sigma {
                    0.0 => Ok(q.value),
                    _ => Err(JobError::Input(format!(
                        "{key} = \"{text}\": an uncertainty of the bending stiffness is not propagated; give it exact"
                    ))),
                }
            })
            .transpose()?;
        Ok(given::RawInfer {
            force,
            values,
            unknown: self.unknown,
            law: self.law.clone(),
            tol: self.tol,
            bending_stiffness: bending,
        })
    }

    /// The inversion, checked before any solve ([`given::RawInfer::resolve`]).
    ///
    /// # Errors
    /// [`JobError::Input`] for a missing, conflicting or malformed input,
    /// [`JobError::Parameter`] under the user's name for one out of range.
    pub fn resolve(&self, naming: Naming, force_required: bool) -> Result<InferSpec, JobError> {
        Ok(self.parsed(naming)?.resolve(&naming, force_required)?)
    }
}
