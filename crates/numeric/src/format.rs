//! Numbers in messages and echoed values: the shortest round-trip form for
//! ordinary magnitudes, scientific notation beyond them, so that 1e300 does
//! not print 300 digits.

/// Magnitudes from this on are written in scientific notation by
/// [`display_number`] (error messages of the library crates).
pub const MESSAGE_SCIENTIFIC_FROM: f64 = 1e7;

/// Magnitudes below this (and above 0) are written in scientific notation
/// by [`display_number`] and [`display_number_below`].
pub const SCIENTIFIC_BELOW: f64 = 1e-4;

/// A number for an error message: `v`'s shortest round-trip form (`{v}`)
/// for 0, non-finite values and 1e-4 ≤ |v| < 1e7, scientific notation
/// (`{v:e}`) otherwise.
pub fn display_number(v: f64) -> String {
    display_number_below(v, MESSAGE_SCIENTIFIC_FROM)
}

/// [`display_number`] with its own upper limit: `{v}` for 0, non-finite
/// values and 1e-4 ≤ |v| < `scientific_from`, `{v:e}` otherwise. (The CLI
/// echoes flag and axis values with `scientific_from` = 1e12.)
pub fn display_number_below(v: f64, scientific_from: f64) -> String {
    let a = v.abs();
    if a == 0.0 || !a.is_finite() || (SCIENTIFIC_BELOW..scientific_from).contains(&a) {
        format!("{v}")
    } else {
        format!("{v:e}")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    // Expected strings are Rust's own `{}` / `{:e}` forms of the same
    // values (std's shortest round-trip formatting), written out.
    #[test]
    fn plain_inside_the_range_scientific_outside() {
        assert_eq!(display_number(0.0), "0");
        assert_eq!(display_number(-1.0), "-1");
        assert_eq!(display_number(0.05), "0.05");
        assert_eq!(display_number(1e-4), "0.0001");
        assert_eq!(display_number(9.5e-5), "9.5e-5");
        assert_eq!(display_number(9_999_999.0), "9999999");
        assert_eq!(display_number(1e7), "1e7");
        assert_eq!(display_number(-1e300), "-1e300");
        assert_eq!(display_number(f64::INFINITY), "inf");
        assert_eq!(display_number(f64::NAN), "NaN");
    }

    #[test]
    fn upper_limit_is_the_callers() {
        assert_eq!(display_number_below(1e7, 1e12), "10000000");
        assert_eq!(display_number_below(1e12, 1e12), "1e12");
        assert_eq!(display_number_below(1e-9, 1e12), "1e-9");
    }
}
