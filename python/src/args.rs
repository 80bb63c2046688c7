//! Keyword arguments → the app's raw, as-given parameters
//! ([`tabor_models::app::given`], which resolves them with the command
//! line's checks and wording), parameters named as the Python caller wrote
//! them ([`Keyword`]).

use pyo3::prelude::*;
use pyo3::types::PyDict;
use tabor_models::app::given::{RawInput, RawMacro, Spelling};
use tabor_models::app::{MapAxis, Swept};

/// How Python spells the library's names: the keyword itself, except
/// `tolerance` (`tol`) and a sweep's `from`, `to` and `points`
/// (`values[0]`, `values[-1]`, `len(values)`).
pub struct Keyword;

impl Spelling for Keyword {
    fn key(&self, name: &str) -> String {
        match name {
            "tolerance" => "tol",
            "from" => "values[0]",
            "to" => "values[-1]",
            "points" => "len(values)",
            other => other,
        }
        .to_string()
    }

    /// `sweep("lambda_e")`.
    fn swept(&self, swept: Swept) -> String {
        format!("sweep({:?})", swept.name())
    }

    /// `x="lambda_e"`.
    fn axis(&self, which: &str, axis: MapAxis) -> String {
        format!("{which}={:?}", axis.flag().replace('-', "_"))
    }
}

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

    /// The micro-model parameters, with the law spelled `law`.
    pub fn micro(&self, law: Option<&str>) -> RawInput {
        let g = |k| self.get(k);
        RawInput {
            lambda_e: g("lambda_e"),
            lambda_t: g("lambda_t"),
            lambda_p: g("lambda_p"),
            rf_bar: g("rf_bar"),
            et: g("et"),
            gamma: g("gamma"),
            rs: g("rs"),
            rf: g("rf"),
            z0: g("z0"),
            t_pre: g("t_pre"),
            p: g("p"),
            nu: g("nu"),
            law: law.map(str::to_string),
            bending_stiffness: g("bending_stiffness"),
            thickness: g("thickness"),
            young: g("young"),
            d_bar: g("d_bar"),
            lambda_d: g("lambda_d"),
        }
    }

    /// The macro-model parameters.
    pub fn macro_input(&self) -> RawMacro {
        let g = |k| self.get(k);
        RawMacro {
            gamma_bar: g("gamma_bar"),
            t_pre_bar: g("t_pre_bar"),
            p_bar: g("p_bar"),
            alpha: g("alpha"),
            et: g("et"),
            gamma: g("gamma"),
            rs: g("rs"),
            rf: g("rf"),
            t_pre: g("t_pre"),
            p: g("p"),
            nu: g("nu"),
        }
    }
}
