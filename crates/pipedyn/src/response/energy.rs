//! Energies of the free response and the work the flow does on the pipe
//! (docs/model.md §energy; derived in docs/model.md §16).
//!
//! Multiplying M w̄'' + C w̄' + K w̄ = 0 by w̄'ᵀ and splitting
//! K = diag(μ⁴) + γ·sym(B + G) + R gives the balance
//!
//! ```text
//!     d/dτ (T + V_s + V_g) = P,
//!     T   = ½ w̄'ᵀ M w̄'              kinetic (pipe and contents, –)
//!     V_s = ½ Σ μ_i⁴ w̄_i²           strain (bending and end springs)
//!     V_g = ½ w̄ᵀ γ sym(B + G) w̄     gravity potential (work against the tension)
//!     P   = −w̄'ᵀ C w̄' − w̄'ᵀ R w̄,    R = (Σ Γ_k²) A + γ·skew(B + G)
//! ```
//!
//! P is the power the flow puts into the pipe (Coriolis and centrifugal
//! terms; plus the skew part of the gravity operator, which vanishes when
//! the top end has w(0) = 0). With no flow and a top end with w(0) = 0,
//! P = 0 and E = T + V_s + V_g is constant. With flow, E changes by
//! W(τ) = ∫₀^τ P dτ', which [`FreeResponse::energies`] integrates in closed
//! form from the modal solution (no quadrature in τ).

use faer::c64;

use super::{FreeResponse, ResponseError, check_tau, exp_times};

/// The energies at one τ (all dimensionless, in units of EI/L of the
/// dimensional problem times w², since w = deflection/L).
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct Energy {
    /// Dimensionless time τ.
    pub tau: f64,
    /// T = ½ w̄'ᵀ M w̄'.
    pub kinetic: f64,
    /// V_s = ½ Σ μ_i⁴ w̄_i².
    pub strain: f64,
    /// V_g = ½ w̄ᵀ γ sym(B + G) w̄.
    pub gravity: f64,
    /// E = T + V_s + V_g.
    pub total: f64,
    /// W(τ) = ∫₀^τ P dτ': the work done on the pipe by the flow since τ = 0,
    /// so that E(τ) = E(0) + W(τ).
    pub flow_work: f64,
}

/// (e^(sτ) − 1)/s, also for |sτ| ≪ 1.
fn phi(s: c64, inv_s: c64, tau: f64, ej_ek: c64) -> c64 {
    let z = s * tau;
    if z.norm() < 1e-3 {
        // τ (1 + z/2 + z²/6 + z³/24 + z⁴/120): relative error < 1e-18.
        let one = c64::new(1.0, 0.0);
        let series = one + z * (one * 0.5 + z * (one / 6.0 + z * (one / 24.0 + z / 120.0)));
        series * tau
    } else {
        (ej_ek - 1.0) * inv_s
    }
}

impl FreeResponse {
    /// The quadratic form ½ xᵀ A y over N × N `a`.
    fn form(a: &faer::Mat<f64>, x: &[f64], y: &[f64]) -> f64 {
        let n = x.len();
        let mut acc = 0.0;
        for j in 0..n {
            for i in 0..n {
                acc += x[i] * a[(i, j)] * y[j];
            }
        }
        0.5 * acc
    }

    /// T, V_s, V_g at τ from the modal state.
    fn energy_parts(&self, tau: f64) -> (f64, f64, f64) {
        let (w, dw) = self.modal_state(tau);
        let kinetic = Self::form(&self.lifted.mass, &dw, &dw);
        let strain = 0.5 * self.mu4.iter().zip(&w).map(|(m, q)| m * q * q).sum::<f64>();
        let gravity = Self::form(&self.gravity, &w, &w);
        (kinetic, strain, gravity)
    }

    /// The energies at each τ of `taus` (see the [module](self) for the
    /// definitions), with the flow's work W(τ) in closed form.
    ///
    /// # Errors
    ///
    /// [`ResponseError::OutOfRange`] for a non-finite τ,
    /// [`ResponseError::Overflow`] when an unstable response overflows.
    pub fn energies(&self, taus: &[f64]) -> Result<Vec<Energy>, ResponseError> {
        let n = self.order();
        let m = self.lambda.len();
        // R = K − diag(μ⁴) − γ sym(B + G).
        let k = &self.lifted.stiffness;
        let r = faer::Mat::from_fn(n, n, |i, j| {
            let d = if i == j { self.mu4[i] } else { 0.0 };
            k[(i, j)] - d - self.gravity[(i, j)]
        });
        let c = &self.lifted.damping;
        let mul = |a: &faer::Mat<f64>, u: &[c64]| -> Vec<c64> {
            (0..n)
                .map(|i| (0..n).fold(c64::new(0.0, 0.0), |acc, j| acc + u[j] * a[(i, j)]))
                .collect()
        };
        let dot = |x: &[c64], y: &[c64]| {
            x.iter()
                .zip(y)
                .fold(c64::new(0.0, 0.0), |a, (p, q)| a + *p * *q)
        };
        let cu: Vec<Vec<c64>> = self.weighted.iter().map(|u| mul(c, u)).collect();
        let ru: Vec<Vec<c64>> = self.weighted.iter().map(|u| mul(&r, u)).collect();
        // P(τ) = Σ_jk p_jk e^((λ_j + λ_k)τ) with q = Σ_k u_k e^(λ_k τ).
        let mut p = vec![c64::new(0.0, 0.0); m * m];
        let mut s = vec![c64::new(0.0, 0.0); m * m];
        let mut inv_s = vec![c64::new(0.0, 0.0); m * m];
        for j in 0..m {
            let (lj, uj) = (self.lambda[j], &self.weighted[j]);
            for kk in 0..m {
                let lk = self.lambda[kk];
                let idx = j * m + kk;
                p[idx] = -(lj * (lk * dot(uj, &cu[kk]) + dot(uj, &ru[kk])));
                s[idx] = lj + lk;
                inv_s[idx] = if s[idx].norm() > 0.0 {
                    c64::new(1.0, 0.0) / s[idx]
                } else {
                    c64::new(0.0, 0.0)
                };
            }
        }
        taus.iter()
            .map(|&tau| {
                check_tau(tau)?;
                let (kinetic, strain, gravity) = self.energy_parts(tau);
                let e: Vec<c64> = self.lambda.iter().map(|l| exp_times(*l, tau)).collect();
                let mut work = c64::new(0.0, 0.0);
                for j in 0..m {
                    for kk in 0..m {
                        let idx = j * m + kk;
                        work += p[idx] * phi(s[idx], inv_s[idx], tau, e[j] * e[kk]);
                    }
                }
                let out = Energy {
                    tau,
                    kinetic,
                    strain,
                    gravity,
                    total: kinetic + strain + gravity,
                    flow_work: work.re,
                };
                let finite = [out.kinetic, out.strain, out.gravity, out.flow_work]
                    .iter()
                    .all(|v| v.is_finite());
                if finite {
                    Ok(out)
                } else {
                    Err(ResponseError::Overflow { tau })
                }
            })
            .collect()
    }
}
