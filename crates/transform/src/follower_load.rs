//! The follower load of Beck's column (docs/model.md §13): a compressive
//! force P at a free end that stays tangent to the pipe there.

use crate::GittOperators;
use crate::builtin_terms::one_of;
use crate::error::TransformError;
use crate::strong::{Profile, StrongForm, StrongPart};
use crate::structure::Symmetry;
use crate::term::{Block, Coefficient, Target, Term, TermContext, TermEntry, parse_params};
use pipedyn_params::{Alternatives, Params, RangeError};
use serde::Deserialize;

/// A tangential (follower) end load, Beck's column: + p w'' with
/// p = P L²/EI, P > 0 compressive (Beck's sign; P < 0 pulls), finite.
///
/// The force acts at a free end along the tangent there and is carried to
/// the other end, so the axial force is −P all along and the term is
/// `+ p w''` (dimensionally `+ P w''`). Because the force turns with the end,
/// its lateral component −P w' cancels that of the axial force and the
/// free end keeps w''' = 0 (a dead load would change it to
/// w''' + p w' = 0): the basis's own end conditions stay valid, and the
/// Galerkin block is the strong projection
///
/// ```text
/// K += p A,     A_ij = ∫ X̃_i X̃_j''
/// ```
///
/// (the operator of the paper's centrifugal term, Σ Γ_k² A: at Γ_l = 0 a
/// follower load p equals Σ Γ_k² = p with β = 0). A is not symmetric when
/// an end moves (A_ij = [X̃_i X̃_j']₀¹ − ∫ X̃_i' X̃_j'), so the load does no
/// work that a potential could store: the block is declared with the
/// symmetry it has (measured), the system is non-conservative, and the
/// stability crate takes its general path. With both ends fixed (w = 0)
/// A is symmetric and the load is an ordinary uniform compression.
///
/// Sources: M. Beck, "Die Knicklast des einseitig eingespannten,
/// tangential gedrückten Stabes", *ZAMP* 3 (1952) 225–228; V. V. Bolotin,
/// *Nonconservative Problems of the Theory of Elastic Stability*, Pergamon
/// 1963; M. P. Païdoussis, *Fluid–Structure Interactions* vol. 1, 2nd ed.
/// (2014), the cantilevered pipe's analogy with Beck's column: clamped–free,
/// flutter at p = 20.05 by coalescence of modes 1 and 2.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FollowerLoad {
    p: f64,
}

impl FollowerLoad {
    /// From the dimensionless load p = P L²/EI (finite, either sign; > 0 is
    /// compression; key `p`).
    pub fn new(p: f64) -> Result<Self, TransformError> {
        TransformError::check_range(
            "p",
            p,
            f64::MIN,
            f64::MAX,
            "a finite number (either sign; > 0 is compression)",
        )
        .map(|p| Self { p })
    }

    /// p = P L²/EI.
    pub fn p(&self) -> f64 {
        self.p
    }
}

impl Term for FollowerLoad {
    fn name(&self) -> &'static str {
        "follower-load"
    }
    fn describe(&self) -> String {
        format!("follower-load (p = {})", self.p)
    }
    fn blocks(&self, basis: &GittOperators) -> Result<Vec<Block>, TransformError> {
        let matrix = basis.a().clone();
        Ok(vec![Block {
            target: Target::Stiffness,
            coefficient: Coefficient::Constant,
            factor: self.p,
            symmetry: Symmetry::detect(&matrix),
            matrix,
        }])
    }

    // + p w'' pointwise; the end relations are the basis's own (a follower
    // load keeps w''' = 0 at the free end), so it needs no fixed ends.
    fn strong_form(&self) -> Option<StrongForm> {
        Some(StrongForm::interior(vec![StrongPart {
            target: Target::Stiffness,
            coefficient: Coefficient::Constant,
            factor: self.p,
            derivative: 2,
            profile: Profile::uniform(),
        }]))
    }
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct FollowerParams {
    force: Option<f64>,
    p: Option<f64>,
}

fn build_follower(params: &Params, ctx: &TermContext) -> Result<Box<dyn Term>, TransformError> {
    const NAME: &str = "follower-load";
    let f: FollowerParams = parse_params(NAME, params)?;
    let p = one_of(
        NAME,
        ("force", f.force),
        ("p", f.p),
        "EI and length",
        ctx,
        |force, c| Some(force * c.length?.powi(2) / c.ei?),
    )?;
    Ok(Box::new(FollowerLoad::new(p)?))
}

inventory::submit! {
    TermEntry {
        name: "follower-load",
        summary: "tangential (follower) end load +p w'', Beck's column: one of force (N) or p = PL^2/EI, > 0 compressive",
        params: &[
            ("force", "follower force P in N, finite, > 0 is compression (needs pipe.ei, pipe.length)"),
            ("p", "dimensionless load p = PL^2/EI, finite, > 0 is compression (alternative to force)"),
        ],
        alternatives: &[Alternatives {
            forms: &[&["force"], &["p"]],
            required: true,
        }],
        build: build_follower,
    }
}
