//! The numbers the paper's figures plot ([`FigureData`]), computed from the
//! specifications of [`super::figures`]: the Γ_l sweeps of Figures 5–9 and
//! 11–14 with their stability events, Re ω against ε_g of Figure 10, the
//! time traces of Figure 3 and the r1 × r2 map of Γ_l,cr. Drawing them
//! (SVG) and writing their CSV is the front's business
//! (`pipedyn reproduce --out`). Everything is dimensionless
//! (ω = Re + i·Im, Im ω < 0 is growth).

use pipedyn_stability::{StabilityAnalyzer, linspace};
use rayon::prelude::*;

use super::figures::{FIGURES, Figure3Spec, Figure10Spec, FigureSpec, figure3, figure10};
use super::labels::StabilityEvent;
use super::model::paper_case;
use crate::case::Case;
use crate::error::AnalysisError;
use crate::events::find_events;
use crate::map::{Axis, MapOptions, MapReport, Search, map};
use crate::prepared::Prepared;
use crate::sweep::SweepData;

/// Γ_l grid of Figures 5–14: (first, last, number of points).
pub const FIGURE_GAMMA: (f64, f64, usize) = (0.0, 15.0, 1501);

/// Number of lowest orders of Figures 5–14.
pub const FIGURE_ORDERS: usize = 4;

/// The number of figure computations [`FigureData::compute`] makes (one
/// per Figure 5–9 and 11–14, Figure 10, Figure 3 and the map): the total
/// of its progress.
pub const FIGURE_COUNT: usize = FIGURES.len() + 3;

/// The data of every figure `pipedyn reproduce --out` draws.
#[derive(Clone, Debug)]
pub struct FigureData {
    /// Figures 5–9 and 11–14, in the order of [`FIGURES`].
    pub frequency: Vec<FrequencyFigure>,
    /// Figure 10.
    pub figure10: Figure10Data,
    /// Figure 3.
    pub figure3: Figure3Data,
    /// The first divergence Γ_l,cr over r1 × r2 at ε_g = 0.5.
    pub map: MapFigure,
}

/// One of Figures 5–9 and 11–14: ω of the first four orders against Γ_l.
#[derive(Clone, Debug)]
pub struct FrequencyFigure {
    /// The figure (file stem, caption, case parameters).
    pub spec: FigureSpec,
    /// The figure's case (for its SI units: `crate::units::Units::of`).
    pub case: Case,
    /// The sweep over [`FIGURE_GAMMA`] of [`FIGURE_ORDERS`] orders.
    pub sweep: SweepData,
    /// The stability events up to the grid's last Γ_l.
    pub events: Vec<StabilityEvent>,
}

/// Figure 10: Re ω of the first orders against ε_g at one Γ_l.
#[derive(Clone, Debug)]
pub struct Figure10Data {
    /// The figure's specification (ε_g grid, Γ_l, number of orders).
    pub spec: Figure10Spec,
    /// One entry per panel of `spec.panels`.
    pub panels: Vec<Figure10PanelData>,
}

/// One panel of Figure 10.
#[derive(Clone, Debug, PartialEq)]
pub struct Figure10PanelData {
    /// Caption, e.g. `(a) r1 = r2 = 0.3`.
    pub caption: String,
    /// Re ω (–) of order k + 1 at each ε_g of the grid, `re[k][i]`; NaN
    /// where the spectrum has fewer orders.
    pub re: Vec<Vec<f64>>,
}

/// Figure 3: the deflection w(x, τ) over a window of τ.
#[derive(Clone, Debug)]
pub struct Figure3Data {
    /// The figure's specification (Γ_l, v0, x, τ window).
    pub spec: Figure3Spec,
    /// The τ grid of every panel.
    pub tau: Vec<f64>,
    /// One entry per panel of `spec.panels`.
    pub panels: Vec<Figure3PanelData>,
}

/// One panel of Figure 3.
#[derive(Clone, Debug, PartialEq)]
pub struct Figure3PanelData {
    /// Caption, e.g. `(a) SS: r1 = r2 = 0`.
    pub caption: String,
    /// w(x, τ) (–) at each τ of the grid.
    pub w: Vec<f64>,
    /// Seconds per unit τ, where the case has units.
    pub time_scale: Option<f64>,
    /// The pipe's length L (m), where the case has one.
    pub length: Option<f64>,
}

/// The map figure: the first divergence Γ_l,cr over r1 × r2 ∈ [0, 1]² in
/// steps of 0.05, ε_g = 0.5, Γ_l ≤ 30.
#[derive(Clone, Debug)]
pub struct MapFigure {
    /// The base case (r1 = r2 = 0.5, ε_g = 0.5).
    pub case: Case,
    /// The map.
    pub map: MapReport,
}

impl FigureData {
    /// Computes every figure, calling `tick` after each of the
    /// [`FIGURE_COUNT`] figures.
    ///
    /// # Errors
    ///
    /// [`AnalysisError`] if a case cannot be built or a computation fails.
    pub fn compute(tick: &(dyn Fn() + Sync)) -> Result<Self, AnalysisError> {
        let mut frequency = Vec::with_capacity(FIGURES.len());
        for spec in &FIGURES {
            frequency.push(FrequencyFigure::compute(spec)?);
            tick();
        }
        let figure10 = Figure10Data::compute()?;
        tick();
        let figure3 = Figure3Data::compute()?;
        tick();
        let map = MapFigure::compute()?;
        tick();
        Ok(Self {
            frequency,
            figure10,
            figure3,
            map,
        })
    }
}

impl FrequencyFigure {
    /// The sweep and events of `spec`.
    ///
    /// # Errors
    ///
    /// [`AnalysisError`] if the case cannot be built or the events search
    /// fails.
    pub fn compute(spec: &FigureSpec) -> Result<Self, AnalysisError> {
        let case = spec.case()?;
        let model = case.model()?;
        let (a, b, n) = FIGURE_GAMMA;
        let grid = linspace(a, b, n);
        let sweep = crate::sweep::compute(&model, &grid, FIGURE_ORDERS, &crate::run::Monitor::NONE);
        let (events, _) = find_events(&model, b, FIGURE_ORDERS, 0.05, 2e-5)?;
        Ok(Self {
            spec: *spec,
            case,
            sweep,
            events,
        })
    }
}

impl Figure10Data {
    /// Figure 10 of [`figure10`], the ε_g points in parallel.
    ///
    /// # Errors
    ///
    /// [`AnalysisError`] if a case cannot be built or a spectrum fails.
    pub fn compute() -> Result<Self, AnalysisError> {
        let spec = figure10();
        let mut panels = Vec::with_capacity(spec.panels.len());
        for panel in &spec.panels {
            let rows: Vec<Result<Vec<f64>, AnalysisError>> = spec
                .eps_g
                .par_iter()
                .map(|&e| {
                    let case = spec.case(panel, e)?;
                    let model = case.model()?;
                    let o = StabilityAnalyzer::new(&model).orders(spec.gamma_l)?;
                    Ok(o.iter().take(spec.orders).map(|x| x.omega.re).collect())
                })
                .collect();
            let rows = rows.into_iter().collect::<Result<Vec<_>, _>>()?;
            let re = (0..spec.orders)
                .map(|k| {
                    rows.iter()
                        .map(|row| row.get(k).copied().unwrap_or(f64::NAN))
                        .collect()
                })
                .collect();
            panels.push(Figure10PanelData {
                caption: panel.caption.clone(),
                re,
            });
        }
        Ok(Self { spec, panels })
    }
}

impl Figure3Data {
    /// Figure 3 of [`figure3`].
    ///
    /// # Errors
    ///
    /// [`AnalysisError`] if a case cannot be built or the response fails.
    pub fn compute() -> Result<Self, AnalysisError> {
        let spec = figure3();
        let (t0, t1, n) = spec.tau;
        let tau = linspace(t0, t1, n);
        let mut panels = Vec::with_capacity(spec.panels.len());
        for panel in &spec.panels {
            let case = panel.case()?;
            let w = crate::response::trace(&case, spec.gamma_l, spec.v0, spec.x, &tau)?;
            panels.push(Figure3PanelData {
                caption: panel.caption.clone(),
                w,
                time_scale: crate::units::Units::of(&case).time_scale(),
                length: case.pipe().map(|p| p.length),
            });
        }
        Ok(Self { spec, tau, panels })
    }
}

impl MapFigure {
    /// The first divergence over r1, r2 = 0, 0.05, …, 1 (the paper's
    /// quantity of Table 1, and the figure it has always been; its cells
    /// are compared with Table 1, not estimated).
    ///
    /// # Errors
    ///
    /// [`AnalysisError`] if the case cannot be built or the map fails.
    pub fn compute() -> Result<Self, AnalysisError> {
        let case = paper_case(0.5, 0.5, 0.5)?;
        let axis = |key: &str| Axis::new(key, linspace(0.0, 1.0, 21));
        let prepared = Prepared::new(case.clone(), "paper case", false)?;
        let options = MapOptions {
            x: axis("boundary.top.r"),
            y: axis("boundary.bottom.r"),
            gamma_max: Some(30.0),
            search: Search::FirstDivergence,
        };
        let map = map(&prepared, &options, &crate::run::Monitor::NONE)?;
        Ok(Self { case, map })
    }
}
