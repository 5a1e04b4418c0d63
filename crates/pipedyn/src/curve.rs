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
    ComplexFrequency, InstabilityKind, MAX_GAMMA_L, StabilityAnalyzer, StabilityChanges,
    StabilityState, StabilityTransition, StatePoint, change_between, log_determinant,
    stability_changes, state_at,
};
use crate::transform::SystemFamily;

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
fn check_input(case: &Case, key: &str, values: &[f64]) -> Result<(), CurveError> {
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
fn variant(case: &Case, key: &str, value: f64) -> Result<Discretization, SolveError> {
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

/// The state of one grid value in [`key_changes`].
#[derive(Clone, Debug, PartialEq)]
pub struct KeyPoint {
    /// The key's value.
    pub value: f64,
    /// The state at the fixed Γ_l, or why it failed.
    pub state: Result<StabilityState, SolveError>,
}

impl Serialize for KeyPoint {
    /// `{ value, state, error }`.
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let mut st = s.serialize_struct("KeyPoint", 3)?;
        st.serialize_field("value", &self.value)?;
        st.serialize_field("state", &self.state.as_ref().ok())?;
        let err = self.state.as_ref().err().map(|e| e.to_string());
        st.serialize_field("error", &err)?;
        st.end()
    }
}

/// A change between two grid values whose bisection failed.
#[derive(Clone, Debug, PartialEq)]
pub struct FailedBracket {
    /// The lower grid value.
    pub lo: f64,
    /// The upper grid value.
    pub hi: f64,
    /// Why.
    pub error: SolveError,
}

/// [`key_changes`]'s result.
#[derive(Clone, Debug, PartialEq)]
pub struct KeyScan {
    /// The dotted case key.
    pub key: String,
    /// The fixed Γ_l.
    pub gamma_l: f64,
    /// Width in the key's units to which each change is bracketed; the
    /// reported value is the bracket's midpoint.
    pub resolution: f64,
    /// The state at each grid value, in the order given.
    pub points: Vec<KeyPoint>,
    /// The changes, ascending in the key.
    pub changes: Vec<CurveChange>,
    /// Changes between grid values that could not be located.
    pub failed_brackets: Vec<FailedBracket>,
}

impl KeyScan {
    /// Failed grid values and brackets.
    pub fn failures(&self) -> usize {
        self.points.iter().filter(|p| p.state.is_err()).count() + self.failed_brackets.len()
    }
}

impl Serialize for KeyScan {
    /// `{ mode: "gamma-l", key, gamma_l, resolution, points, changes,
    /// failed_brackets: [{lo, hi, error}], failed }`.
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        #[derive(Serialize)]
        struct Bracket<'a> {
            lo: f64,
            hi: f64,
            error: &'a str,
        }
        let texts: Vec<String> = self
            .failed_brackets
            .iter()
            .map(|b| b.error.to_string())
            .collect();
        let brackets: Vec<Bracket<'_>> = self
            .failed_brackets
            .iter()
            .zip(&texts)
            .map(|(b, e)| Bracket {
                lo: b.lo,
                hi: b.hi,
                error: e,
            })
            .collect();
        let mut st = s.serialize_struct("KeyScan", 8)?;
        st.serialize_field("mode", "gamma-l")?;
        st.serialize_field("key", &self.key)?;
        st.serialize_field("gamma_l", &self.gamma_l)?;
        st.serialize_field("resolution", &self.resolution)?;
        st.serialize_field("points", &self.points)?;
        st.serialize_field("changes", &self.changes)?;
        st.serialize_field("failed_brackets", &brackets)?;
        st.serialize_field("failed", &self.failures())?;
        st.end()
    }
}

/// The default resolution of [`key_changes`]: 1e-9 · max(1, max |value|).
pub fn default_resolution(values: &[f64]) -> f64 {
    1e-9 * values.iter().fold(1.0_f64, |m, v| m.max(v.abs()))
}

/// The classified spectrum of the case with `key` = `value` at `gamma_l`.
fn key_point(case: &Case, key: &str, value: f64, gamma_l: f64) -> Result<StatePoint, SolveError> {
    let model = variant(case, key, value)?;
    let mut an = StabilityAnalyzer::new(&model);
    Ok(state_at(&mut an, gamma_l)?)
}

fn decided(p: &StatePoint, gamma_l: f64) -> Result<StabilityState, SolveError> {
    Ok(p.decided(gamma_l, "stability at a key value")?)
}

/// Each value of `key` at which the stability at the fixed `gamma_l`
/// changes: the state is computed at every grid value (sorted ascending,
/// in parallel), and between neighbours of different states the change is
/// bisected on the key, to `resolution` (`None`: [`default_resolution`]).
/// ω is the changing root at the bracket end where its kind is unstable
/// (within `resolution` of the change); a divergence that begins or ends
/// is moved to the zero of det K beside the bracket (Brent on the key to
/// 1e-12 · max(1, |value|)), with ω = 0. `on_point` is called after each
/// grid value and each located change.
///
/// What it can miss: a change and its reversal between two grid values;
/// several changes between two grid values are found only if they do not
/// return to the same state (the bisection follows every differing half).
///
/// # Errors
///
/// [`CurveError`] for bad input as for [`stability_curve_with`];
/// `gamma_l` outside [0, 1e6], `resolution` not a finite number > 0.
pub fn key_changes(
    case: &Case,
    key: &str,
    values: &[f64],
    gamma_l: f64,
    resolution: Option<f64>,
    on_point: impl Fn() + Sync,
) -> Result<KeyScan, CurveError> {
    if !(gamma_l.is_finite() && (0.0..=MAX_GAMMA_L).contains(&gamma_l)) {
        return Err(CurveError::OutOfRange {
            field: "gamma_l",
            value: gamma_l,
            expected: "a finite number in [0, 1e6]",
        });
    }
    let resolution = resolution.unwrap_or_else(|| default_resolution(values));
    if !(resolution.is_finite() && resolution > 0.0) {
        return Err(CurveError::OutOfRange {
            field: "resolution",
            value: resolution,
            expected: "a finite number > 0",
        });
    }
    check_input(case, key, values)?;
    let mut sorted = values.to_vec();
    sorted.sort_by(f64::total_cmp);
    sorted.dedup();
    let computed: Vec<(f64, Result<StatePoint, SolveError>)> = sorted
        .par_iter()
        .map(|&v| {
            let p = key_point(case, key, v, gamma_l);
            on_point();
            (v, p)
        })
        .collect();
    let points: Vec<KeyPoint> = computed
        .iter()
        .map(|(v, p)| KeyPoint {
            value: *v,
            state: p
                .as_ref()
                .map_err(Clone::clone)
                .and_then(|p| decided(p, gamma_l)),
        })
        .collect();
    // Neighbours (among the decided values) of different states.
    let decided_points: Vec<(f64, &StatePoint)> = computed
        .iter()
        .filter_map(|(v, p)| {
            p.as_ref()
                .ok()
                .filter(|p| p.state.is_some())
                .map(|p| (*v, p))
        })
        .collect();
    let brackets: Vec<_> = decided_points
        .windows(2)
        .filter(|w| w[0].1.state != w[1].1.state)
        .map(|w| (w[0], w[1]))
        .collect();
    let located: Vec<(f64, f64, Result<Vec<CurveChange>, SolveError>)> = brackets
        .par_iter()
        .map(|&((lo, plo), (hi, phi))| {
            let mut out = Vec::new();
            let r = bisect_key(
                case,
                key,
                gamma_l,
                resolution,
                (lo, plo.clone()),
                (hi, phi.clone()),
                &mut out,
            );
            on_point();
            (lo, hi, r.map(|()| out))
        })
        .collect();
    let mut changes = Vec::new();
    let mut failed_brackets = Vec::new();
    for (lo, hi, r) in located {
        match r {
            Ok(c) => changes.extend(c),
            Err(error) => failed_brackets.push(FailedBracket { lo, hi, error }),
        }
    }
    changes.sort_by(|a, b| a.value.total_cmp(&b.value));
    Ok(KeyScan {
        key: key.to_string(),
        gamma_l,
        resolution,
        points,
        changes,
        failed_brackets,
    })
}

/// Bisection on the key between `a` and `b` (decided, different states),
/// following every half whose ends differ.
fn bisect_key(
    case: &Case,
    key: &str,
    gamma_l: f64,
    resolution: f64,
    a: (f64, StatePoint),
    b: (f64, StatePoint),
    out: &mut Vec<CurveChange>,
) -> Result<(), SolveError> {
    if a.1.state == b.1.state {
        return Ok(());
    }
    let m = 0.5 * (a.0 + b.0);
    if b.0 - a.0 <= resolution || m <= a.0 || m >= b.0 {
        if let Some(c) = change_between(m, &a.1, &b.1, None) {
            // A divergence that begins or ends: where det K = 0 beside the
            // bracket (the state bisection is late by up to (tol/slope)²;
            // docs/model.md §12).
            let crossing = c.from.is_stable() != c.to.is_stable();
            let (value, omega) = if crossing && c.kind == InstabilityKind::Divergence {
                match divergence_zero(case, key, gamma_l, m)? {
                    Some(v) => (v, ComplexFrequency::default()),
                    None => (m, c.omega),
                }
            } else {
                (m, c.omega)
            };
            out.push(CurveChange {
                value,
                gamma_l,
                transition: c.transition,
                kind: c.kind,
                from: c.from,
                to: c.to,
                omega,
                mode: None,
                error_estimate: None,
            });
        }
        return Ok(());
    }
    let pm = key_point(case, key, m, gamma_l)?;
    decided(&pm, gamma_l)?;
    bisect_key(case, key, gamma_l, resolution, a, (m, pm.clone()), out)?;
    bisect_key(case, key, gamma_l, resolution, (m, pm), b, out)
}

/// (sign, ln |det K|) of the case with `key` = `value` at `gamma_l`.
fn det_k(case: &Case, key: &str, value: f64, gamma_l: f64) -> Result<(f64, f64), SolveError> {
    let model = variant(case, key, value)?;
    let n = model.order();
    let mut k = faer::Mat::zeros(n, n);
    model.stiffness_into(gamma_l, &mut k);
    Ok(log_determinant(&k, &mut Vec::new())?)
}

/// The zero of det K (as a function of the key at fixed Γ_l) nearest `at`
/// within 1e-3 · max(1, |at|), if det K changes sign there; Brent to
/// 1e-12 · max(1, |at|). ω there is 0 (a root passing through ω = 0).
fn divergence_zero(
    case: &Case,
    key: &str,
    gamma_l: f64,
    at: f64,
) -> Result<Option<f64>, SolveError> {
    let scale = at.abs().max(1.0);
    for d in [1e-9, 1e-7, 1e-5, 1e-3] {
        let (a, b) = (at - d * scale, at + d * scale);
        let ((sa, la), (sb, lb)) = (det_k(case, key, a, gamma_l)?, det_k(case, key, b, gamma_l)?);
        if sa == sb || sa == 0.0 || sb == 0.0 {
            continue;
        }
        let mut failure = None;
        let root = crate::numeric::brent(
            |v| match det_k(case, key, v, gamma_l) {
                Ok((s, l)) => s * (l - la).clamp(-700.0, 700.0).exp(),
                Err(e) => {
                    failure.get_or_insert(e);
                    f64::NAN
                }
            },
            a,
            b,
            sa,
            sb * (lb - la).clamp(-700.0, 700.0).exp(),
            1e-12 * scale,
        );
        if let Some(e) = failure {
            return Err(e);
        }
        return Ok(root.ok());
    }
    Ok(None)
}
