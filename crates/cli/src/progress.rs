//! Progress on stderr, and a cost estimate before long runs.
//!
//! On a terminal (stdout and stderr both, no `--json`) progress is an
//! indicatif bar. Off a terminal it is a plain line every
//! [`LINE_INTERVAL`] (`sweep: 512/1501 points (34 %), 25 s elapsed, about
//! 48 s left`), so that a log shows a long run is alive; runs shorter than
//! that print nothing. `--json` runs and `--quiet` print neither, nor the
//! estimate.
//!
//! [`Watch`] is the CLI's side of the facade's `pipedyn::run::Monitor`:
//! one indicator per stage the analysis announces, with the cost estimate
//! where the analysis measured a unit. Lines are also printed between two
//! ticks ([`heartbeat`], called by the waiting main thread), so that a
//! stage whose units are slow still shows it is alive.

use std::io::IsTerminal;
use std::sync::atomic::{AtomicBool, AtomicU64, AtomicUsize, Ordering};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};

use pipedyn::run::Tick;

use crate::stdio::stderr_line;

/// Time between two progress lines off a terminal.
pub const LINE_INTERVAL: Duration = Duration::from_secs(5);

/// [`LINE_INTERVAL`], or `PIPEDYN_TEST_PROGRESS_MS` milliseconds (at least
/// 10) where set: the hostile tests see the lines of a long command
/// without waiting 5 s for each. Unset, as in normal use: 5 s.
fn line_interval() -> Duration {
    std::env::var("PIPEDYN_TEST_PROGRESS_MS")
        .ok()
        .and_then(|v| v.parse::<u64>().ok())
        .map_or(LINE_INTERVAL, |ms| Duration::from_millis(ms.max(10)))
}

/// The lines-mode indicator of the running stage, for [`heartbeat`].
static ACTIVE: Mutex<Option<Arc<Lines>>> = Mutex::new(None);

/// Prints the running stage's progress line if one is due (off a
/// terminal only): called every few milliseconds by the thread that
/// waits for the work (runtime.rs).
pub fn heartbeat() {
    let active = ACTIVE.try_lock().ok().and_then(|a| a.clone());
    if let Some(l) = active {
        l.maybe_print();
    }
}
/// Estimated run times above this are announced on stderr.
pub const ESTIMATE_THRESHOLD: Duration = Duration::from_secs(20);

static QUIET: AtomicBool = AtomicBool::new(false);

/// Sets `--quiet` for the whole run.
pub fn set_quiet(quiet: bool) {
    QUIET.store(quiet, Ordering::Relaxed);
}

fn quiet() -> bool {
    QUIET.load(Ordering::Relaxed)
}

/// Lines mode: counts and the time of the last line.
struct Lines {
    what: String,
    len: u64,
    pos: AtomicU64,
    start: Instant,
    last: Mutex<Instant>,
    interval: Duration,
}

impl Lines {
    /// A line, if [`Lines::interval`] has passed since the last.
    fn maybe_print(&self) {
        // Another thread printing right now is as good as this one.
        let Ok(mut last) = self.last.try_lock() else {
            return;
        };
        let now = Instant::now();
        if now.duration_since(*last) < self.interval {
            return;
        }
        *last = now;
        let pos = self.pos.load(Ordering::Relaxed).min(self.len);
        let elapsed = now.duration_since(self.start);
        let left = (pos > 0 && pos < self.len).then(|| {
            Duration::from_secs_f64(elapsed.as_secs_f64() * (self.len - pos) as f64 / pos as f64)
        });
        stderr_line(&format!(
            "{}: {pos}/{} ({} %), {} elapsed{}",
            self.what,
            self.len,
            100 * pos / self.len.max(1),
            human(elapsed),
            left.map_or(String::new(), |d| format!(", about {} left", human(d)))
        ));
    }
}

/// A progress indicator on stderr; see the module docs.
pub struct Progress {
    bar: ProgressBar,
    lines: Option<Arc<Lines>>,
}

impl Progress {
    /// Shows nothing.
    pub fn hidden() -> Self {
        Self {
            bar: ProgressBar::hidden(),
            lines: None,
        }
    }

    /// Advances by `n` units.
    pub fn inc(&self, n: u64) {
        self.bar.inc(n);
        if let Some(l) = &self.lines {
            l.pos.fetch_add(n, Ordering::Relaxed);
            l.maybe_print();
        }
    }

    /// Removes the bar (lines stay) and stops the [`heartbeat`] lines.
    pub fn finish_and_clear(&self) {
        self.bar.finish_and_clear();
        if let Some(l) = &self.lines
            && let Ok(mut a) = ACTIVE.lock()
            && a.as_ref().is_some_and(|x| Arc::ptr_eq(x, l))
        {
            *a = None;
        }
    }
}

/// A progress indicator for `len` units of `what` (see the module docs).
pub fn progress(len: usize, json: bool, what: &str) -> Progress {
    if json || quiet() {
        return Progress::hidden();
    }
    let stderr_tty = std::io::stderr().is_terminal();
    if stderr_tty && std::io::stdout().is_terminal() {
        let bar = ProgressBar::with_draw_target(Some(len as u64), ProgressDrawTarget::stderr());
        if let Ok(style) = ProgressStyle::with_template("{msg} [{bar:40}] {pos}/{len} ({eta} left)")
        {
            bar.set_style(style.progress_chars("=> "));
        }
        bar.set_message(what.to_string());
        return Progress { bar, lines: None };
    }
    if stderr_tty {
        return Progress::hidden();
    }
    let now = Instant::now();
    let lines = Arc::new(Lines {
        what: what.to_string(),
        len: len as u64,
        pos: AtomicU64::new(0),
        start: now,
        last: Mutex::new(now),
        interval: line_interval(),
    });
    if let Ok(mut a) = ACTIVE.lock() {
        *a = Some(lines.clone());
    }
    Progress {
        bar: ProgressBar::hidden(),
        lines: Some(lines),
    }
}

/// The CLI's side of a `pipedyn::run::Monitor` (see the module docs):
/// `Monitor::new(&|t| watch.on(t))`.
pub struct Watch {
    command: &'static str,
    json: bool,
    bar: Mutex<Option<Progress>>,
    seen: AtomicUsize,
}

impl Watch {
    /// For `command` (the indicator reads `COMMAND WHAT: done/total …`),
    /// silent with `--json`.
    pub fn new(command: &'static str, json: bool) -> Self {
        Self {
            command,
            json,
            bar: Mutex::new(None),
            seen: AtomicUsize::new(0),
        }
    }

    /// Shows `tick`: a new stage (announced when its estimate is long) or
    /// units done.
    pub fn on(&self, tick: Tick) {
        let Ok(mut bar) = self.bar.lock() else {
            return;
        };
        match tick {
            Tick::Start {
                what,
                total,
                per_unit,
                parallel,
            } => {
                if let Some(u) = per_unit {
                    let (threads, how) = if parallel {
                        let t = threads();
                        (
                            t,
                            format!("{total} {what} × {:.2} s on {t} threads", u.as_secs_f64()),
                        )
                    } else {
                        (1, format!("{total} {what} × {:.3} s each", u.as_secs_f64()))
                    };
                    announce(estimate(total as f64, u, threads), &how, self.json);
                }
                if let Some(old) = bar.take() {
                    old.finish_and_clear();
                }
                self.seen.store(0, Ordering::Relaxed);
                let label = if self.command.is_empty() {
                    what.to_string()
                } else {
                    format!("{} {what}", self.command)
                };
                *bar = Some(progress(total, self.json, &label));
            }
            Tick::Done { done, total } => {
                let before = self.seen.fetch_max(done, Ordering::Relaxed);
                if let Some(b) = bar.as_ref() {
                    b.inc(done.saturating_sub(before) as u64);
                    // What follows the stage (estimates, output) is not
                    // this stage's: no bar at 100 % meanwhile.
                    if done >= total {
                        b.finish_and_clear();
                    }
                }
            }
        }
    }

    /// Removes the indicator.
    pub fn finish(&self) {
        if let Ok(mut bar) = self.bar.lock()
            && let Some(b) = bar.take()
        {
            b.finish_and_clear();
        }
    }
}

/// Advances `bar` by one on each [`Tick::Done`]: for the analyses whose
/// cost the CLI announces itself (map, curve, study).
pub fn inc_on_done(bar: &Progress, tick: Tick) {
    if let Tick::Done { .. } = tick {
        bar.inc(1);
    }
}

/// `42 s`, `3 min 5 s`, `2 h 10 min`.
pub fn human(d: Duration) -> String {
    let s = d.as_secs();
    if s < 60 {
        format!("{:.0} s", d.as_secs_f64())
    } else if s < 3600 {
        format!("{} min {} s", s / 60, s % 60)
    } else {
        format!("{} h {} min", s / 3600, (s % 3600) / 60)
    }
}

/// The estimated time of `units` units of work that cost `per_unit` each
/// on one thread, spread over `threads`.
pub fn estimate(units: f64, per_unit: Duration, threads: usize) -> Duration {
    let t = per_unit.as_secs_f64() * units / threads.max(1) as f64;
    Duration::from_secs_f64(t.clamp(0.0, 1e9))
}

/// Says on stderr that the run will take `total`, when that is above
/// [`ESTIMATE_THRESHOLD`] (not with `--json` or `--quiet`). `how` explains
/// the estimate (`1501 points × 0.2 s on 2 threads`).
pub fn announce(total: Duration, how: &str, json: bool) {
    if json || quiet() || total < ESTIMATE_THRESHOLD {
        return;
    }
    stderr_line(&format!(
        "note: this run will take about {} ({how}); --quiet hides this note and the progress lines",
        human(total)
    ));
}

/// The number of threads the work is spread over.
pub fn threads() -> usize {
    rayon::current_num_threads()
}

/// Times one unit of work `f`, returning its result and its duration.
pub fn timed<T>(f: impl FnOnce() -> T) -> (T, Duration) {
    let t0 = Instant::now();
    let r = f();
    (r, t0.elapsed())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn durations_read_naturally() {
        assert_eq!(human(Duration::from_secs(42)), "42 s");
        assert_eq!(human(Duration::from_secs(185)), "3 min 5 s");
        assert_eq!(human(Duration::from_secs(7800)), "2 h 10 min");
        // 1000 units of 0.5 s on 2 threads: 250 s.
        assert_eq!(
            estimate(1000.0, Duration::from_millis(500), 2),
            Duration::from_secs(250)
        );
    }
}
