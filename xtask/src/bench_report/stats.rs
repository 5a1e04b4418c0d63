//! Statistics and number formatting of the report: medians, growth
//! exponents, durations.

use super::*;

pub(super) fn median(xs: &[f64]) -> f64 {
    let mut v = xs.to_vec();
    v.sort_by(f64::total_cmp);
    let m = v.len() / 2;
    if v.len() % 2 == 1 {
        v[m]
    } else {
        0.5 * (v[m - 1] + v[m])
    }
}

/// Least-squares slope of ln t against ln N over the points with N ≥ `from`.
pub(super) fn growth_exponent(points: &[(usize, f64)], from: usize) -> Option<(f64, usize)> {
    let pts: Vec<(f64, f64)> = points
        .iter()
        .filter(|(n, t)| *n >= from && *t > 0.0)
        .map(|&(n, t)| ((n as f64).ln(), t.ln()))
        .collect();
    if pts.len() < 2 {
        return None;
    }
    let k = pts.len() as f64;
    let (mx, my) = (
        pts.iter().map(|p| p.0).sum::<f64>() / k,
        pts.iter().map(|p| p.1).sum::<f64>() / k,
    );
    let sxy: f64 = pts.iter().map(|p| (p.0 - mx) * (p.1 - my)).sum();
    let sxx: f64 = pts.iter().map(|p| (p.0 - mx).powi(2)).sum();
    Some((sxy / sxx, pts.len()))
}

/// A duration in ns, with a unit that keeps 3 significant digits.
pub(super) fn fmt_ns(ns: f64) -> String {
    let (v, unit) = if ns < 1e3 {
        (ns, "ns")
    } else if ns < 1e6 {
        (ns / 1e3, "µs")
    } else if ns < 1e9 {
        (ns / 1e6, "ms")
    } else {
        (ns / 1e9, "s")
    };
    if v >= 100.0 {
        format!("{v:.0} {unit}")
    } else if v >= 10.0 {
        format!("{v:.1} {unit}")
    } else {
        format!("{v:.2} {unit}")
    }
}

pub(super) fn opt_ns(x: Option<f64>) -> String {
    x.map_or_else(|| "—".into(), fmt_ns)
}

pub(super) fn verdict(pass: Option<bool>) -> &'static str {
    match pass {
        Some(true) => "**PASS**",
        Some(false) => "**FAIL**",
        None => "not measured",
    }
}

pub(super) fn fit_range(from: usize) -> String {
    ORDERS
        .iter()
        .filter(|&&n| n >= from)
        .map(|n| n.to_string())
        .collect::<Vec<_>>()
        .join(", ")
}
