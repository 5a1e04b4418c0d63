//! The array-shaped results. `_pipedyn.sweep_arrays`: `pipedyn::sweep::sweep` with its per-point,
//! per-order numbers handed over as NumPy arrays (a long sweep would spend
//! most of its time building Python objects per root otherwise); the
//! events, the case and the estimate summary as Python objects.

use numpy::{Complex64, PyArray1, PyArrayMethods};
use pipedyn::memory::try_filled;
use pipedyn::run::Monitor;
use pipedyn::stability::RootKind;
use pipedyn::study::{SampleValue, Samples, StudyAnalysis, StudyOptions, study as run_study};
use pipedyn::sweep::{SweepOptions, sweep as run};
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::case::NativeCase;
use crate::convert::{analysis_err, to_py};

/// A `(points, k)` float64 array from row-major values.
fn matrix_f64<'py>(
    py: Python<'py>,
    v: Vec<f64>,
    n: usize,
    k: usize,
) -> PyResult<Bound<'py, PyAny>> {
    Ok(PyArray1::from_vec(py, v).reshape([n, k])?.into_any())
}

/// ω of the lowest orders at each Γ_l of `gamma_l`, as arrays.
///
/// Returns a dict: `omega` complex (points, orders) (NaN where a point
/// failed or has fewer orders), `error` float (points, orders) (NaN where
/// no estimate; all NaN with `estimate=False`), `re_hz`, `im_per_s` float
/// (points, orders) (NaN without units), `branch` int (points, orders)
/// (the mode each order belongs to, 0 where unlabelled), `slot` and
/// `pattern` (str lists per point), `u_l_m_per_s` float (points,),
/// `mode_omega` complex (points, orders) (ω of mode j + 1 at each point,
/// NaN where the mode is not followed), `mode_kind` (list per point of
/// str or None), `failed` [(index, message)], `events` (list of dicts),
/// `orders`, `case`, `estimate`, `warnings`.
#[pyfunction]
#[pyo3(signature = (case, gamma_l, orders = None, events = false, estimate = true))]
pub fn sweep_arrays<'py>(
    py: Python<'py>,
    case: &NativeCase,
    gamma_l: Vec<f64>,
    orders: Option<usize>,
    events: bool,
    estimate: bool,
) -> PyResult<Bound<'py, PyDict>> {
    let p = case.prepared(py, estimate)?;
    let options = SweepOptions {
        gamma_l,
        orders,
        events,
    };
    let r = crate::run::run(py, || run(&p, &options, &Monitor::NONE))?.map_err(analysis_err)?;
    let n = r.points.len();
    let k = r.orders;
    let nan = f64::NAN;
    // The large buffers are fallible: a refused allocation is a
    // RuntimeError, not an abort of the interpreter (issue 24, class 3).
    let filled =
        |len: usize, v: f64| try_filled("the sweep's arrays", len, v).map_err(analysis_err);
    let cnan = Complex64::new(nan, nan);
    let mut omega = try_filled("the sweep's arrays", n * k, cnan).map_err(analysis_err)?;
    let mut error = filled(n * k, nan)?;
    let mut re_hz = filled(n * k, nan)?;
    let mut im_per_s = filled(n * k, nan)?;
    let mut branch = try_filled("the sweep's arrays", n * k, 0_i64).map_err(analysis_err)?;
    let mut mode_omega = try_filled("the sweep's arrays", n * k, cnan).map_err(analysis_err)?;
    let mut u = filled(n, nan)?;
    let mut slot: Vec<Vec<String>> = Vec::with_capacity(n);
    let mut pattern: Vec<Option<String>> = Vec::with_capacity(n);
    let mut mode_kind: Vec<Vec<Option<RootKind>>> = Vec::with_capacity(n);
    let mut failed: Vec<(usize, String)> = Vec::new();
    for (i, pt) in r.points.iter().enumerate() {
        u[i] = pt.u_l_m_per_s.unwrap_or(nan);
        for (j, o) in pt.orders.iter().enumerate().take(k) {
            let at = i * k + j;
            omega[at] = Complex64::new(o.omega.re, o.omega.im);
            error[at] = o.error_estimate.map_or(nan, |e| e.error);
            re_hz[at] = o.omega.re_hz.unwrap_or(nan);
            im_per_s[at] = o.omega.im_per_s.unwrap_or(nan);
            branch[at] = o.branch.map_or(0, |b| b as i64);
        }
        for (j, m) in pt.modes.iter().enumerate().take(k) {
            if let Some(w) = m.omega {
                mode_omega[i * k + j] = Complex64::new(w.re, w.im);
            }
        }
        slot.push(pt.orders.iter().map(|o| o.omega.slot.clone()).collect());
        pattern.push(pt.pattern.clone());
        mode_kind.push(pt.modes.iter().map(|m| m.kind).collect());
        if let Some(e) = &pt.error {
            failed.push((i, e.clone()));
        }
    }
    let d = PyDict::new(py);
    d.set_item("orders", k)?;
    d.set_item("omega", PyArray1::from_vec(py, omega).reshape([n, k])?)?;
    d.set_item("error", matrix_f64(py, error, n, k)?)?;
    d.set_item("re_hz", matrix_f64(py, re_hz, n, k)?)?;
    d.set_item("im_per_s", matrix_f64(py, im_per_s, n, k)?)?;
    d.set_item("branch", PyArray1::from_vec(py, branch).reshape([n, k])?)?;
    d.set_item(
        "mode_omega",
        PyArray1::from_vec(py, mode_omega).reshape([n, k])?,
    )?;
    d.set_item("u_l_m_per_s", PyArray1::from_vec(py, u))?;
    d.set_item("slot", slot)?;
    d.set_item("pattern", pattern)?;
    // One conversion for the whole grid (the kinds' serde names).
    d.set_item("mode_kind", to_py(py, &mode_kind)?)?;
    d.set_item("failed", failed)?;
    d.set_item("events", to_py(py, &r.events)?)?;
    d.set_item("case", to_py(py, &r.case)?)?;
    d.set_item("estimate", to_py(py, &r.estimate)?)?;
    d.set_item("warnings", r.warnings.clone())?;
    Ok(d)
}

/// A sample value from Python: a number, or a text (a slip model's name,
/// any TOML value).
fn sample_value(key: &str, i: usize, v: &Bound<'_, PyAny>) -> PyResult<SampleValue> {
    if let Ok(s) = v.cast::<pyo3::types::PyString>() {
        return Ok(SampleValue::Text(s.to_cow()?.into_owned()));
    }
    if let Ok(b) = v.cast::<pyo3::types::PyBool>() {
        return Ok(SampleValue::Text(
            if b.is_true() { "true" } else { "false" }.into(),
        ));
    }
    v.extract::<f64>().map(SampleValue::Number).map_err(|_| {
        pyo3::exceptions::PyValueError::new_err(format!(
            "samples[{key:?}][{i}] must be a number or a str, not {}",
            v.get_type().name().map_or("?".into(), |n| n.to_string())
        ))
    })
}

/// `pipedyn::study::study` over columns `(key, values)`: the per-sample
/// results as NumPy arrays (`gamma_l_cr`, `u_l_cr_m_per_s`, `omega`
/// complex, `error_estimate` float with NaN where none; `order`, `mode`
/// int with 0 where none; `kind` and `message` lists), with `summary`,
/// `case`, `estimate`, `warnings`.
#[pyfunction]
#[pyo3(signature = (case, columns, analysis = "critical", gamma_max = None, estimate = true))]
pub fn study<'py>(
    py: Python<'py>,
    case: &NativeCase,
    columns: Vec<(String, Vec<Bound<'py, PyAny>>)>,
    analysis: &str,
    gamma_max: Option<f64>,
    estimate: bool,
) -> PyResult<Bound<'py, PyDict>> {
    let analysis = match analysis {
        "critical" => StudyAnalysis::Critical,
        "divergence" => StudyAnalysis::Divergence,
        other => {
            return Err(pyo3::exceptions::PyValueError::new_err(format!(
                "analysis = {other:?} is not one of \"critical\", \"divergence\""
            )));
        }
    };
    let mut cols = Vec::with_capacity(columns.len());
    for (key, values) in &columns {
        let vals = values
            .iter()
            .enumerate()
            .map(|(i, v)| sample_value(key, i, v))
            .collect::<PyResult<Vec<_>>>()?;
        cols.push((key.clone(), vals));
    }
    let samples = Samples::from_columns(cols)
        .map_err(|e| pyo3::exceptions::PyValueError::new_err(format!("samples: {e}")))?;
    let p = case.prepared(py, estimate)?;
    let options = StudyOptions {
        analysis,
        gamma_max,
        estimate: Some(estimate),
    };
    let r = crate::run::run(py, || run_study(&p, &samples, &options, &Monitor::NONE))?
        .map_err(analysis_err)?;
    let d = PyDict::new(py);
    let omega: Vec<Complex64> = r
        .omega_re
        .iter()
        .zip(&r.omega_im)
        .map(|(&a, &b)| Complex64::new(a, b))
        .collect();
    d.set_item("gamma_l_cr", PyArray1::from_vec(py, r.gamma_l_cr.clone()))?;
    d.set_item(
        "u_l_cr_m_per_s",
        PyArray1::from_vec(py, r.u_l_cr_m_per_s.clone()),
    )?;
    d.set_item("omega", PyArray1::from_vec(py, omega))?;
    d.set_item(
        "error_estimate",
        PyArray1::from_vec(py, r.error_estimate.clone()),
    )?;
    let ints = |v: &[usize]| v.iter().map(|&x| x as i64).collect::<Vec<i64>>();
    d.set_item("order", PyArray1::from_vec(py, ints(&r.order)))?;
    d.set_item("mode", PyArray1::from_vec(py, ints(&r.mode)))?;
    d.set_item("kind", to_py(py, &r.kind)?)?;
    d.set_item("message", r.message.clone())?;
    d.set_item("summary", to_py(py, &r.summary)?)?;
    d.set_item("analysis", to_py(py, &r.analysis)?)?;
    d.set_item("gamma_max", r.gamma_max)?;
    d.set_item("case", to_py(py, &r.case)?)?;
    d.set_item("estimate", to_py(py, &r.estimate)?)?;
    d.set_item("warnings", r.warnings.clone())?;
    Ok(d)
}
