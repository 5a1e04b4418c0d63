//! The value lists of map axes and curves: `A:B:STEP` (end included when
//! on the grid), a single number `A`, or a comma list `a,b,c`
//! ([`parse_values`]), shared by the command line and every front.

/// Largest number of values one [`parse_values`] list may hold.
pub const MAX_VALUES: usize = 100_000;

/// A malformed value list or axis.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum RangeError {
    /// The text does not follow the syntax.
    #[error("`{text}` is not a valid range: {reason}")]
    Syntax {
        /// The text as given.
        text: String,
        /// What is wrong.
        reason: String,
    },
    /// Too many values.
    #[error("`{text}` has {count} values; at most {max} are allowed")]
    TooMany {
        /// The text as given.
        text: String,
        /// How many it would have.
        count: usize,
        /// The limit.
        max: usize,
    },
}

/// Parses a value list: `A:B:STEP` (A, A + STEP, … up to B inclusive; B is
/// included when it lies on the grid within 1e-9 of a step), a single
/// number `A`, or a comma list `a,b,c`. Every number must be finite;
/// STEP > 0 and B >= A. At most `max` values.
///
/// Grid values are rounded to the decimals written in A and STEP, so
/// `0:1:0.1` gives exactly 0.3, not 0.30000000000000004.
pub fn parse_values(text: &str, max: usize) -> Result<Vec<f64>, RangeError> {
    let syntax = |reason: &str| RangeError::Syntax {
        text: text.to_string(),
        reason: reason.to_string(),
    };
    let trimmed = text.trim();
    if trimmed.is_empty() {
        return Err(syntax("it is empty"));
    }
    let number = |s: &str| -> Result<f64, RangeError> {
        let s = s.trim();
        let v: f64 = s.parse().map_err(|_| RangeError::Syntax {
            text: text.to_string(),
            reason: format!("`{s}` is not a number"),
        })?;
        if v.is_finite() {
            Ok(v)
        } else {
            Err(RangeError::Syntax {
                text: text.to_string(),
                reason: format!("`{s}` is not a finite number"),
            })
        }
    };
    if trimmed.contains(':') {
        let parts: Vec<&str> = trimmed.split(':').collect();
        if parts.len() != 3 {
            return Err(syntax("expected START:END:STEP, e.g. 0:15:0.05"));
        }
        let (a, b, step) = (number(parts[0])?, number(parts[1])?, number(parts[2])?);
        if step <= 0.0 {
            return Err(syntax("STEP must be > 0"));
        }
        if b < a {
            return Err(syntax("END must be >= START"));
        }
        let intervals = (b - a) / step;
        let whole = (intervals + 1e-9).floor();
        let count = whole + 1.0;
        if count.is_nan() || count > max as f64 {
            return Err(RangeError::TooMany {
                text: text.to_string(),
                count: if count.is_finite() && count < usize::MAX as f64 {
                    count as usize
                } else {
                    usize::MAX
                },
                max,
            });
        }
        let count = count as usize;
        let decimals = match (decimals(parts[0]), decimals(parts[2])) {
            (Some(d0), Some(d2)) => Some(d0.max(d2)),
            _ => None,
        };
        Ok((0..count)
            .map(|i| {
                let v = (a + i as f64 * step).min(b);
                match decimals {
                    Some(d) if d <= 15 => round_to(v, d),
                    _ => v,
                }
            })
            .collect())
    } else {
        let values = trimmed
            .split(',')
            .map(number)
            .collect::<Result<Vec<f64>, _>>()?;
        if values.len() > max {
            return Err(RangeError::TooMany {
                text: text.to_string(),
                count: values.len(),
                max,
            });
        }
        Ok(values)
    }
}

/// Digits after the decimal point of a plain decimal number; `None` for
/// exponent notation.
fn decimals(s: &str) -> Option<usize> {
    let s = s.trim();
    if s.contains(['e', 'E']) {
        return None;
    }
    Some(s.split_once('.').map_or(0, |(_, frac)| frac.len()))
}

fn round_to(v: f64, decimals: usize) -> f64 {
    let text = format!("{v:.decimals$}");
    text.parse().unwrap_or(v)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ranges_include_the_end_and_round() {
        let v = parse_values("0:1:0.1", 100).unwrap();
        assert_eq!(v.len(), 11);
        assert_eq!(v[3], 0.3);
        assert_eq!(v[10], 1.0);
        assert_eq!(parse_values("0:0.95:0.1", 100).unwrap().len(), 10);
        assert_eq!(parse_values("2", 100).unwrap(), vec![2.0]);
        assert_eq!(parse_values("2:2:1", 100).unwrap(), vec![2.0]);
        assert_eq!(
            parse_values("0, 0.5,0.9", 100).unwrap(),
            vec![0.0, 0.5, 0.9]
        );
        assert_eq!(parse_values("0:1e-3:1e-4", 100).unwrap().len(), 11);
    }

    #[test]
    fn malformed_ranges_are_rejected() {
        for bad in [
            "", "5:1:0.1", "0:1:0", "0:1:-1", "nan", "0:nan:1", "0:1", "a:b:c", "0:inf:1", "1,,2",
        ] {
            assert!(parse_values(bad, 100).is_err(), "{bad}");
        }
        assert!(matches!(
            parse_values("0:100:1e-6", 1000),
            Err(RangeError::TooMany { .. })
        ));
        assert!(matches!(
            parse_values("0:1e300:1e-300", 1000),
            Err(RangeError::TooMany { .. })
        ));
    }
}
