//! [`StudyReport`]: per-sample results as plain arrays (one entry per
//! sample, in sample order) and their [`StudySummary`].

use pipedyn_stability::InstabilityKind;
use serde::Serialize;

use super::StudyAnalysis;
use super::run::{Outcome, omega};
use super::samples::Samples;
use super::summary::StudySummary;
use crate::report::{CaseSummary, EstimateSummary};

/// What one sample found.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum SampleKind {
    /// The first loss of stability is a divergence (Re ω = 0); for the
    /// divergence analysis, a divergence was found.
    Divergence,
    /// The first loss of stability is flutter (Re ω ≠ 0).
    Flutter,
    /// Stable up to `gamma_max` (critical analysis).
    Stable,
    /// No divergence up to `gamma_max` (divergence analysis, which does not
    /// search flutter: not "stable").
    NoDivergence,
    /// The sample failed: its case was rejected in combination, the solver
    /// failed, or its first instability could not be decided. Never
    /// reported as stable.
    Failed,
}

impl SampleKind {
    /// `divergence`, `flutter`, `stable`, `no_divergence` or `failed` (as
    /// serialized).
    pub fn name(self) -> &'static str {
        match self {
            SampleKind::Divergence => "divergence",
            SampleKind::Flutter => "flutter",
            SampleKind::Stable => "stable",
            SampleKind::NoDivergence => "no_divergence",
            SampleKind::Failed => "failed",
        }
    }
}

/// The result of a study.
///
/// Per-sample fields are plain vectors of the samples' length, in sample
/// order, so that a binding hands them over as arrays: a float that does
/// not exist for a sample (no onset, failed, not estimated) is NaN
/// (serialized as JSON `null`), a 1-based integer that does not exist is 0.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct StudyReport {
    /// The base case the samples vary.
    pub case: CaseSummary,
    /// The analysis run on each sample.
    pub analysis: StudyAnalysis,
    /// The searched range is [0, `gamma_max`] (the option, else the base
    /// case's `solver.gamma_max`; a `solver.gamma_max` column sets each
    /// sample's own).
    pub gamma_max: f64,
    /// The samples (keys and rows), as given.
    pub samples: Samples,
    /// Γ_l,cr (–) of each sample: the first loss of stability (critical)
    /// or the first divergence (divergence); NaN if none up to
    /// `gamma_max` or failed.
    pub gamma_l_cr: Vec<f64>,
    /// U_l,cr (m/s), NaN where there is no onset or the case no units (or
    /// a velocity-dependent slip model).
    pub u_l_cr_m_per_s: Vec<f64>,
    /// What each sample found.
    pub kind: Vec<SampleKind>,
    /// The 1-based order (rank by |Re ω|) of the root that goes unstable;
    /// 0 where there is none (and always for the divergence analysis).
    pub order: Vec<usize>,
    /// The 1-based mode that goes unstable; 0 where there is none.
    pub mode: Vec<usize>,
    /// Re ω at the onset (–), NaN where there is none.
    pub omega_re: Vec<f64>,
    /// Im ω at the onset (–; Im ω < 0 is growth), NaN where there is none.
    pub omega_im: Vec<f64>,
    /// The estimated error of Γ_l,cr (–), NaN where there is no onset, the
    /// study is not estimated, or a coarser discretization finds another
    /// kind or mode first.
    pub error_estimate: Vec<f64>,
    /// Why a sample failed (`None` otherwise).
    pub message: Vec<Option<String>>,
    /// Over all samples.
    pub summary: StudySummary,
    /// How the estimates were made: the base case's ladder (`None`: not
    /// estimated). A `solver.modes` column gives each sample its own.
    pub estimate: Option<EstimateSummary>,
    /// Warnings (failed samples, the worst estimate above
    /// `solver.tolerance`), one line each.
    #[serde(skip)]
    pub warnings: Vec<String>,
}

/// Per-sample columns of a report, filled from outcomes in sample order.
#[derive(Default)]
pub(super) struct Columns {
    pub gamma_l_cr: Vec<f64>,
    pub u_l_cr_m_per_s: Vec<f64>,
    pub kind: Vec<SampleKind>,
    pub order: Vec<usize>,
    pub mode: Vec<usize>,
    pub omega_re: Vec<f64>,
    pub omega_im: Vec<f64>,
    pub error_estimate: Vec<f64>,
    pub message: Vec<Option<String>>,
}

impl Columns {
    /// Appends one sample's outcome (or failure message).
    pub fn push(&mut self, analysis: StudyAnalysis, outcome: &Result<Outcome, String>) {
        let nan = f64::NAN;
        let Ok(o) = outcome else {
            let message = outcome.as_ref().err().cloned();
            self.gamma_l_cr.push(nan);
            self.u_l_cr_m_per_s.push(nan);
            self.kind.push(SampleKind::Failed);
            self.order.push(0);
            self.mode.push(0);
            self.omega_re.push(nan);
            self.omega_im.push(nan);
            self.error_estimate.push(nan);
            self.message.push(message);
            return;
        };
        let (gamma, kind) = match analysis {
            StudyAnalysis::Critical => match &o.instability {
                Some(i) => (
                    i.gamma_l,
                    match i.kind {
                        InstabilityKind::Divergence => SampleKind::Divergence,
                        InstabilityKind::Flutter => SampleKind::Flutter,
                    },
                ),
                None => (nan, SampleKind::Stable),
            },
            StudyAnalysis::Divergence => match o.divergence {
                Some(g) => (g, SampleKind::Divergence),
                None => (nan, SampleKind::NoDivergence),
            },
        };
        let w = omega(o);
        self.gamma_l_cr.push(gamma);
        self.u_l_cr_m_per_s.push(o.u_l.unwrap_or(nan));
        self.kind.push(kind);
        self.order
            .push(o.instability.as_ref().map_or(0, |i| i.order));
        self.mode.push(o.instability.as_ref().map_or(0, |i| i.mode));
        self.omega_re.push(w.map_or(nan, |w| w.re));
        self.omega_im.push(w.map_or(nan, |w| w.im));
        self.error_estimate.push(o.error.map_or(nan, |e| e.error));
        self.message.push(None);
    }
}
