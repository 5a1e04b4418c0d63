//! Error estimates as the commands show them: `error_estimate` in JSON,
//! `± e` in the text, and the warnings of `pipedyn::estimate::check` on
//! stderr.

use pipedyn::Prepared;
use pipedyn::estimate::{ErrorEstimate, Ladder};
use pipedyn::report::EstimateSummary;
use serde_json::{Value, json};

use super::json::to_json;
use crate::stdio::warn;

/// The estimate as a JSON number, or null (not estimated, or
/// `--no-estimate`).
pub fn estimate_json(e: Option<ErrorEstimate>) -> Value {
    e.map_or(Value::Null, |e| json!(e.error))
}

/// The top-level `estimate` object (`pipedyn::report::EstimateSummary`);
/// null with `--no-estimate`.
pub fn ladder_json(loaded: &Prepared, ladder: Option<&Ladder>) -> Value {
    to_json(&EstimateSummary::of(loaded, ladder))
}

/// ` ± 3.1e-6` after a value, ` ± ?` where the estimate could not be made,
/// nothing with `--no-estimate`.
pub fn pm(loaded: &Prepared, e: Option<ErrorEstimate>) -> String {
    if !loaded.estimate {
        return String::new();
    }
    match e {
        Some(e) => format!(" ± {:.1e}", e.error),
        None => " ± ?".to_string(),
    }
}

/// Prints a report's warnings on stderr, one line each.
pub fn warn_all(warnings: &[String]) {
    for w in warnings {
        warn(w);
    }
}

/// Warns once for the worst of many estimates
/// (`pipedyn::estimate::check_worst`).
pub fn check_worst(loaded: &Prepared, items: &[(String, Option<ErrorEstimate>)]) {
    let mut out = Vec::new();
    pipedyn::estimate::check_worst(&mut out, loaded, items);
    warn_all(&out);
}

/// [`check_worst`] with lazily made labels
/// (`pipedyn::estimate::check_worst_of`).
pub fn check_worst_of(
    loaded: &Prepared,
    estimates: &[Option<ErrorEstimate>],
    label: impl Fn(usize) -> String,
) {
    let mut out = Vec::new();
    pipedyn::estimate::check_worst_of(&mut out, loaded, estimates, label);
    warn_all(&out);
}
