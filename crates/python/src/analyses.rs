//! One function per analysis of the facade: typed options in, the typed
//! report out as Python objects, the computation with the GIL released
//! (parallel inside Rust where the analysis is).

use pipedyn::critical::{CriticalOptions, critical as critical_report};
use pyo3::prelude::*;

use crate::case::NativeCase;
use crate::convert::{analysis_err, report};

/// `pipedyn::critical::critical`.
#[pyfunction]
#[pyo3(signature = (case, gamma_max = None, estimate = true))]
pub fn critical<'py>(
    py: Python<'py>,
    case: &NativeCase,
    gamma_max: Option<f64>,
    estimate: bool,
) -> PyResult<Bound<'py, PyAny>> {
    let p = case.prepared(py, estimate)?;
    let r = py
        .detach(|| critical_report(&p, &CriticalOptions { gamma_max }))
        .map_err(analysis_err)?;
    report(py, &r, &r.warnings)
}
