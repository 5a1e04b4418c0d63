//! The validated two-phase flow state and its dimensionless groups.

use std::f64::consts::TAU;

use crate::error::{finite, non_negative};
use crate::operating::{
    OperatingPoint, area, derived, groups, groups_at_mixture_velocity, solve_mixture_velocity,
};
use crate::{FlowError, Fluid, Pipe};

/// Checks a dimensionless liquid velocity Γ_l: finite and >= 0 (field `gamma_l`).
///
/// [`TwoPhaseState::loading`] is a pure formula and does not call this; callers
/// that take Γ_l from users should.
pub fn validate_gamma_l(gamma_l: f64) -> Result<f64, FlowError> {
    non_negative("gamma_l", gamma_l)
}

/// The flow coefficients of the dimensionless equation of motion at one Γ_l
/// (docs/model.md §2 and §6):
///
/// ```text
/// w'''' + velocity_sq_sum w'' + 2 coriolis_sum ∂²w/∂x∂τ + ∂²w/∂τ² + gravity [(x − 1) w'' + w'] = 0
/// ```
///
/// so that after the integral transform C = 2 `coriolis_sum` G and
/// K = diag(μ⁴) + `velocity_sq_sum` A + `gravity` (B + G).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FlowLoading {
    /// Σ_k Γ_k² = Γ_l² + Γ_g², the centrifugal coefficient of w''.
    pub velocity_sq_sum: f64,
    /// Σ_k Γ_k sqrt(β_k) = Γ_l sqrt(β_l) + Γ_g sqrt(β_g) (note the square root);
    /// the damping matrix is 2 × this × G.
    pub coriolis_sum: f64,
    /// The gravity parameter γ.
    pub gravity: f64,
}

impl FlowLoading {
    /// All coefficients NaN: the loading of a Γ_l without an operating point.
    pub const NAN: FlowLoading = FlowLoading {
        velocity_sq_sum: f64::NAN,
        coriolis_sum: f64::NAN,
        gravity: f64::NAN,
    };
}

/// The parts of a state that only exist when it was built from a pipe and a fluid.
#[derive(Clone, Debug)]
struct Dimensional {
    pipe: Pipe,
    fluid: Fluid,
    /// Flow area A, m².
    area: f64,
    /// M_l, kg/m (NaN for a velocity-dependent state).
    liquid_mass: f64,
    /// M_g, kg/m.
    gas_mass: f64,
    /// Γ_l / U_l = L sqrt(M_l / EI), s/m.
    gamma_l_per_u_l: f64,
    /// t / τ = L² sqrt((M_l + M_g + m) / EI), s.
    time_scale: f64,
}

/// A validated gas–liquid flow state: the dimensionless groups of the
/// equation of motion (docs/model.md §2, §4), all computed once by the constructor.
///
/// Two constructors:
///
/// - [`TwoPhaseState::new`] from a [`Pipe`] and a [`Fluid`] in SI units. All
///   derived quantities are finite, and the dimensional conversions
///   ([`gamma_l_from_velocity`](Self::gamma_l_from_velocity),
///   [`omega_to_hz`](Self::omega_to_hz), ...) are available.
/// - [`TwoPhaseState::dimensionless`] from β_l, β_g, γ and Γ_g/Γ_l directly,
///   for classical limits (single-phase, no gravity) and tests. Such a state has
///   no pipe: [`pipe`](Self::pipe), [`eps_g`](Self::eps_g) and the masses are
///   `None`, and the conversions return [`FlowError::NoPipe`].
///
/// Γ_l, the dimensionless liquid velocity, is the independent variable of every
/// result and is not part of the state; pass it to [`loading`](Self::loading).
#[derive(Clone, Debug)]
pub struct TwoPhaseState {
    dimensional: Option<Dimensional>,
    slip_ratio: f64,
    void_fraction: f64,
    beta_l: f64,
    beta_g: f64,
    gamma: f64,
    gas_velocity_ratio: f64,
    /// The slip model's name when it is velocity-dependent (and ε_g > 0):
    /// then the groups above are NaN and are computed at each Γ_l.
    velocity_dependent: Option<String>,
}

/// `Ok(result)` if the converted value is finite, else an error naming the input.
fn converted(field: &str, input: f64, result: f64) -> Result<f64, FlowError> {
    if result.is_finite() {
        Ok(result)
    } else {
        Err(FlowError::out_of_range(
            field,
            input,
            "must be small enough that the converted value is finite",
        ))
    }
}

impl TwoPhaseState {
    /// Validates `pipe` and `fluid` and computes the flow state (docs/model.md §4):
    ///
    /// - slip ratio K from the fluid's slip model (K = 1 for ε_g = 0 without
    ///   asking the model);
    /// - void fraction α = ε_g / (ε_g + K (1 − ε_g));
    /// - M_l = ρ_l A (1 − α), M_g = ρ_g A α with A = π D² / 4;
    /// - β_k = M_k / (M_l + M_g + m), γ = g L³ (M_l + M_g + m) / EI;
    /// - Γ_g / Γ_l = K sqrt(M_g / M_l).
    ///
    /// # Errors
    ///
    /// [`FlowError::OutOfRange`] naming the first invalid input by its
    /// case-file key (see [`Pipe::validate`], [`Fluid::validate`]), `slip ratio`
    /// if the model's K is not finite and > 0 (or so small that no liquid is
    /// left), or a derived quantity that overflows or underflows for extreme
    /// inputs (its message names the inputs it comes from). Errors of the slip
    /// model itself are passed through.
    pub fn new(pipe: Pipe, fluid: Fluid) -> Result<Self, FlowError> {
        pipe.validate()?;
        fluid.validate()?;

        let area = area(&pipe)?;
        let eps_g = fluid.eps_g;
        if eps_g > 0.0 && !fluid.slip.is_constant() {
            let model = fluid.slip.name().to_owned();
            return Ok(Self {
                slip_ratio: f64::NAN,
                void_fraction: f64::NAN,
                beta_l: f64::NAN,
                beta_g: f64::NAN,
                gamma: f64::NAN,
                gas_velocity_ratio: f64::NAN,
                velocity_dependent: Some(model),
                dimensional: Some(Dimensional {
                    pipe,
                    fluid,
                    area,
                    liquid_mass: f64::NAN,
                    gas_mass: f64::NAN,
                    gamma_l_per_u_l: f64::NAN,
                    time_scale: f64::NAN,
                }),
            });
        }
        let slip_ratio = if eps_g == 0.0 {
            1.0
        } else {
            fluid
                .slip
                .slip_ratio(eps_g, fluid.rho_gas, fluid.rho_liquid)?
        };
        let g = groups(&pipe, &fluid, area, slip_ratio)?;

        Ok(Self {
            slip_ratio: g.slip_ratio,
            void_fraction: g.void_fraction,
            beta_l: g.beta_l,
            beta_g: g.beta_g,
            gamma: g.gamma,
            gas_velocity_ratio: g.gas_velocity_ratio,
            velocity_dependent: None,
            dimensional: Some(Dimensional {
                pipe,
                fluid,
                area,
                liquid_mass: g.liquid_mass,
                gas_mass: g.gas_mass,
                gamma_l_per_u_l: g.gamma_l_per_u_l,
                time_scale: g.time_scale,
            }),
        })
    }

    /// A state given by its dimensionless groups directly, without a pipe:
    /// for the classical limits (single-phase: `beta_g = 0`,
    /// `gas_velocity_ratio = 0`; no gravity: `gamma = 0`) and tests.
    ///
    /// `gas_velocity_ratio` is Γ_g / Γ_l, so that Γ_g = `gas_velocity_ratio` × Γ_l.
    ///
    /// Valid inputs: `beta_l` and `beta_g` in [0, 1] with `beta_l + beta_g <= 1`
    /// (= 1 is a massless pipe), `gamma` finite (either sign: γ < 0 is a
    /// standing pipe, its weight in compression) and `gas_velocity_ratio`
    /// finite and >= 0.
    /// Two consistency rules of the physical model also apply: a gas phase needs
    /// liquid (`beta_g > 0` requires `beta_l > 0`), and a phase without mass has
    /// Γ_g = 0 (`beta_g = 0` requires `gas_velocity_ratio = 0`).
    ///
    /// The slip ratio is the one the groups imply,
    /// K = (Γ_g/Γ_l) sqrt(β_l / β_g), or 1 without gas. The void fraction needs
    /// the density ratio, which the groups do not carry: it is 0 without gas and
    /// NaN otherwise.
    ///
    /// # Errors
    ///
    /// [`FlowError::OutOfRange`] naming the argument (`beta_l`, `beta_g`,
    /// `beta_l + beta_g`, `gamma`, `gas_velocity_ratio`).
    pub fn dimensionless(
        beta_l: f64,
        beta_g: f64,
        gamma: f64,
        gas_velocity_ratio: f64,
    ) -> Result<Self, FlowError> {
        const FRACTION: &str = "must be a finite number in [0, 1]";
        let in_unit = |value: f64| (0.0..=1.0).contains(&value);
        derived("beta_l", beta_l, in_unit, FRACTION)?;
        derived("beta_g", beta_g, in_unit, FRACTION)?;
        derived(
            "beta_l + beta_g",
            beta_l + beta_g,
            |sum| sum <= 1.0,
            "must be <= 1 (the pipe's share m / (M_l + M_g + m) cannot be negative)",
        )?;
        derived(
            "gamma",
            gamma,
            crate::operating::within_gamma_limit,
            "must be a finite number with |gamma| <= 1e300 (beyond it the system matrices \
             overflow)",
        )?;
        non_negative("gas_velocity_ratio", gas_velocity_ratio)?;

        let (slip_ratio, void_fraction) = if beta_g == 0.0 {
            derived(
                "gas_velocity_ratio",
                gas_velocity_ratio,
                |ratio| ratio == 0.0,
                "must be 0 when beta_g = 0 (a phase without mass has Gamma_g = 0)",
            )?;
            (1.0, 0.0)
        } else {
            derived(
                "beta_l",
                beta_l,
                |beta| beta > 0.0,
                "must be > 0 when beta_g > 0 (the two-phase model always has liquid)",
            )?;
            let slip = derived(
                "gas_velocity_ratio",
                gas_velocity_ratio,
                |ratio| (ratio * (beta_l / beta_g).sqrt()).is_finite(),
                "must be small enough that the implied slip ratio \
                 (Gamma_g/Gamma_l) sqrt(beta_l / beta_g) is finite",
            )? * (beta_l / beta_g).sqrt();
            (slip, f64::NAN)
        };

        Ok(Self {
            velocity_dependent: None,
            dimensional: None,
            slip_ratio,
            void_fraction,
            beta_l,
            beta_g,
            gamma,
            gas_velocity_ratio,
        })
    }

    /// `true` when the groups (K, α, β_k, γ, Γ_g/Γ_l, the time scale) are the
    /// same at every Γ_l: the slip model is constant
    /// ([`SlipModel::is_constant`](crate::SlipModel::is_constant)), or
    /// ε_g = 0, or the state is [`dimensionless`](Self::dimensionless).
    /// `false` for a velocity-dependent model: then the Γ_l-free accessors
    /// ([`slip_ratio`](Self::slip_ratio), [`gamma`](Self::gamma), ...) are
    /// NaN, [`time_scale`](Self::time_scale) and the ω conversions fail, and
    /// [`operating_point`](Self::operating_point) gives the groups at a Γ_l.
    pub fn is_constant(&self) -> bool {
        self.velocity_dependent.is_none()
    }

    /// The state at Γ_l = `gamma_l` (finite, >= 0): the operating point's
    /// velocities in m/s and its groups. For a constant state the groups are
    /// the fixed ones and U_l = Γ_l / (L sqrt(M_l / EI)); for a
    /// velocity-dependent one the mixture velocity j solves
    /// Γ_l = c (1 − ε_g) j / sqrt(1 − α(j)) (see docs/model.md §14 and the
    /// `operating` module).
    ///
    /// # Errors
    ///
    /// [`FlowError::NoPipe`] for a dimensionless state; `OutOfRange` for
    /// `gamma_l`, for a Γ_l without (or with more than one) operating point,
    /// and the slip model's own errors at the operating point.
    pub fn operating_point(&self, gamma_l: f64) -> Result<OperatingPoint, FlowError> {
        let dims = self.dims()?;
        validate_gamma_l(gamma_l)?;
        let eps_g = dims.fluid.eps_g;
        if self.is_constant() {
            let g = self.constant_groups(dims);
            return Ok(OperatingPoint::from_groups(&g, gamma_l, eps_g));
        }
        let at = |j: f64| groups_at_mixture_velocity(&dims.pipe, &dims.fluid, dims.area, j);
        if gamma_l == 0.0 {
            return Ok(OperatingPoint::from_groups(&at(0.0)?, 0.0, eps_g));
        }
        let c = dims.pipe.length * (dims.fluid.rho_liquid * dims.area / dims.pipe.ei).sqrt();
        let j_hi = converted("gamma_l", gamma_l, gamma_l / (c * (1.0 - eps_g)))?;
        let j = solve_mixture_velocity("gamma_l", gamma_l, j_hi, |j| {
            let g = at(j)?;
            Ok((1.0 - eps_g) * j / (1.0 - g.void_fraction) * g.gamma_l_per_u_l - gamma_l)
        })?;
        Ok(OperatingPoint::from_groups(&at(j)?, gamma_l, eps_g))
    }

    /// The operating point of mixture velocity `j` (m/s, finite, >= 0), e.g.
    /// the one that mass flow rates fix ([`FlowSpec::mixture_velocity`](crate::FlowSpec::mixture_velocity)):
    /// U_l = (1 − ε_g) j / (1 − α), Γ_l = U_l L sqrt(M_l / EI).
    ///
    /// # Errors
    ///
    /// As [`operating_point`](Self::operating_point), with `j` for the velocity.
    pub fn operating_point_at_mixture_velocity(&self, j: f64) -> Result<OperatingPoint, FlowError> {
        let dims = self.dims()?;
        non_negative("j", j)?;
        let eps_g = dims.fluid.eps_g;
        let g = if self.is_constant() {
            self.constant_groups(dims)
        } else {
            groups_at_mixture_velocity(&dims.pipe, &dims.fluid, dims.area, j)?
        };
        let u_l = (1.0 - eps_g) * j / (1.0 - g.void_fraction);
        let gamma_l = converted("j", j, u_l * g.gamma_l_per_u_l)?;
        Ok(OperatingPoint::from_groups(&g, gamma_l, eps_g))
    }

    /// The fixed groups of a constant state with a pipe.
    fn constant_groups(&self, dims: &Dimensional) -> crate::operating::Groups {
        crate::operating::Groups {
            slip_ratio: self.slip_ratio,
            void_fraction: self.void_fraction,
            liquid_mass: dims.liquid_mass,
            gas_mass: dims.gas_mass,
            beta_l: self.beta_l,
            beta_g: self.beta_g,
            gamma: self.gamma,
            time_scale: dims.time_scale,
            gamma_l_per_u_l: dims.gamma_l_per_u_l,
            gas_velocity_ratio: self.gas_velocity_ratio,
        }
    }

    /// `Err(VelocityDependent)` naming `what` for a velocity-dependent state.
    fn fixed(&self, what: &'static str) -> Result<(), FlowError> {
        match &self.velocity_dependent {
            None => Ok(()),
            Some(model) => Err(FlowError::VelocityDependent {
                what,
                model: model.clone(),
            }),
        }
    }

    /// The pipe, or `None` for a [`dimensionless`](Self::dimensionless) state.
    pub fn pipe(&self) -> Option<&Pipe> {
        self.dimensional.as_ref().map(|d| &d.pipe)
    }

    /// The fluid, or `None` for a [`dimensionless`](Self::dimensionless) state.
    pub fn fluid(&self) -> Option<&Fluid> {
        self.dimensional.as_ref().map(|d| &d.fluid)
    }

    /// Gas volume fraction ε_g, or `None` for a [`dimensionless`](Self::dimensionless) state.
    pub fn eps_g(&self) -> Option<f64> {
        self.fluid().map(|fluid| fluid.eps_g)
    }

    /// Slip ratio K = U_g / U_l (1 for ε_g = 0 by convention: single-phase
    /// liquid). See [`dimensionless`](Self::dimensionless) for states without a pipe.
    /// NaN for a velocity-dependent state ([`is_constant`](Self::is_constant)).
    pub fn slip_ratio(&self) -> f64 {
        self.slip_ratio
    }

    /// Void fraction α = ε_g / (ε_g + K (1 − ε_g)), in [0, 1); 0 for ε_g = 0.
    ///
    /// NaN for a [`dimensionless`](Self::dimensionless) state with gas, whose
    /// groups do not determine α, and for a velocity-dependent state.
    pub fn void_fraction(&self) -> f64 {
        self.void_fraction
    }

    /// Liquid mass per length M_l = ρ_l A (1 − α), kg/m; `None` for a
    /// [`dimensionless`](Self::dimensionless) or velocity-dependent state.
    pub fn liquid_mass_per_length(&self) -> Option<f64> {
        self.fixed("M_l").ok()?;
        self.dimensional.as_ref().map(|d| d.liquid_mass)
    }

    /// Gas mass per length M_g = ρ_g A α, kg/m; `None` for a
    /// [`dimensionless`](Self::dimensionless) or velocity-dependent state.
    pub fn gas_mass_per_length(&self) -> Option<f64> {
        self.fixed("M_g").ok()?;
        self.dimensional.as_ref().map(|d| d.gas_mass)
    }

    /// Liquid mass ratio β_l = M_l / (M_l + M_g + m).
    /// NaN for a velocity-dependent state (see [`operating_point`](Self::operating_point)).
    pub fn beta_l(&self) -> f64 {
        self.beta_l
    }

    /// Gas mass ratio β_g = M_g / (M_l + M_g + m).
    /// NaN for a velocity-dependent state (see [`operating_point`](Self::operating_point)).
    pub fn beta_g(&self) -> f64 {
        self.beta_g
    }

    /// Gravity parameter γ = g L³ (M_l + M_g + m) / EI.
    /// NaN for a velocity-dependent state (see [`operating_point`](Self::operating_point)).
    pub fn gamma(&self) -> f64 {
        self.gamma
    }

    /// Γ_g / Γ_l = K sqrt(M_g / M_l) = K sqrt(ρ_g α / (ρ_l (1 − α))).
    /// NaN for a velocity-dependent state (see [`operating_point`](Self::operating_point)).
    pub fn gas_velocity_ratio(&self) -> f64 {
        self.gas_velocity_ratio
    }

    /// Dimensionless gas velocity Γ_g = K Γ_l sqrt(M_g / M_l) at the
    /// dimensionless liquid velocity `gamma_l`. A pure formula, like
    /// [`loading`](Self::loading) (and, like it, evaluated at the operating
    /// point for a velocity-dependent state, NaN where there is none).
    pub fn gamma_g(&self, gamma_l: f64) -> f64 {
        if self.is_constant() {
            self.gas_velocity_ratio * gamma_l
        } else {
            self.operating_point(gamma_l)
                .map_or(f64::NAN, |p| p.gas_velocity_ratio * gamma_l)
        }
    }

    /// The coefficients of the dimensionless equation at Γ_l = `gamma_l`
    /// (docs/model.md §2, §6).
    ///
    /// A pure formula: `gamma_l` is not checked (NaN in gives NaN out, no
    /// panic). Validate user input with [`validate_gamma_l`].
    ///
    /// For a velocity-dependent state ([`is_constant`](Self::is_constant)
    /// `false`) every coefficient, γ included, is that of the operating
    /// point of `gamma_l` ([`operating_point`](Self::operating_point)); where
    /// that fails, all three are NaN, which the stability analysis reports
    /// as a non-finite system rather than using.
    pub fn loading(&self, gamma_l: f64) -> FlowLoading {
        if !self.is_constant() {
            return self
                .operating_point(gamma_l)
                .map_or(FlowLoading::NAN, |p| p.loading());
        }
        let gamma_g = self.gamma_g(gamma_l);
        FlowLoading {
            velocity_sq_sum: gamma_l * gamma_l + gamma_g * gamma_g,
            coriolis_sum: gamma_l * self.beta_l.sqrt() + gamma_g * self.beta_g.sqrt(),
            gravity: self.gamma,
        }
    }

    fn dims(&self) -> Result<&Dimensional, FlowError> {
        self.dimensional.as_ref().ok_or(FlowError::NoPipe)
    }

    /// Γ_l = U_l L sqrt(M_l / EI) from the liquid velocity `u_l` in m/s
    /// (finite, >= 0).
    ///
    /// # Errors
    ///
    /// [`FlowError::NoPipe`] for a dimensionless state; `OutOfRange` for `u_l`.
    pub fn gamma_l_from_velocity(&self, u_l: f64) -> Result<f64, FlowError> {
        let dims = self.dims()?;
        non_negative("u_l", u_l)?;
        if self.is_constant() {
            return converted("u_l", u_l, u_l * dims.gamma_l_per_u_l);
        }
        if u_l == 0.0 {
            return Ok(0.0);
        }
        // U_l(j) = (1 − ε_g) j / (1 − α(j)) >= (1 − ε_g) j brackets j.
        let eps_g = dims.fluid.eps_g;
        let at = |j: f64| groups_at_mixture_velocity(&dims.pipe, &dims.fluid, dims.area, j);
        let j_hi = converted("u_l", u_l, u_l / (1.0 - eps_g))?;
        let j = solve_mixture_velocity("u_l", u_l, j_hi, |j| {
            Ok((1.0 - eps_g) * j / (1.0 - at(j)?.void_fraction) - u_l)
        })?;
        converted("u_l", u_l, u_l * at(j)?.gamma_l_per_u_l)
    }

    /// The velocity scale of a constant state: U_l in m/s per unit Γ_l,
    /// 1 / (L sqrt(M_l / EI)) (the inverse of Γ_l = U_l L sqrt(M_l / EI),
    /// docs/model.md §2 "Dimensionless groups"). [`liquid_velocity`](Self::liquid_velocity)
    /// is Γ_l × this, and it is the factor of a secondary U_l axis.
    ///
    /// # Errors
    ///
    /// [`FlowError::NoPipe`] for a dimensionless state. For a
    /// velocity-dependent state U_l is not proportional to Γ_l and this
    /// fails with [`FlowError::VelocityDependent`]; use
    /// [`liquid_velocity`](Self::liquid_velocity) at each Γ_l.
    pub fn liquid_velocity_per_gamma_l(&self) -> Result<f64, FlowError> {
        let dims = self.dims()?;
        self.fixed("the velocity scale")?;
        // Γ_l / U_l is finite and > 0 (checked when the state was built);
        // its inverse can still overflow for extreme inputs.
        converted("gamma_l", 1.0, 1.0 / dims.gamma_l_per_u_l)
    }

    /// Liquid velocity U_l in m/s at Γ_l = `gamma_l` (finite, >= 0): for a
    /// constant state Γ_l × [`liquid_velocity_per_gamma_l`](Self::liquid_velocity_per_gamma_l),
    /// for a velocity-dependent one that of the [`operating_point`](Self::operating_point).
    ///
    /// # Errors
    ///
    /// [`FlowError::NoPipe`] for a dimensionless state; `OutOfRange` for `gamma_l`.
    pub fn liquid_velocity(&self, gamma_l: f64) -> Result<f64, FlowError> {
        self.dims()?;
        validate_gamma_l(gamma_l)?;
        if !self.is_constant() {
            return Ok(self.operating_point(gamma_l)?.liquid_velocity);
        }
        let per_gamma_l = self.liquid_velocity_per_gamma_l()?;
        converted("gamma_l", gamma_l, gamma_l * per_gamma_l)
    }

    /// Gas velocity U_g = K U_l in m/s at Γ_l = `gamma_l` (finite, >= 0).
    ///
    /// # Errors
    ///
    /// [`FlowError::NoPipe`] for a dimensionless state; `OutOfRange` for `gamma_l`.
    pub fn gas_velocity(&self, gamma_l: f64) -> Result<f64, FlowError> {
        if !self.is_constant() {
            return Ok(self.operating_point(gamma_l)?.gas_velocity);
        }
        let u_l = self.liquid_velocity(gamma_l)?;
        converted("gamma_l", gamma_l, self.slip_ratio * u_l)
    }

    /// The time scale t / τ = L² sqrt((M_l + M_g + m) / EI) in seconds: a
    /// dimensionless time τ lasts `time_scale()` seconds.
    ///
    /// # Errors
    ///
    /// [`FlowError::NoPipe`] for a dimensionless state.
    /// For a velocity-dependent state the time scale varies with Γ_l and
    /// this fails with [`FlowError::VelocityDependent`]; use
    /// [`time_scale_at`](Self::time_scale_at).
    pub fn time_scale(&self) -> Result<f64, FlowError> {
        let dims = self.dims()?;
        self.fixed("the time scale")?;
        Ok(dims.time_scale)
    }

    /// `value` (finite; key `field`) converted by `f(value, t)` with the
    /// constant state's time scale t (s per unit τ); the result is checked
    /// finite. The one recipe of every time and frequency conversion.
    fn time_scaled(
        &self,
        field: &str,
        value: f64,
        f: impl FnOnce(f64, f64) -> f64,
    ) -> Result<f64, FlowError> {
        let t = self.time_scale()?;
        finite(field, value)?;
        converted(field, value, f(value, t))
    }

    /// The time scale t / τ in seconds of the operating point at Γ_l =
    /// `gamma_l`: a frequency ω computed at that Γ_l is ω / (2π
    /// `time_scale_at(gamma_l)`) Hz. Equal to [`time_scale`](Self::time_scale)
    /// for a constant state.
    ///
    /// # Errors
    ///
    /// As [`operating_point`](Self::operating_point).
    pub fn time_scale_at(&self, gamma_l: f64) -> Result<f64, FlowError> {
        Ok(self.operating_point(gamma_l)?.time_scale)
    }

    /// A dimensionless frequency ω (finite) computed at Γ_l = `gamma_l`, in
    /// Hz: ω / (2π [`time_scale_at`](Self::time_scale_at)(Γ_l)).
    ///
    /// # Errors
    ///
    /// As [`operating_point`](Self::operating_point); `OutOfRange` for `omega`.
    pub fn omega_to_hz_at(&self, omega: f64, gamma_l: f64) -> Result<f64, FlowError> {
        finite("omega", omega)?;
        let t = self.time_scale_at(gamma_l)?;
        converted("omega", omega, omega / (TAU * t))
    }

    /// A dimensionless frequency ω (finite, any sign) in rad/s: ω / time scale.
    ///
    /// # Errors
    ///
    /// [`FlowError::NoPipe`] for a dimensionless state; `OutOfRange` for `omega`.
    pub fn omega_to_rad_per_s(&self, omega: f64) -> Result<f64, FlowError> {
        self.time_scaled("omega", omega, |w, t| w / t)
    }

    /// A dimensionless frequency ω (finite, any sign) in Hz: ω / (2π time
    /// scale), the same expression, bit for bit, as
    /// [`omega_to_hz_at`](Self::omega_to_hz_at) of a constant state
    /// (docs/model.md §7, §14 "Hz and seconds").
    ///
    /// # Errors
    ///
    /// [`FlowError::NoPipe`] for a dimensionless state; `OutOfRange` for `omega`.
    pub fn omega_to_hz(&self, omega: f64) -> Result<f64, FlowError> {
        self.time_scaled("omega", omega, |w, t| w / (TAU * t))
    }

    /// A dimensionless time τ (finite, any sign) in seconds: τ × time scale
    /// (τ = (t / L²) sqrt(EI / (M_l + M_g + m)), docs/model.md §2).
    ///
    /// # Errors
    ///
    /// [`FlowError::NoPipe`] for a dimensionless state,
    /// [`FlowError::VelocityDependent`] for a velocity-dependent one;
    /// `OutOfRange` for `tau`.
    pub fn tau_to_seconds(&self, tau: f64) -> Result<f64, FlowError> {
        self.time_scaled("tau", tau, |tau, t| tau * t)
    }

    /// The dimensionless frequency of an angular frequency `w` in rad/s
    /// (finite, any sign): w × time scale.
    ///
    /// # Errors
    ///
    /// [`FlowError::NoPipe`] for a dimensionless state; `OutOfRange` for `w`.
    pub fn rad_per_s_to_omega(&self, w: f64) -> Result<f64, FlowError> {
        self.time_scaled("w", w, |w, t| w * t)
    }

    /// The dimensionless frequency of a frequency `hz` in Hz (finite, any
    /// sign): 2π hz × time scale.
    ///
    /// # Errors
    ///
    /// [`FlowError::NoPipe`] for a dimensionless state; `OutOfRange` for `hz`.
    pub fn hz_to_omega(&self, hz: f64) -> Result<f64, FlowError> {
        self.time_scaled("hz", hz, |hz, t| TAU * hz * t)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn single_phase_dimensionless_state() {
        let state = TwoPhaseState::dimensionless(0.3, 0.0, 0.0, 0.0).unwrap();
        assert!(state.pipe().is_none());
        assert!(state.eps_g().is_none());
        assert!(state.liquid_mass_per_length().is_none());
        assert_eq!(state.slip_ratio(), 1.0);
        assert_eq!(state.void_fraction(), 0.0);
        let loading = state.loading(2.0);
        assert_eq!(loading.velocity_sq_sum, 4.0);
        assert!((loading.coriolis_sum - 2.0 * 0.3_f64.sqrt()).abs() < 1e-15);
        assert_eq!(loading.gravity, 0.0);
        assert_eq!(state.time_scale(), Err(FlowError::NoPipe));
        assert_eq!(state.gamma_l_from_velocity(1.0), Err(FlowError::NoPipe));
        assert_eq!(state.omega_to_hz(1.0), Err(FlowError::NoPipe));
    }

    #[test]
    fn two_phase_dimensionless_loading() {
        let state = TwoPhaseState::dimensionless(0.4, 0.01, 10.0, 0.5).unwrap();
        let loading = state.loading(3.0);
        assert_eq!(state.gamma_g(3.0), 1.5);
        assert!((loading.velocity_sq_sum - (9.0 + 2.25)).abs() < 1e-14);
        let coriolis = 3.0 * 0.4_f64.sqrt() + 1.5 * 0.01_f64.sqrt();
        assert!((loading.coriolis_sum - coriolis).abs() < 1e-14);
        assert_eq!(loading.gravity, 10.0);
        assert!((state.slip_ratio() - 0.5 * 40.0_f64.sqrt()).abs() < 1e-14);
        assert!(state.void_fraction().is_nan());
    }

    #[test]
    fn dimensionless_rejects_bad_groups() {
        let cases = [
            ((-0.1, 0.0, 0.0, 0.0), "beta_l = "),
            ((1.1, 0.0, 0.0, 0.0), "beta_l = "),
            ((f64::NAN, 0.0, 0.0, 0.0), "beta_l = "),
            ((0.5, f64::INFINITY, 0.0, 0.0), "beta_g = "),
            ((0.6, 0.5, 0.0, 0.0), "beta_l + beta_g = "),
            ((0.5, 0.0, f64::INFINITY, 0.0), "gamma = "),
            ((0.5, 0.0, f64::NAN, 0.0), "gamma = "),
            ((0.5, 0.1, 1.0, f64::NAN), "gas_velocity_ratio = "),
            ((0.5, 0.0, 1.0, 1.0), "gas_velocity_ratio = "),
            ((0.0, 0.1, 1.0, 1.0), "beta_l = "),
            ((0.5, 5e-324, 1.0, 1e300), "gas_velocity_ratio = "),
        ];
        for ((beta_l, beta_g, gamma, ratio), prefix) in cases {
            let err = TwoPhaseState::dimensionless(beta_l, beta_g, gamma, ratio).unwrap_err();
            assert!(err.to_string().starts_with(prefix), "{err}");
        }
        // The limits themselves are valid: pure beam, massless pipe.
        assert!(TwoPhaseState::dimensionless(0.0, 0.0, 0.0, 0.0).is_ok());
        assert!(TwoPhaseState::dimensionless(0.9, 0.1, 0.0, 1.0).is_ok());
        // A standing pipe: γ < 0, its weight in compression.
        let standing = TwoPhaseState::dimensionless(0.5, 0.0, -7.5, 0.0).unwrap();
        assert_eq!(standing.loading(1.0).gravity, -7.5);
    }

    #[test]
    fn loading_does_not_panic_on_nan() {
        let state = TwoPhaseState::dimensionless(0.3, 0.0, 1.0, 0.0).unwrap();
        assert!(state.loading(f64::NAN).velocity_sq_sum.is_nan());
    }

    #[test]
    fn validate_gamma_l_range() {
        assert_eq!(validate_gamma_l(0.0), Ok(0.0));
        assert_eq!(validate_gamma_l(4.0), Ok(4.0));
        for bad in [-1.0, f64::NAN, f64::INFINITY] {
            let err = validate_gamma_l(bad).unwrap_err();
            assert!(err.to_string().starts_with("gamma_l = "), "{err}");
        }
    }
}
