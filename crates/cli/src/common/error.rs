//! Exit codes and the error that ends a command.

use pipedyn::CaseError;

/// Exit code: success.
pub const EXIT_OK: u8 = 0;
/// Exit code: `reproduce` found entries outside tolerance.
pub const EXIT_TOLERANCE: u8 = 1;
/// Exit code: bad input (file, key, value, range, output path).
pub const EXIT_INPUT: u8 = 2;
/// Exit code: a computation failed (solver did not converge, ill-conditioned
/// modal basis), or writing an output file failed.
pub const EXIT_COMPUTE: u8 = 3;

/// A failure that ends the command, with its exit code.
#[derive(Debug)]
pub enum CliError {
    /// Bad input: exit code 2.
    Input(String),
    /// A computation or an output write failed: exit code 3.
    Compute(String),
}

impl CliError {
    /// The process exit code.
    pub fn code(&self) -> u8 {
        match self {
            CliError::Input(_) => EXIT_INPUT,
            CliError::Compute(_) => EXIT_COMPUTE,
        }
    }

    /// The one-line message (without the `error: ` prefix).
    pub fn message(&self) -> &str {
        match self {
            CliError::Input(m) | CliError::Compute(m) => m,
        }
    }
}

impl From<CaseError> for CliError {
    fn from(e: CaseError) -> Self {
        CliError::Input(e.to_string())
    }
}

impl From<pipedyn::stability::StabilityError> for CliError {
    fn from(e: pipedyn::stability::StabilityError) -> Self {
        match e {
            // An argument out of range is bad input, not a failed computation.
            pipedyn::stability::StabilityError::OutOfRange { .. } => CliError::Input(e.to_string()),
            _ => CliError::Compute(e.to_string()),
        }
    }
}

impl From<pipedyn::AnalysisError> for CliError {
    fn from(e: pipedyn::AnalysisError) -> Self {
        match e {
            pipedyn::AnalysisError::Input(m) => CliError::Input(m),
            pipedyn::AnalysisError::Compute(m) => CliError::Compute(m),
            // The CLI never sets a flag (SIGINT ends the process, runtime.rs).
            e @ pipedyn::AnalysisError::Cancelled => CliError::Compute(e.to_string()),
        }
    }
}

impl From<pipedyn::accuracy::SolveError> for CliError {
    fn from(e: pipedyn::accuracy::SolveError) -> Self {
        pipedyn::AnalysisError::from(e).into()
    }
}
