//! Chebyshev points and spectral integration on one segment
//! (docs/model.md §15).
//!
//! On a segment [a, b] (length h, local variable t ∈ [−1, 1],
//! x = a + h (1 + t)/2) the unknowns are the values v_k = w''''(x_k) at the
//! n Chebyshev points of the second kind (zeros of U_n) and four coefficients c_0 … c_3 of
//! a cubic. v is interpolated by its polynomial of degree n − 1 and
//! integrated exactly in Chebyshev coefficients (Clenshaw–Curtis), so
//!
//! ```text
//!     w⁽ᵐ⁾(x) = (J^{4−m} v)(x) + Σ_k c_k p_k⁽ᵐ⁾(x),   p_k(x) = (h/2)^k T_k(t),
//! ```
//!
//! J the indefinite integral from a. w is a polynomial of degree n + 3.
//! Every matrix here is bounded: the integrals shrink the high Chebyshev
//! coefficients instead of amplifying them as differentiation does (no
//! N^{2m} growth), and the scaled cubic basis has derivatives of order one
//! for any h ≤ 1.

use faer::Mat;
use faer::linalg::solvers::Solve;
use pipedyn_numeric::faer_call;
use std::f64::consts::PI;

/// The spectral-integration basis of one segment: the rows that give
/// w⁽ᵐ⁾ at the nodes and at the two ends from the unknowns
/// (v_0 … v_{n−1}, c_0 … c_3).
#[derive(Clone, Debug)]
pub(crate) struct SegmentBasis {
    /// Nodes x_k, increasing, strictly inside the segment.
    pub nodes: Vec<f64>,
    /// `at_nodes[m]`: n × (n + 4), row k gives w⁽ᵐ⁾(x_k), m = 0 … 4.
    pub at_nodes: [Mat<f64>; 5],
    /// `at_left[m]`: w⁽ᵐ⁾(a), m = 0 … 3 (the integrals vanish there).
    pub at_left: [Vec<f64>; 4],
    /// `at_right[m]`: w⁽ᵐ⁾(b), m = 0 … 3.
    pub at_right: [Vec<f64>; 4],
}

impl SegmentBasis {
    /// The basis of [a, b] with `n` nodes (n ≥ 2).
    pub fn new(a: f64, b: f64, n: usize) -> Self {
        let h = b - a;
        let half = 0.5 * h;
        // Chebyshev points of the second kind (zeros of U_n): θ_k = π(k + 1)/(n + 1).
        let theta: Vec<f64> = (0..n)
            .map(|k| PI * (k + 1) as f64 / (n + 1) as f64)
            .collect();
        // x = a + h (1 − cos θ)/2 = a + h sin²(θ/2): no cancellation near a.
        let nodes: Vec<f64> = theta
            .iter()
            .map(|&t| a + h * (0.5 * t).sin().powi(2))
            .collect();
        let t_nodes: Vec<f64> = theta.iter().map(|&t| -t.cos()).collect();
        // T_j(t_k) = T_j(−cos θ_k) = (−1)^j cos(jθ_k), j ≤ n + 3, tabulated.
        let table: Vec<f64> = (0..(n + 4) * n)
            .map(|idx| {
                let (j, k) = (idx / n, idx % n);
                let c = (j as f64 * theta[k]).cos();
                if j % 2 == 0 { c } else { -c }
            })
            .collect();
        let cheb = |j: usize, k: usize| table[j * n + k];
        // Values → Chebyshev coefficients of the degree n − 1 interpolant:
        // the inverse of the (well-conditioned) matrix T_j(t_k).
        let vandermonde = Mat::from_fn(n, n, |k, j| cheb(j, k));
        let coef = faer_call(|| {
            vandermonde
                .partial_piv_lu()
                .solve(Mat::<f64>::identity(n, n))
        });
        // integrals[q]: coefficients (length n + q) of J^q v, J in x.
        let mut integrals = vec![coef];
        for _ in 0..4 {
            let prev = integrals.last().expect("at least one");
            let next = integrate(prev, half);
            integrals.push(next);
        }
        let width = n + 4;
        // Row r: Σ_j T_j(t_r) poly[j, ·] (the cubic columns filled below).
        let eval_rows = |poly: &Mat<f64>| -> Mat<f64> {
            Mat::from_fn(n, width, |r, col| {
                if col >= n {
                    return 0.0;
                }
                (0..poly.nrows()).map(|j| cheb(j, r) * poly[(j, col)]).sum()
            })
        };
        let identity_rows = Mat::from_fn(n, width, |r, c| f64::from(u8::from(r == c)));
        let mut at_nodes: [Mat<f64>; 5] = std::array::from_fn(|_| Mat::zeros(0, 0));
        for (m, slot) in at_nodes.iter_mut().enumerate() {
            *slot = if m == 4 {
                identity_rows.clone()
            } else {
                let mut rows = eval_rows(&integrals[4 - m]);
                for (r, &t) in t_nodes.iter().enumerate() {
                    for k in 0..4 {
                        rows[(r, n + k)] = cubic_derivative(k, m, t, half);
                    }
                }
                rows
            };
        }
        let end_row = |m: usize, t: f64| -> Vec<f64> {
            let mut row = vec![0.0; width];
            if t > 0.0 {
                // T_j(1) = 1: the definite integral is the coefficient sum.
                let poly = &integrals[4 - m];
                for (col, r) in row.iter_mut().enumerate().take(n) {
                    *r = (0..poly.nrows()).map(|j| poly[(j, col)]).sum();
                }
            }
            for k in 0..4 {
                row[n + k] = cubic_derivative(k, m, t, half);
            }
            row
        };
        Self {
            nodes,
            at_nodes,
            at_left: std::array::from_fn(|m| end_row(m, -1.0)),
            at_right: std::array::from_fn(|m| end_row(m, 1.0)),
        }
    }

    /// Number of nodes n.
    pub fn len(&self) -> usize {
        self.nodes.len()
    }
}

/// Coefficients of ∫_a^x p (x = a + h(1 + t)/2, `half` = h/2) from those of
/// p: ∫T_0 = T_1, ∫T_1 = T_2/4, ∫T_j = T_{j+1}/(2(j+1)) − T_{j−1}/(2(j−1)),
/// the constant chosen so that the integral vanishes at t = −1. Columns are
/// the unknowns; one more row than `p`.
fn integrate(p: &Mat<f64>, half: f64) -> Mat<f64> {
    let (d, cols) = (p.nrows(), p.ncols());
    let a = |j: usize, c: usize| if j < d { p[(j, c)] } else { 0.0 };
    let mut out = Mat::<f64>::zeros(d + 1, cols);
    for c in 0..cols {
        for j in 1..=d {
            let lower = if j == 1 { 2.0 * a(0, c) } else { a(j - 1, c) };
            out[(j, c)] = half * (lower - a(j + 1, c)) / (2.0 * j as f64);
        }
        // Value at t = −1: Σ_j b_j (−1)^j = 0.
        let at_minus_one: f64 = (1..=d)
            .map(|j| {
                if j % 2 == 0 {
                    out[(j, c)]
                } else {
                    -out[(j, c)]
                }
            })
            .sum();
        out[(0, c)] = -at_minus_one;
    }
    out
}

/// p_k⁽ᵐ⁾ at local t for p_k(x) = (h/2)^k T_k(t): (h/2)^{k−m} T_k⁽ᵐ⁾(t)
/// (zero for m > k), k ≤ 3, m ≤ 3.
fn cubic_derivative(k: usize, m: usize, t: f64, half: f64) -> f64 {
    if m > k {
        return 0.0;
    }
    let d = match (k, m) {
        (0, 0) => 1.0,
        (1, 0) => t,
        (1, 1) => 1.0,
        (2, 0) => 2.0 * t * t - 1.0,
        (2, 1) => 4.0 * t,
        (2, 2) => 4.0,
        (3, 0) => (4.0 * t * t - 3.0) * t,
        (3, 1) => 12.0 * t * t - 3.0,
        (3, 2) => 24.0 * t,
        _ => 24.0,
    };
    d * half.powi((k - m) as i32)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// v = w'''' of w = sin(3x) + x³ − x on [0.2, 0.9]: the rows reproduce
    /// w⁽ᵐ⁾ at the nodes and ends once the cubic is fitted at a (the
    /// integrals vanish there), spectrally (closed form).
    #[test]
    fn integration_rows_reproduce_a_smooth_function() {
        let (a, b, n) = (0.2, 0.9, 20);
        let basis = SegmentBasis::new(a, b, n);
        let w = |m: usize, x: f64| -> f64 {
            let s = 3.0_f64.powi(m as i32)
                * match m % 4 {
                    0 => (3.0 * x).sin(),
                    1 => (3.0 * x).cos(),
                    2 => -(3.0 * x).sin(),
                    _ => -(3.0 * x).cos(),
                };
            s + match m {
                0 => x * x * x - x,
                1 => 3.0 * x * x - 1.0,
                2 => 6.0 * x,
                3 => 6.0,
                _ => 0.0,
            }
        };
        let half = 0.5 * (b - a);
        // Cubic coefficients from w⁽ᵐ⁾(a), m = 0 … 3 (upper triangular).
        let mut c = [0.0; 4];
        for k in (0..4).rev() {
            let m = k;
            let mut r = w(m, a);
            for (j, cj) in c.iter().enumerate().skip(k + 1) {
                r -= cj * cubic_derivative(j, m, -1.0, half);
            }
            c[k] = r / cubic_derivative(k, m, -1.0, half);
        }
        let u: Vec<f64> = basis.nodes.iter().map(|&x| w(4, x)).chain(c).collect();
        for m in 0..5 {
            for (k, &x) in basis.nodes.iter().enumerate() {
                let row = basis.at_nodes[m].row(k);
                let got: f64 = (0..n + 4).map(|j| row[j] * u[j]).sum();
                assert!((got - w(m, x)).abs() < 1e-13, "m={m} x={x}: {got}");
            }
        }
        for m in 0..4 {
            let got: f64 = basis.at_right[m].iter().zip(&u).map(|(r, v)| r * v).sum();
            assert!((got - w(m, b)).abs() < 1e-13, "m={m} at b: {got}");
            let got: f64 = basis.at_left[m].iter().zip(&u).map(|(r, v)| r * v).sum();
            assert!((got - w(m, a)).abs() < 1e-13, "m={m} at a: {got}");
        }
    }
}
