//! Progress on stderr, and a cost estimate before long runs.
//!
//! On a terminal (stdout and stderr both, no `--json`) progress is an
//! indicatif bar. Off a terminal it is a plain line every
//! [`LINE_INTERVAL`] (`sweep: 512/1501 points (34 %), 25 s elapsed, about
//! 48 s left`), so that a log shows a long run is alive; runs shorter than
//! that print nothing. `--json` runs and `--quiet` print neither, nor the
//! estimate.

use std::io::IsTerminal;
use std::sync::Mutex;
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::time::{Duration, Instant};

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};

use crate::stdio::stderr_line;

/// Time between two progress lines off a terminal.
pub const LINE_INTERVAL: Duration = Duration::from_secs(5);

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
}

/// A progress indicator on stderr; see the module docs.
pub struct Progress {
    bar: ProgressBar,
    lines: Option<Lines>,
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
        let Some(l) = &self.lines else {
            return;
        };
        let pos = l.pos.fetch_add(n, Ordering::Relaxed) + n;
        // Another thread printing right now is as good as this one.
        let Ok(mut last) = l.last.try_lock() else {
            return;
        };
        let now = Instant::now();
        if now.duration_since(*last) < LINE_INTERVAL {
            return;
        }
        *last = now;
        let elapsed = now.duration_since(l.start);
        let left = (pos > 0 && pos < l.len).then(|| {
            Duration::from_secs_f64(elapsed.as_secs_f64() * (l.len - pos) as f64 / pos as f64)
        });
        stderr_line(&format!(
            "{}: {pos}/{} ({} %), {} elapsed{}",
            l.what,
            l.len,
            100 * pos / l.len.max(1),
            human(elapsed),
            left.map_or(String::new(), |d| format!(", about {} left", human(d)))
        ));
    }

    /// Removes the bar (lines stay).
    pub fn finish_and_clear(&self) {
        self.bar.finish_and_clear();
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
    Progress {
        bar: ProgressBar::hidden(),
        lines: Some(Lines {
            what: what.to_string(),
            len: len as u64,
            pos: AtomicU64::new(0),
            start: now,
            last: Mutex::new(now),
        }),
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
