//! A scope for calls into faer's dense kernels that leaves the CPU's vector
//! state clean when it ends.
//!
//! faer's hand-written AVX-512 matrix-multiply kernels (crate
//! `private-gemm-x86`, used by faer's products, LU solves and eigensolvers)
//! return without `vzeroupper`. The dirty upper halves of the vector
//! registers that they leave make every later SSE-encoded instruction (all
//! scalar floating-point code of this workspace, compiled for baseline
//! x86-64) run many times slower, until something clears them; a context
//! switch does not. Measured on this project's benchmark machine: the beam
//! eigenvalue scan at N_W = 10 took 1.19 ms after a matmul against 82.5 µs
//! clean, 12–19× over N_W = 6 … 40. The finding, the measurement and how to
//! check for a regression are in `docs/notes/avx-upper-state.md` of the
//! repository.
//!
//! Every call into faer that can reach those kernels goes through
//! [`faer_call`] (or holds a [`FaerScope`]); the clearing instruction itself
//! is private to this module, so no caller has to remember it.

/// A guard for faer calls: when it is dropped (at the end of its scope, on
/// an early return or while unwinding), it clears the upper halves of the
/// vector registers with `vzeroupper` where the CPU has AVX; elsewhere it
/// does nothing.
///
/// Prefer [`faer_call`], which clears right after the closure; a guard
/// clears only at the end of its enclosing scope, so scalar code between the
/// faer call and that point still runs with the dirty state.
#[must_use = "the state is cleared when the guard is dropped; bind it to a named variable"]
#[derive(Debug)]
pub struct FaerScope {
    _private: (),
}

impl FaerScope {
    /// Opens a scope; the state is cleared when the value is dropped.
    #[inline]
    pub fn new() -> Self {
        Self { _private: () }
    }
}

impl Default for FaerScope {
    fn default() -> Self {
        Self::new()
    }
}

impl Drop for FaerScope {
    #[inline]
    fn drop(&mut self) {
        clear_upper_vector_state();
    }
}

/// Runs `f`, which calls faer's dense kernels (products, LU, eigen
/// decompositions), and clears the upper vector state before returning its
/// result (also when `f` panics). Values are untouched: `vzeroupper` changes
/// no register bits below 128 and no memory, so results are bit-identical to
/// calling `f` directly.
///
/// ```
/// use pipedyn_numeric::faer_call;
/// let x = faer_call(|| 2.0_f64.sqrt());
/// assert_eq!(x, 2.0_f64.sqrt());
/// ```
#[inline]
pub fn faer_call<R>(f: impl FnOnce() -> R) -> R {
    let _scope = FaerScope::new();
    f()
}

/// Clears the upper halves of the vector registers (`vzeroupper`) where the
/// CPU has AVX; a no-op elsewhere. Private: reached only through
/// [`FaerScope`]'s `Drop`.
#[inline]
fn clear_upper_vector_state() {
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx") {
        // SAFETY: `vzeroupper` (AVX, checked above) zeroes bits 128 and up
        // of ymm0–15 and touches nothing else; xmm0–15 are declared
        // clobbered, so the compiler keeps no value in them across it.
        unsafe {
            std::arch::asm!(
                "vzeroupper",
                out("xmm0") _, out("xmm1") _, out("xmm2") _, out("xmm3") _,
                out("xmm4") _, out("xmm5") _, out("xmm6") _, out("xmm7") _,
                out("xmm8") _, out("xmm9") _, out("xmm10") _, out("xmm11") _,
                out("xmm12") _, out("xmm13") _, out("xmm14") _, out("xmm15") _,
                options(nomem, nostack, preserves_flags),
            )
        };
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    // The closure's value passes through unchanged: a sum computed inside
    // a scope has the bits of the same sum computed outside one.
    #[test]
    fn scope_passes_values_through_bit_for_bit() {
        let xs: Vec<f64> = (1..200).map(|k| (k as f64).sqrt().sin()).collect();
        let plain: f64 = xs.iter().map(|x| x * x).sum();
        let scoped = faer_call(|| xs.iter().map(|x| x * x).sum::<f64>());
        assert_eq!(plain.to_bits(), scoped.to_bits());
    }

    /// The processor's own record of a dirty upper state: bit 2 (AVX,
    /// upper halves of ymm0–15) of XINUSE, read by `xgetbv` with ecx = 1
    /// (Intel SDM vol. 1 §13.6), or None where the CPU cannot report it.
    #[cfg(target_arch = "x86_64")]
    fn upper_state_in_use() -> Option<bool> {
        use std::arch::x86_64::__cpuid_count;
        if !std::arch::is_x86_feature_detected!("avx") {
            return None;
        }
        // CPUID.(EAX=0DH, ECX=1):EAX bit 2: XGETBV with ECX = 1 supported
        // (leaf 0xD exists on every CPU with AVX, which needs XSAVE).
        if __cpuid_count(0xD, 1).eax & (1 << 2) == 0 {
            return None;
        }
        let (lo, _hi): (u32, u32);
        // SAFETY: xgetbv with ecx = 1 is supported (checked above); it
        // reads XINUSE into edx:eax and has no other effect.
        unsafe {
            std::arch::asm!("xgetbv", in("ecx") 1u32, out("eax") lo, out("edx") _hi,
                options(nomem, nostack, preserves_flags));
        }
        Some(lo & (1 << 2) != 0)
    }

    // Independent check of the clearing, by the hardware's own report
    // (XINUSE): a 256-bit instruction marks the upper state in use, and the
    // end of a scope returns it to its initial (clean) state.
    #[cfg(target_arch = "x86_64")]
    #[test]
    fn scope_end_leaves_the_upper_state_clean() {
        let Some(_) = upper_state_in_use() else {
            eprintln!("skipped: the CPU has no AVX or cannot report XINUSE");
            return;
        };
        // SAFETY: AVX is present (upper_state_in_use returned Some); ymm0
        // is declared clobbered.
        unsafe {
            std::arch::asm!("vpcmpeqd ymm0, ymm0, ymm0", out("ymm0") _,
                options(nomem, nostack, preserves_flags));
        }
        assert_eq!(
            upper_state_in_use(),
            Some(true),
            "a ymm write did not dirty the state"
        );
        faer_call(|| ());
        assert_eq!(
            upper_state_in_use(),
            Some(false),
            "the scope left the state dirty"
        );
        // SAFETY: as above.
        unsafe {
            std::arch::asm!("vpcmpeqd ymm1, ymm1, ymm1", out("ymm1") _,
                options(nomem, nostack, preserves_flags));
        }
        {
            let _scope = FaerScope::new();
        }
        assert_eq!(
            upper_state_in_use(),
            Some(false),
            "the guard left the state dirty"
        );
    }

    #[test]
    fn scope_clears_while_unwinding() {
        // Drop runs during unwinding; the panic still reaches the caller.
        let r = std::panic::catch_unwind(|| {
            faer_call(|| {
                #[cfg(target_arch = "x86_64")]
                if std::arch::is_x86_feature_detected!("avx") {
                    // SAFETY: AVX is present; ymm2 is declared clobbered.
                    unsafe {
                        std::arch::asm!("vpcmpeqd ymm2, ymm2, ymm2", out("ymm2") _,
                            options(nomem, nostack, preserves_flags));
                    }
                }
                panic!("inside")
            })
        });
        assert!(r.is_err());
        #[cfg(target_arch = "x86_64")]
        if let Some(dirty) = upper_state_in_use() {
            assert!(!dirty, "the scope left the state dirty after a panic");
        }
    }
}
