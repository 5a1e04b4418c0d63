//! The GITT assembly stays correct when the modes do not vanish at an end
//! (clamped–free and pinned–free bases): operators against independent
//! formulas with the boundary terms of integration by parts, and the
//! equation of motion's residual for a reconstructed eigenfunction of the
//! single-phase cantilever (γ = 0).

// Index loops mirror the subscripts of the formulas they check.
#![allow(clippy::needless_range_loop)]

use faer::c64;
use pipedyn_eigen::{BeamModes, BoundaryCondition, Clamped, Free, SimplySupported, solve};
use pipedyn_flow::TwoPhaseState;
use pipedyn_numeric::gauss_legendre;
use pipedyn_stability::QepSolver;
use pipedyn_transform::GittOperators;

/// An independent rule: 131 panels of 11 Gauss–Legendre nodes (the
/// assembly uses 20-node panels, one per half-wave).
fn rule() -> (Vec<f64>, Vec<f64>) {
    let (xi, wi) = gauss_legendre(11);
    let panels = 131;
    let h = 1.0 / panels as f64;
    let mut nodes = Vec::new();
    let mut weights = Vec::new();
    for p in 0..panels {
        for (x, w) in xi.iter().zip(&wi) {
            nodes.push(p as f64 * h + 0.5 * h * (x + 1.0));
            weights.push(0.5 * h * w);
        }
    }
    (nodes, weights)
}

fn check_operators(top: &dyn BoundaryCondition, bottom: &dyn BoundaryCondition, n: usize) {
    let modes = solve(top, bottom, n).unwrap();
    let ops = GittOperators::assemble(&modes);
    let (nodes, weights) = rule();
    let d: Vec<Vec<[f64; 5]>> = (0..n)
        .map(|i| nodes.iter().map(|&x| modes.derivatives(i, x)).collect())
        .collect();
    let integral = |f: &dyn Fn(usize) -> f64| -> f64 {
        (0..nodes.len()).map(|k| weights[k] * f(k)).sum::<f64>()
    };
    let end = |i: usize, x: f64| modes.derivatives(i, x);
    let mut nonzero_bracket = 0.0_f64;
    for i in 0..n {
        for j in 0..n {
            let scale = modes.mu()[j].max(1.0).powi(2);
            // A_ij = ∫X̃_iX̃_j'' = [X̃_iX̃_j']₀¹ − ∫X̃_i'X̃_j'.
            let a = end(i, 1.0)[0] * end(j, 1.0)[1]
                - end(i, 0.0)[0] * end(j, 0.0)[1]
                - integral(&|k| d[i][k][1] * d[j][k][1]);
            assert!(
                (ops.a()[(i, j)] - a).abs() < 1e-10 * scale,
                "A[{i},{j}] = {} vs {a}",
                ops.a()[(i, j)]
            );
            // G_ij + G_ji = [X̃_iX̃_j]₀¹.
            let bracket = end(i, 1.0)[0] * end(j, 1.0)[0] - end(i, 0.0)[0] * end(j, 0.0)[0];
            nonzero_bracket = nonzero_bracket.max(bracket.abs());
            let gg = ops.g()[(i, j)] + ops.g()[(j, i)];
            assert!((gg - bracket).abs() < 1e-10 * scale, "G sym part [{i},{j}]");
            // B_ij + G_ij = X̃_i(0)X̃_j'(0) − ∫(x − 1)X̃_i'X̃_j'.
            let bg = end(i, 0.0)[0] * end(j, 0.0)[1]
                - integral(&|k| (nodes[k] - 1.0) * d[i][k][1] * d[j][k][1]);
            assert!(
                (ops.b()[(i, j)] + ops.g()[(i, j)] - bg).abs() < 1e-10 * scale,
                "B + G [{i},{j}]"
            );
        }
        assert_eq!(ops.mu4()[i], modes.mu()[i].powi(4));
    }
    // The boundary terms are really exercised: X̃(1) ≠ 0 at the free end.
    assert!(nonzero_bracket > 1.0, "{nonzero_bracket}");
}

#[test]
fn clamped_free_operators_include_the_boundary_terms() {
    check_operators(&Clamped, &Free, 16);
}

#[test]
fn pinned_free_operators_include_the_rigid_mode() {
    // Top pinned, bottom free: mode 0 is the rigid rotation √3 x (μ = 0).
    check_operators(&SimplySupported, &Free, 16);
    let modes = solve(&SimplySupported, &Free, 4).unwrap();
    let ops = GittOperators::assemble(&modes);
    // A_00 = [X̃X̃']₀¹ − ∫X̃'² = 3 − 3 = 0, G_00 = ∫3x dx = 3/2 (hand-computed).
    assert!(ops.a()[(0, 0)].abs() < 1e-13);
    assert!((ops.g()[(0, 0)] - 1.5).abs() < 1e-13);
    assert_eq!(ops.mu4()[0], 0.0);
}

/// The projected residual r_k = ∫X̃_k (w'''' + Γ²w'' + 2Γ√β iω w' − ω² w) on
/// the test modes k of the reconstructed w = Σ a_j X̃_j of one QEP eigenpair
/// at truncation `n_w`. Returns (max_k |r_k| / max_k |term_k|,
/// the same in the H⁻² weighting |r_k|/μ_k⁴ natural for the fourth-order
/// operator, max |r_k| over the kept modes k < n_w relative to the largest
/// term, Re ω).
///
/// Beyond the kept modes r_k does not vanish: w'' and w' do not satisfy the
/// clamped–free conditions (w''(0) ≠ 0), so their projections decay like
/// 1/μ_k, and the unweighted residual falls like 1/N_W only.
fn cantilever_residual(n_w: usize, test: &BeamModes) -> (f64, f64, f64, f64) {
    let (beta, gamma_l) = (0.2, 3.0);
    let state = TwoPhaseState::dimensionless(beta, 0.0, 0.0, 0.0).unwrap();
    let modes = solve(&Clamped, &Free, n_w).unwrap();
    let model = GittOperators::assemble(&modes).bind(state);
    let sys = model.system(gamma_l);
    let pairs = QepSolver::new(n_w).eigenpairs(&sys).unwrap();
    // The lowest eigenpair with Re ω > 0.
    let pair = pairs
        .iter()
        .filter(|p| p.omega.re > 0.0)
        .min_by(|p, q| p.omega.abs().total_cmp(&q.omega.abs()))
        .unwrap();
    let omega = c64::new(pair.omega.re, pair.omega.im);
    let i = c64::new(0.0, 1.0);
    let coriolis = 2.0 * gamma_l * beta.sqrt();
    let (nodes, weights) = rule();
    let mut worst = 0.0_f64;
    let mut worst_weighted = 0.0_f64;
    let mut worst_inside = 0.0_f64;
    let mut term_scale = 0.0_f64;
    let mut term_scale_weighted = 0.0_f64;
    for k in 0..test.len() {
        let mut r = c64::new(0.0, 0.0);
        let mut terms = [c64::new(0.0, 0.0); 4];
        for (&x, &w) in nodes.iter().zip(&weights) {
            let mut wd = [c64::new(0.0, 0.0); 5];
            for (j, &aj) in pair.vector.iter().enumerate() {
                let dj = modes.derivatives(j, x);
                for m in 0..5 {
                    wd[m] += aj * dj[m];
                }
            }
            let xk = test.value(k, x);
            let t = [
                wd[4],
                wd[2] * (gamma_l * gamma_l),
                wd[1] * (i * omega * coriolis),
                -(omega * omega) * wd[0],
            ];
            for m in 0..4 {
                terms[m] += t[m] * (w * xk);
                r += t[m] * (w * xk);
            }
        }
        let term = terms.iter().fold(0.0_f64, |s, t| s.max(t.norm()));
        let weight = test.mu()[k].max(1.0).powi(-4);
        term_scale = term_scale.max(term);
        term_scale_weighted = term_scale_weighted.max(term * weight);
        worst = worst.max(r.norm());
        worst_weighted = worst_weighted.max(r.norm() * weight);
        if k < n_w {
            worst_inside = worst_inside.max(r.norm());
        }
    }
    (
        worst / term_scale,
        worst_weighted / term_scale_weighted,
        worst_inside / term_scale,
        pair.omega.re,
    )
}

#[test]
fn cantilever_eigenfunction_satisfies_the_equation_of_motion() {
    // Independent of the assembly: derivatives of the reconstructed w are
    // projected by a different rule onto 60 clamped–free modes.
    let test = solve(&Clamped, &Free, 60).unwrap();
    let mut previous = (f64::INFINITY, f64::INFINITY);
    let mut frequencies = Vec::new();
    for n_w in [10, 20, 40] {
        let (rel, weighted, inside, re) = cantilever_residual(n_w, &test);
        eprintln!(
            "N_W = {n_w}: residual {rel:e}, H^-2 {weighted:e}, on kept modes {inside:e}, Re omega {re}"
        );
        // Galerkin: the residual is orthogonal to the modes kept, up to the
        // QEP's backward error (≈ 1e-14 ‖K‖, ‖K‖ ≈ μ_NW⁴ ≈ 2.5e8 at N_W = 40,
        // against terms of O(ω²)).
        assert!(
            inside < 1e-8,
            "N_W = {n_w}: residual on kept modes {inside:e}"
        );
        // The truncation residual falls as N_W grows: like 1/N_W unweighted,
        // much faster in H⁻².
        assert!(
            rel < 0.7 * previous.0,
            "N_W = {n_w}: {rel:e} vs {:e}",
            previous.0
        );
        assert!(
            weighted < 0.2 * previous.1,
            "N_W = {n_w}: {weighted:e} vs {:e}",
            previous.1
        );
        if n_w == 20 {
            assert!(
                rel < 0.1 && weighted < 1e-4,
                "N_W = 20: {rel:e}, {weighted:e}"
            );
        }
        previous = (rel, weighted);
        frequencies.push(re);
    }
    // The frequency converges too.
    assert!((frequencies[1] - frequencies[2]).abs() < 1e-4 * frequencies[2]);
}
