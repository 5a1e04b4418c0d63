//! The summary of a study ([`StudySummary`]): how many samples lose
//! stability by divergence or flutter, stay stable or fail, and the
//! quantiles of Γ_l,cr over the samples that have one.

use serde::Serialize;

use super::report::SampleKind;

/// The probability levels of [`StudySummary::quantiles`]: 5, 25, 50, 75
/// and 95 %.
pub const QUANTILE_LEVELS: [f64; 5] = [0.05, 0.25, 0.5, 0.75, 0.95];

/// The number of samples of each kind.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize)]
pub struct KindCounts {
    /// First loss of stability by divergence (or, for the divergence
    /// analysis, a divergence found).
    pub divergence: usize,
    /// By flutter.
    pub flutter: usize,
    /// Stable up to `gamma_max` (critical analysis).
    pub stable: usize,
    /// No divergence up to `gamma_max` (divergence analysis; flutter is
    /// not searched there, so this does not say stable).
    pub no_divergence: usize,
    /// Failed (with a message; never counted as stable).
    pub failed: usize,
}

impl KindCounts {
    /// The counts of `kinds`.
    pub fn of(kinds: &[SampleKind]) -> KindCounts {
        let mut c = KindCounts::default();
        for k in kinds {
            match k {
                SampleKind::Divergence => c.divergence += 1,
                SampleKind::Flutter => c.flutter += 1,
                SampleKind::Stable => c.stable += 1,
                SampleKind::NoDivergence => c.no_divergence += 1,
                SampleKind::Failed => c.failed += 1,
            }
        }
        c
    }

    /// Every count divided by `total` (NaN for none), the estimated
    /// probability of each kind.
    pub fn shares(&self, total: usize) -> KindShares {
        let p = |n: usize| {
            if total == 0 {
                f64::NAN
            } else {
                n as f64 / total as f64
            }
        };
        KindShares {
            divergence: p(self.divergence),
            flutter: p(self.flutter),
            stable: p(self.stable),
            no_divergence: p(self.no_divergence),
            failed: p(self.failed),
        }
    }
}

/// The share of samples of each kind, in [0, 1] (fields as
/// [`KindCounts`]).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct KindShares {
    /// Divergence.
    pub divergence: f64,
    /// Flutter.
    pub flutter: f64,
    /// Stable.
    pub stable: f64,
    /// No divergence (divergence analysis).
    pub no_divergence: f64,
    /// Failed.
    pub failed: f64,
}

/// What a study found over all its samples.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct StudySummary {
    /// Number of samples.
    pub samples: usize,
    /// Samples with a Γ_l,cr (divergence or flutter).
    pub onsets: usize,
    /// Samples of each kind.
    pub counts: KindCounts,
    /// Their shares of all samples, the estimated probability of each
    /// kind under the sampling.
    pub probability: KindShares,
    /// The levels of `quantiles` ([`QUANTILE_LEVELS`]).
    pub quantile_levels: Vec<f64>,
    /// The quantiles of Γ_l,cr (–) over the samples that have one (stable,
    /// no-divergence and failed samples are left out: their shares are in
    /// `probability`), by [`quantile`] (NumPy's default, linear); NaN
    /// (JSON `null`) without any onset.
    pub quantiles: Vec<f64>,
    /// Smallest Γ_l,cr (NaN without any onset).
    pub min: f64,
    /// Largest Γ_l,cr (NaN without any onset).
    pub max: f64,
    /// Mean Γ_l,cr over the onsets (NaN without any).
    pub mean: f64,
    /// Largest error estimate of a Γ_l,cr (NaN if none was made).
    pub max_error_estimate: f64,
    /// Samples with an onset but without an error estimate, in a study
    /// with estimates (a coarser discretization finds another kind or mode
    /// first, or fails).
    pub missing_estimates: usize,
}

impl StudySummary {
    /// The summary of per-sample kinds, Γ_l,cr (NaN: none) and error
    /// estimates (NaN: none); `estimated` says whether estimates were
    /// asked for.
    pub fn of(
        kinds: &[SampleKind],
        gamma_l_cr: &[f64],
        error_estimate: &[f64],
        estimated: bool,
    ) -> StudySummary {
        let counts = KindCounts::of(kinds);
        let mut onsets: Vec<f64> = gamma_l_cr.iter().copied().filter(|g| !g.is_nan()).collect();
        onsets.sort_by(f64::total_cmp);
        let quantiles = QUANTILE_LEVELS
            .iter()
            .map(|&p| quantile(&onsets, p))
            .collect();
        let mean = if onsets.is_empty() {
            f64::NAN
        } else {
            onsets.iter().sum::<f64>() / onsets.len() as f64
        };
        let max_error_estimate = error_estimate
            .iter()
            .copied()
            .filter(|e| !e.is_nan())
            .fold(f64::NAN, f64::max);
        let missing_estimates = if estimated {
            gamma_l_cr
                .iter()
                .zip(error_estimate)
                .filter(|(g, e)| !g.is_nan() && e.is_nan())
                .count()
        } else {
            0
        };
        StudySummary {
            samples: kinds.len(),
            onsets: onsets.len(),
            counts,
            probability: counts.shares(kinds.len()),
            quantile_levels: QUANTILE_LEVELS.to_vec(),
            quantiles,
            min: onsets.first().copied().unwrap_or(f64::NAN),
            max: onsets.last().copied().unwrap_or(f64::NAN),
            mean,
            max_error_estimate,
            missing_estimates,
        }
    }
}

/// The `p`-quantile (p in [0, 1]) of ascending `sorted` values, as NumPy's
/// `np.quantile(x, p)` with its default `method="linear"` (Hyndman & Fan's
/// type 7): with h = (n − 1) p, x[⌊h⌋] + (h − ⌊h⌋)(x[⌊h⌋ + 1] − x[⌊h⌋]).
/// NaN for no values or p outside [0, 1].
pub fn quantile(sorted: &[f64], p: f64) -> f64 {
    let n = sorted.len();
    if n == 0 || !(0.0..=1.0).contains(&p) {
        return f64::NAN;
    }
    let h = (n - 1) as f64 * p;
    let lo = h.floor() as usize;
    let hi = (lo + 1).min(n - 1);
    let t = h - lo as f64;
    if t == 0.0 {
        sorted[lo]
    } else {
        sorted[lo] + t * (sorted[hi] - sorted[lo])
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quantiles_are_numpy_linear() {
        // np.quantile([1, 2, 3, 4], [0.05, 0.25, 0.5, 0.75, 0.95])
        // = [1.15, 1.75, 2.5, 3.25, 3.85]
        let x = [1.0, 2.0, 3.0, 4.0];
        let q: Vec<f64> = QUANTILE_LEVELS.iter().map(|&p| quantile(&x, p)).collect();
        for (a, b) in q.iter().zip([1.15, 1.75, 2.5, 3.25, 3.85]) {
            assert!((a - b).abs() < 1e-12, "{q:?}");
        }
        assert_eq!(quantile(&[7.0], 0.3), 7.0);
        assert!(quantile(&[], 0.5).is_nan());
        assert_eq!(quantile(&x, 1.0), 4.0);
        assert_eq!(quantile(&x, 0.0), 1.0);
    }
}
