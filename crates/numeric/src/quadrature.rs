//! Gauss–Legendre quadrature: the n-point rule on [−1, 1] and composite
//! rules on [0, 1].
//!
//! Nodes by Newton's iteration on the three-term recurrence of P_n, started
//! from the asymptotic guess cos(π(i + ¾)/(n + ½)); weights
//! w_i = 2 / ((1 − x_i²) P_n'(x_i)²) (Abramowitz & Stegun 25.4.29).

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
}
