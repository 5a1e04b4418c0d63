//! Built-in extra terms (docs/model.md §13): elastic foundation, axial
//! tension, internal and external damping, tip mass (the point terms are in
//! `point_terms.rs`). Each is registered under its case-file name.

use crate::GittOperators;
use crate::error::TransformError;
use crate::strong::{End, EndPart, EndRelation, Profile, StrongForm, StrongPart};
use crate::structure::Symmetry;
use crate::term::{Block, Coefficient, Target, Term, TermContext, TermEntry, parse_params};
use faer::Mat;
use pipedyn_params::RangeError;
use pipedyn_params::{Alternatives, Params};
use serde::Deserialize;

const NON_NEGATIVE: &str = "a finite number >= 0";
const FINITE: &str = "a finite number (either sign)";

/// Winkler elastic foundation k* w, k* = kL⁴/EI ≥ 0: K += k* I.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ElasticFoundation {
    k_star: f64,
}

impl ElasticFoundation {
    /// From the dimensionless modulus k* = kL⁴/EI (finite, ≥ 0; key `k_star`).
    pub fn new(k_star: f64) -> Result<Self, TransformError> {
        TransformError::check_range("k_star", k_star, 0.0, f64::MAX, NON_NEGATIVE)
            .map(|k_star| Self { k_star })
    }

    /// k*.
    pub fn k_star(&self) -> f64 {
        self.k_star
    }
}

impl Term for ElasticFoundation {
    fn name(&self) -> &'static str {
        "elastic-foundation"
    }
    fn describe(&self) -> String {
        format!("elastic-foundation (k* = {})", self.k_star)
    }
    fn blocks(&self, basis: &GittOperators) -> Result<Vec<Block>, TransformError> {
        let n = basis.order();
        Ok(vec![Block {
            target: Target::Stiffness,
            coefficient: Coefficient::Constant,
            factor: self.k_star,
            matrix: Mat::identity(n, n),
            symmetry: Symmetry::Symmetric,
        }])
    }

    // k* w: pointwise as it is.
    fn strong_form(&self) -> Option<StrongForm> {
        Some(StrongForm::interior(vec![StrongPart {
            target: Target::Stiffness,
            coefficient: Coefficient::Constant,
            factor: self.k_star,
            derivative: 0,
            profile: Profile::uniform(),
        }]))
    }
}

/// Uniform axial tension −T* w'', T* = TL²/EI of either sign (T* < 0 is
/// compression): K += T* D with D_ij = ∫ X̃_i' X̃_j' (the energy form; it
/// equals −A when the modes vanish at both ends, and stays symmetric at a
/// free end, where the tension is a dead load).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AxialTension {
    t_star: f64,
}

impl AxialTension {
    /// From the dimensionless tension T* = TL²/EI (finite; key `t_star`).
    pub fn new(t_star: f64) -> Result<Self, TransformError> {
        TransformError::check_range("t_star", t_star, f64::MIN, f64::MAX, FINITE)
            .map(|t_star| Self { t_star })
    }

    /// T*.
    pub fn t_star(&self) -> f64 {
        self.t_star
    }
}

impl Term for AxialTension {
    fn name(&self) -> &'static str {
        "axial-tension"
    }
    fn describe(&self) -> String {
        format!("axial-tension (T* = {})", self.t_star)
    }
    fn blocks(&self, basis: &GittOperators) -> Result<Vec<Block>, TransformError> {
        Ok(vec![Block {
            target: Target::Stiffness,
            coefficient: Coefficient::Constant,
            factor: self.t_star,
            matrix: basis.slope_product(),
            symmetry: Symmetry::Symmetric,
        }])
    }

    // −T* w'' inside; at an end whose shear relation is free the energy
    // block's boundary term [X̃_i T* X̃_j'] is the relation X''' − T* X' = 0.
    fn strong_form(&self) -> Option<StrongForm> {
        let shear = |end| EndPart {
            end,
            relation: EndRelation::Shear,
            target: Target::Stiffness,
            coefficient: Coefficient::Constant,
            factor: -self.t_star,
            derivative: 1,
        };
        Some(StrongForm {
            interior: vec![StrongPart {
                target: Target::Stiffness,
                coefficient: Coefficient::Constant,
                factor: -self.t_star,
                derivative: 2,
                profile: Profile::uniform(),
            }],
            ends: vec![shear(End::Top), shear(End::Bottom)],
            points: Vec::new(),
        })
    }
}

/// Kelvin–Voigt internal damping α* ∂w''''/∂τ of the beam (docs/model.md
/// §13): the bending moment is w'' + α* ∂w''/∂τ.
///
/// By default only the beam is damped (Païdoussis's form): C += α* E with
/// E_ij = ∫ X̃_i'' X̃_j'' ([`GittOperators::curvature_product`]), so the
/// end springs stay elastic. With `damp_springs` the block is
/// C += α* diag(μ⁴) = α* ∫ X̃_i X̃_j'''', which also damps the end springs
/// (the boundary terms of the integration by parts are their energy). The
/// two coincide at pinned, clamped, free and guided ends.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct InternalDamping {
    alpha_star: f64,
    damp_springs: bool,
}

impl InternalDamping {
    /// From α* (finite, ≥ 0; key `alpha_star`), damping the beam only.
    pub fn new(alpha_star: f64) -> Result<Self, TransformError> {
        TransformError::check_range("alpha_star", alpha_star, 0.0, f64::MAX, NON_NEGATIVE).map(
            |alpha_star| Self {
                alpha_star,
                damp_springs: false,
            },
        )
    }

    /// The same α*, damping the end springs too (`true`: C += α* diag(μ⁴),
    /// key `damp_springs`) or the beam only (`false`, the default).
    pub fn with_damp_springs(self, damp_springs: bool) -> Self {
        Self {
            damp_springs,
            ..self
        }
    }

    /// α*.
    pub fn alpha_star(&self) -> f64 {
        self.alpha_star
    }

    /// Whether the end springs are damped too.
    pub fn damp_springs(&self) -> bool {
        self.damp_springs
    }
}

impl Term for InternalDamping {
    fn name(&self) -> &'static str {
        "internal-damping"
    }
    fn describe(&self) -> String {
        if self.damp_springs {
            format!(
                "internal-damping (alpha* = {}, end springs damped)",
                self.alpha_star
            )
        } else {
            format!("internal-damping (alpha* = {})", self.alpha_star)
        }
    }
    fn blocks(&self, basis: &GittOperators) -> Result<Vec<Block>, TransformError> {
        let n = basis.order();
        let matrix = if self.damp_springs {
            let mu4 = basis.mu4();
            Mat::from_fn(n, n, |i, j| if i == j { mu4[i] } else { 0.0 })
        } else {
            basis.curvature_product()
        };
        Ok(vec![Block {
            target: Target::Damping,
            coefficient: Coefficient::Constant,
            factor: self.alpha_star,
            matrix,
            symmetry: Symmetry::Symmetric,
        }])
    }

    // Inside, α* ∂⁵w/∂x⁴∂τ either way. Beam only, the moment in the end
    // relations is that of the damped beam, X'' + α* ∂X''/∂τ + … = 0 (the
    // boundary terms of ∫ X̃_i X̃_j'''' that E leaves out); with the springs
    // damped, the block α* μ⁴ δ_ij is ∫ X̃_i α* X̃_j'''' with the basis's own
    // end relations.
    fn strong_form(&self) -> Option<StrongForm> {
        let interior = vec![StrongPart {
            target: Target::Damping,
            coefficient: Coefficient::Constant,
            factor: self.alpha_star,
            derivative: 4,
            profile: Profile::uniform(),
        }];
        if self.damp_springs {
            return Some(StrongForm::interior(interior));
        }
        // The beam's own moment and shear carry the Kelvin–Voigt part:
        // X'' + α* ∂X''/∂τ and X''' + α* ∂X'''/∂τ in the end relations (an
        // end spring's force does not).
        let part = |end, relation, derivative| EndPart {
            end,
            relation,
            target: Target::Damping,
            coefficient: Coefficient::Constant,
            factor: self.alpha_star,
            derivative,
        };
        Some(StrongForm {
            interior,
            ends: vec![
                part(End::Top, EndRelation::Moment, 2),
                part(End::Bottom, EndRelation::Moment, 2),
                part(End::Top, EndRelation::Shear, 3),
                part(End::Bottom, EndRelation::Shear, 3),
            ],
            points: Vec::new(),
        })
    }
}

/// Viscous external damping σ* ∂w/∂τ: C += σ* I.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ExternalDamping {
    sigma_star: f64,
}

impl ExternalDamping {
    /// From σ* (finite, ≥ 0; key `sigma_star`).
    pub fn new(sigma_star: f64) -> Result<Self, TransformError> {
        TransformError::check_range("sigma_star", sigma_star, 0.0, f64::MAX, NON_NEGATIVE)
            .map(|sigma_star| Self { sigma_star })
    }

    /// σ*.
    pub fn sigma_star(&self) -> f64 {
        self.sigma_star
    }
}

impl Term for ExternalDamping {
    fn name(&self) -> &'static str {
        "external-damping"
    }
    fn describe(&self) -> String {
        format!("external-damping (sigma* = {})", self.sigma_star)
    }
    fn blocks(&self, basis: &GittOperators) -> Result<Vec<Block>, TransformError> {
        let n = basis.order();
        Ok(vec![Block {
            target: Target::Damping,
            coefficient: Coefficient::Constant,
            factor: self.sigma_star,
            matrix: Mat::identity(n, n),
            symmetry: Symmetry::Symmetric,
        }])
    }

    // σ* ∂w/∂τ.
    fn strong_form(&self) -> Option<StrongForm> {
        Some(StrongForm::interior(vec![StrongPart {
            target: Target::Damping,
            coefficient: Coefficient::Constant,
            factor: self.sigma_star,
            derivative: 0,
            profile: Profile::uniform(),
        }]))
    }
}

/// A point mass m_e at the bottom end x = 1, χ = m_e/((Σ M_k + m) L) ≥ 0.
///
/// Inertia: M += χ X̃(1) X̃(1)ᵀ. Weight: the tension gains m_e g everywhere,
/// the term −χγ w'' (χγ = m_e g L²/EI), whose energy-form block is
/// K += χγ D, D_ij = ∫ X̃_i' X̃_j' (γ taken at each Γ_l).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TipMass {
    chi: f64,
}

/// Smallest |X̃_i(1)| over the modes for which the bottom end counts as moving.
const MOVING_END: f64 = 1e-8;

impl TipMass {
    /// From the mass ratio χ (finite, ≥ 0; key `chi`).
    pub fn new(chi: f64) -> Result<Self, TransformError> {
        TransformError::check_range("chi", chi, 0.0, f64::MAX, NON_NEGATIVE).map(|chi| Self { chi })
    }

    /// χ.
    pub fn chi(&self) -> f64 {
        self.chi
    }
}

impl Term for TipMass {
    fn name(&self) -> &'static str {
        "tip-mass"
    }
    fn describe(&self) -> String {
        format!("tip-mass (chi = {})", self.chi)
    }
    fn blocks(&self, basis: &GittOperators) -> Result<Vec<Block>, TransformError> {
        let n = basis.order();
        let end = basis.values_at(1.0);
        if end.iter().all(|v| v.abs() < MOVING_END) {
            return Err(TransformError::InvalidBlock {
                term: self.name().into(),
                message: "the bottom end (x = 1) does not move in any mode; a tip mass needs a \
                          free bottom end (e.g. boundary.bottom.model = \"free\")"
                    .into(),
            });
        }
        Ok(vec![
            Block {
                target: Target::Mass,
                coefficient: Coefficient::Constant,
                factor: self.chi,
                matrix: Mat::from_fn(n, n, |i, j| end[i] * end[j]),
                symmetry: Symmetry::Symmetric,
            },
            Block {
                target: Target::Stiffness,
                coefficient: Coefficient::Gravity,
                factor: self.chi,
                matrix: basis.slope_product(),
                symmetry: Symmetry::Symmetric,
            },
        ])
    }

    // Inside, the tension of the mass's weight, −χγ w''; at the bottom,
    // X''' − χ ∂²X/∂τ² − χγ X' = 0 (its inertia and that tension at the
    // end), what the blocks' boundary terms stand for. A bottom end that
    // holds X absorbs both end parts.
    fn strong_form(&self) -> Option<StrongForm> {
        let shear = |target, coefficient, derivative| EndPart {
            end: End::Bottom,
            relation: EndRelation::Shear,
            target,
            coefficient,
            factor: -self.chi,
            derivative,
        };
        Some(StrongForm {
            interior: vec![StrongPart {
                target: Target::Stiffness,
                coefficient: Coefficient::Gravity,
                factor: -self.chi,
                derivative: 2,
                profile: Profile::uniform(),
            }],
            ends: vec![
                shear(Target::Mass, Coefficient::Constant, 0),
                shear(Target::Stiffness, Coefficient::Gravity, 1),
            ],
            points: Vec::new(),
        })
    }
}

// ------------------------------------------------------------- registry

/// Exactly one of an SI key and a dimensionless key, converted by `to_star`.
pub(crate) fn one_of(
    model: &str,
    si: (&str, Option<f64>),
    star: (&str, Option<f64>),
    needs: &str,
    ctx: &TermContext,
    to_star: impl Fn(f64, &TermContext) -> Option<f64>,
) -> Result<f64, TransformError> {
    match (si.1, star.1) {
        (None, Some(s)) => Ok(s),
        (Some(v), None) => {
            if !v.is_finite() {
                return Err(TransformError::OutOfRange {
                    field: si.0.into(),
                    value: v,
                    expected: "a finite number",
                });
            }
            to_star(v, ctx).ok_or_else(|| TransformError::InvalidParameters {
                model: model.into(),
                key: None,
                message: format!("`{}` needs the pipe's {needs}", si.0),
            })
        }
        _ => Err(TransformError::InvalidParameters {
            model: model.into(),
            key: None,
            message: format!("give exactly one of `{}` or `{}`", si.0, star.0),
        }),
    }
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct FoundationParams {
    k: Option<f64>,
    k_star: Option<f64>,
}

fn build_foundation(params: &Params, ctx: &TermContext) -> Result<Box<dyn Term>, TransformError> {
    const NAME: &str = "elastic-foundation";
    let p: FoundationParams = parse_params(NAME, params)?;
    if let Some(k) = p.k {
        TransformError::check_range("k", k, 0.0, f64::MAX, "a finite number >= 0 (N/m^2)")?;
    }
    let k_star = one_of(
        NAME,
        ("k", p.k),
        ("k_star", p.k_star),
        "EI and length",
        ctx,
        |k, c| Some(k * c.length?.powi(4) / c.ei?),
    )?;
    Ok(Box::new(ElasticFoundation::new(k_star)?))
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct TensionParams {
    tension: Option<f64>,
    t_star: Option<f64>,
}

fn build_tension(params: &Params, ctx: &TermContext) -> Result<Box<dyn Term>, TransformError> {
    const NAME: &str = "axial-tension";
    let p: TensionParams = parse_params(NAME, params)?;
    let t_star = one_of(
        NAME,
        ("tension", p.tension),
        ("t_star", p.t_star),
        "EI and length",
        ctx,
        |t, c| Some(t * c.length?.powi(2) / c.ei?),
    )?;
    Ok(Box::new(AxialTension::new(t_star)?))
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct InternalParams {
    alpha_star: f64,
    #[serde(default)]
    damp_springs: bool,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct ExternalParams {
    sigma_star: f64,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct TipMassParams {
    mass: Option<f64>,
    chi: Option<f64>,
}

fn build_tip_mass(params: &Params, ctx: &TermContext) -> Result<Box<dyn Term>, TransformError> {
    const NAME: &str = "tip-mass";
    let p: TipMassParams = parse_params(NAME, params)?;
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
    Ok(Box::new(TipMass::new(chi)?))
}

inventory::submit! {
    TermEntry {
        name: "elastic-foundation",
        summary: "Winkler foundation k w: one of k (N/m^2) or k_star = kL^4/EI, >= 0",
        params: &[
            ("k", "foundation modulus k in N/m^2, >= 0 (needs pipe.ei, pipe.length)"),
            ("k_star", "dimensionless modulus k* = kL^4/EI, >= 0 (alternative to k)"),
        ],
        alternatives: &[Alternatives {
            forms: &[&["k"], &["k_star"]],
            required: true,
        }],
        build: build_foundation,
    }
}

inventory::submit! {
    TermEntry {
        name: "axial-tension",
        summary: "uniform axial tension -T w'': one of tension (N) or t_star = TL^2/EI, either sign",
        params: &[
            ("tension", "axial tension T in N, finite, < 0 is compression (needs pipe.ei, pipe.length)"),
            ("t_star", "dimensionless tension T* = TL^2/EI, finite, either sign (alternative to tension)"),
        ],
        alternatives: &[Alternatives {
            forms: &[&["tension"], &["t_star"]],
            required: true,
        }],
        build: build_tension,
    }
}

inventory::submit! {
    TermEntry {
        name: "internal-damping",
        summary: "Kelvin-Voigt damping alpha* dw''''/dtau of the beam (end springs elastic unless damp_springs)",
        params: &[
            ("alpha_star", "dimensionless Kelvin-Voigt coefficient alpha*, >= 0"),
            ("damp_springs", "boolean, default false: true damps the end springs too (C += alpha* diag(mu^4))"),
        ],
        alternatives: &[],
        build: |params, _| {
            let p: InternalParams = parse_params("internal-damping", params)?;
            Ok(Box::new(
                InternalDamping::new(p.alpha_star)?.with_damp_springs(p.damp_springs),
            ))
        },
    }
}

inventory::submit! {
    TermEntry {
        name: "external-damping",
        summary: "viscous damping sigma* dw/dtau: sigma_star >= 0",
        params: &[("sigma_star", "dimensionless viscous coefficient sigma*, >= 0")],
        alternatives: &[],
        build: |params, _| {
            let p: ExternalParams = parse_params("external-damping", params)?;
            Ok(Box::new(ExternalDamping::new(p.sigma_star)?))
        },
    }
}

inventory::submit! {
    TermEntry {
        name: "tip-mass",
        summary: "point mass at the free bottom end, in M and in the gravity tension: one of mass (kg) or chi",
        params: &[
            ("mass", "tip mass m_e in kg, >= 0 (needs the pipe and fluid data)"),
            ("chi", "mass ratio chi = m_e/((sum M_k + m) L), >= 0 (alternative to mass)"),
        ],
        alternatives: &[Alternatives {
            forms: &[&["mass"], &["chi"]],
            required: true,
        }],
        build: build_tip_mass,
    }
}
