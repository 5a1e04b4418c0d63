//! The quadratic eigenvalue problem (−ω²M + iωC + K) a = 0.

use crate::error::StabilityError;
use crate::hamiltonian::GyroscopicEigen;
use crate::small_eig::{SMALL_EIG_MAX, SmallEigen};
use crate::structure::Structure;
use faer::diag::Diag;
use faer::dyn_stack::{MemBuffer, MemStack};
use faer::linalg::evd::{self, ComputeEigenvectors};
use faer::linalg::solvers::Solve;
use faer::{Mat, Par, c64};
use pipedyn_numeric::{FaerScope, faer_call};
use pipedyn_transform::TruncatedSystem;
use serde::Serialize;

/// A complex frequency ω = re + i·im of w̄ = a e^(iωτ) (dimensionless).
///
/// `re` is the oscillation frequency; `im < 0` means growth (instability),
/// `im > 0` decay.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct ComplexFrequency {
    /// Re ω.
    pub re: f64,
    /// Im ω (negative: growing).
    pub im: f64,
}

impl ComplexFrequency {
    /// ω = re + i·im.
    pub const fn new(re: f64, im: f64) -> Self {
        Self { re, im }
    }

    /// |ω|.
    pub fn abs(&self) -> f64 {
        self.re.hypot(self.im)
    }

    /// As a faer complex number.
    pub fn to_c64(self) -> c64 {
        c64::new(self.re, self.im)
    }

    /// From the state-space eigenvalue λ of e^(λτ): ω = −iλ.
    fn from_lambda(re: f64, im: f64) -> Self {
        Self { re: im, im: -re }
    }
}

/// Sorts ω ascending in Re ω, ties (|ΔRe| ≤ 1e-9 of the largest |ω|) by Im ω.
pub fn sort_frequencies(freqs: &mut [ComplexFrequency]) {
    freqs.sort_by(|a, b| a.re.total_cmp(&b.re));
    let scale = freqs.iter().fold(1.0_f64, |m, w| m.max(w.abs()));
    let tie = 1e-9 * scale;
    let mut start = 0;
    while start < freqs.len() {
        let mut end = start + 1;
        while end < freqs.len() && freqs[end].re - freqs[end - 1].re <= tie {
            end += 1;
        }
        freqs[start..end].sort_by(|a, b| a.im.total_cmp(&b.im));
        start = end;
    }
}

/// A reusable solver for the QEP of one truncation order: the companion
/// matrix and eigenvalue workspace are allocated once, so repeated solves
/// (sweeps, event location) do not allocate.
pub struct QepSolver {
    n: usize,
    companion: Mat<f64>,
    small: SmallEigen,
    gyro: GyroscopicEigen,
    k_scaled: Mat<f64>,
    c_scaled: Mat<f64>,
    structure: Structure,
    lambdas: Vec<(f64, f64)>,
    wr: Vec<f64>,
    wi: Vec<f64>,
    s_re: Diag<f64>,
    s_im: Diag<f64>,
    buffer: MemBuffer,
}

impl std::fmt::Debug for QepSolver {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("QepSolver").field("n", &self.n).finish()
    }
}

impl QepSolver {
    /// A solver for systems of order `n` (state dimension 2n).
    pub fn new(n: usize) -> Self {
        let m = 2 * n;
        let req = evd::evd_scratch::<f64>(
            m,
            ComputeEigenvectors::No,
            ComputeEigenvectors::No,
            Par::Seq,
            Default::default(),
        );
        Self {
            n,
            companion: Mat::zeros(m, m),
            small: SmallEigen::default(),
            gyro: GyroscopicEigen::default(),
            k_scaled: Mat::zeros(n, n),
            c_scaled: Mat::zeros(n, n),
            structure: Structure::General,
            lambdas: Vec::with_capacity(m),
            wr: vec![0.0; m],
            wi: vec![0.0; m],
            s_re: Diag::zeros(m),
            s_im: Diag::zeros(m),
            buffer: MemBuffer::new(req),
        }
    }

    /// The [`Structure`] of the system last solved (General before any
    /// solve). Gyroscopic systems were solved by the structured method.
    pub fn structure(&self) -> Structure {
        self.structure
    }

    /// Order N of the systems this solver takes.
    pub fn order(&self) -> usize {
        self.n
    }

    /// Scales the problem to λ = αν with α = √‖M⁻¹K‖ (Fan–Lin–Van Dooren
    /// scaling: balances the blocks so that the backward error of the
    /// linearization is that of the QEP), stores the scaled K and C, and
    /// records whether the system is gyroscopic. Only an unstructured
    /// system gets its companion [[0, I], [−M⁻¹K/α², −M⁻¹C/α]] filled here.
    /// Returns α.
    fn linearize(&mut self, sys: &TruncatedSystem) -> Result<f64, StabilityError> {
        let n = self.n;
        if sys.order() != n {
            return Err(StabilityError::OrderMismatch {
                expected: n,
                found: sys.order(),
            });
        }
        // One structure test for the solver and the classification
        // (crate::Structure, tolerance STRUCTURE_RTOL): a gyroscopic
        // system is solved with M taken as I by the N × N structured method.
        let structure = Structure::of(sys);
        let gyroscopic = structure.is_gyroscopic();
        let identity_mass = gyroscopic
            || (0..n).all(|j| (0..n).all(|i| sys.mass[(i, j)] == if i == j { 1.0 } else { 0.0 }));
        let (k, c) = if identity_mass {
            (None, None)
        } else {
            let _faer = FaerScope::new();
            let lu = sys.mass.partial_piv_lu();
            (Some(lu.solve(&sys.stiffness)), Some(lu.solve(&sys.damping)))
        };
        let k = k.as_ref().unwrap_or(&sys.stiffness);
        let c = c.as_ref().unwrap_or(&sys.damping);
        if !(k.is_all_finite() && c.is_all_finite()) {
            return Err(StabilityError::NotFinite);
        }
        let k_norm = k.norm_max();
        let alpha = if k_norm > 0.0 { k_norm.sqrt() } else { 1.0 };
        let (sk, sc) = (1.0 / (alpha * alpha), 1.0 / alpha);
        if gyroscopic {
            // The structured solver takes the exactly symmetric / skew
            // parts, scaled.
            for j in 0..n {
                for i in 0..n {
                    self.k_scaled[(i, j)] = 0.5 * (k[(i, j)] + k[(j, i)]) * sk;
                    self.c_scaled[(i, j)] = 0.5 * (c[(i, j)] - c[(j, i)]) * sc;
                }
            }
        }
        self.structure = structure;
        if gyroscopic {
            // The structured solver works on the scaled K and C alone; the
            // companion is filled only if it fails (see `fill_companion`).
            return Ok(alpha);
        }
        fill_companion(&mut self.companion, k, c, sk, sc);
        Ok(alpha)
    }

    /// Fills the companion from the stored scaled K and C (the structured
    /// path skips it; eigenvectors and the fallback need it).
    fn fill_companion_from_scaled(&mut self) {
        fill_companion(
            &mut self.companion,
            &self.k_scaled,
            &self.c_scaled,
            1.0,
            1.0,
        );
    }

    /// All 2N complex frequencies, sorted by [`sort_frequencies`], written
    /// into `out` (cleared first).
    pub fn frequencies_into(
        &mut self,
        sys: &TruncatedSystem,
        out: &mut Vec<ComplexFrequency>,
    ) -> Result<(), StabilityError> {
        let alpha = self.linearize(sys)?;
        let m = 2 * self.n;
        out.clear();
        self.lambdas.clear();
        if self.structure.is_gyroscopic()
            && self
                .gyro
                .eigenvalues(&self.k_scaled, &self.c_scaled, &mut self.lambdas)
        {
            out.extend(
                self.lambdas
                    .iter()
                    .map(|&(re, im)| ComplexFrequency::from_lambda(alpha * re, alpha * im)),
            );
            sort_frequencies(out);
            return Ok(());
        }
        if self.structure.is_gyroscopic() {
            // The structured QR did not converge: fall back to the companion.
            self.fill_companion_from_scaled();
        }
        let companion = &self.companion;
        if m <= SMALL_EIG_MAX
            && self
                .small
                .eigenvalues(m, |i, j| companion[(i, j)], &mut self.wr, &mut self.wi)
        {
            out.extend(
                (0..m)
                    .map(|k| ComplexFrequency::from_lambda(alpha * self.wr[k], alpha * self.wi[k])),
            );
        } else {
            let faer = FaerScope::new();
            let stack = MemStack::new(&mut self.buffer);
            let result = evd::evd_real(
                self.companion.as_ref(),
                self.s_re.as_mut(),
                self.s_im.as_mut(),
                None,
                None,
                Par::Seq,
                stack,
                Default::default(),
            )
            .map_err(|_| StabilityError::NoConvergence);
            drop(faer);
            result?;
            let (re, im) = (self.s_re.column_vector(), self.s_im.column_vector());
            out.extend((0..m).map(|k| ComplexFrequency::from_lambda(alpha * re[k], alpha * im[k])));
        }
        sort_frequencies(out);
        Ok(())
    }

    /// All 2N complex frequencies, sorted.
    pub fn frequencies(
        &mut self,
        sys: &TruncatedSystem,
    ) -> Result<Vec<ComplexFrequency>, StabilityError> {
        let mut out = Vec::with_capacity(2 * self.n);
        self.frequencies_into(sys, &mut out)?;
        Ok(out)
    }

    /// Frequencies with their modal vectors a (length N, unit 2-norm), in
    /// the same order as [`Self::frequencies`].
    pub fn eigenpairs(&mut self, sys: &TruncatedSystem) -> Result<Vec<Eigenpair>, StabilityError> {
        let alpha = self.linearize(sys)?;
        if self.structure.is_gyroscopic() {
            self.fill_companion_from_scaled();
        }
        let eig = faer_call(|| self.companion.eigen());
        let eig = eig.map_err(|_| StabilityError::NoConvergence)?;
        let n = self.n;
        let pairs: Vec<Eigenpair> = (0..2 * n)
            .map(|k| {
                let l = eig.S()[k];
                let col = eig.U().col(k);
                let norm = (0..n).map(|i| col[i].norm().powi(2)).sum::<f64>().sqrt();
                let scale = if norm > 0.0 { 1.0 / norm } else { 1.0 };
                Eigenpair {
                    omega: ComplexFrequency::from_lambda(alpha * l.re, alpha * l.im),
                    vector: (0..n).map(|i| col[i] * scale).collect(),
                    state_vector: (0..2 * n).map(|i| col[i]).collect(),
                }
            })
            .collect();
        let mut omegas: Vec<ComplexFrequency> = pairs.iter().map(|m| m.omega).collect();
        sort_frequencies(&mut omegas);
        // Reorder the eigenpairs like the sorted frequencies (matched by
        // value; a NaN never equals, so fall back to the next unused pair).
        let mut used = vec![false; pairs.len()];
        let mut order = Vec::with_capacity(pairs.len());
        for w in &omegas {
            let k = (0..pairs.len())
                .find(|&k| !used[k] && pairs[k].omega == *w)
                .or_else(|| (0..pairs.len()).find(|&k| !used[k]))
                .unwrap_or(0);
            used[k] = true;
            order.push(k);
        }
        let sorted: Vec<Eigenpair> = order.into_iter().map(|k| pairs[k].clone()).collect();
        Ok(sorted)
    }
}

/// The companion matrix [[0, I], [−K·sk, −C·sc]] of order 2N.
fn fill_companion(a: &mut Mat<f64>, k: &Mat<f64>, c: &Mat<f64>, sk: f64, sc: f64) {
    let n = k.nrows();
    for j in 0..n {
        for i in 0..n {
            a[(i, j)] = 0.0;
            a[(i, n + j)] = if i == j { 1.0 } else { 0.0 };
            a[(n + i, j)] = -k[(i, j)] * sk;
            a[(n + i, n + j)] = -c[(i, j)] * sc;
        }
    }
}

/// One eigenpair of the QEP.
#[derive(Clone, Debug)]
pub struct Eigenpair {
    /// The complex frequency.
    pub omega: ComplexFrequency,
    /// Modal amplitudes a (generalized coordinates w̄), unit 2-norm.
    pub vector: Vec<c64>,
    /// The companion-form eigenvector z = (a, νa), ν = λ/α the scaled
    /// eigenvalue, as returned by the eigensolver (arbitrary scale).
    pub state_vector: Vec<c64>,
}

/// Scaled residual ‖(−ω²M + iωC + K)a‖ / ((|ω|²‖M‖ + |ω|‖C‖ + ‖K‖)‖a‖),
/// max norms. Rounding level (≈ 1e-14) for a converged eigenpair.
pub fn scaled_residual(sys: &TruncatedSystem, omega: ComplexFrequency, a: &[c64]) -> f64 {
    let n = sys.order();
    let w = omega.to_c64();
    let i_w = c64::new(0.0, 1.0) * w;
    let w2 = w * w;
    let mut worst = 0.0_f64;
    for i in 0..n {
        let mut r = c64::new(0.0, 0.0);
        for (j, &aj) in a.iter().enumerate().take(n) {
            let m = -w2 * sys.mass[(i, j)] + i_w * sys.damping[(i, j)] + sys.stiffness[(i, j)];
            r += m * aj;
        }
        worst = worst.max(r.norm());
    }
    let a_norm = a.iter().fold(0.0_f64, |m, x| m.max(x.norm()));
    let scale = omega.abs().powi(2) * sys.mass.norm_max()
        + omega.abs() * sys.damping.norm_max()
        + sys.stiffness.norm_max();
    worst / (scale * a_norm)
}
