//! [`AnalysisError`]: why an analysis of the facade failed, split the way
//! every front reports it — bad input (the CLI's exit 2, Python's
//! `ValueError`) or a failed computation (exit 3, `RuntimeError`).

use pipedyn_collocation::CollocationError;
use pipedyn_stability::StabilityError;

use crate::accuracy::SolveError;
use crate::case::CaseError;

/// Why an analysis failed, as one line that names the field and its valid
/// range where the input is at fault.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum AnalysisError {
    /// The case or an option is invalid (the message names it).
    #[error("{0}")]
    Input(String),
    /// The computation failed on valid input.
    #[error("{0}")]
    Compute(String),
    /// The computation was asked to stop ([`crate::run::Monitor`]) and
    /// did; there is no result.
    #[error("the computation was cancelled")]
    Cancelled,
}

impl AnalysisError {
    /// True for [`AnalysisError::Input`].
    pub fn is_input(&self) -> bool {
        matches!(self, Self::Input(_))
    }

    /// The one-line message.
    pub fn message(&self) -> &str {
        match self {
            Self::Input(m) | Self::Compute(m) => m,
            Self::Cancelled => "the computation was cancelled",
        }
    }

    /// An option out of range: `name = value is out of range: must be …`.
    pub fn out_of_range(name: &str, value: impl std::fmt::Display, range: &str) -> Self {
        Self::Input(format!("{name} = {value} is out of range: must be {range}"))
    }
}

impl From<CaseError> for AnalysisError {
    fn from(e: CaseError) -> Self {
        Self::Input(e.to_string())
    }
}

impl From<StabilityError> for AnalysisError {
    fn from(e: StabilityError) -> Self {
        match e {
            // An argument out of range is bad input, not a failed computation.
            StabilityError::OutOfRange { .. } => Self::Input(e.to_string()),
            StabilityError::Cancelled => Self::Cancelled,
            _ => Self::Compute(e.to_string()),
        }
    }
}

impl From<SolveError> for AnalysisError {
    fn from(e: SolveError) -> Self {
        if matches!(
            e,
            SolveError::Stability(StabilityError::Cancelled)
                | SolveError::Collocation(CollocationError::Cancelled)
        ) {
            return Self::Cancelled;
        }
        let input = match &e {
            SolveError::Case(_) => true,
            SolveError::Stability(s) => matches!(s, StabilityError::OutOfRange { .. }),
            SolveError::Collocation(c) => !matches!(
                c,
                CollocationError::NotFinite
                    | CollocationError::NoConvergence
                    | CollocationError::Cancelled
            ),
            _ => false,
        };
        if input {
            Self::Input(e.to_string())
        } else {
            Self::Compute(e.to_string())
        }
    }
}
