//! The collocation model: terms, segments, rows, pencil and its modal
//! presentation bound to a flow state (docs/model.md §15).

use crate::error::CollocationError;
use crate::modal::{Modal, modal};
use crate::pencil::{NamedPart, Pencil, assemble};
use crate::rows::{Row, end_rows, junction_rows};
use crate::segments::{Junction, MERGE_TOL, junctions, segments};
use pipedyn_eigen::BoundaryCondition;
use pipedyn_flow::{FlowLoading, TwoPhaseState};
use pipedyn_transform::{
    Coefficient, End, EndPart, PointConstraint, PointPart, SystemFamily, Target, Term,
    TruncatedSystem,
};
use std::sync::Arc;

/// Fewest collocation points accepted (nodes of w'''' on the whole pipe).
pub const MIN_POINTS: usize = 16;
/// Most collocation points accepted: 96 nodes keep the companion of a
/// pipe without point masses within the small dense eigensolver (order ≤ 200).
pub const MAX_POINTS: usize = 96;
/// Default number of collocation points: the lowest roots of the paper's
/// cases are converged to rounding at 32 (docs/model.md §15).
pub const DEFAULT_POINTS: usize = 32;

/// Wavenumbers at which an end's relations are compared; any difference
/// means the model is not a fixed relation among X..X''' (μ is GITT's
/// auxiliary parameter, foreign to the equation of motion).
const MU_PROBES: [f64; 2] = [1.0, 7.3];
/// Relative difference above which two probes count as different.
const MU_RTOL: f64 = 1e-12;

/// Spectral integration of the dimensionless equation of motion
/// (docs/model.md §2, §15) with every term's strong form, bound to a flow
/// state: a [`SystemFamily`] with identity mass in discrete modal
/// coordinates.
///
/// The pipe is split at every interior point of the terms (point parts
/// and supports). On each segment the unknowns are w'''' at its Chebyshev
/// points and a cubic, w⁽ᵐ⁾ = J^{4−m} w'''' + cubic⁽ᵐ⁾; the equation is
/// collocated at every node, the ends' relations (with the terms' end
/// parts) and the junctions' continuity and jump conditions close it. The
/// relations without a time derivative are eliminated exactly (an
/// orthonormal basis of their null space); a relation with a mass part
/// (tip mass, point mass) stays an equation with its λ² entry. The pencil
/// λ²M + λC + K is then presented with M = I in the eigenvectors of the
/// static pencil, computed from the bounded problem (K₀ + sM)⁻¹M, ordered
/// by decreasing |Λ|. Units:
/// dimensionless throughout (x = x*/L, τ of docs/model.md §2).
#[derive(Clone, Debug)]
pub struct CollocationModel {
    points: usize,
    /// (nodes, length) of each segment.
    segments: Vec<(usize, f64)>,
    presentation: Presentation,
    state: TwoPhaseState,
}

/// How the pencil is handed to the stability analysis.
#[derive(Clone, Debug)]
enum Presentation {
    /// Identity mass in modal coordinates (the normal case).
    Modal(Modal),
    /// The reduced pencil itself, M ≠ I (the solver factors M): taken only
    /// if the modal basis is ill-conditioned.
    Nodal(Pencil),
}

/// The terms' strong forms, sorted by kind, each part with its term.
#[derive(Default)]
struct Collected {
    interior: Vec<NamedPart>,
    ends: Vec<(&'static str, EndPart)>,
    points: Vec<(&'static str, PointPart)>,
    supports: Vec<(&'static str, PointConstraint)>,
}

/// Every term's strong form, checked for what this discretization takes.
fn collect(terms: &[Arc<dyn Term>]) -> Result<Collected, CollocationError> {
    let mut out = Collected::default();
    for term in terms {
        let name = term.name();
        let refuse = |reason: &str| CollocationError::UnsupportedTerm {
            term: name.to_string(),
            reason: reason.to_string(),
        };
        let form = term
            .strong_form()
            .ok_or_else(|| refuse("it has no strong (pointwise) form"))?;
        for part in form.interior {
            if part.derivative > 4 {
                return Err(refuse(
                    "an interior part with a derivative of order above 4",
                ));
            }
            if !part.factor.is_finite() {
                return Err(refuse("a part with a non-finite factor"));
            }
            if part.target == Target::Mass && !matches!(part.coefficient, Coefficient::Constant) {
                return Err(refuse(
                    "a mass part with a flow-dependent coefficient (the modal basis is that of one mass matrix)",
                ));
            }
            if part.factor != 0.0 {
                out.interior.push((name, part));
            }
        }
        for part in form.ends {
            if part.target == Target::Mass && !matches!(part.coefficient, Coefficient::Constant) {
                return Err(refuse("an end mass part with a flow-dependent coefficient"));
            }
            out.ends.push((name, part));
        }
        for part in form.points {
            if part.target == Target::Mass && !matches!(part.coefficient, Coefficient::Constant) {
                return Err(refuse(
                    "a point mass part with a flow-dependent coefficient",
                ));
            }
            out.points.push((name, part));
        }
        out.supports
            .extend(term.constraints().into_iter().map(|c| (name, c)));
    }
    Ok(out)
}

impl CollocationModel {
    /// Discretizes with `points` Chebyshev nodes (between [`MIN_POINTS`]
    /// and [`MAX_POINTS`]) between the `top` (x = 0) and `bottom` (x = 1)
    /// end conditions, bound to `state`, with the paper's terms only.
    ///
    /// Fails if `points` is out of range (field `solver.points`), if an end's
    /// relations depend on μ, or if the end relations are degenerate.
    pub fn new(
        top: &dyn BoundaryCondition,
        bottom: &dyn BoundaryCondition,
        points: usize,
        state: TwoPhaseState,
    ) -> Result<Self, CollocationError> {
        Self::with_terms(top, bottom, points, state, &[])
    }

    /// [`Self::new`] with extra terms of the equation (docs/model.md §13)
    /// beside the paper's, each through its strong form
    /// ([`Term::strong_form`], [`Term::constraints`]): interior parts on
    /// the collocated equation, end parts on the ends' relations, point
    /// parts and supports as junctions where the pipe is split.
    ///
    /// Points: the pipe is split at the terms' interior points, and every
    /// segment longer than 24 nodes' worth is halved; a segment of length
    /// h gets max(6, round(points · h)) nodes (32 points: two segments of
    /// 16).
    ///
    /// Fails with [`CollocationError::UnsupportedTerm`], naming the term,
    /// if a term has no strong form or a part this discretization cannot
    /// take (an interior derivative above 4, an end or point derivative
    /// above 2, a flow-dependent mass part, a flow-dependent part on a
    /// relation without a mass part, a damping part on a relation without a
    /// mass part other than on X'' of an X'' = 0 end);
    /// [`CollocationError::PointOutside`] for a point not in (0, 1);
    /// [`CollocationError::DuplicateConstraint`] for two supports at one
    /// point.
    pub fn with_terms(
        top: &dyn BoundaryCondition,
        bottom: &dyn BoundaryCondition,
        points: usize,
        state: TwoPhaseState,
        terms: &[Arc<dyn Term>],
    ) -> Result<Self, CollocationError> {
        if !(MIN_POINTS..=MAX_POINTS).contains(&points) {
            return Err(CollocationError::OutOfRange {
                field: "solver.points".into(),
                value: points as f64,
                expected: "an integer in [16, 96]",
            });
        }
        let top_rel = fixed_relations(top, "top")?;
        let bottom_rel = fixed_relations(bottom, "bottom")?;
        let collected = collect(terms)?;
        let junctions = junctions(collected.points, collected.supports)?;
        let segments = segments(points, &junctions);
        let last = segments.len() - 1;
        let ends_at = |end: End| -> Vec<(&'static str, EndPart)> {
            collected
                .ends
                .iter()
                .filter(|(_, p)| p.end == end)
                .cloned()
                .collect()
        };
        let mut rows: Vec<Row> = Vec::with_capacity(4 * segments.len());
        rows.extend(end_rows(End::Top, top_rel, &ends_at(End::Top), 0)?);
        // Between segments j and j + 1: a term's junction, or plain
        // continuity where a long segment was halved.
        for (j, seg) in segments.iter().enumerate().take(last) {
            let x = seg.b;
            let plain = Junction {
                x0: x,
                support: None,
                parts: Vec::new(),
            };
            let junction = junctions
                .iter()
                .find(|p| (p.x0 - x).abs() <= MERGE_TOL)
                .unwrap_or(&plain);
            rows.extend(junction_rows(j, junction)?);
        }
        rows.extend(end_rows(
            End::Bottom,
            bottom_rel,
            &ends_at(End::Bottom),
            last,
        )?);
        for row in &rows {
            if !row.has_mass() && !row.is_constant_static() {
                let term = row
                    .entries
                    .iter()
                    .find(|e| !matches!(e.coefficient, Coefficient::Constant))
                    .map_or("", |e| e.term);
                return Err(CollocationError::UnsupportedTerm {
                    term: term.to_string(),
                    reason: "a flow-dependent part on an end or junction relation without a mass \
                             part (its elimination would change with the flow)"
                        .into(),
                });
            }
        }
        let pencil = assemble(&segments, &collected.interior, &rows)?;
        let presentation = match modal(&pencil, &state.loading(0.0)) {
            Some(m) => Presentation::Modal(m),
            None => Presentation::Nodal(pencil),
        };
        Ok(Self {
            points,
            segments: segments
                .iter()
                .map(|s| (s.basis.len(), s.b - s.a))
                .collect(),
            presentation,
            state,
        })
    }

    /// The number of collocation points asked for (`solver.points`).
    pub fn points(&self) -> usize {
        self.points
    }

    /// Order of the system: the nodes of every segment plus one per
    /// relation with a mass part.
    pub fn order(&self) -> usize {
        match &self.presentation {
            Presentation::Modal(m) => m.base.nrows(),
            Presentation::Nodal(p) => p.mass.nrows(),
        }
    }

    /// The number of segments (interior points + 1).
    pub fn segments(&self) -> usize {
        self.segments.len()
    }

    /// The 1-norm condition number of the modal basis S, or `None` if the
    /// model fell back to the reduced pencil with M ≠ I (S ill-conditioned).
    pub fn modal_condition(&self) -> Option<f64> {
        match &self.presentation {
            Presentation::Modal(m) => Some(m.condition),
            Presentation::Nodal(_) => None,
        }
    }

    /// The flow state.
    pub fn state(&self) -> &TwoPhaseState {
        &self.state
    }

    /// The equation's coefficients at Γ_l.
    pub fn loading(&self, gamma_l: f64) -> FlowLoading {
        self.state.loading(gamma_l)
    }

    /// Whether K(0) has a resolved real eigenvalue Λ ≤ 0 (Λ = ω² of a
    /// root at Γ_l = 0; resolved: |Λ| within the frequency limit squared;
    /// ≤ 0 within 1e-12 of the largest resolved |Λ|).
    pub(crate) fn has_nonpositive_static_root(&self) -> Result<bool, CollocationError> {
        let limit = SystemFamily::frequency_limit(self).powi(2);
        let n = self.order();
        let real: Vec<f64> = match &self.presentation {
            Presentation::Modal(m) => {
                let b = &m.base;
                let mut out = Vec::with_capacity(n);
                let mut c = 0;
                while c < n {
                    if c + 1 < n && (b[(c, c + 1)] != 0.0 || b[(c + 1, c)] != 0.0) {
                        c += 2; // a complex pair: no real root
                    } else {
                        out.push(b[(c, c)]);
                        c += 1;
                    }
                }
                out
            }
            Presentation::Nodal(p) => {
                use faer::linalg::solvers::Solve;
                let k0 = p.stiffness.at(&self.loading(0.0), n, n);
                let a = pipedyn_numeric::faer_call(|| p.mass.partial_piv_lu().solve(&k0));
                let eig = pipedyn_numeric::faer_call(|| a.eigenvalues())
                    .map_err(|_| CollocationError::NoConvergence)?;
                let scale = eig.iter().fold(0.0_f64, |m, z| m.max(z.norm()));
                eig.iter()
                    .filter(|z| z.im.abs() <= 1e-9 * scale)
                    .map(|z| z.re)
                    .collect()
            }
        };
        let resolved: Vec<f64> = real.into_iter().filter(|l| l.abs() <= limit).collect();
        let scale = resolved.iter().fold(0.0_f64, |m, l| m.max(l.abs()));
        Ok(resolved.iter().any(|&l| l <= 1e-12 * scale))
    }

    /// The system at Γ_l (allocates).
    pub fn system(&self, gamma_l: f64) -> TruncatedSystem {
        let mut out = TruncatedSystem::zeros(self.order());
        SystemFamily::system_into(self, gamma_l, &mut out);
        out
    }
}

impl SystemFamily for CollocationModel {
    fn order(&self) -> usize {
        CollocationModel::order(self)
    }

    fn system_into(&self, gamma_l: f64, out: &mut TruncatedSystem) {
        let n = self.order();
        if out.order() != n {
            *out = TruncatedSystem::zeros(n);
        }
        let load = self.loading(gamma_l);
        self.stiffness_into(gamma_l, &mut out.stiffness);
        match &self.presentation {
            Presentation::Modal(m) => {
                out.damping = m.damping.at(&load, n, n);
                for j in 0..n {
                    for i in 0..n {
                        out.mass[(i, j)] = f64::from(u8::from(i == j));
                    }
                }
            }
            Presentation::Nodal(p) => {
                out.damping = p.damping.at(&load, n, n);
                out.mass.copy_from(&p.mass);
            }
        }
    }

    fn frequency_limit(&self) -> f64 {
        self.segments
            .iter()
            .map(|&(n, h)| crate::segments::segment_limit(n, h))
            .fold(f64::INFINITY, f64::min)
    }

    /// 5e-9 of the spectral scale. The neutral roots of the paper's
    /// conservative default case (Γ_l ≤ 15, 24 … 96 points) were measured
    /// off the real axis by at most 8.9e-10 of the scale (32 points, two
    /// segments of 16, at Γ_l = 15; below 6e-11 at 24, 40 … 96 points):
    /// the collocated pencil is not exactly Hamiltonian, so its highest
    /// resolved roots carry a truncation error in Im ω beside the rounding
    /// (docs/model.md §15). 5e-9 keeps a margin of five.
    fn rounding_rtol(&self) -> f64 {
        5e-9
    }

    fn stiffness_into(&self, gamma_l: f64, out: &mut faer::Mat<f64>) {
        let n = self.order();
        let load = self.loading(gamma_l);
        match &self.presentation {
            Presentation::Modal(m) => {
                if out.nrows() != n || out.ncols() != n {
                    *out = faer::Mat::zeros(n, n);
                }
                out.copy_from(&m.base);
                for (c, k, at_zero) in &m.stiffness {
                    let dv = c.value(&load) - at_zero;
                    if dv != 0.0 {
                        *out += faer::Scale(dv) * k;
                    }
                }
            }
            Presentation::Nodal(p) => *out = p.stiffness.at(&load, n, n),
        }
    }
}

/// The relations of an end, checked to be independent of μ.
fn fixed_relations(
    end: &dyn BoundaryCondition,
    which: &'static str,
) -> Result<[[f64; 4]; 2], CollocationError> {
    let a = end.relations(MU_PROBES[0]);
    let b = end.relations(MU_PROBES[1]);
    let scale = a
        .iter()
        .chain(&b)
        .flatten()
        .fold(0.0_f64, |m, v| m.max(v.abs()));
    let differs = a
        .iter()
        .flatten()
        .zip(b.iter().flatten())
        .any(|(p, q)| !(p.is_finite() && q.is_finite()) || (p - q).abs() > MU_RTOL * scale);
    if differs || scale == 0.0 {
        return Err(CollocationError::WavenumberDependent {
            end: which,
            model: end.name().to_string(),
        });
    }
    Ok(a)
}
