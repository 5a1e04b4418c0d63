//! The first loss of stability Γ_l,cr against the gas volume fraction ε_g
//! under every registered slip model ([`compare_slip`], `pipedyn
//! compare-slip`), as a typed report.
//!
//! Each cell is the case with `fluid.slip = MODEL` (the model's default
//! parameters; the case's own `slip_params` for the case's own model) and
//! `fluid.eps_g = E`, searched as [`crate::critical::critical`] searches:
//! the first instability of any kind (Im ω < 0 is growth; ω = Re + i·Im),
//! or with [`CompareSlipOptions::divergence_only`] the first divergence
//! alone (det K = 0). Cells run in parallel; a failed cell is reported
//! with its message and does not stop the others.

mod point;

use std::sync::atomic::{AtomicUsize, Ordering};

use pipedyn_flow::slip_models;
use pipedyn_stability::{ComplexFrequency, Instability, InstabilityKind};
use pipedyn_transform::GittOperators;
use rayon::prelude::*;
use serde::ser::SerializeStruct;
use serde::{Serialize, Serializer};

use crate::error::AnalysisError;
use crate::estimate::{self, ErrorEstimate, Ladder};
use crate::map::{Onset, Search, onset_error, parse_values};
use crate::options;
use crate::prepared::Prepared;
use crate::report::{CaseSummary, EstimateSummary, estimate_value};
use crate::run::Monitor;

/// The default ε_g values, as the command line's `--eps-g` writes them:
/// 0.05, 0.10, …, 0.95.
pub const DEFAULT_EPS_G: &str = "0.05:0.95:0.05";

/// Most ε_g values one comparison takes.
pub const MAX_EPS_G: usize = 1000;

/// The options of [`compare_slip`].
#[derive(Clone, Debug, Default, PartialEq)]
pub struct CompareSlipOptions {
    /// The ε_g values (–), each in (0, 1), at most [`MAX_EPS_G`]
    /// (default: [`DEFAULT_EPS_G`]).
    pub eps_g: Option<Vec<f64>>,
    /// Search the first divergence alone (det K = 0, blind to flutter) on
    /// the case's GITT operators. Known limitation: this search ignores
    /// the case's `[[terms]]` (and `solver.method`).
    pub divergence_only: bool,
    /// Upper end of each search in Γ_l (default: the case's
    /// `solver.gamma_max`), in (0, 1e6].
    pub gamma_max: Option<f64>,
}

/// Γ_l,cr against ε_g for every registered slip model.
///
/// Serialized as the command line's JSON: per model, one array per field
/// over the ε_g values (`gamma_l_cr`, `errors`, `error_estimate` and, for
/// the first-instability search, `onset` and `kind`).
#[derive(Clone, Debug, PartialEq)]
pub struct CompareSlipReport {
    /// The case.
    pub case: CaseSummary,
    /// Each search covers [0, `gamma_max`].
    pub gamma_max: f64,
    /// The first instability of any kind, or the first divergence alone
    /// (serialized as `first_instability` / `first_divergence`).
    pub search: Search,
    /// The ε_g values (–), in the given order.
    pub eps_g: Vec<f64>,
    /// One row per registered slip model, by name.
    pub models: Vec<SlipModelRow>,
    /// The number of cells that failed.
    pub failed: usize,
    /// How the estimates were made (`None`: not estimated).
    pub estimate: Option<EstimateSummary>,
    /// Warnings (the worst estimate above `solver.tolerance`, failed
    /// cells), one line each.
    pub warnings: Vec<String>,
}

/// One slip model's row of a [`CompareSlipReport`].
#[derive(Clone, Debug, PartialEq)]
pub struct SlipModelRow {
    /// The model's registry name.
    pub model: &'static str,
    /// True for a model that depends on the mixture velocity (the flow
    /// state is then evaluated at every Γ_l); `None` if the case could not
    /// be built at the first ε_g.
    pub velocity_dependent: Option<bool>,
    /// Why the model was skipped: it needs parameters it has no default
    /// for and is not the case's own model. A skipped row has no cells.
    pub skipped: Option<String>,
    /// One cell per ε_g, in the order of [`CompareSlipReport::eps_g`].
    pub cells: Vec<SlipCell>,
}

/// One model at one ε_g.
#[derive(Clone, Debug, PartialEq)]
pub struct SlipCell {
    /// ε_g (–).
    pub eps_g: f64,
    /// Γ_l,cr (–); `None` if the system stays stable up to `gamma_max`
    /// (or the cell failed).
    pub gamma_l_cr: Option<f64>,
    /// The first instability with its kind, order, mode and ω at onset
    /// (first-instability search only; `None` for the first divergence
    /// alone).
    pub onset: Option<Instability>,
    /// Why the cell failed (`None`: it did not).
    pub error: Option<String>,
    /// The estimated error of Γ_l,cr (`None` without an onset, without
    /// estimates, or where a coarser companion finds another kind or
    /// mode first).
    pub error_estimate: Option<ErrorEstimate>,
}

impl SlipCell {
    /// True if the cell failed ([`SlipCell::error`]).
    pub fn failed(&self) -> bool {
        self.error.is_some()
    }

    fn of(eps_g: f64, found: Result<Option<Onset>, String>, e: Option<ErrorEstimate>) -> SlipCell {
        let (onset, error) = match found {
            Ok(o) => (o, None),
            Err(why) => (None, Some(why)),
        };
        SlipCell {
            eps_g,
            gamma_l_cr: onset.as_ref().map(Onset::gamma_l),
            onset: onset.as_ref().and_then(Onset::instability).copied(),
            error,
            error_estimate: e,
        }
    }
}

/// Γ_l,cr against ε_g for every registered slip model, on the pipe, fluid
/// and end conditions of `prepared` (its `[[terms]]`, `solver.method` and
/// `solver.modes` too, except with `divergence_only`). `monitor` is told
/// (cells done, cells in all) as cells finish, from any thread; cancelled,
/// the cells stop at their next eigen solve and the comparison returns
/// [`AnalysisError::Cancelled`].
///
/// # Errors
///
/// [`AnalysisError::Input`] for an option out of range, a case without
/// `[pipe]` and `[fluid]` (a `[dimensionless]` case has no slip model), or
/// a case whose beam modes cannot be solved. A failed cell is not an
/// error: it is reported in its cell and counted in
/// [`CompareSlipReport::failed`].
pub fn compare_slip(
    prepared: &Prepared,
    options: &CompareSlipOptions,
    monitor: &Monitor<'_>,
) -> Result<CompareSlipReport, AnalysisError> {
    let case = &prepared.case;
    let gamma_max = match options.gamma_max {
        Some(g) => options::gamma_max("gamma_max", g)?,
        None => case.gamma_max(),
    };
    let eps = match &options.eps_g {
        Some(v) => v.clone(),
        None => parse_values(DEFAULT_EPS_G, MAX_EPS_G)
            .map_err(|e| AnalysisError::Compute(e.to_string()))?,
    };
    options::fraction_values("eps_g", &eps, MAX_EPS_G)?;
    if case.pipe().is_none() {
        return Err(AnalysisError::Input(
            "compare-slip needs a case with [pipe] and [fluid]: a [dimensionless] case gives \
             the groups β and γ directly and has no slip model to compare"
                .into(),
        ));
    }
    let search = if options.divergence_only {
        Search::FirstDivergence
    } else {
        Search::FirstInstability
    };
    let operators = GittOperators::assemble(&case.beam_modes()?);
    let entries: Vec<_> = slip_models().collect();
    let total = entries.len() * eps.len();
    monitor.start("cells", total, None, true);
    let done = AtomicUsize::new(0);
    let tick = |n: usize| {
        monitor.tick(done.fetch_add(n, Ordering::Relaxed) + n, total);
    };
    let models: Vec<SlipModelRow> = entries
        .into_par_iter()
        .map(|entry| {
            let probe = point::variant(case, entry.name, eps[0]);
            if let Err(e) = &probe
                && point::needs_parameters(e)
            {
                tick(eps.len());
                return SlipModelRow {
                    model: entry.name,
                    velocity_dependent: None,
                    skipped: Some(e.clone()),
                    cells: Vec::new(),
                };
            }
            let constant = probe.as_ref().ok().map(|c| c.state().is_constant());
            let cells = eps
                .par_iter()
                .map(|&e| {
                    let cell = match point::variant(case, entry.name, e) {
                        Ok(v) => {
                            let found = match search {
                                Search::FirstDivergence => {
                                    point::divergence(&v, &operators, gamma_max)
                                }
                                Search::FirstInstability => point::first_onset(&v, gamma_max),
                            };
                            // The same search on the ladder's coarser companions.
                            let err = match (&found, prepared.estimate) {
                                (Ok(Some(o)), true) => onset_error(&v, gamma_max, search, Some(o)),
                                _ => None,
                            };
                            SlipCell::of(e, found, err)
                        }
                        Err(why) => SlipCell::of(e, Err(why), None),
                    };
                    tick(1);
                    cell
                })
                .collect();
            SlipModelRow {
                model: entry.name,
                velocity_dependent: constant.map(|c| !c),
                skipped: None,
                cells,
            }
        })
        .collect();
    monitor.check()?;
    let mut warnings = Vec::new();
    let items: Vec<(String, Option<ErrorEstimate>)> = models
        .iter()
        .flat_map(|r| {
            r.cells
                .iter()
                .filter(|c| c.gamma_l_cr.is_some())
                .map(move |c| {
                    (
                        format!("Γ_l,cr of {} at ε_g = {}", r.model, c.eps_g),
                        c.error_estimate,
                    )
                })
        })
        .collect();
    estimate::check_worst(&mut warnings, prepared, &items);
    let failed = models
        .iter()
        .map(|r| r.cells.iter().filter(|c| c.failed()).count())
        .sum();
    if failed > 0 {
        warnings.push(format!("{failed} points failed (marked in the output)"));
    }
    let ladder = prepared.estimate.then(|| Ladder::of(case, case.orders()));
    Ok(CompareSlipReport {
        case: CaseSummary::of(prepared),
        gamma_max,
        search,
        eps_g: eps,
        models,
        failed,
        estimate: EstimateSummary::of(prepared, ladder.as_ref()),
        warnings,
    })
}

/// `first_instability` or `first_divergence`, as the JSON's `search`.
fn search_key(search: Search) -> &'static str {
    match search {
        Search::FirstInstability => "first_instability",
        Search::FirstDivergence => "first_divergence",
    }
}

impl Serialize for CompareSlipReport {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let onsets = self.search == Search::FirstInstability;
        let models: Vec<RowJson<'_>> = self.models.iter().map(|r| RowJson::of(r, onsets)).collect();
        let mut st = s.serialize_struct("CompareSlipReport", 7)?;
        st.serialize_field("case", &self.case)?;
        st.serialize_field("gamma_max", &self.gamma_max)?;
        st.serialize_field("search", search_key(self.search))?;
        st.serialize_field("eps_g", &self.eps_g)?;
        st.serialize_field("models", &models)?;
        st.serialize_field("failed", &self.failed)?;
        st.serialize_field("estimate", &self.estimate)?;
        st.end()
    }
}

/// A [`SlipModelRow`] as the JSON has it: one array per field.
#[derive(Serialize)]
struct RowJson<'a> {
    model: &'a str,
    velocity_dependent: Option<bool>,
    skipped: Option<&'a str>,
    gamma_l_cr: Vec<Option<f64>>,
    errors: Vec<Option<&'a str>>,
    error_estimate: Vec<EstimateJson>,
    /// First-instability search only.
    #[serde(skip_serializing_if = "Option::is_none")]
    onset: Option<Vec<OnsetJson>>,
    /// First-instability search only.
    #[serde(skip_serializing_if = "Option::is_none")]
    kind: Option<Vec<Option<InstabilityKind>>>,
}

impl<'a> RowJson<'a> {
    fn of(r: &'a SlipModelRow, onsets: bool) -> RowJson<'a> {
        RowJson {
            model: r.model,
            velocity_dependent: r.velocity_dependent,
            skipped: r.skipped.as_deref(),
            gamma_l_cr: r.cells.iter().map(|c| c.gamma_l_cr).collect(),
            errors: r.cells.iter().map(|c| c.error.as_deref()).collect(),
            error_estimate: r
                .cells
                .iter()
                .map(|c| EstimateJson(c.error_estimate))
                .collect(),
            onset: onsets.then(|| r.cells.iter().map(|c| OnsetJson::of(c.onset)).collect()),
            kind: onsets.then(|| r.cells.iter().map(|c| c.onset.map(|i| i.kind)).collect()),
        }
    }
}

/// An estimate as its number or null.
#[derive(Serialize)]
struct EstimateJson(#[serde(serialize_with = "estimate_value")] Option<ErrorEstimate>);

/// A cell's onset in the JSON: every field of [`Instability`] but
/// `gamma_l` (the row names it `gamma_l_cr`); `kind`, `order` and `omega`
/// are null without an onset, and the others absent. Built by exhaustive
/// destructuring, so that a field added to [`Instability`] fails to
/// compile here until it is added.
#[derive(Serialize)]
struct OnsetJson {
    kind: Option<InstabilityKind>,
    order: Option<usize>,
    omega: Option<ComplexFrequency>,
    #[serde(skip_serializing_if = "Option::is_none")]
    mode: Option<usize>,
    #[serde(skip_serializing_if = "Option::is_none")]
    coupled_with: Option<Option<usize>>,
}

impl OnsetJson {
    fn of(onset: Option<Instability>) -> OnsetJson {
        match onset {
            None => OnsetJson {
                kind: None,
                order: None,
                omega: None,
                mode: None,
                coupled_with: None,
            },
            Some(Instability {
                gamma_l: _,
                kind,
                order,
                omega,
                mode,
                coupled_with,
            }) => OnsetJson {
                kind: Some(kind),
                order: Some(order),
                omega: Some(omega),
                mode: Some(mode),
                coupled_with: Some(coupled_with),
            },
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_default_grid_is_0_05_to_0_95() {
        let v = parse_values(DEFAULT_EPS_G, MAX_EPS_G).unwrap();
        assert_eq!(v.len(), 19);
        assert_eq!(v[0], 0.05);
        assert_eq!(v[18], 0.95);
    }

    #[test]
    fn options_are_checked_by_name() {
        let p = Prepared::paper();
        let bad =
            |o: CompareSlipOptions| compare_slip(&p, &o, &crate::run::Monitor::NONE).unwrap_err();
        let e = bad(CompareSlipOptions {
            eps_g: Some(vec![0.5, 1.0]),
            ..Default::default()
        });
        assert!(e.is_input());
        assert!(
            e.message().starts_with("eps_g[1] = 1 is out of range"),
            "{e}"
        );
        let e = bad(CompareSlipOptions {
            eps_g: Some(vec![]),
            ..Default::default()
        });
        assert!(e.message().contains("eps_g"), "{e}");
        let e = bad(CompareSlipOptions {
            gamma_max: Some(-1.0),
            ..Default::default()
        });
        assert!(
            e.message().starts_with("gamma_max = -1 is out of range"),
            "{e}"
        );
    }
}
