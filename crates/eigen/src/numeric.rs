//! Small numerical kernels shared by the pipedyn crates: Gauss–Legendre
//! quadrature and Brent's bracketing root finder.
//!
//! Both are classical algorithms (Golub & Welsch / Newton for the nodes;
//! Brent 1973, *Algorithms for Minimization without Derivatives*, ch. 4).

/// Clears the upper halves of the vector registers (`vzeroupper`) where the
/// CPU has AVX; a no-op elsewhere.
///
/// Call it after faer's dense kernels. faer's hand-written AVX-512 matmul
/// kernels (crate private-gemm-x86) return without `vzeroupper`, and the
/// dirty upper state they leave makes all later SSE-encoded scalar code run
/// many times slower until something clears it; a context switch does not.
/// Measured (docs/benchmarks.md): the eigenvalue scan at N_W = 10 took
/// 1.19 ms after a matmul against 82 µs clean.
#[inline]
pub fn clear_upper_vector_state() {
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

/// A number for an error message: plain for ordinary magnitudes,
/// scientific beyond them (so 1e300 does not print 300 digits).
pub fn display_number(v: f64) -> String {
    let a = v.abs();
    if a == 0.0 || !a.is_finite() || (1e-4..1e7).contains(&a) {
        format!("{v}")
    } else {
        format!("{v:e}")
    }
}

/// Gauss–Legendre nodes and weights on [−1, 1], `n` points, ascending nodes.
///
/// Newton iteration on the three-term recurrence of P_n, started from the
/// Tricomi asymptotic guess. Exact for polynomials of degree ≤ 2n − 1 up to
/// rounding (nodes to ~1e-15 for n ≤ 200).
pub fn gauss_legendre(n: usize) -> (Vec<f64>, Vec<f64>) {
    let mut nodes = vec![0.0; n];
    let mut weights = vec![0.0; n];
    let m = n.div_ceil(2);
    for i in 0..m {
        // i-th largest root.
        let mut x = (std::f64::consts::PI * (i as f64 + 0.75) / (n as f64 + 0.5)).cos();
        let mut dp = 1.0;
        for _ in 0..100 {
            let (p, d) = legendre_with_derivative(n, x);
            dp = d;
            let dx = p / d;
            x -= dx;
            if dx.abs() <= 1e-16 * x.abs().max(1.0) {
                break;
            }
        }
        let (_, d) = legendre_with_derivative(n, x);
        if d.is_finite() {
            dp = d;
        }
        let w = 2.0 / ((1.0 - x * x) * dp * dp);
        nodes[n - 1 - i] = x;
        nodes[i] = -x;
        weights[i] = w;
        weights[n - 1 - i] = w;
    }
    if n % 2 == 1 {
        nodes[n / 2] = 0.0;
    }
    (nodes, weights)
}

fn legendre_with_derivative(n: usize, x: f64) -> (f64, f64) {
    let (mut p0, mut p1) = (1.0, x);
    if n == 0 {
        return (1.0, 0.0);
    }
    for k in 2..=n {
        let k = k as f64;
        let p2 = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k;
        p0 = p1;
        p1 = p2;
    }
    let n = n as f64;
    (p1, n * (x * p1 - p0) / (x * x - 1.0))
}

/// A composite Gauss–Legendre rule on [0, 1]: `panels` equal panels with
/// `order` nodes each. Nodes ascend.
#[derive(Clone, Debug, PartialEq)]
pub struct CompositeRule {
    /// Abscissae in (0, 1).
    pub nodes: Vec<f64>,
    /// Weights; they sum to 1.
    pub weights: Vec<f64>,
}

impl CompositeRule {
    /// Builds the rule. `panels` and `order` are clamped to at least 1.
    pub fn new(panels: usize, order: usize) -> Self {
        let (panels, order) = (panels.max(1), order.max(1));
        // The 20-node rule serves every default assembly: compute it once.
        static GL20: std::sync::OnceLock<(Vec<f64>, Vec<f64>)> = std::sync::OnceLock::new();
        let owned;
        let (xi, wi) = if order == 20 {
            let (x, w) = GL20.get_or_init(|| gauss_legendre(20));
            (x.as_slice(), w.as_slice())
        } else {
            owned = gauss_legendre(order);
            (owned.0.as_slice(), owned.1.as_slice())
        };
        let h = 1.0 / panels as f64;
        let mut nodes = Vec::with_capacity(panels * order);
        let mut weights = Vec::with_capacity(panels * order);
        for p in 0..panels {
            let a = p as f64 * h;
            for (x, w) in xi.iter().zip(wi) {
                nodes.push(a + 0.5 * h * (x + 1.0));
                weights.push(0.5 * h * w);
            }
        }
        Self { nodes, weights }
    }

    /// A rule that integrates products of two modes up to wavenumber `mu_max`
    /// (and their exponential boundary layers) to machine precision: one
    /// 20-node panel per half-wave of `mu_max`, at least four panels.
    pub fn for_wavenumber(mu_max: f64) -> Self {
        let panels = if mu_max.is_finite() && mu_max > 0.0 {
            ((mu_max / std::f64::consts::PI).ceil() as usize + 1).max(4)
        } else {
            4
        };
        Self::new(panels, 20)
    }

    /// ∫₀¹ f(x) dx.
    pub fn integrate(&self, mut f: impl FnMut(f64) -> f64) -> f64 {
        self.nodes
            .iter()
            .zip(&self.weights)
            .map(|(&x, &w)| w * f(x))
            .sum()
    }

    /// Number of nodes.
    pub fn len(&self) -> usize {
        self.nodes.len()
    }

    /// True if the rule has no nodes (never, for rules built by `new`).
    pub fn is_empty(&self) -> bool {
        self.nodes.is_empty()
    }
}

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
    fn gauss_legendre_is_exact_for_polynomials() {
        for n in [1, 2, 5, 20, 64] {
            let (x, w) = gauss_legendre(n);
            for deg in 0..(2 * n) {
                let q: f64 = x.iter().zip(&w).map(|(x, w)| w * x.powi(deg as i32)).sum();
                let exact = if deg % 2 == 1 {
                    0.0
                } else {
                    2.0 / (deg as f64 + 1.0)
                };
                assert!((q - exact).abs() < 1e-13, "n={n} deg={deg}: {q} vs {exact}");
            }
        }
    }

    #[test]
    fn composite_rule_integrates_oscillations() {
        let mu = 190.0;
        let rule = CompositeRule::for_wavenumber(mu);
        // ∫ sin²(μx) dx = 1/2 − sin(2μ)/(4μ)
        let q = rule.integrate(|x| (mu * x).sin().powi(2));
        let exact = 0.5 - (2.0 * mu).sin() / (4.0 * mu);
        assert!((q - exact).abs() < 1e-14);
        // ∫ e^{−2μx} dx = (1 − e^{−2μ}) / (2μ)
        let q = rule.integrate(|x| (-2.0 * mu * x).exp());
        assert!((q - 1.0 / (2.0 * mu)).abs() < 1e-15);
    }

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
