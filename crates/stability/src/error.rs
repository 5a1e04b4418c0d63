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
    /// The event search classified a gyroscopic family with the paper's
    /// slots, but the system at this Γ_l is not gyroscopic.
    #[error(
        "the system at Gamma_l = {gamma_l} is not gyroscopic although every coarse sample was (structure tolerance 1e-12)"
    )]
    StructureChanged {
        /// Where the structure check failed.
        gamma_l: f64,
    },
    /// The classification cannot decide whether the system is stable: a
    /// growth rate within the tolerance of zero in a system without the
    /// gyroscopic structure.
    #[error(
        "cannot decide stability at Gamma_l = {gamma_l}: growth rate {growth:e} is within the tolerance {tolerance:e} of zero ({what})"
    )]
    Undecided {
        /// Where.
        gamma_l: f64,
        /// The largest growth rate −min Im ω there.
        growth: f64,
        /// The tolerance on Im ω.
        tolerance: f64,
        /// What was being decided.
        what: &'static str,
    },
    /// The first instability lies in the highest mode the discretization
    /// resolves: its Γ_l follows the truncation, not the equation
    /// (docs/model.md §12, "Unresolved onsets").
    #[error(
        "the first loss of stability (Gamma_l = {}) is in mode {mode}, the highest of the {modes} modes this discretization resolves, so it follows the truncation, not the equation; raise solver.modes or solver.points and compare", pipedyn_numeric::display_number(*gamma_l)
    )]
    Unresolved {
        /// Where the unresolved onset was found.
        gamma_l: f64,
        /// Its 1-based mode (named at Γ_l = 0).
        mode: usize,
        /// The number of modes at Γ_l = 0.
        modes: usize,
    },
    /// The computation was asked to stop ([`pipedyn_numeric::cancel`]).
    #[error("the computation was cancelled")]
    Cancelled,
    /// A numeric argument is out of range.
    #[error("{field} = {} is out of range: must be {expected}", pipedyn_numeric::display_number(*value))]
    OutOfRange {
        /// Argument name, e.g. `gamma_max`.
        field: String,
        /// The rejected value.
        value: f64,
        /// Valid range.
        expected: &'static str,
    },
}
