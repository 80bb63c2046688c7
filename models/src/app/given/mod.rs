//! The parameters of a job as the caller was given them (command-line
//! flags, TOML keys, Python keywords), each absent unless given, and their
//! resolution into the app's inputs: which of the SI and dimensionless
//! sets was chosen, what is missing, what conflicts, in messages that name
//! the parameters as the caller spells them ([`Spelling`]).
//!
//! Errors: a conflicting or missing parameter is [`AppError::Named`] (the
//! message spelled, the parameter under the library's name); a value out
//! of range is [`AppError::Parameter`] renamed by [`Spelling::parameter`];
//! a λ derived from valid SI values but out of range is [`AppError::Input`].

mod bending;
mod infer;
mod macro_input;
mod micro;
mod table;

pub use infer::{RawInfer, Uncertain};
pub use macro_input::RawMacro;
pub use micro::RawInput;

use super::{AppError, MapAxis, Swept};
use crate::error::ParameterError;
use crate::traction::{LawSpec, LawSpecError, LAW_SPELLINGS};

/// How a caller spells the library's parameter names.
pub trait Spelling {
    /// The caller's name of the library's parameter `name` (`lambda_e` →
    /// `--lambda-e`; `from` → `sweep.from`).
    fn key(&self, name: &str) -> String;

    /// How the caller chose the swept parameter (`sweep --lambda-e`).
    fn swept(&self, swept: Swept) -> String;

    /// How the caller chose `axis` as the map's axis `which` (`x` or `y`).
    fn axis(&self, which: &str, axis: MapAxis) -> String;

    /// `p` under the caller's name of its parameter.
    fn parameter(&self, p: ParameterError) -> ParameterError {
        ParameterError {
            name: self.key(&p.name),
            ..p
        }
    }

    /// `e` with a parameter out of range renamed.
    fn named(&self, e: AppError) -> AppError {
        match e {
            AppError::Parameter(p) => AppError::Parameter(self.parameter(p)),
            other => other,
        }
    }
}

/// Bad input naming `parameter` (the library's name).
fn at(parameter: &str, message: String) -> AppError {
    AppError::Named {
        parameter: parameter.to_string(),
        message,
    }
}

/// The law spelled `text` (default LJ 3–9).
///
/// # Errors
/// [`AppError::Named`] `law` with the text and the accepted spellings, or
/// the law's parameter out of range.
pub fn law(text: Option<&str>, spelling: &dyn Spelling) -> Result<LawSpec, AppError> {
    let Some(text) = text else {
        return Ok(LawSpec::default());
    };
    let key = spelling.key("law");
    text.parse().map_err(|e| {
        let message = match e {
            LawSpecError::Unknown(_) => format!("{key} = {text:?} is not one of {LAW_SPELLINGS}"),
            LawSpecError::Parameter(p) => format!("{key} = {text:?}: {p}"),
            LawSpecError::Table(t) => format!("{key} = {text:?}: {t}"),
        };
        at("law", message)
    })
}

/// Parameters under their library names with their values as given.
type Keys<'a> = [(&'static str, Option<f64>)];

/// The first key of `keys` given a value.
fn first(keys: &Keys<'_>) -> Option<&'static str> {
    keys.iter().find(|(_, v)| v.is_some()).map(|(k, _)| *k)
}

/// Refuse SI and dimensionless keys given together, naming one of each
/// and listing both sets; the first dimensionless key given, if any.
fn exclusive(
    si: &Keys<'_>,
    dimensionless: &Keys<'_>,
    spelling: &dyn Spelling,
) -> Result<Option<&'static str>, AppError> {
    let list = |keys: &Keys<'_>| {
        keys.iter()
            .map(|(k, _)| spelling.key(k))
            .collect::<Vec<_>>()
            .join(", ")
    };
    if let (Some(s), Some(d)) = (first(si), first(dimensionless)) {
        return Err(at(
            s,
            format!(
                "{} and {} cannot be combined: give either the SI input ({}) or the dimensionless one ({})",
                spelling.key(s),
                spelling.key(d),
                list(si),
                list(dimensionless)
            ),
        ));
    }
    Ok(first(dimensionless))
}

/// `value` of `key`, or the error that it is required `why` (`with
/// --lambda-e`, `(or give --lambda-e and --rf-bar)`).
fn need(
    value: Option<f64>,
    key: &str,
    why: &str,
    spelling: &dyn Spelling,
) -> Result<f64, AppError> {
    value.ok_or_else(|| at(key, format!("{} is required {why}", spelling.key(key))))
}

#[cfg(test)]
mod bending_tests;
#[cfg(test)]
mod tests;
