//! A term's strong form: what a discretization of the equation itself
//! (spectral collocation, docs/model.md §15) needs from a term, beside the
//! Galerkin blocks GITT takes (docs/model.md §13).
//!
//! A term's strong form has four kinds of parts, all in the
//! dimensionless variables of docs/model.md §2 (x = x*/L ∈ [0, 1] from the
//! top, τ the dimensionless time):
//!
//! - [`StrongPart`]: `factor × coefficient(Γ_l) × a(x) × ∂ᵐw/∂xᵐ` added to
//!   the operator of the equation that multiplies ∂²/∂τ² (`Mass`), ∂/∂τ
//!   (`Damping`) or 1 (`Stiffness`), on the open interval;
//! - [`EndPart`]: a contribution to one of an end's two relations (the
//!   shear-force or the bending-moment balance), in the end's outward
//!   coordinate s (s = −x at the top, s = x − 1 at the bottom), the
//!   convention of `pipedyn_eigen::BoundaryCondition`;
//! - [`PointPart`]: a concentrated term `factor × coefficient × δ(x − x0) ×
//!   ∂ᵐw/∂xᵐ(x0)` added to an operator at an interior point; a
//!   discretization splits the domain there and applies the jump
//!   [w''']₍x0⁻₎^₍x0⁺₎ = −(the part), with w, w', w'' continuous;
//! - [`PointConstraint`]: a rigid point support w(x0) = 0 (its reaction is
//!   whatever keeps it there), for GITT a constraint on the coordinates.
//!
//! Profiles ([`Profile`]) are closures, so a term's profile may carry its
//! parameters (a step at x0, a taper, a measured distribution).

use crate::term::{Coefficient, Target};
use std::fmt;
use std::sync::Arc;

/// A dimensionless profile a(x) on x ∈ [0, 1], shared and thread-safe.
#[derive(Clone)]
pub struct Profile(Arc<dyn Fn(f64) -> f64 + Send + Sync>);

impl Profile {
    /// a(x) = 1.
    pub fn uniform() -> Self {
        Self(Arc::new(|_| 1.0))
    }

    /// Any profile, e.g. one that carries a term's parameters:
    /// `Profile::new(move |x| if x < x0 { 1.0 } else { 0.0 })`.
    pub fn new(f: impl Fn(f64) -> f64 + Send + Sync + 'static) -> Self {
        Self(Arc::new(f))
    }

    /// a(x).
    pub fn at(&self, x: f64) -> f64 {
        (self.0)(x)
    }
}

impl fmt::Debug for Profile {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "Profile(a(0) = {}, a(1) = {})",
            self.at(0.0),
            self.at(1.0)
        )
    }
}

impl Default for Profile {
    fn default() -> Self {
        Self::uniform()
    }
}

/// One pointwise part of a term's strong form:
/// `factor × coefficient(Γ_l) × profile(x) × ∂ᵐw/∂xᵐ` (m = `derivative`)
/// added to the operator that multiplies ∂²w/∂τ² (`Mass`), ∂w/∂τ
/// (`Damping`) or w (`Stiffness`).
///
/// A profile may jump only at an interior point the term also declares
/// (a [`PointPart`] or [`PointConstraint`] x0): a discretization splits the
/// domain there, and each side sees a smooth profile.
#[derive(Clone, Debug)]
pub struct StrongPart {
    /// The operator it is added to.
    pub target: Target,
    /// The flow dependence of its coefficient.
    pub coefficient: Coefficient,
    /// A constant multiplier (the term's parameter, e.g. k*).
    pub factor: f64,
    /// Order m of the x-derivative, 0 … 4.
    pub derivative: usize,
    /// The profile a(x) ([`Profile::uniform`] for a uniform term).
    pub profile: Profile,
}

/// An end of the pipe.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum End {
    /// x = 0, where the pipe hangs (outward coordinate s = −x).
    Top,
    /// x = 1 (outward coordinate s = x − 1).
    Bottom,
}

/// Which of an end's two relations an [`EndPart`] adds to.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum EndRelation {
    /// The shear-force balance: the end's relation that contains X''',
    /// scaled so that X''' has coefficient 1 (after X''' is eliminated from
    /// the other relation). An end whose relations contain no X''' holds
    /// its displacement by a reaction (pinned, clamped, rotational spring):
    /// the part is absorbed by that reaction and has no effect.
    Shear,
    /// The bending-moment balance: the relation that contains X'' once X'''
    /// is eliminated from it, scaled so that X'' has coefficient 1. An end
    /// with no such relation (clamped) absorbs the part.
    Moment,
}

/// A term's contribution to an end's relation, in the end's outward
/// coordinate s: `factor × coefficient(Γ_l) × ∂ᵐX/∂sᵐ` (m = `derivative`,
/// 0 … 3 for `Shear`, 0 … 2 for `Moment`), with ∂²/∂τ² applied for
/// `Mass` and ∂/∂τ for `Damping`, added to the relation's left side
/// (`relation + part = 0`).
///
/// Example: a tip mass χ at a free bottom end turns X''' = 0 into
/// X''' − χ ∂²X/∂τ² − χγ X' = 0 (its inertia and the tension of its
/// weight): two parts, `(Mass, Constant, −χ, 0)` and
/// `(Stiffness, Gravity, −χ, 1)`. A uniform tension T* at a free end turns
/// it into X''' − T* X' = 0: `(Stiffness, Constant, −T*, 1)` at both ends.
#[derive(Clone, Debug)]
pub struct EndPart {
    /// The end.
    pub end: End,
    /// The relation it adds to.
    pub relation: EndRelation,
    /// The time derivative: `Mass` (∂²/∂τ²), `Damping` (∂/∂τ) or
    /// `Stiffness` (none).
    pub target: Target,
    /// The flow dependence of its coefficient.
    pub coefficient: Coefficient,
    /// A constant multiplier.
    pub factor: f64,
    /// Order m of the s-derivative (outward coordinate).
    pub derivative: usize,
}

/// A concentrated part at an interior point 0 < x0 < 1:
/// `factor × coefficient(Γ_l) × δ(x − x0) × ∂ᵐw/∂xᵐ(x0)` added to the
/// `target` operator. Galerkin: the block `factor × X̃_i(x0) X̃_j⁽ᵐ⁾(x0)`.
/// Strong form: w, w', w'' continuous at x0 and
/// w'''(x0⁺) − w'''(x0⁻) = −factor × coefficient × ∂ᵐw/∂xᵐ(x0) (with the
/// time derivative of `target`).
///
/// Example: a point spring k* gives `(Stiffness, Constant, k*, 0)`, a
/// point mass χ_p gives `(Mass, Constant, χ_p, 0)`.
#[derive(Clone, Debug)]
pub struct PointPart {
    /// Where, 0 < x0 < 1.
    pub x0: f64,
    /// The operator it is added to.
    pub target: Target,
    /// The flow dependence of its coefficient.
    pub coefficient: Coefficient,
    /// A constant multiplier.
    pub factor: f64,
    /// Order m of the x-derivative, 0 … 1 (the jump is in w''').
    pub derivative: usize,
}

/// A rigid point support at an interior point 0 < x0 < 1: w(x0) = 0 at all
/// times, slope and curvature continuous, w''' free to jump (the reaction).
/// GITT keeps it as a linear constraint Σ X̃_j(x0) w̄_j = 0 on the
/// coordinates; a discretization of the equation splits the domain at x0.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PointConstraint {
    /// Where, 0 < x0 < 1.
    pub x0: f64,
}

/// A term's whole strong form: its interior parts, its contributions to
/// the end relations and its concentrated parts. Point supports are
/// declared separately ([`crate::Term::constraints`]), because GITT needs
/// them too.
#[derive(Clone, Debug, Default)]
pub struct StrongForm {
    /// Parts on the open interval.
    pub interior: Vec<StrongPart>,
    /// Parts of the end relations.
    pub ends: Vec<EndPart>,
    /// Concentrated parts at interior points.
    pub points: Vec<PointPart>,
}

impl StrongForm {
    /// A strong form with interior parts only.
    pub fn interior(parts: Vec<StrongPart>) -> Self {
        Self {
            interior: parts,
            ..Self::default()
        }
    }
}
