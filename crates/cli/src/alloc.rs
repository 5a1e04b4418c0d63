//! An allocation the system refuses (`ulimit -v`, a memory cgroup, a
//! kernel that does not overcommit) ends the run with exit 3, one line on
//! stderr and the run's temporary output files removed (issue 24, class
//! 3), instead of Rust's default: a message and `abort()` (exit 134, core
//! dump, temporary files left).
//!
//! [`Guarded`] is the process's global allocator: [`System`], except that
//! a null return never comes back. Nothing in the command relies on
//! recovering from a refused allocation (`try_reserve`), so every refusal
//! is final. The exit path must not allocate (the allocator has just said
//! no): the message is composed in a stack buffer and written with one
//! `write(2)` to fd 2; the staged temporary files are removed through
//! [`outputs::remove_staged_on_alloc_failure`] (a `try_lock`, so a thread
//! that failed while holding the registry cannot deadlock; paths shorter
//! than 384 bytes reach `unlink` without allocating); then `_exit(3)`,
//! which runs no `atexit` handler and no destructor that could allocate.
//! A second failure on the way (another thread, or a long path) goes
//! straight to `_exit(3)`.

use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicBool, Ordering};

use crate::outputs;

/// Exit code of a refused allocation (a failed computation).
const EXIT_OUT_OF_MEMORY: i32 = 3;

/// [`System`], with a refused allocation ending the process (see the
/// module docs).
pub struct Guarded;

// SAFETY: every call is forwarded to `System` with the same arguments; a
// null result never returns (the process exits).
unsafe impl GlobalAlloc for Guarded {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        // SAFETY: the caller's contract for `alloc`, passed on.
        let p = unsafe { System.alloc(layout) };
        if p.is_null() {
            refused(layout.size());
        }
        p
    }

    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        // SAFETY: as for `alloc`.
        let p = unsafe { System.alloc_zeroed(layout) };
        if p.is_null() {
            refused(layout.size());
        }
        p
    }

    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: `ptr` came from `System` through this allocator.
        unsafe { System.dealloc(ptr, layout) }
    }

    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        // SAFETY: as for `dealloc`; on null the old block is still valid
        // and is left to the exiting process.
        let p = unsafe { System.realloc(ptr, layout, new_size) };
        if p.is_null() {
            refused(new_size);
        }
        p
    }
}

/// Set by the first refused allocation.
static EXITING: AtomicBool = AtomicBool::new(false);

/// Ends the process after a refused allocation of `bytes` (see the module
/// docs): one stderr line, temporary files removed, exit 3.
#[cold]
fn refused(bytes: usize) -> ! {
    if !EXITING.swap(true, Ordering::SeqCst) {
        let mut buf = [0u8; 256];
        let n = message(bytes, &mut buf);
        // SAFETY: a plain write(2) of an initialized stack buffer.
        let _ = unsafe { libc::write(2, buf.as_ptr().cast(), n) };
        outputs::remove_staged_on_alloc_failure();
    }
    // SAFETY: _exit(2) ends the process at once; nothing runs after it.
    unsafe { libc::_exit(EXIT_OUT_OF_MEMORY) }
}

/// The stderr line for a refused allocation of `bytes`, written into
/// `buf` without allocating; returns its length.
fn message(bytes: usize, buf: &mut [u8; 256]) -> usize {
    const HEAD: &[u8] = b"error: out of memory: the system refused an allocation of ";
    const TAIL: &[u8] = b" bytes (a memory limit such as ulimit -v?); no output written; \
reduce the run (fewer points, orders or modes) or raise the limit\n";
    let mut digits = [0u8; 20];
    let mut i = digits.len();
    let mut v = bytes;
    loop {
        i -= 1;
        digits[i] = b'0' + (v % 10) as u8;
        v /= 10;
        if v == 0 {
            break;
        }
    }
    let mut n = 0;
    for part in [HEAD, &digits[i..], TAIL] {
        buf[n..n + part.len()].copy_from_slice(part);
        n += part.len();
    }
    n
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_message_is_one_line_with_the_size() {
        let mut buf = [0u8; 256];
        let n = message(123_456_789, &mut buf);
        let text = std::str::from_utf8(&buf[..n]).unwrap();
        assert!(text.starts_with("error: out of memory: "), "{text}");
        assert!(text.contains(" 123456789 bytes "), "{text}");
        assert_eq!(text.matches('\n').count(), 1);
        assert!(text.ends_with('\n'));
        // The largest size still fits the buffer.
        let n = message(usize::MAX, &mut buf);
        assert!(
            std::str::from_utf8(&buf[..n])
                .unwrap()
                .contains("18446744073709551615")
        );
        let n = message(0, &mut buf);
        assert!(std::str::from_utf8(&buf[..n]).unwrap().contains(" 0 bytes"));
    }
}
