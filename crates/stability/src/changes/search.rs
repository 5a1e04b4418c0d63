//! The scan and the recursive locator of [`stability_changes`]
//! (docs/model.md §12, "Stability changes").

use super::point::{CHANGE_RTOL, StatePoint, change_between, state_at};
use super::{StabilityChange, StabilityState, transition_and_kind};
use super::{StabilityChanges, point::PROBES};
use crate::analyzer::{MAX_GAMMA_L, StabilityAnalyzer};
use crate::branches::BranchTracker;
use crate::divergence::{root_in, scan_steps};
use crate::error::StabilityError;
use crate::instability::InstabilityKind;
use crate::qep::ComplexFrequency;
use pipedyn_transform::SystemFamily;

/// Every Γ_l in [0, `gamma_max`] at which the stability of the system
/// changes (docs/model.md §12, "Stability changes").
///
/// Algorithm:
/// 1. The [`StabilityState`] (which kinds of root grow, by the
///    [`crate::RootTolerance`] classification of every root) is sampled on
///    [0, `gamma_max`] with steps between [`crate::SCAN_STEP`] (the step of
///    [`crate::first_instability`]) and [`MAX_STEP_FACTOR`] times it: the
///    next step is half the shortest time any root would take, at its speed
///    over the last step, to reach the real axis; wherever the spectrum is
///    Hamiltonian (neutral roots on the axis) it is the finest.
/// 2. Between two samples of different states the change is located
///    recursively: where one side is stable and the other unstable and the
///    bracket is general (not both ends gyroscopic or paired), by Brent's
///    method on the growth rate g = −min Im ω to 1e-12, then the state is
///    read just below and above the root (probes 1e-8 … 1e-2 · max(1, Γ_l)
///    away) and both sub-brackets are searched again (so several changes in
///    one step are found when they do not return to the same state);
///    otherwise (gyroscopic or paired ends, where stable roots are exactly
///    neutral and flutter starts on a square-root branch, and every kind
///    change) by bisection on the state to [`CHANGE_RTOL`] · max(1, Γ_l).
/// 3. Each change's transition, kind and ω come from the states either side
///    ([`change_between`]), never assumed.
///
/// Undecided samples (a general, unpaired spectrum with a root within the
/// tolerance of the real axis and none unstable) are accepted only between
/// a stable and an unstable sample, where the change is located on the
/// growth rate across them; anywhere else they stop the search with
/// [`StabilityError::Undecided`].
///
/// 4. Each change's root is named by its mode: the branches are followed
///    from Γ_l = 0 over the samples' own spectra ([`BranchTracker`]; a solve
///    only at each change and where an assignment is ambiguous).
///
/// What it can miss: an excursion (a change and its reversal, e.g. an
/// unstable window or a flutter interval inside a divergent one) lying
/// between two samples: narrower than [`crate::SCAN_STEP`], or, where the
/// step has grown, one whose root reaches the axis more than twice as fast
/// as its speed over the previous step foretold; two roots crossing
/// together.
///
/// # Errors
///
/// `OutOfRange` for `gamma_max` (finite, in (0, 1e6], at most 1e6 scan
/// steps); [`StabilityError::Undecided`] as above; solver errors.
pub fn stability_changes(
    model: &dyn SystemFamily,
    gamma_max: f64,
) -> Result<StabilityChanges, StabilityError> {
    if !(gamma_max.is_finite() && gamma_max > 0.0 && gamma_max <= MAX_GAMMA_L) {
        return Err(StabilityError::OutOfRange {
            field: "gamma_max".into(),
            value: gamma_max,
            expected: "a finite number in (0, 1e6]",
        });
    }
    let steps = scan_steps(gamma_max)?;
    // The finest step is the uniform one of first_instability; where every
    // root is far from the real axis for its own speed, the step grows up
    // to MAX_STEP_FACTOR times that (see `next_step`).
    let h_min = gamma_max / steps as f64;
    let h_max = MAX_STEP_FACTOR * h_min;
    let mut an = StabilityAnalyzer::new(model);
    // A second analyzer follows the branches over the samples (their roots
    // are reused; it solves only where an assignment is ambiguous and at
    // each change), so each change's root gets its mode.
    let mut track_an = StabilityAnalyzer::new(model);
    let (mut tracker, _) = BranchTracker::start(&mut track_an, 0.0)?;
    let mut search = Search {
        an: &mut an,
        changes: Vec::new(),
    };
    let first = search.point(0.0)?;
    let at_zero = first.decided(0.0, "stability at Gamma_l = 0")?;
    let mut roots_a = search.an.last_frequencies().to_vec();
    let mut last = (0.0, first);
    let mut h = h_min;
    let mut named = 0;
    // An undecided run after `last`: its first Γ_l and point.
    let mut undecided: Option<(f64, StatePoint)> = None;
    let mut a_sample = 0.0;
    while a_sample < gamma_max {
        let b = if a_sample + h >= gamma_max - 1e-9 * h_min {
            gamma_max
        } else {
            a_sample + h
        };
        let pb = search.point(b)?;
        let roots_b = search.an.last_frequencies().to_vec();
        h = if pb.neutral_exact || last.1.neutral_exact {
            h_min
        } else {
            next_step(&roots_a, &roots_b, b - a_sample, h_min, h_max)
        };
        match pb.state {
            None => {
                undecided.get_or_insert((b, pb));
            }
            Some(state_b) => {
                let state_a = last.1.state.unwrap_or(at_zero);
                if let Some((g, u)) = undecided.take()
                    && (state_a == state_b || !(state_a.is_stable() || state_b.is_stable()))
                {
                    return Err(StabilityError::Undecided {
                        gamma_l: g,
                        growth: u.growth,
                        tolerance: u.tol_im,
                        what: "stability changes (undecided sample not between a stable and an unstable one)",
                    });
                }
                if state_a != state_b {
                    let (a, pa) = std::mem::replace(&mut last, (b, pb));
                    search.resolve(a, &pa, b, &last.1)?;
                } else {
                    last = (b, pb);
                }
            }
        }
        // Name the changes found in this step, then move the branches on.
        name_changes(&mut tracker, &mut search.changes[named..])?;
        tracker.advance_to(b, &roots_b)?;
        named = search.changes.len();
        a_sample = b;
        roots_a = roots_b;
    }
    if let Some((g, u)) = undecided {
        return Err(StabilityError::Undecided {
            gamma_l: g,
            growth: u.growth,
            tolerance: u.tol_im,
            what: "stability changes (undecided up to gamma_max)",
        });
    }
    let mut changes = search.changes;
    changes.sort_by(|a, b| a.gamma_l.total_cmp(&b.gamma_l));
    Ok(StabilityChanges {
        gamma_max,
        at_zero,
        changes,
    })
}

/// Largest scan step of [`stability_changes`], in units of the finest
/// (uniform) one.
pub const MAX_STEP_FACTOR: f64 = 6.0;

/// The next scan step after the samples `a` and `b` (spectra `ra`, `rb`,
/// `h` apart): half the shortest time any root would take, at its speed
/// over the last step, to reach the real axis (each root of `rb` matched
/// to the nearest of `ra`), within [`h_min`, `h_max`]. A root moving away
/// from the axis does not limit the step.
fn next_step(
    ra: &[ComplexFrequency],
    rb: &[ComplexFrequency],
    h: f64,
    h_min: f64,
    h_max: f64,
) -> f64 {
    let mut t = f64::INFINITY;
    for w in rb {
        let Some(v) = ra.iter().min_by(|x, y| {
            let dx = (x.re - w.re).hypot(x.im - w.im);
            let dy = (y.re - w.re).hypot(y.im - w.im);
            dx.total_cmp(&dy)
        }) else {
            return h_min;
        };
        let rate = (w.im - v.im) / h;
        // Toward the axis: decaying and falling, or growing and rising.
        if w.im * rate < 0.0 {
            t = t.min(w.im.abs() / rate.abs());
        }
    }
    (0.5 * t).clamp(h_min, h_max)
}

/// Names the mode of each change of `changes` (ascending, all after the
/// tracker's last point) by advancing `tracker` to it.
fn name_changes(
    tracker: &mut BranchTracker<'_, '_>,
    changes: &mut [StabilityChange],
) -> Result<(), StabilityError> {
    changes.sort_by(|a, b| a.gamma_l.total_cmp(&b.gamma_l));
    for c in changes {
        let here = tracker.advance(c.gamma_l)?;
        c.mode = here.mode_of(c.omega);
    }
    Ok(())
}

/// The recursive locator of [`stability_changes`].
struct Search<'s, 'a> {
    an: &'s mut StabilityAnalyzer<'a>,
    changes: Vec<StabilityChange>,
}

impl Search<'_, '_> {
    fn point(&mut self, g: f64) -> Result<StatePoint, StabilityError> {
        state_at(self.an, g)
    }

    /// Records the change from `pa` to `pb` at `at` (a divergence that
    /// begins or ends there is moved to the zero of det K nearby, see
    /// [`Self::divergence_zero`]).
    fn record(&mut self, at: f64, pa: &StatePoint, pb: &StatePoint) -> Result<(), StabilityError> {
        let at = match (pa.state, pb.state) {
            (Some(a), Some(b)) if a.is_stable() != b.is_stable() => {
                let ((_, kind), _) = transition_and_kind(a, b);
                if kind == InstabilityKind::Divergence {
                    self.divergence_zero(at)?.unwrap_or(at)
                } else {
                    at
                }
            }
            _ => at,
        };
        let freqs = self.an.frequencies(at)?.to_vec();
        if let Some(c) = change_between(at, pa, pb, Some(&freqs)) {
            self.changes.push(c);
        }
        Ok(())
    }

    /// The zero of det K(Γ_l) nearest `at` within 1e-3 · max(1, Γ_l), if
    /// det K changes sign there: where a divergent root passes through
    /// ω = 0. The state bisection stops where the growth exceeds the
    /// classification tolerance, which for a gyroscopic system (growth
    /// ∝ √(Γ_l − Γ*)) lies up to (tol / slope)² past the crossing.
    fn divergence_zero(&mut self, at: f64) -> Result<Option<f64>, StabilityError> {
        crate::divergence::det_zero_near(self.an.model(), at)
    }

    /// Finds every change in [a, b] whose end states differ (`pa` may be
    /// undecided only if `pb` is decided and one side stable).
    fn resolve(
        &mut self,
        a: f64,
        pa: &StatePoint,
        b: f64,
        pb: &StatePoint,
    ) -> Result<(), StabilityError> {
        let (Some(sa), Some(sb)) = (pa.state, pb.state) else {
            return Err(StabilityError::Undecided {
                gamma_l: a,
                growth: pa.growth,
                tolerance: pa.tol_im,
                what: "stability changes (bracket end)",
            });
        };
        if sa == sb {
            return Ok(());
        }
        if b - a <= CHANGE_RTOL * b.max(1.0) {
            return self.record(0.5 * (a + b), pa, pb);
        }
        let crossing = sa.is_stable() != sb.is_stable();
        // Brent needs g < 0 strictly at the stable end (a decaying
        // spectrum); a neutral stable end (g = 0 to rounding) is bisected.
        let decaying =
            |p: &StatePoint| p.state.is_some_and(StabilityState::is_stable) && p.growth < 0.0;
        let brent_ok = crossing && (decaying(pa) || decaying(pb));
        if brent_ok && !(pa.neutral_exact && pb.neutral_exact) {
            return self.brent(a, pa, b, pb);
        }
        let m = 0.5 * (a + b);
        if m <= a || m >= b {
            return self.record(m, pa, pb);
        }
        let pm = self.point(m)?;
        if pm.state.is_none() {
            // Undecided inside a bisection bracket: the growth rate is
            // within the tolerance of zero there; only a stable-to-unstable
            // bracket can be located on it.
            if brent_ok {
                return self.brent(a, pa, b, pb);
            }
            return Err(StabilityError::Undecided {
                gamma_l: m,
                growth: pm.growth,
                tolerance: pm.tol_im,
                what: "stability changes (between two unstable states)",
            });
        }
        self.resolve(a, pa, m, &pm)?;
        self.resolve(m, &pm, b, pb)
    }

    /// A stable ↔ unstable bracket of a general system: Brent on the growth
    /// rate, then the states either side of the root, and the sub-brackets
    /// searched again.
    fn brent(
        &mut self,
        a: f64,
        pa: &StatePoint,
        b: f64,
        pb: &StatePoint,
    ) -> Result<(), StabilityError> {
        let an = &mut *self.an;
        let mut growth = |g: f64| -> Result<f64, StabilityError> { Ok(state_at(an, g)?.growth) };
        // The stable end decays (g < 0, checked by the caller); the
        // unstable one grows beyond the tolerance (g > 0).
        let r = root_in(&mut growth, a, b, pa.growth, pb.growth)?;
        let scale = r.max(1.0);
        let mut below = None;
        let mut above = None;
        for d in PROBES {
            let lo = r - d * scale;
            if below.is_none() && lo > a {
                let p = self.point(lo)?;
                if p.state.is_some() {
                    below = Some((lo, p));
                }
            }
            let hi = r + d * scale;
            if above.is_none() && hi < b {
                let p = self.point(hi)?;
                if p.state.is_some() {
                    above = Some((hi, p));
                }
            }
        }
        let (lo, plo) = below.unwrap_or_else(|| (a, pa.clone()));
        let (hi, phi) = above.unwrap_or_else(|| (b, pb.clone()));
        if plo.state == phi.state {
            // g touched zero without a change of state on the probes:
            // search the halves (a tangency, or a probe past a second change).
            self.resolve(a, pa, lo, &plo)?;
            return self.resolve(hi, &phi, b, pb);
        }
        self.resolve(a, pa, lo, &plo)?;
        self.record(r, &plo, &phi)?;
        self.resolve(hi, &phi, b, pb)
    }
}
