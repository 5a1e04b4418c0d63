//! `_pipedyn.NativeCase`: a validated `pipedyn::Case`, where it came from,
//! and its preparation for analysis (`pipedyn::Prepared`, made once: with
//! `solver.modes = "auto"` that solves the case several times).

use std::sync::{Arc, OnceLock};

use pipedyn::prepared::BUILT_IN_SOURCE;
use pipedyn::report::CaseSummary;
use pipedyn::{AnalysisError, Case, Prepared};
use pyo3::prelude::*;

use crate::convert::{analysis_err, to_py};

/// A case: immutable; variants are new objects.
#[pyclass(frozen, module = "pipedyn._pipedyn")]
pub struct NativeCase {
    /// The case as validated.
    pub case: Case,
    /// Where it came from (`built-in paper case …`, a path, `TOML text`).
    pub source: String,
    /// The overrides applied, in order (`key`, TOML value text).
    pub overrides: Vec<(String, String)>,
    /// Prepared on first use (shared by clones of the same case).
    prepared: Arc<OnceLock<Result<Prepared, AnalysisError>>>,
}

impl NativeCase {
    fn new(case: Case, source: String, overrides: Vec<(String, String)>) -> NativeCase {
        NativeCase {
            case,
            source,
            overrides,
            prepared: Arc::new(OnceLock::new()),
        }
    }

    /// The prepared case with error estimates on or off.
    pub fn prepared(&self, py: Python<'_>, estimate: bool) -> PyResult<Prepared> {
        let p = crate::run::prepare(py, || {
            self.prepared
                .get_or_init(|| Prepared::new(self.case.clone(), self.source.clone(), true))
                .clone()
        });
        let mut p = p.map_err(analysis_err)?;
        p.estimate = estimate;
        Ok(p)
    }
}

#[pymethods]
impl NativeCase {
    /// The paper's case (Table 3).
    #[staticmethod]
    fn paper() -> NativeCase {
        NativeCase::new(
            Case::default_case(),
            BUILT_IN_SOURCE.to_string(),
            Vec::new(),
        )
    }

    /// A case file (TOML, SI units).
    #[staticmethod]
    fn from_file(path: std::path::PathBuf) -> PyResult<NativeCase> {
        let case = Case::from_file(&path).map_err(|e| analysis_err(e.into()))?;
        Ok(NativeCase::new(
            case,
            path.display().to_string(),
            Vec::new(),
        ))
    }

    /// A case from TOML text.
    #[staticmethod]
    fn from_toml(text: &str) -> PyResult<NativeCase> {
        let case = Case::from_toml_str(text).map_err(|e| analysis_err(e.into()))?;
        Ok(NativeCase::new(
            case,
            "inline case (TOML text)".to_string(),
            Vec::new(),
        ))
    }

    /// A copy with `(key, TOML value text)` overrides applied in order.
    fn with_overrides(&self, overrides: Vec<(String, String)>) -> PyResult<NativeCase> {
        let case = self
            .case
            .with_overrides(&overrides)
            .map_err(|e| analysis_err(e.into()))?;
        let mut all = self.overrides.clone();
        all.extend(overrides);
        Ok(NativeCase::new(case, self.source.clone(), all))
    }

    /// The case summary (the `case` object of every report), as a dict.
    fn summary<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let p = self.prepared(py, true)?;
        to_py(py, &CaseSummary::of(&p))
    }

    /// The warnings of the preparation (a gas denser than its liquid, an
    /// `auto` truncation short of the tolerance).
    fn preparation_warnings(&self, py: Python<'_>) -> PyResult<Vec<String>> {
        Ok(self.prepared(py, true)?.warnings)
    }

    /// The case as TOML text (every key, after overrides).
    fn to_toml(&self) -> String {
        self.case.to_toml_string()
    }

    /// Where the case came from.
    #[getter]
    fn source(&self) -> String {
        self.source.clone()
    }

    /// The overrides applied, in order.
    #[getter]
    fn overrides(&self) -> Vec<(String, String)> {
        self.overrides.clone()
    }
}
