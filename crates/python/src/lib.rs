//! # pipedyn-python: the native half of `import pipedyn`
//!
//! One function, `_pipedyn.run_json(args, case_toml=None)`, runs a
//! `pipedyn` subcommand in-process (see `pipedyn_cli::embed`) with the GIL
//! released and returns its JSON object as text. The Python package
//! (`python/pipedyn/__init__.py`) builds NumPy arrays and result objects
//! from it. Going through the command's own code path is deliberate: every
//! method returns exactly the numbers `pipedyn … --json` prints, so the Rust
//! library stays the single source of truth and the two fronts cannot drift.
//!
//! A second function, `_pipedyn.sweep(case_args, case_toml, gamma, orders)`,
//! is the array route of `Case.sweep`: Γ_l goes in and ω comes out as raw
//! native-endian f64 bytes (NumPy reads them with `np.frombuffer`, no copy
//! per element), computed by the same functions as `pipedyn sweep`
//! (`pipedyn_cli::embed::sweep_flat`). A 1500-point sweep spends most of
//! the JSON route building and parsing text; this route skips it.
//!
//! Errors: exit code 2 (bad input) raises `ValueError`, anything else
//! `RuntimeError`, with the command's one-line message.

use pyo3::exceptions::{PyRuntimeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyByteArray, PyBytes};

use pipedyn_cli::embed::EmbedError;

mod analyses;
mod arrays;
mod case;
mod convert;
mod studies;

// Plugin crates linked in by a cargo feature (docs/plugins.md): naming the
// crate keeps it, and its `inventory` registrations, in the module.
#[cfg(feature = "example-plugins")]
use pipedyn_example_plugins as _;

/// The Python exception of an embedded run's error.
fn py_err(e: EmbedError) -> PyErr {
    if e.code == 2 {
        PyValueError::new_err(e.message)
    } else {
        PyRuntimeError::new_err(e.message)
    }
}

/// Runs `pipedyn <args…> --json` in-process; returns the JSON text.
#[pyfunction]
#[pyo3(signature = (args, case_toml = None))]
fn run_json(py: Python<'_>, args: Vec<String>, case_toml: Option<String>) -> PyResult<String> {
    // Long computations (sweeps, maps, event searches) run in parallel
    // inside Rust; other Python threads go on meanwhile.
    let result = py.detach(|| pipedyn_cli::embed::run_json(&args, case_toml.as_deref()));
    result.map(|value| value.to_string()).map_err(py_err)
}

/// What `sweep` returns: the order count, ω as complex128 bytes, the
/// error estimates as f64 bytes (empty unless asked for), the failed
/// points `(index, message)`.
type SweepResult<'py> = (
    usize,
    Bound<'py, PyByteArray>,
    Bound<'py, PyByteArray>,
    Vec<(usize, String)>,
);

/// ω of the lowest `orders` orders at each Γ_l, as `pipedyn sweep --no-events`.
///
/// `gamma` is the grid as native-endian f64 bytes (`ndarray.tobytes()`).
/// Returns `(orders, omega, errors, failed)`: `omega` a bytearray of
/// `len(gamma) × orders` complex128 values (Re ω, Im ω interleaved, row
/// per Γ_l, NaN where a point failed), `errors` with `estimate` the
/// `len(gamma) × orders` float64 error estimates (docs/model.md §17; NaN
/// where none could be made) and empty otherwise, `failed` a list of
/// `(index, message)`.
#[pyfunction]
#[pyo3(signature = (case_args, case_toml, gamma, orders = None, estimate = false))]
fn sweep<'py>(
    py: Python<'py>,
    case_args: Vec<String>,
    case_toml: Option<String>,
    gamma: &Bound<'py, PyBytes>,
    orders: Option<usize>,
    estimate: bool,
) -> PyResult<SweepResult<'py>> {
    let bytes = gamma.as_bytes();
    if bytes.len() % 8 != 0 {
        return Err(PyValueError::new_err(format!(
            "gamma_l: {} bytes is not a whole number of f64 values",
            bytes.len()
        )));
    }
    let grid: Vec<f64> = bytes
        .chunks_exact(8)
        .map(|b| f64::from_ne_bytes(b.try_into().expect("chunks of 8 bytes")))
        .collect();
    // The points run in parallel inside Rust; other Python threads go on.
    let flat = py
        .detach(|| {
            pipedyn_cli::embed::sweep_flat(
                &case_args,
                case_toml.as_deref(),
                &grid,
                orders,
                estimate,
            )
        })
        .map_err(py_err)?;
    let raw: Vec<u8> = flat.omega.iter().flat_map(|x| x.to_ne_bytes()).collect();
    let errors: Vec<u8> = flat.errors.iter().flat_map(|x| x.to_ne_bytes()).collect();
    Ok((
        flat.orders,
        PyByteArray::new(py, &raw),
        PyByteArray::new(py, &errors),
        flat.failed,
    ))
}

/// The native module `pipedyn._pipedyn`.
#[pymodule]
fn _pipedyn(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(run_json, m)?)?;
    m.add_function(wrap_pyfunction!(sweep, m)?)?;
    m.add_class::<case::NativeCase>()?;
    m.add_function(wrap_pyfunction!(analyses::critical, m)?)?;
    m.add_function(wrap_pyfunction!(analyses::convergence, m)?)?;
    m.add_function(wrap_pyfunction!(analyses::compare_slip, m)?)?;
    m.add_function(wrap_pyfunction!(analyses::plugins, m)?)?;
    m.add_function(wrap_pyfunction!(analyses::modes, m)?)?;
    m.add_function(wrap_pyfunction!(analyses::frequencies, m)?)?;
    m.add_function(wrap_pyfunction!(analyses::events, m)?)?;
    m.add_function(wrap_pyfunction!(arrays::sweep_arrays, m)?)?;
    m.add_function(wrap_pyfunction!(arrays::study, m)?)?;
    m.add_function(wrap_pyfunction!(studies::map, m)?)?;
    m.add_function(wrap_pyfunction!(studies::curve, m)?)?;
    m.add_function(wrap_pyfunction!(studies::response, m)?)?;
    m.add_function(wrap_pyfunction!(studies::shapes, m)?)?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    Ok(())
}
