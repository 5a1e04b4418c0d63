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

mod hqr;
mod reduce;

use hqr::hqr;
use reduce::{elmhes, orthes};

/// Largest order handled here (2 × 96 collocation points, 2 × 100 modes);
/// faer's blocked algorithms take larger matrices.
pub const SMALL_EIG_MAX: usize = 200;

/// Reusable workspace for [`SmallEigen::eigenvalues`].
#[derive(Clone, Debug, Default)]
pub struct SmallEigen {
    a: Vec<f64>,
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
        self.reduce(n, &entry, ELMHES_MAX_GROWTH);
        hqr(n, &mut self.a, wr, wi)
    }

    /// Stores the matrix row-major and reduces it to Hessenberg form:
    /// elimination first (half the flops of Householder); if it grew the
    /// entries past `max_growth`, the matrix is stored again from `entry`
    /// and reduced by Householder. Returns true if Householder was used.
    fn reduce(&mut self, n: usize, entry: &impl Fn(usize, usize) -> f64, max_growth: f64) -> bool {
        self.store(n, entry);
        let growth = elmhes(n, &mut self.a, &mut self.acc);
        if growth <= max_growth {
            return false;
        }
        // Also taken for NaN: a non-finite input goes to Householder and
        // then to hqr, which reports non-convergence as before.
        self.store(n, entry);
        self.ort.clear();
        self.ort.resize(n, 0.0);
        orthes(n, &mut self.a, &mut self.ort, &mut self.acc);
        true
    }

    /// The n × n matrix of `entry`, row-major, into the workspace.
    fn store(&mut self, n: usize, entry: &impl Fn(usize, usize) -> f64) {
        self.a.clear();
        self.a.resize(n * n, 0.0);
        for i in 0..n {
            for j in 0..n {
                self.a[i * n + j] = entry(i, j);
            }
        }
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
                let householder = solver.reduce(n, &|i, j| m[(i, j)], limit);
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
