use thiserror::Error;

/// Failures of the stability analysis.
#[derive(Clone, Debug, Error, PartialEq)]
pub enum StabilityError {
    /// The system's order does not match the solver's.
    #[error("system of order {found} given to a solver of order {expected}")]
    OrderMismatch {
        /// Solver order.
        expected: usize,
        /// System order.
        found: usize,
    },
    /// The system matrices contain NaN or infinities.
    #[error("the system matrices are not finite (check the inputs)")]
    NotFinite,
    /// The eigenvalue iteration did not converge.
    #[error("the eigenvalue solver did not converge")]
    NoConvergence,
    /// A numeric argument is out of range.
    #[error("{field} = {} is out of range: must be {expected}", pipedyn_eigen::numeric::display_number(*value))]
    OutOfRange {
        /// Argument name, e.g. `gamma_max`.
        field: String,
        /// The rejected value.
        value: f64,
        /// Valid range.
        expected: &'static str,
    },
}
