use pipedyn_eigen::{RotationalSpring, solve};
use pipedyn_flow::{Fluid, Pipe, TwoPhaseState, slip_model};
use pipedyn_stability::*;
use pipedyn_transform::GittOperators;
use std::sync::Arc;

fn main() {
    let pipe = Pipe {
        ei: 0.003,
        length: 0.547,
        mass_per_length: 0.0657,
        inner_diameter: 0.00925,
        gravity: 9.81,
    };
    let slip: Arc<dyn pipedyn_flow::SlipModel> =
        Arc::from(slip_model("monette-pettigrew", &toml::Table::new()).unwrap());
    let fluid = Fluid {
        rho_gas: 1.2,
        rho_liquid: 1000.0,
        eps_g: 0.5,
        slip,
    };
    let state = TwoPhaseState::new(pipe, fluid).unwrap();
    let t = std::time::Instant::now();
    for r2 in [0.01, 0.3, 0.5, 0.7, 0.99] {
        for r1 in [0.01, 0.3, 0.5, 0.7, 0.99] {
            let top = RotationalSpring::from_factor(r1).unwrap();
            let bot = RotationalSpring::from_factor(r2).unwrap();
            let modes = solve(&top, &bot, 10).unwrap();
            let model = GittOperators::assemble(&modes).bind(state.clone());
            let mut an = StabilityAnalyzer::new(&model);
            let ev = an.events(15.0, &EventOptions::default()).unwrap();
            let s: Vec<String> = ev
                .iter()
                .map(|e| format!("{:.4}:{}->{}", e.gamma_l, e.from, e.to))
                .collect();
            println!(
                "r2={r2} r1={r1} cr={:?} | {}",
                critical_gamma(&model, 30.0).unwrap(),
                s.join(" ")
            );
        }
    }
    eprintln!("{:?}", t.elapsed());
}
