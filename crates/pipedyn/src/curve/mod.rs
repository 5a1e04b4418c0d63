//! Stability curves: where the stability of a case changes, over one case
//! parameter (docs/model.md §12, "Stability changes").
//!
//! Two modes:
//!
//! - [`stability_curve`]: for each value of one case key (a dotted key as in
//!   `--set`, e.g. `dimensionless.beta`), every Γ_l on [0, `gamma_max`] at
//!   which the stability changes ([`stability_changes`]), in parallel over
//!   the values: the classical u_cf(β) curve of the cantilever.
//! - [`key_changes`]: Γ_l held fixed, each key value at which the stability
//!   changes, located by bisection on the key between grid values with
//!   different states, to a stated resolution.
//!
//! Each point is the base case with the key overridden
//! ([`Case::with_override`], [`override_text`]) and solved by the
//! discretization the case selects ([`Discretization`]). A point that fails
//! carries its error and does not stop the others; an unknown key or a value
//! the case rejects on its own is bad input up front ([`CurveError`]).
//!
//! Files: this one the curve over Γ_l ([`stability_curve`]) and what both
//! modes share; `key_scan.rs` the scan at a fixed Γ_l ([`key_changes`]);
//! `report.rs` the typed analysis every front calls, [`curve`]: a
//! [`Prepared`](crate::Prepared) case and [`CurveOptions`] (the key and
//! its values, `gamma_max` or a fixed `gamma_l`, `resolution`) in, a
//! [`CurveReport`] (the `pipedyn curve --json` object, with error
//! estimates and their warnings) out, and [`curve_cost`] for a front's
//! announcement.
//!
//! ```
//! use pipedyn::Case;
//! use pipedyn::curve::stability_curve;
//!
//! let case = Case::default_case().with_override("solver.modes", "6")?;
//! let curve = stability_curve(&case, "fluid.eps_g", &[0.2, 0.5], 10.0).unwrap();
//! let first = curve.points[1].result.as_ref().unwrap().changes[0];
//! assert!((first.gamma_l - 6.49).abs() < 0.02);
//! # Ok::<(), pipedyn::CaseError>(())
//! ```

use rayon::prelude::*;
use serde::ser::SerializeStruct;
use serde::{Serialize, Serializer};

use crate::accuracy::{Discretization, SolveError};
use crate::case::{Case, CaseError, Method};
use crate::map::{MAX_VALUES, MapError, override_text};
use crate::stability::{
    ComplexFrequency, InstabilityKind, MAX_GAMMA_L, StabilityChanges, StabilityState,
    StabilityTransition, stability_changes,
};

mod key_scan;
mod report;
pub use key_scan::{FailedBracket, KeyPoint, KeyScan, default_resolution, key_changes};
pub use report::{CurveOptions, CurveReport, CurveScan, curve, curve_cost};

/// Bad input of a curve (nothing is computed).
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum CurveError {
    /// An unknown key, a value the case rejects, no values (as for a map).
    #[error("{0}")]
    Map(#[from] MapError),
    /// A numeric argument out of range.
    #[error("{field} = {} is out of range: must be {expected}", pipedyn_numeric::display_number(*value))]
    OutOfRange {
        /// `gamma_max`, `gamma_l` or `resolution`.
        field: &'static str,
        /// The rejected value.
        value: f64,
        /// Valid range.
        expected: &'static str,
    },
}

impl From<CaseError> for CurveError {
    fn from(e: CaseError) -> Self {
        CurveError::Map(MapError::Case(e))
    }
}

/// One value of the key and every stability change of its case.
#[derive(Clone, Debug, PartialEq)]
pub struct CurvePoint {
    /// The key's value.
    pub value: f64,
    /// The changes on [0, `gamma_max`], or why the point failed.
    pub result: Result<StabilityChanges, SolveError>,
    /// The estimated error of each change's Γ_l, in the order of
    /// `result`'s changes (empty if not estimated;
    /// [`crate::estimate::estimate_curve`]).
    pub errors: Vec<Option<f64>>,
}

impl Serialize for CurvePoint {
    /// `{ value, at_zero, changes, error }` (`at_zero` null and `changes`
    /// empty where the point failed; `error` null otherwise).
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let mut st = s.serialize_struct("CurvePoint", 5)?;
        st.serialize_field("value", &self.value)?;
        let ok = self.result.as_ref().ok();
        st.serialize_field("at_zero", &ok.map(|r| r.at_zero))?;
        st.serialize_field("changes", &ok.map_or(&[][..], |r| &r.changes[..]))?;
        st.serialize_field("error_estimates", &self.errors)?;
        let err = self.result.as_ref().err().map(|e| e.to_string());
        st.serialize_field("error", &err)?;
        st.end()
    }
}

/// One change of a curve, flat: where (key value, Γ_l), what and ω.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct CurveChange {
    /// The key's value.
    pub value: f64,
    /// Γ_l of the change (the fixed Γ_l in [`key_changes`]).
    pub gamma_l: f64,
    /// Onset, restabilization or change of kind (in increasing Γ_l, or in
    /// increasing key value for [`key_changes`]).
    pub transition: StabilityTransition,
    /// The kind of the root that changes.
    pub kind: InstabilityKind,
    /// The state below (lower Γ_l, or lower key value).
    pub from: StabilityState,
    /// The state above.
    pub to: StabilityState,
    /// The changing root at the change, ω = Re + i·Im (Im < 0 growth).
    pub omega: ComplexFrequency,
    /// Its 1-based mode (branch followed from Γ_l = 0); `None` at a fixed
    /// Γ_l ([`key_changes`]), where no continuation names it.
    pub mode: Option<usize>,
    /// The estimated error of where it is: of `gamma_l` on a curve, of
    /// `value` at a fixed Γ_l ([`crate::estimate::estimate_curve`],
    /// [`crate::estimate::estimate_key_scan`]); `None` if not estimated or
    /// if the estimate could not be made.
    pub error_estimate: Option<f64>,
}

/// [`stability_curve`]'s result.
#[derive(Clone, Debug, PartialEq)]
pub struct StabilityCurve {
    /// The dotted case key.
    pub key: String,
    /// Upper end of every search in Γ_l.
    pub gamma_max: f64,
    /// One point per value, in the order given.
    pub points: Vec<CurvePoint>,
}

impl StabilityCurve {
    /// Every change of every point, in point order then Γ_l.
    pub fn changes(&self) -> Vec<CurveChange> {
        self.points
            .iter()
            .filter_map(|p| p.result.as_ref().ok().map(|r| (p.value, r, &p.errors)))
            .flat_map(|(value, r, errors)| {
                r.changes.iter().enumerate().map(move |(i, c)| CurveChange {
                    value,
                    gamma_l: c.gamma_l,
                    transition: c.transition,
                    kind: c.kind,
                    from: c.from,
                    to: c.to,
                    omega: c.omega,
                    mode: c.mode,
                    error_estimate: errors.get(i).copied().flatten(),
                })
            })
            .collect()
    }

    /// Number of failed points.
    pub fn failures(&self) -> usize {
        self.points.iter().filter(|p| p.result.is_err()).count()
    }
}

impl Serialize for StabilityCurve {
    /// `{ mode: "gamma-max", key, gamma_max, points, changes, failed }`.
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let mut st = s.serialize_struct("StabilityCurve", 6)?;
        st.serialize_field("mode", "gamma-max")?;
        st.serialize_field("key", &self.key)?;
        st.serialize_field("gamma_max", &self.gamma_max)?;
        st.serialize_field("points", &self.points)?;
        st.serialize_field("changes", &self.changes())?;
        st.serialize_field("failed", &self.failures())?;
        st.end()
    }
}

/// The checks shared by both modes: values present, every value accepted
/// by the case on its own, a collocation case buildable.
pub(crate) fn check_input(case: &Case, key: &str, values: &[f64]) -> Result<(), CurveError> {
    if values.is_empty() {
        return Err(MapError::Axis(format!("`{key}` has no values")).into());
    }
    if values.len() > MAX_VALUES {
        return Err(MapError::TooLarge {
            count: values.len(),
            max: MAX_VALUES,
        }
        .into());
    }
    if case.method() == Method::Collocation {
        case.collocation_model()?;
    }
    for &v in values {
        case.with_override(key, &override_text(v))?;
    }
    Ok(())
}

/// The system of the case with `key` = `value`.
pub(crate) fn variant(case: &Case, key: &str, value: f64) -> Result<Discretization, SolveError> {
    let v = case.with_override(key, &override_text(value))?;
    Discretization::of(&v)
}

/// Every change of stability on [0, `gamma_max`] for each value of `key`
/// (see [`stability_curve_with`]).
pub fn stability_curve(
    case: &Case,
    key: &str,
    values: &[f64],
    gamma_max: f64,
) -> Result<StabilityCurve, CurveError> {
    stability_curve_with(case, key, values, gamma_max, || {})
}

/// Every change of stability on [0, `gamma_max`] ([`stability_changes`])
/// for each value of `key`, in parallel (rayon), calling `on_point` after
/// each value (progress).
///
/// # Errors
///
/// [`CurveError`] for bad input: no values, more than [`MAX_VALUES`], an
/// unknown key or a value the case rejects, `gamma_max` outside (0, 1e6].
/// A value that fails later is kept as its error in its [`CurvePoint`].
pub fn stability_curve_with(
    case: &Case,
    key: &str,
    values: &[f64],
    gamma_max: f64,
    on_point: impl Fn() + Sync,
) -> Result<StabilityCurve, CurveError> {
    if !(gamma_max.is_finite() && gamma_max > 0.0 && gamma_max <= MAX_GAMMA_L) {
        return Err(CurveError::OutOfRange {
            field: "gamma_max",
            value: gamma_max,
            expected: "a finite number in (0, 1e6]",
        });
    }
    check_input(case, key, values)?;
    let points = values
        .par_iter()
        .map(|&value| {
            let result = variant(case, key, value)
                .and_then(|m| stability_changes(&m, gamma_max).map_err(SolveError::from));
            on_point();
            CurvePoint {
                value,
                result,
                errors: Vec::new(),
            }
        })
        .collect();
    Ok(StabilityCurve {
        key: key.to_string(),
        gamma_max,
        points,
    })
}
