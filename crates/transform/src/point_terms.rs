//! Point terms at an interior point 0 < x0 < 1 (docs/model.md §13): a
//! spring, a mass and a rigid support. Each is registered under its
//! case-file name.
//!
//! A point term makes w''' jump at x0, which no finite sum of the smooth
//! beam eigenfunctions has: GITT converges slowly there (the error of a
//! frequency or a critical velocity falls like N_W⁻³, measured in
//! docs/model.md §13), and a discretization that splits the domain at x0
//! (the strong form) is the accurate reference.

use crate::GittOperators;
use crate::builtin_terms::one_of;
use crate::error::TransformError;
use crate::strong::{PointConstraint, PointPart, Profile, StrongForm, StrongPart};
use crate::structure::Symmetry;
use crate::term::{Block, Coefficient, Target, Term, TermContext, TermEntry, parse_params};
use faer::Mat;
use pipedyn_params::{Alternatives, Params, RangeError};
use serde::Deserialize;

const NON_NEGATIVE: &str = "a finite number >= 0";
const INTERIOR: &str = "a finite number in (0, 1), open: an interior point x/L";

/// `x0` if it is finite and strictly inside (0, 1); otherwise the
/// out-of-range error naming `x0`.
fn check_x0(x0: f64) -> Result<f64, TransformError> {
    if x0.is_finite() && x0 > 0.0 && x0 < 1.0 {
        Ok(x0)
    } else {
        Err(TransformError::OutOfRange {
            field: "x0".into(),
            value: x0,
            expected: INTERIOR,
        })
    }
}

/// v vᵀ for v = X̃(x0).
fn outer(v: &[f64]) -> Mat<f64> {
    Mat::from_fn(v.len(), v.len(), |i, j| v[i] * v[j])
}

/// A translational spring at x0: k* δ(x − x0) w, k* = k L³/EI ≥ 0.
/// K += k* X̃(x0) X̃(x0)ᵀ (symmetric, rank one).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PointSpring {
    x0: f64,
    k_star: f64,
}

impl PointSpring {
    /// At x0 (0 < x0 < 1, key `x0`) with the dimensionless stiffness
    /// k* = k L³/EI (finite, ≥ 0; key `k_star`).
    pub fn new(x0: f64, k_star: f64) -> Result<Self, TransformError> {
        let x0 = check_x0(x0)?;
        let k_star = TransformError::check_range("k_star", k_star, 0.0, f64::MAX, NON_NEGATIVE)?;
        Ok(Self { x0, k_star })
    }

    /// x0.
    pub fn x0(&self) -> f64 {
        self.x0
    }

    /// k*.
    pub fn k_star(&self) -> f64 {
        self.k_star
    }
}

impl Term for PointSpring {
    fn name(&self) -> &'static str {
        "point-spring"
    }
    fn describe(&self) -> String {
        format!("point-spring (x0 = {}, k* = {})", self.x0, self.k_star)
    }
    fn blocks(&self, basis: &GittOperators) -> Result<Vec<Block>, TransformError> {
        Ok(vec![Block {
            target: Target::Stiffness,
            coefficient: Coefficient::Constant,
            factor: self.k_star,
            matrix: outer(&basis.values_at(self.x0)),
            symmetry: Symmetry::Symmetric,
        }])
    }

    // k* δ(x − x0) w: the jump w'''(x0⁺) − w'''(x0⁻) = −k* w(x0).
    fn strong_form(&self) -> Option<StrongForm> {
        Some(StrongForm {
            points: vec![PointPart {
                x0: self.x0,
                target: Target::Stiffness,
                coefficient: Coefficient::Constant,
                factor: self.k_star,
                derivative: 0,
            }],
            ..StrongForm::default()
        })
    }
}

/// A point mass at x0, χ = m/((Σ M_k + m) L) ≥ 0.
///
/// Inertia: χ δ(x − x0) ∂²w/∂τ², M += χ X̃(x0) X̃(x0)ᵀ. Weight: it hangs on
/// the part of the pipe between the support end x = 0 and x0, whose
/// tension gains χγ (χγ = m g L²/EI): T = χγ H(x0 − x), the same formula
/// for a standing pipe (γ < 0, x = 0 its base), where the part below the
/// mass is compressed. −(T w')' = −χγ H(x0 − x) w'' + χγ δ(x − x0) w',
/// whose energy-form block is K += χγ ∫₀^{x0} X̃_i' X̃_j' dx
/// ([`GittOperators::slope_product_to`]), γ taken at each Γ_l.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PointMass {
    x0: f64,
    chi: f64,
}

impl PointMass {
    /// At x0 (0 < x0 < 1, key `x0`) with the mass ratio χ (finite, ≥ 0;
    /// key `chi`).
    pub fn new(x0: f64, chi: f64) -> Result<Self, TransformError> {
        let x0 = check_x0(x0)?;
        let chi = TransformError::check_range("chi", chi, 0.0, f64::MAX, NON_NEGATIVE)?;
        Ok(Self { x0, chi })
    }

    /// x0.
    pub fn x0(&self) -> f64 {
        self.x0
    }

    /// χ.
    pub fn chi(&self) -> f64 {
        self.chi
    }
}

impl Term for PointMass {
    fn name(&self) -> &'static str {
        "point-mass"
    }
    fn describe(&self) -> String {
        format!("point-mass (x0 = {}, chi = {})", self.x0, self.chi)
    }
    fn blocks(&self, basis: &GittOperators) -> Result<Vec<Block>, TransformError> {
        Ok(vec![
            Block {
                target: Target::Mass,
                coefficient: Coefficient::Constant,
                factor: self.chi,
                matrix: outer(&basis.values_at(self.x0)),
                symmetry: Symmetry::Symmetric,
            },
            Block {
                target: Target::Stiffness,
                coefficient: Coefficient::Gravity,
                factor: self.chi,
                matrix: basis.slope_product_to(self.x0),
                symmetry: Symmetry::Symmetric,
            },
        ])
    }

    // −χγ H(x0 − x) w'' inside (the tension above the mass), and at x0 the
    // mass's inertia χ ∂²w/∂τ² and the step of the tension, +χγ w'(x0)
    // (T' = −χγ δ(x − x0) in −T' w').
    fn strong_form(&self) -> Option<StrongForm> {
        let x0 = self.x0;
        let point = |target, coefficient, derivative| PointPart {
            x0,
            target,
            coefficient,
            factor: self.chi,
            derivative,
        };
        Some(StrongForm {
            interior: vec![StrongPart {
                target: Target::Stiffness,
                coefficient: Coefficient::Gravity,
                factor: -self.chi,
                derivative: 2,
                profile: Profile::new(move |x| if x < x0 { 1.0 } else { 0.0 }),
            }],
            ends: Vec::new(),
            points: vec![
                point(Target::Mass, Coefficient::Constant, 0),
                point(Target::Stiffness, Coefficient::Gravity, 1),
            ],
        })
    }
}

/// A rigid point support at x0: w(x0) = 0 at all times, its reaction
/// whatever keeps it there. It adds no block: GITT keeps it as the
/// constraint Σ_j X̃_j(x0) w̄_j = 0 on the coordinates
/// ([`crate::TruncatedModel::coordinates`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PointSupport {
    x0: f64,
}

impl PointSupport {
    /// At x0 (0 < x0 < 1, key `x0`).
    pub fn new(x0: f64) -> Result<Self, TransformError> {
        check_x0(x0).map(|x0| Self { x0 })
    }

    /// x0.
    pub fn x0(&self) -> f64 {
        self.x0
    }
}

impl Term for PointSupport {
    fn name(&self) -> &'static str {
        "point-support"
    }
    fn describe(&self) -> String {
        format!("point-support (x0 = {})", self.x0)
    }
    fn blocks(&self, _basis: &GittOperators) -> Result<Vec<Block>, TransformError> {
        Ok(Vec::new())
    }
    // Nothing in the equation; the support is its constraint.
    fn strong_form(&self) -> Option<StrongForm> {
        Some(StrongForm::default())
    }
    fn constraints(&self) -> Vec<PointConstraint> {
        vec![PointConstraint { x0: self.x0 }]
    }
}

// ------------------------------------------------------------- registry

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct SpringParams {
    x0: f64,
    stiffness: Option<f64>,
    k_star: Option<f64>,
}

fn build_spring(params: &Params, ctx: &TermContext) -> Result<Box<dyn Term>, TransformError> {
    const NAME: &str = "point-spring";
    let p: SpringParams = parse_params(NAME, params)?;
    check_x0(p.x0)?;
    if let Some(k) = p.stiffness {
        TransformError::check_range("stiffness", k, 0.0, f64::MAX, "a finite number >= 0 (N/m)")?;
    }
    let k_star = one_of(
        NAME,
        ("stiffness", p.stiffness),
        ("k_star", p.k_star),
        "EI and length",
        ctx,
        |k, c| Some(k * c.length?.powi(3) / c.ei?),
    )?;
    Ok(Box::new(PointSpring::new(p.x0, k_star)?))
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct MassParams {
    x0: f64,
    mass: Option<f64>,
    chi: Option<f64>,
}

fn build_mass(params: &Params, ctx: &TermContext) -> Result<Box<dyn Term>, TransformError> {
    const NAME: &str = "point-mass";
    let p: MassParams = parse_params(NAME, params)?;
    check_x0(p.x0)?;
    if let Some(m) = p.mass {
        TransformError::check_range("mass", m, 0.0, f64::MAX, "a finite number >= 0 (kg)")?;
    }
    let chi = one_of(
        NAME,
        ("mass", p.mass),
        ("chi", p.chi),
        "length and masses per length",
        ctx,
        |m, c| Some(m / (c.total_mass_per_length? * c.length?)),
    )?;
    Ok(Box::new(PointMass::new(p.x0, chi)?))
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct SupportParams {
    x0: f64,
}

inventory::submit! {
    TermEntry {
        name: "point-spring",
        summary: "translational spring k delta(x - x0) w at an interior point: x0 and one of stiffness (N/m) or k_star = kL^3/EI",
        params: &[
            ("x0", "position x/L of the spring, in (0, 1) (open)"),
            ("stiffness", "spring stiffness k in N/m, >= 0 (needs pipe.ei, pipe.length)"),
            ("k_star", "dimensionless stiffness k* = kL^3/EI, >= 0 (alternative to stiffness)"),
        ],
        alternatives: &[Alternatives {
            forms: &[&["stiffness"], &["k_star"]],
            required: true,
        }],
        build: build_spring,
    }
}

inventory::submit! {
    TermEntry {
        name: "point-mass",
        summary: "point mass at an interior point, in M and in the tension of the part it hangs on: x0 and one of mass (kg) or chi",
        params: &[
            ("x0", "position x/L of the mass, in (0, 1) (open)"),
            ("mass", "point mass m in kg, >= 0 (needs the pipe and fluid data)"),
            ("chi", "mass ratio chi = m/((sum M_k + m) L), >= 0 (alternative to mass)"),
        ],
        alternatives: &[Alternatives {
            forms: &[&["mass"], &["chi"]],
            required: true,
        }],
        build: build_mass,
    }
}

inventory::submit! {
    TermEntry {
        name: "point-support",
        summary: "rigid support w(x0) = 0 at an interior point (a constraint on the GITT coordinates)",
        params: &[("x0", "position x/L of the support, in (0, 1) (open)")],
        alternatives: &[],
        build: |params, _| {
            let p: SupportParams = parse_params("point-support", params)?;
            Ok(Box::new(PointSupport::new(p.x0)?))
        },
    }
}
