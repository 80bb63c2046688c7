//! Keyword arguments → the app's inputs, with the command line's checks and
//! wording (`rs and lambda_e cannot be combined: …`, `rf_bar is required
//! with lambda_e`), parameters named as the Python caller wrote them.

use pyo3::prelude::*;
use pyo3::types::PyDict;
use tabor_models::app::{Input, MacroJob, MacroSi, Swept, DEFAULT_NU};
use tabor_models::jkr::MacroInput;
use tabor_models::tabor::{Dimensionless, SiInput};
use tabor_models::traction::{LawSpec, LawSpecError, LAW_SPELLINGS};

use crate::errors::Failure;

/// Keyword arguments by name, `None` when absent or `None`.
pub struct Keywords(Vec<(String, Option<f64>)>);

impl Keywords {
    /// The float keywords of `dict` (every value `None` or a float).
    ///
    /// # Errors
    /// A `TypeError` for a value that is not a number.
    pub fn extract(dict: &Bound<'_, PyDict>) -> PyResult<Self> {
        let mut all = Vec::new();
        for (k, v) in dict.iter() {
            all.push((k.extract::<String>()?, v.extract::<Option<f64>>()?));
        }
        Ok(Self(all))
    }

    /// The value of `key`.
    pub fn get(&self, key: &str) -> Option<f64> {
        self.0.iter().find(|(k, _)| k == key).and_then(|(_, v)| *v)
    }

    /// The first of `keys` given a value.
    fn first<'k>(&self, keys: &[&'k str]) -> Option<&'k str> {
        keys.iter().copied().find(|k| self.get(k).is_some())
    }

    /// Refuse SI and dimensionless keywords given together, naming one of
    /// each and listing both sets; the first dimensionless one given.
    fn exclusive<'k>(
        &self,
        si: &[&str],
        dimensionless: &[&'k str],
    ) -> Result<Option<&'k str>, Failure> {
        if let (Some(s), Some(d)) = (self.first(si), self.first(dimensionless)) {
            return Err(Failure::Input(
                format!(
                    "{s} and {d} cannot be combined: give either the SI input ({}) or the dimensionless one ({})",
                    si.join(", "),
                    dimensionless.join(", ")
                ),
                Some(s.to_string()),
            ));
        }
        Ok(self.first(dimensionless))
    }

    /// The value of `key`, required with the reason `why`.
    fn need(&self, key: &str, why: &str) -> Result<f64, Failure> {
        self.get(key)
            .ok_or_else(|| Failure::Input(format!("{key} is required {why}"), Some(key.into())))
    }
}

/// SI keywords of the micro model.
const SI: [&str; 7] = ["et", "gamma", "rs", "rf", "z0", "t_pre", "p"];
/// Dimensionless keywords of the micro model.
const DIMENSIONLESS: [&str; 4] = ["lambda_e", "rf_bar", "lambda_t", "lambda_p"];

/// The law spelled `text` (default LJ 3–9).
///
/// # Errors
/// [`Failure::Input`] naming `law`, the text and the accepted spellings, or
/// the law's parameter out of range.
pub fn law(text: Option<&str>) -> Result<LawSpec, Failure> {
    let Some(text) = text else {
        return Ok(LawSpec::default());
    };
    text.parse().map_err(|e| {
        let message = match e {
            LawSpecError::Unknown(_) => format!("law = {text:?} is not one of {LAW_SPELLINGS}"),
            LawSpecError::Parameter(p) => format!("law = {text:?}: {p}"),
            LawSpecError::Table(t) => format!("law = {text:?}: {t}"),
        };
        Failure::Input(message, Some("law".into()))
    })
}

/// The micro-model input of `kw` (a sweep of `swept` sets that λ itself,
/// so it and the SI input it replaces may not be given).
///
/// # Errors
/// [`Failure`] for conflicting, missing or out-of-range input.
pub fn micro(kw: &Keywords, swept: Option<Swept>) -> Result<Input, Failure> {
    let dimensionless = kw.exclusive(&SI, &DIMENSIONLESS)?;
    if let Some(swept) = swept {
        if let Some(key) = kw
            .first(&[swept.name()])
            .or_else(|| swept.si_name().and_then(|k| kw.first(&[k])))
        {
            return Err(Failure::Input(
                format!(
                    "sweep({:?}) and {key} cannot be combined: the sweep sets {}",
                    swept.name(),
                    swept.column()
                ),
                Some(key.into()),
            ));
        }
    }
    let nu = kw.get("nu").unwrap_or(DEFAULT_NU);
    if let Some(d) = dimensionless {
        let with = format!("with {d}");
        let d = Dimensionless {
            // The swept λ is set by the sweep; 1 stands in until then.
            lambda_e: match swept {
                Some(Swept::LambdaE) => 1.0,
                _ => kw.need("lambda_e", &with)?,
            },
            lambda_t: kw.get("lambda_t").unwrap_or(f64::INFINITY),
            lambda_p: kw.get("lambda_p").unwrap_or(f64::INFINITY),
            rf_bar: kw.need("rf_bar", &with)?,
            nu,
        };
        return Ok(Input::from_dimensionless(d)?);
    }
    let why = match swept {
        Some(Swept::LambdaE) => "(or give rf_bar)",
        _ => "(or give lambda_e and rf_bar)",
    };
    let si = SiInput {
        et: kw.need("et", why)?,
        gamma: kw.need("gamma", why)?,
        rs: kw.need("rs", why)?,
        rf: kw.need("rf", why)?,
        z0: kw.need("z0", why)?,
        t_pre: kw.get("t_pre").unwrap_or(0.0),
        p: kw.get("p").unwrap_or(0.0),
        nu,
    };
    Ok(Input::from_si_named(si, &str::to_string)?)
}

/// The SI input of `kw` for the Tabor parameters alone (the SI checks, not
/// the solver's range of the λ derived from them).
///
/// # Errors
/// [`Failure`] for a missing or out-of-range value.
pub fn si(kw: &Keywords) -> Result<SiInput, Failure> {
    let why = "for the Tabor parameters";
    let si = SiInput {
        et: kw.need("et", why)?,
        gamma: kw.need("gamma", why)?,
        rs: kw.need("rs", why)?,
        rf: kw.need("rf", why)?,
        z0: kw.need("z0", why)?,
        t_pre: kw.get("t_pre").unwrap_or(0.0),
        p: kw.get("p").unwrap_or(0.0),
        nu: kw.get("nu").unwrap_or(DEFAULT_NU),
    };
    si.validate()?;
    Ok(si)
}

/// The macro job of `kw`: the groups `gamma_bar`, `t_pre_bar`, `p_bar`,
/// `alpha`, or SI quantities.
///
/// # Errors
/// [`Failure`] for conflicting, missing or out-of-range input.
pub fn macro_job(kw: &Keywords) -> Result<MacroJob, Failure> {
    let si = ["et", "gamma", "rs", "rf", "t_pre", "p"];
    let groups = ["gamma_bar", "alpha", "t_pre_bar", "p_bar"];
    let nu = kw.get("nu").unwrap_or(DEFAULT_NU);
    if let Some(d) = kw.exclusive(&si, &groups)? {
        let with = format!("with {d}");
        let input = MacroInput {
            gamma: kw.need("gamma_bar", &with)?,
            t_pre: kw.get("t_pre_bar").unwrap_or(0.0),
            pressure: kw.get("p_bar").unwrap_or(0.0),
            alpha: kw.need("alpha", &with)?,
            nu,
        };
        return Ok(MacroJob::from_dimensionless(input)?);
    }
    let why = "(or give gamma_bar and alpha)";
    let si = MacroSi {
        et: kw.need("et", why)?,
        gamma: kw.need("gamma", why)?,
        rs: kw.need("rs", why)?,
        rf: kw.need("rf", why)?,
        t_pre: kw.get("t_pre").unwrap_or(0.0),
        p: kw.get("p").unwrap_or(0.0),
        nu,
    };
    Ok(MacroJob::from_si_named(si, &str::to_string)?)
}
