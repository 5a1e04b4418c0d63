//! Error estimates of stability curves (`crate::curve`): each located
//! change computed again on the ladder's coarser companions and matched
//! with the nearest change of the same kind there.

use super::{ErrorEstimate, Ladder, matched_errors};
use crate::accuracy::Discretization;
use crate::case::Case;
use crate::curve::{KeyScan, StabilityCurve, key_changes};
use crate::map::override_text;
use pipedyn_stability::stability_changes;
use rayon::prelude::*;

/// Per point, per change estimates of Γ_l of the changes of `curve`
/// (computed on `case` with the curve's key set to each value): `None`
/// where a companion fails or has no change of the same transition, kind
/// and mode.
pub fn curve_errors(case: &Case, curve: &StabilityCurve) -> Vec<Vec<Option<ErrorEstimate>>> {
    curve
        .points
        .par_iter()
        .map(|p| {
            let Ok(res) = &p.result else {
                return Vec::new();
            };
            let none = || vec![None; res.changes.len()];
            let Ok(variant) = case.with_override(&curve.key, &override_text(p.value)) else {
                return none();
            };
            let ladder = Ladder::of(&variant, variant.orders());
            let changes_at = |level: usize| {
                let c = ladder.case_at(&variant, level).ok()?;
                let m = Discretization::of(&c).ok()?;
                let r = stability_changes(&m, curve.gamma_max).ok()?;
                Some(
                    r.changes
                        .iter()
                        .map(|c| ((c.transition, c.kind, c.mode), c.gamma_l))
                        .collect::<Vec<_>>(),
                )
            };
            let (ca, cb) = ladder.both(changes_at);
            let (Some(ca), Some(cb)) = (ca, cb) else {
                return none();
            };
            let primary: Vec<_> = res
                .changes
                .iter()
                .map(|c| ((c.transition, c.kind, c.mode), c.gamma_l))
                .collect();
            matched_errors(&ladder, &primary, [&ca, &cb], 0.0)
        })
        .collect()
}

/// Estimates of the key values of `scan`'s changes (found on `case` at a
/// fixed Γ_l): the same scan on the ladder's companions of `case`,
/// matched by transition and kind. `None` where a companion's scan fails
/// or has no such change.
pub fn key_scan_errors(case: &Case, scan: &KeyScan, values: &[f64]) -> Vec<Option<ErrorEstimate>> {
    let ladder = Ladder::of(case, case.orders());
    let at = |level: usize| {
        let c = ladder.case_at(case, level).ok()?;
        let r = key_changes(
            &c,
            &scan.key,
            values,
            scan.gamma_l,
            Some(scan.resolution),
            || {},
        )
        .ok()?;
        Some(
            r.changes
                .iter()
                .map(|c| ((c.transition, c.kind), c.value))
                .collect::<Vec<_>>(),
        )
    };
    let (ca, cb) = ladder.both(at);
    let (Some(ca), Some(cb)) = (ca, cb) else {
        return vec![None; scan.changes.len()];
    };
    let primary: Vec<_> = scan
        .changes
        .iter()
        .map(|c| ((c.transition, c.kind), c.value))
        .collect();
    matched_errors(&ladder, &primary, [&ca, &cb], scan.resolution)
}

/// Fills [`crate::curve::CurvePoint::errors`] of every point of `curve`
/// ([`curve_errors`]).
pub fn estimate_curve(case: &Case, curve: &mut StabilityCurve) {
    let errors = curve_errors(case, curve);
    for (p, e) in curve.points.iter_mut().zip(errors) {
        p.errors = e.into_iter().map(|e| e.map(|e| e.error)).collect();
    }
}

/// Fills [`crate::curve::CurveChange::error_estimate`] of every change of
/// `scan` ([`key_scan_errors`]; `values` as given to [`key_changes`]).
pub fn estimate_key_scan(case: &Case, scan: &mut KeyScan, values: &[f64]) {
    let errors = key_scan_errors(case, scan, values);
    for (c, e) in scan.changes.iter_mut().zip(errors) {
        c.error_estimate = e.map(|e| e.error);
    }
}
