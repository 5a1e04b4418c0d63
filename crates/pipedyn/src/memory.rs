//! Memory bounds of the large outputs (issue 24, class 3): before the work,
//! an analysis whose output grows with its options (sweep points × orders,
//! response τ × x rows) estimates the bytes it will hold and refuses, as bad
//! input naming the options, a run above [`MEMORY_LIMIT_BYTES`].
//!
//! The estimate is the count of stored values times a per-value cost
//! measured on the release build (peak RSS under `/usr/bin/time -v`, see
//! each constant) with a margin, so a run that passes holds well under the
//! limit. The limit is a bound a 24 GiB machine running other work
//! tolerates; outputs that could exceed it are refused, not truncated.

use crate::error::AnalysisError;

/// Largest memory an analysis's output may need (bytes): 2 GiB.
pub const MEMORY_LIMIT_BYTES: u64 = 2 << 30;

/// The limit as the messages and `--help` state it.
pub const MEMORY_LIMIT_TEXT: &str = "2 GiB";

/// A byte count as `40 GB`, `754 MB`, `12 kB` (decimal units, two
/// significant digits; an estimate claims no more).
pub fn approx_bytes(bytes: f64) -> String {
    let (v, unit) = [(1e12, "TB"), (1e9, "GB"), (1e6, "MB"), (1e3, "kB")]
        .into_iter()
        .find(|(scale, _)| bytes >= *scale)
        .map_or((bytes, "bytes"), |(scale, unit)| (bytes / scale, unit));
    if v >= 10.0 {
        format!("{v:.0} {unit}")
    } else {
        format!("{v:.1} {unit}")
    }
}

/// Checks `need` bytes against [`MEMORY_LIMIT_BYTES`]; `shown` names
/// what they are for (`100001 points × 200 orders`).
///
/// # Errors
///
/// [`AnalysisError::Input`]: `what: SHOWN needs about 40 GB, above the
/// limit of 2 GiB; reduce REMEDY`.
pub fn check(what: &str, shown: &str, need: f64, remedy: &str) -> Result<f64, AnalysisError> {
    if need <= MEMORY_LIMIT_BYTES as f64 {
        return Ok(need);
    }
    Err(AnalysisError::Input(format!(
        "{what}: {shown} needs about {}, above the limit of {MEMORY_LIMIT_TEXT}; reduce {remedy}",
        approx_bytes(need)
    )))
}

/// A `Vec` of `len` copies of `value`, or [`AnalysisError::Compute`] naming
/// `what` if the memory cannot be had (instead of aborting the process,
/// which a Python interpreter would not survive).
pub fn try_filled<T: Clone>(what: &str, len: usize, value: T) -> Result<Vec<T>, AnalysisError> {
    let mut v = Vec::new();
    v.try_reserve_exact(len)
        .map_err(|_| out_of_memory(what, len.saturating_mul(size_of::<T>())))?;
    v.resize(len, value);
    Ok(v)
}

/// The error of an allocation of `bytes` for `what` that failed.
pub fn out_of_memory(what: &str, bytes: usize) -> AnalysisError {
    AnalysisError::Compute(format!(
        "out of memory: {what} needs {} and the system refused it",
        approx_bytes(bytes as f64)
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sizes_are_shown_with_two_digits() {
        assert_eq!(approx_bytes(40e9), "40 GB");
        assert_eq!(approx_bytes(7.54e8), "754 MB");
        assert_eq!(approx_bytes(2.2e9), "2.2 GB");
        assert_eq!(approx_bytes(512.0), "512 bytes");
    }

    #[test]
    fn a_cost_above_the_limit_is_bad_input_naming_the_options() {
        // Issue 24, class 3: 1e5 points × 200 orders at ~2 kB per order.
        let e = check(
            "sweep",
            "100000 points × 200 orders",
            100_000.0 * 200.0 * 2000.0,
            "gamma_l points or orders",
        )
        .unwrap_err();
        assert!(e.is_input());
        assert_eq!(
            e.message(),
            "sweep: 100000 points × 200 orders needs about 40 GB, above the limit of 2 GiB; \
             reduce gamma_l points or orders"
        );
        // Exactly the limit passes and returns the estimate.
        let limit = MEMORY_LIMIT_BYTES as f64;
        assert_eq!(check("sweep", "x", limit, "x").unwrap(), limit);
        assert!(check("sweep", "x", limit + 1.0, "x").is_err());
    }

    #[test]
    fn a_refused_allocation_is_an_error_not_an_abort() {
        let e = try_filled("the field", usize::MAX / 8, 0.0_f64).unwrap_err();
        assert!(!e.is_input());
        assert!(
            e.message().starts_with("out of memory: the field needs"),
            "{e}"
        );
        assert_eq!(try_filled("x", 3, 1u8).unwrap(), vec![1, 1, 1]);
    }
}
