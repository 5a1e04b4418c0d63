//! The companion-form QEPs of the default case, dumped for the NumPy
//! baseline.

use super::*;

/// Writes `matrices_N.json` for each N_W: K and C of `model.system(4)` of
/// the default case, α = √‖K‖_max, the companion [[0, I], [−K/α², −C/α]]
/// (the operations of `QepSolver::linearize`, mass = I) and pipedyn's own
/// frequencies at that point, all row-major.
pub(super) fn dump_matrices(dir: &Path) -> Result<(), String> {
    for n in ORDERS {
        let case = Case::default_case()
            .with_override("solver.modes", &n.to_string())
            .map_err(|e| e.to_string())?;
        let model = case.model().map_err(|e| e.to_string())?;
        let sys = model.system(GAMMA_L);
        for i in 0..n {
            for j in 0..n {
                if sys.mass[(i, j)] != if i == j { 1.0 } else { 0.0 } {
                    return Err(format!("N_W = {n}: the mass matrix is not the identity"));
                }
            }
        }
        let rows = |m: &dyn Fn(usize, usize) -> f64, size: usize| -> Vec<Vec<f64>> {
            (0..size)
                .map(|i| (0..size).map(|j| m(i, j)).collect())
                .collect()
        };
        let k = rows(&|i, j| sys.stiffness[(i, j)], n);
        let c = rows(&|i, j| sys.damping[(i, j)], n);
        let k_norm = k.iter().flatten().fold(0.0_f64, |m, v| m.max(v.abs()));
        let alpha = if k_norm > 0.0 { k_norm.sqrt() } else { 1.0 };
        let (sk, sc) = (1.0 / (alpha * alpha), 1.0 / alpha);
        let companion = rows(
            &|i, j| match (i < n, j < n) {
                (true, true) => 0.0,
                (true, false) => {
                    if j - n == i {
                        1.0
                    } else {
                        0.0
                    }
                }
                (false, true) => -k[i - n][j] * sk,
                (false, false) => -c[i - n][j - n] * sc,
            },
            2 * n,
        );
        let freqs: Vec<ComplexFrequency> = QepSolver::new(n)
            .frequencies(&sys)
            .map_err(|e| format!("N_W = {n}: {e}"))?;
        let doc = json!({
            "n": n,
            "gamma_l": GAMMA_L,
            "case": "default case (fixtures/fu2025.toml), solver.modes = n",
            "alpha": alpha,
            "stiffness": k,
            "damping": c,
            "companion": companion,
            "frequencies": freqs.iter().map(|w| [w.re, w.im]).collect::<Vec<_>>(),
        });
        let path = dir.join(format!("matrices_{n}.json"));
        std::fs::write(&path, doc.to_string())
            .map_err(|e| format!("writing {}: {e}", path.display()))?;
    }
    Ok(())
}
