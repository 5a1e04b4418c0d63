//! Error estimates as the commands show them: `± e` in the text, and the
//! warnings that reports carry (`pipedyn::estimate::check`) on stderr.

use pipedyn::Prepared;
use pipedyn::estimate::ErrorEstimate;

use crate::stdio::warn;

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
