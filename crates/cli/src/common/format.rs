//! Number formats of tables, echoed values and CSV fields.

/// Magnitudes from this on are shown in scientific notation in tables.
pub const SCIENTIFIC_FROM: f64 = 1e12;

/// `v` with `d` decimals, or `–` (also for a non-finite `v`). A value that `d` decimals would show as
/// zero (1.8e-10 with 6 decimals), or that is at least [`SCIENTIFIC_FROM`],
/// is shown in scientific notation with `d` decimals instead.
pub fn fmt_opt(v: Option<f64>, d: usize) -> String {
    match v {
        Some(x) if x.is_finite() => {
            let a = x.abs();
            let vanishes = a > 0.0 && a < 0.5 * 10f64.powi(-(d.min(300) as i32));
            if vanishes || a >= SCIENTIFIC_FROM {
                format!("{x:.d$e}")
            } else {
                format!("{x:.d$}")
            }
        }
        // A value without a number is shown as missing, never as NaN or
        // inf (issue 24 class 10); the facade gives none.
        Some(_) | None => "–".into(),
    }
}

/// `v` with `d` decimals.
pub fn fmt(v: f64, d: usize) -> String {
    fmt_opt(Some(v), d)
}

/// An echoed number (a flag's value, an axis value): shortest round-trip
/// form between 1e-4 and 1e12, scientific notation outside (no 300-digit
/// numbers).
pub fn num(v: f64) -> String {
    pipedyn::numeric::display_number_below(v, SCIENTIFIC_FROM)
}

/// A CSV field: quoted if it contains a comma, quote or line break.
pub fn csv_field(s: &str) -> String {
    if s.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_string()
    }
}

/// A CSV number (empty for `None`).
pub fn csv_num(v: Option<f64>) -> String {
    match v {
        Some(x) if x.is_finite() => format!("{x}"),
        _ => String::new(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tables_switch_to_scientific_notation_outside_a_sane_range() {
        // Issue 13: 1.8e-10 was printed as 0.000000, 1e300 as 301 digits.
        assert_eq!(fmt(1.8e-10, 6), "1.800000e-10");
        assert_eq!(fmt(1e300, 4), "1.0000e300");
        // Ordinary values, and exact zeros, keep the fixed format.
        assert_eq!(fmt(0.0, 6), "0.000000");
        assert_eq!(fmt(-0.5, 4), "-0.5000");
        assert_eq!(fmt(123456.789, 3), "123456.789");
        assert_eq!(fmt(4e-7, 6), "4.000000e-7");
        assert_eq!(fmt(6e-7, 6), "0.000001");
        assert_eq!(num(1e300), "1e300");
        assert_eq!(num(0.05), "0.05");
        assert_eq!(num(1e-9), "1e-9");
    }
}
