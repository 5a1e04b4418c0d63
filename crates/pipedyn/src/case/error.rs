//! The error type of case files: every message one line, naming the key.

use super::*;
use std::path::PathBuf;

use pipedyn_collocation::CollocationError;

/// Everything that can go wrong while reading, overriding or building a case.
///
/// Every message is one line and names the offending key by its full dotted
/// path.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum CaseError {
    /// The case file is missing or unreadable.
    #[error("cannot read case file `{}`: {}", one_line(&path.display().to_string()), one_line(message))]
    Io {
        /// The path as given.
        path: PathBuf,
        /// The operating system's reason.
        message: String,
    },
    /// TOML syntax error (`TOML parse error at line L, column C: …`), or a
    /// malformed `KEY=VALUE` override.
    #[error("{message}")]
    Parse {
        /// One line, with the position when known.
        message: String,
    },
    /// A key the schema does not know, e.g. `pipe.eii`.
    #[error("unknown key `{key}`")]
    UnknownKey {
        /// Full dotted key.
        key: String,
    },
    /// A required key is absent.
    #[error("missing key `{key}`")]
    MissingKey {
        /// Full dotted key.
        key: String,
    },
    /// A value of the wrong type, an unknown model name, or an override path
    /// through a value that is not a table.
    #[error("{key}: {message}")]
    Invalid {
        /// Full dotted key.
        key: String,
        /// What is wrong with it.
        message: String,
    },
    /// A value of the right type outside its range, e.g.
    /// `solver.modes = 0 is out of range: must be an integer in [1, 200]`.
    #[error("{key} = {value} is out of range: must be {expected}")]
    OutOfRange {
        /// Full dotted key.
        key: String,
        /// The rejected value, as written.
        value: String,
        /// The valid range.
        expected: String,
    },
    /// Invalid flow inputs (keys like `pipe.ei`, `fluid.eps_g`,
    /// `fluid.slip_params.…`).
    #[error(transparent)]
    Flow(#[from] FlowError),
    /// Invalid boundary parameters (keys like `boundary.top.r`) or a failed
    /// eigen solve.
    #[error(transparent)]
    Eigen(#[from] EigenError),
    /// The collocation discretization refused the case (`solver.method =
    /// "collocation"`), e.g. an end condition that depends on μ.
    #[error("solver.method = \"collocation\": {0}")]
    Collocation(#[from] CollocationError),
}
