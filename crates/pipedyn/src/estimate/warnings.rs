//! The warnings an error estimate raises: one per quantity whose estimate
//! exceeds `solver.tolerance`, is not from a converging ladder, or could
//! not be made although a value was reported. Reports collect them
//! (`warnings`), and each front shows them its own way (stderr lines,
//! Python's `warnings`).

use super::ErrorEstimate;
use crate::prepared::Prepared;

/// Pushes a warning onto `out` if `what`'s estimate exceeds
/// `solver.tolerance`, is not from a converging ladder, or could not be
/// made although a value was reported (`has_value`). Nothing when the
/// case skips estimates.
pub fn check(
    out: &mut Vec<String>,
    prepared: &Prepared,
    what: &str,
    e: Option<ErrorEstimate>,
    has_value: bool,
) {
    if !prepared.estimate || !has_value {
        return;
    }
    let tol = prepared.case.tolerance();
    match e {
        None => out.push(format!(
            "the error of {what} could not be estimated: a coarser discretization finds another kind or mode; \
             raise solver.modes (or solver.points) and compare"
        )),
        Some(e) if !e.converging => out.push(format!(
            "the error of {what} is at least {:.1e}: the coarser discretizations do not converge towards it; \
             raise solver.modes (or solver.points)",
            e.error
        )),
        Some(e) if e.error > tol => out.push(format!(
            "the estimated error of {what}, {:.1e}, is above solver.tolerance = {tol:e}; \
             raise solver.modes, or use solver.modes = \"auto\"",
            e.error
        )),
        Some(_) => {}
    }
}

/// One warning for the worst of many estimates of one kind of quantity,
/// given with their labels (e.g. "ω of order 3 at Γ_l = 4").
pub fn check_worst(
    out: &mut Vec<String>,
    prepared: &Prepared,
    items: &[(String, Option<ErrorEstimate>)],
) {
    let estimates: Vec<_> = items.iter().map(|(_, e)| *e).collect();
    check_worst_of(out, prepared, &estimates, |i| items[i].0.clone());
}

/// [`check_worst`] with the label of item `i` made only for the item
/// warned of (a sweep has an estimate per point and order).
pub fn check_worst_of(
    out: &mut Vec<String>,
    prepared: &Prepared,
    estimates: &[Option<ErrorEstimate>],
    label: impl Fn(usize) -> String,
) {
    if !prepared.estimate {
        return;
    }
    if let Some(i) = estimates.iter().position(Option::is_none) {
        check(out, prepared, &label(i), None, true);
        return;
    }
    let worst = estimates
        .iter()
        .enumerate()
        .filter_map(|(i, e)| e.map(|e| (i, e)))
        .max_by(|a, b| {
            (!a.1.converging, a.1.error)
                .partial_cmp(&(!b.1.converging, b.1.error))
                .unwrap_or(std::cmp::Ordering::Equal)
        });
    if let Some((i, e)) = worst {
        check(out, prepared, &label(i), Some(e), true);
    }
}
