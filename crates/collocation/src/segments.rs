//! The split of [0, 1] into segments at the terms' interior points and the
//! distribution of the collocation points over them (docs/model.md §15).

use crate::chebyshev::SegmentBasis;
use crate::error::CollocationError;
use pipedyn_transform::{PointConstraint, PointPart};

/// Two interior points closer than this (in x ∈ [0, 1]) are one point.
pub(crate) const MERGE_TOL: f64 = 1e-12;

/// Fewest nodes a segment gets, whatever its length.
pub(crate) const MIN_SEGMENT_POINTS: usize = 6;

/// Most nodes a segment gets: a longer one is halved. The largest
/// eigenvalue of the collocated pencil grows like n⁸/h⁴ on a segment of n
/// nodes and length h (its end modes), and the stability solver's
/// companion loses up to |Λ_max|/|ω| · ε on a root ω; halving a 32-node
/// pipe divides Λ_max by about 16 at the same number of nodes (measured:
/// the lowest roots of a clamped–free pipe under flow go from 1.2e-10 to
/// 1e-12 of the pencil's own roots; docs/model.md §15).
pub(crate) const MAX_SEGMENT_POINTS: usize = 24;

/// An interior point 0 < x0 < 1 where the domain is split: a rigid support
/// (its term's name) and/or concentrated parts (each with its term's name).
#[derive(Clone, Debug)]
pub(crate) struct Junction {
    /// Where.
    pub x0: f64,
    /// The term that supports the pipe here, if any.
    pub support: Option<&'static str>,
    /// The concentrated parts here.
    pub parts: Vec<(&'static str, PointPart)>,
}

/// One segment [a, b] with its basis; its unknowns start at `offset`.
#[derive(Clone, Debug)]
pub(crate) struct Segment {
    /// Left end.
    pub a: f64,
    /// Right end.
    pub b: f64,
    /// Its spectral-integration basis.
    pub basis: SegmentBasis,
    /// Index of its first unknown (v_0) in the global vector.
    pub offset: usize,
}

impl Segment {
    /// Number of unknowns: n values of w'''' and four cubic coefficients.
    pub fn width(&self) -> usize {
        self.basis.len() + 4
    }
}

/// The junctions of the terms' point parts and supports, sorted by x0,
/// points within [`MERGE_TOL`] merged.
///
/// Fails if a point is not strictly inside (0, 1) or if two supports fall
/// on the same point.
pub(crate) fn junctions(
    parts: Vec<(&'static str, PointPart)>,
    supports: Vec<(&'static str, PointConstraint)>,
) -> Result<Vec<Junction>, CollocationError> {
    let inside = |term: &str, x0: f64| {
        if x0.is_finite() && x0 > 0.0 && x0 < 1.0 {
            Ok(())
        } else {
            Err(CollocationError::PointOutside {
                term: term.to_string(),
                x0,
            })
        }
    };
    let mut out: Vec<Junction> = Vec::new();
    let find = |out: &mut Vec<Junction>, x0: f64| -> usize {
        if let Some(i) = out.iter().position(|j| (j.x0 - x0).abs() <= MERGE_TOL) {
            return i;
        }
        out.push(Junction {
            x0,
            support: None,
            parts: Vec::new(),
        });
        out.len() - 1
    };
    for (term, c) in supports {
        inside(term, c.x0)?;
        let i = find(&mut out, c.x0);
        if let Some(first) = out[i].support {
            return Err(CollocationError::DuplicateConstraint {
                x0: c.x0,
                first: first.to_string(),
                second: term.to_string(),
            });
        }
        out[i].support = Some(term);
    }
    for (term, p) in parts {
        inside(term, p.x0)?;
        let i = find(&mut out, p.x0);
        out[i].parts.push((term, p));
    }
    out.sort_by(|a, b| a.x0.total_cmp(&b.x0));
    Ok(out)
}

/// Nodes of a segment of length `h`: the density of `points` nodes on
/// the whole pipe, at least [`MIN_SEGMENT_POINTS`].
pub(crate) fn nodes_for(points: usize, h: f64) -> usize {
    ((points as f64 * h).round() as usize).max(MIN_SEGMENT_POINTS)
}

/// The segments between 0, the junctions' x0 and 1, each halved while it
/// would get more than [`MAX_SEGMENT_POINTS`] nodes. A segment of length h
/// gets max([`MIN_SEGMENT_POINTS`], round(points · h)) nodes: the density
/// of `points` nodes on the whole pipe, with a floor for short segments.
pub(crate) fn segments(points: usize, junctions: &[Junction]) -> Vec<Segment> {
    let breaks: Vec<f64> = junctions.iter().map(|j| j.x0).collect();
    let mut offset = 0;
    spans(points, &breaks)
        .into_iter()
        .map(|(a, b)| {
            let seg = Segment {
                a,
                b,
                basis: SegmentBasis::new(a, b, nodes_for(points, b - a)),
                offset,
            };
            offset += seg.width();
            seg
        })
        .collect()
}

/// The (a, b) of every segment for `points` nodes and interior `breaks`
/// (sorted): the spans between 0, the breaks and 1, each halved while it
/// would get more than [`MAX_SEGMENT_POINTS`] nodes.
pub(crate) fn spans(points: usize, interior: &[f64]) -> Vec<(f64, f64)> {
    let mut breaks = vec![0.0];
    breaks.extend_from_slice(interior);
    breaks.push(1.0);
    let mut spans: Vec<(f64, f64)> = Vec::new();
    for w in breaks.windows(2) {
        let mut stack = vec![(w[0], w[1])];
        while let Some((a, b)) = stack.pop() {
            if nodes_for(points, b - a) > MAX_SEGMENT_POINTS {
                let m = 0.5 * (a + b);
                stack.push((m, b));
                stack.push((a, m));
            } else {
                spans.push((a, b));
            }
        }
    }
    spans
}

/// The largest |ω| a segment of `n` nodes and length `h` resolves,
/// (π (n − 6) / (4h))²: the beam frequency of (n − 6)/4 half-waves per
/// unit of the segment's length (docs/model.md §15).
pub(crate) fn segment_limit(n: usize, h: f64) -> f64 {
    let q = std::f64::consts::PI * (n as f64 - 6.0).max(0.0) / (4.0 * h);
    q * q
}
