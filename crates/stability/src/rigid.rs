//! Neutral rigid-body modes: roots at ω = 0 for every Γ_l, which are
//! neither divergence nor the start of one (docs/model.md §12, "Neutral
//! rigid-body modes").
//!
//! Ends that leave the pipe free to translate (guided or free at both
//! ends) give a coordinate direction z with K(Γ_l) z = 0 at every Γ_l:
//! bending, the flow's centrifugal term and gravity's tension all act on
//! w' and w'', which vanish for a translation, and the Coriolis term acts
//! on w', so C z = 0 as well. The QEP then has the root ω = 0 with
//! multiplicity two whatever Γ_l (w̄ = z (a + bτ), a drift, not an
//! exponential growth), det K ≡ 0, and a solver splits the double root by
//! about √ε · s into a pair whose sign of Im ω is rounding. Left in, it
//! makes "the first divergence" 0 (det K(0) = 0) or a random sign change
//! of det K, and a growth rate that no tolerance decides.
//!
//! [`RigidDeflated`] removes that subspace exactly: with Z the common null
//! space of K(Γ_l) (orthonormal, measured on K at sample points of the
//! range) and R an orthonormal basis of its complement, if Z is invariant
//! under M and C (Rᵀ M Z = 0, Rᵀ C Z = 0, checked at the same points), the
//! matrix polynomial in the coordinates [Z R] is block upper triangular,
//! det(λ²M + λC + K) = det(λ² ZᵀMZ + λ ZᵀCZ) · det(Rᵀ(λ²M + λC + K)R), and
//! the second factor holds every root that can change with Γ_l. Analyses
//! that decide stability (first divergence, first instability) run on
//! (RᵀMR, RᵀCR, RᵀKR). The first factor's other roots, λ = −ZᵀCZ/ZᵀMZ
//! (a viscous drag on the translation, decaying), are checked not to grow.

use faer::Mat;
use pipedyn_numeric::faer_call;
use pipedyn_transform::{Structure, SystemFamily, TruncatedSystem};

/// A singular value of the stacked K(Γ_l) samples below this fraction of
/// the largest is a common null direction: rounding of max |K| (a
/// translation's K(0) column measured at 1e-26 of it, the stacked samples
/// at 1.4e-14 for collocation at 96 points and 0 for GITT, guided–free).
/// A stiffness this small relative to max |K| is not resolved from zero by
/// the discretization.
pub const RIGID_RTOL: f64 = 1e-13;

/// |Rᵀ A Z| ≤ this times max |A| (A = M or C at a sample) makes the rigid
/// subspace invariant. GITT's translation is a basis function, coupled to
/// the rest by rounding (below 1e-24 of max |C|); collocation's modal C
/// couples it by up to 1.2e-10 of max |C| at 48 points (measured for
/// guided–free, 24 … 96 points).
pub const INVARIANCE_RTOL: f64 = 1e-7;

/// Γ_l fractions of the range at which K, C and M are sampled: a null
/// direction common to all of them is taken as rigid for the whole range.
const SAMPLES: [f64; 4] = [0.0, 0.29, 0.61, 1.0];

/// A [`SystemFamily`] with its neutral rigid-body subspace removed.
#[derive(Debug)]
pub struct RigidDeflated<'a> {
    inner: &'a dyn SystemFamily,
    /// n × (n − z), orthonormal columns spanning the complement of Z.
    complement: Mat<f64>,
    rigid: usize,
}

impl<'a> RigidDeflated<'a> {
    /// The deflated family of `model` on [0, `gamma_max`], or `None` if it
    /// has no neutral rigid-body subspace (the common case) or one that is
    /// not invariant under M and C, or whose own roots grow (then nothing
    /// is removed and the analysis sees every root).
    pub fn of(model: &'a dyn SystemFamily, gamma_max: f64) -> Option<Self> {
        let n = model.order();
        if n < 2 || !gamma_max.is_finite() {
            return None;
        }
        // K(0) first: most systems have no null direction there, and one
        // n × n SVD decides it.
        let mut k0 = Mat::zeros(n, n);
        model.stiffness_into(0.0, &mut k0);
        if !k0.is_all_finite() || rigid_count(&k0)? == 0 {
            return None;
        }
        let mut systems = Vec::with_capacity(SAMPLES.len());
        for f in SAMPLES {
            let mut sys = TruncatedSystem::zeros(n);
            model.system_into(f * gamma_max.max(0.0), &mut sys);
            if !(sys.stiffness.is_all_finite()
                && sys.damping.is_all_finite()
                && sys.mass.is_all_finite())
            {
                return None;
            }
            systems.push(sys);
        }
        let stacked = Mat::from_fn(n * systems.len(), n, |i, j| {
            systems[i / n].stiffness[(i % n, j)]
        });
        let svd = faer_call(|| stacked.thin_svd()).ok()?;
        let s = svd.S().column_vector();
        let largest = (0..n).map(|i| s[i]).fold(0.0_f64, f64::max);
        if largest.is_nan() || largest <= 0.0 {
            return None;
        }
        let rigid = (0..n).filter(|&i| s[i] <= RIGID_RTOL * largest).count();
        if rigid == 0 || rigid == n {
            return None;
        }
        // faer orders singular values decreasingly: the last `rigid`
        // columns of V span the null space, the others its complement.
        let v = svd.V();
        let complement = Mat::from_fn(n, n - rigid, |i, j| v[(i, j)]);
        let z = Mat::from_fn(n, rigid, |i, j| v[(i, n - rigid + j)]);
        for sys in &systems {
            if !invariant(&complement, &z, &sys.mass) || !invariant(&complement, &z, &sys.damping) {
                return None;
            }
            // The rigid block's other roots λ = −ZᵀCZ/ZᵀMZ must not grow:
            // ZᵀCZ positive semidefinite (λ = iω, Im ω = ZᵀCZ/ZᵀMZ ≥ 0).
            let zcz = z.transpose() * &sys.damping * &z;
            let tol = 1e-12 * max_abs(&sys.damping).max(1.0);
            let sym = Mat::from_fn(rigid, rigid, |i, j| 0.5 * (zcz[(i, j)] + zcz[(j, i)]));
            if !(0..rigid).all(|i| sym[(i, i)] >= -tol) {
                return None;
            }
        }
        Some(Self {
            inner: model,
            complement,
            rigid,
        })
    }

    /// The number of neutral rigid-body coordinates removed.
    pub fn rigid(&self) -> usize {
        self.rigid
    }
}

/// The number of singular values of `k` below [`RIGID_RTOL`] of its
/// largest (`None` if the SVD fails or `k` is zero).
fn rigid_count(k: &Mat<f64>) -> Option<usize> {
    let svd = faer_call(|| k.thin_svd()).ok()?;
    let s = svd.S().column_vector();
    let n = k.ncols().min(k.nrows());
    let largest = (0..n).map(|i| s[i]).fold(0.0_f64, f64::max);
    if largest.is_nan() || largest <= 0.0 {
        return None;
    }
    Some((0..n).filter(|&i| s[i] <= RIGID_RTOL * largest).count())
}

/// Whether |Rᵀ A Z| is rounding relative to max |A| (Z invariant under A).
fn invariant(r: &Mat<f64>, z: &Mat<f64>, a: &Mat<f64>) -> bool {
    let rz = r.transpose() * a * z;
    let scale = max_abs(a).max(1.0);
    max_abs(&rz) <= INVARIANCE_RTOL * scale
}

fn max_abs(a: &Mat<f64>) -> f64 {
    let mut m = 0.0_f64;
    for j in 0..a.ncols() {
        for i in 0..a.nrows() {
            m = m.max(a[(i, j)].abs());
        }
    }
    m
}

/// Rᵀ A R.
fn project(r: &Mat<f64>, a: &Mat<f64>) -> Mat<f64> {
    r.transpose() * a * r
}

impl SystemFamily for RigidDeflated<'_> {
    fn order(&self) -> usize {
        self.complement.ncols()
    }

    fn system_into(&self, gamma_l: f64, out: &mut TruncatedSystem) {
        let mut full = TruncatedSystem::zeros(self.inner.order());
        self.inner.system_into(gamma_l, &mut full);
        let r = &self.complement;
        out.mass = project(r, &full.mass);
        out.damping = project(r, &full.damping);
        out.stiffness = project(r, &full.stiffness);
        // Nothing guaranteed: the analysis checks the projected matrices.
        out.structure = Structure::UNKNOWN;
    }

    fn frequency_limit(&self) -> f64 {
        self.inner.frequency_limit()
    }

    fn rounding_rtol(&self) -> f64 {
        self.inner.rounding_rtol()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{critical_gamma, first_instability};

    /// M = I; K(Γ) = [[0, Γ, 1], [0, 1 − Γ², 0], [0, 0, 4]] (first column
    /// zero: a translation); C = diag(d, 0, 0) + Γ (e₂e₃ᵀ − e₃e₂ᵀ).
    #[derive(Debug)]
    struct Toy {
        drag: f64,
    }

    impl SystemFamily for Toy {
        fn order(&self) -> usize {
            3
        }
        fn system_into(&self, g: f64, out: &mut TruncatedSystem) {
            *out = TruncatedSystem::zeros(3);
            out.stiffness[(0, 1)] = g;
            out.stiffness[(0, 2)] = 1.0;
            out.stiffness[(1, 1)] = 1.0 - g * g;
            out.stiffness[(2, 2)] = 4.0;
            out.damping[(0, 0)] = self.drag;
            out.damping[(1, 2)] = g;
            out.damping[(2, 1)] = -g;
        }
    }

    #[test]
    fn a_translation_is_deflated_and_the_divergence_is_the_closed_form() {
        // Issue 24 (rigid-body end pairs). Closed form: the deflated K is
        // diag(1 − Γ², 4), singular first at Γ_l = 1; the undeflated det K
        // is 0 at every Γ_l.
        let toy = Toy { drag: 0.0 };
        let d = RigidDeflated::of(&toy, 3.0).expect("a rigid direction");
        assert_eq!((d.rigid(), d.order()), (1, 2));
        let cr = critical_gamma(&toy, 3.0).unwrap().unwrap();
        assert!((cr - 1.0).abs() < 1e-10, "{cr}");
        let first = first_instability(&toy, 3.0).unwrap().unwrap();
        assert!((first.gamma_l - 1.0).abs() < 1e-6, "{first:?}");
    }

    #[test]
    fn a_drag_on_the_translation_keeps_it_neutral_but_an_anti_drag_does_not() {
        // ZᵀCZ = d: λ = −d decays for d > 0 (deflated); d < 0 grows, and
        // nothing is removed, so the growth stays visible.
        assert!(RigidDeflated::of(&Toy { drag: 0.5 }, 3.0).is_some());
        assert!(RigidDeflated::of(&Toy { drag: -0.5 }, 3.0).is_none());
    }
}
