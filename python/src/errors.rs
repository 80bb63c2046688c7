//! The boundary between the app's errors (and panics) and Python's
//! exceptions: `tabor.InputError` (a `ValueError`) naming the parameter as
//! the Python caller wrote it, `tabor.SolverError` (a `RuntimeError`).

use std::any::Any;
use std::panic::{catch_unwind, AssertUnwindSafe};

use pyo3::prelude::*;
use pyo3::types::PyDict;
use tabor_models::app::given::Spelling;
use tabor_models::app::AppError;
use tabor_models::error::ParameterError;

use crate::args::Keyword;

/// Why a call produced no result, before it becomes a Python exception.
#[derive(Debug)]
pub enum Failure {
    /// From the app.
    App(AppError),
    /// Bad input found on this side (conflicting or missing keywords, a
    /// bad law or `values`), with the keyword it names.
    Input(String, Option<String>),
    /// A panic inside tabor, with its message.
    Panic(String),
}

impl From<AppError> for Failure {
    fn from(e: AppError) -> Self {
        Self::App(e)
    }
}

impl From<ParameterError> for Failure {
    fn from(e: ParameterError) -> Self {
        Self::App(e.into())
    }
}

/// The message of a panic payload.
fn panic_message(payload: Box<dyn Any + Send>) -> String {
    match payload.downcast::<String>() {
        Ok(s) => *s,
        Err(payload) => payload
            .downcast_ref::<&str>()
            .map_or_else(|| "(no message)".to_string(), |s| s.to_string()),
    }
}

/// Run `f`, a panic inside it becoming [`Failure::Panic`].
pub fn guarded<T>(f: impl FnOnce() -> Result<T, Failure>) -> Result<T, Failure> {
    catch_unwind(AssertUnwindSafe(f)).unwrap_or_else(|p| Err(Failure::Panic(panic_message(p))))
}

/// Run `f` with the GIL released, guarded against panics.
pub fn detached<T: Send>(
    py: Python<'_>,
    f: impl FnOnce() -> Result<T, Failure> + Send,
) -> Result<T, Failure> {
    py.allow_threads(|| guarded(f))
}

/// An instance of the exception class `name` of `tabor._errors`.
fn exception(py: Python<'_>, name: &str, message: String, kwargs: &Bound<'_, PyDict>) -> PyErr {
    let made = py
        .import("tabor._errors")
        .and_then(|m| m.getattr(name))
        .and_then(|class| class.call((message,), Some(kwargs)));
    match made {
        Ok(instance) => PyErr::from_value(instance),
        Err(e) => e,
    }
}

/// The Python exception of `failure`.
pub fn to_py(py: Python<'_>, failure: Failure) -> PyErr {
    let kwargs = PyDict::new(py);
    let (class, message) = match failure {
        Failure::App(AppError::Parameter(p)) => {
            let p = Keyword.parameter(p);
            let set = [
                kwargs.set_item("parameter", &p.name),
                kwargs.set_item("value", p.value),
                kwargs.set_item("range", &p.range),
            ];
            if let Some(Err(e)) = set.into_iter().find(Result::is_err) {
                return e;
            }
            ("InputError", p.to_string())
        }
        Failure::App(AppError::Input(m)) => ("InputError", m),
        Failure::App(AppError::Named { parameter, message }) => {
            if let Err(e) = kwargs.set_item("parameter", Keyword.key(&parameter)) {
                return e;
            }
            ("InputError", message)
        }
        Failure::Input(m, parameter) => {
            if let Err(e) = kwargs.set_item("parameter", parameter) {
                return e;
            }
            ("InputError", m)
        }
        Failure::App(AppError::Solver(m)) => ("SolverError", m),
        Failure::Panic(m) => (
            "SolverError",
            format!("internal error (a panic inside tabor; please report it): {m}"),
        ),
    };
    exception(py, class, message, &kwargs)
}

/// `result` as a Python result.
pub fn raise<T>(py: Python<'_>, result: Result<T, Failure>) -> PyResult<T> {
    result.map_err(|f| to_py(py, f))
}
