//! `tabor._tabor`: the extension behind the Python package `tabor`. Each
//! function runs one job of `tabor_models::app` with the GIL released and
//! panics caught, and returns the command line's JSON of its result; the
//! pure-Python layer (`python/tabor/`) documents the functions and turns
//! the JSON into result objects.

mod args;
mod errors;
mod infer_job;
mod jobs;
mod map_job;
mod watch;

use pyo3::prelude::*;
use pyo3::types::{PyDict, PyTuple};

use args::Keywords;
use errors::{detached, raise, Failure};

/// A watched job's JSON and the exception that stopped it (or None).
fn watched_result(py: Python<'_>, watched: watch::Watched<String>) -> PyResult<Py<PyTuple>> {
    let (result, stopped) = watched;
    let json = raise(py, result)?;
    let stopped = stopped.map(|e| e.into_value(py));
    Ok(PyTuple::new(
        py,
        [
            json.into_pyobject(py)?.into_any(),
            stopped.into_pyobject(py)?.into_any(),
        ],
    )?
    .unbind())
}

/// Pull-off force of one input (JSON of `PullOffReport`).
#[pyfunction]
#[pyo3(signature = (params, law=None, tol=None))]
fn pull_off(
    py: Python<'_>,
    params: &Bound<'_, PyDict>,
    law: Option<&str>,
    tol: Option<f64>,
) -> PyResult<String> {
    let kw = Keywords::extract(params)?;
    raise(
        py,
        detached(py, || jobs::pull_off(&jobs::input(&kw, law, tol)?)),
    )
}

/// λ, λ_E, λ_T, λ_p, 𝓡_f of SI input, without solving (JSON).
#[pyfunction]
fn tabor_parameters(py: Python<'_>, params: &Bound<'_, PyDict>) -> PyResult<String> {
    let kw = Keywords::extract(params)?;
    raise(
        py,
        errors::guarded(|| jobs::tabor_parameters(&kw.micro(None).si(&args::Keyword)?)),
    )
}

/// A sweep: (JSON, exception that stopped it or None).
#[pyfunction]
#[pyo3(signature = (parameter, values, params, law=None, jobs=None, progress=None))]
fn sweep(
    py: Python<'_>,
    parameter: &str,
    values: Vec<f64>,
    params: &Bound<'_, PyDict>,
    law: Option<&str>,
    jobs: Option<usize>,
    progress: Option<Py<PyAny>>,
) -> PyResult<Py<PyTuple>> {
    let kw = Keywords::extract(params)?;
    let spec = raise(
        py,
        errors::guarded(|| jobs::sweep_spec(jobs::swept(parameter)?, &values, &kw, law)),
    )?;
    let total = Some(spec.points);
    let run = watch::watched(py, progress, total, |cancel, done| {
        jobs::sweep(&spec, jobs, cancel, done)
    });
    watched_result(py, run)
}

/// A retraction curve: (JSON, exception that stopped it or None).
#[pyfunction]
#[pyo3(signature = (params, law=None, tol=None, h_max=None, progress=None))]
fn curve(
    py: Python<'_>,
    params: &Bound<'_, PyDict>,
    law: Option<&str>,
    tol: Option<f64>,
    h_max: Option<f64>,
    progress: Option<Py<PyAny>>,
) -> PyResult<Py<PyTuple>> {
    let kw = Keywords::extract(params)?;
    let input = raise(py, errors::guarded(|| jobs::input(&kw, law, tol)))?;
    if let Some(h) = h_max {
        raise(py, tabor_models::app::check_h_max(h).map_err(Failure::from))?;
    }
    let run = watch::watched(py, progress, None, |cancel, done| {
        jobs::curve(&input, h_max, cancel, done)
    });
    watched_result(py, run)
}

/// The macro (JKR-type) pull-off and branch (JSON).
#[pyfunction]
#[pyo3(name = "macro", signature = (params, a_max=None))]
fn macro_(py: Python<'_>, params: &Bound<'_, PyDict>, a_max: Option<f64>) -> PyResult<String> {
    let kw = Keywords::extract(params)?;
    raise(py, detached(py, || jobs::macro_job(&kw, a_max)))
}

/// The rigid and pressurized Bradley values and curves (JSON).
#[pyfunction]
#[pyo3(signature = (params, law=None, h_max=5.0, points=521))]
fn bradley(
    py: Python<'_>,
    params: &Bound<'_, PyDict>,
    law: Option<&str>,
    h_max: f64,
    points: usize,
) -> PyResult<String> {
    let kw = Keywords::extract(params)?;
    raise(
        py,
        detached(py, || {
            jobs::bradley(&jobs::input(&kw, law, None)?, h_max, points)
        }),
    )
}

/// An inversion: (JSON, exception that stopped it or None). The solve is
/// not interrupted: Ctrl-C is raised when it returns.
#[pyfunction]
#[pyo3(signature = (params, unknown="gamma", law=None, tol=None))]
fn infer(
    py: Python<'_>,
    params: &Bound<'_, PyDict>,
    unknown: &str,
    law: Option<&str>,
    tol: Option<f64>,
) -> PyResult<Py<PyTuple>> {
    let kw = Keywords::extract(params)?;
    let spec = raise(
        py,
        errors::guarded(|| infer_job::spec(&kw, unknown, law, tol)),
    )?;
    let run = watch::watched(py, None, None, |_, _| infer_job::run(&spec));
    watched_result(py, run)
}

/// A map: (JSON, exception that stopped it or None).
#[pyfunction]
#[pyo3(signature = (x, x_range, y, y_range, points, params, law=None, jobs=None, progress=None))]
#[allow(clippy::too_many_arguments)]
fn map(
    py: Python<'_>,
    x: &str,
    x_range: (f64, f64),
    y: &str,
    y_range: (f64, f64),
    points: (usize, usize),
    params: &Bound<'_, PyDict>,
    law: Option<&str>,
    jobs: Option<usize>,
    progress: Option<Py<PyAny>>,
) -> PyResult<Py<PyTuple>> {
    let kw = Keywords::extract(params)?;
    let spec = raise(
        py,
        errors::guarded(|| map_job::spec(&kw, law, [(x, x_range), (y, y_range)], points)),
    )?;
    let total = Some(points.0 * points.1);
    let run = watch::watched(py, progress, total, |cancel, done| {
        map_job::run(&spec, jobs, cancel, done)
    });
    watched_result(py, run)
}

/// Panics inside the guarded boundary (for the test that no panic crosses
/// into Python).
#[pyfunction]
fn _panic_for_test(py: Python<'_>) -> PyResult<()> {
    raise(
        py,
        detached(py, || -> Result<(), Failure> { panic!("a test panic") }),
    )
}

/// The extension module.
#[pymodule]
fn _tabor(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(pull_off, m)?)?;
    m.add_function(wrap_pyfunction!(tabor_parameters, m)?)?;
    m.add_function(wrap_pyfunction!(sweep, m)?)?;
    m.add_function(wrap_pyfunction!(curve, m)?)?;
    m.add_function(wrap_pyfunction!(macro_, m)?)?;
    m.add_function(wrap_pyfunction!(bradley, m)?)?;
    m.add_function(wrap_pyfunction!(infer, m)?)?;
    m.add_function(wrap_pyfunction!(map, m)?)?;
    m.add_function(wrap_pyfunction!(_panic_for_test, m)?)?;
    Ok(())
}
