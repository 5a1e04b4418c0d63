//! Where an embedded computation runs: never on the caller's thread (a
//! Python thread's stack may be 64 KiB under `threading.stack_size`), but
//! on a pool of its own with sized stacks ([`pipedyn::run::on_pool`]),
//! while the caller releases the GIL and waits — waking every
//! [`POLL`] to let Python run its signal handlers. A handler that raises
//! (Ctrl-C's `KeyboardInterrupt`) sets the run's cancellation flag; the
//! computation's loops poll it once per eigen solve or point and stop, and
//! the exception is raised once the workers have let go of the borrowed
//! inputs.

use std::panic::AssertUnwindSafe;
use std::sync::{Mutex, mpsc};
use std::time::Duration;

use pipedyn::run::{Flag, grow_stack, on_pool};
use pyo3::prelude::*;

/// How often the waiting caller looks at Python's signals: with the
/// computation's own stop (one eigen solve, milliseconds) well inside the
/// 0.5 s contract of issue 24.
pub const POLL: Duration = Duration::from_millis(50);

/// Stack of the thread that starts the pool and waits for it: it only
/// holds the pool handle and a channel.
const STARTER_STACK: usize = 256 << 10;

/// Runs `work` as the module docs say and returns its result, or the
/// exception a signal handler raised meanwhile (the result is then
/// dropped: a cancelled run has none).
///
/// # Errors
///
/// The signal handler's exception (`KeyboardInterrupt` after Ctrl-C).
pub fn run<T: Send>(py: Python<'_>, work: impl FnOnce() -> T + Send) -> PyResult<T> {
    let flag = Flag::new();
    let (tx, rx) = mpsc::channel::<Option<T>>();
    // Shared with the detached wait (a receiver is not `Sync` alone).
    let rx = Mutex::new(rx);
    // The work stays here until a thread takes it, so that it can still
    // run on this thread if none can be started.
    let slot = Mutex::new(Some(work));
    let mut interrupted: Option<PyErr> = None;
    let outcome = std::thread::scope(|s| {
        let started = std::thread::Builder::new()
            .name("pipedyn-start".into())
            .stack_size(STARTER_STACK)
            .spawn_scoped(s, || {
                let work = slot.lock().ok().and_then(|mut w| w.take());
                let value = work.and_then(|work| {
                    // 0: rayon's default (RAYON_NUM_THREADS, else the cores).
                    std::panic::catch_unwind(AssertUnwindSafe(|| on_pool(0, &flag, work))).ok()
                });
                let _ = tx.send(value);
            });
        if started.is_err() {
            return Outcome::NoThread;
        }
        loop {
            let got = py.detach(|| match rx.lock() {
                Ok(rx) => rx.recv_timeout(POLL),
                Err(_) => Err(mpsc::RecvTimeoutError::Disconnected),
            });
            match got {
                Ok(Some(value)) => return Outcome::Done(value),
                Ok(None) | Err(mpsc::RecvTimeoutError::Disconnected) => return Outcome::Panicked,
                Err(mpsc::RecvTimeoutError::Timeout) => {}
            }
            if interrupted.is_none()
                && let Err(e) = py.check_signals()
            {
                flag.cancel();
                interrupted = Some(e);
            }
        }
    });
    if let Some(e) = interrupted {
        return Err(e);
    }
    match outcome {
        Outcome::Done(value) => Ok(value),
        Outcome::Panicked => Err(pyo3::exceptions::PyRuntimeError::new_err(
            "the computation stopped without a result (a panic inside pipedyn)",
        )),
        Outcome::NoThread => {
            // No thread at all (`ulimit -u`): here, on a stack of its own,
            // without the GIL; Ctrl-C is then seen only after the run.
            let work = slot.into_inner().ok().flatten().ok_or_else(|| {
                pyo3::exceptions::PyRuntimeError::new_err("the computation was lost")
            })?;
            Ok(py.detach(|| grow_stack(work)))
        }
    }
}

enum Outcome<T> {
    Done(T),
    Panicked,
    NoThread,
}

/// [`grow_stack`] without the GIL: for the short preparation of a case,
/// which must not be cancelled (its result is cached).
pub fn prepare<T: Send>(py: Python<'_>, work: impl FnOnce() -> T + Send) -> T {
    py.detach(|| grow_stack(work))
}
