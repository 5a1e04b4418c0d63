//! Error estimates as the commands show them: `error_estimate` in JSON,
//! `± e` in the text, and one warning per quantity whose estimate exceeds
//! `solver.tolerance` or could not be made (`pipedyn::estimate`).

use pipedyn::estimate::{ErrorEstimate, Ladder};
use serde_json::{Value, json};

use super::case_args::Loaded;
use crate::stdio::warn;

/// The estimate as a JSON number, or null (not estimated, or
/// `--no-estimate`).
pub fn estimate_json(e: Option<ErrorEstimate>) -> Value {
    e.map_or(Value::Null, |e| json!(e.error))
}

/// The top-level `estimate` object: how the estimates were made, and the
/// tolerance they are checked against; null with `--no-estimate`.
pub fn ladder_json(loaded: &Loaded, ladder: Option<&Ladder>) -> Value {
    match ladder {
        Some(l) if loaded.estimate => json!({
            "ladder": l.describe(),
            "levels": l.levels,
            "tolerance": loaded.case.tolerance(),
        }),
        _ => Value::Null,
    }
}

/// ` ± 3.1e-6` after a value, ` ± ?` where the estimate could not be made,
/// nothing with `--no-estimate`.
pub fn pm(loaded: &Loaded, e: Option<ErrorEstimate>) -> String {
    if !loaded.estimate {
        return String::new();
    }
    match e {
        Some(e) => format!(" ± {:.1e}", e.error),
        None => " ± ?".to_string(),
    }
}

/// Warns if `what`'s estimate exceeds `solver.tolerance`, is not from a
/// converging ladder, or could not be made although a value was reported
/// (`has_value`).
pub fn check(loaded: &Loaded, what: &str, e: Option<ErrorEstimate>, has_value: bool) {
    if !loaded.estimate || !has_value {
        return;
    }
    let tol = loaded.case.tolerance();
    match e {
        None => warn(&format!(
            "the error of {what} could not be estimated: a coarser discretization finds another kind or mode; \
             raise solver.modes (or solver.points) and compare"
        )),
        Some(e) if !e.converging => warn(&format!(
            "the error of {what} is at least {:.1e}: the coarser discretizations do not converge towards it; \
             raise solver.modes (or solver.points)",
            e.error
        )),
        Some(e) if e.error > tol => warn(&format!(
            "the estimated error of {what}, {:.1e}, is above solver.tolerance = {tol:e}; \
             raise solver.modes, or use solver.modes = \"auto\"",
            e.error
        )),
        Some(_) => {}
    }
}

/// Warns once for the worst of many estimates of one kind of quantity,
/// given with their labels (e.g. "ω of order 3 at Γ_l = 4").
pub fn check_worst(loaded: &Loaded, items: &[(String, Option<ErrorEstimate>)]) {
    let estimates: Vec<_> = items.iter().map(|(_, e)| *e).collect();
    check_worst_of(loaded, &estimates, |i| items[i].0.clone());
}

/// [`check_worst`] with the label of item `i` made only for the item
/// warned of (a sweep has an estimate per point and order).
pub fn check_worst_of(
    loaded: &Loaded,
    estimates: &[Option<ErrorEstimate>],
    label: impl Fn(usize) -> String,
) {
    if !loaded.estimate {
        return;
    }
    if let Some(i) = estimates.iter().position(Option::is_none) {
        check(loaded, &label(i), None, true);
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
        check(loaded, &label(i), Some(e), true);
    }
}
