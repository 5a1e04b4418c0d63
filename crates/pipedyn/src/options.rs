//! The range checks of analysis options, shared by every front: each
//! returns [`AnalysisError::Input`] naming the option as the caller spells
//! it (`gamma_max`, `orders`: the Python argument and the report field)
//! and its valid range. The command line checks its flags while parsing
//! them, with the same ranges, so these fire for library and Python
//! callers.

use pipedyn_numeric::display_number;
use pipedyn_stability::MAX_GAMMA_L;

use crate::error::AnalysisError;

/// Most orders an analysis reports.
pub const MAX_ORDERS: usize = 200;

/// An upper end of a search in Γ_l: finite, in (0, [`MAX_GAMMA_L`]].
pub fn gamma_max(name: &str, v: f64) -> Result<f64, AnalysisError> {
    if v.is_finite() && v > 0.0 && v <= MAX_GAMMA_L {
        Ok(v)
    } else {
        Err(AnalysisError::out_of_range(
            name,
            display_number(v),
            &format!("a finite number in (0, {MAX_GAMMA_L:e}]"),
        ))
    }
}

/// A liquid velocity Γ_l: finite, in [0, [`MAX_GAMMA_L`]].
pub fn gamma_l(name: &str, v: f64) -> Result<f64, AnalysisError> {
    if v.is_finite() && (0.0..=MAX_GAMMA_L).contains(&v) {
        Ok(v)
    } else {
        Err(AnalysisError::out_of_range(
            name,
            display_number(v),
            &format!("a finite number in [0, {MAX_GAMMA_L:e}]"),
        ))
    }
}

/// Every value of a Γ_l grid: in [0, [`MAX_GAMMA_L`]]; the first bad one
/// is named by its index (`gamma_l[3] = -1 is out of range …`).
pub fn gamma_l_values(name: &str, values: &[f64]) -> Result<(), AnalysisError> {
    for (i, v) in values.iter().enumerate() {
        gamma_l(&format!("{name}[{i}]"), *v)?;
    }
    Ok(())
}

/// A count of orders: an integer in [1, [`MAX_ORDERS`]].
pub fn order_count(name: &str, v: usize) -> Result<usize, AnalysisError> {
    if (1..=MAX_ORDERS).contains(&v) {
        Ok(v)
    } else {
        Err(AnalysisError::out_of_range(
            name,
            v,
            &format!("an integer in [1, {MAX_ORDERS}]"),
        ))
    }
}

/// A finite number > 0.
pub fn positive(name: &str, v: f64) -> Result<f64, AnalysisError> {
    if v.is_finite() && v > 0.0 {
        Ok(v)
    } else {
        Err(AnalysisError::out_of_range(
            name,
            display_number(v),
            "a finite number > 0",
        ))
    }
}

/// Any finite number.
pub fn finite(name: &str, v: f64) -> Result<f64, AnalysisError> {
    if v.is_finite() {
        Ok(v)
    } else {
        Err(AnalysisError::out_of_range(
            name,
            display_number(v),
            "a finite number",
        ))
    }
}

/// A position x/L in [0, 1].
pub fn unit_interval(name: &str, v: f64) -> Result<f64, AnalysisError> {
    if v.is_finite() && (0.0..=1.0).contains(&v) {
        Ok(v)
    } else {
        Err(AnalysisError::out_of_range(
            name,
            display_number(v),
            "a finite number in [0, 1] (x/L)",
        ))
    }
}

// ---- Added for `convergence` (helper H5): lists of truncation orders. ----

/// A list of truncation orders N_W: non-empty, each an integer in
/// [1, [`pipedyn_eigen::MAX_MODES`]]; the first bad one is named by its
/// index (`n_w[2] = 0 is out of range …`).
pub fn n_w_values(name: &str, values: &[usize]) -> Result<(), AnalysisError> {
    use pipedyn_eigen::MAX_MODES;
    if values.is_empty() {
        return Err(AnalysisError::out_of_range(
            name,
            "[]",
            &format!("a non-empty list of integers in [1, {MAX_MODES}]"),
        ));
    }
    for (i, &v) in values.iter().enumerate() {
        if !(1..=MAX_MODES).contains(&v) {
            return Err(AnalysisError::out_of_range(
                &format!("{name}[{i}]"),
                v,
                &format!("an integer in [1, {MAX_MODES}]"),
            ));
        }
    }
    Ok(())
}

// ---- Added for `compare_slip` (helper H2): lists of volume fractions. ----

/// A list of volume fractions (ε_g): at least one and at most `max`
/// values, each finite and in the open interval (0, 1); the first bad one
/// is named by its index (`eps_g[2] = 1.5 is out of range …`).
pub fn fraction_values(name: &str, values: &[f64], max: usize) -> Result<(), AnalysisError> {
    if values.is_empty() || values.len() > max {
        return Err(AnalysisError::out_of_range(
            &format!("the number of {name} values"),
            values.len(),
            &format!("an integer in [1, {max}]"),
        ));
    }
    for (i, v) in values.iter().enumerate() {
        if !(v.is_finite() && *v > 0.0 && *v < 1.0) {
            return Err(AnalysisError::out_of_range(
                &format!("{name}[{i}]"),
                display_number(*v),
                "a finite number in (0, 1)",
            ));
        }
    }
    Ok(())
}

// ---------------------------------------------------------------------
// Checks of `frequencies`, `modes`, `events` and `sweep` (helper H1).
// ---------------------------------------------------------------------

/// Most coarse samples of one event search (`gamma_max / step`).
pub const MAX_EVENT_SAMPLES: f64 = 1e6;

/// A count of orders that the truncation has: an integer in [1, `n_w`]
/// (`solver.modes`).
pub fn orders_within_modes(name: &str, v: usize, n_w: usize) -> Result<usize, AnalysisError> {
    if (1..=n_w).contains(&v) {
        Ok(v)
    } else {
        Err(AnalysisError::out_of_range(
            name,
            v,
            &format!("an integer in [1, {n_w}] (solver.modes)"),
        ))
    }
}

/// The coarse sampling of an event search: `gamma_max / step` at most
/// [`MAX_EVENT_SAMPLES`]; `names` are the two options' names
/// (`("gamma_max", "step")`).
pub fn event_samples(names: (&str, &str), gamma_max: f64, step: f64) -> Result<(), AnalysisError> {
    if gamma_max / step > MAX_EVENT_SAMPLES {
        let (g, s) = names;
        return Err(AnalysisError::Input(format!(
            "{g} / {s} = {} / {} needs more than {MAX_EVENT_SAMPLES:e} samples; \
             use a larger {s} or a smaller {g}",
            pipedyn_numeric::display_number_below(gamma_max, 1e12),
            pipedyn_numeric::display_number_below(step, 1e12)
        )));
    }
    Ok(())
}

/// The number of points of a grid: 1 to `max` (`gamma_l has 0 values: must
/// have 1 to 100000`).
pub fn grid_len(name: &str, len: usize, max: usize) -> Result<(), AnalysisError> {
    if len == 0 || len > max {
        return Err(AnalysisError::Input(format!(
            "{name} has {len} values: must have 1 to {max}"
        )));
    }
    Ok(())
}

// ---- response and shapes (H4): point counts and lists of times ----------

/// Most points x/L of a grid along the pipe (mode shapes, fields).
pub const MAX_POINTS: usize = 100_000;

/// A number of equally spaced points x/L in [0, 1]: an integer in
/// [2, [`MAX_POINTS`]].
pub fn point_count(name: &str, v: usize) -> Result<usize, AnalysisError> {
    if (2..=MAX_POINTS).contains(&v) {
        Ok(v)
    } else {
        Err(AnalysisError::out_of_range(
            name,
            v,
            &format!("an integer in [2, {MAX_POINTS}]"),
        ))
    }
}

/// A list of at most `max` finite numbers >= 0 (times τ); the first bad
/// one is named by its index (`tau[3] = -1 is out of range …`).
pub fn non_negative_values(name: &str, values: &[f64], max: usize) -> Result<(), AnalysisError> {
    if values.len() > max {
        return Err(AnalysisError::out_of_range(
            name,
            format!("{} values", values.len()),
            &format!("at most {max} values"),
        ));
    }
    for (i, v) in values.iter().enumerate() {
        if !(v.is_finite() && *v >= 0.0) {
            return Err(AnalysisError::out_of_range(
                &format!("{name}[{i}]"),
                display_number(*v),
                "a finite number >= 0",
            ));
        }
    }
    Ok(())
}
