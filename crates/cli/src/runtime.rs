//! Where the command runs: a thread pool with explicit stack sizes, a
//! bounded thread count, a one-thread fallback, and SIGINT / SIGTERM
//! handling that removes the run's temporary files and exits 130.
//!
//! The command itself runs as a job on the pool, never on the main thread
//! ([`run_off_main`]: not even the waiting does):
//! the main thread's stack is whatever `ulimit -s` says (64 KiB is enough
//! to abort a deep eigensolve), a pool thread's is [`STACK_BYTES`]. A
//! waiting thread meanwhile waits for the job, watches for signals and prints the
//! progress lines that are due (`progress::heartbeat`). Where no thread
//! can be started, the job runs on the main thread on a stack of
//! [`STACK_BYTES`] allocated for it (`pipedyn::run::grow_stack`).
//!
//! Below about 12 KiB (`ulimit -s 8`) no program starts at all: the kernel
//! and the dynamic loader need that much before `main` (`/bin/true`
//! itself dies of SIGSEGV there), so that limit is outside the program's
//! reach.

use std::num::NonZeroUsize;
use std::sync::mpsc;
use std::time::Duration;

use rayon::{ThreadPool, ThreadPoolBuilder};
use signal_hook::consts::{SIGINT, SIGTERM};
use signal_hook::iterator::Signals;

use crate::outputs;
use crate::stdio::stderr_line;

/// Stack of every thread that does the work (bytes). Ample for the deepest
/// recursion (event bisection, faer's blocked kernels); only touched pages
/// are ever committed.
pub const STACK_BYTES: usize = pipedyn::run::STACK_BYTES;

/// Exit code after SIGINT or SIGTERM (128 + 2, the shell's convention for
/// an interrupted command).
pub const EXIT_INTERRUPTED: u8 = 130;

/// Most worker threads `RAYON_NUM_THREADS` may ask for: 4 per core, at
/// least 4, at most 256. More threads than that only cost memory.
pub fn max_threads(cores: usize) -> usize {
    cores.saturating_mul(4).clamp(4, 256)
}

/// The thread count from `RAYON_NUM_THREADS` (`None`: unset) and the core
/// count, with a notice when the value is not used as given.
pub fn thread_count(env: Option<&str>, cores: usize) -> (usize, Option<String>) {
    let cores = cores.max(1);
    let bound = max_threads(cores);
    let Some(raw) = env else {
        return (cores, None);
    };
    let shown = crate::stdio::elide(raw.trim(), 40);
    match raw.trim().parse::<usize>() {
        Ok(0) => (cores, None),
        Ok(n) if n <= bound => (n, None),
        Ok(_) => (
            bound,
            Some(format!(
                "RAYON_NUM_THREADS = {shown} is above the bound of {bound} threads ({cores} cores); using {bound}"
            )),
        ),
        Err(_) => (
            cores,
            Some(format!(
                "RAYON_NUM_THREADS = `{shown}` is not a whole number; using {cores} threads"
            )),
        ),
    }
}

/// Builds the pool: `threads` workers with [`STACK_BYTES`] stacks, or, if
/// the system refuses threads (`ulimit -u`), the current thread alone.
fn build_pool(threads: usize) -> Result<ThreadPool, (ThreadPool, String)> {
    // `PIPEDYN_TEST_NO_THREADS`: behave as if the system refused threads,
    // so that tests reach the fallback where `ulimit -u` cannot (root is
    // exempt from it). Unset, as in normal use: threads are asked for.
    let built = if std::env::var_os("PIPEDYN_TEST_NO_THREADS").is_some() {
        Err("PIPEDYN_TEST_NO_THREADS is set".to_string())
    } else {
        ThreadPoolBuilder::new()
            .num_threads(threads)
            .stack_size(STACK_BYTES)
            .thread_name(|i| format!("pipedyn-{i}"))
            .build()
            .map_err(|e| e.to_string())
    };
    match built {
        Ok(pool) => Ok(pool),
        Err(e) => {
            let why = crate::stdio::join_lines(&e);
            match ThreadPoolBuilder::new()
                .num_threads(1)
                .use_current_thread()
                .build()
            {
                Ok(pool) => Err((pool, why)),
                // Cannot happen (no thread is spawned); keep going without rayon's help.
                Err(e2) => {
                    stderr_line(&format!(
                        "error: cannot set up even a one-thread pool: {}",
                        crate::stdio::join_lines(&e2.to_string())
                    ));
                    std::process::exit(i32::from(crate::common::EXIT_COMPUTE));
                }
            }
        }
    }
}

/// Catches SIGXFSZ, so that a write beyond `ulimit -f` fails with EFBIG
/// (one error line, exit 3, temporary files removed) instead of the signal
/// killing the process and leaving its temporary files behind (issue 24
/// class 5). The flag itself is never read: the write's error is what
/// counts.
fn ignore_file_size_signal() {
    use std::sync::Arc;
    use std::sync::atomic::AtomicBool;
    let _ = signal_hook::flag::register(
        signal_hook::consts::SIGXFSZ,
        Arc::new(AtomicBool::new(false)),
    );
}

/// Stack of the thread that waits for the work and watches for signals
/// (bytes): it formats a progress line at most.
const WAITER_STACK: usize = 1 << 20;

/// [`run`], but from a thread of its own with a [`WAITER_STACK`] stack:
/// the main thread, whose stack is `ulimit -s` (16 KiB works only
/// sometimes), only starts it and joins it. Where no thread can be
/// started, [`run`] runs here on a stack allocated for it.
pub fn run_off_main(work: fn() -> u8) -> u8 {
    match std::thread::Builder::new()
        .name("pipedyn-main".into())
        .stack_size(WAITER_STACK)
        .spawn(move || run(work))
    {
        Ok(waiter) => waiter.join().unwrap_or(101),
        Err(_) => pipedyn::run::grow_stack(|| run(work)),
    }
}

/// Runs `work` on the pool and returns its exit code; see the module docs.
pub fn run(work: fn() -> u8) -> u8 {
    let cores = std::thread::available_parallelism().map_or(1, NonZeroUsize::get);
    let env = std::env::var("RAYON_NUM_THREADS").ok();
    let (threads, notice) = thread_count(env.as_deref(), cores);
    ignore_file_size_signal();
    if let Some(n) = notice {
        crate::stdio::warn(&n);
    }
    let pool = match build_pool(threads) {
        Ok(pool) => pool,
        Err((pool, why)) => {
            crate::stdio::warn(&format!(
                "cannot start worker threads ({why}); running on one thread, \
                 and SIGINT will not remove temporary files (the next run does)"
            ));
            // The main thread is the pool's only thread; its own stack is
            // `ulimit -s` (64 KiB overflows in a deep solve), so the work
            // runs on a stack of STACK_BYTES allocated for it.
            return pipedyn::run::grow_stack(|| pool.install(work));
        }
    };
    // Signals are taken over only now that a thread exists to do the work.
    let mut signals = Signals::new([SIGINT, SIGTERM]).ok();
    let (tx, rx) = mpsc::channel::<u8>();
    pool.spawn(move || {
        let code = std::panic::catch_unwind(work).unwrap_or_else(|_| {
            // A panic skipped `main`'s end: no file of this run is committed.
            outputs::discard_pending();
            101
        });
        let _ = tx.send(code);
    });
    loop {
        match rx.recv_timeout(Duration::from_millis(20)) {
            Ok(code) => return code,
            Err(mpsc::RecvTimeoutError::Disconnected) => return 101,
            Err(mpsc::RecvTimeoutError::Timeout) => crate::progress::heartbeat(),
        }
        if let Some(s) = signals.as_mut()
            && s.pending().next().is_some()
        {
            // Hold the registry so that no commit starts, and leave.
            let _guard = outputs::remove_all_staged();
            stderr_line("interrupted: temporary files removed, no output written");
            std::process::exit(i32::from(EXIT_INTERRUPTED));
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn thread_count_is_bounded_and_notices_say_why() {
        assert_eq!(thread_count(None, 2), (2, None));
        assert_eq!(thread_count(Some("3"), 2), (3, None));
        assert_eq!(thread_count(Some("0"), 2), (2, None));
        let (n, note) = thread_count(Some("100000"), 2);
        assert_eq!(n, 8);
        assert!(note.unwrap().contains("bound of 8"));
        let (n, note) = thread_count(Some("many"), 2);
        assert_eq!(n, 2);
        assert!(note.unwrap().contains("not a whole number"));
        assert_eq!(max_threads(1000), 256);
    }

    #[test]
    fn the_work_runs_on_a_pool_thread_not_the_callers() {
        // The stack size itself is checked end to end under `ulimit -s 64`
        // (tests/hostile/).
        let pool = match build_pool(2) {
            Ok(p) => p,
            Err((_, why)) => panic!("no pool: {why}"),
        };
        let name = pool.install(|| std::thread::current().name().map(str::to_owned));
        assert!(name.is_some_and(|n| n.starts_with("pipedyn-")));
    }
}
