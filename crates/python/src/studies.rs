//! The grid analyses — `map`, `curve` — and the time and shape analyses —
//! `response`, `shapes` — bound to the facade: typed options from Python
//! arguments, the report as Python objects (`response`'s field as NumPy
//! arrays).

use numpy::{PyArray1, PyArrayMethods};
use pipedyn::curve::{CurveOptions, curve as run_curve};
use pipedyn::map::{Axis, MapOptions, Search, map as run_map};
use pipedyn::response::{InitialShape, ResponseOptions, Samples, response as run_response};
use pipedyn::run::Monitor;
use pipedyn::shapes::{ShapesOptions, shapes as run_shapes};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::{PyString, PyTuple};

use crate::case::NativeCase;
use crate::convert::{analysis_err, report};

/// `pipedyn::map::map`.
#[pyfunction]
#[pyo3(signature = (case, x_key, x, y_key, y, gamma_max = None, divergence_only = false, estimate = true))]
#[allow(clippy::too_many_arguments)]
pub fn map<'py>(
    py: Python<'py>,
    case: &NativeCase,
    x_key: String,
    x: Vec<f64>,
    y_key: String,
    y: Vec<f64>,
    gamma_max: Option<f64>,
    divergence_only: bool,
    estimate: bool,
) -> PyResult<Bound<'py, PyAny>> {
    let p = case.prepared(py, estimate)?;
    let options = MapOptions {
        x: Axis::new(x_key, x),
        y: Axis::new(y_key, y),
        gamma_max,
        search: if divergence_only {
            Search::FirstDivergence
        } else {
            Search::FirstInstability
        },
    };
    let r = crate::run::run(py, || run_map(&p, &options, &Monitor::NONE))?.map_err(analysis_err)?;
    report(py, &r, &r.warnings)
}

/// `pipedyn::curve::curve`.
#[pyfunction]
#[pyo3(signature = (case, key, values, gamma_max = None, gamma_l = None, resolution = None, estimate = true))]
#[allow(clippy::too_many_arguments)]
pub fn curve<'py>(
    py: Python<'py>,
    case: &NativeCase,
    key: String,
    values: Vec<f64>,
    gamma_max: Option<f64>,
    gamma_l: Option<f64>,
    resolution: Option<f64>,
    estimate: bool,
) -> PyResult<Bound<'py, PyAny>> {
    let p = case.prepared(py, estimate)?;
    let options = CurveOptions {
        x: Axis::new(key, values),
        gamma_max,
        gamma_l,
        resolution,
    };
    let r =
        crate::run::run(py, || run_curve(&p, &options, &Monitor::NONE))?.map_err(analysis_err)?;
    report(py, &r, &r.warnings)
}

/// An initial shape from Python: None (the default), a number A
/// (A·sin(πx)), a text (`zero`, `sin:K`, `mode:K`, a CSV file of (x/L,
/// value) rows) or a pair `(x, values)` of samples, x from 0 to 1.
fn initial(name: &str, v: &Bound<'_, PyAny>) -> PyResult<(InitialShape, Option<String>)> {
    if let Ok(t) = v.cast::<PyString>() {
        let text = t.to_cow()?.into_owned();
        let shape = InitialShape::parse(name, &text).map_err(analysis_err)?;
        return Ok((shape, Some(text)));
    }
    if let Ok(pair) = v.cast::<PyTuple>() {
        if pair.len() != 2 {
            return Err(PyValueError::new_err(format!(
                "{name} as samples must be a pair (x, values), not {} items",
                pair.len()
            )));
        }
        let x: Vec<f64> = pair.get_item(0)?.extract().map_err(|_| {
            PyValueError::new_err(format!("{name}[0] (x) must be a 1-D sequence of numbers"))
        })?;
        let f: Vec<f64> = pair.get_item(1)?.extract().map_err(|_| {
            PyValueError::new_err(format!(
                "{name}[1] (values) must be a 1-D sequence of numbers"
            ))
        })?;
        let s = Samples::new(x, f).map_err(|e| PyValueError::new_err(format!("{name}: {e}")))?;
        return Ok((InitialShape::Samples(s), Some("samples".to_string())));
    }
    let a: f64 = v.extract().map_err(|_| {
        PyValueError::new_err(format!(
            "{name} must be a number, a text (zero, sin:K, mode:K, a CSV file) or a pair (x, values)"
        ))
    })?;
    let text = format!("{a:?}");
    let shape = InitialShape::parse(name, &text).map_err(analysis_err)?;
    Ok((shape, Some(text)))
}

/// `pipedyn::response::response`; with `field`, the field w(x, τ) as
/// arrays `field_x` (points,) and `field_w` (len(tau), points).
#[pyfunction]
#[pyo3(signature = (case, tau = None, gamma_l = None, at = None, w0 = None, v0 = None, points = None, field = false, energy = false, estimate = true))]
#[allow(clippy::too_many_arguments)]
pub fn response<'py>(
    py: Python<'py>,
    case: &NativeCase,
    tau: Option<Vec<f64>>,
    gamma_l: Option<f64>,
    at: Option<f64>,
    w0: Option<Bound<'py, PyAny>>,
    v0: Option<Bound<'py, PyAny>>,
    points: Option<usize>,
    field: bool,
    energy: bool,
    estimate: bool,
) -> PyResult<Bound<'py, PyAny>> {
    let p = case.prepared(py, estimate)?;
    let defaults = ResponseOptions::default();
    let mut options = ResponseOptions {
        gamma_l,
        tau: tau.unwrap_or(defaults.tau.clone()),
        at,
        points,
        field,
        frames: false,
        energy,
        ..defaults
    };
    if let Some(w) = &w0 {
        let (shape, text) = initial("w0", w)?;
        options.w0 = shape;
        options.w0_text = text;
    }
    if let Some(v) = &v0 {
        let (shape, text) = initial("v0", v)?;
        options.v0 = shape;
        options.v0_text = text;
    }
    let r = crate::run::run(py, || run_response(&p, &options, &Monitor::NONE))?
        .map_err(analysis_err)?;
    let out = report(py, &r, &r.warnings)?;
    if let Some(f) = &r.field {
        let n = f.profiles.len();
        let m = f.x.len();
        // Fallible: a refused allocation is a RuntimeError, not an abort.
        let mut w: Vec<f64> = Vec::new();
        w.try_reserve_exact(n.saturating_mul(m)).map_err(|_| {
            analysis_err(pipedyn::memory::out_of_memory(
                "the field",
                n.saturating_mul(m).saturating_mul(8),
            ))
        })?;
        w.extend(f.profiles.iter().flat_map(|pr| pr.w.iter().copied()));
        out.set_item("field_x", PyArray1::from_vec(py, f.x.clone()))?;
        out.set_item("field_w", PyArray1::from_vec(py, w).reshape([n, m])?)?;
    }
    Ok(out)
}

/// `pipedyn::shapes::shapes`.
#[pyfunction]
#[pyo3(signature = (case, gamma_l = None, orders = None, points = None, estimate = true))]
pub fn shapes<'py>(
    py: Python<'py>,
    case: &NativeCase,
    gamma_l: Option<f64>,
    orders: Option<usize>,
    points: Option<usize>,
    estimate: bool,
) -> PyResult<Bound<'py, PyAny>> {
    let p = case.prepared(py, estimate)?;
    let options = ShapesOptions {
        gamma_l,
        orders,
        points,
    };
    let r =
        crate::run::run(py, || run_shapes(&p, &options, &Monitor::NONE))?.map_err(analysis_err)?;
    report(py, &r, &r.warnings)
}
