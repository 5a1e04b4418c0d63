//! # pipedyn-numeric: the numerical foundation of the pipedyn crates
//!
//! Small, dependency-free kernels that every other pipedyn crate builds on,
//! as `russell_lab` is for russell. Nothing here knows about beams, flow or
//! stability.
//!
//! ## Principal items
//!
//! - [`gauss_legendre`]`(n)`: the n-point Gauss–Legendre rule on [−1, 1]
//!   (Newton on the Legendre recurrence; Abramowitz & Stegun 25.4.29). Exact
//!   for polynomials of degree ≤ 2n − 1 up to rounding; nodes to ~1e-15 for
//!   n ≤ 200. *Limitation:* an O(n²) method, meant for the n ≤ a few hundred
//!   of composite rules, not for n in the thousands (use Golub–Welsch or
//!   Hale–Townsend there).
//! - [`CompositeRule`]: equal panels of a Gauss–Legendre rule on [0, 1];
//!   [`CompositeRule::for_wavenumber`] resolves products of beam modes up to
//!   a wavenumber μ to machine precision. *Limitation:* [0, 1] only, equal
//!   panels, no error estimate.
//! - [`brent`]: Brent's bracketing root finder (Brent 1973, *Algorithms for
//!   Minimization without Derivatives*, ch. 4) with typed failures
//!   [`RootError`]. *Limitation:* needs a sign change f(a)·f(b) ≤ 0; a double
//!   root without a sign change is not found; at most 200 iterations.
//! - [`display_number`]: a number for an error message (shortest round-trip
//!   form between 1e-4 and 1e7, scientific outside), and
//!   [`display_number_below`] with the caller's upper limit.
//! - [`faer_call`] / [`FaerScope`]: the only way this workspace calls faer's
//!   dense kernels; it clears the AVX upper vector state that faer's
//!   AVX-512 matmul kernels (private-gemm-x86) leave dirty, which otherwise
//!   slows all later scalar floating-point code 12–19× (see [`faer_scope`]
//!   and `docs/notes/avx-upper-state.md`). *Limitation:* it cannot see a
//!   faer call made outside it; the workspace keeps every faer call inside
//!   one, and `.ci/run` checks that the clearing instruction lives only here.
//! - [`cancel`]: the cancellation flag of a running computation, polled by
//!   the loops of the component crates (one thread-local read per poll).

pub mod cancel;
pub mod faer_scope;
pub mod format;
pub mod quadrature;
pub mod roots;

pub use faer_scope::{FaerScope, faer_call};
pub use format::{display_number, display_number_below};
pub use quadrature::{CompositeRule, gauss_legendre};
pub use roots::{RootError, brent};
