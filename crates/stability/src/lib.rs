//! # pipedyn-stability: complex frequencies, divergence and flutter
//!
//! Solves the quadratic eigenvalue problem of the truncated GITT system
//! (docs/model.md) and classifies its spectrum into
//! stability events: slot patterns (S / D / F f) for gyroscopic
//! conservative systems, and onsets and restabilizations of divergence and
//! flutter for any system (a free end, damping, a follower load;
//! docs/model.md §12). It knows no paper: the names one paper gives to
//! particular pattern changes (Fu et al. 2025, Table 5) live in
//! `pipedyn::paper`.
//!
//! ## Conventions
//!
//! w̄ = a e^(iωτ), so (−ω²M + iωC + K) a = 0. A [`ComplexFrequency`] is
//! ω = re + i·im: `re` is the dimensionless frequency, **im < 0 means
//! growth** (instability). Spectra are returned sorted ascending in Re ω,
//! ties by Im ω (faer's own order is unspecified). Γ_l is the
//! dimensionless liquid velocity; mode orders are 1-based where reported.
//!
//! ## Principal types and functions
//!
//! - [`Structure`]: whether a system is gyroscopic conservative (M = I,
//!   K = Kᵀ, C = −Cᵀ within [`STRUCTURE_RTOL`] = 1e-12), checked on the
//!   matrices. Only then is the spectrum Hamiltonian; every shortcut that
//!   needs it checks it.
//! - [`QepSolver`]: eigenvalues of the QEP with reused workspaces: the
//!   structure-preserving square-reduced method on an N × N matrix for
//!   gyroscopic systems ([`GyroscopicEigen`]: stable roots exactly real,
//!   divergent exactly imaginary); otherwise the scaled companion
//!   [[0, I], [−K, −C]] by a small dense Francis QR ([`SmallEigen`],
//!   2N ≤ [`SMALL_EIG_MAX`]) or faer's eigensolver. [`QepSolver::eigenpairs`] adds
//!   eigenvectors (faer). [`scaled_residual`] checks an eigenpair.
//! - [`RootTolerance`] / [`RootKind`]: one root is stable, divergent,
//!   fluttering or undecided, with scale-aware tolerances
//!   ([`CLASSIFY_RTOL`], [`GENERAL_IM_RTOL`]); [`conjugate_paired`]: a
//!   general system's spectrum with the Hamiltonian pairing (within
//!   [`PAIRING_RTOL`]) decides its neutral roots.
//! - [`orders`] / [`pattern`] (spectrum only) and [`orders_with`] /
//!   [`pattern_with`] (structure known): the paper's slots S / D / F f for
//!   a gyroscopic system, the general per-order kinds S / D / F / ? of
//!   [`general_orders`] otherwise.
//! - [`critical_gamma`]: Γ_l,cr, the first divergence (det K = 0): the
//!   concavity shortcut on λ_min(K) where K is symmetric and affine in Γ_l²
//!   (checked), a det K scan plus Brent otherwise.
//! - [`first_instability`]: the first Γ_l at which any root grows, with its
//!   [`InstabilityKind`], order and ω ([`Instability`]): for a family that
//!   is gyroscopic conservative on the whole range ([`gyroscopic_family`],
//!   checked on the matrices) with K(0) positive definite, the first
//!   divergence itself (Kelvin–Tait–Chetaev), without a growth scan;
//!   otherwise a growth-rate scan ([`first_instability_by_scan`]).
//! - [`StabilityAnalyzer`]: one model at many Γ_l; [`StabilityAnalyzer::events`]
//!   finds every pattern change on [0, Γ_max] by sampling and recursive
//!   bisection; [`instability_events`] gives generic per-order onsets and
//!   restabilizations ([`InstabilityEvent`]).
//! - [`stability_changes`]: every Γ_l on [0, Γ_max] where the stability of
//!   the whole system changes (onset, restabilization, change of kind), with
//!   the kind and ω of the root that changes ([`StabilityChange`]).
//! - [`sweep`]: the lowest orders over a grid of Γ_l, in parallel.
//!
//! ## Limitations
//!
//! - The event search samples patterns every `coarse_step` (default 0.05):
//!   a change *and its reversal* both inside one step (an excursion
//!   narrower than the step) is not seen. Changes closer than the step
//!   but not returning to the same pattern are all found. The scans of
//!   [`first_instability`] and of [`critical_gamma`]'s general path have
//!   the same limit at [`SCAN_STEP`] = 0.05.
//! - The gyroscopic classification tolerance assumes eigenvalue errors
//!   near a double root of order √ε × spectral scale; at N_W beyond ~100
//!   it may need care.
//! - A general system whose spectrum lacks the Hamiltonian pairing
//!   ([`conjugate_paired`]) has neutral roots whose sign of Im ω the general
//!   tolerance cannot decide: they are reported undecided. Undamped systems
//!   (C = 0 with a non-symmetric K, e.g. a free top end at Γ_l = 0 with
//!   gravity) and collocation of the conservative pipe have paired spectra
//!   and are decided (docs/model.md §12).

mod analyzer;
mod branches;
mod changes;
mod classify;
mod divergence;
mod error;
mod events;
mod gyroscopic;
mod hamiltonian;
mod instability;
mod pattern;
mod qep;
mod rigid;
mod small_eig;
mod structure;
mod sweep;

pub use analyzer::{
    EventOptions, MAX_EVENT_SAMPLES, MAX_GAMMA_L, PatternChange, StabilityAnalyzer,
};
pub use branches::{
    AMBIGUITY_RATIO, BranchTracker, LabelledSpectrum, MAX_REFINEMENTS, REFINEMENT_SOLVES, modes_at,
    number_modes,
};
pub use changes::{
    CHANGE_RTOL, MAX_STEP_FACTOR, StabilityChange, StabilityChanges, StabilityState,
    StabilityTransition, StatePoint, change_between, stability_changes, state_at,
};
pub use classify::{
    AXIS_FLOOR_RTOL, GENERAL_IM_RTOL, OrderKind, PAIRING_RTOL, ROUNDING_RTOL, RootKind,
    RootTolerance, conjugate_paired, general_orders, has_hamiltonian_pairing, max_growth,
    orders_with, orders_within, pattern_with,
};
pub use divergence::{
    MAX_SCAN_SAMPLES, SCAN_STEP, critical_gamma, log_determinant, min_stiffness_eigenvalue,
};
pub use error::StabilityError;
pub use events::{InstabilityEvent, Transition, instability_events, name_event_modes};
pub use gyroscopic::gyroscopic_family;
pub use hamiltonian::GyroscopicEigen;
pub use instability::{Instability, InstabilityKind, first_instability, first_instability_by_scan};
pub use pattern::{CLASSIFY_RTOL, OrderFrequency, Slot, SlotPattern, orders, pattern};
pub use qep::{ComplexFrequency, Eigenpair, QepSolver, scaled_residual, sort_frequencies};
pub use rigid::{RIGID_RTOL, RigidDeflated};
pub use small_eig::{SMALL_EIG_MAX, SmallEigen};
pub use structure::{STRUCTURE_RTOL, Structure, is_symmetric};
pub use sweep::{SpectrumPoint, SweepPoint, label_spectra, linspace, spectra, sweep, sweep_serial};
