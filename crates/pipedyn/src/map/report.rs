//! The typed map analysis: [`map`] takes a [`Prepared`] case and
//! [`MapOptions`] and returns a [`MapReport`], whose serde form is the
//! `pipedyn map --json` object (without the command line's `command` and
//! `files`). Also [`map_cost`], what a map will cost (one search timed on
//! the base case), for a front's announcement, and [`RunCost`], shared
//! with [`crate::curve`].

use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::{Duration, Instant};

use serde::ser::SerializeMap;
use serde::{Serialize, Serializer};

use super::fields::OnsetFields;
use super::{Axis, CriticalMap, MAX_MAP_POINTS, MapPoint, Search, map_points};
use crate::accuracy::Discretization;
use crate::error::AnalysisError;
use crate::estimate::{self, ErrorEstimate, Ladder};
use crate::options;
use crate::prepared::Prepared;
use crate::report::{CaseSummary, EstimateSummary};
use crate::run::Monitor;
use crate::stability::{ComplexFrequency, Instability, InstabilityKind, first_instability};

/// The options of [`map`].
#[derive(Clone, Debug, PartialEq)]
pub struct MapOptions {
    /// The x axis: a case key (as for an override, e.g. `boundary.top.r`)
    /// and its values (default: `boundary.top.r` = 0, 0.1, …, 1).
    pub x: Axis,
    /// The y axis (default: `boundary.bottom.r` = 0, 0.1, …, 1). At most
    /// [`MAX_MAP_POINTS`] grid points; the two keys must set different
    /// parameters.
    pub y: Axis,
    /// Upper end of each search in Γ_l (default: the case's
    /// `solver.gamma_max`), in (0, 1e6].
    pub gamma_max: Option<f64>,
    /// What each point searches (default: the first instability of any
    /// kind).
    pub search: Search,
}

impl Default for MapOptions {
    /// The command line's default grid: r1 × r2 = [0, 1]² in steps of 0.1.
    fn default() -> Self {
        let tenths = vec![0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0];
        Self {
            x: Axis::new("boundary.top.r", tenths.clone()),
            y: Axis::new("boundary.bottom.r", tenths),
            gamma_max: None,
            search: Search::default(),
        }
    }
}

/// The first loss of stability over a grid of two case parameters.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct MapReport {
    /// The base case.
    pub case: CaseSummary,
    /// Each search covered [0, `gamma_max`] in Γ_l.
    pub gamma_max: f64,
    /// The x axis (`{ key, values }`).
    pub x: Axis,
    /// The y axis.
    pub y: Axis,
    /// What each point searched (serialized only for the first
    /// instability, as `first_instability`: a first-divergence map keeps
    /// the output of earlier versions).
    #[serde(skip_serializing_if = "is_first_divergence")]
    pub search: Search,
    /// Γ_l,cr (–) per cell, `gamma_l_cr[iy][ix]`; `None` where the point is
    /// stable up to `gamma_max` or failed.
    pub gamma_l_cr: Vec<Vec<Option<f64>>>,
    /// The kind at onset per cell, `kind[iy][ix]` (`None`: no onset or
    /// failed); the whole grid is `None` for [`Search::FirstDivergence`],
    /// which does not classify.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub kind: Option<Vec<Vec<Option<InstabilityKind>>>>,
    /// Every cell, y-major: index `iy * x.values.len() + ix`.
    pub points: Vec<MapCell>,
    /// Number of failed cells.
    pub failed: usize,
    /// How the cells' estimates were made (the base case's ladder; each
    /// cell has its own, with the same rungs unless an axis is
    /// `solver.modes`); `None` without estimates.
    pub estimate: Option<EstimateSummary>,
    /// Warnings (the worst cell's estimate above `solver.tolerance`, or
    /// the first cell without one), one line each.
    #[serde(skip)]
    pub warnings: Vec<String>,
}

fn is_first_divergence(s: &Search) -> bool {
    *s == Search::FirstDivergence
}

/// One cell of a [`MapReport`].
#[derive(Clone, Debug, PartialEq)]
pub struct MapCell {
    /// Index into the x axis.
    pub ix: usize,
    /// Index into the y axis.
    pub iy: usize,
    /// The x value.
    pub x: f64,
    /// The y value.
    pub y: f64,
    /// Γ_l,cr (–), `None` if stable up to `gamma_max` or failed.
    pub gamma_l_cr: Option<f64>,
    /// The estimated error of Γ_l,cr (`None`: no onset, not estimable, or
    /// not estimated).
    pub error_estimate: Option<ErrorEstimate>,
    /// U_l,cr (m/s) on the cell's own case, where it has units and
    /// constant slip.
    pub u_l_cr_m_per_s: Option<f64>,
    /// Why the cell failed (`None`: it did not). A failed or undecided
    /// cell is never reported as stable.
    pub error: Option<String>,
    /// The first instability with kind, order, mode and ω at onset
    /// ([`Search::FirstInstability`] only).
    pub instability: Option<Instability>,
    /// What the cell searched (decides which onset fields its serde form
    /// has).
    pub search: Search,
}

/// The keys of a cell's own fields (the onset's fields never replace them).
const CELL_KEYS: [&str; 6] = [
    "x",
    "y",
    "gamma_l_cr",
    "error_estimate",
    "u_l_cr_m_per_s",
    "error",
];

impl MapCell {
    fn of(p: MapPoint, search: Search) -> MapCell {
        let gamma_l_cr = p.gamma_l_cr().ok().flatten();
        let instability = p.instability().copied();
        MapCell {
            ix: p.ix,
            iy: p.iy,
            x: p.x,
            y: p.y,
            gamma_l_cr,
            error_estimate: p.error_estimate,
            u_l_cr_m_per_s: p.u_l_cr_m_per_s,
            error: p.onset.err().map(|e| e.to_string()),
            instability,
            search,
        }
    }

    /// The kind at onset (first instability only).
    pub fn kind(&self) -> Option<InstabilityKind> {
        self.instability.map(|i| i.kind)
    }

    /// ω at onset, ω = re + i·im (first instability only).
    pub fn omega(&self) -> Option<ComplexFrequency> {
        self.instability.map(|i| i.omega)
    }

    /// True if the cell failed.
    pub fn failed(&self) -> bool {
        self.error.is_some()
    }
}

impl Serialize for MapCell {
    /// `{ x, y, gamma_l_cr, error_estimate, u_l_cr_m_per_s, error }`, and
    /// for a first-instability map the onset's fields ([`OnsetFields`]:
    /// `kind`, `order`, `omega` null without one, `mode`, `coupled_with`,
    /// …).
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let mut m = s.serialize_map(None)?;
        m.serialize_entry("x", &self.x)?;
        m.serialize_entry("y", &self.y)?;
        m.serialize_entry("gamma_l_cr", &self.gamma_l_cr)?;
        m.serialize_entry("error_estimate", &self.error_estimate.map(|e| e.error))?;
        m.serialize_entry("u_l_cr_m_per_s", &self.u_l_cr_m_per_s)?;
        m.serialize_entry("error", &self.error)?;
        if self.search == Search::FirstInstability {
            OnsetFields {
                onset: self.instability.as_ref(),
                taken: &CELL_KEYS,
            }
            .write(&mut m)?;
        }
        m.end()
    }
}

impl MapReport {
    /// The cell at (ix, iy).
    pub fn get(&self, ix: usize, iy: usize) -> Option<&MapCell> {
        if ix < self.x.len() && iy < self.y.len() {
            self.points.get(iy * self.x.len() + ix)
        } else {
            None
        }
    }

    /// The cell with the largest estimated error of Γ_l,cr (the last of
    /// equals), if any cell has an estimate.
    pub fn largest_error(&self) -> Option<&MapCell> {
        self.points
            .iter()
            .filter_map(|p| p.error_estimate.map(|e| (e.error, p)))
            .max_by(|a, b| a.0.total_cmp(&b.0))
            .map(|(_, p)| p)
    }

    fn of(prepared: &Prepared, grid: CriticalMap) -> MapReport {
        let CriticalMap {
            x,
            y,
            gamma_max,
            search,
            points,
        } = grid;
        let cells: Vec<MapCell> = points.into_iter().map(|p| MapCell::of(p, search)).collect();
        let nx = x.len().max(1);
        let gamma_l_cr = cells
            .chunks(nx)
            .map(|row| row.iter().map(|c| c.gamma_l_cr).collect())
            .collect();
        let kind = (search == Search::FirstInstability).then(|| {
            cells
                .chunks(nx)
                .map(|row| row.iter().map(MapCell::kind).collect())
                .collect()
        });
        // One warning for the worst cell (or the first one without an
        // estimate).
        let onsets: Vec<&MapCell> = cells.iter().filter(|c| c.gamma_l_cr.is_some()).collect();
        let estimates: Vec<_> = onsets.iter().map(|c| c.error_estimate).collect();
        let mut warnings = Vec::new();
        estimate::check_worst_of(&mut warnings, prepared, &estimates, |i| {
            let c = onsets[i];
            format!("Γ_l,cr at {} = {}, {} = {}", x.key, c.x, y.key, c.y)
        });
        let case = &prepared.case;
        let ladder = prepared.estimate.then(|| Ladder::of(case, case.orders()));
        MapReport {
            case: CaseSummary::of(prepared),
            gamma_max,
            failed: cells.iter().filter(|c| c.failed()).count(),
            gamma_l_cr,
            kind,
            points: cells,
            estimate: EstimateSummary::of(prepared, ladder.as_ref()),
            x,
            y,
            search,
            warnings,
        }
    }
}

/// The first loss of stability ([`MapOptions::search`]) on every point of
/// `x` × `y`, in parallel (rayon), each point the case of `prepared` with
/// both axis values applied as overrides; with `prepared.estimate`, each
/// onset's error estimate from the ladder's two coarser companions (about
/// 0.7× more work at N_W = 10). `monitor` is told (points done, points in
/// all) after each point; cancelled, the points not yet solved stop at
/// their next eigen solve and the map returns [`AnalysisError::Cancelled`].
///
/// ```
/// use pipedyn::Prepared;
/// use pipedyn::map::{Axis, MapOptions, map};
///
/// let mut prepared = Prepared::paper();
/// prepared.case = prepared.case.with_override("solver.modes", "6")?;
/// prepared.estimate = false;
/// let options = MapOptions {
///     x: Axis::new("boundary.top.r", vec![0.3, 0.5]),
///     y: Axis::new("boundary.bottom.r", vec![0.5]),
///     ..MapOptions::default()
/// };
/// let report = map(&prepared, &options, &pipedyn::run::Monitor::NONE).unwrap();
/// let g = report.gamma_l_cr[0][1].unwrap();
/// assert!((g - 6.49).abs() < 0.02);
/// assert_eq!(report.failed, 0);
/// # Ok::<(), pipedyn::CaseError>(())
/// ```
///
/// # Errors
///
/// [`AnalysisError::Input`] for `gamma_max` out of range, an axis value the
/// case rejects on its own (`x: boundary.top.r = 1.5 is out of range …`),
/// an axis without values, two axes on one parameter, more than
/// [`MAX_MAP_POINTS`] points, or a case the discretization refuses as a
/// whole. A point that fails later is a failed [`MapCell`] with its
/// message, and does not stop the others.
pub fn map(
    prepared: &Prepared,
    options: &MapOptions,
    monitor: &Monitor<'_>,
) -> Result<MapReport, AnalysisError> {
    let case = &prepared.case;
    let gamma_max = match options.gamma_max {
        Some(g) => options::gamma_max("gamma_max", g)?,
        None => case.gamma_max(),
    };
    for (name, axis) in [("x", &options.x), ("y", &options.y)] {
        axis.check(case)
            .map_err(|e| AnalysisError::Input(format!("{name}: {e}")))?;
    }
    let total = options.x.len().saturating_mul(options.y.len());
    let done = AtomicUsize::new(0);
    let grid = map_points(
        case,
        &options.x,
        &options.y,
        gamma_max,
        options.search,
        prepared.estimate,
        || monitor.tick(done.fetch_add(1, Ordering::Relaxed) + 1, total),
    );
    monitor.check()?;
    let grid = grid.map_err(|e| AnalysisError::Input(e.to_string()))?;
    Ok(MapReport::of(prepared, grid))
}

/// What a run will cost: `units` units of work of about `per_unit` each
/// on one thread (the total on T threads is about units × per_unit / T).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct RunCost {
    /// Units of work (grid points, curve values).
    pub units: usize,
    /// The time of one unit, measured on the base case.
    pub per_unit: Duration,
}

/// The cost of [`map`] with `options`: one search timed on the base case
/// (without its estimate), scaled where an axis is the discretization's
/// size (issue 24: `--x solver.modes=1:200:1` was not announced). `None` for a grid larger than
/// [`MAX_MAP_POINTS`] (which [`map`] refuses) or a case the
/// discretization refuses.
pub fn map_cost(prepared: &Prepared, options: &MapOptions) -> Option<RunCost> {
    let units = options.x.len().saturating_mul(options.y.len());
    if units > MAX_MAP_POINTS {
        return None;
    }
    let model = Discretization::of(&prepared.case).ok()?;
    let gamma_max = options.gamma_max.unwrap_or(prepared.case.gamma_max());
    let t0 = Instant::now();
    match options.search {
        Search::FirstDivergence => {
            let _ = model.critical_gamma(gamma_max);
        }
        Search::FirstInstability => {
            let _ = first_instability(&model, gamma_max);
        }
    }
    let per_unit = t0
        .elapsed()
        .mul_f64(size_factor(prepared, options).unwrap_or(1.0));
    Some(RunCost { units, per_unit })
}

/// Where an axis is the discretization's size (`solver.modes`,
/// `solver.points`), the grid's mean cost of one point over the base
/// case's: one eigen solve timed at the largest size and at the base,
/// times the mean of (size / largest)³ over the axis (a dense solve is
/// cubic in the size). `None` for other axes.
fn size_factor(prepared: &Prepared, options: &MapOptions) -> Option<f64> {
    let axis = [&options.x, &options.y]
        .into_iter()
        .find(|a| a.key == "solver.modes" || a.key == "solver.points")?;
    let largest = axis.values.iter().copied().fold(0.0_f64, f64::max);
    if largest.is_nan() || largest < 1.0 {
        return None;
    }
    let solve = |case: &crate::case::Case| -> Option<Duration> {
        let model = Discretization::of(case).ok()?;
        let t0 = Instant::now();
        let _ = crate::stability::StabilityAnalyzer::new(&model).frequencies(0.0);
        Some(t0.elapsed())
    };
    let at_base = solve(&prepared.case)?;
    let big = prepared
        .case
        .with_override(&axis.key, &format!("{}", largest.round()))
        .ok()?;
    let at_largest = solve(&big)?;
    let mean_cube = axis
        .values
        .iter()
        .map(|v| (v / largest).powi(3))
        .sum::<f64>()
        / axis.values.len().max(1) as f64;
    let factor = at_largest.as_secs_f64() / at_base.as_secs_f64().max(1e-9) * mean_cube;
    (factor.is_finite() && factor > 0.0).then_some(factor)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_default_grid_is_the_command_lines() {
        let o = MapOptions::default();
        assert_eq!(o.x, Axis::parse("boundary.top.r=0:1:0.1").unwrap());
        assert_eq!(o.y, Axis::parse("boundary.bottom.r=0:1:0.1").unwrap());
        assert_eq!(o.search, Search::FirstInstability);
    }
}
