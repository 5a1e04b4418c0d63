//! An end stated as two numeric relation rows in the case file
//! (docs/model.md §3 Boundary conditions).

use super::{BoundaryCondition, BoundaryModelEntry, parse_params};
use crate::error::EigenError;
use serde::Deserialize;

/// Relative size below which the second row counts as a multiple of the
/// first: sin of the angle between the rows.
const RANK_TOL: f64 = 1e-10;

/// Tolerance of the end-energy check, relative to the unit-norm rows.
const ENERGY_TOL: f64 = 1e-12;

/// Any linear homogeneous end condition with constant coefficients:
/// rows `[c0, c1, c2, c3]` and `[d0, d1, d2, d3]` meaning
/// c0 X + c1 X_s + c2 X_ss + c3 X_sss = 0 (and likewise for d) in the
/// outward coordinate s of the end (dimensionless).
///
/// Validated on construction: finite entries, two independent rows
/// (sin of their angle > 1e-10), and a non-negative end energy: on every X
/// the rows allow, X_sss X − X_ss X_s ≥ 0 (the end term of
/// μ⁴∫X² = ∫X''² + Σ_ends (X_sss X − X_ss X_s)), so that no eigenvalue
/// μ⁴ is negative. Rows that are not self-adjoint pass construction but
/// are refused by [`solve`](crate::solve), whose modes would not be
/// orthogonal.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Linear {
    rows: [[f64; 4]; 2],
}

fn invalid(message: String) -> EigenError {
    EigenError::InvalidParameters {
        model: "linear".into(),
        key: None,
        message,
    }
}

fn dot(a: &[f64; 4], b: &[f64; 4]) -> f64 {
    (0..4).map(|k| a[k] * b[k]).sum()
}

/// `v` scaled to unit 2-norm (after scaling by its max entry, so huge and
/// tiny entries neither overflow nor underflow).
fn unit(v: [f64; 4]) -> Option<[f64; 4]> {
    let m = v.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
    if !(m > 0.0 && m.is_finite()) {
        return None;
    }
    let w = v.map(|x| x / m);
    let n = dot(&w, &w).sqrt();
    Some(w.map(|x| x / n))
}

impl Linear {
    /// Validates and stores the two rows (outward coordinate).
    pub fn new(rows: [[f64; 4]; 2]) -> Result<Self, EigenError> {
        if rows.iter().flatten().any(|v| !v.is_finite()) {
            return Err(invalid("`rows` must hold finite numbers".into()));
        }
        let (Some(a), Some(b)) = (unit(rows[0]), unit(rows[1])) else {
            return Err(invalid(
                "`rows`: each row needs a nonzero entry (two independent relations)".into(),
            ));
        };
        // Second row minus its projection on the first: its length is the
        // sine of the angle between them.
        let p = dot(&a, &b);
        let b_perp = std::array::from_fn::<f64, 4, _>(|k| b[k] - p * a[k]);
        if dot(&b_perp, &b_perp).sqrt() <= RANK_TOL {
            return Err(invalid(
                "`rows` must be two independent relations (rank 2); the second is a multiple of the first".into(),
            ));
        }
        let b = unit(b_perp).ok_or_else(|| invalid("`rows` must have rank 2".into()))?;
        // An orthonormal basis l1, l2 of the allowed (X, X_s, X_ss, X_sss):
        // project the unit vectors off span{a, b} and keep the two largest.
        let mut residuals: Vec<[f64; 4]> = (0..4)
            .map(|k| {
                let mut e = [0.0; 4];
                e[k] = 1.0;
                let (pa, pb) = (dot(&e, &a), dot(&e, &b));
                std::array::from_fn(|j| e[j] - pa * a[j] - pb * b[j])
            })
            .collect();
        residuals.sort_by(|u, v| dot(v, v).total_cmp(&dot(u, u)));
        let l1 = unit(residuals[0]).ok_or_else(|| invalid("`rows` must have rank 2".into()))?;
        let q = dot(&l1, &residuals[1]);
        let l2 = unit(std::array::from_fn(|j| residuals[1][j] - q * l1[j]))
            .ok_or_else(|| invalid("`rows` must have rank 2".into()))?;
        // Energy form e(u) = u3 u0 − u2 u1 on span{l1, l2}.
        let form = |u: &[f64; 4], v: &[f64; 4]| {
            0.5 * (u[3] * v[0] + u[0] * v[3]) - 0.5 * (u[2] * v[1] + u[1] * v[2])
        };
        let (e11, e12, e22) = (form(&l1, &l1), form(&l1, &l2), form(&l2, &l2));
        let min_eig = 0.5 * (e11 + e22) - (0.25 * (e11 - e22).powi(2) + e12 * e12).sqrt();
        if min_eig < -ENERGY_TOL {
            return Err(invalid(format!(
                "`rows` allow a negative end energy X_sss X - X_ss X_s (down to {min_eig:.3e} \
                 on unit vectors): a negative spring, which would give eigenvalues mu^4 < 0 \
                 that the solver does not find"
            )));
        }
        Ok(Self { rows })
    }

    /// The two rows as given.
    pub fn rows(&self) -> [[f64; 4]; 2] {
        self.rows
    }
}

impl BoundaryCondition for Linear {
    fn name(&self) -> &'static str {
        "linear"
    }
    fn relations(&self, _mu: f64) -> [[f64; 4]; 2] {
        self.rows
    }
    fn describe(&self) -> String {
        format!("linear (rows = {:?})", self.rows)
    }
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct LinearParams {
    rows: [[f64; 4]; 2],
}

inventory::submit! {
    BoundaryModelEntry {
        name: "linear",
        summary: "any constant end condition: rows = [[c0, c1, c2, c3], [d0, d1, d2, d3]], c0 X + c1 X_s + c2 X_ss + c3 X_sss = 0 in the outward coordinate s",
        params: &[
            ("rows", "two rows of four finite numbers (coefficients of X, X_s, X_ss, X_sss, outward s), independent, with non-negative end energy X_sss X - X_ss X_s"),
        ],
        alternatives: &[],
        build: |params, _| {
            // serde's shape errors ("invalid length 1") do not say what
            // shape is wanted.
            let p: LinearParams = parse_params("linear", params).map_err(|e| match e {
                EigenError::InvalidParameters { model, key: Some(key), message }
                    if key == "rows" && !message.starts_with("missing field") =>
                {
                    EigenError::InvalidParameters {
                        model,
                        key: Some(key),
                        message: format!("must be two rows of four numbers: {message}"),
                    }
                }
                other => other,
            })?;
            Ok(Box::new(Linear::new(p.rows)?))
        },
    }
}
