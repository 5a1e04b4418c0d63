//! Parameter maps: the first loss of stability over a grid of two case
//! parameters (r1 × r2, ε_g × r2, β × γ, …), computed in parallel.
//!
//! An axis is any case key ([`crate::case`]) with a list of values; each
//! grid point is the base case with both overrides applied
//! ([`Case::with_overrides`]). What each point searches on [0, `gamma_max`]
//! is a [`Search`]:
//!
//! - [`Search::FirstInstability`] (the default): the first Γ_l at which any
//!   root grows, divergence or flutter, with its kind, mode order and ω at
//!   onset ([`first_instability`](crate::stability::first_instability) on
//!   the case's [`Discretization`](crate::accuracy::Discretization), as
//!   `pipedyn critical` does). A cantilever's flutter is found here. For the
//!   paper's gyroscopic conservative pipe it is the first divergence.
//! - [`Search::FirstDivergence`]: the first det K = 0 alone
//!   ([`critical_gamma`](crate::stability::critical_gamma), or
//!   collocation's own test), blind to flutter; the
//!   meaning every map had before first instabilities were searched.
//!
//! A point that fails (an override the case rejects only in combination, a
//! solver error, a first instability that cannot be decided) carries its
//! error and does not stop the others; an undecided point is never reported
//! as stable.
//!
//! [`map`] is the typed analysis every front calls: a [`Prepared`] case and
//! [`MapOptions`] (the two axes as key + values, `gamma_max`, the search) in,
//! a [`MapReport`] (the `pipedyn map --json` object: grids of Γ_l,cr and
//! kinds, one [`MapCell`] per point with U_l,cr, ω at onset, error estimate
//! or failure message) out; `map/report.rs`. Also here: [`parse_values`],
//! the value-list syntax shared by the command line (`A:B:STEP`, `A`, or
//! `a,b,c`; `map/values.rs`), and [`OnsetFields`], a first instability's
//! fields as reports serialize them (`map/fields.rs`).
//!
//! [`Prepared`]: crate::Prepared
//!
//! ```
//! use pipedyn::Case;
//! use pipedyn::map::{Axis, Search, critical_map};
//! use pipedyn::stability::InstabilityKind;
//!
//! let case = Case::default_case().with_override("solver.modes", "6")?;
//! let x = Axis::parse("boundary.top.r=0.3,0.5").unwrap();
//! let y = Axis::parse("boundary.bottom.r=0.5").unwrap();
//! let map = critical_map(&case, &x, &y, 30.0, Search::FirstInstability).unwrap();
//! assert_eq!(map.points.len(), 2);
//! let at = map.get(1, 0).unwrap();
//! assert!((at.gamma_l_cr().unwrap().unwrap() - 6.49).abs() < 0.02);
//! let onset = at.instability().unwrap();
//! assert_eq!(onset.kind, InstabilityKind::Divergence);
//! # Ok::<(), pipedyn::CaseError>(())
//! ```

use std::fmt;

use rayon::prelude::*;
use serde::Serialize;

use crate::case::{Case, CaseError, Method};
use crate::estimate::ErrorEstimate;
use crate::stability::Instability;

mod fields;
mod onset;
mod report;
mod values;
pub use fields::OnsetFields;
pub use onset::{MapPointError, Onset, Search, onset_error};
pub use report::{MapCell, MapOptions, MapReport, RunCost, map, map_cost};
pub use values::{MAX_VALUES, RangeError, parse_values};

/// Largest number of points of one [`critical_map`] grid.
pub const MAX_MAP_POINTS: usize = 40_000;

/// One axis of a map: a case key and its values (serialized as
/// `{ key, values }`).
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct Axis {
    /// Dotted case key, e.g. `boundary.top.r` or `fluid.eps_g`.
    pub key: String,
    /// The values, in the order given.
    pub values: Vec<f64>,
}

impl Axis {
    /// An axis from a key and values.
    pub fn new(key: impl Into<String>, values: Vec<f64>) -> Self {
        Self {
            key: key.into(),
            values,
        }
    }

    /// Parses `KEY=VALUES` with VALUES as in [`parse_values`], e.g.
    /// `boundary.top.r=0:1:0.05` or `fluid.eps_g=0,0.5,0.9`.
    pub fn parse(text: &str) -> Result<Self, RangeError> {
        let Some((key, values)) = text.split_once('=') else {
            return Err(RangeError::Syntax {
                text: text.to_string(),
                reason: "expected KEY=START:END:STEP, e.g. boundary.top.r=0:1:0.05".into(),
            });
        };
        let key = key.trim();
        if key.is_empty() {
            return Err(RangeError::Syntax {
                text: text.to_string(),
                reason: "the KEY before `=` is empty".into(),
            });
        }
        Ok(Self::new(key, parse_values(values, MAX_VALUES)?))
    }

    /// Checks every value on its own against `case` (an unknown key, a
    /// value out of range), as the grid is checked before it is computed.
    ///
    /// # Errors
    ///
    /// The case's error for the first value it rejects (naming the key).
    pub fn check(&self, case: &Case) -> Result<(), CaseError> {
        for &v in &self.values {
            case.with_override(&self.key, &override_text(v))?;
        }
        Ok(())
    }

    /// Number of values.
    pub fn len(&self) -> usize {
        self.values.len()
    }

    /// True if there are no values.
    pub fn is_empty(&self) -> bool {
        self.values.is_empty()
    }
}

/// The text an axis value is passed to [`Case::with_override`] as: the
/// shortest decimal that reads back to the same `f64` (integers without a
/// decimal point, so integer keys like `solver.modes` work).
pub fn override_text(v: f64) -> String {
    format!("{v}")
}

/// Failures that concern the whole map (bad input).
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum MapError {
    /// An axis value is rejected by the case on its own (unknown key, value
    /// out of range).
    #[error("{0}")]
    Case(#[from] CaseError),
    /// An axis without values, or both axes on the same key.
    #[error("{0}")]
    Axis(String),
    /// The grid is larger than [`MAX_MAP_POINTS`].
    #[error("the grid has {count} points; at most {max} are allowed")]
    TooLarge {
        /// x values × y values.
        count: usize,
        /// [`MAX_MAP_POINTS`].
        max: usize,
    },
    /// `gamma_max` is not a finite number > 0.
    #[error("gamma_max = {} is out of range: must be a finite number > 0", pipedyn_numeric::display_number(*.0))]
    GammaMax(f64),
}

/// One grid point.
#[derive(Clone, Debug, PartialEq)]
pub struct MapPoint {
    /// Index into the x axis.
    pub ix: usize,
    /// Index into the y axis.
    pub iy: usize,
    /// The x value.
    pub x: f64,
    /// The y value.
    pub y: f64,
    /// The onset the map's [`Search`] found (`None`: stable up to
    /// `gamma_max`), or why the point failed.
    pub onset: Result<Option<Onset>, MapPointError>,
    /// The estimated error of Γ_l,cr ([`onset_error`]; `None`
    /// without an onset, where it could not be made, or when the map was
    /// computed without estimates).
    pub error_estimate: Option<ErrorEstimate>,
    /// U_l,cr (m/s) of the onset on the point's own case, where it has
    /// units and constant slip ([`crate::units::Units`]).
    pub u_l_cr_m_per_s: Option<f64>,
}

impl MapPoint {
    /// Γ_l,cr (–) (`None`: stable up to `gamma_max`), or why it failed.
    pub fn gamma_l_cr(&self) -> Result<Option<f64>, &MapPointError> {
        self.onset.as_ref().map(|o| o.as_ref().map(Onset::gamma_l))
    }

    /// The first instability with kind, order and ω at onset, if the
    /// point has one ([`Search::FirstInstability`] only).
    pub fn instability(&self) -> Option<&Instability> {
        self.onset.as_ref().ok()?.as_ref()?.instability()
    }
}

/// The onset of instability over a grid.
#[derive(Clone, Debug, PartialEq)]
pub struct CriticalMap {
    /// The x axis.
    pub x: Axis,
    /// The y axis.
    pub y: Axis,
    /// Upper bound of each search (Γ_l, –).
    pub gamma_max: f64,
    /// What each point searched.
    pub search: Search,
    /// All points, y-major: index `iy * x.len() + ix`.
    pub points: Vec<MapPoint>,
}

impl CriticalMap {
    /// The point at (ix, iy).
    pub fn get(&self, ix: usize, iy: usize) -> Option<&MapPoint> {
        if ix < self.x.len() && iy < self.y.len() {
            self.points.get(iy * self.x.len() + ix)
        } else {
            None
        }
    }

    /// Number of failed points.
    pub fn failures(&self) -> usize {
        self.points.iter().filter(|p| p.onset.is_err()).count()
    }
}

/// The `search` onset on every point of `x` × `y` (see
/// [`critical_map_with`]).
pub fn critical_map(
    case: &Case,
    x: &Axis,
    y: &Axis,
    gamma_max: f64,
    search: Search,
) -> Result<CriticalMap, MapError> {
    critical_map_with(case, x, y, gamma_max, search, || {})
}

/// The `search` onset on every point of `x` × `y`, in parallel (rayon),
/// calling `on_point` after each point (for progress reporting).
///
/// Before computing, every axis value is checked on its own against the
/// base case, so an unknown key or a value out of range is a [`MapError`]
/// (bad input), not a grid of failures.
pub fn critical_map_with(
    case: &Case,
    x: &Axis,
    y: &Axis,
    gamma_max: f64,
    search: Search,
    on_point: impl Fn() + Sync,
) -> Result<CriticalMap, MapError> {
    map_points(case, x, y, gamma_max, search, false, on_point)
}

/// [`critical_map_with`], and each point's onset with its error estimate
/// ([`MapPoint::error_estimate`], from the ladder's two coarser
/// companions: about 0.7× more work at N_W = 10).
pub fn critical_map_estimated(
    case: &Case,
    x: &Axis,
    y: &Axis,
    gamma_max: f64,
    search: Search,
    on_point: impl Fn() + Sync,
) -> Result<CriticalMap, MapError> {
    map_points(case, x, y, gamma_max, search, true, on_point)
}

fn map_points(
    case: &Case,
    x: &Axis,
    y: &Axis,
    gamma_max: f64,
    search: Search,
    estimate: bool,
    on_point: impl Fn() + Sync,
) -> Result<CriticalMap, MapError> {
    if !(gamma_max.is_finite() && gamma_max > 0.0) {
        return Err(MapError::GammaMax(gamma_max));
    }
    // A case collocation refuses as a whole (e.g. with [[terms]]) is bad
    // input, not a grid of failed points.
    if case.method() == Method::Collocation {
        case.collocation_model()?;
    }
    for axis in [x, y] {
        if axis.is_empty() {
            return Err(MapError::Axis(format!("axis `{}` has no values", axis.key)));
        }
    }
    if conflicting_axes(case, &x.key, &y.key) {
        return Err(MapError::Axis(format!(
            "axes `{}` and `{}` set the same parameter (one would overwrite the other); \
             choose two independent keys",
            x.key, y.key
        )));
    }
    let count = x.len().saturating_mul(y.len());
    if count > MAX_MAP_POINTS {
        return Err(MapError::TooLarge {
            count,
            max: MAX_MAP_POINTS,
        });
    }
    for axis in [x, y] {
        axis.check(case)?;
    }
    let points = (0..count)
        .into_par_iter()
        .map(|k| {
            let (ix, iy) = (k % x.len(), k / x.len());
            let (xv, yv) = (x.values[ix], y.values[iy]);
            let found = onset::point(case, (x, y), (xv, yv), gamma_max, search, estimate);
            on_point();
            MapPoint {
                ix,
                iy,
                x: xv,
                y: yv,
                onset: found.onset,
                error_estimate: found.error_estimate,
                u_l_cr_m_per_s: found.u_l_cr_m_per_s,
            }
        })
        .collect();
    Ok(CriticalMap {
        x: x.clone(),
        y: y.clone(),
        gamma_max,
        search,
        points,
    })
}

impl fmt::Display for Axis {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{} ({} values)", self.key, self.values.len())
    }
}

/// True if two override keys address the same parameter on `case`: equal
/// after normalising the segments, one inside the other, a `model` and its
/// parameters, or alternative forms of one parameter as the model's
/// registry entry declares them (`r`, `lambda`, `stiffness` of a torsion
/// spring), which replace each other in the case layer.
fn conflicting_axes(case: &Case, a: &str, b: &str) -> bool {
    case.overrides_conflict(a, b)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn axes_parse() {
        let a = Axis::parse("boundary.top.r=0:1:0.5").unwrap();
        assert_eq!(a.key, "boundary.top.r");
        assert_eq!(a.values, vec![0.0, 0.5, 1.0]);
        assert!(Axis::parse("0:1:0.5").is_err());
        assert!(Axis::parse("=0:1:0.5").is_err());
    }

    #[test]
    fn bad_axis_values_are_input_errors() {
        let case = Case::default_case();
        let x = Axis::new("boundary.top.r", vec![0.5, 1.5]);
        let y = Axis::new("boundary.bottom.r", vec![0.5]);
        let err = critical_map(&case, &x, &y, 30.0, Search::FirstDivergence).unwrap_err();
        assert!(err.to_string().starts_with("boundary.top.r = 1.5"), "{err}");
        let x = Axis::new("boundary.top.rr", vec![0.5]);
        assert!(critical_map(&case, &x, &y, 30.0, Search::FirstDivergence).is_err());
        let x = Axis::new("boundary.bottom.r", vec![0.5]);
        assert!(matches!(
            critical_map(&case, &x, &y, 30.0, Search::FirstDivergence),
            Err(MapError::Axis(_))
        ));
    }
}

#[cfg(test)]
mod axis_conflict_tests {
    use super::conflicting_axes;
    use crate::Case;

    #[test]
    fn alternative_spring_keys_conflict() {
        let case = Case::default_case();
        let conflicting = |a, b| conflicting_axes(&case, a, b);
        assert!(conflicting("boundary.top.r", "boundary.top.lambda"));
        assert!(conflicting("boundary.top.stiffness", "boundary.top.model"));
        assert!(conflicting("boundary.top.r", " boundary . top . r"));
        assert!(conflicting("boundary.top", "boundary.top.r"));
        assert!(conflicting("fluid.eps_g", "fluid.eps_g"));
        assert!(!conflicting("boundary.top.r", "boundary.bottom.r"));
        assert!(!conflicting("fluid.eps_g", "boundary.bottom.r"));
        assert!(!conflicting("pipe.ei", "pipe.length"));
        // The alternatives come from the end's model: elastic's r and
        // rotational_stiffness are one spring, its t and r two.
        let elastic = case.with_overrides(&[
            ("boundary.top.model".into(), "elastic".into()),
            ("boundary.top.r".into(), "0.5".into()),
        ]);
        let elastic = elastic.unwrap();
        assert!(conflicting_axes(
            &elastic,
            "boundary.top.r",
            "boundary.top.rotational_stiffness"
        ));
        assert!(!conflicting_axes(
            &elastic,
            "boundary.top.t",
            "boundary.top.r"
        ));
        assert!(conflicting_axes(&elastic, "terms[0].k", "terms.0.k"));
    }
}
