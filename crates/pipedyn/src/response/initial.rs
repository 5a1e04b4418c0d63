//! Initial shapes w(x, 0) and ∂w/∂τ(x, 0) and their projection on the
//! beam modes (docs/model.md §time response).
//!
//! A shape f(x) on [0, 1] enters the truncated system through its modal
//! coordinates c_i = ∫₀¹ X̃_i f dx. A shape the truncated basis cannot
//! represent (a sine whose ends do not satisfy a spring end condition, a
//! measured profile) loses the part outside the span of X̃_1..X̃_N; that loss
//! is reported as the relative L² projection error
//! ‖f − Σ c_i X̃_i‖ / ‖f‖, never silently dropped.

use std::f64::consts::PI;

use crate::eigen::BeamModes;
use crate::transform::GittOperators;
use pipedyn_numeric::{CompositeRule, gauss_legendre};

use super::ResponseError;

/// Piecewise-linear samples (x_j, f_j) of a shape on [0, 1].
#[derive(Clone, Debug, PartialEq)]
pub struct Samples {
    x: Vec<f64>,
    value: Vec<f64>,
}

impl Samples {
    /// Validates the samples: at least two, every number finite, x strictly
    /// increasing from exactly 0 to exactly 1 (x = position/L).
    ///
    /// # Errors
    ///
    /// [`ResponseError::OutOfRange`] naming `x` or `value`.
    pub fn new(x: Vec<f64>, value: Vec<f64>) -> Result<Self, ResponseError> {
        let bad_x = |v: f64, expected| ResponseError::OutOfRange {
            field: "x",
            value: v,
            expected,
        };
        if x.len() < 2 || x.len() != value.len() {
            return Err(bad_x(
                x.len() as f64,
                "at least two (x, value) samples, one value per x",
            ));
        }
        if let Some(v) = value.iter().find(|v| !v.is_finite()) {
            return Err(ResponseError::OutOfRange {
                field: "value",
                value: *v,
                expected: "a finite number",
            });
        }
        if let Some(v) = x.iter().find(|v| !v.is_finite()) {
            return Err(bad_x(*v, "a finite number in [0, 1] (x/L)"));
        }
        if x[0] != 0.0 {
            return Err(bad_x(
                x[0],
                "0 for the first sample (the samples must cover [0, 1])",
            ));
        }
        if x[x.len() - 1] != 1.0 {
            return Err(bad_x(
                x[x.len() - 1],
                "1 for the last sample (the samples must cover [0, 1])",
            ));
        }
        if let Some(w) = x.windows(2).find(|w| w[1] <= w[0]) {
            return Err(bad_x(w[1], "strictly increasing along the samples"));
        }
        Ok(Self { x, value })
    }

    /// The abscissae x_j.
    pub fn x(&self) -> &[f64] {
        &self.x
    }

    /// The values f_j.
    pub fn values(&self) -> &[f64] {
        &self.value
    }

    /// The piecewise-linear interpolant at x ∈ [0, 1].
    pub fn eval(&self, x: f64) -> f64 {
        let j = self
            .x
            .partition_point(|&v| v <= x)
            .clamp(1, self.x.len() - 1);
        let (x0, x1) = (self.x[j - 1], self.x[j]);
        let t = (x - x0) / (x1 - x0);
        self.value[j - 1] + t * (self.value[j] - self.value[j - 1])
    }
}

/// An initial displacement or velocity profile f(x), x = position/L.
#[derive(Clone, Debug, PartialEq)]
pub enum InitialShape {
    /// f = 0.
    Zero,
    /// f = amplitude · sin(kπx), k ≥ 1.
    Sine {
        /// Number of half-waves k ≥ 1.
        k: u32,
        /// Amplitude (–).
        amplitude: f64,
    },
    /// f = amplitude · X̃_k(x), the k-th normalized beam eigenfunction of
    /// the case's end conditions (1 ≤ k ≤ N_W); represented exactly.
    BeamMode {
        /// Mode number k, 1-based.
        k: usize,
        /// Amplitude (–).
        amplitude: f64,
    },
    /// Piecewise-linear samples.
    Samples(Samples),
}

impl InitialShape {
    /// Parses a named shape: `zero`, `sin:K` (sin(Kπx)) or `mode:K` (beam
    /// eigenfunction K), with unit amplitude. `field` names the argument in
    /// errors (e.g. `w0`).
    ///
    /// # Errors
    ///
    /// [`ResponseError::Invalid`] naming `field` and the accepted forms.
    pub fn from_name(field: &'static str, spec: &str) -> Result<Self, ResponseError> {
        let invalid = || ResponseError::Invalid {
            field,
            value: spec.to_string(),
            expected: "zero, sin:K or mode:K with an integer K >= 1, or a CSV file of (x, value)",
        };
        let spec_t = spec.trim();
        if spec_t == "zero" {
            return Ok(Self::Zero);
        }
        let (name, k) = spec_t.split_once(':').ok_or_else(invalid)?;
        let k: u32 = k.trim().parse().map_err(|_| invalid())?;
        if k == 0 {
            return Err(invalid());
        }
        match name.trim() {
            "sin" => Ok(Self::Sine { k, amplitude: 1.0 }),
            "mode" => Ok(Self::BeamMode {
                k: k as usize,
                amplitude: 1.0,
            }),
            _ => Err(invalid()),
        }
    }

    /// f(x); `modes` is needed for [`InitialShape::BeamMode`] (an index
    /// past the set gives 0).
    pub fn eval(&self, modes: &BeamModes, x: f64) -> f64 {
        match self {
            Self::Zero => 0.0,
            Self::Sine { k, amplitude } => amplitude * (*k as f64 * PI * x).sin(),
            Self::BeamMode { k, amplitude } if *k >= 1 && *k <= modes.len() => {
                amplitude * modes.value(k - 1, x)
            }
            Self::BeamMode { .. } => 0.0,
            Self::Samples(s) => s.eval(x),
        }
    }

    /// A short description, e.g. `0.5 sin(2πx)`, `X̃_1(x)`, `samples (11 points)`.
    pub fn describe(&self) -> String {
        let amp = |a: f64| {
            if a == 1.0 {
                String::new()
            } else {
                format!("{a} ")
            }
        };
        match self {
            Self::Zero => "0".into(),
            Self::Sine { k: 1, amplitude } => format!("{}sin(πx)", amp(*amplitude)),
            Self::Sine { k, amplitude } => format!("{}sin({k}πx)", amp(*amplitude)),
            Self::BeamMode { k, amplitude } => format!("{}X̃_{k}(x)", amp(*amplitude)),
            Self::Samples(s) => format!("samples ({} points, linear)", s.x.len()),
        }
    }
}

/// The modal coordinates of a shape and what the truncation lost.
#[derive(Clone, Debug, PartialEq)]
pub struct Projection {
    /// c_i = ∫₀¹ X̃_i f dx, i = 1..N_W.
    pub coefficients: Vec<f64>,
    /// ‖f − Σ c_i X̃_i‖ / ‖f‖ (L² on [0, 1]); 0 for f = 0 and for a beam
    /// mode.
    pub error: f64,
}

/// Gauss–Legendre nodes and weights on [0, 1] that resolve products of
/// f with the modes: breakpoints at the kinks of piecewise-linear samples,
/// and a 20-node panel per half-wave of the largest wavenumber.
fn rule_for(shape: &InitialShape, mu_max: f64) -> (Vec<f64>, Vec<f64>) {
    match shape {
        InitialShape::Samples(s) => {
            let (xi, wi) = gauss_legendre(20);
            let mut nodes = Vec::new();
            let mut weights = Vec::new();
            for w in s.x.windows(2) {
                let h = w[1] - w[0];
                let panels = ((h * mu_max / PI).ceil() as usize).max(1);
                let hp = h / panels as f64;
                for p in 0..panels {
                    let a = w[0] + p as f64 * hp;
                    for (x, wt) in xi.iter().zip(&wi) {
                        nodes.push(a + 0.5 * hp * (x + 1.0));
                        weights.push(0.5 * hp * wt);
                    }
                }
            }
            (nodes, weights)
        }
        InitialShape::Sine { k, .. } => {
            let r = CompositeRule::for_wavenumber(mu_max.max(*k as f64 * PI));
            (r.nodes, r.weights)
        }
        _ => {
            let r = CompositeRule::for_wavenumber(mu_max);
            (r.nodes, r.weights)
        }
    }
}

/// Projects `shape` on the modes the operators were assembled from.
///
/// A sine the operators' own rule resolves (kπ ≤ μ_N) is projected with
/// [`GittOperators::project`], exactly as the default initial velocity
/// always was; samples use a rule with a breakpoint at every sample.
///
/// # Errors
///
/// [`ResponseError::OutOfRange`] for a beam mode k outside 1..=N_W
/// (`mode`) or a non-finite amplitude (`amplitude`).
pub fn project(
    shape: &InitialShape,
    modes: &BeamModes,
    operators: &GittOperators,
) -> Result<Projection, ResponseError> {
    let n = modes.len();
    let mu_max = modes.mu().last().copied().unwrap_or(1.0);
    let check_amp = |a: f64| {
        if a.is_finite() {
            Ok(())
        } else {
            Err(ResponseError::OutOfRange {
                field: "amplitude",
                value: a,
                expected: "a finite number",
            })
        }
    };
    let coefficients = match shape {
        InitialShape::Zero => {
            return Ok(Projection {
                coefficients: vec![0.0; n],
                error: 0.0,
            });
        }
        InitialShape::BeamMode { k, amplitude } => {
            check_amp(*amplitude)?;
            if *k < 1 || *k > n {
                return Err(ResponseError::OutOfRange {
                    field: "mode",
                    value: *k as f64,
                    expected: "a beam mode number in 1..=solver.modes",
                });
            }
            let mut c = vec![0.0; n];
            c[k - 1] = *amplitude;
            return Ok(Projection {
                coefficients: c,
                error: 0.0,
            });
        }
        InitialShape::Sine { k, amplitude } if *k as f64 * PI <= mu_max => {
            check_amp(*amplitude)?;
            let (k, a) = (*k as f64, *amplitude);
            operators.project(modes, |x| a * (k * PI * x).sin())
        }
        _ => {
            if let InitialShape::Sine { amplitude, .. } = shape {
                check_amp(*amplitude)?;
            }
            let (nodes, weights) = rule_for(shape, mu_max);
            let fx: Vec<f64> = nodes.iter().map(|&x| shape.eval(modes, x)).collect();
            (0..n)
                .map(|i| {
                    nodes
                        .iter()
                        .zip(&weights)
                        .zip(&fx)
                        .map(|((&x, &w), &f)| w * modes.value(i, x) * f)
                        .sum()
                })
                .collect()
        }
    };
    // The error on a rule that resolves both f and the modes.
    let (nodes, weights) = rule_for(shape, mu_max);
    let (mut num, mut den) = (0.0, 0.0);
    for (&x, &w) in nodes.iter().zip(&weights) {
        let f = shape.eval(modes, x);
        let pf: f64 = (0..n).map(|i| coefficients[i] * modes.value(i, x)).sum();
        num += w * (f - pf).powi(2);
        den += w * f * f;
    }
    let error = if den > 0.0 { (num / den).sqrt() } else { 0.0 };
    Ok(Projection {
        coefficients,
        error,
    })
}
