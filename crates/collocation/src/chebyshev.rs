//! Chebyshev–Gauss–Lobatto nodes on [0, 1] and their differentiation
//! matrices up to the fourth derivative.

use faer::Mat;
use std::f64::consts::PI;

/// Nodes x_k = sin²(πk / 2N), k = 0..=N, on [0, 1]: x_0 = 0 (top),
/// x_N = 1 (bottom), clustered at both ends.
///
/// The sine form is the Chebyshev point (1 − cos(πk/N))/2 without the
/// cancellation of 1 − cos near the top.
pub fn nodes(n: usize) -> Vec<f64> {
    (0..=n)
        .map(|k| (PI * k as f64 / (2 * n) as f64).sin().powi(2))
        .collect()
}

/// Differentiation matrices D⁽¹⁾ … D⁽⁴⁾ on the nodes of [`nodes`]`(n)`:
/// (D⁽ᵐ⁾ f)_i is the m-th derivative in x of the degree-N interpolant of f
/// at x_i.
///
/// Welfert's recursion (Weideman & Reddy, ACM TOMS 26, 2000, `chebdif`):
/// D⁽ᵐ⁾_ij = m/(t_i − t_j) · (c_i/c_j · D⁽ᵐ⁻¹⁾_ii − D⁽ᵐ⁻¹⁾_ij) for i ≠ j,
/// with t_i − t_j from a product of sines (no cancellation) and each
/// diagonal the negative sum of its row (exact on constants). The map
/// x = (1 − t)/2 gives d/dx = −2 d/dt.
pub fn differentiation(n: usize) -> [Mat<f64>; 4] {
    let np = n + 1;
    let half = PI / (2 * n) as f64;
    // t_i − t_j with t_k = cos(πk/N) = 2 sin(π(j + i)/2N) sin(π(j − i)/2N),
    // tabulated once (the same values as computed in place: the sines took
    // a sixth of the model's build time when evaluated for each m).
    let sin_half = |k: f64| (half * k).sin();
    let sum: Vec<f64> = (0..2 * np).map(|k| sin_half(k as f64)).collect();
    let diff: Vec<f64> = (0..2 * np).map(|k| sin_half(k as f64 - n as f64)).collect();
    let table: Vec<f64> = (0..np * np)
        .map(|k| {
            let (i, j) = (k / np, k % np);
            2.0 * sum[i + j] * diff[j + n - i]
        })
        .collect();
    let dt = |i: usize, j: usize| table[i * np + j];
    let c = |k: usize| {
        let w = if k == 0 || k == n { 2.0 } else { 1.0 };
        if k.is_multiple_of(2) { w } else { -w }
    };
    let mut prev = Mat::<f64>::identity(np, np);
    let mut out: Vec<Mat<f64>> = Vec::with_capacity(4);
    for m in 1..=4 {
        let mut d = Mat::<f64>::zeros(np, np);
        for i in 0..np {
            let mut row_sum = 0.0;
            for j in 0..np {
                if i != j {
                    let v = m as f64 / dt(i, j) * (c(i) / c(j) * prev[(i, i)] - prev[(i, j)]);
                    d[(i, j)] = v;
                    row_sum += v;
                }
            }
            d[(i, i)] = -row_sum;
        }
        out.push(d.clone());
        prev = d;
    }
    // From t ∈ [−1, 1] to x = (1 − t)/2 ∈ [0, 1]: d^m/dx^m = (−2)^m d^m/dt^m.
    let mut it = out.into_iter().enumerate().map(|(k, mut d)| {
        let s = (-2.0_f64).powi(k as i32 + 1);
        for j in 0..np {
            for i in 0..np {
                d[(i, j)] *= s;
            }
        }
        d
    });
    let mut next = || it.next().expect("four matrices");
    [next(), next(), next(), next()]
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Exact on polynomials of degree ≤ N: derivatives of x⁵ (closed form).
    #[test]
    fn derivatives_of_a_polynomial_are_exact() {
        let n = 16;
        let x = nodes(n);
        let d = differentiation(n);
        let f: Vec<f64> = x.iter().map(|v| v.powi(5)).collect();
        let exact = [
            |x: f64| 5.0 * x.powi(4),
            |x: f64| 20.0 * x.powi(3),
            |x: f64| 60.0 * x * x,
            |x: f64| 120.0 * x,
        ];
        for (m, dm) in d.iter().enumerate() {
            // Rounding: a few ulps of the row sums, which grow like N^2m.
            let tol = 1e-13 * dm.norm_max() * (n + 1) as f64;
            for i in 0..=n {
                let v: f64 = (0..=n).map(|j| dm[(i, j)] * f[j]).sum();
                let e = exact[m](x[i]);
                assert!((v - e).abs() < tol, "m={} i={i}: {v} vs {e}", m + 1);
            }
        }
    }

    /// Spectral accuracy on sin(3x): fourth derivative 81 sin(3x).
    #[test]
    fn fourth_derivative_of_a_sine_is_spectral() {
        let n = 32;
        let x = nodes(n);
        let d = differentiation(n);
        let f: Vec<f64> = x.iter().map(|v| (3.0 * v).sin()).collect();
        for i in 0..=n {
            let v: f64 = (0..=n).map(|j| d[3][(i, j)] * f[j]).sum();
            // Rounding dominates near the ends (D⁽⁴⁾ ~ N⁸): 1e-6 of 81.
            assert!((v - 81.0 * (3.0 * x[i]).sin()).abs() < 1e-4, "i={i}: {v}");
        }
    }
}
