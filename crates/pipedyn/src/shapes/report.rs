//! The mode shapes as a typed analysis ([`shapes`]): the complex shapes
//! w_k(x) of the lowest orders at one Γ_l ([`super::mode_shapes`]) with
//! their slots, ω (ω = Re + i·Im, Im ω < 0 is growth), Re ω in Hz, where
//! |w_k| is largest, and the error estimate of each ω and shape.

use serde::{Serialize, Serializer};

use super::mode_shapes;
use crate::error::AnalysisError;
use crate::estimate::{self, ErrorEstimate};
use crate::options;
use crate::prepared::Prepared;
use crate::report::{CaseSummary, EstimateSummary, estimate_value};
use crate::response::response_error;
use crate::run::Monitor;
use crate::stability::{ComplexFrequency, Slot};
use crate::units::Units;

/// Γ_l of the shapes by default ([`ShapesOptions::gamma_l`]).
pub const DEFAULT_GAMMA_L: f64 = 4.0;

/// Points x/L by default ([`ShapesOptions::points`]).
pub const DEFAULT_POINTS: usize = 51;

/// The options of [`shapes`].
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ShapesOptions {
    /// Γ_l (–), in [0, 1e6] (default [`DEFAULT_GAMMA_L`]).
    pub gamma_l: Option<f64>,
    /// Number of lowest orders, in [1, 200] and at most `solver.modes`
    /// (default: the case's `solver.orders`).
    pub orders: Option<usize>,
    /// Equally spaced points x/L in [0, 1], in [2, 100000] (default
    /// [`DEFAULT_POINTS`]).
    pub points: Option<usize>,
}

/// The error estimates of one [`ShapeEntry`] (serialized as numbers).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct ShapeEstimates {
    /// Of ω.
    #[serde(serialize_with = "estimate_value")]
    pub omega: Option<ErrorEstimate>,
    /// Of w_k(x), in the max norm.
    #[serde(serialize_with = "estimate_value")]
    pub shape: Option<ErrorEstimate>,
}

/// One order's mode shape in a [`ShapesReport`].
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ShapeEntry {
    /// Mode order, 1-based (the slot numbering of `frequencies`).
    pub order: usize,
    /// Its slot kind (S, D, F, f), serialized as its code.
    #[serde(serialize_with = "slot_code")]
    pub slot: Slot,
    /// ω of the eigenpair drawn (w ∝ e^(iωτ); Im ω < 0 grows).
    pub omega: ComplexFrequency,
    /// Re ω in Hz, where the case has units.
    pub hz: Option<f64>,
    /// Where |w_k| is largest (x/L).
    pub x_max: f64,
    /// Re w_k(x_j), normalized to max |w_k| = 1, real at the maximum.
    pub re: Vec<f64>,
    /// Im w_k(x_j).
    pub im: Vec<f64>,
    /// The error estimates of ω and of the shape.
    pub error_estimate: ShapeEstimates,
}

impl ShapeEntry {
    /// True if the shape is complex beyond rounding (|Im w| > 1e-6
    /// somewhere): not a standing wave.
    pub fn is_complex(&self) -> bool {
        self.im.iter().any(|v| v.abs() > 1e-6)
    }

    /// |w_k(x_j)|: the envelope of the motion Re[w_k e^(iωτ)] over one
    /// period.
    pub fn modulus(&self) -> Vec<f64> {
        self.re
            .iter()
            .zip(&self.im)
            .map(|(a, b)| a.hypot(*b))
            .collect()
    }

    /// Re[w_k(x_j) e^(iθ)]: the deflected shape at phase θ (rad) of one
    /// period.
    pub fn snapshot(&self, theta: f64) -> Vec<f64> {
        let (sn, cs) = theta.sin_cos();
        self.re
            .iter()
            .zip(&self.im)
            .map(|(a, b)| a * cs - b * sn)
            .collect()
    }
}

/// The mode shapes of a case at one Γ_l.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ShapesReport {
    /// The case.
    pub case: CaseSummary,
    /// Γ_l (–).
    pub gamma_l: f64,
    /// U_l (m/s), where the case has units and constant slip.
    pub u_l_m_per_s: Option<f64>,
    /// The grid x_j (x/L, from the top).
    pub x: Vec<f64>,
    /// One shape per order, lowest first.
    pub shapes: Vec<ShapeEntry>,
    /// How the estimates were made (`None`: not estimated).
    pub estimate: Option<EstimateSummary>,
    /// Warnings (the worst estimate above `solver.tolerance`, …).
    #[serde(skip)]
    pub warnings: Vec<String>,
}

/// A slot as its one-letter code, a string.
fn slot_code<S: Serializer>(slot: &Slot, s: S) -> Result<S::Ok, S::Error> {
    s.serialize_str(&slot.code().to_string())
}

/// The mode shapes of the lowest orders of `prepared` at Γ_l, with their
/// error estimates. `monitor` is told the stages done (shapes, estimates)
/// and stops the run between them and at the next eigen solve.
///
/// # Errors
///
/// [`AnalysisError::Input`] for an option out of range (named: `gamma_l`,
/// `orders`, `points`) or a case the shapes cannot take (collocation);
/// [`AnalysisError::Compute`] if the eigensolver fails.
pub fn shapes(
    prepared: &Prepared,
    options: &ShapesOptions,
    monitor: &Monitor<'_>,
) -> Result<ShapesReport, AnalysisError> {
    let gamma_l = options::gamma_l("gamma_l", options.gamma_l.unwrap_or(DEFAULT_GAMMA_L))?;
    let points = options::point_count("points", options.points.unwrap_or(DEFAULT_POINTS))?;
    let case = &prepared.case;
    let count = match options.orders {
        Some(k) => options::order_count("orders", k)?,
        None => case.orders(),
    };
    if count > case.n_w() {
        return Err(AnalysisError::Input(format!(
            "orders = {count} is out of range: must be an integer in [1, solver.modes = {}]",
            case.n_w()
        )));
    }
    let units = Units::of(case);
    // Two stages: the shapes, then their estimates.
    let stages = if prepared.estimate { 2 } else { 1 };
    monitor.start("stages", stages, None, false);
    let shapes = mode_shapes(case, gamma_l, count, points);
    monitor.check()?;
    let shapes = shapes.map_err(response_error)?;
    monitor.tick(1, stages);
    let (ladder, errors) = if prepared.estimate {
        let le = estimate::shape_errors(case, gamma_l, &shapes, points);
        monitor.check()?;
        let (l, e) = le?;
        monitor.tick(2, stages);
        (Some(l), e)
    } else {
        (None, Vec::new())
    };
    let entries: Vec<ShapeEntry> = shapes
        .shapes
        .iter()
        .enumerate()
        .map(|(k, s)| {
            let e = errors.get(k);
            ShapeEntry {
                order: s.order,
                slot: s.slot,
                omega: s.omega,
                hz: units.hz(s.omega.re),
                x_max: s.x_max,
                re: s.values.iter().map(|w| w.re).collect(),
                im: s.values.iter().map(|w| w.im).collect(),
                error_estimate: ShapeEstimates {
                    omega: e.and_then(|e| e.omega),
                    shape: e.and_then(|e| e.shape),
                },
            }
        })
        .collect();
    let mut warnings = Vec::new();
    estimate::check_worst(
        &mut warnings,
        prepared,
        &entries
            .iter()
            .flat_map(|s| {
                [
                    (format!("ω of order {}", s.order), s.error_estimate.omega),
                    (
                        format!("the shape of order {}", s.order),
                        s.error_estimate.shape,
                    ),
                ]
            })
            .collect::<Vec<_>>(),
    );
    Ok(ShapesReport {
        case: CaseSummary::of(prepared),
        gamma_l,
        u_l_m_per_s: units.u_l(gamma_l),
        x: shapes.x,
        shapes: entries,
        estimate: EstimateSummary::of(prepared, ladder.as_ref()),
        warnings,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn options_are_range_checked_by_name() {
        let p = Prepared::paper();
        let bad = |o: ShapesOptions| {
            shapes(&p, &o, &crate::run::Monitor::NONE)
                .unwrap_err()
                .to_string()
        };
        assert_eq!(
            bad(ShapesOptions {
                orders: Some(11),
                ..Default::default()
            }),
            "orders = 11 is out of range: must be an integer in [1, solver.modes = 10]"
        );
        assert!(
            bad(ShapesOptions {
                orders: Some(0),
                ..Default::default()
            })
            .starts_with("orders = 0 is out of range")
        );
        assert!(
            bad(ShapesOptions {
                points: Some(1),
                ..Default::default()
            })
            .starts_with("points = 1 is out of range")
        );
        assert!(
            bad(ShapesOptions {
                gamma_l: Some(f64::NAN),
                ..Default::default()
            })
            .starts_with("gamma_l = NaN is out of range")
        );
    }
}
