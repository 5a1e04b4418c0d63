//! Classification of single roots and of mode orders for any system
//! (docs/model.md §12).
//!
//! A root ω of w̄ ∝ e^(iωτ) is stable if Im ω ≥ 0 (neutral, damped or
//! overdamped), divergent if it grows on the imaginary axis (Re ω = 0,
//! Im ω < 0) and fluttering if it grows while oscillating (Re ω ≠ 0,
//! Im ω < 0). "= 0" and "< 0" are decided with the scale-aware tolerances of
//! [`RootTolerance`]; a root the tolerance cannot decide is
//! [`RootKind::Undecided`], never guessed.

use crate::pattern::{
    CLASSIFY_RTOL, OrderFrequency, Slot, SlotPattern, hamiltonian_orders, hamiltonian_orders_with,
};
use crate::qep::ComplexFrequency;
use crate::structure::Structure;
use serde::Serialize;

/// Relative tolerance on Im ω for systems without the gyroscopic
/// structure, against the spectral scale max(1, max |ω|).
///
/// Their roots are simple except at isolated collisions, and a simple
/// eigenvalue of the scaled companion carries an error of order
/// ε κ (κ its condition number, 1–1e3 for the GITT systems seen), i.e.
/// below 1e-12 of the scale. 1e-9 leaves a margin of 1e3 above that and
/// moves a located onset by at most 1e-9 · scale / |d Im ω / dΓ_l|
/// (≈ 1e-6 in Γ_l at N_W = 10). A root of a gyroscopic system uses the
/// wider [`CLASSIFY_RTOL`], because there stable roots are exactly neutral
/// and only the √ε splitting of near-double roots must be absorbed.
pub const GENERAL_IM_RTOL: f64 = 1e-9;

/// The kind of one root, or of one mode order.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum RootKind {
    /// Im ω ≥ −tol: neutral, damped or overdamped.
    Stable,
    /// Im ω < −tol on the imaginary axis (|Re ω| ≤ tol): static growth.
    Divergence,
    /// Im ω < −tol off the axis: oscillatory growth.
    Flutter,
    /// |Im ω| within the tolerance of a system without the gyroscopic
    /// structure whose spectrum lacks the Hamiltonian pairing (see
    /// [`conjugate_paired`]): the sign of Im ω is below what the
    /// computation resolves.
    Undecided,
}

impl RootKind {
    /// True for divergence and flutter.
    pub fn is_unstable(self) -> bool {
        matches!(self, RootKind::Divergence | RootKind::Flutter)
    }

    /// Severity used to summarize several roots: unstable kinds win over
    /// undecided, undecided over stable.
    fn severity(self) -> u8 {
        match self {
            RootKind::Stable => 0,
            RootKind::Undecided => 1,
            RootKind::Divergence => 2,
            RootKind::Flutter => 3,
        }
    }

    /// The slot code of an order of this kind (general pattern).
    pub fn slot(self) -> Slot {
        match self {
            RootKind::Stable => Slot::Stable,
            RootKind::Divergence => Slot::Divergent,
            RootKind::Flutter => Slot::Flutter,
            RootKind::Undecided => Slot::Undecided,
        }
    }
}

/// The absolute tolerances used to classify the roots of one spectrum.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct RootTolerance {
    /// |Im ω| at or below this is zero (neutral).
    pub im: f64,
    /// |Re ω| at or below this is zero (on the imaginary axis).
    pub re: f64,
    /// The structure the tolerance was chosen for.
    pub structure: Structure,
    /// For a general system: its spectrum shows the Hamiltonian pairing of
    /// a conservative gyroscopic system ([`conjugate_paired`]), so a root
    /// within `im` of the real axis is neutral. Always `false` for a
    /// gyroscopic system (its structure already decides).
    pub paired: bool,
}

impl RootTolerance {
    /// Tolerances for the spectrum `freqs` of a system with `structure`:
    /// re = [`CLASSIFY_RTOL`] · s, im = [`CLASSIFY_RTOL`] · s (gyroscopic)
    /// or [`GENERAL_IM_RTOL`] · s (general), s = max(1, max |ω|); for a
    /// general system, `paired` from [`conjugate_paired`] with that `im`.
    pub fn new(freqs: &[ComplexFrequency], structure: Structure) -> Self {
        let scale = freqs.iter().fold(1.0_f64, |m, w| m.max(w.abs()));
        let gyroscopic = structure.is_gyroscopic();
        let im_rtol = if gyroscopic {
            CLASSIFY_RTOL
        } else {
            GENERAL_IM_RTOL
        };
        let im = im_rtol * scale;
        Self {
            im,
            re: CLASSIFY_RTOL * scale,
            structure,
            paired: !gyroscopic && conjugate_paired(freqs, im),
        }
    }

    /// True if a root within `im` of the real axis is neutral: the system
    /// is gyroscopic, or its spectrum shows the Hamiltonian pairing.
    pub fn neutral_is_stable(&self) -> bool {
        self.structure.is_gyroscopic() || self.paired
    }

    /// The kind of root `w`.
    pub fn classify(&self, w: ComplexFrequency) -> RootKind {
        if !(w.re.is_finite() && w.im.is_finite()) {
            return RootKind::Undecided;
        }
        if w.im >= self.im {
            return RootKind::Stable;
        }
        if w.im > -self.im {
            // Neutral within the tolerance: only a Hamiltonian spectrum
            // (by structure, or shown by the roots themselves) says that
            // such a root is neutral rather than slowly growing.
            return if self.neutral_is_stable() {
                RootKind::Stable
            } else {
                RootKind::Undecided
            };
        }
        if w.re.abs() <= self.re {
            RootKind::Divergence
        } else {
            RootKind::Flutter
        }
    }
}

/// The largest growth rate −min Im ω of a spectrum (negative if every root
/// decays), with the root that has it. `None` for an empty spectrum.
pub fn max_growth(freqs: &[ComplexFrequency]) -> Option<(f64, ComplexFrequency)> {
    freqs
        .iter()
        .min_by(|a, b| a.im.total_cmp(&b.im))
        .map(|w| (-w.im, *w))
}

/// One mode order of any system: its kind and representative root.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct OrderKind {
    /// The order's kind (the most severe of its roots).
    pub kind: RootKind,
    /// The representative root: the one with Re ω > 0 of an oscillatory
    /// order, the most growing one of an order on the imaginary axis.
    pub omega: ComplexFrequency,
}

/// The mode orders of any spectrum (all 2N roots, sorted as
/// [`crate::QepSolver::frequencies`] returns them), lowest first.
///
/// A real QEP pairs each root ω with −ω̄. Roots with Re ω > tol are one
/// order each (their mirror is not counted); roots on the imaginary axis
/// are taken in ascending Im ω two by two, each pair one order (an
/// oscillatory pair that has met on the axis), so there are N orders.
/// Axis orders come first, then ascending Re ω, as in the paper's
/// convention for divergent slots.
pub fn general_orders(freqs: &[ComplexFrequency], tol: &RootTolerance) -> Vec<OrderKind> {
    let mut axis: Vec<ComplexFrequency> = freqs
        .iter()
        .copied()
        .filter(|w| w.re.abs() <= tol.re)
        .collect();
    axis.sort_by(|a, b| a.im.total_cmp(&b.im));
    let mut out: Vec<OrderKind> = axis
        .chunks(2)
        .map(|pair| {
            let (kind, omega) = pair
                .iter()
                .map(|&w| (tol.classify(w), w))
                .max_by_key(|(k, _)| k.severity())
                .unwrap_or((RootKind::Undecided, ComplexFrequency::default()));
            // On the axis the growing root is reported, with Re ω = 0.
            let omega = if kind.is_unstable() { pair[0] } else { omega };
            OrderKind { kind, omega }
        })
        .collect();
    let mut off: Vec<ComplexFrequency> = freqs.iter().copied().filter(|w| w.re > tol.re).collect();
    off.sort_by(|a, b| a.re.total_cmp(&b.re));
    out.extend(off.into_iter().map(|w| OrderKind {
        kind: tol.classify(w),
        omega: w,
    }));
    out
}

/// True if every root with |Im ω| > `tol.im` has its conjugate ω̄ in the
/// spectrum within `tol` (the Hamiltonian pairing ω, ω̄ beside the real
/// pairing ω, −ω̄). Damping breaks it: a decaying root has no growing twin.
pub fn has_hamiltonian_pairing(freqs: &[ComplexFrequency], tol: &RootTolerance) -> bool {
    let near = tol.im.max(tol.re);
    freqs.iter().all(|w| {
        w.im.abs() <= tol.im
            || freqs
                .iter()
                .any(|v| (v.re - w.re).abs() <= near && (v.im + w.im).abs() <= near)
    })
}

/// Relative tolerance of the conjugate match in [`conjugate_paired`]:
/// a root ω's partner must lie within `PAIRING_RTOL` · max(1, |ω|) of ω̄.
///
/// A quadruple ±a ± ib of an exactly Hamiltonian system comes out of the
/// general (unstructured) eigensolver with its members off by rounding:
/// measured on Chebyshev collocation of the paper's cases (24 … 64
/// points, Γ_l ≤ 25, every resolved root) below 5e-8 of |ω|. A damped
/// root has no partner at all (its mirror −ω̄ decays too), so the
/// mismatch is then of order |Im ω| itself.
pub const PAIRING_RTOL: f64 = 1e-6;

/// True if the spectrum shows the Hamiltonian pairing of a conservative
/// gyroscopic system: every root ω with |Im ω| > `neutral` has a partner,
/// another root of the spectrum (never ω itself), within
/// [`PAIRING_RTOL`] · max(1, |ω|) of ω̄ (docs/model.md §12).
///
/// A real QEP always pairs ω with −ω̄; a Hamiltonian spectrum pairs it
/// with ω̄ as well (quadruples ω, −ω, ω̄, −ω̄). Where that pairing holds, a
/// simple root within `neutral` of the real axis cannot be a slowly
/// growing one: its conjugate would be another root at distance 2|Im ω|.
/// Damping breaks the pairing (a decaying root with |Im ω| > `neutral`
/// has no growing twin), and so does a growing root with |Im ω| > `neutral`
/// of a damped or follower-loaded system whose twin decays; then the
/// function is false and neutral roots stay undecided. Roots within
/// `neutral` of the axis carry no evidence either way: a spectrum whose
/// every root lies there (C ≈ 0) is paired. An empty spectrum is not.
pub fn conjugate_paired(freqs: &[ComplexFrequency], neutral: f64) -> bool {
    !freqs.is_empty()
        && freqs.iter().enumerate().all(|(i, w)| {
            if !(w.re.is_finite() && w.im.is_finite()) {
                return false;
            }
            if w.im.abs() <= neutral {
                return true;
            }
            let near = PAIRING_RTOL * w.abs().max(1.0);
            freqs
                .iter()
                .enumerate()
                .any(|(j, v)| j != i && (v.re - w.re).abs() <= near && (v.im + w.im).abs() <= near)
        })
}

/// The orders of a spectrum whose system has `structure`, as
/// [`OrderFrequency`] slots: the paper's S / D / F f ([`crate::orders`]) for a
/// gyroscopic system and for a general one whose spectrum shows the
/// Hamiltonian pairing ([`conjugate_paired`]; then with the general
/// tolerance on Im ω), the general per-order kinds S / D / F / ? of
/// [`general_orders`] otherwise (F is then one order's own flutter, never
/// half of a coupled pair).
pub fn orders_with(freqs: &[ComplexFrequency], structure: Structure) -> Vec<OrderFrequency> {
    if structure.is_gyroscopic() {
        return hamiltonian_orders(freqs);
    }
    let tol = RootTolerance::new(freqs, structure);
    if tol.paired {
        return hamiltonian_orders_with(freqs, tol.re, tol.im);
    }
    general_orders(freqs, &tol)
        .into_iter()
        .map(|o| OrderFrequency {
            slot: o.kind.slot(),
            omega: o.omega,
        })
        .collect()
}

/// The slot pattern of the lowest `k` orders for a system with `structure`
/// (see [`orders_with`]).
pub fn pattern_with(freqs: &[ComplexFrequency], structure: Structure, k: usize) -> SlotPattern {
    SlotPattern(
        orders_with(freqs, structure)
            .into_iter()
            .take(k)
            .map(|o| o.slot)
            .collect(),
    )
}
