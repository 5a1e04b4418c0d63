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
//! Errors: exit code 2 (bad input) raises `ValueError`, anything else
//! `RuntimeError`, with the command's one-line message.

use pyo3::exceptions::{PyRuntimeError, PyValueError};
use pyo3::prelude::*;

/// Runs `pipedyn <args…> --json` in-process; returns the JSON text.
#[pyfunction]
#[pyo3(signature = (args, case_toml = None))]
fn run_json(py: Python<'_>, args: Vec<String>, case_toml: Option<String>) -> PyResult<String> {
    // Long computations (sweeps, maps, event searches) run in parallel
    // inside Rust; other Python threads go on meanwhile.
    let result = py.detach(|| pipedyn_cli::embed::run_json(&args, case_toml.as_deref()));
    match result {
        Ok(value) => Ok(value.to_string()),
        Err(e) if e.code == 2 => Err(PyValueError::new_err(e.message)),
        Err(e) => Err(PyRuntimeError::new_err(e.message)),
    }
}

/// The native module `pipedyn._pipedyn`.
#[pymodule]
fn _pipedyn(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(run_json, m)?)?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    Ok(())
}
