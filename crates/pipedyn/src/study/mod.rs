//! Parameter studies: one scalar analysis over many samples of case keys
//! (`pipedyn study`, `Case.study`).
//!
//! A study is a base case ([`Prepared`]) and [`Samples`]: column keys (any
//! case key, as for `--set`: `fluid.eps_g`, `boundary.top.r`,
//! `fluid.slip`, …) and one row of values per sample. Each sample is the
//! base case with its row applied ([`Case::with_overrides`]), and on it
//! [`study`] runs one [`StudyAnalysis`]:
//!
//! - [`StudyAnalysis::Critical`] (the default): the first loss of
//!   stability Γ_l,cr, its kind, order, mode and ω at onset and the error
//!   estimate of Γ_l,cr, exactly as [`crate::critical::critical`] computes
//!   them for that sample (the same values, bit for bit). For a
//!   gyroscopic conservative case such as the paper's, whose K(0) is
//!   positive definite, this is the first divergence, found without a
//!   growth scan ([`crate::stability::first_instability`], the
//!   Kelvin–Tait–Chetaev shortcut): about 0.3 ms a sample at N_W = 10
//!   with its estimate.
//! - [`StudyAnalysis::Divergence`]: the first divergence alone (det K = 0),
//!   blind to flutter, as `critical` reports `gamma_l_divergence`.
//!
//! Samples run in parallel (rayon); the report is in sample order and the
//! same whatever the number of threads. Every row is checked before any
//! work: a value the base case rejects on its own (an unknown key, a
//! value of the wrong type or out of range) is bad input
//! ([`AnalysisError::Input`], naming the row and column). A sample that
//! fails later (its values rejected only together, a solver error, a first
//! instability that cannot be decided) is [`SampleKind::Failed`] with its
//! message, never "stable", and does not stop the others.
//!
//! ```
//! use pipedyn::Prepared;
//! use pipedyn::study::{SampleKind, SampleValue, Samples, StudyOptions, study};
//!
//! let samples = Samples::from_columns(vec![
//!     ("boundary.top.r".into(), vec![0.5.into(), 0.3.into()]),
//!     ("fluid.slip".into(), vec!["homogeneous".into(), "zivi".into()]),
//! ])?;
//! let report = study(&Prepared::paper(), &samples, &StudyOptions::default(), &pipedyn::run::Monitor::NONE)?;
//! assert_eq!(report.kind, vec![SampleKind::Divergence; 2]);
//! assert!(report.gamma_l_cr.iter().all(|g| g.is_finite()));
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

mod report;
mod run;
mod samples;
mod summary;

pub use report::{SampleKind, StudyReport};
pub use samples::{MAX_SAMPLES, SampleError, SampleValue, Samples};
pub use summary::{KindCounts, KindShares, QUANTILE_LEVELS, StudySummary, quantile};

use std::sync::atomic::{AtomicUsize, Ordering};

use rayon::prelude::*;
use serde::Serialize;

use crate::case::{Case, Method};
use crate::error::AnalysisError;
use crate::estimate::{self, ErrorEstimate, Ladder};
use crate::options;
use crate::prepared::Prepared;
use crate::report::{CaseSummary, EstimateSummary};
use crate::run::Monitor;

/// The scalar analysis a study runs on each sample.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum StudyAnalysis {
    /// The first loss of stability of any kind, as `critical`.
    #[default]
    Critical,
    /// The first divergence (det K = 0) alone.
    Divergence,
}

impl StudyAnalysis {
    /// `critical` or `divergence` (as serialized).
    pub fn name(self) -> &'static str {
        match self {
            StudyAnalysis::Critical => "critical",
            StudyAnalysis::Divergence => "divergence",
        }
    }
}

/// The options of [`study`].
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct StudyOptions {
    /// What each sample computes (default: [`StudyAnalysis::Critical`]).
    pub analysis: StudyAnalysis,
    /// Upper end of each search in Γ_l (default: each sample's
    /// `solver.gamma_max`), in (0, 1e6].
    pub gamma_max: Option<f64>,
    /// Error estimates on or off (default: the base [`Prepared::estimate`]).
    /// Without them a sample costs about a third.
    pub estimate: Option<bool>,
}

/// `options.analysis` on every sample of `samples` (rows applied to
/// `base.case`), in parallel, in sample order (see the module's docs).
///
/// # Errors
///
/// [`AnalysisError::Input`] for an option out of range, conflicting
/// columns (two keys for one parameter) or a row with a value the base
/// case rejects on its own (named by row and column, with the valid
/// range). Failures of single samples are in the report.
pub fn study(
    base: &Prepared,
    samples: &Samples,
    options: &StudyOptions,
    monitor: &Monitor<'_>,
) -> Result<StudyReport, AnalysisError> {
    let gamma_max = options
        .gamma_max
        .map(|g| options::gamma_max("gamma_max", g))
        .transpose()?;
    let estimate = options.estimate.unwrap_or(base.estimate);
    let case = &base.case;
    // A case collocation refuses as a whole is bad input, not N failures.
    if case.method() == Method::Collocation {
        case.collocation_model()?;
    }
    samples.check_keys(case)?;
    let variants = variants(case, samples)?;
    let total = samples.len();
    let done = AtomicUsize::new(0);
    let outcomes: Vec<_> = variants
        .into_par_iter()
        .map(|v| {
            if monitor.is_cancelled() {
                return Err(AnalysisError::Cancelled.to_string());
            }
            let out = v.and_then(|v| run::evaluate(v, options.analysis, gamma_max, estimate));
            monitor.tick(done.fetch_add(1, Ordering::Relaxed) + 1, total);
            out
        })
        .collect();
    monitor.check()?;
    let mut columns = report::Columns::default();
    for o in &outcomes {
        columns.push(options.analysis, o);
    }
    let prepared = Prepared {
        estimate,
        ..base.clone()
    };
    let warnings = warnings(&prepared, samples, &outcomes, &columns.gamma_l_cr);
    let summary = StudySummary::of(
        &columns.kind,
        &columns.gamma_l_cr,
        &columns.error_estimate,
        estimate,
    );
    let ladder = Ladder::of(case, case.orders());
    Ok(StudyReport {
        case: CaseSummary::of(base),
        analysis: options.analysis,
        gamma_max: gamma_max.unwrap_or(case.gamma_max()),
        samples: samples.clone(),
        gamma_l_cr: columns.gamma_l_cr,
        u_l_cr_m_per_s: columns.u_l_cr_m_per_s,
        kind: columns.kind,
        order: columns.order,
        mode: columns.mode,
        omega_re: columns.omega_re,
        omega_im: columns.omega_im,
        error_estimate: columns.error_estimate,
        message: columns.message,
        summary,
        estimate: EstimateSummary::of(&prepared, Some(&ladder)),
        warnings,
    })
}

/// The case of every row, in parallel: `Err(message)` for a row rejected
/// only as a combination (a failed sample).
///
/// # Errors
///
/// The first row (in order) with a value the base case rejects on its own.
fn variants(base: &Case, samples: &Samples) -> Result<Vec<Result<Case, String>>, AnalysisError> {
    let built: Vec<Result<Case, String>> = (0..samples.len())
        .into_par_iter()
        .map(|r| samples.variant(base, r).map_err(|e| e.to_string()))
        .collect();
    if let Some(e) = built
        .iter()
        .enumerate()
        .filter(|(_, v)| v.is_err())
        .find_map(|(r, _)| samples.bad_value(base, r))
    {
        return Err(e.into());
    }
    Ok(built)
}

/// One line for the failed samples, and one for the worst estimate of
/// Γ_l,cr (above `solver.tolerance`, not converging, or missing).
fn warnings(
    prepared: &Prepared,
    samples: &Samples,
    outcomes: &[Result<run::Outcome, String>],
    gamma_l_cr: &[f64],
) -> Vec<String> {
    let mut out = Vec::new();
    let failed = outcomes.iter().filter(|o| o.is_err()).count();
    if failed > 0 {
        let first = outcomes.iter().position(Result::is_err).unwrap_or(0);
        out.push(format!(
            "{failed} of {} samples failed (kind \"failed\", with their messages; the first: row {})",
            outcomes.len(),
            first + 1
        ));
    }
    let onsets: Vec<usize> = (0..outcomes.len())
        .filter(|&r| !gamma_l_cr[r].is_nan())
        .collect();
    let estimates: Vec<Option<ErrorEstimate>> = onsets
        .iter()
        .map(|&r| outcomes[r].as_ref().ok().and_then(|o| o.error))
        .collect();
    estimate::check_worst_of(&mut out, prepared, &estimates, |i| {
        let r = onsets[i];
        let values: Vec<String> = samples
            .keys()
            .iter()
            .zip(&samples.rows()[r])
            .map(|(k, v)| format!("{k} = {v}"))
            .collect();
        format!("Γ_l,cr at row {} ({})", r + 1, values.join(", "))
    });
    out
}
