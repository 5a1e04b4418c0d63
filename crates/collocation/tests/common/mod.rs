//! Shared helpers of the collocation tests: test-only point terms built
//! through the public `Term` API, and the lowest roots by the stability
//! analyzer (the path every command uses).

#![allow(dead_code)]

use pipedyn_collocation::CollocationModel;
use pipedyn_stability::{ComplexFrequency, StabilityAnalyzer};
use pipedyn_transform::{
    Block, Coefficient, GittOperators, PointConstraint, PointPart, StrongForm, Target, Term,
    TransformError,
};

/// A concentrated part `factor × δ(x − x0) × w` on one operator: a point
/// spring (Stiffness) or a point mass (Mass). Collocation only: no blocks.
#[derive(Debug)]
pub struct Point {
    pub name: &'static str,
    pub x0: f64,
    pub target: Target,
    pub factor: f64,
}

impl Term for Point {
    fn name(&self) -> &'static str {
        self.name
    }
    fn blocks(&self, _: &GittOperators) -> Result<Vec<Block>, TransformError> {
        Ok(Vec::new())
    }
    fn strong_form(&self) -> Option<StrongForm> {
        Some(StrongForm {
            points: vec![PointPart {
                x0: self.x0,
                target: self.target,
                coefficient: Coefficient::Constant,
                factor: self.factor,
                derivative: 0,
            }],
            ..StrongForm::default()
        })
    }
}

/// A point spring k δ(x − x0) w.
pub fn spring(x0: f64, k: f64) -> Point {
    Point {
        name: "test-point-spring",
        x0,
        target: Target::Stiffness,
        factor: k,
    }
}

/// A point mass χ δ(x − x0) ẅ.
pub fn mass(x0: f64, chi: f64) -> Point {
    Point {
        name: "test-point-mass",
        x0,
        target: Target::Mass,
        factor: chi,
    }
}

/// A rigid point support w(x0) = 0.
#[derive(Debug)]
pub struct Support(pub f64);

impl Term for Support {
    fn name(&self) -> &'static str {
        "test-point-support"
    }
    fn blocks(&self, _: &GittOperators) -> Result<Vec<Block>, TransformError> {
        Ok(Vec::new())
    }
    fn strong_form(&self) -> Option<StrongForm> {
        Some(StrongForm::default())
    }
    fn constraints(&self) -> Vec<PointConstraint> {
        vec![PointConstraint { x0: self.0 }]
    }
}

/// The lowest `k` roots with Re ω ≥ 0 by |ω|, at Γ_l.
pub fn lowest(
    model: &dyn pipedyn_transform::SystemFamily,
    gamma_l: f64,
    k: usize,
) -> Vec<ComplexFrequency> {
    let mut an = StabilityAnalyzer::new(model);
    let mut v: Vec<ComplexFrequency> = an
        .frequencies(gamma_l)
        .unwrap()
        .iter()
        .copied()
        .filter(|w| w.re >= 0.0)
        .collect();
    v.sort_by(|a, b| a.abs().total_cmp(&b.abs()));
    v.truncate(k);
    v
}

/// |a − b| / |b|.
pub fn rel(a: ComplexFrequency, b: ComplexFrequency) -> f64 {
    (a.re - b.re).hypot(a.im - b.im) / b.abs()
}

/// Roots of `f` on [a, b] by a scan of `steps` and Brent's method.
pub fn roots(f: impl Fn(f64) -> f64, a: f64, b: f64, steps: usize) -> Vec<f64> {
    let mut out = Vec::new();
    let h = (b - a) / steps as f64;
    let mut x0 = a;
    let mut f0 = f(x0);
    for i in 1..=steps {
        let x1 = a + h * i as f64;
        let f1 = f(x1);
        if f0 * f1 < 0.0 {
            out.push(pipedyn_numeric::brent(&f, x0, x1, f0, f1, 1e-15).unwrap());
        }
        (x0, f0) = (x1, f1);
    }
    out
}

/// Unused-import guard for a model type in some test files.
pub fn points(m: &CollocationModel) -> usize {
    m.points()
}
