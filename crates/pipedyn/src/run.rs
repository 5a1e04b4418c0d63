//! How a long analysis reports to its caller while it runs, and how the
//! caller stops it: one [`Monitor`] per run, passed by reference to every
//! long analysis (sweep, map, curve, critical, events, response, shapes,
//! convergence, compare-slip, study, reproduce).
//!
//! - Progress: the analysis calls [`Monitor::start`] once per stage (what
//!   it counts, how many units, and where it can measure it, the time of
//!   one unit on one thread, for a cost estimate), then [`Monitor::tick`]
//!   with the units done — from any worker thread, in any order.
//! - Cancellation: the analysis polls [`Monitor::check`] once per unit
//!   (point, sample, scan step) and stops with
//!   [`AnalysisError::Cancelled`]. The component crates' inner loops poll
//!   the thread's [`pipedyn_numeric::cancel`] flag instead (one eigen solve
//!   at a time); [`on_pool`] installs that flag on every thread of a pool
//!   of its own, which is how the Python binding stops a run within a
//!   fraction of a second of Ctrl-C.
//!
//! Neither changes a result: a run that is not cancelled computes exactly
//! what it computes without a monitor.

use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::Duration;

use faer::Mat;
use pipedyn_transform::{SystemFamily, TruncatedSystem};

pub use pipedyn_numeric::cancel::Flag;

use crate::error::AnalysisError;

/// What a long computation tells its caller while it runs.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Tick {
    /// A stage begins: `total` units of `what` (`"points"`, `"samples"`,
    /// `"scan steps"`, `"tables"` …); `per_unit` is the measured time of one
    /// unit on one thread where the analysis measured it (for a cost
    /// estimate).
    Start {
        /// What the units are, plural.
        what: &'static str,
        /// Units of work in this stage.
        total: usize,
        /// The measured time of one unit on one thread.
        per_unit: Option<Duration>,
        /// Whether the units run in parallel (else one after another).
        parallel: bool,
    },
    /// `done` of the current stage's `total` units are finished.
    Done {
        /// Units finished so far.
        done: usize,
        /// Units in all.
        total: usize,
    },
}

/// A progress callback: called with each [`Tick`], from any thread.
pub type ProgressFn<'a> = &'a (dyn Fn(Tick) + Sync);

/// Progress and cancellation of one run; see the module docs.
/// `Monitor::default()` (= [`Monitor::NONE`]) reports nothing and is
/// stopped only by the thread's cancellation flag.
#[derive(Clone, Copy, Default)]
pub struct Monitor<'a> {
    progress: Option<ProgressFn<'a>>,
    cancel: Option<&'a Flag>,
}

impl std::fmt::Debug for Monitor<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Monitor")
            .field("progress", &self.progress.is_some())
            .field("cancel", &self.cancel)
            .finish()
    }
}

impl<'a> Monitor<'a> {
    /// No progress, no flag of its own.
    pub const NONE: Monitor<'static> = Monitor {
        progress: None,
        cancel: None,
    };

    /// Reports to `progress`.
    pub fn new(progress: ProgressFn<'a>) -> Self {
        Self {
            progress: Some(progress),
            cancel: None,
        }
    }

    /// Also stops when `flag` is set.
    #[must_use]
    pub fn with_cancel(mut self, flag: &'a Flag) -> Self {
        self.cancel = Some(flag);
        self
    }

    /// True if anyone listens to the progress (an analysis may skip
    /// measuring a unit for the estimate otherwise).
    pub fn wants_progress(&self) -> bool {
        self.progress.is_some()
    }

    /// A stage of `total` units of `what`, run in parallel or not, begins.
    pub fn start(
        &self,
        what: &'static str,
        total: usize,
        per_unit: Option<Duration>,
        parallel: bool,
    ) {
        if let Some(p) = self.progress {
            p(Tick::Start {
                what,
                total,
                per_unit,
                parallel,
            });
        }
    }

    /// `done` of `total` units are finished.
    pub fn tick(&self, done: usize, total: usize) {
        if let Some(p) = self.progress {
            p(Tick::Done { done, total });
        }
    }

    /// Whether the run was asked to stop (its own flag or the thread's).
    pub fn is_cancelled(&self) -> bool {
        self.cancel.is_some_and(Flag::is_set) || pipedyn_numeric::cancel::requested()
    }

    /// [`AnalysisError::Cancelled`] once the run was asked to stop.
    ///
    /// # Errors
    ///
    /// As said.
    pub fn check(&self) -> Result<(), AnalysisError> {
        if self.is_cancelled() {
            Err(AnalysisError::Cancelled)
        } else {
            Ok(())
        }
    }
}

/// A model that tells a [`Monitor`] how far in Γ_l a scan on it has got:
/// the component crates' scans (first instability, events, divergence)
/// step upward in Γ_l and bisect below the step they reached, so the
/// largest Γ_l asked for so far measures their progress, in units of
/// `step` up to `gamma_max`. A probe more than 2 % of the range ahead of
/// the scan (a check at Γ_max) is not counted. Every method forwards to
/// the model unchanged (the results are those of the model itself).
#[derive(Debug)]
pub struct Watched<'m, 'p> {
    inner: &'m dyn SystemFamily,
    monitor: &'m Monitor<'p>,
    step: f64,
    total: usize,
    done: AtomicUsize,
}

impl<'m, 'p> Watched<'m, 'p> {
    /// `inner`, scanned in `total` steps of `step` (the caller has told
    /// `monitor` that the stage begins, [`Monitor::start`]).
    pub fn new(
        inner: &'m dyn SystemFamily,
        monitor: &'m Monitor<'p>,
        step: f64,
        total: usize,
    ) -> Self {
        Self {
            inner,
            monitor,
            step,
            total,
            done: AtomicUsize::new(0),
        }
    }

    fn seen(&self, gamma_l: f64) {
        let d = ((gamma_l / self.step) as usize).min(self.total);
        let done = self.done.load(Ordering::Relaxed);
        // A probe far ahead of the scan (a structure check at Γ_max, the
        // bracket points of a shortcut) is not progress: only steps within
        // 2 % of the range beyond the last are.
        if d > done && d - done <= self.total / 50 + 2 {
            self.done.fetch_max(d, Ordering::Relaxed);
            self.monitor.tick(d, self.total);
        }
    }
}

impl SystemFamily for Watched<'_, '_> {
    fn order(&self) -> usize {
        self.inner.order()
    }
    fn system_into(&self, gamma_l: f64, out: &mut TruncatedSystem) {
        self.seen(gamma_l);
        self.inner.system_into(gamma_l, out);
    }
    fn stiffness_into(&self, gamma_l: f64, out: &mut Mat<f64>) {
        self.seen(gamma_l);
        self.inner.stiffness_into(gamma_l, out);
    }
    fn frequency_limit(&self) -> f64 {
        self.inner.frequency_limit()
    }
    fn rounding_rtol(&self) -> f64 {
        self.inner.rounding_rtol()
    }
}

/// Stack of every thread [`on_pool`] starts (bytes): ample for the deepest
/// recursion (event bisection, faer's blocked kernels); only touched pages
/// are committed. The CLI's pool uses the same.
pub const STACK_BYTES: usize = 16 << 20;

/// Runs `work` on a pool of its own with `threads` workers (0: rayon's
/// default, `RAYON_NUM_THREADS` else one per core) of
/// [`STACK_BYTES`] stacks, `flag` installed as every worker's cancellation
/// flag, and returns its result; the calling thread only waits (its stack
/// may be as small as the system allows).
///
/// If the system refuses threads (`ulimit -u`), `work` runs on the calling
/// thread, on a stack of [`STACK_BYTES`] allocated for it
/// ([`grow_stack`]), with `flag` installed there.
pub fn on_pool<T: Send>(threads: usize, flag: &Flag, work: impl FnOnce() -> T + Send) -> T {
    let handler_flag = flag.clone();
    let pool = rayon::ThreadPoolBuilder::new()
        // 0 is rayon's own default; clamping it to 1 made every Python
        // call serial (a 10,000-sample study took 8.7 s instead of 4).
        .num_threads(threads)
        .stack_size(STACK_BYTES)
        .thread_name(|i| format!("pipedyn-{i}"))
        .start_handler(move |_| pipedyn_numeric::cancel::install(handler_flag.clone()))
        .build();
    match pool {
        Ok(pool) => pool.install(work),
        Err(_) => {
            pipedyn_numeric::cancel::install(flag.clone());
            grow_stack(work)
        }
    }
}

/// Runs `work` on the current thread with a stack of at least
/// [`STACK_BYTES`]: the route when no thread can be started, where the
/// current thread's own stack (`ulimit -s`, or 64 KiB for a Python thread
/// under `threading.stack_size`) would overflow in a deep solve.
pub fn grow_stack<T>(work: impl FnOnce() -> T) -> T {
    stacker::grow(STACK_BYTES, work)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_monitor_sees_its_flag_and_the_threads() {
        // issue 24 class 7: the poll every long loop makes.
        let flag = Flag::new();
        let m = Monitor::NONE.with_cancel(&flag);
        assert!(m.check().is_ok());
        flag.cancel();
        assert_eq!(m.check(), Err(AnalysisError::Cancelled));
        let pool_flag = Flag::new();
        pool_flag.cancel();
        let seen = on_pool(2, &pool_flag, || {
            rayon::broadcast(|_| Monitor::NONE.is_cancelled())
        });
        assert_eq!(seen, vec![true, true]);
        assert!(!Monitor::NONE.is_cancelled());
    }

    #[test]
    fn a_pool_of_zero_threads_has_rayons_default_count() {
        // Python runs every analysis through `on_pool(0, …)`: it must be as
        // parallel as rayon's default pool, not one thread.
        let default = rayon::ThreadPoolBuilder::new()
            .build()
            .unwrap()
            .current_num_threads();
        let got = on_pool(0, &Flag::new(), rayon::current_num_threads);
        assert_eq!(got, default);
        assert_eq!(on_pool(3, &Flag::new(), rayon::current_num_threads), 3);
    }

    #[test]
    fn a_grown_stack_holds_a_deep_recursion() {
        // issue 24 class 6: 1 MiB of frames on a 64 KiB thread.
        fn deep(n: usize) -> usize {
            // 1 KiB of frame per level, kept by black_box.
            let pad = std::hint::black_box([1_u8; 1024]);
            if n == 0 {
                0
            } else {
                deep(n - 1) + usize::from(pad[n % 1024])
            }
        }
        let r = std::thread::Builder::new()
            .stack_size(64 << 10)
            .spawn(|| grow_stack(|| deep(1024)))
            .unwrap()
            .join()
            .unwrap();
        assert_eq!(r, 1024);
    }
}
