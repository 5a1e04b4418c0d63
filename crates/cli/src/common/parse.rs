//! Value parsers of the command-line flags (clap `value_parser`s): each
//! returns the parsed value or a message naming the valid range.

use pipedyn::map::{MAX_VALUES, parse_values};
use pipedyn::stability::MAX_GAMMA_L;

use crate::stdio::{ECHO_MAX_CHARS, elide};

/// A dimensionless liquid velocity Γ_l in [0, 1e6] (the library's
/// `MAX_GAMMA_L`).
pub fn gamma_l_value(s: &str) -> Result<f64, String> {
    match s.trim().parse::<f64>() {
        Ok(v) if v.is_finite() && (0.0..=MAX_GAMMA_L).contains(&v) => Ok(v),
        Ok(_) => Err(format!("must be a finite number in [0, {MAX_GAMMA_L:e}]")),
        Err(_) => Err(format!(
            "not a number; must be a finite number in [0, {MAX_GAMMA_L:e}]"
        )),
    }
}

/// An upper end of a search in Γ_l, in (0, 1e6].
pub fn gamma_max_value(s: &str) -> Result<f64, String> {
    match s.trim().parse::<f64>() {
        Ok(v) if v.is_finite() && v > 0.0 && v <= MAX_GAMMA_L => Ok(v),
        Ok(_) => Err(format!("must be a finite number in (0, {MAX_GAMMA_L:e}]")),
        Err(_) => Err(format!(
            "not a number; must be a finite number in (0, {MAX_GAMMA_L:e}]"
        )),
    }
}

/// A finite number > 0.
pub fn positive(s: &str) -> Result<f64, String> {
    match s.trim().parse::<f64>() {
        Ok(v) if v.is_finite() && v > 0.0 => Ok(v),
        Ok(_) => Err("must be a finite number > 0".into()),
        Err(_) => Err("not a number; must be a finite number > 0".into()),
    }
}

/// A position x/L in [0, 1].
pub fn unit_interval(s: &str) -> Result<f64, String> {
    match s.trim().parse::<f64>() {
        Ok(v) if v.is_finite() && (0.0..=1.0).contains(&v) => Ok(v),
        Ok(_) => Err("must be a finite number in [0, 1] (x/L)".into()),
        Err(_) => Err("not a number; must be a finite number in [0, 1] (x/L)".into()),
    }
}

/// A parsed value list.
#[derive(Clone, Debug, PartialEq)]
pub struct Values(pub Vec<f64>);

/// A value list `START:END:STEP`, `A` or `a,b,c` of numbers ≥ 0, at most
/// [`MAX_VALUES`] values.
pub fn non_negative_values(s: &str) -> Result<Values, String> {
    let values = parse_values(s, MAX_VALUES).map_err(|e| e.to_string())?;
    if values.iter().any(|v| *v < 0.0) {
        return Err(format!(
            "`{}`: values must be >= 0",
            elide(s, ECHO_MAX_CHARS)
        ));
    }
    Ok(Values(values))
}

/// A value list of Γ_l, each in [0, 1e6] (see [`non_negative_values`]).
pub fn gamma_values(s: &str) -> Result<Values, String> {
    let values = parse_values(s, MAX_VALUES).map_err(|e| e.to_string())?;
    if values.iter().any(|v| *v < 0.0 || *v > MAX_GAMMA_L) {
        return Err(format!(
            "`{}`: values must be in [0, {MAX_GAMMA_L:e}]",
            elide(s, ECHO_MAX_CHARS)
        ));
    }
    Ok(Values(values))
}

/// A parsed list of truncation orders.
#[derive(Clone, Debug, PartialEq)]
pub struct ModeList(pub Vec<usize>);

/// A list of truncation orders, e.g. `6,8,10,12` or `4:20:2`.
pub fn mode_list(s: &str) -> Result<ModeList, String> {
    let values = parse_values(s, 200).map_err(|e| e.to_string())?;
    values
        .iter()
        .map(|&v| {
            if v.fract() == 0.0 && (1.0..=200.0).contains(&v) {
                Ok(v as usize)
            } else {
                Err(format!("{v} is not an integer in [1, 200]"))
            }
        })
        .collect::<Result<Vec<_>, _>>()
        .map(ModeList)
}

/// A count of mode orders in [1, 200].
pub fn order_count(s: &str) -> Result<usize, String> {
    match s.trim().parse::<usize>() {
        Ok(v) if (1..=200).contains(&v) => Ok(v),
        _ => Err("must be an integer in [1, 200]".into()),
    }
}

/// A count of points x/L in [0, 1] (`--points` of `shapes` and
/// `response`): an integer in [2, 100000].
pub fn point_count(s: &str) -> Result<usize, String> {
    match s.trim().parse::<usize>() {
        Ok(v) if (2..=pipedyn::options::MAX_POINTS).contains(&v) => Ok(v),
        _ => Err("must be an integer in [2, 100000]".into()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn gamma_flags_stop_at_the_library_limit() {
        assert_eq!(gamma_l_value("1e6"), Ok(1e6));
        assert!(
            gamma_l_value("1.0000001e6")
                .unwrap_err()
                .contains("[0, 1e6]")
        );
        assert!(gamma_max_value("0").unwrap_err().contains("(0, 1e6]"));
        assert!(gamma_values("0:2e6:1e5").unwrap_err().contains("[0, 1e6]"));
        assert_eq!(gamma_values("0:1:0.5"), Ok(Values(vec![0.0, 0.5, 1.0])));
    }
}
