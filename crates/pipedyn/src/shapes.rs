//! Complex mode shapes w_k(x) of the lowest orders at one Γ_l
//! (docs/model.md §mode shapes).
//!
//! An eigenpair (ω_k, a_k) of the quadratic problem (−ω² M + iωC + K) a = 0
//! is the motion w(x, τ) = Re[w_k(x) e^(iω_k τ)] with
//!
//! ```text
//!     w_k(x) = Σ_i a_{k,i} X̃_i(x),
//! ```
//!
//! X̃_i the beam eigenfunctions of the case's end conditions (any ends: the
//! shapes come from the [`BeamModes`]). With point supports the eigenvector
//! holds the constrained coordinates q and a_k = Z q
//! ([`TruncatedModel::amplitudes`]), so w_k(x0) = 0 at every support. Orders are those of
//! [`crate::stability::orders`] (the slot numbering of every other result).
//! Each shape is normalized so that max over x ∈ [0, 1] of |w_k| is 1 and
//! w_k is real and positive where |w_k| is largest; the maximum is located
//! on the grid and refined by golden-section search, so the normalization
//! does not depend on the grid.
//!
//! A real w_k (up to rounding) is a standing wave; a w_k whose phase
//! arg w_k(x) varies along the pipe is a travelling wave, the look of
//! cantilever flutter. With flow the Coriolis term makes even stable
//! modes complex; with no flow and a conservative system they are real.
//!
//! ```
//! use pipedyn::Case;
//! use pipedyn::shapes::mode_shapes;
//!
//! let case = Case::default_case();
//! let shapes = mode_shapes(&case, 4.0, 2, 11)?;
//! assert_eq!(shapes.shapes.len(), 2);
//! let first = &shapes.shapes[0];
//! let peak = first.values.iter().fold(0.0_f64, |m, w| m.max(w.norm()));
//! assert!(peak <= 1.0 + 1e-12);
//! # Ok::<(), pipedyn::response::ResponseError>(())
//! ```
//!
//! [`shapes()`] is the typed analysis over a [`crate::Prepared`] case
//! ([`ShapesOptions`] → [`ShapesReport`], `shapes/report.rs`: SI values,
//! error estimates and their warnings).

pub mod report;

pub use report::{ShapeEntry, ShapeEstimates, ShapesOptions, ShapesReport, shapes};

use faer::c64;

use crate::case::Case;
use crate::eigen::BeamModes;
use crate::response::ResponseError;
use crate::stability::{ComplexFrequency, QepSolver, Slot, orders};
use crate::transform::TruncatedModel;

/// One complex mode shape on a grid of x.
#[derive(Clone, Debug, PartialEq)]
pub struct ModeShape {
    /// Mode order, 1-based (slot number of [`crate::stability::orders`]).
    pub order: usize,
    /// Its slot kind (S, D, F, f).
    pub slot: Slot,
    /// ω of the eigenpair drawn (w ∝ e^(iωτ); Im ω < 0 grows).
    pub omega: ComplexFrequency,
    /// w_k(x_j) on the grid, normalized (max |w_k| = 1, w_k(x_max) = 1).
    pub values: Vec<c64>,
    /// Where |w_k| is largest (x/L).
    pub x_max: f64,
}

impl ModeShape {
    /// The unwrapped phase arg w_k(x_j) along the grid (radians, starting in
    /// (−π, π]); jumps larger than π between neighbours are unwrapped.
    pub fn phase(&self) -> Vec<f64> {
        let mut out = Vec::with_capacity(self.values.len());
        let mut prev: Option<f64> = None;
        for w in &self.values {
            let mut a = w.im.atan2(w.re);
            if let Some(p) = prev {
                while a - p > std::f64::consts::PI {
                    a -= 2.0 * std::f64::consts::PI;
                }
                while a - p < -std::f64::consts::PI {
                    a += 2.0 * std::f64::consts::PI;
                }
            }
            prev = Some(a);
            out.push(a);
        }
        out
    }
}

/// Mode shapes of the lowest orders at one Γ_l.
#[derive(Clone, Debug, PartialEq)]
pub struct ModeShapes {
    /// Γ_l of the system.
    pub gamma_l: f64,
    /// The grid x_j (x/L).
    pub x: Vec<f64>,
    /// One shape per order, lowest first.
    pub shapes: Vec<ModeShape>,
}

/// The shapes of the lowest `orders` orders of `case` at Γ_l = `gamma_l`
/// on `points` equally spaced x in [0, 1].
///
/// # Errors
///
/// [`ResponseError::OutOfRange`] for Γ_l (`gamma_l`), `orders` or
/// `points` out of range; case and eigensolver failures.
pub fn mode_shapes(
    case: &Case,
    gamma_l: f64,
    orders: usize,
    points: usize,
) -> Result<ModeShapes, ResponseError> {
    if !(2..=100_000).contains(&points) {
        return Err(ResponseError::OutOfRange {
            field: "points",
            value: points as f64,
            expected: "an integer in [2, 100000]",
        });
    }
    let x: Vec<f64> = (0..points)
        .map(|j| j as f64 / (points - 1) as f64)
        .collect();
    case.require_gitt("mode shapes")?;
    let modes = case.beam_modes()?;
    let model = case.model()?;
    mode_shapes_of(&model, &modes, gamma_l, orders, &x)
}

/// [`mode_shapes`] for an already built model on a caller's grid; `modes`
/// must be the mode set the model was assembled from.
///
/// # Errors
///
/// As [`mode_shapes`]; `x` values must be finite and in [0, 1].
pub fn mode_shapes_of(
    model: &TruncatedModel,
    modes: &BeamModes,
    gamma_l: f64,
    count: usize,
    x: &[f64],
) -> Result<ModeShapes, ResponseError> {
    if !(gamma_l.is_finite() && gamma_l >= 0.0) {
        return Err(ResponseError::OutOfRange {
            field: "gamma_l",
            value: gamma_l,
            expected: "a finite number >= 0",
        });
    }
    let n = model.operators().order();
    if modes.len() != n {
        return Err(ResponseError::OutOfRange {
            field: "modes",
            value: modes.len() as f64,
            expected: "the mode set the model was assembled from (same N_W)",
        });
    }
    if let Some(bad) = x
        .iter()
        .find(|v| !(v.is_finite() && (0.0..=1.0).contains(*v)))
    {
        return Err(ResponseError::OutOfRange {
            field: "x",
            value: *bad,
            expected: "finite numbers in [0, 1] (x/L)",
        });
    }
    let system = model.system(gamma_l);
    let eig = QepSolver::new(model.order()).eigenpairs(&system)?;
    let omegas: Vec<ComplexFrequency> = eig.iter().map(|m| m.omega).collect();
    let slots = orders(&omegas);
    if count == 0 || count > slots.len() {
        return Err(ResponseError::OutOfRange {
            field: "orders",
            value: count as f64,
            expected: "an integer from 1 to the number of mode orders (about solver.modes)",
        });
    }
    let mut used = vec![false; eig.len()];
    let mut shapes = Vec::with_capacity(count);
    for (k, slot) in slots.iter().take(count).enumerate() {
        // The eigenpair whose ω is the slot's representative root.
        let pick = (0..eig.len())
            .filter(|&p| !used[p])
            .min_by(|&p, &q| {
                let d = |i: usize| {
                    (eig[i].omega.re - slot.omega.re).hypot(eig[i].omega.im - slot.omega.im)
                };
                d(p).total_cmp(&d(q))
            })
            .ok_or(ResponseError::OutOfRange {
                field: "orders",
                value: count as f64,
                expected: "at most the number of eigenpairs",
            })?;
        used[pick] = true;
        let a = model.amplitudes(&eig[pick].vector);
        let shape = |xv: f64| -> c64 {
            (0..n).fold(c64::new(0.0, 0.0), |acc, i| acc + a[i] * modes.value(i, xv))
        };
        let x_max = argmax_abs(&shape, x);
        let peak = shape(x_max);
        if !(peak.norm() > 0.0 && peak.norm().is_finite()) {
            return Err(ResponseError::Stability(
                crate::stability::StabilityError::NotFinite,
            ));
        }
        let inv = c64::new(1.0, 0.0) / peak;
        shapes.push(ModeShape {
            order: k + 1,
            slot: slot.slot,
            omega: eig[pick].omega,
            values: x.iter().map(|&xv| shape(xv) * inv).collect(),
            x_max,
        });
    }
    Ok(ModeShapes {
        gamma_l,
        x: x.to_vec(),
        shapes,
    })
}

/// Where |f| is largest on [0, 1]: the best of a fine scan (the caller's
/// grid plus 200 equal steps), refined by golden-section search between its
/// neighbours.
fn argmax_abs(f: &impl Fn(f64) -> c64, grid: &[f64]) -> f64 {
    let mut xs: Vec<f64> = grid.to_vec();
    xs.extend((0..=200).map(|j| j as f64 / 200.0));
    xs.sort_by(|a, b| a.total_cmp(b));
    xs.dedup();
    let vals: Vec<f64> = xs.iter().map(|&x| f(x).norm()).collect();
    let best = (0..xs.len())
        .max_by(|&p, &q| vals[p].total_cmp(&vals[q]))
        .unwrap_or(0);
    let mut lo = xs[best.saturating_sub(1)];
    let mut hi = xs[(best + 1).min(xs.len() - 1)];
    let g = |x: f64| -f(x).norm_sqr();
    let r = 0.5 * (5f64.sqrt() - 1.0);
    let mut c = hi - r * (hi - lo);
    let mut d = lo + r * (hi - lo);
    let (mut fc, mut fd) = (g(c), g(d));
    for _ in 0..80 {
        if fc < fd {
            hi = d;
            d = c;
            fd = fc;
            c = hi - r * (hi - lo);
            fc = g(c);
        } else {
            lo = c;
            c = d;
            fc = fd;
            d = lo + r * (hi - lo);
            fd = g(d);
        }
    }
    let mid = 0.5 * (lo + hi);
    // Never worse than the scan's best point (e.g. a maximum at an end).
    if f(mid).norm() >= vals[best] {
        mid
    } else {
        xs[best]
    }
}
