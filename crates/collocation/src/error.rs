use thiserror::Error;

/// Failures of the collocation discretization.
#[derive(Clone, Debug, Error, PartialEq)]
pub enum CollocationError {
    /// A numeric argument is out of range.
    #[error("{field} = {} is out of range: must be {expected}", pipedyn_numeric::display_number(*value))]
    OutOfRange {
        /// Case-file key or argument name, e.g. `solver.points`.
        field: String,
        /// The rejected value.
        value: f64,
        /// Valid range.
        expected: &'static str,
    },
    /// An end condition whose relations change with the auxiliary
    /// wavenumber μ: they belong to GITT's eigenproblem, not to the
    /// equation of motion, so collocation cannot use them.
    #[error(
        "the {end} end condition `{model}` depends on the wavenumber mu; collocation needs relations among X..X''' that are fixed (use solver.method = \"gitt\")"
    )]
    WavenumberDependent {
        /// `top` or `bottom`.
        end: &'static str,
        /// The model's name.
        model: String,
    },
    /// The end and junction relations without a time derivative are
    /// dependent or degenerate (their block has a condition number above
    /// 1e12), so they do not determine the constants they eliminate.
    #[error(
        "the end conditions do not determine the boundary values (boundary block condition number {condition:.3e}); check that each end's two relations are independent"
    )]
    SingularBoundary {
        /// Estimated condition number of the block of those relations.
        condition: f64,
    },
    /// A term of the equation that collocation cannot take: no strong
    /// form ([`pipedyn_transform::Term::strong_form`] is `None`), or a part
    /// this discretization does not support.
    #[error("the term `{term}` cannot be collocated: {reason} (use solver.method = \"gitt\")")]
    UnsupportedTerm {
        /// The term's registered name.
        term: String,
        /// Why.
        reason: String,
    },
    /// A term puts a concentrated part or a point support outside the open
    /// interval 0 < x0 < 1 (or at a non-finite x0).
    #[error(
        "the term `{term}` has a point at x0 = {}, which must lie strictly inside the pipe, in (0, 1)",
        pipedyn_numeric::display_number(*x0)
    )]
    PointOutside {
        /// The term's registered name.
        term: String,
        /// The rejected position.
        x0: f64,
    },
    /// Two point supports at the same point (within 1e-12): the second
    /// adds no condition, and the discretization would be singular.
    #[error(
        "two point supports at x0 = {} (terms `{first}` and `{second}`): give each support once",
        pipedyn_numeric::display_number(*x0)
    )]
    DuplicateConstraint {
        /// The position.
        x0: f64,
        /// The first term's name.
        first: String,
        /// The second term's name.
        second: String,
    },
    /// The matrices contain NaN or infinities.
    #[error("the collocation matrices are not finite (check the inputs)")]
    NotFinite,
    /// An eigenvalue iteration did not converge.
    #[error("the eigenvalue solver did not converge")]
    NoConvergence,
    /// The computation was asked to stop (`pipedyn_numeric::cancel`).
    #[error("the computation was cancelled")]
    Cancelled,
}
