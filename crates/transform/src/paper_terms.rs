//! The paper's own terms (Fu et al. 2025; docs/model.md §2, §6) as
//! [`Term`]s: inertia, bending, gravity tension, centrifugal and Coriolis.
//!
//! Every model contains them, in this order (which fixes the floating-point
//! order of the sums, so the paper's tables are reproduced bit for bit):
//!
//! ```text
//! M = I
//! C = 2 (Σ Γ_k √β_k) G
//! K = diag(μ⁴) + γ (B + G) + (Σ Γ_k²) A
//! ```
//!
//! They are not in the case-file registry: a case cannot add them twice.

use crate::GittOperators;
use crate::error::TransformError;
use crate::structure::Symmetry;
use crate::term::{Block, Coefficient, Target, Term};
use faer::Mat;
use std::sync::Arc;

/// The paper's terms in assembly order.
pub fn paper_terms() -> Vec<Arc<dyn Term>> {
    vec![
        Arc::new(Inertia),
        Arc::new(Bending),
        Arc::new(GravityTension),
        Arc::new(Centrifugal),
        Arc::new(Coriolis),
    ]
}

/// Inertia ∂²w/∂τ² of pipe and fluid: M_ij = ∫ X̃_i X̃_j = δ_ij (orthonormal
/// modes; the identity is exact, not quadrature).
#[derive(Clone, Copy, Debug, Default)]
pub struct Inertia;

impl Inertia {
    pub(crate) fn block(basis: &GittOperators) -> Block {
        let n = basis.order();
        Block {
            target: Target::Mass,
            coefficient: Coefficient::Constant,
            factor: 1.0,
            matrix: Mat::identity(n, n),
            symmetry: Symmetry::Symmetric,
        }
    }
}

impl Term for Inertia {
    fn name(&self) -> &'static str {
        "inertia"
    }
    fn blocks(&self, basis: &GittOperators) -> Result<Vec<Block>, TransformError> {
        Ok(vec![Self::block(basis)])
    }
}

/// Bending w'''': K_ij = ∫ X̃_i X̃_j'''' = μ_j⁴ δ_ij (the modes are the beam's
/// own eigenfunctions).
#[derive(Clone, Copy, Debug, Default)]
pub struct Bending;

impl Bending {
    pub(crate) fn block(basis: &GittOperators) -> Block {
        let n = basis.order();
        let mu4 = basis.mu4();
        Block {
            target: Target::Stiffness,
            coefficient: Coefficient::Constant,
            factor: 1.0,
            matrix: Mat::from_fn(n, n, |i, j| if i == j { mu4[i] } else { 0.0 }),
            symmetry: Symmetry::Symmetric,
        }
    }
}

impl Term for Bending {
    fn name(&self) -> &'static str {
        "bending"
    }
    fn blocks(&self, basis: &GittOperators) -> Result<Vec<Block>, TransformError> {
        Ok(vec![Self::block(basis)])
    }
}

/// Gravity tension γ [(x − 1) w'' + w']: K += γ (B + G). Symmetric when the
/// modes vanish at both ends (then it is ∫ γ(1 − x) X̃_i' X̃_j'); the
/// declaration is measured, not assumed.
#[derive(Clone, Copy, Debug, Default)]
pub struct GravityTension;

impl GravityTension {
    pub(crate) fn block(basis: &GittOperators) -> Block {
        let n = basis.order();
        let (b, g) = (basis.b(), basis.g());
        let matrix = Mat::from_fn(n, n, |i, j| b[(i, j)] + g[(i, j)]);
        Block {
            target: Target::Stiffness,
            coefficient: Coefficient::Gravity,
            factor: 1.0,
            symmetry: Symmetry::detect(&matrix),
            matrix,
        }
    }
}

impl Term for GravityTension {
    fn name(&self) -> &'static str {
        "gravity-tension"
    }
    fn blocks(&self, basis: &GittOperators) -> Result<Vec<Block>, TransformError> {
        Ok(vec![Self::block(basis)])
    }
}

/// Centrifugal (Σ Γ_k²) w'': K += (Σ Γ_k²) A. Symmetric when the modes
/// vanish at both ends (measured).
#[derive(Clone, Copy, Debug, Default)]
pub struct Centrifugal;

impl Centrifugal {
    pub(crate) fn block(basis: &GittOperators) -> Block {
        let matrix = basis.a().clone();
        Block {
            target: Target::Stiffness,
            coefficient: Coefficient::VelocitySqSum,
            factor: 1.0,
            symmetry: Symmetry::detect(&matrix),
            matrix,
        }
    }
}

impl Term for Centrifugal {
    fn name(&self) -> &'static str {
        "centrifugal"
    }
    fn blocks(&self, basis: &GittOperators) -> Result<Vec<Block>, TransformError> {
        Ok(vec![Self::block(basis)])
    }
}

/// Coriolis 2 (Σ Γ_k √β_k) ∂²w/∂x∂τ: C += 2 (Σ Γ_k √β_k) G. Skew when the
/// modes vanish at both ends (measured).
#[derive(Clone, Copy, Debug, Default)]
pub struct Coriolis;

impl Coriolis {
    pub(crate) fn block(basis: &GittOperators) -> Block {
        let matrix = basis.g().clone();
        Block {
            target: Target::Damping,
            coefficient: Coefficient::CoriolisSum,
            factor: 2.0,
            symmetry: Symmetry::detect(&matrix),
            matrix,
        }
    }
}

impl Term for Coriolis {
    fn name(&self) -> &'static str {
        "coriolis"
    }
    fn blocks(&self, basis: &GittOperators) -> Result<Vec<Block>, TransformError> {
        Ok(vec![Self::block(basis)])
    }
}

/// The paper's blocks in assembly order (infallible: used by
/// [`GittOperators::bind`]).
pub(crate) fn paper_blocks(basis: &GittOperators) -> Vec<Block> {
    vec![
        Inertia::block(basis),
        Bending::block(basis),
        GravityTension::block(basis),
        Centrifugal::block(basis),
        Coriolis::block(basis),
    ]
}
