//! `tabor.infer`: the inversion's keywords (each value with an optional
//! `<name>_sigma`) → the app's [`RawInfer`], resolved as the command line
//! resolves `tabor infer`; the report as its `--json`.

use tabor_models::app::given::{RawInfer, Uncertain};
use tabor_models::app::infer::Field;
use tabor_models::app::{self, InferSpec, Unknown};

use crate::args::{Keyword, Keywords};
use crate::errors::Failure;
use crate::jobs::text;

/// The value of `name` with its `<name>_sigma` (default 0), if given.
///
/// # Errors
/// [`Failure::Input`] naming `<name>_sigma` given without `name`.
fn uncertain(kw: &Keywords, name: &str) -> Result<Option<Uncertain>, Failure> {
    let sigma = format!("{name}_sigma");
    match (kw.get(name), kw.get(&sigma)) {
        (Some(value), s) => Ok(Some(Uncertain {
            value,
            sigma: s.unwrap_or(0.0),
        })),
        (None, Some(_)) => Err(Failure::Input(
            format!("{sigma} needs {name} (the uncertainty of a value given)"),
            Some(sigma),
        )),
        (None, None) => Ok(None),
    }
}

/// The inversion of `kw` for `unknown` (`gamma`, `et`, `t_pre`), checked
/// before any solve.
///
/// # Errors
/// [`Failure`] for a missing, conflicting or out-of-range input.
pub fn spec(
    kw: &Keywords,
    unknown: &str,
    law: Option<&str>,
    tol: Option<f64>,
) -> Result<InferSpec, Failure> {
    let unknown: Unknown = unknown.parse().map_err(|e: String| {
        Failure::Input(
            format!("unknown = {}", e.replace("t-pre", "t_pre")),
            Some("unknown".into()),
        )
    })?;
    let mut values = Vec::new();
    for field in Field::ALL {
        if let Some(q) = uncertain(kw, field.name())? {
            values.push((field, q));
        }
    }
    let raw = RawInfer {
        force: uncertain(kw, "force")?,
        values,
        unknown: Some(unknown),
        law: law.map(str::to_string),
        tol,
        bending_stiffness: kw.get("bending_stiffness"),
    };
    Ok(raw.resolve(&Keyword, true)?)
}

/// The inversion's report as JSON.
pub fn run(spec: &InferSpec) -> Result<String, Failure> {
    text(&app::infer(spec)?)
}
