//! The time response as a typed analysis ([`response`]): w(X, τ) of the
//! free vibration from any initial shape, with t in seconds, w in metres,
//! the modal solve's residual and cancellation factor, the error estimate,
//! and on request the energies, the field w(x, τ) and animation frames.
//!
//! Before any solve the times are checked against double precision
//! ([`check_precision`]): a phase ω·τ that rounding cannot resolve is
//! refused, whatever the stability.

use pipedyn_numeric::display_number_below;
use serde::Serialize;

use super::bounds::{check_memory, field_profile};
use super::{Energy, InitialShape, ResponseError, free_response, free_response_from};
use crate::case::Case;
use crate::error::AnalysisError;
use crate::estimate::{self, ErrorEstimate, Ladder};
use crate::map::{MAX_VALUES, parse_values};
use crate::options;
use crate::prepared::Prepared;
use crate::report::{CaseSummary, EstimateSummary, estimate_value};
use crate::run::Monitor;
use crate::stability::{Slot, StabilityAnalyzer};
use crate::units::Units;

/// Γ_l of the paper's Figure 3, the default of [`ResponseOptions::gamma_l`].
pub const DEFAULT_GAMMA_L: f64 = 4.0;

/// x/L of the paper's Figure 3, the default of [`ResponseOptions::at`].
pub const DEFAULT_AT: f64 = 0.5;

/// The times of the paper's Figure 3, the default of
/// [`ResponseOptions::tau`], as a value list ([`parse_values`]).
pub const DEFAULT_TAU: &str = "290:300:0.01";

/// Points x/L of a field or animation by default
/// ([`ResponseOptions::points`]).
pub const DEFAULT_POINTS: usize = 51;

/// Most frames of an animation, evenly picked from the times
/// ([`frame_taus`]).
pub const MAX_FRAMES: usize = 300;

/// Relative rounding of a double (2⁻⁵²).
const EPS: f64 = f64::EPSILON;

/// Largest phase error (rad) of exp(iωτ) that the response accepts.
pub const MAX_PHASE_ERROR: f64 = 1e-3;

/// Echoed numbers from this magnitude on are in scientific notation.
const ECHO_SCIENTIFIC_FROM: f64 = 1e12;

/// The options of [`response`].
#[derive(Clone, Debug, PartialEq)]
pub struct ResponseOptions {
    /// Γ_l (–), in [0, 1e6] (default [`DEFAULT_GAMMA_L`], the paper's
    /// Figure 3).
    pub gamma_l: Option<f64>,
    /// The times τ (–), each finite and >= 0, at most 100000 (default
    /// [`DEFAULT_TAU`], τ ∈ [290, 300] in steps of 0.01).
    pub tau: Vec<f64>,
    /// Where w is evaluated, X = x/L in [0, 1] (default [`DEFAULT_AT`]).
    pub at: Option<f64>,
    /// The initial displacement w(x, 0) (–) (default zero).
    pub w0: InitialShape,
    /// The initial velocity ∂w/∂τ(x, 0) (–) (default sin(πx), the
    /// paper's v0 = 1).
    pub v0: InitialShape,
    /// How `w0` was written (the command line's text), echoed as
    /// `initial.w0`; `None`: its [`InitialShape::text`].
    pub w0_text: Option<String>,
    /// How `v0` was written, echoed as `v0` and `initial.v0`; `None`: its
    /// [`InitialShape::text`].
    pub v0_text: Option<String>,
    /// Points x/L in [0, 1] of the field and the frames, in [2, 100000]
    /// (default [`DEFAULT_POINTS`]).
    pub points: Option<usize>,
    /// Compute the field w(x, τ) at every τ ([`ResponseReport::field`]).
    pub field: bool,
    /// Compute at most [`MAX_FRAMES`] frames for an animation
    /// ([`ResponseReport::frames`]).
    pub frames: bool,
    /// Compute the energies at every τ ([`ResponseReport::energy`]).
    pub energy: bool,
}

impl Default for ResponseOptions {
    fn default() -> Self {
        Self {
            gamma_l: None,
            tau: parse_values(DEFAULT_TAU, MAX_VALUES).unwrap_or_default(),
            at: None,
            w0: InitialShape::Zero,
            v0: InitialShape::Sine {
                k: 1,
                amplitude: 1.0,
            },
            w0_text: None,
            v0_text: None,
            points: None,
            field: false,
            frames: false,
            energy: false,
        }
    }
}

/// The `v0` of a [`ResponseReport`]: the amplitude v0 of the paper's form
/// (w = 0, ∂w/∂τ = v0 sin(πx)), serialized as a number, or otherwise the
/// text of the `v0` option.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(untagged)]
pub enum VelocityEcho {
    /// The paper's form: v0 sin(πx) from w = 0.
    Amplitude(f64),
    /// Any other initial condition: the `v0` option as written.
    Text(String),
}

/// The initial condition of a [`ResponseReport`] other than the paper's
/// form: each shape as given, as described and the part of it the N_W beam
/// modes cannot represent.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct InitialSummary {
    /// The `w0` option as written.
    pub w0: String,
    /// Its description ([`InitialShape::describe`]), e.g. `X̃_2(x)`.
    pub w0_shape: String,
    /// Relative L² projection error of w0 on the modes (–).
    pub w0_projection_error: f64,
    /// The `v0` option as written.
    pub v0: String,
    /// Its description.
    pub v0_shape: String,
    /// Relative L² projection error of v0 on the modes (–).
    pub v0_projection_error: f64,
}

/// w(x, τ) at one τ on a grid of x.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Profile {
    /// τ (–).
    pub tau: f64,
    /// t in seconds, `None` where the case has no units ([`Units`]).
    pub t_s: Option<f64>,
    /// w(x_j, τ) (–) at each x_j of the grid.
    pub w: Vec<f64>,
}

/// w(x, τ) on a grid of x/L at a list of τ.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Field {
    /// The grid x_j = j/(points − 1) (x/L, from the top).
    pub x: Vec<f64>,
    /// One profile per τ.
    pub profiles: Vec<Profile>,
}

/// The free response of a case at one Γ_l.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ResponseReport {
    /// The case.
    pub case: CaseSummary,
    /// Γ_l (–).
    pub gamma_l: f64,
    /// U_l (m/s), where the case has units and constant slip.
    pub u_l_m_per_s: Option<f64>,
    /// X = x/L where w is evaluated.
    pub at: f64,
    /// The paper's v0, or the `v0` option as written.
    pub v0: VelocityEcho,
    /// The times τ (–).
    pub tau: Vec<f64>,
    /// t (s) at each τ, `None` without units.
    pub t_s: Vec<Option<f64>>,
    /// w(X, τ) (–, deflection/L) at each τ.
    pub w: Vec<f64>,
    /// w·L (m) at each τ, `None` for a case without a pipe length.
    pub w_m: Vec<Option<f64>>,
    /// Reconstruction residual ‖V c − y(0)‖ / ‖y(0)‖ of the modal solve.
    pub residual: f64,
    /// Cancellation factor Σ|c_k|‖v_k‖ / ‖y(0)‖ of the modal solve.
    pub cancellation: f64,
    /// Estimated error of w (max over τ); `None`: not estimated, or not
    /// possible.
    #[serde(serialize_with = "estimate_value")]
    pub error_estimate: Option<ErrorEstimate>,
    /// How the estimate was made (`None`: not estimated).
    pub estimate: Option<EstimateSummary>,
    /// The initial condition, unless it is the paper's form (then `v0`
    /// says it all).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub initial: Option<InitialSummary>,
    /// The energies at each τ, when asked for.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub energy: Option<Vec<Energy>>,
    /// N_W, the beam modes of the expansion.
    #[serde(skip)]
    pub n_w: usize,
    /// Seconds per unit τ, `None` without units ([`Units::time_scale`]).
    #[serde(skip)]
    pub time_scale_s: Option<f64>,
    /// w(x, τ) at every τ, when asked for ([`ResponseOptions::field`]).
    #[serde(skip)]
    pub field: Option<Field>,
    /// At most [`MAX_FRAMES`] profiles evenly picked from the times,
    /// when asked for ([`ResponseOptions::frames`]).
    #[serde(skip)]
    pub frames: Option<Field>,
    /// Warnings (an estimate above `solver.tolerance`, …), one line each.
    #[serde(skip)]
    pub warnings: Vec<String>,
}

impl ResponseReport {
    /// The amplitude v0 when the initial condition is the paper's form
    /// (w = 0, ∂w/∂τ = v0 sin(πx)).
    pub fn paper_v0(&self) -> Option<f64> {
        match self.v0 {
            VelocityEcho::Amplitude(a) => Some(a),
            VelocityEcho::Text(_) => None,
        }
    }
}

/// Input errors stay input errors; numerical trouble is a computation
/// error.
pub fn response_error(e: ResponseError) -> AnalysisError {
    match e {
        ResponseError::OutOfRange { .. }
        | ResponseError::Case(_)
        | ResponseError::Invalid { .. } => AnalysisError::Input(e.to_string()),
        _ => AnalysisError::Compute(e.to_string()),
    }
}

/// w(X = `at`, τ) on `taus` for `case` at Γ_l = `gamma_l`, from w = 0,
/// ∂w/∂τ = v0 sin(πx) (the paper's Figure 3).
///
/// # Errors
///
/// As [`free_response`] and [`super::FreeResponse::trace`], mapped by
/// [`response_error`].
pub fn trace(
    case: &Case,
    gamma_l: f64,
    v0: f64,
    at: f64,
    taus: &[f64],
) -> Result<Vec<f64>, AnalysisError> {
    let r = free_response(case, gamma_l, v0).map_err(response_error)?;
    r.trace(at, taus).map_err(response_error)
}

/// Four significant digits: `1006`, `1.006e19`.
fn short(v: f64) -> String {
    display_number_below(
        format!("{v:.3e}").parse().unwrap_or(v),
        ECHO_SCIENTIFIC_FROM,
    )
}

/// Refuses τ so large that the phase ω·τ of the fastest eigenvalue is not
/// resolved to [`MAX_PHASE_ERROR`] rad in double precision (its rounding is
/// about |ω|·τ·ε): the result would be noise, whatever the stability.
///
/// # Errors
///
/// [`AnalysisError::Input`] for such τ, or a case the time response
/// cannot take (collocation); the eigensolver's errors.
pub fn check_precision(case: &Case, gamma_l: f64, taus: &[f64]) -> Result<(), AnalysisError> {
    // Before any GITT computation: collocation is refused, never replaced.
    case.require_gitt("the time response")?;
    let tau_max = taus.iter().fold(0.0_f64, |m, t| m.max(t.abs()));
    if tau_max == 0.0 {
        return Ok(());
    }
    let model = case.model()?;
    let freqs = StabilityAnalyzer::new(&model)
        .frequencies(gamma_l)?
        .to_vec();
    let fastest = freqs.iter().fold(0.0_f64, |m, w| m.max(w.abs()));
    let limit = MAX_PHASE_ERROR / (EPS * fastest.max(f64::MIN_POSITIVE));
    if tau_max > limit {
        return Err(AnalysisError::Input(format!(
            "tau up to {} loses precision: the fastest eigenvalue (|ω| = {}) turns by {} rad, \
             more than double precision resolves (τ must be <= {} here for a phase error below {MAX_PHASE_ERROR} rad)",
            display_number_below(tau_max, ECHO_SCIENTIFIC_FROM),
            short(fastest),
            short(fastest * tau_max),
            short(limit)
        )));
    }
    Ok(())
}

/// True when every eigenvalue at Γ_l is stable (no growth beyond
/// rounding); false if that cannot be computed.
pub fn is_stable(case: &Case, gamma_l: f64) -> bool {
    let Ok(model) = case.model() else {
        return false;
    };
    let mut an = StabilityAnalyzer::new(&model);
    an.orders(gamma_l)
        .is_ok_and(|o| o.iter().all(|x| x.slot == Slot::Stable))
}

/// At most `max` (≥ 2) frames, evenly picked from `taus` (first and last
/// kept).
pub fn frame_taus(taus: &[f64], max: usize) -> Vec<f64> {
    if taus.len() <= max {
        return taus.to_vec();
    }
    (0..max)
        .map(|k| taus[k * (taus.len() - 1) / (max - 1)])
        .collect()
}

/// A shape's wavenumber must be at least 1.
fn check_shape(name: &str, shape: &InitialShape) -> Result<(), AnalysisError> {
    match shape {
        InitialShape::Sine { k: 0, .. } => Err(AnalysisError::out_of_range(
            name,
            "sin:0",
            "a shape sin:K with an integer K >= 1",
        )),
        _ => Ok(()),
    }
}

/// The free response of `prepared` at Γ_l from the options' initial
/// shapes (after [`check_memory`]): w(X, τ) at every τ, with SI values, the error estimate and
/// what the options ask for on top (energies, field, frames). `monitor`
/// is told the stages done (the modal initial state, the trace, its
/// estimate, the profiles) and stops the run between them and at the next
/// eigen solve.
///
/// # Errors
///
/// [`AnalysisError::Input`] for an option out of range (named), τ beyond
/// double precision, a shape the modes cannot take (`mode:K` past N_W) or
/// a case the time response cannot take (collocation);
/// [`AnalysisError::Compute`] where the modal basis is nearly defective
/// (eigenvalues about to collide) or the response overflows (an unstable
/// system; at a stable Γ_l, lost precision).
pub fn response(
    prepared: &Prepared,
    options: &ResponseOptions,
    monitor: &Monitor<'_>,
) -> Result<ResponseReport, AnalysisError> {
    let gamma_l = options::gamma_l("gamma_l", options.gamma_l.unwrap_or(DEFAULT_GAMMA_L))?;
    let at = options::unit_interval("at", options.at.unwrap_or(DEFAULT_AT))?;
    let taus = &options.tau;
    options::non_negative_values("tau", taus, MAX_VALUES)?;
    let points = options::point_count("points", options.points.unwrap_or(DEFAULT_POINTS))?;
    check_memory(
        taus.len(),
        points,
        options.field,
        options.frames,
        ["tau", "points"],
    )?;
    let (w0, v0) = (&options.w0, &options.v0);
    check_shape("w0", w0)?;
    check_shape("v0", v0)?;
    let case = &prepared.case;
    let units = Units::of(case);
    // L in m; None for a [dimensionless] case.
    let length = case.pipe().map(|p| p.length);
    check_precision(case, gamma_l, taus)?;
    const STAGES: usize = 4;
    monitor.start("stages", STAGES, None, false);
    let response = free_response_from(case, gamma_l, w0, v0);
    monitor.check()?;
    let response = response.map_err(response_error)?;
    monitor.tick(1, STAGES);
    let w = response.trace(at, taus).map_err(|e| match e {
        // Overflow at a stable Γ_l is lost precision, not growth.
        ResponseError::Overflow { tau } if is_stable(case, gamma_l) => {
            AnalysisError::Compute(format!(
                "tau = {} loses all precision: at a stable Γ_l the response cannot overflow, \
             but rounding in exp(iωτ) at τ this large does; use smaller τ",
                display_number_below(tau, ECHO_SCIENTIFIC_FROM)
            ))
        }
        e => response_error(e),
    })?;
    monitor.tick(2, STAGES);
    monitor.check()?;
    let error = prepared
        .estimate
        .then(|| estimate::trace_error(case, gamma_l, (w0, v0), at, taus, &w))
        .flatten();
    monitor.check()?;
    monitor.tick(3, STAGES);
    let mut warnings = Vec::new();
    estimate::check(
        &mut warnings,
        prepared,
        "the response w(X, τ)",
        error,
        !w.is_empty(),
    );
    let energy = if options.energy {
        Some(response.energies(taus).map_err(response_error)?)
    } else {
        None
    };
    let xs: Vec<f64> = (0..points)
        .map(|j| j as f64 / (points - 1) as f64)
        .collect();
    let profile_taus = if options.field {
        taus.clone()
    } else if options.frames {
        frame_taus(taus, MAX_FRAMES)
    } else {
        Vec::new()
    };
    let profiles: Vec<Profile> = profile_taus
        .iter()
        .map(|&tau| {
            Ok(Profile {
                tau,
                t_s: units.seconds(tau),
                w: field_profile(&response, &xs, tau)?,
            })
        })
        .collect::<Result<_, AnalysisError>>()?;
    monitor.tick(STAGES, STAGES);
    let frames = options.frames.then(|| Field {
        x: xs.clone(),
        profiles: if options.field {
            let keep = frame_taus(taus, MAX_FRAMES);
            profiles
                .iter()
                .filter(|p| keep.contains(&p.tau))
                .cloned()
                .collect()
        } else {
            profiles.clone()
        },
    });
    let field = options.field.then_some(Field { x: xs, profiles });
    // The paper's form keeps its report: v0 as a number, no `initial`.
    let paper_v0 = match (w0, v0) {
        (InitialShape::Zero, InitialShape::Sine { k: 1, amplitude }) => Some(*amplitude),
        _ => None,
    };
    let w0_text = options.w0_text.clone().unwrap_or_else(|| w0.text());
    let v0_text = options.v0_text.clone().unwrap_or_else(|| v0.text());
    let (err_w0, err_v0) = response.projection_errors();
    let initial = paper_v0.is_none().then(|| InitialSummary {
        w0: w0_text,
        w0_shape: w0.describe(),
        w0_projection_error: err_w0,
        v0: v0_text.clone(),
        v0_shape: v0.describe(),
        v0_projection_error: err_v0,
    });
    let ladder = prepared.estimate.then(|| Ladder::of(case, case.orders()));
    Ok(ResponseReport {
        case: CaseSummary::of(prepared),
        gamma_l,
        u_l_m_per_s: units.u_l(gamma_l),
        at,
        v0: paper_v0.map_or(VelocityEcho::Text(v0_text), VelocityEcho::Amplitude),
        tau: taus.clone(),
        t_s: taus.iter().map(|t| units.seconds(*t)).collect(),
        w_m: w.iter().map(|x| length.map(|l| x * l)).collect(),
        w,
        residual: response.residual(),
        cancellation: response.cancellation(),
        error_estimate: error,
        estimate: EstimateSummary::of(prepared, ladder.as_ref()),
        initial,
        energy,
        n_w: response.order(),
        time_scale_s: units.time_scale(),
        field,
        frames,
        warnings,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn frames_keep_the_ends() {
        let taus: Vec<f64> = (0..1000).map(f64::from).collect();
        let f = frame_taus(&taus, 300);
        assert_eq!(f.len(), 300);
        assert_eq!((f[0], f[299]), (0.0, 999.0));
        assert_eq!(frame_taus(&taus[..10], 300), taus[..10].to_vec());
    }

    #[test]
    fn options_are_range_checked_by_name() {
        let p = Prepared::paper();
        let bad = |o: ResponseOptions| {
            response(&p, &o, &crate::run::Monitor::NONE)
                .unwrap_err()
                .to_string()
        };
        let base = ResponseOptions {
            tau: vec![0.0, 1.0],
            ..Default::default()
        };
        let e = bad(ResponseOptions {
            at: Some(2.0),
            ..base.clone()
        });
        assert_eq!(
            e,
            "at = 2 is out of range: must be a finite number in [0, 1] (x/L)"
        );
        let e = bad(ResponseOptions {
            tau: vec![0.0, -1.0],
            ..base.clone()
        });
        assert!(e.starts_with("tau[1] = -1 is out of range"), "{e}");
        let e = bad(ResponseOptions {
            points: Some(1),
            ..base.clone()
        });
        assert!(e.starts_with("points = 1 is out of range"), "{e}");
        let e = bad(ResponseOptions {
            gamma_l: Some(-1.0),
            ..base.clone()
        });
        assert!(e.starts_with("gamma_l = -1 is out of range"), "{e}");
        let e = bad(ResponseOptions {
            v0: InitialShape::BeamMode {
                k: 11,
                amplitude: 1.0,
            },
            ..base
        });
        assert!(e.starts_with("v0 = 11 is out of range"), "{e}");
    }

    #[test]
    fn huge_times_lose_precision() {
        let case = Case::default_case()
            .with_override("solver.modes", "4")
            .unwrap();
        let e = check_precision(&case, 1.0, &[1e16]).unwrap_err();
        assert!(e.is_input());
        assert!(e.to_string().contains("loses precision"), "{e}");
        assert!(check_precision(&case, 1.0, &[300.0]).is_ok());
    }
}
