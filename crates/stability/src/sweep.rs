//! Frequencies of the lowest orders along a grid of Γ_l (Figures 5–14).

use crate::analyzer::StabilityAnalyzer;
use crate::error::StabilityError;
use crate::pattern::OrderFrequency;
use pipedyn_transform::SystemFamily;
use rayon::prelude::*;
use serde::Serialize;

/// The lowest orders at one Γ_l.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct SweepPoint {
    /// Dimensionless liquid velocity.
    pub gamma_l: f64,
    /// Orders 1..=k, lowest first (see [`crate::orders`]).
    pub orders: Vec<OrderFrequency>,
}

/// Evaluates the lowest `k` orders at each Γ_l of `grid`, in parallel
/// (rayon; one analyzer per worker). A point that fails is returned as its
/// error and does not stop the others. Output order follows `grid`.
pub fn sweep(
    model: &dyn SystemFamily,
    grid: &[f64],
    k: usize,
) -> Vec<Result<SweepPoint, StabilityError>> {
    grid.par_iter()
        .map_init(|| StabilityAnalyzer::new(model), |an, &g| point(an, g, k))
        .collect()
}

/// The same as [`sweep`] on the calling thread only.
pub fn sweep_serial(
    model: &dyn SystemFamily,
    grid: &[f64],
    k: usize,
) -> Vec<Result<SweepPoint, StabilityError>> {
    let mut an = StabilityAnalyzer::new(model);
    grid.iter().map(|&g| point(&mut an, g, k)).collect()
}

fn point(
    an: &mut StabilityAnalyzer<'_>,
    gamma_l: f64,
    k: usize,
) -> Result<SweepPoint, StabilityError> {
    an.orders(gamma_l).map(|mut orders| {
        orders.truncate(k);
        SweepPoint { gamma_l, orders }
    })
}

/// `count` evenly spaced points from `start` to `end` inclusive.
pub fn linspace(start: f64, end: f64, count: usize) -> Vec<f64> {
    match count {
        0 => Vec::new(),
        1 => vec![start],
        _ => (0..count)
            .map(|i| start + (end - start) * i as f64 / (count - 1) as f64)
            .collect(),
    }
}
