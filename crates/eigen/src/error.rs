use pipedyn_params::{RangeError, key_prefix};
use thiserror::Error;

/// Everything that can go wrong while building end conditions or solving the
/// auxiliary eigenproblem. Messages name the offending field and its valid
/// range.
#[derive(Clone, Debug, Error, PartialEq)]
pub enum EigenError {
    /// A numeric input is NaN, infinite or outside its valid range.
    #[error("{field} = {} is out of range: must be {expected}", pipedyn_numeric::display_number(*value))]
    OutOfRange {
        /// Case-file key or parameter name, e.g. `r` or `boundary.top.r`.
        field: String,
        /// The rejected value.
        value: f64,
        /// Human-readable valid range.
        expected: &'static str,
    },
    /// No boundary model is registered under this name.
    #[error("unknown boundary model `{name}`; known models: {}", known.join(", "))]
    UnknownModel {
        /// The name asked for.
        name: String,
        /// Registered names, sorted.
        known: Vec<String>,
    },
    /// A model's parameters were rejected (unknown key, wrong type,
    /// conflicting alternatives, …).
    #[error(
        "invalid parameters for boundary model `{model}`: {}{message}",
        key_prefix(key)
    )]
    InvalidParameters {
        /// Registered model name.
        model: String,
        /// The parameter it is about (`r`), or its full path once a caller
        /// has prefixed it (`boundary.top.r`); `None` for the table as a
        /// whole.
        key: Option<String>,
        /// What was wrong.
        message: String,
    },
    /// A boundary model returned relations that cannot describe an end.
    #[error("boundary model `{model}` returned degenerate relations at mu = {mu}")]
    DegenerateRelations {
        /// Registered model name.
        model: String,
        /// Wavenumber at which it happened.
        mu: f64,
    },
    /// The roots of the characteristic equation below `MU_SCAN_START` cannot
    /// be represented as real beam modes.
    #[error("end conditions top = {top}, bottom = {bottom}: {reason}")]
    SmallRoots {
        /// Description of the top end.
        top: String,
        /// Description of the bottom end.
        bottom: String,
        /// What is wrong.
        reason: String,
    },
    /// Two computed beam modes are not orthogonal in L²(0, 1): the end
    /// relations are not self-adjoint, and the GITT projection (which
    /// assumes ∫ X̃_i X̃_j = δ_ij) would be wrong.
    #[error(
        "beam modes {i} and {j} (mu = {mu_i}, {mu_j}) are not orthogonal: |integral X_i X_j| = {} > {tolerance:e}; the end conditions top = {top}, bottom = {bottom} are not self-adjoint, and the GITT needs an orthonormal basis",
        pipedyn_numeric::display_number(*inner)
    )]
    NotOrthonormal {
        /// First mode (0-based).
        i: usize,
        /// Second mode (0-based).
        j: usize,
        /// μ of mode i.
        mu_i: f64,
        /// μ of mode j.
        mu_j: f64,
        /// ∫₀¹ X̃_i X̃_j dx.
        inner: f64,
        /// The tolerance it exceeded.
        tolerance: f64,
        /// Description of the top end.
        top: String,
        /// Description of the bottom end.
        bottom: String,
    },
    /// The root scan did not find the requested number of eigenvalues.
    #[error("found only {found} of {requested} eigenvalues below mu = {mu_max}")]
    RootsNotFound {
        /// Requested number of modes.
        requested: usize,
        /// Roots found.
        found: usize,
        /// Upper end of the scan.
        mu_max: f64,
    },
}

impl EigenError {
    /// Prefixes the field name of an [`EigenError::OutOfRange`] error, so a
    /// caller can report `boundary.top.r` instead of `r`.
    pub fn with_prefix(self, prefix: &str) -> Self {
        match self {
            EigenError::OutOfRange {
                field,
                value,
                expected,
            } => EigenError::OutOfRange {
                field: format!("{prefix}.{field}"),
                value,
                expected,
            },
            EigenError::InvalidParameters {
                model,
                key,
                message,
            } => EigenError::InvalidParameters {
                model,
                key: Some(match key {
                    Some(k) => format!("{prefix}.{}", pipedyn_params::key_segment(&k)),
                    None => prefix.to_string(),
                }),
                message,
            },
            other => other,
        }
    }
}

impl EigenError {
    /// A parameter error of boundary model `model` (its key kept as data).
    pub fn params(model: &str, err: pipedyn_params::ParamError) -> Self {
        EigenError::InvalidParameters {
            model: model.to_string(),
            key: err.key,
            message: err.message,
        }
    }
}

impl RangeError for EigenError {
    fn out_of_range(field: String, value: f64, expected: &'static str) -> Self {
        EigenError::OutOfRange {
            field,
            value,
            expected,
        }
    }
}
