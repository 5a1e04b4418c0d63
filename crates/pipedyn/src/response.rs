//! Free vibration in time: w(x, τ) from any initial displacement and
//! velocity (docs/model.md §time response; the paper's Figure 3 starts from
//! w = 0, ∂w/∂τ = v0 sin(πx)).
//!
//! The truncated system w̄'' + C w̄' + K w̄ = 0 (M = I) is linear with
//! constant coefficients, so it is solved **exactly** from the
//! eigen-decomposition of its 2N × 2N state matrix: with the eigenpairs
//! λ_k, a_k of the quadratic problem (λ = iω, from faer's eigensolver via
//! [`QepSolver::eigenpairs`]) the state is
//!
//! ```text
//!     (w̄, w̄'/s)(τ) = Σ_k c_k e^(λ_k τ) (a_k, λ_k a_k / s),
//! ```
//!
//! where the modal coordinates c_k solve the 2N × 2N complex system given by
//! the initial state w̄_i(0) = ∫ X̃_i w(x, 0) dx, w̄_i'(0) = ∫ X̃_i ∂w/∂τ(x, 0) dx
//! (projections, [`initial::project`], with their truncation error), and
//! s = max |λ_k| balances the two halves. Then w(x, τ) = Σ_i X̃_i(x) w̄_i(τ).
//! With point supports the system's coordinates are q, w̄ = Z q
//! ([`TruncatedModel::coordinates`]): the initial state is projected on
//! them, q(0) = Zᵀ w̄(0) (the L² projection on the shapes with w(x0) = 0),
//! and every w̄(τ) is Z q(τ), so w(x0, τ) = 0 at all times.
//! No time stepping: any τ costs O(N²) and is as accurate at τ = 300 as at
//! τ = 1. [`FreeResponse::energies`] gives the kinetic, strain and gravity
//! energies and the work the flow does on the pipe ([`energy`]).
//!
//! Near a collision of eigenvalues (the onset of divergence or flutter) the
//! state matrix is nearly defective and its eigenvectors nearly parallel;
//! the modal coordinates then cancel catastrophically. [`free_response`]
//! measures that (the reconstruction residual of the initial state and the
//! cancellation factor Σ|c_k|‖v_k‖ / ‖y(0)‖) and returns
//! [`ResponseError::IllConditioned`] instead of inaccurate numbers.
//!
//! ```
//! use pipedyn::Case;
//! use pipedyn::response::free_response;
//!
//! let case = Case::default_case();
//! let response = free_response(&case, 4.0, 1.0)?;
//! // w(1/2, 0) = 0 and ∂w/∂τ(1/2, 0) = v0 sin(π/2) = 1 (to truncation).
//! assert!(response.deflection(0.5, 0.0).abs() < 1e-12);
//! let dt = 1e-6;
//! let slope = response.deflection(0.5, dt) / dt;
//! assert!((slope - 1.0).abs() < 1e-3);
//! # Ok::<(), pipedyn::response::ResponseError>(())
//! ```

mod bounds;
pub mod energy;
pub mod initial;
pub mod report;
pub mod text;

pub use bounds::{FIELD_VALUE_BYTES, FRAME_VALUE_BYTES, check_memory};
pub use energy::Energy;
pub use initial::{InitialShape, Projection, Samples};
pub use report::{
    Field, InitialSummary, Profile, ResponseOptions, ResponseReport, VelocityEcho, response,
    response_error, trace,
};
pub use text::read_samples;

use crate::case::{Case, CaseError};
use crate::eigen::BeamModes;
use crate::stability::{QepSolver, StabilityError};
use crate::transform::{TruncatedModel, TruncatedSystem};
use faer::linalg::solvers::Solve;
use faer::{Mat, c64};
use pipedyn_numeric::faer_call;

/// Largest accepted reconstruction residual ‖V c − y(0)‖ / ‖y(0)‖.
pub const MAX_RESIDUAL: f64 = 1e-10;

/// Largest accepted cancellation factor Σ_k |c_k| ‖v_k‖ / ‖y(0)‖. Rounding
/// errors of the eigenvectors (≈ 1e-15) are amplified by this factor.
pub const MAX_CANCELLATION: f64 = 1e6;

/// Why a response could not be computed.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum ResponseError {
    /// An argument outside its range.
    #[error("{field} = {} is out of range: must be {expected}", pipedyn_numeric::display_number(*value))]
    OutOfRange {
        /// Argument name (`gamma_l`, `v0`, `x`, `tau`).
        field: &'static str,
        /// The rejected value.
        value: f64,
        /// Valid range.
        expected: &'static str,
    },
    /// A malformed argument (e.g. an initial shape that is neither `zero`,
    /// `sin:K` nor `mode:K`).
    #[error("{field} = '{value}' is invalid: must be {expected}")]
    Invalid {
        /// Argument name (`w0`, `v0`).
        field: &'static str,
        /// The rejected text.
        value: String,
        /// The accepted forms.
        expected: &'static str,
    },
    /// Building the model failed.
    #[error(transparent)]
    Case(#[from] CaseError),
    /// The eigensolver failed.
    #[error(transparent)]
    Stability(#[from] StabilityError),
    /// The eigenvector basis is too ill-conditioned for an accurate modal
    /// solution (eigenvalues about to collide).
    #[error(
        "the state matrix is nearly defective at gamma_l = {gamma_l} (eigenvalues about to \
         collide): reconstruction residual {residual:.1e}, cancellation factor {cancellation:.1e}; \
         move gamma_l slightly"
    )]
    IllConditioned {
        /// Γ_l of the system.
        gamma_l: f64,
        /// ‖V c − y(0)‖ / ‖y(0)‖.
        residual: f64,
        /// Σ_k |c_k| ‖v_k‖ / ‖y(0)‖.
        cancellation: f64,
    },
    /// The response overflows at this τ (an unstable system grows
    /// exponentially).
    #[error("the response overflows at tau = {tau} (the system is unstable at this gamma_l)")]
    Overflow {
        /// Where.
        tau: f64,
    },
}

/// The projection `p` on the modes, restricted to the shapes the model's
/// point supports allow: amplitudes Z Zᵀ c (the L² projection on them,
/// the X̃_i being orthonormal) and the relative error of that projection,
/// from Pythagoras: ‖f‖² = |c|²/(1 − e²), so e'² = 1 − |Zᵀc|²/‖f‖².
/// Unchanged without a support.
fn constrained(model: &TruncatedModel, p: Projection) -> Projection {
    let Some(z) = model.coordinates() else {
        return p;
    };
    let q = model.coordinates_of(&p.coefficients);
    let (c2, q2) = (
        p.coefficients.iter().map(|c| c * c).sum::<f64>(),
        q.iter().map(|v| v * v).sum::<f64>(),
    );
    let error = if c2 > 0.0 {
        (1.0 - (1.0 - p.error * p.error) * q2 / c2).max(0.0).sqrt()
    } else {
        p.error
    };
    let coefficients = (0..z.nrows())
        .map(|i| (0..z.ncols()).map(|j| z[(i, j)] * q[j]).sum())
        .collect();
    Projection {
        coefficients,
        error,
    }
}

/// e^(λτ).
fn exp_times(l: c64, tau: f64) -> c64 {
    let m = (l.re * tau).exp();
    let (sn, cs) = (l.im * tau).sin_cos();
    c64::new(m * cs, m * sn)
}

/// The exact free response of the truncated system at one Γ_l.
#[derive(Clone, Debug)]
pub struct FreeResponse {
    gamma_l: f64,
    modes: BeamModes,
    /// State eigenvalues λ_k (w̄ ∝ e^(λτ)).
    lambda: Vec<c64>,
    /// c_k a_k: the contribution of eigenpair k to w̄ (N entries each).
    weighted: Vec<Vec<c64>>,
    shapes: (InitialShape, InitialShape),
    initial_displacement: Projection,
    initial_velocity: Projection,
    residual: f64,
    cancellation: f64,
    /// M, C, K at Γ_l, in the system's coordinates.
    system: TruncatedSystem,
    /// M, C, K acting on the amplitudes w̄ (Z S Zᵀ with point supports;
    /// `system` itself without), for the energies.
    lifted: TruncatedSystem,
    /// μ_i⁴: the strain-energy stiffness.
    mu4: Vec<f64>,
    /// γ · sym(B + G): the gravity-potential stiffness.
    gravity: Mat<f64>,
}

/// The response of `case` at Γ_l = `gamma_l` to the initial velocity
/// v0 sin(πx) (dimensionless), from rest at w = 0.
pub fn free_response(case: &Case, gamma_l: f64, v0: f64) -> Result<FreeResponse, ResponseError> {
    check_args(gamma_l, v0)?;
    case.require_gitt("the time response")?;
    let modes = case.beam_modes()?;
    let model = case.model()?;
    free_response_of(&model, &modes, gamma_l, v0)
}

/// The response of `case` at Γ_l = `gamma_l` from the initial displacement
/// `w0` and velocity `v0` (shapes of x = position/L, dimensionless).
pub fn free_response_from(
    case: &Case,
    gamma_l: f64,
    w0: &InitialShape,
    v0: &InitialShape,
) -> Result<FreeResponse, ResponseError> {
    check_args(gamma_l, 0.0)?;
    case.require_gitt("the time response")?;
    let modes = case.beam_modes()?;
    let model = case.model()?;
    free_response_from_of(&model, &modes, gamma_l, w0, v0)
}

fn check_args(gamma_l: f64, v0: f64) -> Result<(), ResponseError> {
    if !(gamma_l.is_finite() && gamma_l >= 0.0) {
        return Err(ResponseError::OutOfRange {
            field: "gamma_l",
            value: gamma_l,
            expected: "a finite number >= 0",
        });
    }
    if !v0.is_finite() {
        return Err(ResponseError::OutOfRange {
            field: "v0",
            value: v0,
            expected: "a finite number",
        });
    }
    Ok(())
}

/// [`free_response`] for an already built model; `modes` must be the mode
/// set the model was assembled from (as [`Case::beam_modes`] returns it).
pub fn free_response_of(
    model: &TruncatedModel,
    modes: &BeamModes,
    gamma_l: f64,
    v0: f64,
) -> Result<FreeResponse, ResponseError> {
    check_args(gamma_l, v0)?;
    let velocity = InitialShape::Sine {
        k: 1,
        amplitude: v0,
    };
    free_response_from_of(model, modes, gamma_l, &InitialShape::Zero, &velocity)
}

/// [`free_response_from`] for an already built model; `modes` must be the
/// mode set the model was assembled from (as [`Case::beam_modes`] returns it).
pub fn free_response_from_of(
    model: &TruncatedModel,
    modes: &BeamModes,
    gamma_l: f64,
    w0: &InitialShape,
    v0: &InitialShape,
) -> Result<FreeResponse, ResponseError> {
    check_args(gamma_l, 0.0)?;
    if modes.len() != model.operators().order() {
        return Err(ResponseError::OutOfRange {
            field: "modes",
            value: modes.len() as f64,
            expected: "the mode set the model was assembled from (same N_W)",
        });
    }
    // n: the system's coordinates q (N_W less the point supports); n_w: the
    // amplitudes w̄ = Z q.
    let (n, n_w) = (model.order(), model.operators().order());
    let system = model.system(gamma_l);
    let eig = QepSolver::new(n).eigenpairs(&system)?;
    // Range errors of a shape name the argument it came from.
    let named = |field: &'static str| {
        move |e: ResponseError| match e {
            ResponseError::OutOfRange {
                value, expected, ..
            } => ResponseError::OutOfRange {
                field,
                value,
                expected,
            },
            other => other,
        }
    };
    let initial_displacement = constrained(
        model,
        initial::project(w0, modes, model.operators()).map_err(named("w0"))?,
    );
    let initial_velocity = constrained(
        model,
        initial::project(v0, modes, model.operators()).map_err(named("v0"))?,
    );

    // λ = iω; eigenvector v_k = (a_k, λ_k a_k / s).
    let lambda: Vec<c64> = eig
        .iter()
        .map(|m| c64::new(-m.omega.im, m.omega.re))
        .collect();
    let scale = lambda.iter().fold(0.0_f64, |m, l| m.max(l.norm()));
    let scale = if scale > 0.0 && scale.is_finite() {
        scale
    } else {
        1.0
    };
    let m = 2 * n;
    let v = Mat::<c64>::from_fn(m, m, |r, k| {
        let a = eig[k].vector[r % n];
        if r < n {
            a
        } else {
            lambda[k] * a * (1.0 / scale)
        }
    });
    let q0 = model.coordinates_of(&initial_displacement.coefficients);
    let dq0 = model.coordinates_of(&initial_velocity.coefficients);
    // (Without a support, q = w̄; with one, q = Zᵀ w̄ of w̄ = Z Zᵀ c.)
    let y0 = Mat::<c64>::from_fn(m, 1, |r, _| {
        if r < n {
            c64::new(q0[r], 0.0)
        } else {
            c64::new(dq0[r - n] / scale, 0.0)
        }
    });
    let y0_norm = y0.norm_l2();
    let (coeffs, residual, cancellation) = if y0_norm == 0.0 {
        (vec![c64::new(0.0, 0.0); m], 0.0, 0.0)
    } else {
        let (c, residual) = faer_call(|| {
            let c = v.partial_piv_lu().solve(&y0);
            let residual = (&v * &c - &y0).norm_l2() / y0_norm;
            (c, residual)
        });
        let cancellation = (0..m)
            .map(|k| c[(k, 0)].norm() * v.col(k).norm_l2())
            .sum::<f64>()
            / y0_norm;
        let c: Vec<c64> = (0..m).map(|k| c[(k, 0)]).collect();
        // A singular basis gives non-finite coefficients: caught below.
        let residual = if c.iter().all(|x| x.re.is_finite() && x.im.is_finite()) {
            residual
        } else {
            f64::INFINITY
        };
        (c, residual, cancellation)
    };
    if !(residual <= MAX_RESIDUAL && cancellation <= MAX_CANCELLATION) {
        return Err(ResponseError::IllConditioned {
            gamma_l,
            residual,
            cancellation,
        });
    }
    let weighted = (0..m)
        .map(|k| model.amplitudes(&(0..n).map(|i| v[(i, k)] * coeffs[k]).collect::<Vec<_>>()))
        .collect();
    // The energies' quadratic forms act on w̄ = Z q: Z S Zᵀ gives qᵀ S q.
    let lifted = match model.coordinates() {
        None => system.clone(),
        Some(z) => {
            let lift = |a: &Mat<f64>| faer_call(|| z * a * z.transpose());
            TruncatedSystem {
                mass: lift(&system.mass),
                damping: lift(&system.damping),
                stiffness: lift(&system.stiffness),
                structure: system.structure,
            }
        }
    };
    let ops = model.operators();
    // γ at this Γ_l: under velocity-dependent slip the state's own γ is
    // NaN (it changes with Γ_l), which made every energy NaN and the
    // response "overflow at tau = 0" (issue 24 class 10).
    let gamma = model.state().loading(gamma_l).gravity;
    let (b, g) = (ops.b(), ops.g());
    let gravity = Mat::from_fn(n_w, n_w, |i, j| {
        0.5 * gamma * (b[(i, j)] + g[(i, j)] + b[(j, i)] + g[(j, i)])
    });
    Ok(FreeResponse {
        gamma_l,
        modes: modes.clone(),
        lambda,
        weighted,
        shapes: (w0.clone(), v0.clone()),
        initial_displacement,
        initial_velocity,
        residual,
        cancellation,
        system,
        lifted,
        mu4: ops.mu4().to_vec(),
        gravity,
    })
}

impl FreeResponse {
    /// Γ_l of the system.
    pub fn gamma_l(&self) -> f64 {
        self.gamma_l
    }

    /// The initial displacement and velocity shapes.
    pub fn initial_shapes(&self) -> (&InitialShape, &InitialShape) {
        (&self.shapes.0, &self.shapes.1)
    }

    /// Truncation order N_W.
    pub fn order(&self) -> usize {
        self.modes.len()
    }

    /// The mode set of the expansion.
    pub fn beam_modes(&self) -> &BeamModes {
        &self.modes
    }

    /// w̄'(0) = ∫ X̃_i ∂w/∂τ(x, 0) dx (v0 ∫ X̃_i sin(πx) dx by default);
    /// with point supports, its projection Z Zᵀ w̄'(0) on the supported
    /// shapes.
    pub fn initial_velocity(&self) -> &[f64] {
        &self.initial_velocity.coefficients
    }

    /// w̄(0) = ∫ X̃_i w(x, 0) dx; with point supports, its projection
    /// Z Zᵀ w̄(0) on the supported shapes.
    pub fn initial_displacement(&self) -> &[f64] {
        &self.initial_displacement.coefficients
    }

    /// Relative L² projection errors ‖f − Σ c_i X̃_i‖ / ‖f‖ of the initial
    /// displacement and velocity: what the truncated basis (with point
    /// supports, its supported shapes) cannot represent.
    pub fn projection_errors(&self) -> (f64, f64) {
        (self.initial_displacement.error, self.initial_velocity.error)
    }

    /// The matrices M, C, K of the system at Γ_l, in its coordinates (q,
    /// order N_W less the point supports, when there are any).
    pub fn system(&self) -> &TruncatedSystem {
        &self.system
    }

    /// Reconstruction residual ‖V c − y(0)‖ / ‖y(0)‖ of the modal solve.
    pub fn residual(&self) -> f64 {
        self.residual
    }

    /// Cancellation factor Σ_k |c_k| ‖v_k‖ / ‖y(0)‖ (1 for orthogonal
    /// eigenvectors; large near defective points).
    pub fn cancellation(&self) -> f64 {
        self.cancellation
    }

    /// Generalized coordinates w̄_i(τ) and their rates w̄_i'(τ).
    pub fn modal_state(&self, tau: f64) -> (Vec<f64>, Vec<f64>) {
        let n = self.order();
        let mut w = vec![0.0; n];
        let mut dw = vec![0.0; n];
        for (l, vk) in self.lambda.iter().zip(&self.weighted) {
            let e = exp_times(*l, tau);
            let de = *l * e;
            for i in 0..n {
                w[i] += (vk[i] * e).re;
                dw[i] += (vk[i] * de).re;
            }
        }
        (w, dw)
    }

    /// Generalized coordinates w̄_i(τ).
    pub fn modal(&self, tau: f64) -> Vec<f64> {
        self.modal_state(tau).0
    }

    /// The deflection w(x, τ) = Σ_i X̃_i(x) w̄_i(τ), x ∈ [0, 1].
    pub fn deflection(&self, x: f64, tau: f64) -> f64 {
        let phi: Vec<f64> = (0..self.order()).map(|i| self.modes.value(i, x)).collect();
        self.deflection_with(&phi, tau)
    }

    fn deflection_with(&self, phi: &[f64], tau: f64) -> f64 {
        self.lambda
            .iter()
            .zip(&self.weighted)
            .map(|(l, vk)| {
                let d = vk
                    .iter()
                    .zip(phi)
                    .fold(c64::new(0.0, 0.0), |acc, (v, p)| acc + *v * *p);
                (d * exp_times(*l, tau)).re
            })
            .sum()
    }

    /// w(x_j, τ) for each x_j of `xs` at one τ (the whole pipe); checks
    /// x ∈ [0, 1], τ finite and no overflow.
    pub fn profile(&self, xs: &[f64], tau: f64) -> Result<Vec<f64>, ResponseError> {
        check_tau(tau)?;
        let (w, _) = self.modal_state(tau);
        xs.iter()
            .map(|&x| {
                check_x(x)?;
                let v: f64 = (0..self.order())
                    .map(|i| self.modes.value(i, x) * w[i])
                    .sum();
                if v.is_finite() {
                    Ok(v)
                } else {
                    Err(ResponseError::Overflow { tau })
                }
            })
            .collect()
    }

    /// w(x, τ) at each τ of `taus`; checks x ∈ [0, 1], τ finite, and that
    /// the values do not overflow.
    pub fn trace(&self, x: f64, taus: &[f64]) -> Result<Vec<f64>, ResponseError> {
        check_x(x)?;
        let phi: Vec<f64> = (0..self.order()).map(|i| self.modes.value(i, x)).collect();
        taus.iter()
            .map(|&tau| {
                check_tau(tau)?;
                let w = self.deflection_with(&phi, tau);
                if w.is_finite() {
                    Ok(w)
                } else {
                    Err(ResponseError::Overflow { tau })
                }
            })
            .collect()
    }
}

fn check_x(x: f64) -> Result<(), ResponseError> {
    if x.is_finite() && (0.0..=1.0).contains(&x) {
        Ok(())
    } else {
        Err(ResponseError::OutOfRange {
            field: "x",
            value: x,
            expected: "a finite number in [0, 1] (x/L)",
        })
    }
}

fn check_tau(tau: f64) -> Result<(), ResponseError> {
    if tau.is_finite() {
        Ok(())
    } else {
        Err(ResponseError::OutOfRange {
            field: "tau",
            value: tau,
            expected: "a finite number",
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn initial_state_is_reproduced() {
        let case = Case::default_case()
            .with_override("solver.modes", "6")
            .unwrap();
        let r = free_response(&case, 4.0, 1.0).unwrap();
        let (w, dw) = r.modal_state(0.0);
        for (i, (wi, dwi)) in w.iter().zip(&dw).enumerate() {
            assert!(wi.abs() < 1e-13, "w_{i}(0) = {wi}");
            assert!((dwi - r.initial_velocity()[i]).abs() < 1e-12);
        }
        assert!(r.residual() < 1e-13);
    }

    #[test]
    fn zero_velocity_gives_rest() {
        let case = Case::default_case()
            .with_override("solver.modes", "4")
            .unwrap();
        let r = free_response(&case, 2.0, 0.0).unwrap();
        assert_eq!(r.deflection(0.5, 3.0), 0.0);
    }

    #[test]
    fn bad_arguments() {
        let case = Case::default_case()
            .with_override("solver.modes", "4")
            .unwrap();
        assert!(free_response(&case, f64::NAN, 1.0).is_err());
        assert!(free_response(&case, -1.0, 1.0).is_err());
        assert!(free_response(&case, 1.0, f64::INFINITY).is_err());
        let r = free_response(&case, 1.0, 1.0).unwrap();
        assert!(r.trace(1.5, &[0.0]).is_err());
        assert!(r.trace(0.5, &[f64::NAN]).is_err());
    }
}
