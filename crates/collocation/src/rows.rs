//! The end and junction rows: the relations that close the collocated
//! equation on each segment (docs/model.md §15).
//!
//! An end contributes its `BoundaryCondition`'s two relations in its
//! outward coordinate s (s = −x at the top, s = x − 1 at the bottom; odd
//! derivatives flip sign at the top), with the terms' [`EndPart`]s added
//! to the shear or moment relation as `pipedyn_transform::strong`
//! normalizes them. A junction at x0 contributes four rows: w, w', w''
//! continuous and the jump [w''']₍x0⁻₎^₍x0⁺₎ = −(point parts), or, at a
//! rigid support, w(x0⁻) = w(x0⁺) = 0 with w', w'' continuous.

use crate::error::CollocationError;
use crate::segments::Junction;
use pipedyn_transform::{Coefficient, End, EndPart, EndRelation, Target};

/// Which end of a segment an entry evaluates at.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Side {
    /// The segment's left end a.
    Left,
    /// The segment's right end b.
    Right,
}

/// One entry of a row: `value × coefficient(Γ_l) × w⁽ᵐ⁾` of `segment` at
/// `side` (in x), with the time derivative of `target`.
#[derive(Clone, Debug)]
pub(crate) struct Entry {
    /// The operator (λ⁰, λ¹ or λ² with λ the root of e^{λτ}).
    pub target: Target,
    /// Its flow dependence.
    pub coefficient: Coefficient,
    /// The segment.
    pub segment: usize,
    /// Its end.
    pub side: Side,
    /// Order m of the x-derivative, 0 … 3.
    pub derivative: usize,
    /// The constant multiplier.
    pub value: f64,
    /// The term it comes from (empty for the end's own relation).
    pub term: &'static str,
}

/// A row: the sum of its entries is zero.
#[derive(Clone, Debug, Default)]
pub(crate) struct Row {
    /// Its entries.
    pub entries: Vec<Entry>,
}

impl Row {
    /// Whether an entry multiplies λ² (a mass part): the row is kept as an
    /// equation of the pencil instead of eliminating a constant.
    pub fn has_mass(&self) -> bool {
        self.entries.iter().any(|e| e.target == Target::Mass)
    }

    /// Whether every entry is λ-free with a constant coefficient.
    pub fn is_constant_static(&self) -> bool {
        self.entries.iter().all(|e| {
            e.target == Target::Stiffness && matches!(e.coefficient, Coefficient::Constant)
        })
    }
}

/// The kind of a normalized end relation.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Kind {
    Shear,
    Moment,
    Other,
}

/// The two relations of an end normalized as [`EndRelation`] says: the
/// shear relation (X''' coefficient 1), then the moment relation (X'''
/// eliminated, X'' coefficient 1), other relations as given.
fn normalize(rel: [[f64; 4]; 2]) -> [(Kind, [f64; 4]); 2] {
    let scale = rel.iter().flatten().fold(0.0_f64, |m, v| m.max(v.abs()));
    let tol = 1e-12 * scale;
    let pick = |k: usize| usize::from(rel[1][k].abs() > rel[0][k].abs());
    let eliminate = |r: [f64; 4], by: [f64; 4], k: usize| -> [f64; 4] {
        let f = r[k];
        let mut out = [0.0; 4];
        for m in 0..4 {
            out[m] = if m == k { 0.0 } else { r[m] - f * by[m] };
        }
        out
    };
    let scaled = |r: [f64; 4], k: usize| r.map(|v| v / r[k]);
    let second = |r: [f64; 4]| -> (Kind, [f64; 4]) {
        let s = r.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
        if r[2].abs() > 1e-12 * s {
            (Kind::Moment, scaled(r, 2))
        } else {
            (Kind::Other, r)
        }
    };
    if rel[0][3].abs() > tol || rel[1][3].abs() > tol {
        let p = pick(3);
        let shear = scaled(rel[p], 3);
        let other = eliminate(rel[1 - p], shear, 3);
        [(Kind::Shear, shear), second(other)]
    } else if rel[0][2].abs() > tol || rel[1][2].abs() > tol {
        let p = pick(2);
        let moment = scaled(rel[p], 2);
        let other = eliminate(rel[1 - p], moment, 2);
        [(Kind::Moment, moment), (Kind::Other, other)]
    } else {
        [(Kind::Other, rel[0]), (Kind::Other, rel[1])]
    }
}

/// An end's two rows with the terms' end parts (`parts`: term name and
/// part, for this end only). `segment` is the first (top) or last
/// (bottom) segment.
///
/// A part on a relation the end does not have is absorbed by the end's
/// reaction and dropped, as the contract says. A damping part on a row
/// without a mass part would make the pencil first order there; it is
/// dropped only where it is exact to do so (the row is X'' = 0 and the
/// part is on X'': (1 + cλ) X'' = 0 has the same finite roots), otherwise
/// the term is refused.
pub(crate) fn end_rows(
    end: End,
    relations: [[f64; 4]; 2],
    parts: &[(&'static str, EndPart)],
    segment: usize,
) -> Result<[Row; 2], CollocationError> {
    let (side, sign) = match end {
        End::Top => (Side::Left, -1.0),
        End::Bottom => (Side::Right, 1.0),
    };
    let flip = |m: usize| if m % 2 == 1 { sign } else { 1.0 };
    let normalized = normalize(relations);
    let mut rows: [Row; 2] = Default::default();
    let mut damped: [Vec<&'static str>; 2] = Default::default();
    for (row, (_, rel)) in rows.iter_mut().zip(&normalized) {
        for (m, &c) in rel.iter().enumerate() {
            if c != 0.0 {
                row.entries.push(Entry {
                    target: Target::Stiffness,
                    coefficient: Coefficient::Constant,
                    segment,
                    side,
                    derivative: m,
                    value: c * flip(m),
                    term: "",
                });
            }
        }
    }
    for (term, part) in parts {
        let refuse = |reason: String| CollocationError::UnsupportedTerm {
            term: term.to_string(),
            reason,
        };
        let kind = match part.relation {
            EndRelation::Shear => Kind::Shear,
            EndRelation::Moment => Kind::Moment,
        };
        // X''' appears only in the shear relation (a part on it is the
        // beam's own shear, e.g. Kelvin–Voigt damping's).
        let max = if kind == Kind::Shear { 3 } else { 2 };
        if part.derivative > max {
            return Err(refuse(format!(
                "an end part with derivative {} (at most {max} in an end's {} relation)",
                part.derivative,
                if kind == Kind::Shear {
                    "shear"
                } else {
                    "moment"
                }
            )));
        }
        if part.factor == 0.0 {
            continue;
        }
        if !part.factor.is_finite() {
            return Err(CollocationError::NotFinite);
        }
        let Some(r) = normalized.iter().position(|(k, _)| *k == kind) else {
            continue; // absorbed by the end's reaction
        };
        if part.target == Target::Damping {
            damped[r].push(term);
        }
        rows[r].entries.push(Entry {
            target: part.target,
            coefficient: part.coefficient,
            segment,
            side,
            derivative: part.derivative,
            value: part.factor * flip(part.derivative),
            term,
        });
    }
    for r in 0..2 {
        if damped[r].is_empty() || rows[r].has_mass() {
            continue;
        }
        // The row is exactly X⁽ᵐ⁾ = 0 (m = 2: a moment-free end; m = 3: a
        // shear-free one) and every damping part is on X⁽ᵐ⁾ itself:
        // (1 + cλ) X⁽ᵐ⁾ = 0 has the same finite roots.
        let rel = normalized[r].1;
        let pure = |m: usize| (0..4).all(|j| rel[j] == if j == m { 1.0 } else { 0.0 });
        let damped_on = |m: usize| {
            rows[r]
                .entries
                .iter()
                .filter(|e| e.target == Target::Damping)
                .all(|e| e.derivative == m)
        };
        if (pure(2) && damped_on(2)) || (pure(3) && damped_on(3)) {
            rows[r].entries.retain(|e| e.target != Target::Damping);
        } else {
            return Err(CollocationError::UnsupportedTerm {
                term: damped[r][0].to_string(),
                reason: format!(
                    "a damping part on the {} end's {} relation, which has no mass part: the \
                     relation would be first order in time, which a second-order system with \
                     identity mass cannot represent (it is exact only on X'' of an end whose \
                     relation is X'' = 0)",
                    match end {
                        End::Top => "top",
                        End::Bottom => "bottom",
                    },
                    match normalized[r].0 {
                        Kind::Shear => "shear",
                        Kind::Moment => "moment",
                        Kind::Other => "kinematic",
                    }
                ),
            });
        }
    }
    Ok(rows)
}

/// The four rows of junction `j` between segments `j` (left) and `j + 1`.
pub(crate) fn junction_rows(j: usize, junction: &Junction) -> Result<[Row; 4], CollocationError> {
    let (l, r) = (j, j + 1);
    let entry = |segment, side, derivative, value| Entry {
        target: Target::Stiffness,
        coefficient: Coefficient::Constant,
        segment,
        side,
        derivative,
        value,
        term: "",
    };
    let continuity = |m| Row {
        entries: vec![entry(r, Side::Left, m, 1.0), entry(l, Side::Right, m, -1.0)],
    };
    if junction.support.is_some() {
        // w(x0) = 0 on both sides, w', w'' continuous, w''' free: the
        // concentrated parts at a support are absorbed by its reaction.
        return Ok([
            Row {
                entries: vec![entry(l, Side::Right, 0, 1.0)],
            },
            Row {
                entries: vec![entry(r, Side::Left, 0, 1.0)],
            },
            continuity(1),
            continuity(2),
        ]);
    }
    let mut jump = continuity(3);
    for (term, part) in &junction.parts {
        if part.derivative > 2 {
            return Err(CollocationError::UnsupportedTerm {
                term: term.to_string(),
                reason: format!(
                    "a point part with derivative {} (at most 2: w''' jumps at the point)",
                    part.derivative
                ),
            });
        }
        if part.factor == 0.0 {
            continue;
        }
        if !part.factor.is_finite() {
            return Err(CollocationError::NotFinite);
        }
        jump.entries.push(Entry {
            target: part.target,
            coefficient: part.coefficient,
            segment: l,
            side: Side::Right,
            derivative: part.derivative,
            value: part.factor,
            term,
        });
    }
    if !jump.has_mass()
        && let Some((term, _)) = junction
            .parts
            .iter()
            .find(|(_, p)| p.target == Target::Damping && p.factor != 0.0)
    {
        return Err(CollocationError::UnsupportedTerm {
            term: term.to_string(),
            reason: format!(
                "a damping part at x0 = {} without a mass part there: the jump condition \
                 would be first order in time, which a second-order system with identity \
                 mass cannot represent",
                pipedyn_numeric::display_number(junction.x0)
            ),
        });
    }
    Ok([continuity(0), continuity(1), continuity(2), jump])
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A free end's relations (X'' = 0, X''' = 0) in either order give the
    /// shear row X''' and the moment row X''; a clamped end has neither.
    #[test]
    fn relations_are_normalized_as_the_contract_says() {
        let [a, b] = normalize([[0.0, 0.0, 0.0, 2.0], [0.0, 0.0, 3.0, 1.0]]);
        assert_eq!(a, (Kind::Shear, [0.0, 0.0, 0.0, 1.0]));
        assert_eq!(b, (Kind::Moment, [0.0, 0.0, 1.0, 0.0]));
        let [a, b] = normalize([[1.0, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0]]);
        assert_eq!((a.0, b.0), (Kind::Other, Kind::Other));
        let [a, b] = normalize([[1.0, 0.0, 0.0, 0.0], [0.0, 2.0, 4.0, 0.0]]);
        assert_eq!(a, (Kind::Moment, [0.0, 0.5, 1.0, 0.0]));
        assert_eq!(b.0, Kind::Other);
    }
}
