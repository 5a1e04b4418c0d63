//! Term plugin **`pasternak-foundation`**: a two-parameter elastic
//! foundation, k* w − g* w'' (Pasternak 1954), added to the equation of
//! motion from outside the core.
//!
//! A Winkler foundation (the built-in `elastic-foundation`) is a bed of
//! independent springs; Pasternak connects the springs' tops by a shear
//! layer, which resists the slope of the pipe like a uniform tension. In
//! the dimensionless equation of docs/model.md §13 the term reads
//!
//! ```text
//!     … + k* w − g* w'' = 0,   k* = kL⁴/EI ≥ 0,   g* = G_p L²/EI ≥ 0,
//! ```
//!
//! with k the spring modulus (N/m²) and G_p the shear layer's stiffness
//! (N). Galerkin on the beam eigenfunctions, integrating the shear term by
//! parts (the layer, like a tension, is a dead load):
//!
//! ```text
//!     K += k* I + g* D,   D_ij = ∫ X̃_i' X̃_j' dx  (symmetric),
//! ```
//!
//! so the system stays gyroscopic and the structured solver still applies.
//! For a pinned–pinned single-phase pipe with γ = 0 the first divergence is
//! Γ_cr² = min_n [n²π² + k*/(n²π²) + g*] (the closed form the plugin test
//! checks).
//!
//! ```toml
//! [[terms]]
//! model = "pasternak-foundation"
//! k_star = 100.0   # spring bed, >= 0
//! g_star = 2.0     # shear layer, >= 0
//! ```

use pipedyn::plugin::*;

/// The registered name.
pub const NAME: &str = "pasternak-foundation";

/// A Pasternak foundation k* w − g* w'' (dimensionless; docs/model.md §13
/// conventions), registered as `"pasternak-foundation"`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PasternakFoundation {
    k_star: f64,
    g_star: f64,
}

/// `value` if it is finite and ≥ 0, else the error naming `field`.
fn non_negative(field: &str, value: f64) -> Result<f64, TransformError> {
    if value.is_finite() && value >= 0.0 {
        Ok(value)
    } else {
        Err(TransformError::OutOfRange {
            field: field.to_string(),
            value,
            expected: "a finite number >= 0",
        })
    }
}

impl PasternakFoundation {
    /// From the spring modulus k* = kL⁴/EI and the shear stiffness
    /// g* = G_p L²/EI, both finite and ≥ 0.
    ///
    /// # Errors
    ///
    /// [`TransformError::OutOfRange`] naming `k_star` or `g_star`.
    pub fn new(k_star: f64, g_star: f64) -> Result<Self, TransformError> {
        Ok(Self {
            k_star: non_negative("k_star", k_star)?,
            g_star: non_negative("g_star", g_star)?,
        })
    }

    /// k*.
    pub fn k_star(&self) -> f64 {
        self.k_star
    }

    /// g*.
    pub fn g_star(&self) -> f64 {
        self.g_star
    }
}

impl Term for PasternakFoundation {
    fn name(&self) -> &'static str {
        NAME
    }

    fn describe(&self) -> String {
        format!("{NAME} (k* = {}, g* = {})", self.k_star, self.g_star)
    }

    fn blocks(&self, basis: &GittOperators) -> Result<Vec<Block>, TransformError> {
        let n = basis.order();
        Ok(vec![
            Block {
                target: Target::Stiffness,
                coefficient: Coefficient::Constant,
                factor: self.k_star,
                matrix: Mat::identity(n, n),
                symmetry: Symmetry::Symmetric,
            },
            Block {
                target: Target::Stiffness,
                coefficient: Coefficient::Constant,
                factor: self.g_star,
                matrix: basis.slope_product(),
                symmetry: Symmetry::Symmetric,
            },
        ])
    }
}

#[derive(Deserialize)]
#[serde(crate = "pipedyn::plugin::serde", deny_unknown_fields)]
struct PasternakParams {
    #[serde(default)]
    k_star: f64,
    #[serde(default)]
    g_star: f64,
}

fn build(params: &Params, _ctx: &TermContext) -> Result<Box<dyn Term>, TransformError> {
    let PasternakParams { k_star, g_star } = parse_term_params(NAME, params)?;
    Ok(Box::new(PasternakFoundation::new(k_star, g_star)?))
}

register_term! {
    name: NAME,
    summary: "Pasternak foundation k* w - g* w'' (spring bed plus shear layer)",
    params: &[
        ("k_star", "spring modulus k* = kL^4/EI, finite, >= 0 (default 0)"),
        ("g_star", "shear-layer stiffness g* = G_p L^2/EI, finite, >= 0 (default 0)"),
    ],
    build: build,
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bad_parameters_name_the_key() {
        let err = PasternakFoundation::new(-1.0, 0.0).unwrap_err();
        assert!(
            err.to_string().starts_with("k_star = -1.0 is out of range"),
            "{err}"
        );
        let err = PasternakFoundation::new(0.0, f64::INFINITY).unwrap_err();
        assert!(
            err.to_string().starts_with("g_star = inf is out of range"),
            "{err}"
        );
    }

    #[test]
    fn registered_by_name() {
        let entry = term_models()
            .into_iter()
            .find(|e| e.name == NAME)
            .expect("the plugin is registered");
        let keys: Vec<&str> = entry.params.iter().map(|p| p.0).collect();
        assert_eq!(keys, ["k_star", "g_star"]);
        let params = Params::new().with("g_star", 2.5);
        let term = (entry.build)(&params, &TermContext::default()).unwrap();
        assert_eq!(term.describe(), "pasternak-foundation (k* = 0, g* = 2.5)");
    }
}
