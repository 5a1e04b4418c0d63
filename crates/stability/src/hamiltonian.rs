//! Eigenvalues of the gyroscopic QEP λ²a + λCa + Ka = 0 (C skew, K
//! symmetric) from an N × N matrix: Van Loan's square-reduced method.
//!
//! With p = w̄' + (C/2)w̄ the system is Hamiltonian, z' = Hz,
//! H = [[A, I], [A² − K, A]], A = −C/2. Its square W = H² is
//! skew-Hamiltonian, [[E, 2A], [F, Eᵀ]] with E = 2A² − K symmetric and
//! F = 2A³ − KA − AK skew. A symplectic orthogonal similarity (the
//! Paige–Van Loan reduction: Householder ⊕ Householder, a symplectic
//! Givens rotation, Householder ⊕ Householder per column) brings W to
//! [[E', R], [0, E'ᵀ]] with E' upper Hessenberg; the eigenvalues ν of E' are
//! the squares λ² of the QEP's eigenvalues, each once. Then λ = ±√ν.
//!
//! The QR iteration runs on an N × N instead of a 2N × 2N matrix (≈ 8×
//! fewer flops there), and the spectrum keeps its exact Hamiltonian
//! symmetry: a stable mode has exactly real ω, a divergent one exactly
//! imaginary ω. Accuracy: ν carries an absolute error of order ε‖W‖, so λ
//! of order ε‖H‖²/|λ| — negligible after the scaling ‖K‖ = 1 used by the
//! caller for all but eigenvalues within √ε of zero.
//!
//! References: C. Van Loan, *A symplectic method for approximating all the
//! eigenvalues of a Hamiltonian matrix*, Linear Algebra Appl. 61 (1984);
//! P. Benner, D. Kressner, V. Mehrmann, *Skew-Hamiltonian and Hamiltonian
//! eigenvalue problems*, Proc. Conf. Appl. Math. Sci. Comput. (2005), Alg. 1.

use crate::small_eig::hessenberg_eigenvalues;
use faer::{Mat, c64};

/// Reusable workspace of [`GyroscopicEigen::eigenvalues`].
#[derive(Clone, Debug, Default)]
pub struct GyroscopicEigen {
    a: Vec<f64>,
    a2: Vec<f64>,
    ka: Vec<f64>,
    w: Vec<f64>,
    v: Vec<f64>,
    e: Vec<f64>,
    wr: Vec<f64>,
    wi: Vec<f64>,
}

impl GyroscopicEigen {
    /// The 2N eigenvalues λ of λ²a + λ c a + k a = 0 (w̄ ∝ e^(λτ), so the
    /// complex frequency is ω = −iλ), with `k` symmetric and `c`
    /// skew-symmetric (not checked here), appended to `out` as (re, im).
    /// Returns `false` if the QR iteration failed to converge.
    pub fn eigenvalues(&mut self, k: &Mat<f64>, c: &Mat<f64>, out: &mut Vec<(f64, f64)>) -> bool {
        let n = k.nrows();
        let m = 2 * n;
        self.a.clear();
        self.a
            .extend((0..n * n).map(|idx| -0.5 * c[(idx / n, idx % n)]));
        let a = &self.a;
        // A², KA (row-major).
        self.a2.clear();
        self.a2.resize(n * n, 0.0);
        self.ka.clear();
        self.ka.resize(n * n, 0.0);
        for i in 0..n {
            for l in 0..n {
                let (ail, kil) = (a[i * n + l], k[(i, l)]);
                if ail != 0.0 || kil != 0.0 {
                    for j in 0..n {
                        self.a2[i * n + j] += ail * a[l * n + j];
                        self.ka[i * n + j] += kil * a[l * n + j];
                    }
                }
            }
        }
        // W = [[E, 2A], [F, Eᵀ]], E = 2A² − K, F = 2A³ − KA − AK, AK = −(KA)ᵀ.
        self.w.clear();
        self.w.resize(m * m, 0.0);
        let w = &mut self.w;
        for i in 0..n {
            for j in 0..n {
                let e = 2.0 * self.a2[i * n + j] - k[(i, j)];
                w[i * m + j] = e;
                w[(n + j) * m + (n + i)] = e;
                w[i * m + n + j] = 2.0 * a[i * n + j];
                let mut a3 = 0.0;
                for l in 0..n {
                    a3 += self.a2[i * n + l] * a[l * n + j];
                }
                w[(n + i) * m + j] = 2.0 * a3 - self.ka[i * n + j] + self.ka[j * n + i];
            }
        }
        // Paige–Van Loan reduction, column by column.
        self.v.resize(n, 0.0);
        for j in 0..n.saturating_sub(1) {
            let kk = j + 1;
            // 1. Householder ⊕ Householder zeroing F[kk+1.., j].
            householder_pair(w, m, n, kk, j, n, &mut self.v);
            // 2. Symplectic Givens on (kk, n + kk) zeroing F[kk, j].
            let t = w[kk * m + j];
            let b = w[(n + kk) * m + j];
            let r = t.hypot(b);
            if r != 0.0 {
                let (cs, sn) = (t / r, b / r);
                for col in 0..m {
                    let (x, y) = (w[kk * m + col], w[(n + kk) * m + col]);
                    w[kk * m + col] = cs * x + sn * y;
                    w[(n + kk) * m + col] = -sn * x + cs * y;
                }
                for row in 0..m {
                    let (x, y) = (w[row * m + kk], w[row * m + n + kk]);
                    w[row * m + kk] = cs * x + sn * y;
                    w[row * m + n + kk] = -sn * x + cs * y;
                }
            }
            // 3. Householder ⊕ Householder zeroing E[kk+1.., j].
            householder_pair(w, m, n, kk, j, 0, &mut self.v);
        }
        self.e.clear();
        for i in 0..n {
            for j in 0..n {
                // Below the subdiagonal E' is zero up to rounding.
                self.e.push(if i > j + 1 { 0.0 } else { w[i * m + j] });
            }
        }
        self.wr.resize(n, 0.0);
        self.wi.resize(n, 0.0);
        if !hessenberg_eigenvalues(n, &mut self.e, &mut self.wr, &mut self.wi) {
            return false;
        }
        for (&re, &im) in self.wr.iter().zip(&self.wi) {
            let s = c64::new(re, im).sqrt();
            out.push((s.re, s.im));
            out.push((-s.re, -s.im));
        }
        true
    }
}

/// Applies diag(P, P) on both sides of the 2n × 2n row-major `w`, where P
/// is the Householder reflector on indices kk..n that zeros the entries
/// kk+1..n of column `col` in the block row starting at `offset` (0: E
/// block, n: F block).
fn householder_pair(
    w: &mut [f64],
    m: usize,
    n: usize,
    kk: usize,
    col: usize,
    offset: usize,
    v: &mut [f64],
) {
    let len = n - kk;
    if len < 2 {
        return;
    }
    let mut norm2 = 0.0;
    for i in 0..len {
        v[i] = w[(offset + kk + i) * m + col];
        norm2 += v[i] * v[i];
    }
    let tail: f64 = norm2 - v[0] * v[0];
    if tail == 0.0 {
        return;
    }
    let alpha = -norm2.sqrt().copysign(v[0]);
    v[0] -= alpha;
    let vtv = tail + v[0] * v[0];
    let beta = 2.0 / vtv;
    let v = &v[..len];
    for block in [0, n] {
        // Left: rows block+kk.. .
        for c in 0..m {
            let mut s = 0.0;
            for (i, vi) in v.iter().enumerate() {
                s += vi * w[(block + kk + i) * m + c];
            }
            s *= beta;
            if s != 0.0 {
                for (i, vi) in v.iter().enumerate() {
                    w[(block + kk + i) * m + c] -= s * vi;
                }
            }
        }
    }
    for row in w.chunks_exact_mut(m) {
        for block in [0, n] {
            let seg = &mut row[block + kk..block + kk + len];
            let mut s = 0.0;
            for (x, vi) in seg.iter().zip(v) {
                s += x * vi;
            }
            s *= beta;
            if s != 0.0 {
                for (x, vi) in seg.iter_mut().zip(v) {
                    *x -= s * vi;
                }
            }
        }
    }
}
