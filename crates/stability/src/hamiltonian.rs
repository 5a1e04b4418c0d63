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
    k: Vec<f64>,
    a2: Vec<f64>,
    a3: Vec<f64>,
    ka: Vec<f64>,
    w: Vec<f64>,
    v: Vec<f64>,
    s: Vec<f64>,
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
        // Row-major copies: A = −C/2 and K.
        self.a.clear();
        self.a
            .extend((0..n * n).map(|idx| -0.5 * c[(idx / n, idx % n)]));
        self.k.clear();
        self.k.extend((0..n * n).map(|idx| k[(idx / n, idx % n)]));
        let (a, kk) = (&self.a, &self.k);
        // A², KA and A³ = A²·A, row by row (contiguous inner loops).
        for buf in [&mut self.a2, &mut self.ka, &mut self.a3] {
            buf.clear();
            buf.resize(n * n, 0.0);
        }
        for i in 0..n {
            for l in 0..n {
                let (ail, kil) = (a[i * n + l], kk[i * n + l]);
                let src = &a[l * n..(l + 1) * n];
                let a2_row = &mut self.a2[i * n..(i + 1) * n];
                for (d, s) in a2_row.iter_mut().zip(src) {
                    *d += ail * s;
                }
                let ka_row = &mut self.ka[i * n..(i + 1) * n];
                for (d, s) in ka_row.iter_mut().zip(src) {
                    *d += kil * s;
                }
            }
        }
        for i in 0..n {
            for l in 0..n {
                let a2il = self.a2[i * n + l];
                let src = &a[l * n..(l + 1) * n];
                let row = &mut self.a3[i * n..(i + 1) * n];
                for (d, s) in row.iter_mut().zip(src) {
                    *d += a2il * s;
                }
            }
        }
        // W = [[E, 2A], [F, Eᵀ]], E = 2A² − K, F = 2A³ − KA − AK, AK = −(KA)ᵀ.
        self.w.clear();
        self.w.resize(m * m, 0.0);
        let w = &mut self.w;
        for i in 0..n {
            for j in 0..n {
                let e = 2.0 * self.a2[i * n + j] - kk[i * n + j];
                w[i * m + j] = e;
                w[(n + j) * m + (n + i)] = e;
                w[i * m + n + j] = 2.0 * a[i * n + j];
                w[(n + i) * m + j] =
                    2.0 * self.a3[i * n + j] - self.ka[i * n + j] + self.ka[j * n + i];
            }
        }
        // Paige–Van Loan reduction, column by column.
        self.v.resize(n, 0.0);
        for j in 0..n.saturating_sub(1) {
            let kk = j + 1;
            // 1. Householder ⊕ Householder zeroing F[kk+1.., j].
            householder_pair(w, m, n, kk, j, n, &mut self.v, &mut self.s);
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
            householder_pair(w, m, n, kk, j, 0, &mut self.v, &mut self.s);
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
#[allow(clippy::too_many_arguments)]
fn householder_pair(
    w: &mut [f64],
    m: usize,
    n: usize,
    kk: usize,
    col: usize,
    offset: usize,
    v: &mut [f64],
    acc: &mut Vec<f64>,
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
    // Columns before `col` are already reduced: in rows kk.. of both block
    // rows they are zero and stay zero, so the left product skips them.
    let width = m - col;
    acc.clear();
    acc.resize(width, 0.0);
    for block in [0, n] {
        // Left: s = β vᵀ W[rows], then W[rows] −= v sᵀ, row by row.
        acc.iter_mut().for_each(|x| *x = 0.0);
        for (i, vi) in v.iter().enumerate() {
            let r = block + kk + i;
            let row = &w[r * m + col..(r + 1) * m];
            for (a, x) in acc.iter_mut().zip(row) {
                *a += vi * x;
            }
        }
        acc.iter_mut().for_each(|x| *x *= beta);
        for (i, vi) in v.iter().enumerate() {
            let r = block + kk + i;
            let row = &mut w[r * m + col..(r + 1) * m];
            for (x, a) in row.iter_mut().zip(acc.iter()) {
                *x -= vi * a;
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
