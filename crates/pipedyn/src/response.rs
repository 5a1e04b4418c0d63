//! Free vibration in time: w(x, τ) from w = 0, ∂w/∂τ = v0 sin(πx)
//! (model.md §6; the paper's Figure 3).
//!
//! The truncated system w̄'' + C w̄' + K w̄ = 0 (M = I) is linear with
//! constant coefficients, so it is solved **exactly** from the
//! eigen-decomposition of its 2N × 2N state matrix: with the eigenpairs
//! λ_k, a_k of the quadratic problem (λ = iω, from faer's eigensolver via
//! [`QepSolver::modes`]) the state is
//!
//! ```text
//!     (w̄, w̄'/s)(τ) = Σ_k c_k e^(λ_k τ) (a_k, λ_k a_k / s),
//! ```
//!
//! where the modal coordinates c_k solve the 2N × 2N complex system given by
//! the initial state w̄(0) = 0, w̄_i'(0) = v0 ∫ X̃_i sin(πx) dx, and
//! s = max |λ_k| balances the two halves. Then w(x, τ) = Σ_i X̃_i(x) w̄_i(τ).
//! No time stepping: any τ costs O(N²) and is as accurate at τ = 300 as at
//! τ = 1.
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

use std::f64::consts::PI;
use std::ops::{Add, Mul, Sub};

use crate::case::{Case, CaseError};
use crate::eigen::ModeSet;
use crate::stability::{QepSolver, StabilityError};
use crate::transform::TruncatedModel;

/// Largest accepted reconstruction residual ‖V c − y(0)‖ / ‖y(0)‖.
pub const MAX_RESIDUAL: f64 = 1e-10;

/// Largest accepted cancellation factor Σ_k |c_k| ‖v_k‖ / ‖y(0)‖. Rounding
/// errors of the eigenvectors (≈ 1e-15) are amplified by this factor.
pub const MAX_CANCELLATION: f64 = 1e6;

/// Why a response could not be computed.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum ResponseError {
    /// An argument outside its range.
    #[error("{field} = {value} is out of range: must be {expected}")]
    OutOfRange {
        /// Argument name (`gamma_l`, `v0`, `x`, `tau`).
        field: &'static str,
        /// The rejected value.
        value: f64,
        /// Valid range.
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

/// Minimal complex arithmetic (keeps faer out of this crate's API).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
struct Cx {
    re: f64,
    im: f64,
}

impl Cx {
    const ZERO: Cx = Cx { re: 0.0, im: 0.0 };

    fn new(re: f64, im: f64) -> Self {
        Self { re, im }
    }

    fn abs(self) -> f64 {
        self.re.hypot(self.im)
    }

    fn div(self, d: Cx) -> Cx {
        // Smith's algorithm: no overflow for large |d|.
        if d.re.abs() >= d.im.abs() {
            let r = d.im / d.re;
            let den = d.re + d.im * r;
            Cx::new((self.re + self.im * r) / den, (self.im - self.re * r) / den)
        } else {
            let r = d.re / d.im;
            let den = d.re * r + d.im;
            Cx::new((self.re * r + self.im) / den, (self.im * r - self.re) / den)
        }
    }

    /// e^(self · t).
    fn exp_times(self, t: f64) -> Cx {
        let m = (self.re * t).exp();
        let (s, c) = (self.im * t).sin_cos();
        Cx::new(m * c, m * s)
    }
}

impl Add for Cx {
    type Output = Cx;
    fn add(self, o: Cx) -> Cx {
        Cx::new(self.re + o.re, self.im + o.im)
    }
}

impl Sub for Cx {
    type Output = Cx;
    fn sub(self, o: Cx) -> Cx {
        Cx::new(self.re - o.re, self.im - o.im)
    }
}

impl Mul for Cx {
    type Output = Cx;
    fn mul(self, o: Cx) -> Cx {
        Cx::new(
            self.re * o.re - self.im * o.im,
            self.re * o.im + self.im * o.re,
        )
    }
}

impl Mul<f64> for Cx {
    type Output = Cx;
    fn mul(self, o: f64) -> Cx {
        Cx::new(self.re * o, self.im * o)
    }
}

/// The exact free response of the truncated system at one Γ_l.
#[derive(Clone, Debug)]
pub struct FreeResponse {
    gamma_l: f64,
    v0: f64,
    modes: ModeSet,
    /// State eigenvalues λ_k (w̄ ∝ e^(λτ)).
    lambda: Vec<Cx>,
    /// c_k a_k: the contribution of eigenpair k to w̄ (N entries each).
    weighted: Vec<Vec<Cx>>,
    initial_velocity: Vec<f64>,
    residual: f64,
    cancellation: f64,
}

/// The response of `case` at Γ_l = `gamma_l` to the initial velocity
/// v0 sin(πx) (dimensionless), from rest at w = 0.
pub fn free_response(case: &Case, gamma_l: f64, v0: f64) -> Result<FreeResponse, ResponseError> {
    check_args(gamma_l, v0)?;
    let modes = case.mode_set()?;
    let model = case.model()?;
    free_response_of(&model, &modes, gamma_l, v0)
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
/// set the model was assembled from (as [`Case::mode_set`] returns it).
pub fn free_response_of(
    model: &TruncatedModel,
    modes: &ModeSet,
    gamma_l: f64,
    v0: f64,
) -> Result<FreeResponse, ResponseError> {
    check_args(gamma_l, v0)?;
    let n = model.order();
    let system = model.system(gamma_l);
    let eig = QepSolver::new(n).modes(&system)?;
    let initial_velocity = model.operators().project(modes, |x| v0 * (PI * x).sin());

    // λ = iω; eigenvector v_k = (a_k, λ_k a_k / s).
    let lambda: Vec<Cx> = eig
        .iter()
        .map(|m| Cx::new(-m.omega.im, m.omega.re))
        .collect();
    let scale = lambda.iter().fold(0.0_f64, |m, l| m.max(l.abs()));
    let scale = if scale > 0.0 && scale.is_finite() {
        scale
    } else {
        1.0
    };
    let m = 2 * n;
    let mut v = vec![vec![Cx::ZERO; m]; m]; // v[row][col]
    for (k, mode) in eig.iter().enumerate() {
        for i in 0..n {
            let a = Cx::new(mode.vector[i].re, mode.vector[i].im);
            v[i][k] = a;
            v[n + i][k] = lambda[k] * a * (1.0 / scale);
        }
    }
    let y0: Vec<Cx> = (0..m)
        .map(|r| {
            if r < n {
                Cx::ZERO
            } else {
                Cx::new(initial_velocity[r - n] / scale, 0.0)
            }
        })
        .collect();
    let y0_norm = norm(&y0);
    let (coeffs, residual, cancellation) = if y0_norm == 0.0 {
        (vec![Cx::ZERO; m], 0.0, 0.0)
    } else {
        let c = solve(&v, &y0).ok_or(ResponseError::IllConditioned {
            gamma_l,
            residual: f64::INFINITY,
            cancellation: f64::INFINITY,
        })?;
        let recon: Vec<Cx> = (0..m)
            .map(|r| (0..m).fold(Cx::ZERO, |acc, k| acc + v[r][k] * c[k]))
            .collect();
        let diff: Vec<Cx> = recon.iter().zip(&y0).map(|(a, b)| *a - *b).collect();
        let residual = norm(&diff) / y0_norm;
        let cancellation = (0..m)
            .map(|k| c[k].abs() * norm(&(0..m).map(|r| v[r][k]).collect::<Vec<_>>()))
            .sum::<f64>()
            / y0_norm;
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
        .map(|k| (0..n).map(|i| v[i][k] * coeffs[k]).collect())
        .collect();
    Ok(FreeResponse {
        gamma_l,
        v0,
        modes: modes.clone(),
        lambda,
        weighted,
        initial_velocity,
        residual,
        cancellation,
    })
}

fn norm(x: &[Cx]) -> f64 {
    x.iter()
        .map(|c| c.re * c.re + c.im * c.im)
        .sum::<f64>()
        .sqrt()
}

/// Solves A x = b by Gaussian elimination with partial pivoting; `None` if
/// A is singular to working precision.
fn solve(a: &[Vec<Cx>], b: &[Cx]) -> Option<Vec<Cx>> {
    let m = b.len();
    let mut a: Vec<Vec<Cx>> = a.to_vec();
    let mut b = b.to_vec();
    for col in 0..m {
        let piv = (col..m).max_by(|&i, &j| a[i][col].abs().total_cmp(&a[j][col].abs()))?;
        let pivot = a[piv][col].abs();
        if pivot == 0.0 || pivot.is_nan() {
            return None;
        }
        a.swap(col, piv);
        b.swap(col, piv);
        let (upper, lower) = a.split_at_mut(col + 1);
        let prow = &upper[col];
        let p = prow[col];
        for (offset, row) in lower.iter_mut().enumerate() {
            let f = row[col].div(p);
            if f == Cx::ZERO {
                continue;
            }
            for (r, &t) in row[col..].iter_mut().zip(&prow[col..]) {
                *r = *r - f * t;
            }
            let t = b[col];
            let target = col + 1 + offset;
            b[target] = b[target] - f * t;
        }
    }
    let mut x = vec![Cx::ZERO; m];
    for row in (0..m).rev() {
        let s = (row + 1..m).fold(b[row], |acc, k| acc - a[row][k] * x[k]);
        x[row] = s.div(a[row][row]);
    }
    x.iter()
        .all(|c| c.re.is_finite() && c.im.is_finite())
        .then_some(x)
}

impl FreeResponse {
    /// Γ_l of the system.
    pub fn gamma_l(&self) -> f64 {
        self.gamma_l
    }

    /// The initial velocity amplitude v0.
    pub fn v0(&self) -> f64 {
        self.v0
    }

    /// Truncation order N_W.
    pub fn order(&self) -> usize {
        self.modes.len()
    }

    /// The mode set of the expansion.
    pub fn modes(&self) -> &ModeSet {
        &self.modes
    }

    /// w̄'(0): v0 ∫ X̃_i sin(πx) dx.
    pub fn initial_velocity(&self) -> &[f64] {
        &self.initial_velocity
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
            let e = l.exp_times(tau);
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
                    .fold(Cx::ZERO, |acc, (v, p)| acc + *v * *p);
                (d * l.exp_times(tau)).re
            })
            .sum()
    }

    /// w(x, τ) at each τ of `taus`; checks x ∈ [0, 1], τ finite, and that
    /// the values do not overflow.
    pub fn trace(&self, x: f64, taus: &[f64]) -> Result<Vec<f64>, ResponseError> {
        if !(x.is_finite() && (0.0..=1.0).contains(&x)) {
            return Err(ResponseError::OutOfRange {
                field: "x",
                value: x,
                expected: "a finite number in [0, 1] (x/L)",
            });
        }
        let phi: Vec<f64> = (0..self.order()).map(|i| self.modes.value(i, x)).collect();
        taus.iter()
            .map(|&tau| {
                if !tau.is_finite() {
                    return Err(ResponseError::OutOfRange {
                        field: "tau",
                        value: tau,
                        expected: "a finite number",
                    });
                }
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn complex_solve_matches() {
        let a = vec![
            vec![Cx::new(1.0, 1.0), Cx::new(2.0, 0.0)],
            vec![Cx::new(0.0, -1.0), Cx::new(3.0, 0.5)],
        ];
        let x = [Cx::new(0.5, -2.0), Cx::new(1.0, 1.0)];
        let b: Vec<Cx> = (0..2).map(|r| a[r][0] * x[0] + a[r][1] * x[1]).collect();
        let got = solve(&a, &b).unwrap();
        for (g, e) in got.iter().zip(&x) {
            assert!((*g - *e).abs() < 1e-14);
        }
        assert!(solve(&[vec![Cx::ZERO]], &[Cx::new(1.0, 0.0)]).is_none());
    }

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
