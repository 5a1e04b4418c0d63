//! Rust → Python: a report to a Python object through its serde form
//! (`pythonize`: dicts, lists, floats, `None`; no JSON text), errors to
//! `ValueError` (bad input) or `RuntimeError` (a failed computation).

use pipedyn::AnalysisError;
use pyo3::exceptions::{PyRuntimeError, PyValueError};
use pyo3::prelude::*;
use serde::Serialize;

/// The Python exception of a facade error.
pub fn analysis_err(e: AnalysisError) -> PyErr {
    match e {
        AnalysisError::Input(m) => PyValueError::new_err(m),
        AnalysisError::Compute(m) => PyRuntimeError::new_err(m),
        // Only a run whose caller set the flag stops so; `run::run` raises
        // the caller's own exception first.
        AnalysisError::Cancelled => {
            pyo3::exceptions::PyKeyboardInterrupt::new_err("the computation was cancelled")
        }
    }
}

/// A report as Python objects.
pub fn to_py<'py, T: Serialize>(py: Python<'py>, value: &T) -> PyResult<Bound<'py, PyAny>> {
    pythonize::pythonize(py, value)
        .map_err(|e| PyRuntimeError::new_err(format!("cannot convert the result: {e}")))
}

/// A report as a dict with its `warnings` list added (reports keep their
/// warnings out of the serialization; Python shows them as warnings).
pub fn report<'py, T: Serialize>(
    py: Python<'py>,
    value: &T,
    warnings: &[String],
) -> PyResult<Bound<'py, PyAny>> {
    let obj = to_py(py, value)?;
    obj.set_item("warnings", warnings.to_vec())?;
    Ok(obj)
}
