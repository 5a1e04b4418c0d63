//! Frequencies, slot patterns and pattern-change events along Γ_l.

use crate::classify::{RootTolerance, general_orders, orders_within};
use crate::error::StabilityError;
use crate::pattern::{
    OrderFrequency, Slot, SlotPattern, hamiltonian_orders, hamiltonian_orders_with,
};
use crate::qep::{ComplexFrequency, QepSolver};
use crate::structure::Structure;
use pipedyn_transform::{SystemFamily, TruncatedSystem};
use serde::Serialize;

/// Evaluates one [`SystemFamily`] at many Γ_l, reusing its workspaces.
#[derive(Debug)]
pub struct StabilityAnalyzer<'a> {
    model: &'a dyn SystemFamily,
    solver: QepSolver,
    system: TruncatedSystem,
    freqs: Vec<ComplexFrequency>,
}

/// Settings of [`StabilityAnalyzer::events`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EventOptions {
    /// Number of lowest orders whose pattern is tracked (the paper: 4).
    pub orders: usize,
    /// Coarse step in Γ_l between pattern samples before refinement.
    pub coarse_step: f64,
    /// Width to which each change is bracketed; the reported Γ_l is the
    /// bracket's midpoint, within `resolution / 2` of the change.
    pub resolution: f64,
}

impl Default for EventOptions {
    fn default() -> Self {
        Self {
            orders: 4,
            coarse_step: 0.05,
            resolution: 2e-5,
        }
    }
}

/// A Γ_l at which the slot pattern of the lowest orders changes.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct PatternChange {
    /// Where it changes (dimensionless liquid velocity).
    pub gamma_l: f64,
    /// Pattern just below.
    pub from: SlotPattern,
    /// Pattern just above.
    pub to: SlotPattern,
}

impl<'a> StabilityAnalyzer<'a> {
    /// An analyzer for `model`.
    pub fn new(model: &'a dyn SystemFamily) -> Self {
        let n = model.order();
        Self {
            model,
            solver: QepSolver::new(n),
            system: TruncatedSystem::zeros(n),
            freqs: Vec::with_capacity(2 * n),
        }
    }

    /// The model analysed.
    pub fn model(&self) -> &dyn SystemFamily {
        self.model
    }

    /// All 2N complex frequencies at Γ_l, sorted ascending in Re ω, ties by
    /// Im ω; roots above the model's [`SystemFamily::frequency_limit`] are
    /// dropped.
    pub fn frequencies(&mut self, gamma_l: f64) -> Result<&[ComplexFrequency], StabilityError> {
        check_gamma("gamma_l", gamma_l)?;
        check_cancelled()?;
        self.model.system_into(gamma_l, &mut self.system);
        self.solver
            .frequencies_into(&self.system, &mut self.freqs)?;
        // Roots beyond the model's resolution are spurious (collocation);
        // they would also inflate the classification's spectral scale.
        let limit = self.model.frequency_limit();
        if limit.is_finite() {
            self.freqs.retain(|w| w.abs() <= limit);
        }
        Ok(self.freqs.as_slice())
    }

    /// The eigenpairs (frequencies with modal vectors) at Γ_l, sorted as
    /// [`Self::frequencies`]; roots above the model's frequency limit are
    /// dropped.
    pub fn eigenpairs(
        &mut self,
        gamma_l: f64,
    ) -> Result<Vec<crate::qep::Eigenpair>, StabilityError> {
        check_gamma("gamma_l", gamma_l)?;
        check_cancelled()?;
        self.model.system_into(gamma_l, &mut self.system);
        let mut pairs = self.solver.eigenpairs(&self.system)?;
        let limit = self.model.frequency_limit();
        if limit.is_finite() {
            pairs.retain(|p| p.omega.abs() <= limit);
        }
        Ok(pairs)
    }

    /// The frequencies of the last solve (as [`Self::frequencies`] returned
    /// them; empty before the first).
    pub fn last_frequencies(&self) -> &[ComplexFrequency] {
        &self.freqs
    }

    /// The [`Structure`] of the system at Γ_l (checked on its matrices with
    /// [`crate::STRUCTURE_RTOL`]; no eigenvalues are computed).
    pub fn structure(&mut self, gamma_l: f64) -> Result<Structure, StabilityError> {
        check_gamma("gamma_l", gamma_l)?;
        check_cancelled()?;
        self.model.system_into(gamma_l, &mut self.system);
        Ok(Structure::of(&self.system))
    }

    /// The frequencies at Γ_l with the structure of the system they
    /// belong to (the solver's own check).
    pub fn frequencies_with_structure(
        &mut self,
        gamma_l: f64,
    ) -> Result<(&[ComplexFrequency], Structure), StabilityError> {
        self.frequencies(gamma_l)?;
        Ok((self.freqs.as_slice(), self.solver.structure()))
    }

    /// The frequencies at Γ_l with the tolerances that classify them
    /// ([`RootTolerance::with_rounding`], with the structure of the system
    /// and the discretization's own rounding,
    /// [`SystemFamily::rounding_rtol`]).
    pub fn frequencies_with_tolerance(
        &mut self,
        gamma_l: f64,
    ) -> Result<(&[ComplexFrequency], RootTolerance), StabilityError> {
        let rounding = self.model.rounding_rtol();
        let (f, s) = self.frequencies_with_structure(gamma_l)?;
        let tol = RootTolerance::with_rounding(f, s, rounding);
        Ok((f, tol))
    }

    /// The mode orders at Γ_l, lowest first (docs/model.md §12):
    /// the paper's S / D / F f slots if the system is gyroscopic, the
    /// general per-order kinds otherwise (see [`crate::orders_with`]).
    pub fn orders(&mut self, gamma_l: f64) -> Result<Vec<OrderFrequency>, StabilityError> {
        let (f, tol) = self.frequencies_with_tolerance(gamma_l)?;
        Ok(orders_within(f, &tol))
    }

    /// The slot pattern of the lowest `k` orders at Γ_l (see
    /// [`Self::orders`]).
    pub fn pattern(&mut self, gamma_l: f64, k: usize) -> Result<SlotPattern, StabilityError> {
        let (f, tol) = self.frequencies_with_tolerance(gamma_l)?;
        Ok(SlotPattern(
            orders_within(f, &tol)
                .into_iter()
                .take(k)
                .map(|o| o.slot)
                .collect(),
        ))
    }

    /// The pattern of the lowest `k` orders in one classification mode, so
    /// that all patterns of one event search are comparable.
    fn pattern_in(
        &mut self,
        gamma_l: f64,
        k: usize,
        mode: PatternMode,
    ) -> Result<SlotPattern, StabilityError> {
        let rounding = self.model.rounding_rtol();
        let (f, s) = self.frequencies_with_structure(gamma_l)?;
        match mode {
            PatternMode::Hamiltonian if s.is_gyroscopic() => Ok(SlotPattern(
                hamiltonian_orders(f)
                    .into_iter()
                    .take(k)
                    .map(|o| o.slot)
                    .collect(),
            )),
            PatternMode::Hamiltonian => Err(StabilityError::StructureChanged { gamma_l }),
            // Each point keeps the tolerance of its own structure (a
            // gyroscopic point's neutral roots are stable). The orders are
            // the general ones, never F f pairs, except at a point of a
            // general system whose spectrum shows the Hamiltonian pairing
            // (collocation of a conservative system): there a flutter
            // quadruple's two roots share Re ω to rounding, so per-root
            // orders would swap at random; the paper's slots are used.
            PatternMode::General => {
                let tol = RootTolerance::with_rounding(f, s, rounding);
                let slots: Vec<Slot> = if tol.paired {
                    hamiltonian_orders_with(f, &tol)
                        .into_iter()
                        .take(k)
                        .map(|o| o.slot)
                        .collect()
                } else {
                    general_orders(f, &tol)
                        .into_iter()
                        .take(k)
                        .map(|o| o.kind.slot())
                        .collect()
                };
                Ok(SlotPattern(slots))
            }
        }
    }

    /// Every change of the slot pattern on [0, `gamma_max`], ascending.
    ///
    /// If the system is gyroscopic at every coarse sample (checked with
    /// [`crate::STRUCTURE_RTOL`]), the patterns are the paper's S / D / F f
    /// slots; a refinement point that is not gyroscopic then fails with
    /// [`StabilityError::StructureChanged`]. Otherwise every pattern is the
    /// general per-order kind S / D / F / ? of [`crate::general_orders`];
    /// [`crate::instability_events`] turns either into onsets and
    /// restabilizations.
    ///
    /// Patterns are sampled every `coarse_step`; each interval whose ends
    /// differ is bisected, both halves recursively, until narrower than
    /// `resolution`, so several changes inside one coarse step (D → S → F,
    /// say) are each found. A pattern that lasts less than `resolution` is
    /// below what the search resolves: its two changes are reported as one
    /// (A → B → C becomes A → C, and A → B → A disappears).
    pub fn events(
        &mut self,
        gamma_max: f64,
        options: &EventOptions,
    ) -> Result<Vec<PatternChange>, StabilityError> {
        self.events_and_structure(gamma_max, options)
            .map(|(changes, _)| changes)
    }

    /// [`Self::events`] with whether the search used the paper's slot
    /// patterns, i.e. whether the system was gyroscopic at every coarse
    /// sample ([`Self::gyroscopic_on`]).
    pub fn events_and_structure(
        &mut self,
        gamma_max: f64,
        options: &EventOptions,
    ) -> Result<(Vec<PatternChange>, bool), StabilityError> {
        check_gamma("gamma_max", gamma_max)?;
        for (field, v) in [
            ("coarse_step", options.coarse_step),
            ("resolution", options.resolution),
        ] {
            if !(v.is_finite() && v > 0.0) {
                return Err(StabilityError::OutOfRange {
                    field: field.into(),
                    value: v,
                    expected: "a finite number > 0",
                });
            }
        }
        // Bisection cannot split an interval below a few ulps of Γ_max.
        let finest = 8.0 * f64::EPSILON * gamma_max.max(1.0);
        if options.resolution < finest {
            return Err(StabilityError::OutOfRange {
                field: "resolution".into(),
                value: options.resolution,
                expected: "a number >= 8 ε max(1, gamma_max) (about 1e-15 × gamma_max)",
            });
        }
        let samples = (gamma_max / options.coarse_step).ceil().max(1.0);
        if samples > MAX_EVENT_SAMPLES as f64 {
            return Err(StabilityError::OutOfRange {
                field: "coarse_step".into(),
                value: options.coarse_step,
                expected: "a step giving at most 1e6 samples on [0, gamma_max]",
            });
        }
        let k = options.orders;
        let steps = samples as usize;
        let at = |s: usize| (gamma_max * s as f64 / steps as f64).min(gamma_max);
        let mode = if self.gyroscopic_on(gamma_max, options.coarse_step)? {
            PatternMode::Hamiltonian
        } else {
            PatternMode::General
        };
        let mut changes = Vec::new();
        let mut a = 0.0;
        let mut pa = self.pattern_in(a, k, mode)?;
        for s in 1..=steps {
            let b = at(s);
            let pb = self.pattern_in(b, k, mode)?;
            if pb != pa {
                self.refine(
                    a,
                    pa.clone(),
                    b,
                    pb.clone(),
                    k,
                    mode,
                    options.resolution,
                    &mut changes,
                )?;
            }
            a = b;
            pa = pb;
        }
        let mut changes = merge_narrow(changes, options.resolution);
        // A change in the number of divergent slots is a root through
        // ω = 0: it lies at the zero of det K, which the pattern bisection
        // only approaches to the classification's bias, (tol / slope)² on a
        // square-root branch (measured 1e-10 at N_W = 10, 8e-9 at 30,
        // 1.2e-7 at 60 on the paper's case; docs/model.md §12 Events), so
        // a fine `resolution` is delivered there.
        // Only a stable slot turning divergent (or back) is such a root: a
        // flutter pair landing on the imaginary axis as two divergent
        // roots (FfSS -> DDSS) does not pass through ω = 0, and the nearest
        // zero of det K is then another event's.
        for c in &mut changes {
            let count = |p: &SlotPattern, slot: Slot| p.0.iter().filter(|&&s| s == slot).count();
            let through_zero = |a: &SlotPattern, b: &SlotPattern| {
                count(a, Slot::Divergent) != count(b, Slot::Divergent)
                    && count(a, Slot::Divergent) + count(a, Slot::Stable)
                        == count(b, Slot::Divergent) + count(b, Slot::Stable)
            };
            if through_zero(&c.from, &c.to)
                && let Some(z) = crate::divergence::det_zero_near(self.model, c.gamma_l)?
                && (z - c.gamma_l).abs() <= options.coarse_step
            {
                c.gamma_l = z;
            }
        }
        Ok((changes, mode == PatternMode::Hamiltonian))
    }

    /// True if the system is gyroscopic ([`Structure`], checked on the
    /// matrices) at every coarse sample `coarse_step` apart on
    /// [0, `gamma_max`]: the condition under which [`Self::events`] uses the
    /// paper's slot patterns, and the paper's event names apply. The check
    /// is O(N²) per sample, far below one solve.
    pub fn gyroscopic_on(
        &mut self,
        gamma_max: f64,
        coarse_step: f64,
    ) -> Result<bool, StabilityError> {
        let steps = (gamma_max / coarse_step).ceil().max(1.0) as usize;
        for s in 0..=steps {
            let g = (gamma_max * s as f64 / steps as f64).min(gamma_max);
            if !self.structure(g)?.is_gyroscopic() {
                return Ok(false);
            }
        }
        Ok(true)
    }

    #[allow(clippy::too_many_arguments)]
    fn refine(
        &mut self,
        a: f64,
        pa: SlotPattern,
        b: f64,
        pb: SlotPattern,
        k: usize,
        mode: PatternMode,
        resolution: f64,
        out: &mut Vec<PatternChange>,
    ) -> Result<(), StabilityError> {
        let m = 0.5 * (a + b);
        if b - a <= resolution || m <= a || m >= b {
            out.push(PatternChange {
                gamma_l: 0.5 * (a + b),
                from: pa,
                to: pb,
            });
            return Ok(());
        }
        let pm = self.pattern_in(m, k, mode)?;
        if pm != pa {
            self.refine(a, pa, m, pm.clone(), k, mode, resolution, out)?;
        }
        if pm != pb {
            self.refine(m, pm, b, pb, k, mode, resolution, out)?;
        }
        Ok(())
    }
}

/// How the patterns of one event search are formed.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum PatternMode {
    /// The paper's slots (every point gyroscopic).
    Hamiltonian,
    /// General per-order kinds.
    General,
}

/// Collapses consecutive changes closer than `width`: A → B, B → C becomes
/// A → C at the first location; A → B, B → A vanishes.
fn merge_narrow(changes: Vec<PatternChange>, width: f64) -> Vec<PatternChange> {
    let mut out: Vec<PatternChange> = Vec::with_capacity(changes.len());
    for c in changes {
        match out.last_mut() {
            Some(prev) if c.gamma_l - prev.gamma_l < width => {
                prev.to = c.to;
                if prev.to == prev.from {
                    out.pop();
                }
            }
            _ => out.push(c),
        }
    }
    out
}

/// Largest Γ_l accepted: far beyond any physical flow (Γ_l of order 10),
/// and small enough that Γ_l² and the system matrices stay finite.
pub const MAX_GAMMA_L: f64 = 1e6;

/// Most pattern samples one event search takes (coarse grid).
pub const MAX_EVENT_SAMPLES: usize = 1_000_000;

/// [`StabilityError::Cancelled`] once the computation was asked to stop:
/// polled before every eigen solve, the unit of work of every scan.
pub(crate) fn check_cancelled() -> Result<(), StabilityError> {
    if pipedyn_numeric::cancel::requested() {
        Err(StabilityError::Cancelled)
    } else {
        Ok(())
    }
}

fn check_gamma(field: &str, g: f64) -> Result<(), StabilityError> {
    if g.is_finite() && (0.0..=MAX_GAMMA_L).contains(&g) {
        Ok(())
    } else {
        Err(StabilityError::OutOfRange {
            field: field.into(),
            value: g,
            expected: "a finite number in [0, 1e6]",
        })
    }
}
