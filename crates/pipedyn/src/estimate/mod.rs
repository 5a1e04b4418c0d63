//! Error estimates: every reported number with its error bar
//! (docs/model.md §17).
//!
//! A result computed with GITT at N_W terms (or collocation with P points)
//! is computed again on a **ladder** of two coarser discretizations of the
//! same method, N_W − 4 and N_W − 2 (P − 16 and P − 8): three values
//! r₀, r₁, r₂ of the same quantity. With d₀ = |r₁ − r₀| and d₁ = |r₂ − r₁|
//! and ρ = d₁/d₀, the error of r₂ is extrapolated two ways,
//!
//! - geometric (spectral convergence, e ∝ qⁿ): e_g = d₁ ρ / (1 − ρ);
//! - algebraic (e ∝ n⁻ᵖ, what GITT shows at a free end with a tip mass or
//!   tension, p ≈ 2, or with the Coriolis term, p ≈ 4): p from
//!   (n₁⁻ᵖ − n₂⁻ᵖ)/(n₀⁻ᵖ − n₁⁻ᵖ) = ρ, then e_a = d₀ n₂⁻ᵖ/(n₀⁻ᵖ − n₁⁻ᵖ);
//!
//! and the estimate is their geometric mean √(e_g e_a), which is within a
//! factor 1.7 of the true error for either law (p ≥ 1, or any q), where
//! one law alone is off by up to 3 for the other. A ladder that is not
//! converging (ρ ≥ 1) gives max(d₀, d₁) and says so
//! ([`ErrorEstimate::converging`]).
//!
//! Why coarser and not finer: the coarser solves cost (8/10)³ + (6/10)³ ≈
//! 0.73 of the run at N_W = 10, so the estimate stays within 2× the run;
//! one finer solve at 1.5 N_W alone costs 3.4×. A case too small to go
//! down (N_W − 4 below the orders reported, or P − 16 below the fewest
//! points) climbs instead: N_W, N_W + 2, N_W + 4, and the error of the
//! lowest rung is extrapolated the same way.
//!
//! Everything is dimensionless, in the unit of the quantity (Γ_l, ω).

mod curve;
pub use curve::{curve_errors, estimate_curve, estimate_key_scan, key_scan_errors};
mod warnings;
pub use warnings::{check, check_worst, check_worst_of};

use crate::accuracy::{Discretization, SolveError};
use crate::case::{Case, Method};
use crate::response::{InitialShape, free_response_from};
use pipedyn_collocation::{MAX_POINTS, MIN_POINTS};
use pipedyn_eigen::MAX_MODES;
use pipedyn_stability::{
    ComplexFrequency, Instability, InstabilityKind, OrderFrequency, StabilityAnalyzer,
    StabilityError, first_instability, orders_within, spectra,
};
use serde::Serialize;

/// Step of the GITT ladder in N_W (2 keeps the parity of the modes: a
/// symmetric problem's even and odd modes converge separately).
pub const MODES_STEP: usize = 2;
/// Step of the collocation ladder in points.
pub const POINTS_STEP: usize = 4;
/// Differences between rungs below this fraction of max(1, |value|) are
/// rounding (GITT's roots carry about 1e-13 relative; collocation's
/// rounding_rtol is 1e-9 of the spectral scale, smaller at the low roots).
pub const ROUNDING_RTOL: f64 = 1e-10;

/// Three discretizations of one method: `levels[primary]` is the case's
/// own, the two others its companions.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub struct Ladder {
    /// The method of all three.
    #[serde(serialize_with = "method_name")]
    pub method: Method,
    /// N_W (GITT) or points (collocation), ascending.
    pub levels: [usize; 3],
    /// Index of the case's own level in `levels` (2 going down, 0 going up).
    pub primary: usize,
    /// True when the estimate is the difference from the other
    /// discretization rather than a ladder of one: a GITT case with point
    /// terms, whose truncation error changes sign from one N_W to the next
    /// (a mode's value at x0 does), is estimated against collocation at
    /// `levels[0]` = `levels[1]` points, which splits the domain at x0 and
    /// converges spectrally (docs/model.md §17).
    pub reference: bool,
}

fn method_name<S: serde::Serializer>(m: &Method, s: S) -> Result<S::Ok, S::Error> {
    s.serialize_str(match m {
        Method::Gitt => "gitt",
        Method::Collocation => "collocation",
    })
}

impl Ladder {
    /// The ladder of `case` for a result that needs `orders` mode orders:
    /// down (n − 2s, n − s, n) where the lowest rung still has `orders` + 2
    /// modes (GITT) or [`MIN_POINTS`] points (collocation), up (n, n + s,
    /// n + 2s) otherwise.
    pub fn of(case: &Case, orders: usize) -> Self {
        if case.method() == Method::Gitt && has_point_terms(case) {
            let p = case.points();
            let reference = case
                .with_overrides(&[
                    ("solver.method".to_string(), "collocation".to_string()),
                    ("solver.points".to_string(), p.to_string()),
                ])
                .is_ok_and(|c| c.collocation_model().is_ok());
            if reference {
                return Self {
                    method: Method::Collocation,
                    levels: [p, p, p],
                    primary: 2,
                    reference: true,
                };
            }
        }
        let (method, n, step, floor, cap) = match case.method() {
            Method::Gitt => (
                Method::Gitt,
                case.n_w(),
                MODES_STEP,
                (orders + 2).max(2),
                MAX_MODES,
            ),
            Method::Collocation => (
                Method::Collocation,
                case.points(),
                POINTS_STEP,
                MIN_POINTS,
                MAX_POINTS,
            ),
        };
        if n >= floor + 2 * step || n + 2 * step > cap {
            Self {
                method,
                levels: [n.saturating_sub(2 * step).max(1), n - step.min(n - 1), n],
                primary: 2,
                reference: false,
            }
        } else {
            Self {
                method,
                levels: [n, n + step, n + 2 * step],
                primary: 0,
                reference: false,
            }
        }
    }

    /// The two companion levels (the ones that are not the case's own).
    pub fn companions(&self) -> [usize; 2] {
        if self.primary == 2 {
            [self.levels[0], self.levels[1]]
        } else {
            [self.levels[1], self.levels[2]]
        }
    }

    /// `case` at `level` of this ladder (its other settings kept; a GITT
    /// `"auto"` case is fixed at the level).
    pub fn case_at(&self, case: &Case, level: usize) -> Result<Case, SolveError> {
        let (key, method) = match self.method {
            Method::Gitt => ("solver.modes", "gitt"),
            Method::Collocation => ("solver.points", "collocation"),
        };
        let mut overrides = vec![
            (key.to_string(), level.to_string()),
            ("solver.method".to_string(), method.to_string()),
        ];
        if self.method == Method::Gitt {
            // `solver.orders` may not exceed `solver.modes`.
            overrides.push((
                "solver.orders".to_string(),
                case.orders().min(level).to_string(),
            ));
        }
        Ok(case.with_overrides(&overrides)?)
    }

    /// `f` on the two companion discretizations, built and run in
    /// parallel; built and run once (the result cloned) for a
    /// [`Self::reference`] estimate, whose two companions are the same.
    pub fn on_companions<T, E>(
        &self,
        case: &Case,
        f: impl Fn(&Discretization) -> Result<T, E> + Sync,
    ) -> Result<(T, T), E>
    where
        T: Clone + Send,
        E: From<SolveError> + Send,
    {
        let run = |level: usize| -> Result<T, E> {
            let model = self
                .case_at(case, level)
                .and_then(|c| Discretization::of(&c))?;
            f(&model)
        };
        let [a, b] = self.companions();
        if self.reference {
            let r = run(a)?;
            return Ok((r.clone(), r));
        }
        let (x, y) = rayon::join(|| run(a), || run(b));
        Ok((x?, y?))
    }

    /// `f` on both companions, in parallel; once (and cloned) for a
    /// [`Self::reference`] estimate, whose two companions are the same.
    pub fn both<T: Clone + Send>(&self, f: impl Fn(usize) -> T + Sync) -> (T, T) {
        let [a, b] = self.companions();
        if self.reference {
            let r = f(a);
            (r.clone(), r)
        } else {
            rayon::join(|| f(a), || f(b))
        }
    }

    /// `gitt N_W = 6, 8, 10` or `collocation 16, 24, 32 points`.
    pub fn describe(&self) -> String {
        let [a, b, c] = self.levels;
        if self.reference {
            return format!(
                "collocation {a} points (the case has point terms: GITT's error there changes sign with N_W)"
            );
        }
        match self.method {
            Method::Gitt => format!("gitt N_W = {a}, {b}, {c}"),
            Method::Collocation => format!("collocation {a}, {b}, {c} points"),
        }
    }

    /// The error estimate of the primary rung's value from the three
    /// values in ladder order, given as their two successive distances
    /// d₀ = |r₁ − r₀|, d₁ = |r₂ − r₁| (see the module's docs), for a value
    /// of magnitude `scale`: differences below [`ROUNDING_RTOL`] ×
    /// max(1, `scale`) are rounding, and a ladder made of them is
    /// converged, whatever its ratio.
    pub fn error(&self, d0: f64, d1: f64, scale: f64) -> ErrorEstimate {
        self.error_above(d0, d1, ROUNDING_RTOL * scale.abs().max(1.0))
    }

    /// [`Self::error`] with an explicit noise floor: differences up to
    /// `floor` (rounding, or a search's location tolerance) make a
    /// converged ladder whatever their ratio, with error max(d₀, d₁).
    pub fn error_above(&self, d0: f64, d1: f64, floor: f64) -> ErrorEstimate {
        if self.reference {
            // d₁ = |primary − reference|: the difference is the estimate.
            return ErrorEstimate {
                error: d1,
                converging: true,
            };
        }
        let e = extrapolate(self.levels, self.primary, d0, d1);
        if !e.converging && d0.max(d1) <= floor {
            return ErrorEstimate {
                error: d0.max(d1),
                converging: true,
            };
        }
        e
    }

    /// The estimate for values given at the primary and the two
    /// companions (`primary`, `[companion 0, companion 1]`), in any unit,
    /// with `distance` between two of them; `scale` is the value's
    /// magnitude (for the rounding floor of [`Self::error`]).
    pub fn error_of<T>(
        &self,
        primary: &T,
        companions: &[T; 2],
        distance: impl Fn(&T, &T) -> f64,
        scale: f64,
    ) -> ErrorEstimate {
        let [r0, r1, r2] = self.in_order(primary, companions);
        self.error(distance(r0, r1), distance(r1, r2), scale)
    }

    /// The primary's and the companions' values in ladder (ascending)
    /// order.
    pub fn in_order<'a, T>(&self, primary: &'a T, companions: &'a [T; 2]) -> [&'a T; 3] {
        let [a, b] = companions;
        if self.primary == 2 {
            [a, b, primary]
        } else {
            [primary, a, b]
        }
    }
}

/// True if a term of `case` acts at an interior point (a concentrated
/// part or a point support).
pub fn has_point_terms(case: &Case) -> bool {
    case.terms().iter().any(|t| {
        !t.constraints().is_empty() || t.strong_form().is_some_and(|f| !f.points.is_empty())
    })
}

/// An estimated absolute error.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct ErrorEstimate {
    /// The estimate (≥ 0, finite).
    pub error: f64,
    /// False if the ladder's differences do not shrink (ρ ≥ 1): the
    /// estimate is then only max(d₀, d₁), and the result is not in the
    /// asymptotic range of its discretization.
    pub converging: bool,
}

/// Largest p tried when fitting the algebraic law.
const MAX_RATE: f64 = 60.0;

/// See [`Ladder::error`].
pub fn extrapolate(levels: [usize; 3], primary: usize, d0: f64, d1: f64) -> ErrorEstimate {
    let not_converging = ErrorEstimate {
        error: d0.max(d1),
        converging: false,
    };
    if !(d0.is_finite() && d1.is_finite()) {
        return ErrorEstimate {
            error: f64::INFINITY,
            converging: false,
        };
    }
    if d1 == 0.0 {
        // Converged to the last digit between the two upper rungs.
        return ErrorEstimate {
            error: if primary == 2 { 0.0 } else { d0 },
            converging: true,
        };
    }
    let rho = d1 / d0;
    // ρ ≥ 1 (or NaN): the differences do not shrink.
    if rho.is_nan() || rho >= 1.0 {
        return not_converging;
    }
    let [n0, n1, n2] = levels.map(|n| n as f64);
    // Geometric: increments shrink by ρ per rung.
    let geometric = if primary == 2 {
        d1 * rho / (1.0 - rho)
    } else {
        d0 + d1 / (1.0 - rho)
    };
    // Algebraic: f(p) = (n1^-p − n2^-p)/(n0^-p − n1^-p) falls from
    // ln(n2/n1)/ln(n1/n0) at p → 0 to 0; bisection on ln p.
    let f = |p: f64| (n1.powf(-p) - n2.powf(-p)) / (n0.powf(-p) - n1.powf(-p));
    let f0 = (n2 / n1).ln() / (n1 / n0).ln();
    let algebraic = if rho < f0 && rho > f(MAX_RATE) {
        let (mut lo, mut hi) = (1e-3_f64.ln(), MAX_RATE.ln());
        for _ in 0..80 {
            let mid = 0.5 * (lo + hi);
            if f(mid.exp()) > rho {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        let p = (0.5 * (lo + hi)).exp();
        let c = d0 / (n0.powf(-p) - n1.powf(-p));
        let target = [n0, n1, n2][primary];
        c * target.powf(-p)
    } else {
        geometric
    };
    ErrorEstimate {
        error: (geometric * algebraic).sqrt(),
        converging: true,
    }
}

/// |a − b| of two complex frequencies.
pub fn omega_distance(a: &ComplexFrequency, b: &ComplexFrequency) -> f64 {
    (a.re - b.re).hypot(a.im - b.im)
}

/// The lowest orders at Γ_l as `frequencies` reports them: each root's own
/// tolerance, then the orders ([`orders_within`]).
pub fn orders_at(model: &Discretization, gamma_l: f64) -> Result<Vec<OrderFrequency>, SolveError> {
    let mut an = StabilityAnalyzer::new(model);
    let (all, tol) = an.frequencies_with_tolerance(gamma_l)?;
    let all = all.to_vec();
    Ok(orders_within(&all, &tol))
}

/// Per-order error estimates of the orders `primary` (computed on `case`'s
/// own discretization at `gamma_l`), on the ladder for `reported` orders
/// (`solver.orders`): `None` where a companion lacks the order or gives it
/// another slot kind (the ladder does not describe one state there).
pub fn order_errors(
    case: &Case,
    gamma_l: f64,
    primary: &[OrderFrequency],
    reported: usize,
) -> Result<(Ladder, Vec<Option<ErrorEstimate>>), SolveError> {
    let ladder = Ladder::of(case, reported);
    let (oa, ob) = ladder.on_companions(case, |m| orders_at(m, gamma_l))?;
    Ok((ladder, order_estimates(&ladder, primary, &oa, &ob)))
}

/// Each order of `primary` against the same order of the companions' `a`
/// and `b`: `None` where a companion lacks it or gives it another slot
/// kind.
fn order_estimates(
    ladder: &Ladder,
    primary: &[OrderFrequency],
    a: &[OrderFrequency],
    b: &[OrderFrequency],
) -> Vec<Option<ErrorEstimate>> {
    primary
        .iter()
        .enumerate()
        .map(|(k, p)| {
            let (x, y) = (a.get(k)?, b.get(k)?);
            (x.slot == p.slot && y.slot == p.slot).then(|| {
                ladder.error_of(&p.omega, &[x.omega, y.omega], omega_distance, p.omega.abs())
            })
        })
        .collect()
}

/// The estimate of an optional scalar on the ladder: `None` unless the
/// primary and both companions have a value.
pub fn scalar_error(
    ladder: &Ladder,
    primary: Option<f64>,
    companions: [Option<f64>; 2],
) -> Option<ErrorEstimate> {
    let p = primary?;
    let [a, b] = companions;
    Some(ladder.error_of(&p, &[a?, b?], |x, y| (x - y).abs(), p))
}

/// The estimates of a `critical` result.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct CriticalErrors {
    /// The ladder they come from.
    pub ladder: Ladder,
    /// Of Γ_l,cr, the first loss of stability (`None`: no value, or a
    /// companion finds another kind or mode first).
    pub gamma_l_cr: Option<ErrorEstimate>,
    /// Of ω at that onset.
    pub omega: Option<ErrorEstimate>,
    /// Of the first divergence Γ_l.
    pub gamma_l_divergence: Option<ErrorEstimate>,
}

/// Error estimates of the first instability `first` and first divergence
/// `divergence` that `case`'s own discretization found on [0, `gamma_max`]:
/// both computed again on the ladder's companions. A companion that finds
/// another kind or mode first, or cannot decide, leaves the estimate
/// `None` (the ladder does not describe one onset).
pub fn critical_errors(
    case: &Case,
    gamma_max: f64,
    first: Option<&Instability>,
    divergence: Option<f64>,
) -> Result<CriticalErrors, SolveError> {
    let ladder = Ladder::of(case, case.orders());
    let (ra, rb) = ladder.on_companions(case, |m| {
        let first = match first_instability(m, gamma_max) {
            Ok(f) => f,
            // A rung that cannot decide, or whose onset is in its highest
            // mode, has no value to compare (docs/model.md §12).
            Err(StabilityError::Undecided { .. } | StabilityError::Unresolved { .. }) => None,
            Err(e) => return Err(SolveError::from(e)),
        };
        Ok((first, m.critical_gamma(gamma_max)?))
    })?;
    let same = |c: &Option<Instability>| -> Option<Instability> {
        let (c, p) = (c.as_ref()?, first?);
        (c.kind == p.kind && c.mode == p.mode).then_some(*c)
    };
    let (fa, fb) = (same(&ra.0), same(&rb.0));
    let gamma_l_cr = match (first, &fa, &fb) {
        (Some(p), Some(x), Some(y)) => Some(ladder.error_of(
            &p.gamma_l,
            &[x.gamma_l, y.gamma_l],
            |u, v| (u - v).abs(),
            p.gamma_l,
        )),
        _ => None,
    };
    // A divergence's ω at onset is 0 by definition (what is computed is
    // the locator's residual): no estimate.
    let omega = match (first, &fa, &fb) {
        (Some(p), _, _) if p.kind == InstabilityKind::Divergence => None,
        (Some(p), Some(x), Some(y)) => {
            Some(ladder.error_of(&p.omega, &[x.omega, y.omega], omega_distance, p.omega.abs()))
        }
        _ => None,
    };
    Ok(CriticalErrors {
        ladder,
        gamma_l_cr,
        omega,
        gamma_l_divergence: scalar_error(&ladder, divergence, [ra.1, rb.1]),
    })
}

/// Error estimates of located values (events, stability changes): each
/// primary `(key, value)` is matched with the companion value of the same
/// key nearest to it, in each companion; `None` where a companion has no
/// value with that key. `resolution` is the search's location tolerance:
/// differences within it are noise ([`Ladder::error_above`]).
pub fn matched_errors<K: PartialEq>(
    ladder: &Ladder,
    primary: &[(K, f64)],
    companions: [&[(K, f64)]; 2],
    resolution: f64,
) -> Vec<Option<ErrorEstimate>> {
    let nearest = |set: &[(K, f64)], key: &K, v: f64| -> Option<f64> {
        set.iter()
            .filter(|(k, _)| k == key)
            .map(|&(_, x)| x)
            .min_by(|a, b| (a - v).abs().total_cmp(&(b - v).abs()))
    };
    primary
        .iter()
        .map(|(key, v)| {
            let a = nearest(companions[0], key, *v)?;
            let b = nearest(companions[1], key, *v)?;
            let (r0, r1, r2) = if ladder.primary == 2 {
                (a, b, *v)
            } else {
                (*v, a, b)
            };
            let floor = resolution.max(ROUNDING_RTOL * v.abs().max(1.0));
            Some(ladder.error_above((r1 - r0).abs(), (r2 - r1).abs(), floor))
        })
        .collect()
}

/// One estimate per order at each point of a sweep (`None` where it
/// could not be made).
pub type PointEstimates = Vec<Vec<Option<ErrorEstimate>>>;

/// Per-point, per-order estimates of a sweep: `primary[i]` are the lowest
/// orders at `grid[i]` on `case`'s own discretization (a failed point is
/// `None`), compared order by order with the ladder's companions at the
/// same Γ_l ([`pipedyn_stability::spectra`], in parallel). `None` where a
/// companion fails, lacks the order or gives it another slot kind.
pub fn sweep_errors(
    case: &Case,
    grid: &[f64],
    primary: &[Option<&[OrderFrequency]>],
    reported: usize,
) -> Result<(Ladder, PointEstimates), SolveError> {
    let ladder = Ladder::of(case, reported);
    let (sa, sb) = ladder.on_companions(case, |m| Ok::<_, SolveError>(spectra(m, grid)))?;
    let errors = primary
        .iter()
        .zip(sa.iter().zip(&sb))
        .map(|(p, (x, y))| match (p, x, y) {
            (Some(p), Ok(x), Ok(y)) => order_estimates(&ladder, p, &x.orders, &y.orders),
            _ => vec![None; p.map_or(0, |p| p.len())],
        })
        .collect();
    Ok((ladder, errors))
}

/// The estimates of one mode shape: of its ω and of its shape (max over
/// the grid of |Δw|, with w normalized to max |w| = 1, real there).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct ShapeErrors {
    /// Of ω.
    pub omega: Option<ErrorEstimate>,
    /// Of w(x), in the max norm.
    pub shape: Option<ErrorEstimate>,
}

/// Estimates of `primary` (the mode shapes of `case` at `gamma_l` on
/// `points` grid points, [`crate::shapes::mode_shapes`]): the same shapes
/// on the ladder's companions, order by order; `None` where a companion
/// lacks the order or gives it another slot.
pub fn shape_errors(
    case: &Case,
    gamma_l: f64,
    primary: &crate::shapes::ModeShapes,
    points: usize,
) -> Result<(Ladder, Vec<ShapeErrors>), SolveError> {
    let count = primary.shapes.len();
    let ladder = Ladder::of(case, count);
    let at = |level: usize| -> Option<crate::shapes::ModeShapes> {
        let c = ladder.case_at(case, level).ok()?;
        crate::shapes::mode_shapes(&c, gamma_l, count.min(c.n_w()), points).ok()
    };
    let (sa, sb) = ladder.both(at);
    let errors = primary
        .shapes
        .iter()
        .enumerate()
        .map(|(k, p)| {
            let pair = sa
                .as_ref()
                .and_then(|s| s.shapes.get(k))
                .zip(sb.as_ref().and_then(|s| s.shapes.get(k)))
                .filter(|(x, y)| x.slot == p.slot && y.slot == p.slot);
            let Some((x, y)) = pair else {
                return ShapeErrors {
                    omega: None,
                    shape: None,
                };
            };
            let shape_distance = |u: &Vec<faer::c64>, v: &Vec<faer::c64>| {
                u.iter()
                    .zip(v)
                    .map(|(a, b)| (a.re - b.re).hypot(a.im - b.im))
                    .fold(0.0, f64::max)
            };
            ShapeErrors {
                omega: Some(ladder.error_of(
                    &p.omega,
                    &[x.omega, y.omega],
                    omega_distance,
                    p.omega.abs(),
                )),
                shape: Some(ladder.error_of(
                    &p.values,
                    &[x.values.clone(), y.values.clone()],
                    shape_distance,
                    1.0,
                )),
            }
        })
        .collect();
    Ok((ladder, errors))
}

/// The estimates of one row of a truncation study
/// ([`crate::accuracy::truncation_errors`]): the largest over the orders
/// of ω's estimate, and Γ_l,cr's (the first divergence).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct TruncationEstimate {
    /// max over the orders of the estimate of |Δω| (`None` if one order
    /// has none).
    pub omega: Option<ErrorEstimate>,
    /// Of Γ_l,cr (`None` without a divergence, or if a companion has none).
    pub gamma_l_cr: Option<ErrorEstimate>,
}

/// Estimates of a truncation study's row: `case` at `n_w` terms (GITT),
/// whose lowest orders at `gamma_l` are `orders` and first divergence
/// `gamma_l_cr`, on that row's own ladder. This is what `convergence`
/// shows beside the error measured against the collocation reference.
pub fn truncation_estimate(
    case: &Case,
    n_w: usize,
    gamma_l: f64,
    orders: &[OrderFrequency],
    gamma_l_cr: Option<f64>,
) -> Result<TruncationEstimate, SolveError> {
    let row = case.with_overrides(&[
        ("solver.modes".into(), n_w.to_string()),
        ("solver.method".into(), "gitt".into()),
        (
            "solver.orders".into(),
            orders.len().clamp(1, n_w).to_string(),
        ),
    ])?;
    let ladder = Ladder::of(&row, orders.len());
    let gmax = case.gamma_max();
    // One build and solve of each companion serves both quantities.
    let ((oa, ga), (ob, gb)) = ladder.on_companions(&row, |m| {
        Ok::<_, SolveError>((orders_at(m, gamma_l)?, m.critical_gamma(gmax)?))
    })?;
    let errs = order_estimates(&ladder, orders, &oa, &ob);
    let omega = errs.iter().try_fold(
        ErrorEstimate {
            error: 0.0,
            converging: true,
        },
        |acc, e| {
            e.map(|e| ErrorEstimate {
                error: acc.error.max(e.error),
                converging: acc.converging && e.converging,
            })
        },
    );
    Ok(TruncationEstimate {
        omega,
        gamma_l_cr: scalar_error(&ladder, gamma_l_cr, [ga, gb]),
    })
}

/// The error estimate of each beam eigenvalue μ_i of `case`'s end
/// conditions (`pipedyn modes`): one Newton step on the characteristic
/// determinant, |D(μ)/D'(μ)| (D' by a central difference), which is the
/// distance to the root to first order. The eigenvalues are not truncated
/// (no ladder applies); this measures the root finder. `None` where D' is
/// zero or not finite (a rigid-body mode at μ = 0 is exact: 0).
pub fn mode_errors(case: &Case, mu: &[f64]) -> Vec<Option<f64>> {
    let d = |m: f64| pipedyn_eigen::characteristic_determinant(case.top(), case.bottom(), m).ok();
    mu.iter()
        .map(|&m| {
            if m == 0.0 {
                return Some(0.0);
            }
            let h = 1e-6 * m.max(1.0);
            let (f, fp, fm) = (d(m)?, d(m + h)?, d(m - h)?);
            let slope = (fp - fm) / (2.0 * h);
            let step = (f / slope).abs();
            (slope != 0.0 && step.is_finite()).then_some(step)
        })
        .collect()
}

/// The error estimate of a free-response trace w(`at`, τ) (`primary`, on
/// `case`'s own N_W, [`crate::response::free_response_from`]): the same
/// response on the ladder's companions, distance the max over the τ
/// samples of |Δw|. `None` if a companion fails.
pub fn trace_error(
    case: &Case,
    gamma_l: f64,
    (w0, v0): (&InitialShape, &InitialShape),
    at: f64,
    taus: &[f64],
    primary: &[f64],
) -> Option<ErrorEstimate> {
    let ladder = Ladder::of(case, case.orders());
    let trace = |level: usize| -> Option<Vec<f64>> {
        let c = ladder.case_at(case, level).ok()?;
        free_response_from(&c, gamma_l, w0, v0)
            .ok()?
            .trace(at, taus)
            .ok()
    };
    let (ta, tb) = ladder.both(trace);
    let distance = |u: &Vec<f64>, v: &Vec<f64>| {
        u.iter()
            .zip(v)
            .map(|(x, y)| (x - y).abs())
            .fold(0.0, f64::max)
    };
    let scale = primary.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
    Some(ladder.error_of(&primary.to_vec(), &[ta?, tb?], distance, scale))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ladder_of(law: impl Fn(f64) -> f64, levels: [usize; 3]) -> (f64, ErrorEstimate) {
        let r = levels.map(|n| law(n as f64));
        let e = extrapolate(levels, 2, (r[1] - r[0]).abs(), (r[2] - r[1]).abs());
        (law(levels[2] as f64), e)
    }

    // The estimator against the two laws it is built for: within a factor
    // 1.8 of the true error for p = 1 … 8 and q = 0.05 … 0.8 per rung.
    #[test]
    fn algebraic_and_geometric_laws_are_estimated_within_a_factor_two() {
        for n in [10, 20, 40] {
            let levels = [n - 4, n - 2, n];
            for p in [1.0, 2.0, 3.0, 4.0, 6.0, 8.0] {
                let (truth, e) = ladder_of(|x| 3.0 * x.powf(-p), levels);
                let ratio = e.error / truth;
                assert!(
                    e.converging && (1.0 / 1.8..1.8).contains(&ratio),
                    "n {n} p {p}: {ratio}"
                );
            }
            for q in [0.05_f64, 0.2, 0.5, 0.8] {
                let (truth, e) = ladder_of(|x| 2.0 * q.powf(x / 2.0), levels);
                let ratio = e.error / truth;
                assert!(
                    e.converging && (1.0 / 1.8..1.8).contains(&ratio),
                    "n {n} q {q}: {ratio}"
                );
            }
        }
    }

    #[test]
    fn a_ladder_that_does_not_converge_says_so() {
        let e = extrapolate([6, 8, 10], 2, 1e-3, 2e-3);
        assert!(!e.converging);
        assert_eq!(e.error, 2e-3);
        let e = extrapolate([6, 8, 10], 2, 0.0, 0.0);
        assert!(e.converging && e.error == 0.0);
    }

    #[test]
    fn going_up_estimates_the_lowest_rung() {
        let levels = [4, 6, 8];
        let r = levels.map(|n| (n as f64).powf(-2.0));
        let e = extrapolate(levels, 0, (r[1] - r[0]).abs(), (r[2] - r[1]).abs());
        let ratio = e.error / r[0];
        assert!((1.0 / 1.8..1.8).contains(&ratio), "{ratio}");
    }
}
