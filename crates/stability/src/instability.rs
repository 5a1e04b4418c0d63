//! The first instability of any system: the smallest Γ_l at which a root
//! grows (docs/model.md §12).

use crate::analyzer::StabilityAnalyzer;
use crate::classify::{OrderKind, RootKind, general_orders, max_growth};
use crate::divergence::{
    DivergencePath, SCAN_STEP, critical_gamma, critical_gamma_on_path, root_in, scan_steps,
};
use crate::error::StabilityError;
use crate::gyroscopic::gyroscopic_family;
use crate::qep::ComplexFrequency;
use crate::rigid::RigidDeflated;
use pipedyn_transform::SystemFamily;
use serde::Serialize;

/// The kind of an instability.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum InstabilityKind {
    /// A root grows on the imaginary axis (Re ω = 0): static buckling.
    Divergence,
    /// A root grows while oscillating (Re ω ≠ 0).
    Flutter,
}

impl InstabilityKind {
    /// "divergence" or "flutter".
    pub fn name(self) -> &'static str {
        match self {
            InstabilityKind::Divergence => "divergence",
            InstabilityKind::Flutter => "flutter",
        }
    }

    /// The kind of an unstable root kind (`None` for stable or undecided).
    pub fn of(kind: RootKind) -> Option<Self> {
        match kind {
            RootKind::Divergence => Some(InstabilityKind::Divergence),
            RootKind::Flutter => Some(InstabilityKind::Flutter),
            _ => None,
        }
    }
}

/// The onset of the first instability.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Instability {
    /// Where it begins (dimensionless liquid velocity Γ_l).
    pub gamma_l: f64,
    /// Divergence or flutter, read from the growing root just above onset.
    pub kind: InstabilityKind,
    /// 1-based mode order of the growing root just above onset (orders as
    /// in [`crate::general_orders`]: axis orders first, then ascending
    /// Re ω).
    pub order: usize,
    /// That root at the onset itself (Im ω ≈ 0; ω ≈ 0 for divergence).
    pub omega: ComplexFrequency,
    /// The 1-based mode (branch) that goes unstable, named at Γ_l = 0 and
    /// followed continuously to the onset ([`crate::BranchTracker`]).
    pub mode: usize,
    /// For coupled-mode flutter of a Hamiltonian spectrum (a quadruple
    /// ±a ± ib born from two modes meeting), the other mode of the pair.
    pub coupled_with: Option<usize>,
}

/// The first instability on [0, `gamma_max`]: the smallest Γ_l at which
/// any root of the system becomes unstable, or `None` if every root stays
/// stable (docs/model.md §12).
///
/// Algorithm:
/// 1. Divergence: [`critical_gamma`], the first Γ_l with det K = 0 (an
///    ω = 0 root), by the concavity shortcut where K is symmetric (checked)
///    and by a det K sign scan plus Brent otherwise.
/// 2. Kelvin–Tait–Chetaev shortcut: if the family is gyroscopic
///    conservative on all of [0, `gamma_max`] ([`gyroscopic_family`]:
///    M = I, K = Kᵀ affine in Γ_l², C = −Cᵀ affine in Γ_l, checked on the
///    matrices) and K(0) is positive definite (the concavity path of
///    step 1 found Γ_d > 0 or none), every root is neutral while K stays
///    positive definite, and a root grows on the imaginary axis as soon
///    as it stops being so: the first instability is the divergence Γ_d
///    itself (`None` if K stays positive definite up to `gamma_max`), and
///    step 3 is skipped. Its kind, order and ω are read as in step 4; its
///    mode is the lowest, mode 1: on [0, Γ_d) every root is real and the
///    k-th positive root is a continuous function of Γ_l (the min–max
///    characterization of a gyroscopic system with K > 0), so the root
///    that reaches ω = 0 first continues the lowest root at Γ_l = 0,
///    which [`crate::number_modes`] names 1. This is what the scan of
///    step 3 finds (its samples are all stable, its last sample is Γ_d;
///    [`first_instability_by_scan`] is kept as the reference), except that
///    its branch tracker, which follows mode shapes, could name another
///    mode if the two lowest roots came within an avoided crossing
///    narrower than its step before Γ_d.
/// 3. Any instability before Γ_d: the largest growth rate g = −min Im ω
///    is sampled every [`SCAN_STEP`] on [0, Γ_d] (Γ_d the divergence, or
///    `gamma_max`). At the first sample with an unstable root (g beyond the
///    tolerance of [`crate::RootTolerance`]) the onset is located to 1e-12: by
///    Brent's method on g (general systems, where g crosses zero with a
///    finite slope), or by bisection on "some root is unstable" where both
///    ends are gyroscopic or have a Hamiltonian-paired spectrum
///    ([`crate::conjugate_paired`]; stable roots there are exactly
///    neutral, g = 0, and flutter starts with a square-root branch).
/// 4. The kind and order are read from the classification just above the
///    onset, never assumed; the mode by following every root from
///    Γ_l = 0 ([`crate::modes_at`]).
///
/// What the scan can miss: an unstable window narrower than [`SCAN_STEP`]
/// (0.05) that lies entirely between two samples, and two roots crossing
/// ω = 0 within one step (see [`critical_gamma`]). The shortcut misses
/// neither (there is no such window while K > 0).
///
/// # Errors
///
/// `OutOfRange` for `gamma_max`; [`StabilityError::Undecided`] where a
/// sample of a system without the gyroscopic structure or a paired
/// spectrum has a growth rate within the tolerance of zero and no unstable
/// sample follows it
/// directly, or where no root is unstable just above the onset; solver
/// errors.
pub fn first_instability(
    model: &dyn SystemFamily,
    gamma_max: f64,
) -> Result<Option<Instability>, StabilityError> {
    // Neutral rigid-body modes (ω = 0 at every Γ_l) are not instabilities.
    let deflated = RigidDeflated::of(model, gamma_max);
    let model: &dyn SystemFamily = match &deflated {
        Some(d) => d,
        None => model,
    };
    let (divergence, path) = critical_gamma_on_path(model, gamma_max)?;
    let positive_definite = path == DivergencePath::Symmetric && divergence != Some(0.0);
    if positive_definite && gyroscopic_family(model, gamma_max) {
        return match divergence {
            Some(g) => {
                let mut an = StabilityAnalyzer::new(model);
                describe(&mut an, g, gamma_max, Naming::Lowest).map(Some)
            }
            None => Ok(None),
        };
    }
    scan(model, gamma_max, divergence)
}

/// [`first_instability`] without the Kelvin–Tait–Chetaev shortcut: the
/// growth-rate scan of step 3 on every system, and the mode by
/// continuation (step 4). The reference the shortcut is tested against;
/// the same result wherever the shortcut applies, at tens of times the
/// cost (about 50× on the paper's case at N_W = 10).
///
/// # Errors
///
/// As [`first_instability`].
pub fn first_instability_by_scan(
    model: &dyn SystemFamily,
    gamma_max: f64,
) -> Result<Option<Instability>, StabilityError> {
    let deflated = RigidDeflated::of(model, gamma_max);
    let model: &dyn SystemFamily = match &deflated {
        Some(d) => d,
        None => model,
    };
    let divergence = critical_gamma(model, gamma_max)?;
    scan(model, gamma_max, divergence)
}

/// Steps 3 and 4 of [`first_instability`] below the divergence
/// `divergence` (or `gamma_max`).
fn scan(
    model: &dyn SystemFamily,
    gamma_max: f64,
    divergence: Option<f64>,
) -> Result<Option<Instability>, StabilityError> {
    let end = divergence.unwrap_or(gamma_max);
    let mut an = StabilityAnalyzer::new(model);
    let first = sample(&mut an, 0.0)?;
    if first.unstable {
        return describe(&mut an, 0.0, 0.0, Naming::Track).map(Some);
    }
    if end > 0.0 {
        let steps = scan_steps(end)?;
        // The last sample with g ≤ 0 (or a gyroscopic stable one), and any
        // undecided sample after it.
        let mut last_stable = (0.0, first);
        let mut undecided: Option<(f64, Sample)> = first.undecided.then_some((0.0, first));
        for s in 1..=steps {
            let b = (end * s as f64 / steps as f64).min(end);
            let sb = sample(&mut an, b)?;
            if sb.unstable {
                let onset = locate(&mut an, last_stable, undecided, (b, sb))?;
                return describe(&mut an, onset, b, Naming::Track).map(Some);
            }
            if sb.undecided {
                undecided.get_or_insert((b, sb));
                continue;
            }
            if let Some((g, u)) = undecided {
                return Err(StabilityError::Undecided {
                    gamma_l: g,
                    growth: u.growth,
                    tolerance: u.tol,
                    what: "first instability",
                });
            }
            last_stable = (b, sb);
        }
    }
    match divergence {
        Some(g) => describe(&mut an, g, gamma_max, Naming::Track).map(Some),
        None => Ok(None),
    }
}

/// The growth rate and classification at one Γ_l.
#[derive(Clone, Copy, Debug)]
struct Sample {
    growth: f64,
    tol: f64,
    /// Neutral roots are exactly neutral here (gyroscopic, or a paired
    /// spectrum).
    neutral_exact: bool,
    unstable: bool,
    undecided: bool,
}

fn sample(an: &mut StabilityAnalyzer<'_>, g: f64) -> Result<Sample, StabilityError> {
    let (freqs, tol) = an.frequencies_with_tolerance(g)?;
    let kinds = freqs.iter().map(|&w| tol.classify(w));
    let (mut unstable, mut undecided) = (false, false);
    for k in kinds {
        unstable |= k.is_unstable();
        undecided |= k == RootKind::Undecided;
    }
    let (growth, tol_im) =
        max_growth(freqs).map_or((f64::NEG_INFINITY, 0.0), |(g, w)| (g, tol.im_at(w)));
    Ok(Sample {
        growth,
        tol: tol_im,
        // Neutral roots exactly neutral (g = 0 up to rounding on the
        // stable side): the structure or the spectrum's pairing says so.
        neutral_exact: tol.neutral_is_stable(),
        unstable,
        undecided: undecided && !unstable,
    })
}

/// The onset in the bracket ending at the unstable sample `b`.
fn locate(
    an: &mut StabilityAnalyzer<'_>,
    last_stable: (f64, Sample),
    undecided: Option<(f64, Sample)>,
    b: (f64, Sample),
) -> Result<f64, StabilityError> {
    // Undecided samples between the last stable one and `b` have g within
    // the tolerance of zero: the root crosses zero after `last_stable`.
    let (a, sa) = last_stable;
    let (hi, sb) = b;
    // The first sample after `a` (the bracket of the sign change of g).
    let next = if undecided.is_some() {
        let steps_between = ((hi - a) / SCAN_STEP).round().max(1.0);
        (a + (hi - a) / steps_between).min(hi)
    } else {
        hi
    };
    if sa.neutral_exact && sb.neutral_exact && undecided.is_none() {
        let (mut lo, mut up) = (a, hi);
        while up - lo > 1e-12 * up.max(1.0) {
            let m = 0.5 * (lo + up);
            if m <= lo || m >= up {
                break;
            }
            if sample(an, m)?.unstable {
                up = m;
            } else {
                lo = m;
            }
        }
        return Ok(0.5 * (lo + up));
    }
    let mut growth = |g: f64| -> Result<f64, StabilityError> { Ok(sample(an, g)?.growth) };
    let ga = if sa.growth <= 0.0 { sa.growth } else { 0.0 };
    let g_next = growth(next)?;
    if g_next <= 0.0 {
        // g is still ≤ 0 at the next sample: the crossing is further on.
        let gb = sb.growth;
        return root_in(&mut growth, next, hi, g_next, gb);
    }
    root_in(&mut growth, a, next, ga, g_next)
}

/// How [`describe`] names the mode that goes unstable.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Naming {
    /// By following every root from Γ_l = 0 ([`name_branch`]).
    Track,
    /// The Kelvin–Tait–Chetaev shortcut: a divergence is mode 1 (see
    /// [`first_instability`], step 2); anything else is tracked.
    Lowest,
}

/// Kind, order and ω of the instability that begins at `onset`, read just
/// above it (at most up to `limit`, where the system is known unstable),
/// and its mode named as `naming` says.
fn describe(
    an: &mut StabilityAnalyzer<'_>,
    onset: f64,
    limit: f64,
    naming: Naming,
) -> Result<Instability, StabilityError> {
    let scale = onset.max(1.0);
    let mut probe = None;
    for delta in [1e-8, 1e-6, 1e-4, 1e-2] {
        let g = (onset + delta * scale).min(limit.max(onset));
        let (freqs, tol) = an.frequencies_with_tolerance(g)?;
        let orders = general_orders(freqs, &tol);
        if let Some((k, o)) = orders
            .iter()
            .enumerate()
            .find(|(_, o)| o.kind.is_unstable())
        {
            probe = Some((k, *o, g));
            break;
        }
        if g >= limit {
            break;
        }
    }
    let (k, o, probe_at): (usize, OrderKind, f64) = probe.ok_or(StabilityError::Undecided {
        gamma_l: onset,
        growth: 0.0,
        tolerance: 0.0,
        what: "kind of the first instability (no root unstable just above the onset)",
    })?;
    let kind = InstabilityKind::of(o.kind).ok_or(StabilityError::NoConvergence)?;
    // ω at the onset: the root there nearest to the growing one.
    let freqs = an.frequencies(onset)?;
    let omega = freqs
        .iter()
        .copied()
        .min_by(|a, b| {
            let da = (a.re - o.omega.re).hypot(a.im - o.omega.im);
            let db = (b.re - o.omega.re).hypot(b.im - o.omega.im);
            da.total_cmp(&db)
        })
        .unwrap_or(o.omega);
    let (mode, coupled_with) = match naming {
        Naming::Lowest if kind == InstabilityKind::Divergence => (1, None),
        _ => name_branch(an, probe_at, o.omega)?,
    };
    check_resolved(an, onset, mode)?;
    Ok(Instability {
        gamma_l: onset,
        kind,
        order: k + 1,
        omega,
        mode,
        coupled_with,
    })
}

/// Refuses an onset in the highest mode at Γ_l = 0 of a discretization
/// with at least two modes (docs/model.md §12, "Unresolved onsets"): the
/// top of a truncated spectrum carries the largest discretization error
/// (GITT's N_W-th mode, collocation's last root below its frequency
/// limit), so an instability that starts there follows the truncation.
/// Measured: the elastic-top case of issue 24 flutters in mode N_W at
/// every N_W = 10 … 120, its Γ_l,cr decreasing to the continuum limit.
fn check_resolved(
    an: &mut StabilityAnalyzer<'_>,
    onset: f64,
    mode: usize,
) -> Result<(), StabilityError> {
    if mode < 2 {
        return Ok(());
    }
    let (roots, tol) = an.frequencies_with_tolerance(0.0)?;
    let modes = crate::number_modes(roots, &tol)
        .into_iter()
        .max()
        .unwrap_or(0);
    if mode >= modes {
        return Err(StabilityError::Unresolved {
            gamma_l: onset,
            mode,
            modes,
        });
    }
    Ok(())
}

/// The mode of the root `w` at `gamma_l`, followed from Γ_l = 0 in steps of
/// at most [`SCAN_STEP`] / 2, and for a root of a Hamiltonian spectrum the
/// mode of its conjugate partner if that is another mode.
fn name_branch(
    an: &mut StabilityAnalyzer<'_>,
    gamma_l: f64,
    w: ComplexFrequency,
) -> Result<(usize, Option<usize>), StabilityError> {
    let conj = ComplexFrequency::new(w.re, -w.im);
    let modes = crate::branches::modes_at(an, &[(gamma_l, w), (gamma_l, conj)], 0.5 * SCAN_STEP)?;
    let mode = modes[0].unwrap_or(0);
    let (_, tol) = an.frequencies_with_tolerance(gamma_l)?;
    let coupled = if tol.neutral_is_stable() && w.im < 0.0 {
        modes[1].filter(|&m| m != mode)
    } else {
        None
    };
    Ok((mode, coupled))
}

#[cfg(test)]
mod tests {
    use super::*;
    use pipedyn_transform::TruncatedSystem;

    /// n decoupled modes, K = diag(j²), C = diag(σ) except the `weak`-th
    /// (1-based), whose damping σ − 2Γ_l turns negative at Γ_l = σ/2.
    #[derive(Debug)]
    struct Modes {
        n: usize,
        weak: usize,
    }

    impl SystemFamily for Modes {
        fn order(&self) -> usize {
            self.n
        }
        fn system_into(&self, g: f64, out: &mut TruncatedSystem) {
            *out = TruncatedSystem::zeros(self.n);
            for j in 0..self.n {
                out.stiffness[(j, j)] = ((j + 1) * (j + 1)) as f64;
                out.damping[(j, j)] = if j + 1 == self.weak {
                    0.5 - 2.0 * g
                } else {
                    0.5
                };
            }
        }
    }

    #[test]
    fn an_onset_in_the_highest_mode_is_refused_and_a_lower_one_is_not() {
        // Issue 24 (unresolved modes). Closed form: the weak mode's root
        // λ² + (σ − 2Γ)λ + j² = 0 grows from Γ_l = σ/2 = 0.25.
        let lower = first_instability(&Modes { n: 3, weak: 2 }, 1.0)
            .unwrap()
            .unwrap();
        assert!((lower.gamma_l - 0.25).abs() < 1e-9, "{lower:?}");
        assert_eq!(lower.mode, 2);
        let top = first_instability(&Modes { n: 3, weak: 3 }, 1.0);
        assert!(
            matches!(
                top,
                Err(StabilityError::Unresolved {
                    mode: 3,
                    modes: 3,
                    ..
                })
            ),
            "{top:?}"
        );
        // One mode is both the lowest and the highest: not refused.
        let single = first_instability(&Modes { n: 1, weak: 1 }, 1.0)
            .unwrap()
            .unwrap();
        assert_eq!(single.mode, 1);
    }
}
