//! Shared helpers of the integration tests.

use std::path::Path;
use std::sync::Arc;

use pipedyn_flow::{Fluid, Pipe, SlipModel};

/// g of the paper's Table 3 (docs/model.md §4); the CSV fixture does not carry it.
pub const GRAVITY: f64 = 9.81;

/// Table 3 of Fu et al. (2025): the pipe and the two phase densities.
pub struct Table3 {
    pub pipe: Pipe,
    pub rho_gas: f64,
    pub rho_liquid: f64,
}

impl Table3 {
    /// Reads `fixtures/table3.csv` of the workspace (comment lines start with `#`).
    pub fn load() -> Self {
        let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../fixtures/table3.csv");
        let text = std::fs::read_to_string(&path)
            .unwrap_or_else(|err| panic!("cannot read {}: {err}", path.display()));
        let mut lines = text
            .lines()
            .map(str::trim)
            .filter(|line| !line.is_empty() && !line.starts_with('#'));
        let header: Vec<&str> = lines.next().expect("header").split(',').collect();
        let values: Vec<f64> = lines
            .next()
            .expect("values")
            .split(',')
            .map(|v| v.trim().parse().expect("number"))
            .collect();
        let get = |name: &str| {
            let index = header
                .iter()
                .position(|h| h.trim() == name)
                .unwrap_or_else(|| panic!("column {name} missing"));
            values[index]
        };
        Self {
            pipe: Pipe {
                ei: get("ei_n_m2"),
                length: get("length_m"),
                mass_per_length: get("mass_per_length_kg_m"),
                inner_diameter: get("inner_diameter_m"),
                gravity: GRAVITY,
            },
            rho_gas: get("rho_gas_kg_m3"),
            rho_liquid: get("rho_liquid_kg_m3"),
        }
    }

    pub fn fluid(&self, eps_g: f64, slip: impl SlipModel + 'static) -> Fluid {
        Fluid {
            rho_gas: self.rho_gas,
            rho_liquid: self.rho_liquid,
            eps_g,
            slip: Arc::new(slip),
        }
    }
}

/// Asserts `actual` equals `expected` to relative tolerance `tol`.
#[track_caller]
pub fn assert_rel(actual: f64, expected: f64, tol: f64) {
    let scale = expected.abs().max(f64::MIN_POSITIVE);
    assert!(
        (actual - expected).abs() <= tol * scale,
        "{actual} differs from {expected} by more than {tol} relative"
    );
}
