//! The range check every model's constructor runs on its numbers.

/// An error type with an "out of range" case: `field = value` is NaN,
/// infinite or outside its valid range, described by `expected` (e.g. "a
/// finite number in [0, 1]"). The eigen and transform errors implement it,
/// so their models share one [`check_range`](RangeError::check_range).
pub trait RangeError: Sized {
    /// The error for parameter `field` (its key) holding `value`, which
    /// must be `expected`.
    fn out_of_range(field: String, value: f64, expected: &'static str) -> Self;

    /// `value` if it is finite and in `[lo, hi]`; otherwise the
    /// [`out_of_range`](RangeError::out_of_range) error naming `field`.
    fn check_range(
        field: &str,
        value: f64,
        lo: f64,
        hi: f64,
        expected: &'static str,
    ) -> Result<f64, Self> {
        if value.is_finite() && (lo..=hi).contains(&value) {
            Ok(value)
        } else {
            Err(Self::out_of_range(field.to_string(), value, expected))
        }
    }
}

#[cfg(test)]
mod tests {
    use super::RangeError;

    #[derive(Debug, PartialEq)]
    struct Out(String, f64);

    impl RangeError for Out {
        fn out_of_range(field: String, value: f64, _expected: &'static str) -> Self {
            Out(field, value)
        }
    }

    #[test]
    fn bounds_are_inclusive_and_non_finite_values_are_refused() {
        assert_eq!(Out::check_range("r", 0.0, 0.0, 1.0, "[0, 1]"), Ok(0.0));
        assert_eq!(Out::check_range("r", 1.0, 0.0, 1.0, "[0, 1]"), Ok(1.0));
        assert_eq!(
            Out::check_range("r", 1.5, 0.0, 1.0, "[0, 1]"),
            Err(Out("r".into(), 1.5))
        );
        assert!(Out::check_range("k", f64::NAN, f64::MIN, f64::MAX, "finite").is_err());
        assert!(Out::check_range("k", f64::INFINITY, 0.0, f64::MAX, "finite").is_err());
    }
}
