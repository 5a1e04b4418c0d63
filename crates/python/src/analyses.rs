//! One function per analysis of the facade: typed options in, the typed
//! report out as Python objects, the computation with the GIL released
//! (parallel inside Rust where the analysis is).

use pipedyn::critical::{CriticalOptions, critical as critical_report};
use pipedyn::run::Monitor;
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
    let r = crate::run::run(py, || {
        critical_report(&p, &CriticalOptions { gamma_max }, &Monitor::NONE)
    })?
    .map_err(analysis_err)?;
    report(py, &r, &r.warnings)
}

/// `pipedyn::convergence::convergence`.
#[pyfunction]
#[pyo3(signature = (case, gamma_l = None, n_w = None, orders = None, estimate = true))]
pub fn convergence<'py>(
    py: Python<'py>,
    case: &NativeCase,
    gamma_l: Option<f64>,
    n_w: Option<Vec<usize>>,
    orders: Option<usize>,
    estimate: bool,
) -> PyResult<Bound<'py, PyAny>> {
    use pipedyn::convergence::{ConvergenceOptions, convergence as run};
    let p = case.prepared(py, estimate)?;
    let options = ConvergenceOptions {
        gamma_l,
        n_w,
        orders,
    };
    let r = crate::run::run(py, || run(&p, &options, &Monitor::NONE))?.map_err(analysis_err)?;
    report(py, &r, &r.warnings)
}

/// `pipedyn::compare_slip::compare_slip`.
#[pyfunction]
#[pyo3(signature = (case, eps_g = None, divergence_only = false, gamma_max = None, estimate = true))]
pub fn compare_slip<'py>(
    py: Python<'py>,
    case: &NativeCase,
    eps_g: Option<Vec<f64>>,
    divergence_only: bool,
    gamma_max: Option<f64>,
    estimate: bool,
) -> PyResult<Bound<'py, PyAny>> {
    use pipedyn::compare_slip::{CompareSlipOptions, compare_slip as run};
    let p = case.prepared(py, estimate)?;
    let options = CompareSlipOptions {
        eps_g,
        divergence_only,
        gamma_max,
    };
    let r = crate::run::run(py, || run(&p, &options, &Monitor::NONE))?.map_err(analysis_err)?;
    report(py, &r, &r.warnings)
}

/// `pipedyn::registry::plugins`: every registered boundary model, slip
/// model and term.
#[pyfunction]
pub fn plugins(py: Python<'_>) -> PyResult<Bound<'_, PyAny>> {
    crate::convert::to_py(py, &pipedyn::registry::plugins())
}

/// `pipedyn::modes::modes`.
#[pyfunction]
#[pyo3(signature = (case, estimate = true))]
pub fn modes<'py>(
    py: Python<'py>,
    case: &NativeCase,
    estimate: bool,
) -> PyResult<Bound<'py, PyAny>> {
    use pipedyn::modes::{ModesOptions, modes as run};
    let p = case.prepared(py, estimate)?;
    let r = crate::run::run(py, || run(&p, &ModesOptions {}))?.map_err(analysis_err)?;
    report(py, &r, &[])
}

/// `pipedyn::frequencies::frequencies`.
#[pyfunction]
#[pyo3(signature = (case, gamma_l = None, estimate = true))]
pub fn frequencies<'py>(
    py: Python<'py>,
    case: &NativeCase,
    gamma_l: Option<f64>,
    estimate: bool,
) -> PyResult<Bound<'py, PyAny>> {
    use pipedyn::frequencies::{FrequenciesOptions, frequencies as run};
    let p = case.prepared(py, estimate)?;
    let r =
        crate::run::run(py, || run(&p, &FrequenciesOptions { gamma_l }))?.map_err(analysis_err)?;
    report(py, &r, &r.warnings)
}

/// `pipedyn::events::events`.
#[pyfunction]
#[pyo3(signature = (case, gamma_max = None, orders = None, step = None, resolution = None, estimate = true))]
pub fn events<'py>(
    py: Python<'py>,
    case: &NativeCase,
    gamma_max: Option<f64>,
    orders: Option<usize>,
    step: Option<f64>,
    resolution: Option<f64>,
    estimate: bool,
) -> PyResult<Bound<'py, PyAny>> {
    use pipedyn::events::{EventsOptions, events as run};
    let p = case.prepared(py, estimate)?;
    let options = EventsOptions {
        gamma_max,
        orders,
        step,
        resolution,
    };
    let r = crate::run::run(py, || run(&p, &options, &Monitor::NONE))?.map_err(analysis_err)?;
    report(py, &r, &r.warnings)
}

/// `pipedyn::paper::reproduce_report`: the paper's tables `tables` (a
/// list of 1, 2, 5; default all), compared with the paper.
#[pyfunction]
#[pyo3(signature = (tables = None))]
pub fn reproduce(py: Python<'_>, tables: Option<Vec<u32>>) -> PyResult<Bound<'_, PyAny>> {
    use pipedyn::paper::{ReproduceOptions, TableId, reproduce_report};
    let mut options = ReproduceOptions::default();
    if let Some(t) = tables {
        options.tables = t
            .iter()
            .enumerate()
            .map(|(i, n)| {
                TableId::parse(&n.to_string()).ok_or_else(|| {
                    pyo3::exceptions::PyValueError::new_err(format!(
                        "tables[{i}] = {n} is out of range: must be 1, 2 or 5"
                    ))
                })
            })
            .collect::<PyResult<Vec<_>>>()?;
    }
    let r = crate::run::run(py, || reproduce_report(&options, &Monitor::NONE))?
        .map_err(analysis_err)?;
    crate::convert::to_py(py, &r)
}
