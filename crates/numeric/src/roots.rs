//! Brent's bracketing root finder (Brent 1973, *Algorithms for
//! Minimization without Derivatives*, ch. 4).

/// Why [`brent`] could not return a root.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum RootError {
    /// f(a) and f(b) have the same strict sign.
    NotBracketed,
    /// f returned NaN somewhere in the bracket.
    NotFinite,
    /// The iteration budget ran out before the tolerance was met.
    NoConvergence,
}

/// Brent's method: a root of `f` in [a, b], where f(a)·f(b) ≤ 0, located to
/// `xtol` (absolute) plus 4ε|x|. `fa` and `fb` are f at the ends, passed in
/// because callers usually have them from bracketing.
pub fn brent(
    mut f: impl FnMut(f64) -> f64,
    a: f64,
    b: f64,
    fa: f64,
    fb: f64,
    xtol: f64,
) -> Result<f64, RootError> {
    if fa.is_nan() || fb.is_nan() {
        return Err(RootError::NotFinite);
    }
    if fa == 0.0 {
        return Ok(a);
    }
    if fb == 0.0 {
        return Ok(b);
    }
    if fa.signum() == fb.signum() {
        return Err(RootError::NotBracketed);
    }
    let (mut a, mut b, mut fa, mut fb) = (a, b, fa, fb);
    let (mut c, mut fc) = (a, fa);
    let mut d = b - a;
    let mut e = d;
    for _ in 0..200 {
        if fb.signum() == fc.signum() {
            c = a;
            fc = fa;
            d = b - a;
            e = d;
        }
        if fc.abs() < fb.abs() {
            a = b;
            b = c;
            c = a;
            fa = fb;
            fb = fc;
            fc = fa;
        }
        let tol = 2.0 * f64::EPSILON * b.abs() + 0.5 * xtol;
        let m = 0.5 * (c - b);
        if m.abs() <= tol || fb == 0.0 {
            return Ok(b);
        }
        if e.abs() >= tol && fa.abs() > fb.abs() {
            let s = fb / fa;
            let (mut p, mut q);
            if a == c {
                p = 2.0 * m * s;
                q = 1.0 - s;
            } else {
                let qa = fa / fc;
                let r = fb / fc;
                p = s * (2.0 * m * qa * (qa - r) - (b - a) * (r - 1.0));
                q = (qa - 1.0) * (r - 1.0) * (s - 1.0);
            }
            if p > 0.0 {
                q = -q;
            } else {
                p = -p;
            }
            if 2.0 * p < (3.0 * m * q - (tol * q).abs()).min((e * q).abs()) {
                e = d;
                d = p / q;
            } else {
                d = m;
                e = m;
            }
        } else {
            d = m;
            e = m;
        }
        a = b;
        fa = fb;
        b += if d.abs() > tol { d } else { tol.copysign(m) };
        fb = f(b);
        if fb.is_nan() {
            return Err(RootError::NotFinite);
        }
    }
    Err(RootError::NoConvergence)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn brent_finds_roots_to_tolerance() {
        let f = |x: f64| x.cos() - x;
        let r = brent(f, 0.0, 1.0, f(0.0), f(1.0), 1e-14).unwrap();
        assert!((r - 0.739_085_133_215_160_6).abs() < 1e-13);
        let g = |x: f64| (x - 2.0).powi(3);
        let r = brent(g, 0.0, 3.0, g(0.0), g(3.0), 1e-12).unwrap();
        assert!((r - 2.0).abs() < 1e-6);
        assert_eq!(
            brent(f, 0.0, 0.5, f(0.0), f(0.5), 1e-12),
            Err(RootError::NotBracketed)
        );
        assert_eq!(
            brent(f, 0.0, 1.0, f64::NAN, 1.0, 1e-12),
            Err(RootError::NotFinite)
        );
    }
}
