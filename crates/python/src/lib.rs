//! # pipedyn-python: the native half of `import pipedyn`
//!
//! Binds the facade's typed analyses (`pipedyn::critical`, `sweep`, `map`,
//! `study`, …) directly: each function takes a `NativeCase` (`case.rs`: a
//! validated `pipedyn::Case`, prepared once) and typed arguments named as
//! the facade's options, runs the analysis on a pool of its own with sized stacks while the
//! caller waits with the GIL released and Ctrl-C stays live (`run.rs`), and returns the report's serde form as Python objects
//! (`convert.rs`, through `pythonize`: no command line, no JSON text), or,
//! for the array-shaped results (`arrays.rs`: sweeps, studies), NumPy
//! arrays. The Python package (`python/pipedyn/`) wraps them in typed
//! results. `analyses.rs` holds the one-Γ_l and registry analyses,
//! `studies.rs` the grids, curves, responses and shapes.
//!
//! Errors: `pipedyn::AnalysisError::Input` raises `ValueError`, `Compute`
//! `RuntimeError`, each with the library's one-line message, which names the
//! option as the Python argument is named.

use pyo3::prelude::*;

mod analyses;
mod arrays;
mod case;
mod convert;
mod run;
mod studies;

// Plugin crates linked in by a cargo feature (docs/plugins.md): naming the
// crate keeps it, and its `inventory` registrations, in the module.
#[cfg(feature = "example-plugins")]
use pipedyn_example_plugins as _;

/// The native module `pipedyn._pipedyn`.
#[pymodule]
fn _pipedyn(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<case::NativeCase>()?;
    m.add_function(wrap_pyfunction!(analyses::critical, m)?)?;
    m.add_function(wrap_pyfunction!(analyses::convergence, m)?)?;
    m.add_function(wrap_pyfunction!(analyses::compare_slip, m)?)?;
    m.add_function(wrap_pyfunction!(analyses::plugins, m)?)?;
    m.add_function(wrap_pyfunction!(analyses::reproduce, m)?)?;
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
