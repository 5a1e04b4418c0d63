//! Stability along a case key at a fixed Γ_l ([`key_changes`]): the state
//! at every grid value, and each change located by bisection on the key
//! between neighbours of different states, a divergence moved to the zero
//! of det K beside its bracket.

use rayon::prelude::*;
use serde::ser::SerializeStruct;
use serde::{Serialize, Serializer};

use std::sync::atomic::{AtomicUsize, Ordering};

use super::{CurveChange, CurveError, check_input, variant};
use crate::accuracy::SolveError;
use crate::case::Case;
/// (done, total) after each unit of a key scan.
type ProgressFn<'a> = dyn Fn(usize, usize) + Sync + 'a;
use crate::stability::{
    ComplexFrequency, InstabilityKind, MAX_GAMMA_L, StabilityAnalyzer, StabilityState, StatePoint,
    change_between, log_determinant, state_at,
};
use crate::transform::SystemFamily;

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
/// [`CurveError`] for bad input as for [`stability_curve_with`](super::stability_curve_with);
/// `gamma_l` outside [0, 1e6], `resolution` not a finite number > 0.
pub fn key_changes(
    case: &Case,
    key: &str,
    values: &[f64],
    gamma_l: f64,
    resolution: Option<f64>,
    on_point: impl Fn() + Sync,
) -> Result<KeyScan, CurveError> {
    key_changes_counted(case, key, values, gamma_l, resolution, &|_, _| on_point())
}

/// [`key_changes`] with `progress` called with (done, total) after each
/// grid value and each located change; `total` is the number of distinct
/// grid values, then, once the brackets are known, that plus their
/// number.
pub(crate) fn key_changes_counted(
    case: &Case,
    key: &str,
    values: &[f64],
    gamma_l: f64,
    resolution: Option<f64>,
    progress: &ProgressFn<'_>,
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
    let done = AtomicUsize::new(0);
    let tick = |total: usize| progress(done.fetch_add(1, Ordering::Relaxed) + 1, total);
    let computed: Vec<(f64, Result<StatePoint, SolveError>)> = sorted
        .par_iter()
        .map(|&v| {
            let p = key_point(case, key, v, gamma_l);
            tick(sorted.len());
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
            tick(sorted.len() + brackets.len());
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
