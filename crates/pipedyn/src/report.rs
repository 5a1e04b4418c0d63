//! What every report of the facade shares: the case summary
//! ([`CaseSummary`], the `case` object of every JSON output), what
//! `solver.modes = "auto"` picked ([`AutoSummary`]), how error estimates
//! were made ([`EstimateSummary`]) and an estimate as a number
//! ([`estimate_value`]).
//!
//! Field names are the JSON's (serde), so that the command line's `--json`
//! is a report's serialization and Python's attributes have the same names.

use pipedyn_flow::FlowSpec;
use pipedyn_stability::{ComplexFrequency, OrderFrequency};
use serde::{Serialize, Serializer};

use crate::accuracy::AutoTruncation;
use crate::case::{Case, Method};
use crate::estimate::{ErrorEstimate, Ladder};
use crate::prepared::Prepared;
use crate::units::Units;

/// The case's main parameters (dimensionless groups, flow, ends,
/// discretization), at the top of every report.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct CaseSummary {
    /// Where the case came from.
    pub source: String,
    /// ε_g (–), `None` for a case given by its dimensionless groups.
    pub eps_g: Option<f64>,
    /// Slip ratio K (–) (at the case's flow; NaN where velocity-dependent).
    pub slip_ratio: f64,
    /// Void fraction α (–), NaN where the groups do not determine it.
    pub void_fraction: f64,
    /// β_l (–).
    pub beta_l: f64,
    /// β_g (–).
    pub beta_g: f64,
    /// γ (–), negative for a standing pipe.
    pub gamma: f64,
    /// Seconds per unit τ, `None` for a dimensionless or velocity-dependent case.
    pub time_scale_s: Option<f64>,
    /// Pipe length L (m), `None` for a dimensionless case.
    pub length_m: Option<f64>,
    /// Every form of the flow.
    pub flow: FlowSummary,
    /// The top end (x = 0), as its model describes itself.
    pub top: String,
    /// The bottom end (x = L).
    pub bottom: String,
    /// Each `[[terms]]` entry: its registry name and `describe()`.
    pub terms: Vec<TermSummary>,
    /// N_W (GITT; the points of collocation are in `discretization`).
    pub modes: usize,
    /// Orders reported.
    pub orders: usize,
    /// Upper end of Γ_l searches.
    pub gamma_max: f64,
    /// What `solver.modes = "auto"` picked, when it did.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub auto_modes: Option<AutoSummary>,
}

/// One term of the equation of motion added by the case (`[[terms]]`).
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub struct TermSummary {
    /// Registry name (`tip-mass`, …).
    pub name: String,
    /// The term's own one-line description, with its parameters.
    pub describe: String,
}

/// Every form of a case's flow: ε_g, the quality, and the mass flow rates
/// with their operating point when the case gives them.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct FlowSummary {
    /// The slip model's registry name (`None` without a fluid).
    pub slip: Option<&'static str>,
    /// True for a slip model that depends on the mixture velocity.
    pub velocity_dependent: bool,
    /// ε_g (–).
    pub eps_g: Option<f64>,
    /// Mass quality x (–).
    pub quality: Option<f64>,
    /// ṁ_g (kg/s) when the case gives mass flow rates.
    pub mass_flow_gas_kg_per_s: Option<f64>,
    /// ṁ_l (kg/s).
    pub mass_flow_liquid_kg_per_s: Option<f64>,
    /// The rated operating point's Γ_l.
    pub operating_gamma_l: Option<f64>,
    /// Its U_l (m/s).
    pub operating_u_l_m_per_s: Option<f64>,
}

/// What `solver.modes = "auto"` picked.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct AutoSummary {
    /// N_W (GITT) or points (collocation).
    pub n_w: usize,
    /// Its estimated error.
    pub estimate: f64,
    /// What was measured.
    pub quantity: &'static str,
    /// `gitt` or `collocation`.
    pub method: &'static str,
    /// True if the estimate met the tolerance (with its margin).
    pub met: bool,
    /// `solver.tolerance`.
    pub tolerance: f64,
}

impl AutoSummary {
    /// The summary of `a`.
    pub fn of(a: &AutoTruncation) -> AutoSummary {
        AutoSummary {
            n_w: a.n_w,
            estimate: a.estimate,
            quantity: a.quantity,
            method: method_name(a.method),
            met: a.met,
            tolerance: a.tolerance,
        }
    }
}

/// `gitt` or `collocation`.
pub fn method_name(m: Method) -> &'static str {
    match m {
        Method::Gitt => "gitt",
        Method::Collocation => "collocation",
    }
}

/// How a report's error estimates were made (the JSON's `estimate`).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct EstimateSummary {
    /// [`Ladder::describe`].
    pub ladder: String,
    /// The discretization levels solved.
    pub levels: [usize; 3],
    /// `solver.tolerance`, what the estimates are checked against.
    pub tolerance: f64,
}

impl EstimateSummary {
    /// The summary of `ladder`, `None` when `prepared` skips estimates.
    pub fn of(prepared: &Prepared, ladder: Option<&Ladder>) -> Option<EstimateSummary> {
        match ladder {
            Some(l) if prepared.estimate => Some(EstimateSummary {
                ladder: l.describe(),
                levels: l.levels,
                tolerance: prepared.case.tolerance(),
            }),
            _ => None,
        }
    }
}

/// Serializes an error estimate as its number (`null`: not estimated, or
/// not possible). For `#[serde(serialize_with = "…")]`.
pub fn estimate_value<S: Serializer>(e: &Option<ErrorEstimate>, s: S) -> Result<S::Ok, S::Error> {
    match e {
        Some(e) => s.serialize_some(&e.error),
        None => s.serialize_none(),
    }
}

impl CaseSummary {
    /// The summary of a prepared case.
    pub fn of(prepared: &Prepared) -> CaseSummary {
        let c = &prepared.case;
        let s = c.state();
        CaseSummary {
            source: prepared.source.clone(),
            eps_g: s.eps_g(),
            slip_ratio: s.slip_ratio(),
            void_fraction: s.void_fraction(),
            beta_l: s.beta_l(),
            beta_g: s.beta_g(),
            gamma: s.gamma(),
            time_scale_s: s.time_scale().ok(),
            length_m: c.pipe().map(|p| p.length),
            flow: FlowSummary::of(c),
            top: c.top().describe(),
            bottom: c.bottom().describe(),
            terms: c
                .terms()
                .iter()
                .map(|t| TermSummary {
                    name: t.name().to_string(),
                    describe: t.describe(),
                })
                .collect(),
            modes: c.n_w(),
            orders: c.orders(),
            gamma_max: c.gamma_max(),
            auto_modes: prepared.auto.as_ref().map(AutoSummary::of),
        }
    }
}

impl FlowSummary {
    /// The flow of `c`.
    pub fn of(c: &Case) -> FlowSummary {
        let (gas, liquid) = match c.flow_spec() {
            Some(FlowSpec::MassFlows { gas, liquid }) => (Some(gas), Some(liquid)),
            _ => (None, None),
        };
        let point = c.rated_operating_point().ok().flatten();
        FlowSummary {
            slip: c.state().fluid().map(|f| f.slip.name()),
            velocity_dependent: !c.state().is_constant(),
            eps_g: c.state().eps_g(),
            quality: c.quality(),
            mass_flow_gas_kg_per_s: gas,
            mass_flow_liquid_kg_per_s: liquid,
            operating_gamma_l: point.map(|p| p.gamma_l),
            operating_u_l_m_per_s: point.map(|p| p.liquid_velocity),
        }
    }
}

/// ω with its dimensional counterparts (ω = re + i·im, Im ω < 0 is
/// growth); the SI values are `None` where the case has no units
/// ([`Units`]).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Omega {
    /// Re ω (–).
    pub re: f64,
    /// Im ω (–).
    pub im: f64,
    /// Re ω in Hz.
    pub re_hz: Option<f64>,
    /// Im ω in 1/s.
    pub im_per_s: Option<f64>,
}

impl Omega {
    /// `w` with its SI values under `units`.
    pub fn new(w: ComplexFrequency, units: &Units) -> Omega {
        Omega {
            re: w.re,
            im: w.im,
            re_hz: units.hz(w.re),
            im_per_s: units.per_s(w.im),
        }
    }
}

/// One order's ω as reports list it: the 1-based order (a rank by Re ω,
/// not a mode identity), its slot code and ω with SI values.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct OrderOmega {
    /// 1-based order.
    pub order: usize,
    /// The slot's code (`S`, `D`, `F`, … docs/model.md §10).
    pub slot: String,
    /// Re ω (–).
    pub re: f64,
    /// Im ω (–).
    pub im: f64,
    /// Re ω in Hz.
    pub re_hz: Option<f64>,
    /// Im ω in 1/s.
    pub im_per_s: Option<f64>,
}

impl OrderOmega {
    /// Order `k` (0-based) of a solved spectrum.
    pub fn new(k: usize, o: &OrderFrequency, units: &Units) -> OrderOmega {
        let w = Omega::new(o.omega, units);
        OrderOmega {
            order: k + 1,
            slot: o.slot.code().to_string(),
            re: w.re,
            im: w.im,
            re_hz: w.re_hz,
            im_per_s: w.im_per_s,
        }
    }
}
