//! Cooperative cancellation of a running computation, as seen from inside
//! the component crates.
//!
//! A front end that can be interrupted while a computation runs on threads
//! of its own (the Python binding: Ctrl-C must reach Python within 0.5 s)
//! installs one flag on every thread of the computation's pool
//! ([`install`], from the pool's start handler and on the thread that
//! starts the work) and sets it ([`Flag::cancel`]) to stop. The loops of the
//! component crates poll [`requested`] once per unit of work (one eigen
//! solve, one determinant, one scan step) and stop with their crate's
//! `Cancelled` error; the facade's `pipedyn::run::Monitor` polls
//! it too. A thread with no flag installed (the CLI, whose SIGINT ends the
//! process, or a library user's own threads) is never cancelled, and the
//! poll costs one thread-local read.

use std::cell::RefCell;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};

thread_local! {
    static FLAG: RefCell<Option<Flag>> = const { RefCell::new(None) };
}

/// A cancellation flag shared by the threads of one computation.
#[derive(Clone, Debug, Default)]
pub struct Flag(Arc<AtomicBool>);

impl Flag {
    /// A flag not (yet) set.
    pub fn new() -> Self {
        Self::default()
    }

    /// Asks every thread polling this flag to stop.
    pub fn cancel(&self) {
        self.0.store(true, Ordering::Relaxed);
    }

    /// Whether [`Flag::cancel`] was called.
    pub fn is_set(&self) -> bool {
        self.0.load(Ordering::Relaxed)
    }
}

/// Makes `flag` the current thread's cancellation flag (replacing any).
pub fn install(flag: Flag) {
    FLAG.with(|f| *f.borrow_mut() = Some(flag));
}

/// Whether the current thread's computation was asked to stop (false when
/// no flag is installed).
pub fn requested() -> bool {
    FLAG.with(|f| f.borrow().as_ref().is_some_and(Flag::is_set))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_flag_is_seen_only_where_installed() {
        // issue 24 class 7: the poll the loops use.
        assert!(!requested());
        let flag = Flag::new();
        install(flag.clone());
        assert!(!requested());
        let other = std::thread::spawn(requested);
        flag.cancel();
        assert!(requested());
        assert!(!other.join().unwrap());
    }
}
