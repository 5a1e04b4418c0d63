//! The paper's figures as specifications: which case, which grid, which
//! captions. Drawing them is the CLI's business (`pipedyn reproduce --out`).

use super::model::paper_case;
use crate::case::{Case, CaseError};
use serde::Serialize;

/// A figure of the paper to redraw: Re ω and Im ω of the first four orders
/// against Γ_l (Figures 5–9 and 11–14), for the paper's pipe.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct FigureSpec {
    /// File stem, e.g. `fig07`.
    pub id: &'static str,
    /// Caption.
    pub title: &'static str,
    /// Gas volume fraction.
    pub eps_g: f64,
    /// Top stiffness factor.
    pub r1: f64,
    /// Bottom stiffness factor.
    pub r2: f64,
}

/// Figures 5–9 (r1 = r2 = 0.5, ε_g varies) and 11–14 (ε_g = 0.5, r1 = 0.5,
/// r2 varies), as captioned in the paper.
pub const FIGURES: [FigureSpec; 9] = [
    FigureSpec {
        id: "fig05",
        title: "Figure 5: first four orders, ε_g = 0, r1 = r2 = 0.5",
        eps_g: 0.0,
        r1: 0.5,
        r2: 0.5,
    },
    FigureSpec {
        id: "fig06",
        title: "Figure 6: first four orders, ε_g = 0.1, r1 = r2 = 0.5",
        eps_g: 0.1,
        r1: 0.5,
        r2: 0.5,
    },
    FigureSpec {
        id: "fig07",
        title: "Figure 7: first four orders, ε_g = 0.5, r1 = r2 = 0.5",
        eps_g: 0.5,
        r1: 0.5,
        r2: 0.5,
    },
    FigureSpec {
        id: "fig08",
        title: "Figure 8: first four orders, ε_g = 0.9, r1 = r2 = 0.5",
        eps_g: 0.9,
        r1: 0.5,
        r2: 0.5,
    },
    FigureSpec {
        id: "fig09",
        title: "Figure 9: first four orders, ε_g = 0.99, r1 = r2 = 0.5",
        eps_g: 0.99,
        r1: 0.5,
        r2: 0.5,
    },
    FigureSpec {
        id: "fig11",
        title: "Figure 11: first four orders, ε_g = 0.5, r1 = 0.5, r2 = 0.01",
        eps_g: 0.5,
        r1: 0.5,
        r2: 0.01,
    },
    FigureSpec {
        id: "fig12",
        title: "Figure 12: first four orders, ε_g = 0.5, r1 = 0.5, r2 = 0.3",
        eps_g: 0.5,
        r1: 0.5,
        r2: 0.3,
    },
    FigureSpec {
        id: "fig13",
        title: "Figure 13: first four orders, ε_g = 0.5, r1 = 0.5, r2 = 0.7",
        eps_g: 0.5,
        r1: 0.5,
        r2: 0.7,
    },
    FigureSpec {
        id: "fig14",
        title: "Figure 14: first four orders, ε_g = 0.5, r1 = 0.5, r2 = 0.99",
        eps_g: 0.5,
        r1: 0.5,
        r2: 0.99,
    },
];

impl FigureSpec {
    /// The paper's case (Table 3 pipe, N_W = 10) with this figure's ε_g and
    /// stiffness factors.
    pub fn case(&self) -> Result<Case, CaseError> {
        paper_case(self.eps_g, self.r1, self.r2)
    }
}

/// One panel of a figure: its caption and its case.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct PanelSpec {
    /// Caption, e.g. `(a) SS: r1 = r2 = 0`.
    pub caption: String,
    /// Gas volume fraction.
    pub eps_g: f64,
    /// Top stiffness factor.
    pub r1: f64,
    /// Bottom stiffness factor.
    pub r2: f64,
}

impl PanelSpec {
    /// The paper's case with this panel's ε_g and stiffness factors.
    pub fn case(&self) -> Result<Case, CaseError> {
        paper_case(self.eps_g, self.r1, self.r2)
    }
}

/// Figure 3: the midpoint deflection w(x, τ) of the paper's pipe released
/// with a uniform initial velocity, over a window of τ, for three end
/// conditions.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Figure3Spec {
    /// File stem.
    pub id: &'static str,
    /// Caption.
    pub title: &'static str,
    /// Γ_l of the response.
    pub gamma_l: f64,
    /// Initial velocity v0 (dimensionless).
    pub v0: f64,
    /// The point x (dimensionless, 0 top, 1 bottom) whose deflection is drawn.
    pub x: f64,
    /// τ grid: (first, last, number of points).
    pub tau: (f64, f64, usize),
    /// SS, CC and λ1 = λ2 = 100.
    pub panels: Vec<PanelSpec>,
}

/// Figure 3 as the paper draws it: τ ∈ [290, 300], Γ_l = 4, ε_g = 0.5,
/// v0 = 1, SS (r = 0), CC (r = 1) and λ = 100 (r = 100/103).
pub fn figure3() -> Figure3Spec {
    let lambda100 = 100.0 / 103.0;
    let panel = |caption: String, r: f64| PanelSpec {
        caption,
        eps_g: 0.5,
        r1: r,
        r2: r,
    };
    Figure3Spec {
        id: "fig03",
        title: "Figure 3: midpoint deflection w(1/2, τ), Γ_l = 4, ε_g = 0.5, v0 = 1 (N_W = 10)",
        gamma_l: 4.0,
        v0: 1.0,
        x: 0.5,
        tau: (290.0, 300.0, 1001),
        panels: vec![
            panel("(a) SS: r1 = r2 = 0".to_string(), 0.0),
            panel("(b) CC: r1 = r2 = 1".to_string(), 1.0),
            panel(
                format!("(c) r1 = r2 = {lambda100:.4} (λ1 = λ2 = 100)"),
                lambda100,
            ),
        ],
    }
}

/// Figure 10: Re ω of the first four orders against ε_g at one Γ_l, one
/// panel per pair of equal stiffness factors.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Figure10Spec {
    /// File stem.
    pub id: &'static str,
    /// Caption.
    pub title: &'static str,
    /// Γ_l of the spectra.
    pub gamma_l: f64,
    /// Number of lowest orders drawn.
    pub orders: usize,
    /// The ε_g grid of every panel.
    pub eps_g: Vec<f64>,
    /// (a) r1 = r2 = 0.3 and (b) r1 = r2 = 0.5.
    pub panels: Vec<Figure10Panel>,
}

/// One panel of Figure 10: equal stiffness factors at both ends.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Figure10Panel {
    /// Caption, e.g. `(a) r1 = r2 = 0.3`.
    pub caption: String,
    /// Stiffness factor of both ends.
    pub r: f64,
}

/// Figure 10 as the paper draws it: ε_g = 0, 0.01, …, 0.99 at Γ_l = 4,
/// r1 = r2 = 0.3 and 0.5.
pub fn figure10() -> Figure10Spec {
    Figure10Spec {
        id: "fig10",
        title: "Figure 10: Re ω of the first four orders against ε_g (Γ_l = 4, N_W = 10)",
        gamma_l: 4.0,
        orders: 4,
        eps_g: (0..=99).map(|i| i as f64 / 100.0).collect(),
        panels: [("(a)", 0.3), ("(b)", 0.5)]
            .into_iter()
            .map(|(tag, r)| Figure10Panel {
                caption: format!("{tag} r1 = r2 = {r}"),
                r,
            })
            .collect(),
    }
}

impl Figure10Spec {
    /// The case of `panel` at gas volume fraction `eps_g`.
    pub fn case(&self, panel: &Figure10Panel, eps_g: f64) -> Result<Case, CaseError> {
        paper_case(eps_g, panel.r, panel.r)
    }
}
