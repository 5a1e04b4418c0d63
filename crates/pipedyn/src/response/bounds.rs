//! Memory bounds of a response's field and frames (issue 24, class 3):
//! the cost checked before the work ([`check_memory`]) and the profiles
//! allocated fallibly ([`field_profile`]), so that a refused allocation is
//! an error (a Python `RuntimeError`) rather than an abort.

use super::report::{MAX_FRAMES, response_error};
use super::{FreeResponse, ResponseError};
use crate::error::AnalysisError;

/// Bytes held per value w(x_j, τ) of the field: the value (8 B) and its
/// share of the growing vectors; the command line writes the field's CSV
/// row by row, so its text is never held.
pub const FIELD_VALUE_BYTES: f64 = 16.0;

/// Bytes held per value of an animation's frames: the value, and its
/// share of the SVG text (a path coordinate pair in each frame, ≈ 20 B,
/// measured 14 B on 300 frames × 1000 points), with a margin.
pub const FRAME_VALUE_BYTES: f64 = 64.0;

/// Checks the memory of a response's field (`taus` × `points` values)
/// and animation frames (at most [`MAX_FRAMES`] × `points`) against
/// [`crate::memory::MEMORY_LIMIT_BYTES`], before the work; `names` are the
/// options of the times and the points as the caller spells them.
///
/// # Errors
///
/// [`AnalysisError::Input`]: `response: the field of 100000 τ × 100000
/// points needs about 160 GB, above the limit of 2 GiB; reduce …`.
pub fn check_memory(
    taus: usize,
    points: usize,
    field: bool,
    frames: bool,
    names: [&str; 2],
) -> Result<f64, AnalysisError> {
    let (mut need, mut shown) = (0.0, Vec::new());
    if field {
        need += taus as f64 * points as f64 * FIELD_VALUE_BYTES;
        shown.push(format!("the field of {taus} τ × {points} points"));
    }
    if frames {
        let n = taus.min(MAX_FRAMES);
        need += n as f64 * points as f64 * FRAME_VALUE_BYTES;
        shown.push(format!("{n} frames × {points} points"));
    }
    if shown.is_empty() {
        return Ok(0.0);
    }
    crate::memory::check(
        "response",
        &shown.join(" and "),
        need,
        &format!("{} values or {}", names[0], names[1]),
    )
}

/// w(x_j, τ) at each x_j of `xs` (in [0, 1]) at one τ, as
/// [`FreeResponse::profile`] computes it (the same sum, so the same bits),
/// in a buffer allocated fallibly: [`AnalysisError::Compute`] if the system
/// refuses it, or if the response overflows.
pub(super) fn field_profile(
    response: &FreeResponse,
    xs: &[f64],
    tau: f64,
) -> Result<Vec<f64>, AnalysisError> {
    let w = response.modal(tau);
    let modes = response.beam_modes();
    let mut out = crate::memory::try_filled("the field w(x, τ)", xs.len(), 0.0)?;
    for (o, &x) in out.iter_mut().zip(xs) {
        let v: f64 = (0..response.order())
            .map(|i| modes.value(i, x) * w[i])
            .sum();
        if !v.is_finite() {
            return Err(response_error(ResponseError::Overflow { tau }));
        }
        *o = v;
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::case::Case;

    #[test]
    fn field_profiles_equal_the_response_profile() {
        let case = Case::default_case();
        let r = super::super::free_response(&case, 4.0, 1.0).unwrap();
        let xs: Vec<f64> = (0..=20).map(|j| f64::from(j) / 20.0).collect();
        for tau in [0.0, 0.7, 3.0] {
            assert_eq!(
                field_profile(&r, &xs, tau).unwrap(),
                r.profile(&xs, tau).unwrap()
            );
        }
    }

    #[test]
    fn the_field_and_frames_are_bounded_by_the_limit() {
        // Issue 24, class 3: `response --field` allowed 1e5 τ × 1e5 points.
        let e = check_memory(100_000, 100_000, true, false, ["tau", "points"]).unwrap_err();
        assert!(e.is_input());
        assert!(e.message().contains("100000 τ × 100000 points"), "{e}");
        assert!(
            e.message()
                .contains("limit of 2 GiB; reduce tau values or points"),
            "{e}"
        );
        // At most 300 frames: 1e5 τ animate like 300.
        let frames = check_memory(100_000, 1000, false, true, ["tau", "points"]).unwrap();
        assert_eq!(frames, 300.0 * 1000.0 * FRAME_VALUE_BYTES);
        assert_eq!(check_memory(10, 10, false, false, ["t", "p"]).unwrap(), 0.0);
    }
}
