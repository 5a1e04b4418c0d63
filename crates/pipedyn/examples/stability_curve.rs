//! A stability curve through the library alone: every change of stability of
//! the paper's pipe (Fu et al. 2025, Table 3: r1 = r2 = 0.5, N_W = 10) on
//! Γ_l ∈ [0, 10], for five gas fractions ε_g: divergence, its
//! restabilization and the onset of flutter (at ε_g = 0.5 the first is the
//! paper's Γ_l,cr = 6.488936, Table 1). `pipedyn curve` computes the same.
//!
//! `cargo run --release -p pipedyn --example stability_curve`

use pipedyn::Case;
use pipedyn::curve::stability_curve;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let eps_g = [0.1, 0.3, 0.5, 0.7, 0.9];
    let curve = stability_curve(&Case::default_case(), "fluid.eps_g", &eps_g, 10.0)?;
    println!("eps_g    Gamma_l  change           kind        Re omega  then");
    for c in curve.changes() {
        let (value, gamma_l, re, to) = (c.value, c.gamma_l, c.omega.re, c.to);
        let (what, kind) = (c.transition.name(), c.kind.name());
        println!("{value:5}  {gamma_l:9.6}  {what:<15}  {kind:<10}  {re:8.4}  {to}");
    }
    for p in curve.points.iter().filter(|p| p.result.is_err()) {
        eprintln!("eps_g = {}: {}", p.value, p.result.as_ref().unwrap_err());
    }
    Ok(())
}
