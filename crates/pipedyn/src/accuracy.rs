//! The discretization a case selects, and GITT's true truncation error
//! measured against a converged collocation reference.
//!
//! - [`Discretization`]: GITT ([`TruncatedModel`]) or Chebyshev collocation
//!   ([`CollocationModel`]); a [`SystemFamily`], so every analysis of
//!   [`pipedyn_stability`] runs on either, plus [`Discretization::critical_gamma`]
//!   (each method has its own divergence test) and [`Discretization::orders`].
//! - [`reference()`]: Γ_l,cr and the lowest orders by collocation at two
//!   numbers of points, the second showing the first's own convergence.
//! - [`truncation_errors`]: each N_W's absolute error against the reference.
//! - [`auto_truncation`]: `solver.modes = "auto"`, the cheapest
//!   discretization (GITT, then collocation) whose estimated error
//!   ([`crate::estimate`]) is below `solver.tolerance`.
//!
//! Everything is dimensionless (docs/model.md §2).

use crate::case::{Case, CaseError, MAX_AUTO_MODES, Method};
use faer::Mat;
use pipedyn_collocation::{CollocationError, CollocationModel, MAX_POINTS};
use pipedyn_stability::{OrderFrequency, StabilityAnalyzer, StabilityError, orders};
use pipedyn_transform::{SystemFamily, TruncatedModel, TruncatedSystem};

/// Extra collocation points of the second reference: its difference from
/// the first is the reference's own error estimate.
pub const REFERENCE_EXTRA_POINTS: usize = 8;

/// A failed computation (the case itself was valid).
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum SolveError {
    /// The case could not be built.
    #[error(transparent)]
    Case(#[from] CaseError),
    /// The stability analysis failed.
    #[error(transparent)]
    Stability(#[from] StabilityError),
    /// The collocation solve failed.
    #[error(transparent)]
    Collocation(#[from] CollocationError),
    /// The reference is not converged well enough for the request.
    #[error(
        "the collocation reference is not converged enough: its own error estimate {estimate:.2e} is above {limit:.2e} (raise solver.points or the tolerance)"
    )]
    ReferenceNotConverged {
        /// |reference(P + 8) − reference(P)|.
        estimate: f64,
        /// What the request needed.
        limit: f64,
    },
    /// No N_W up to [`MAX_AUTO_MODES`] met the tolerance.
    #[error(
        "solver.modes = \"auto\": no N_W <= {max} has an error below solver.tolerance = {tolerance:.1e} (best {best:.2e} at N_W = {best_n_w})"
    )]
    ToleranceNotMet {
        /// Largest N_W tried.
        max: usize,
        /// The requested tolerance.
        tolerance: f64,
        /// Smallest error seen.
        best: f64,
        /// Where.
        best_n_w: usize,
    },
}

/// The system family a case selects (`solver.method`).
#[derive(Clone, Debug)]
// One value per command, never stored in bulk: the size difference of
// the variants costs nothing, and boxing would only add an indirection.
#[allow(clippy::large_enum_variant)]
pub enum Discretization {
    /// GITT with N_W terms.
    Gitt(TruncatedModel),
    /// Chebyshev collocation.
    Collocation(CollocationModel),
}

impl Discretization {
    /// Builds what `solver.method` selects (GITT's N_W from
    /// `solver.modes`; with `"auto"` see [`auto_truncation`]).
    pub fn of(case: &Case) -> Result<Self, SolveError> {
        Self::resolve(case).map(|(d, _)| d)
    }

    /// [`Self::of`], with what `solver.modes = "auto"` chose (`None`
    /// otherwise), so that callers can report the N_W and its estimate.
    pub fn resolve(case: &Case) -> Result<(Self, Option<AutoTruncation>), SolveError> {
        Ok(match case.method() {
            Method::Gitt if case.auto_modes() => {
                let pick = auto_truncation(case)?;
                let model = match pick.method {
                    Method::Gitt => Self::Gitt(pick.case.model()?),
                    Method::Collocation => Self::Collocation(pick.case.collocation_model()?),
                };
                (model, Some(pick))
            }
            Method::Gitt => (Self::Gitt(case.model()?), None),
            Method::Collocation => (Self::Collocation(case.collocation_model()?), None),
        })
    }

    fn inner(&self) -> &dyn SystemFamily {
        match self {
            Self::Gitt(m) => m,
            Self::Collocation(m) => m,
        }
    }

    /// Γ_l,cr on [0, `gamma_max`] by the method's own divergence test:
    /// λ_min of K for GITT's symmetric K, det K = 0 through an eigenvalue
    /// problem for collocation's non-symmetric K.
    pub fn critical_gamma(&self, gamma_max: f64) -> Result<Option<f64>, SolveError> {
        Ok(match self {
            Self::Gitt(m) => pipedyn_stability::critical_gamma(m, gamma_max)?,
            // With a neutral rigid-body mode (ω = 0 at every Γ_l, det K ≡ 0)
            // the general det K search of `stability` on the deflated
            // family, as for GITT (docs/model.md §12).
            Self::Collocation(m)
                if pipedyn_stability::RigidDeflated::of(m, gamma_max).is_some() =>
            {
                pipedyn_stability::critical_gamma(m, gamma_max)?
            }
            Self::Collocation(m) => pipedyn_collocation::critical_gamma(m, gamma_max)?,
        })
    }

    /// The lowest `k` orders at Γ_l (spurious collocation roots dropped).
    pub fn orders(&self, gamma_l: f64, k: usize) -> Result<Vec<OrderFrequency>, SolveError> {
        let mut an = StabilityAnalyzer::new(self);
        let mut o = orders(an.frequencies(gamma_l)?);
        o.truncate(k);
        Ok(o)
    }

    /// A short name: `gitt N_W = 10` or `collocation 40 points`.
    pub fn describe(&self) -> String {
        match self {
            // N_W, the basis size (the order is N_W − c with c point
            // supports).
            Self::Gitt(m) => format!("gitt N_W = {}", m.operators().order()),
            Self::Collocation(m) => format!("collocation {} points", m.points()),
        }
    }
}

impl SystemFamily for Discretization {
    fn order(&self) -> usize {
        self.inner().order()
    }
    fn system_into(&self, gamma_l: f64, out: &mut TruncatedSystem) {
        self.inner().system_into(gamma_l, out)
    }
    fn stiffness_into(&self, gamma_l: f64, out: &mut Mat<f64>) {
        self.inner().stiffness_into(gamma_l, out)
    }
    fn frequency_limit(&self) -> f64 {
        self.inner().frequency_limit()
    }
    fn rounding_rtol(&self) -> f64 {
        self.inner().rounding_rtol()
    }
}

/// One collocation result: Γ_l,cr and the lowest orders at Γ_l.
#[derive(Clone, Debug, PartialEq)]
pub struct ReferencePoint {
    /// Collocation points.
    pub points: usize,
    /// Γ_l,cr (`None`: no divergence up to `solver.gamma_max`).
    pub gamma_l_cr: Option<f64>,
    /// The lowest orders at the study's Γ_l.
    pub orders: Vec<OrderFrequency>,
}

/// The collocation reference at `solver.points` and at
/// `solver.points + 8` (capped at [`MAX_POINTS`]).
#[derive(Clone, Debug, PartialEq)]
pub struct Reference {
    /// At `solver.points`: what errors are measured against.
    pub main: ReferencePoint,
    /// With more points: `main`'s own convergence.
    pub check: ReferencePoint,
}

impl Reference {
    /// The reference's own error estimate: max over Γ_l,cr and the orders
    /// of |check − main| (0 when the second order could not be raised).
    pub fn self_error(&self) -> f64 {
        let cr = match (self.main.gamma_l_cr, self.check.gamma_l_cr) {
            (Some(a), Some(b)) => (a - b).abs(),
            (None, None) => 0.0,
            _ => f64::INFINITY,
        };
        cr.max(max_order_error(&self.main.orders, &self.check.orders))
    }
}

/// max_i |ω_i(a) − ω_i(b)| over the orders both have (complex modulus);
/// infinite if a slot kind differs (the two do not describe the same state).
pub fn max_order_error(a: &[OrderFrequency], b: &[OrderFrequency]) -> f64 {
    a.iter().zip(b).fold(0.0_f64, |m, (x, y)| {
        if x.slot != y.slot {
            f64::INFINITY
        } else {
            m.max((x.omega.re - y.omega.re).hypot(x.omega.im - y.omega.im))
        }
    })
}

fn reference_point(
    case: &Case,
    points: usize,
    gamma_l: f64,
    k: usize,
) -> Result<ReferencePoint, SolveError> {
    let model = Discretization::Collocation(
        case.with_override("solver.points", &points.to_string())?
            .collocation_model()?,
    );
    Ok(ReferencePoint {
        points,
        gamma_l_cr: model.critical_gamma(case.gamma_max())?,
        orders: model.orders(gamma_l, k)?,
    })
}

/// The collocation reference of `case` (its `solver.points`) for the lowest
/// `k` orders at `gamma_l`, with its own convergence check.
pub fn reference(case: &Case, gamma_l: f64, k: usize) -> Result<Reference, SolveError> {
    let p = case.points();
    let q = (p + REFERENCE_EXTRA_POINTS).min(MAX_POINTS);
    let (main, check) = rayon::join(
        || reference_point(case, p, gamma_l, k),
        || reference_point(case, q, gamma_l, k),
    );
    Ok(Reference {
        main: main?,
        check: check?,
    })
}

/// One truncation order's results and their errors against the reference.
#[derive(Clone, Debug, PartialEq)]
pub struct TruncationError {
    /// N_W.
    pub n_w: usize,
    /// GITT's lowest orders at Γ_l.
    pub orders: Vec<OrderFrequency>,
    /// GITT's Γ_l,cr.
    pub gamma_l_cr: Option<f64>,
    /// max |Δω| over the reported orders, against the reference.
    pub error: f64,
    /// |ΔΓ_l,cr| against the reference (`None` if either has none).
    pub gamma_l_cr_error: Option<f64>,
}

impl TruncationError {
    /// The same results with `error` and `gamma_l_cr_error` measured
    /// against `reference` (its `main` point).
    pub fn against(mut self, reference: &Reference) -> Self {
        self.error = max_order_error(&self.orders, &reference.main.orders);
        self.gamma_l_cr_error = self
            .gamma_l_cr
            .zip(reference.main.gamma_l_cr)
            .map(|(a, b)| (a - b).abs());
        self
    }
}

/// GITT at each N_W of `n_ws` (the case's other settings): the lowest `k`
/// orders at `gamma_l` and Γ_l,cr, in parallel. Errors are NaN / `None`
/// until measured with [`TruncationError::against`]. Rows fail
/// individually. `on_row` is called after each row, from any thread; a
/// row not begun when the thread's cancellation flag is set fails with
/// `Cancelled`.
pub fn truncation_errors(
    case: &Case,
    n_ws: &[usize],
    gamma_l: f64,
    k: usize,
    on_row: &(dyn Fn() + Sync),
) -> Vec<Result<TruncationError, SolveError>> {
    use rayon::prelude::*;
    n_ws.par_iter()
        .map(|&n_w| {
            let row = truncation_row(case, n_w, gamma_l, k);
            on_row();
            row
        })
        .collect()
}

/// One row of [`truncation_errors`].
fn truncation_row(
    case: &Case,
    n_w: usize,
    gamma_l: f64,
    k: usize,
) -> Result<TruncationError, SolveError> {
    if pipedyn_numeric::cancel::requested() {
        return Err(StabilityError::Cancelled.into());
    }
    let c = case.with_overrides(&[
        ("solver.modes".into(), n_w.to_string()),
        ("solver.method".into(), "gitt".into()),
    ])?;
    let model = Discretization::Gitt(c.model()?);
    Ok(TruncationError {
        n_w,
        orders: model.orders(gamma_l, k)?,
        gamma_l_cr: model.critical_gamma(case.gamma_max())?,
        error: f64::NAN,
        gamma_l_cr_error: None,
    })
}

/// What `solver.modes = "auto"` chose.
#[derive(Clone, Debug)]
pub struct AutoTruncation {
    /// The method chosen (GITT first; collocation if GITT cannot meet the
    /// tolerance up to [`MAX_AUTO_MODES`]).
    pub method: Method,
    /// The chosen N_W (GITT) or number of points (collocation).
    pub n_w: usize,
    /// The chosen discretization's estimated error ([`crate::estimate`]),
    /// the largest over the quantities measured.
    pub estimate: f64,
    /// What was measured: `"gamma_l_cr"` (the first instability, with ω at
    /// a flutter onset) and the lowest orders at Γ_l = 0, or
    /// `"frequencies"` alone when the case is stable up to `gamma_max`.
    pub quantity: &'static str,
    /// True if `estimate` ≤ [`AUTO_MARGIN`] × `solver.tolerance`; false:
    /// no discretization tried met it, and this is the most accurate one
    /// (the command warns).
    pub met: bool,
    /// `solver.tolerance`.
    pub tolerance: f64,
    /// The case with `solver.method` and `solver.modes` (or
    /// `solver.points`) set to the choice, and `solver.tolerance` kept.
    pub case: Case,
}

impl AutoTruncation {
    /// `gitt N_W = 24` or `collocation 40 points`: what was chosen.
    pub fn case_label(&self) -> String {
        match self.method {
            Method::Gitt => format!("gitt N_W = {}", self.n_w),
            Method::Collocation => format!("collocation {} points", self.n_w),
        }
    }
}

/// The fraction of `solver.tolerance` an estimate must be below for
/// `"auto"` to accept it: the estimator may be low by up to 1.8×
/// (docs/model.md §17), and `"auto"` measures at Γ_l = 0 and at half the
/// onset, not at every Γ_l a command may ask for (clamped–clamped at
/// Γ_l = 4 was 1.1e-6 off with 0.5); 0.25 keeps the true error below the
/// tolerance on every configuration of the validation.
pub const AUTO_MARGIN: f64 = 0.25;

/// The GITT truncation orders `"auto"` tries, ascending (each with its
/// ladder N_W − 4, N_W − 2).
fn gitt_candidates(orders: usize) -> Vec<usize> {
    let start = (orders + 6).max(10);
    let mut v: Vec<usize> = (start..=40).step_by(2).collect();
    v.extend((44..=MAX_AUTO_MODES).step_by(4));
    v
}

/// Above this N_W GITT costs more than collocation at 32 points (a
/// 64 × 64 companion against about 60 × 60): `"auto"` tries collocation
/// before going further, and GITT beyond it only if collocation refuses
/// the case or does not meet the tolerance.
pub const GITT_BEFORE_COLLOCATION: usize = 32;

/// True once three GITT estimates, extrapolated at their own algebraic
/// rate to [`GITT_BEFORE_COLLOCATION`], stay ten times above `target` (or
/// do not fall at all): GITT is left for collocation instead of being
/// computed further for nothing (a tip mass converges as N_W⁻², issue 22).
fn gitt_is_hopeless(history: &[(f64, f64)], target: f64) -> bool {
    if history.len() < 3 {
        return false;
    }
    let (n1, e1) = history[0];
    let (n2, e2) = history[history.len() - 1];
    let p = (e1 / e2).ln() / (n2 / n1).ln();
    // Not falling (or NaN): hopeless.
    if p.is_nan() || p <= 0.0 {
        return true;
    }
    e2 * (n2 / GITT_BEFORE_COLLOCATION as f64).powf(p) > 10.0 * target
}

/// The collocation point counts `"auto"` tries after GITT.
const POINT_CANDIDATES: [usize; 6] = [32, 40, 48, 64, 80, 96];

/// What `"auto"` measures at one discretization.
#[derive(Clone, Debug)]
struct Probe {
    first: Option<pipedyn_stability::Instability>,
    orders: Vec<OrderFrequency>,
}

fn probe(case: &Case, gamma_probe: f64) -> Result<Probe, SolveError> {
    let model = Discretization::of(case)?;
    let first = match pipedyn_stability::first_instability(&model, case.gamma_max()) {
        Ok(f) => f,
        // Undecided, or an onset in the highest mode: no value to compare.
        Err(StabilityError::Undecided { .. } | StabilityError::Unresolved { .. }) => None,
        Err(e) => return Err(e.into()),
    };
    let k = case.orders();
    let mut orders = crate::estimate::orders_at(&model, 0.0)?;
    orders.truncate(k);
    // With flow too: at Γ_l = 0 GITT is exact for the bare beam.
    let mut flowing = crate::estimate::orders_at(&model, gamma_probe)?;
    flowing.truncate(k);
    orders.extend(flowing);
    Ok(Probe { first, orders })
}

/// The Γ_l at which `"auto"` also measures the lowest orders: half the
/// first onset of `case` at its own discretization (half `gamma_max` if it
/// is stable there), inside the stable range where the orders' slots are
/// the same at every rung. Public so that checks can use the same point.
pub fn auto_probe_gamma(case: &Case) -> Result<f64, SolveError> {
    let fixed = if case.auto_modes() && case.method() == Method::Gitt {
        case.with_override("solver.modes", &crate::case::DEFAULT_MODES.to_string())?
    } else {
        case.clone()
    };
    let model = Discretization::of(&fixed)?;
    let onset = match pipedyn_stability::first_instability(&model, case.gamma_max()) {
        Ok(f) => f.map(|i| i.gamma_l),
        // Undecided, or an onset in the highest mode: no value to compare.
        Err(StabilityError::Undecided { .. } | StabilityError::Unresolved { .. }) => None,
        Err(e) => return Err(e.into()),
    };
    Ok(0.5 * onset.unwrap_or(case.gamma_max()))
}

/// [`probe_error`] of three rungs (ascending), and what it measured:
/// `"gamma_l_cr"` if the primary rung has an onset, `"frequencies"`.
fn judge(ladder: &crate::estimate::Ladder, rungs: &[Probe]) -> (f64, &'static str) {
    let quantity = if rungs[2].first.is_some() {
        "gamma_l_cr"
    } else {
        "frequencies"
    };
    (
        probe_error(ladder, [&rungs[0], &rungs[1], &rungs[2]]),
        quantity,
    )
}

/// The ladder estimate of the probes at three rungs (ascending), the
/// primary the last: the largest over Γ_l,cr, ω at a flutter onset and
/// the lowest orders at Γ_l = 0; infinite if the rungs disagree on the
/// kind or mode of the onset, or on an order's slot.
fn probe_error(ladder: &crate::estimate::Ladder, p: [&Probe; 3]) -> f64 {
    use crate::estimate::omega_distance;
    let mut worst = 0.0_f64;
    let mut take = |e: crate::estimate::ErrorEstimate| {
        worst = worst.max(if e.converging { e.error } else { f64::INFINITY });
    };
    match (&p[0].first, &p[1].first, &p[2].first) {
        (None, None, None) => {}
        (Some(a), Some(b), Some(c))
            if a.kind == c.kind && b.kind == c.kind && a.mode == c.mode && b.mode == c.mode =>
        {
            take(ladder.error(
                (b.gamma_l - a.gamma_l).abs(),
                (c.gamma_l - b.gamma_l).abs(),
                c.gamma_l,
            ));
            if c.kind == pipedyn_stability::InstabilityKind::Flutter {
                take(ladder.error(
                    omega_distance(&a.omega, &b.omega),
                    omega_distance(&b.omega, &c.omega),
                    c.omega.abs(),
                ));
            }
        }
        _ => return f64::INFINITY,
    }
    for (k, o) in p[2].orders.iter().enumerate() {
        let (Some(a), Some(b)) = (p[0].orders.get(k), p[1].orders.get(k)) else {
            return f64::INFINITY;
        };
        if a.slot != o.slot || b.slot != o.slot {
            return f64::INFINITY;
        }
        take(ladder.error(
            omega_distance(&a.omega, &b.omega),
            omega_distance(&b.omega, &o.omega),
            o.omega.abs(),
        ));
    }
    worst
}

/// `solver.modes = "auto"`: the cheapest discretization whose estimated
/// error ([`crate::estimate`]: the ladder N_W − 4, N_W − 2, N_W) is below
/// [`AUTO_MARGIN`] × `solver.tolerance` on the first instability (Γ_l,cr,
/// ω at a flutter onset) and the lowest `solver.orders` orders at
/// Γ_l = 0 and at [`auto_probe_gamma`]: GITT at N_W = max(orders + 6,
/// 10), 12, … 32, then collocation at 32 … 96 points (its ladder P − 8,
/// P − 4, P), then GITT at 34 … 60; with point terms collocation first. A
/// discretization collocation refuses is skipped. If none meets the
/// tolerance, the most accurate one tried is returned with `met = false`
/// (it never fails for want of accuracy; the commands warn).
///
/// # Errors
///
/// Only if no discretization could be computed at all.
pub fn auto_truncation(case: &Case) -> Result<AutoTruncation, SolveError> {
    use crate::estimate::Ladder;
    let tolerance = case.tolerance();
    let tol_text = format!("{tolerance:e}");
    let fixed = |method: &str, key: &str, n: usize| -> Result<Case, SolveError> {
        Ok(case.with_overrides(&[
            ("solver.method".into(), method.into()),
            (key.into(), n.to_string()),
            ("solver.orders".into(), case.orders().to_string()),
            ("solver.tolerance".into(), tol_text.clone()),
        ])?)
    };
    let gamma_probe = auto_probe_gamma(case)?;
    let mut best: Option<AutoTruncation> = None;
    let mut last_error = None;
    let mut consider =
        |method: Method, n: usize, estimate: f64, quantity: &'static str, c: Case| {
            let met = estimate <= AUTO_MARGIN * tolerance;
            let pick = AutoTruncation {
                method,
                n_w: n,
                estimate,
                quantity,
                met,
                tolerance,
                case: c,
            };
            if met {
                return Some(pick);
            }
            if best.as_ref().is_none_or(|b| estimate < b.estimate) {
                best = Some(pick);
            }
            None
        };
    // GITT: probes cached by N_W, each candidate's ladder reusing them.
    let mut cache: std::collections::BTreeMap<usize, Probe> = Default::default();
    // Point terms: GITT's error changes sign from one N_W to the next, so
    // its ladder cannot be trusted; collocation (split at x0, spectral) is
    // tried first.
    let points_first = crate::estimate::has_point_terms(case);
    let all = gitt_candidates(case.orders());
    let (low, high): (Vec<usize>, Vec<usize>) = if points_first {
        (Vec::new(), all)
    } else {
        all.into_iter().partition(|&n| n <= GITT_BEFORE_COLLOCATION)
    };
    let phases: Vec<(Method, Vec<usize>)> = vec![
        (Method::Gitt, low),
        (Method::Collocation, POINT_CANDIDATES.to_vec()),
        (Method::Gitt, high),
    ];
    for (method, candidates) in phases {
        if method == Method::Collocation {
            if let Some(pick) = collocation_phase(
                case,
                &candidates,
                gamma_probe,
                &fixed,
                &mut consider,
                &mut last_error,
            ) {
                return Ok(pick);
            }
            continue;
        }
        let mut history: Vec<(f64, f64)> = Vec::new();
        for n in candidates {
            let c = fixed("gitt", "solver.modes", n)?;
            let ladder = Ladder {
                method: Method::Gitt,
                levels: [n - 4, n - 2, n],
                primary: 2,
                reference: false,
            };
            let mut rungs = Vec::with_capacity(3);
            for level in ladder.levels {
                if let Some(p) = cache.get(&level) {
                    rungs.push(p.clone());
                    continue;
                }
                match fixed("gitt", "solver.modes", level).and_then(|c| probe(&c, gamma_probe)) {
                    Ok(p) => {
                        cache.insert(level, p.clone());
                        rungs.push(p);
                    }
                    Err(e) => {
                        last_error = Some(e);
                        break;
                    }
                }
            }
            if rungs.len() < 3 {
                continue;
            }
            let (e, quantity) = judge(&ladder, &rungs);
            if let Some(pick) = consider(Method::Gitt, n, e, quantity, c) {
                return Ok(pick);
            }
            if e.is_finite() && e > 0.0 {
                history.push((n as f64, e));
            }
            if gitt_is_hopeless(&history, AUTO_MARGIN * tolerance) {
                break;
            }
        }
    }
    match (best, last_error) {
        (Some(b), _) => Ok(b),
        (None, Some(e)) => Err(e),
        (None, None) => Err(SolveError::ToleranceNotMet {
            max: MAX_AUTO_MODES,
            tolerance,
            best: f64::INFINITY,
            best_n_w: 0,
        }),
    }
}

/// The collocation candidates of [`auto_truncation`]: the first whose
/// ladder estimate `consider` accepts, or `None` (a refusal or failure is
/// recorded in `last_error` and ends the phase).
fn collocation_phase(
    case: &Case,
    candidates: &[usize],
    gamma_probe: f64,
    fixed: &dyn Fn(&str, &str, usize) -> Result<Case, SolveError>,
    consider: &mut dyn FnMut(Method, usize, f64, &'static str, Case) -> Option<AutoTruncation>,
    last_error: &mut Option<SolveError>,
) -> Option<AutoTruncation> {
    use crate::estimate::Ladder;
    for &p in candidates {
        let Ok(c) = fixed("collocation", "solver.points", p) else {
            continue;
        };
        let ladder = Ladder::of(&c, case.orders());
        let rungs: Result<Vec<Probe>, SolveError> = ladder
            .levels
            .iter()
            .map(|&level| {
                fixed("collocation", "solver.points", level).and_then(|c| probe(&c, gamma_probe))
            })
            .collect();
        let rungs = match rungs {
            Ok(r) => r,
            Err(e) => {
                // Collocation refuses this case (or failed).
                *last_error = Some(e);
                return None;
            }
        };
        let (e, quantity) = judge(&ladder, &rungs);
        if let Some(pick) = consider(Method::Collocation, p, e, quantity, c) {
            return Some(pick);
        }
    }
    None
}
