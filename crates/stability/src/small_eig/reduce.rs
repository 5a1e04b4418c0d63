//! Reduction to upper Hessenberg form for [`super::SmallEigen`]: stabilized
//! elimination with its growth measured, and Householder reflections for
//! the redo (see the parent module).

/// Reduction to upper Hessenberg form by stabilized elementary
/// similarity transformations (EISPACK `elmhes`: Gaussian elimination
/// with partial pivoting, L⁻¹AL), in place (row-major `a`), the entries
/// below the subdiagonal set to zero. `y` is workspace (resized to n).
///
/// Returns the growth: the largest |entry| met (the pivots and the
/// result) over the Frobenius norm of the input, which bounds every entry
/// of every orthogonally similar matrix (so Householder's growth is at most
/// 1); 0 for a zero matrix, NaN if an entry is not finite.
pub(super) fn elmhes(n: usize, a: &mut [f64], y: &mut Vec<f64>) -> f64 {
    if !a.iter().all(|v| v.is_finite()) {
        return f64::NAN;
    }
    let mut big = a.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
    if big == 0.0 {
        return 0.0;
    }
    // ‖A‖_F scaled by the largest entry, so that it cannot overflow.
    let a0 = big * a.iter().map(|v| (v / big).powi(2)).sum::<f64>().sqrt();
    if n < 3 {
        return big / a0;
    }
    y.clear();
    y.resize(n, 0.0);
    for m in 1..n - 1 {
        // Pivot: the largest |a[i][m − 1]|, i ≥ m.
        let mut piv = m;
        let mut x = 0.0_f64;
        for i in m..n {
            let v = a[i * n + m - 1];
            if v.abs() > x.abs() {
                x = v;
                piv = i;
            }
        }
        big = big.max(x.abs());
        if piv != m {
            for j in m - 1..n {
                a.swap(piv * n + j, m * n + j);
            }
            for j in 0..n {
                a.swap(j * n + piv, j * n + m);
            }
        }
        if x == 0.0 {
            continue;
        }
        // L⁻¹A: row i −= y_i row m (i > m), y_i = a[i][m − 1]/x, |y_i| ≤ 1.
        let (upper, lower) = a.split_at_mut((m + 1) * n);
        let pivot_row = &upper[m * n + m..(m + 1) * n];
        for (i, row) in lower.chunks_exact_mut(n).enumerate() {
            let yi = row[m - 1] / x;
            y[m + 1 + i] = yi;
            row[m - 1] = 0.0;
            if yi != 0.0 {
                for (v, p) in row[m..].iter_mut().zip(pivot_row) {
                    *v -= yi * p;
                }
            }
        }
        // (L⁻¹A)L: column m += Σ_i y_i column i, a dot product per row.
        let yv = &y[m + 1..n];
        for row in a.chunks_exact_mut(n) {
            let seg = &row[m + 1..n];
            let mut acc = [0.0_f64; 4];
            let mut chunks = seg.chunks_exact(4);
            let mut ys = yv.chunks_exact(4);
            for (c, w) in (&mut chunks).zip(&mut ys) {
                acc[0] += w[0] * c[0];
                acc[1] += w[1] * c[1];
                acc[2] += w[2] * c[2];
                acc[3] += w[3] * c[3];
            }
            let mut tail = 0.0;
            for (c, w) in chunks.remainder().iter().zip(ys.remainder()) {
                tail += w * c;
            }
            row[m] += ((acc[0] + acc[1]) + (acc[2] + acc[3])) + tail;
        }
    }
    let h = a.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
    if !h.is_finite() {
        return f64::NAN;
    }
    big.max(h) / a0
}

/// Householder similarity reduction to upper Hessenberg form, in place
/// (row-major `a`). `acc` is workspace (resized to n).
///
/// The left product (I − u uᵀ/h) A is formed row by row (fᵀ = uᵀA
/// accumulated over the rows, then each row updated), so every inner loop
/// runs over one contiguous row; the sums are taken in the same order as
/// EISPACK's column loop, so the result is the same to the bit.
pub(super) fn orthes(n: usize, a: &mut [f64], ort: &mut [f64], acc: &mut Vec<f64>) {
    if n < 3 {
        return;
    }
    acc.clear();
    acc.resize(n, 0.0);
    for m in 1..n - 1 {
        let mut scale = 0.0;
        for i in m..n {
            scale += a[i * n + m - 1].abs();
        }
        if scale == 0.0 {
            continue;
        }
        let mut h = 0.0;
        for i in (m..n).rev() {
            ort[i] = a[i * n + m - 1] / scale;
            h += ort[i] * ort[i];
        }
        let g = if ort[m] > 0.0 { -h.sqrt() } else { h.sqrt() };
        h -= ort[m] * g;
        ort[m] -= g;
        // (I − u uᵀ/h) A on columns m.., then A (I − u uᵀ/h) on all rows.
        let f = &mut acc[m..n];
        f.iter_mut().for_each(|x| *x = 0.0);
        // fᵀ = uᵀA four rows per pass over f: each f_j still adds the rows
        // in ascending order (the same to the bit), with a quarter of the
        // loads and stores of f.
        let mut i = m;
        while i + 4 <= n {
            let (u0, u1, u2, u3) = (ort[i], ort[i + 1], ort[i + 2], ort[i + 3]);
            let r0 = &a[i * n + m..(i + 1) * n];
            let r1 = &a[(i + 1) * n + m..(i + 2) * n];
            let r2 = &a[(i + 2) * n + m..(i + 3) * n];
            let r3 = &a[(i + 3) * n + m..(i + 4) * n];
            for ((((fj, x0), x1), x2), x3) in f.iter_mut().zip(r0).zip(r1).zip(r2).zip(r3) {
                let mut t = *fj;
                t += u0 * x0;
                t += u1 * x1;
                t += u2 * x2;
                t += u3 * x3;
                *fj = t;
            }
            i += 4;
        }
        for (i, &u) in ort.iter().enumerate().take(n).skip(i) {
            let row = &a[i * n + m..(i + 1) * n];
            for (fj, x) in f.iter_mut().zip(row) {
                *fj += u * x;
            }
        }
        f.iter_mut().for_each(|x| *x /= h);
        for (i, &u) in ort.iter().enumerate().take(n).skip(m) {
            let row = &mut a[i * n + m..(i + 1) * n];
            for (x, fj) in row.iter_mut().zip(f.iter()) {
                *x -= fj * u;
            }
        }
        let u = &ort[m..n];
        // Four rows at a time: one row's dot product is a chain of
        // dependent additions (latency bound); four independent chains
        // keep the adder busy. Each row's sum keeps its order, so the
        // result is the same to the bit.
        let mut quads = a.chunks_exact_mut(4 * n);
        for quad in &mut quads {
            let (r0, rest) = quad.split_at_mut(n);
            let (r1, rest) = rest.split_at_mut(n);
            let (r2, r3) = rest.split_at_mut(n);
            let (s0, s1, s2, s3) = (&mut r0[m..n], &mut r1[m..n], &mut r2[m..n], &mut r3[m..n]);
            let (mut f0, mut f1, mut f2, mut f3) = (0.0, 0.0, 0.0, 0.0);
            for ((((uj, x0), x1), x2), x3) in u.iter().zip(&*s0).zip(&*s1).zip(&*s2).zip(&*s3) {
                f0 += uj * x0;
                f1 += uj * x1;
                f2 += uj * x2;
                f3 += uj * x3;
            }
            let (f0, f1, f2, f3) = (f0 / h, f1 / h, f2 / h, f3 / h);
            for ((((uj, x0), x1), x2), x3) in u
                .iter()
                .zip(s0.iter_mut())
                .zip(s1.iter_mut())
                .zip(s2.iter_mut())
                .zip(s3.iter_mut())
            {
                *x0 -= f0 * uj;
                *x1 -= f1 * uj;
                *x2 -= f2 * uj;
                *x3 -= f3 * uj;
            }
        }
        for row in quads.into_remainder().chunks_exact_mut(n) {
            let seg = &mut row[m..n];
            let mut f = 0.0;
            for (x, uj) in seg.iter().zip(u) {
                f += uj * x;
            }
            f /= h;
            for (x, uj) in seg.iter_mut().zip(u) {
                *x -= f * uj;
            }
        }
        a[m * n + m - 1] = scale * g;
        for i in m + 1..n {
            a[i * n + m - 1] = 0.0;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The growth measure on a matrix with a closed form: column 0 all ones
    /// below row 0 (every multiplier is 1) and row 0 = (0, c, …, c). The
    /// first step adds all later columns into column 1, so a₀₁ becomes
    /// (n − 1)c, against ‖A‖_F = √((n − 1)(1 + c²)).
    #[test]
    fn elimination_growth_has_the_closed_form() {
        let (n, c) = (30, 3.0);
        let mut a = vec![0.0; n * n];
        for i in 1..n {
            a[i * n] = 1.0;
        }
        a[1..n].fill(c);
        let fro = ((n - 1) as f64 * (1.0 + c * c)).sqrt();
        let a_copy = a.clone();
        let mut y = Vec::new();
        let g = elmhes(n, &mut a, &mut y);
        let expected = (n - 1) as f64 * c / fro;
        assert!((g - expected).abs() < 1e-12 * expected, "{g} vs {expected}");
        assert!(elmhes(2, &mut [f64::NAN, 0.0, 0.0, 1.0], &mut y).is_nan());
        // Entries near the top of the range: the norm must not overflow.
        let mut huge = vec![0.0; n * n];
        for (k, v) in a_copy.iter().enumerate() {
            huge[k] = v * 1e300;
        }
        let g_huge = elmhes(n, &mut huge, &mut y);
        assert!((g_huge - expected).abs() < 1e-12 * expected, "{g_huge}");
    }
}
