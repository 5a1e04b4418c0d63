//! Eigenvalues of small dense real matrices, without eigenvectors.
//!
//! Reduction to Hessenberg form, then the Francis double-shift QR
//! iteration restricted to the active block (EISPACK `hqr`; Wilkinson &
//! Reinsch, *Handbook for Automatic Computation* II, 1971).
//!
//! The reduction is by stabilized elementary similarities (EISPACK
//! `elmhes`: Gaussian elimination with row and column interchanges,
//! multipliers |y| ≤ 1), which takes 5n³/3 flops against Householder's
//! 10n³/3. Its backward error is that of Householder times the growth of
//! the entries (Wilkinson, *The Algebraic Eigenvalue Problem*, 1965, §6.8);
//! growth is rare but possible, so it is measured on every reduction. If
//! the largest entry met exceeds [`ELMHES_MAX_GROWTH`] times the input's
//! Frobenius norm (which bounds every entry that Householder can produce),
//! the reduction is redone from a saved copy by Householder reflections
//! (EISPACK `orthes`), whose backward error is bounded without condition.
//!
//! For the 2N × 2N companion matrices of N_W ≤ 20 this is several times
//! faster than faer's general eigensolver, whose cost at that size is
//! dominated by per-reflector overhead (see docs/benchmarks.md,
//! docs/benchmarks-by-hand.md); it stays faster up to order 188 at least
//! (the collocation companion at 48 points, order 88: 0.79 against faer's
//! 1.66 ms of CPU time). Larger matrices, and any case where the iteration
//! does not converge, go to faer.

/// Largest order handled here (2 × 96 collocation points, 2 × 100 modes);
/// faer's blocked algorithms take larger matrices.
pub const SMALL_EIG_MAX: usize = 200;

/// Reusable workspace for [`SmallEigen::eigenvalues`].
#[derive(Clone, Debug, Default)]
pub struct SmallEigen {
    a: Vec<f64>,
    backup: Vec<f64>,
    ort: Vec<f64>,
    acc: Vec<f64>,
}

impl SmallEigen {
    /// Eigenvalues of the n × n matrix given column by column through
    /// `entry(i, j)`, written to `wr`, `wi` (real and imaginary parts, in no
    /// particular order). Returns `false` if the QR iteration did not
    /// converge, leaving `wr`, `wi` unspecified.
    pub fn eigenvalues(
        &mut self,
        n: usize,
        entry: impl Fn(usize, usize) -> f64,
        wr: &mut [f64],
        wi: &mut [f64],
    ) -> bool {
        self.a.clear();
        self.a.resize(n * n, 0.0);
        self.ort.clear();
        self.ort.resize(n, 0.0);
        for i in 0..n {
            for j in 0..n {
                self.a[i * n + j] = entry(i, j);
            }
        }
        self.reduce(n, ELMHES_MAX_GROWTH);
        hqr(n, &mut self.a, wr, wi)
    }

    /// Reduces the stored matrix to Hessenberg form: elimination first
    /// (half the flops of Householder); if it grew the entries past
    /// `max_growth`, again from the saved copy by Householder. Returns
    /// true if Householder was used.
    fn reduce(&mut self, n: usize, max_growth: f64) -> bool {
        self.backup.clone_from(&self.a);
        let growth = elmhes(n, &mut self.a, &mut self.acc);
        if growth <= max_growth {
            return false;
        }
        // Also taken for NaN: a non-finite input goes to Householder and
        // then to hqr, which reports non-convergence as before.
        self.a.clone_from(&self.backup);
        orthes(n, &mut self.a, &mut self.ort, &mut self.acc);
        true
    }
}

/// Eigenvalues of an upper Hessenberg matrix (row-major, overwritten).
/// Returns `false` on non-convergence.
pub fn hessenberg_eigenvalues(n: usize, a: &mut [f64], wr: &mut [f64], wi: &mut [f64]) -> bool {
    hqr(n, a, wr, wi)
}

/// Largest accepted growth of the elimination: the largest entry it meets
/// over the input's Frobenius norm (at most 1 for Householder). Its
/// backward error is then at most about 16 times Householder's bound, one
/// digit; past it the reduction is redone by Householder.
pub const ELMHES_MAX_GROWTH: f64 = 16.0;

/// Reduction to upper Hessenberg form by stabilized elementary
/// similarity transformations (EISPACK `elmhes`: Gaussian elimination
/// with partial pivoting, L⁻¹AL), in place (row-major `a`), the entries
/// below the subdiagonal set to zero. `y` is workspace (resized to n).
///
/// Returns the growth: the largest |entry| met (the pivots and the
/// result) over the Frobenius norm of the input, which bounds every entry
/// of every orthogonally similar matrix (so Householder's growth is at most
/// 1); 0 for a zero matrix, NaN if an entry is not finite.
fn elmhes(n: usize, a: &mut [f64], y: &mut Vec<f64>) -> f64 {
    let mut big = a.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
    if !(big.is_finite() && a.iter().all(|v| v.is_finite())) {
        return f64::NAN;
    }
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
fn orthes(n: usize, a: &mut [f64], ort: &mut [f64], acc: &mut Vec<f64>) {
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

/// Francis double-shift QR on an upper Hessenberg matrix (row-major),
/// eigenvalues only. Returns `false` on non-convergence.
fn hqr(n: usize, a: &mut [f64], wr: &mut [f64], wi: &mut [f64]) -> bool {
    let at = |i: usize, j: usize| i * n + j;
    let mut anorm = 0.0;
    for i in 0..n {
        for j in i.saturating_sub(1)..n {
            anorm += a[at(i, j)].abs();
        }
    }
    if n == 0 {
        return true;
    }
    let mut nn = n as isize - 1;
    let mut t = 0.0;
    while nn >= 0 {
        let mut its = 0;
        loop {
            let nu = nn as usize;
            // Look for a single small subdiagonal element.
            let mut l = nu;
            while l >= 1 {
                let mut s = a[at(l - 1, l - 1)].abs() + a[at(l, l)].abs();
                if s == 0.0 {
                    s = anorm;
                }
                if a[at(l, l - 1)].abs() + s == s {
                    a[at(l, l - 1)] = 0.0;
                    break;
                }
                l -= 1;
            }
            let mut x = a[at(nu, nu)];
            if l == nu {
                wr[nu] = x + t;
                wi[nu] = 0.0;
                nn -= 1;
                break;
            }
            let mut y = a[at(nu - 1, nu - 1)];
            let mut w = a[at(nu, nu - 1)] * a[at(nu - 1, nu)];
            if l == nu - 1 {
                let p = 0.5 * (y - x);
                let q = p * p + w;
                let mut z = q.abs().sqrt();
                x += t;
                if q >= 0.0 {
                    z = p + z.copysign(p);
                    wr[nu - 1] = x + z;
                    wr[nu] = if z != 0.0 { x - w / z } else { x + z };
                    wi[nu - 1] = 0.0;
                    wi[nu] = 0.0;
                } else {
                    wr[nu - 1] = x + p;
                    wr[nu] = x + p;
                    wi[nu - 1] = -z;
                    wi[nu] = z;
                }
                nn -= 2;
                break;
            }
            if its == 60 {
                return false;
            }
            if its == 10 || its == 20 || its == 40 {
                // Exceptional shift.
                t += x;
                for i in 0..=nu {
                    a[at(i, i)] -= x;
                }
                let s = a[at(nu, nu - 1)].abs() + a[at(nu - 1, nu - 2)].abs();
                x = 0.75 * s;
                y = x;
                w = -0.4375 * s * s;
            }
            its += 1;
            // Look for two consecutive small subdiagonal elements.
            let mut m = nu - 2;
            let (mut p, mut q, mut r);
            loop {
                let z = a[at(m, m)];
                let rr = x - z;
                let ss = y - z;
                p = (rr * ss - w) / a[at(m + 1, m)] + a[at(m, m + 1)];
                q = a[at(m + 1, m + 1)] - z - rr - ss;
                r = a[at(m + 2, m + 1)];
                let s = p.abs() + q.abs() + r.abs();
                p /= s;
                q /= s;
                r /= s;
                if m == l {
                    break;
                }
                let u = a[at(m, m - 1)].abs() * (q.abs() + r.abs());
                let v = p.abs() * (a[at(m - 1, m - 1)].abs() + z.abs() + a[at(m + 1, m + 1)].abs());
                if u + v == v {
                    break;
                }
                m -= 1;
            }
            for i in m + 2..=nu {
                a[at(i, i - 2)] = 0.0;
                if i != m + 2 {
                    a[at(i, i - 3)] = 0.0;
                }
            }
            // Double QR step on rows l..=nu and columns m..=nu.
            let mut k = m;
            while k < nu {
                if k != m {
                    p = a[at(k, k - 1)];
                    q = a[at(k + 1, k - 1)];
                    r = if k != nu - 1 {
                        a[at(k + 2, k - 1)]
                    } else {
                        0.0
                    };
                    x = p.abs() + q.abs() + r.abs();
                    if x != 0.0 {
                        p /= x;
                        q /= x;
                        r /= x;
                    }
                }
                let s = (p * p + q * q + r * r).sqrt().copysign(p);
                if s != 0.0 {
                    if k == m {
                        if l != m {
                            a[at(k, k - 1)] = -a[at(k, k - 1)];
                        }
                    } else {
                        a[at(k, k - 1)] = -s * x;
                    }
                    p += s;
                    x = p / s;
                    y = q / s;
                    let z = r / s;
                    q /= p;
                    r /= p;
                    // Row and column updates over contiguous slices (the
                    // same arithmetic as EISPACK's indexed loops).
                    let (upper, lower) = a.split_at_mut((k + 1) * n);
                    let row0 = &mut upper[k * n + k..k * n + nu + 1];
                    if k != nu - 1 {
                        let (r1, r2) = lower.split_at_mut(n);
                        let (row1, row2) = (&mut r1[k..=nu], &mut r2[k..=nu]);
                        for ((a0, a1), a2) in row0.iter_mut().zip(row1).zip(row2) {
                            let pp = *a0 + q * *a1 + r * *a2;
                            *a2 -= pp * z;
                            *a1 -= pp * y;
                            *a0 -= pp * x;
                        }
                    } else {
                        let row1 = &mut lower[k..=nu];
                        for (a0, a1) in row0.iter_mut().zip(row1) {
                            let pp = *a0 + q * *a1;
                            *a1 -= pp * y;
                            *a0 -= pp * x;
                        }
                    }
                    let mmin = if nu < k + 3 { nu } else { k + 3 };
                    let rows = a[l * n..(mmin + 1) * n].chunks_exact_mut(n);
                    if k != nu - 1 {
                        for row in rows {
                            let s = &mut row[k..k + 3];
                            let pp = x * s[0] + y * s[1] + z * s[2];
                            s[2] -= pp * r;
                            s[1] -= pp * q;
                            s[0] -= pp;
                        }
                    } else {
                        for row in rows {
                            let s = &mut row[k..k + 2];
                            let pp = x * s[0] + y * s[1];
                            s[1] -= pp * q;
                            s[0] -= pp;
                        }
                    }
                }
                k += 1;
            }
            if l >= nu - 1 {
                break;
            }
        }
    }
    true
}

#[cfg(test)]
mod tests {
    use super::*;
    use faer::Mat;

    fn lcg(state: &mut u64) -> f64 {
        *state = state
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (*state >> 11) as f64 / (1u64 << 53) as f64 - 0.5
    }

    fn sorted(mut v: Vec<(f64, f64)>) -> Vec<(f64, f64)> {
        v.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.total_cmp(&b.1)));
        v
    }

    #[test]
    fn matches_faer_on_random_matrices() {
        let mut seed = 7;
        let mut solver = SmallEigen::default();
        for (n, reps) in [
            (1, 20),
            (2, 20),
            (3, 20),
            (5, 20),
            (8, 20),
            (13, 20),
            (20, 20),
            (33, 20),
            (48, 20),
            (90, 4),
            (200, 2),
        ] {
            for _ in 0..reps {
                let m = Mat::from_fn(n, n, |_, _| lcg(&mut seed));
                let (mut wr, mut wi) = (vec![0.0; n], vec![0.0; n]);
                assert!(solver.eigenvalues(n, |i, j| m[(i, j)], &mut wr, &mut wi));
                let ours = sorted(wr.into_iter().zip(wi).collect());
                let theirs = sorted(
                    m.eigenvalues()
                        .unwrap()
                        .into_iter()
                        .map(|c| (c.re, c.im))
                        .collect(),
                );
                // Pair each of ours with the nearest of faer's.
                for (a, b) in &ours {
                    let d = theirs
                        .iter()
                        .map(|(c, e)| (a - c).hypot(b - e))
                        .fold(f64::INFINITY, f64::min);
                    assert!(d < 1e-10 * (n as f64), "n={n}: {a}+{b}i off by {d:e}");
                }
            }
        }
    }

    /// Householder (the fallback) and elimination give the same spectrum
    /// (to rounding) on random matrices; the fallback is forced by a zero
    /// growth limit.
    #[test]
    fn householder_fallback_agrees_with_elimination() {
        let mut seed = 11;
        let mut solver = SmallEigen::default();
        for n in [3, 7, 20, 61] {
            let m = Mat::from_fn(n, n, |_, _| lcg(&mut seed));
            let mut run = |limit: f64| {
                solver.a = (0..n * n).map(|k| m[(k / n, k % n)]).collect();
                solver.ort = vec![0.0; n];
                let householder = solver.reduce(n, limit);
                // Hessenberg either way: nothing below the subdiagonal.
                for i in 2..n {
                    for j in 0..i - 1 {
                        assert_eq!(solver.a[i * n + j], 0.0, "n={n} ({i},{j})");
                    }
                }
                let (mut wr, mut wi) = (vec![0.0; n], vec![0.0; n]);
                assert!(hqr(n, &mut solver.a, &mut wr, &mut wi));
                (householder, sorted(wr.into_iter().zip(wi).collect()))
            };
            let (h0, by_elimination) = run(ELMHES_MAX_GROWTH);
            let (h1, by_householder) = run(0.0);
            assert!(!h0 && h1, "n={n}: paths {h0} {h1}");
            for (a, b) in &by_elimination {
                let d = by_householder
                    .iter()
                    .map(|(c, e)| (a - c).hypot(b - e))
                    .fold(f64::INFINITY, f64::min);
                assert!(d < 1e-11 * n as f64, "n={n}: {a}+{b}i off by {d:e}");
            }
        }
    }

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

    #[test]
    fn exact_spectra() {
        let mut solver = SmallEigen::default();
        // Rotation generator: ±i; diagonal: itself; Jordan-like companion of (x−1)²(x+2).
        let (mut wr, mut wi) = (vec![0.0; 2], vec![0.0; 2]);
        assert!(solver.eigenvalues(2, |i, j| [[0.0, -1.0], [1.0, 0.0]][i][j], &mut wr, &mut wi));
        let mut got: Vec<_> = wi.iter().map(|v| v.abs()).collect();
        got.sort_by(f64::total_cmp);
        assert!(wr.iter().all(|v| v.abs() < 1e-15) && (got[0] - 1.0).abs() < 1e-15);
        let (mut wr, mut wi) = (vec![0.0; 3], vec![0.0; 3]);
        let c = [[0.0, 0.0, -2.0], [1.0, 0.0, 3.0], [0.0, 1.0, 0.0]];
        assert!(solver.eigenvalues(3, |i, j| c[i][j], &mut wr, &mut wi));
        let mut re = wr.clone();
        re.sort_by(f64::total_cmp);
        assert!(
            (re[0] + 2.0).abs() < 1e-12 && (re[1] - 1.0).abs() < 1e-7 && (re[2] - 1.0).abs() < 1e-7
        );
    }
}
