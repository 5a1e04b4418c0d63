//! The dimensionless core of a sweep ([`compute`] → [`SweepData`]): every
//! root on a grid of Γ_l in parallel, the lowest orders, the branch (mode)
//! of each root, and its array form for bindings ([`SweepArrays`]).

use pipedyn_stability::{ComplexFrequency, OrderFrequency, RootKind, label_spectra, spectra};
use pipedyn_transform::SystemFamily;

use crate::estimate::{ErrorEstimate, PointEstimates};
use crate::run::Monitor;

/// Points per call of [`spectra`]: progress is reported between calls,
/// and each call still has enough points to keep every worker busy.
const CHUNK: usize = 64;

/// The lowest orders at each Γ_l of a grid (per-point errors kept), with
/// the branch (mode) of each root; dimensionless (ω = Re + i·Im, Im ω < 0
/// is growth).
#[derive(Clone, Debug, PartialEq)]
pub struct SweepData {
    /// Γ_l of each point.
    pub gamma: Vec<f64>,
    /// Orders 1..=k at each point (fewer where the spectrum has fewer), or
    /// the solver's message.
    pub points: Vec<Result<Vec<OrderFrequency>, String>>,
    /// The 1-based mode (branch, followed from the first point) of each
    /// listed order's root at each point; `None` where not labelled.
    pub branch: Vec<Vec<Option<usize>>>,
    /// Modes 1..=k at each point: the representative root and its kind
    /// ([`pipedyn_stability::LabelledSpectrum::mode_root`]); `None` where
    /// not labelled.
    pub modes: Vec<Vec<Option<(ComplexFrequency, RootKind)>>>,
    /// Number of orders.
    pub k: usize,
    /// The error estimate of each listed order at each point (empty when
    /// not estimated; `None` where it could not be made).
    pub errors: PointEstimates,
}

impl SweepData {
    /// Number of failed points.
    pub fn failures(&self) -> usize {
        self.points.iter().filter(|p| p.is_err()).count()
    }

    /// The estimate of order `i` (0-based) at point `p`.
    pub fn error(&self, p: usize, i: usize) -> Option<ErrorEstimate> {
        self.errors.get(p).and_then(|r| r.get(i)).copied().flatten()
    }

    /// The sweep as flat arrays (see [`SweepArrays`]).
    pub fn arrays(&self) -> SweepArrays {
        let (n, k) = (self.gamma.len(), self.k);
        let nan = ComplexFrequency::new(f64::NAN, f64::NAN);
        let mut omega = vec![nan; n * k];
        let mut failed = Vec::new();
        for (i, p) in self.points.iter().enumerate() {
            match p {
                Ok(o) => {
                    for (j, x) in o.iter().take(k).enumerate() {
                        omega[i * k + j] = x.omega;
                    }
                }
                Err(e) => failed.push((i, e.clone())),
            }
        }
        let mut errors = Vec::new();
        if !self.errors.is_empty() {
            errors = vec![f64::NAN; n * k];
            for (i, row) in errors.chunks_mut(k.max(1)).enumerate() {
                for (j, v) in row.iter_mut().enumerate() {
                    if let Some(e) = self.error(i, j) {
                        *v = e.error;
                    }
                }
            }
        }
        SweepArrays {
            orders: k,
            omega,
            errors,
            failed,
        }
    }
}

/// A sweep as flat arrays, row-major by point then order, for bindings
/// that hand them over without JSON (NumPy: shape (points, orders)).
#[derive(Clone, Debug, PartialEq)]
pub struct SweepArrays {
    /// Number of orders per point.
    pub orders: usize,
    /// ω (–) of order j at point i at `i·orders + j`; NaN + i·NaN where a
    /// point failed or has fewer orders.
    pub omega: Vec<ComplexFrequency>,
    /// The error estimate |Δω| (–) of order j at point i at
    /// `i·orders + j`, NaN where none could be made; empty when not
    /// estimated.
    pub errors: Vec<f64>,
    /// The failed points: index into the grid and the solver's message.
    pub failed: Vec<(usize, String)>,
}

/// Evaluates every root on `grid` with the library's parallel [`spectra`]
/// (telling `monitor` after each chunk of points, and stopping there when
/// it is cancelled: the data then covers the points done only), the
/// lowest `k` orders from them, then follows the branches through the
/// points in grid order ([`label_spectra`]). A point whose solve fails
/// keeps its message and does not stop the others. No estimates
/// ([`SweepData::errors`] is empty).
pub fn compute(
    model: &dyn SystemFamily,
    grid: &[f64],
    k: usize,
    monitor: &Monitor<'_>,
) -> SweepData {
    let mut all = Vec::with_capacity(grid.len());
    for part in grid.chunks(CHUNK) {
        if monitor.is_cancelled() {
            break;
        }
        all.extend(spectra(model, part));
        monitor.tick(all.len(), grid.len());
    }
    let points: Vec<Result<Vec<OrderFrequency>, String>> = all
        .iter()
        .map(|p| match p {
            Ok(p) => Ok(p.orders.iter().take(k).copied().collect()),
            Err(e) => Err(e.to_string()),
        })
        .collect();
    let labels = label_spectra(model, &all);
    let mut branch = Vec::with_capacity(grid.len());
    let mut modes = Vec::with_capacity(grid.len());
    for ((p, l), s) in points.iter().zip(&labels).zip(&all) {
        match (p, l, s) {
            (Ok(o), Some(l), Ok(s)) => {
                branch.push(o.iter().map(|x| l.mode_of(x.omega)).collect());
                modes.push((1..=k).map(|m| l.mode_root(m, &s.tol)).collect());
            }
            _ => {
                branch.push(vec![None; k]);
                modes.push(vec![None; k]);
            }
        }
    }
    SweepData {
        gamma: grid.to_vec(),
        points,
        branch,
        modes,
        k,
        errors: Vec::new(),
    }
}
