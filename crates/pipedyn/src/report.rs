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
    /// Slip ratio K (–) at the case's flow. Under velocity-dependent slip
    /// this and the four groups below are those of the rated operating
    /// point (mass flow rates), or `None` without one; `groups_note` says
    /// which (issue 24 class 10: they were NaN, i.e. JSON `null`, unexplained).
    pub slip_ratio: Option<f64>,
    /// Void fraction α (–); `None` also where the groups do not determine
    /// it (a `[dimensionless]` case with gas).
    pub void_fraction: Option<f64>,
    /// β_l (–).
    pub beta_l: Option<f64>,
    /// β_g (–).
    pub beta_g: Option<f64>,
    /// γ (–), negative for a standing pipe.
    pub gamma: Option<f64>,
    /// Why the groups above are those of one operating point, or why one of
    /// them is `None`; absent where they are the case's fixed groups.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub groups_note: Option<String>,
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
        let g = CaseGroups::of(c);
        CaseSummary {
            source: prepared.source.clone(),
            eps_g: s.eps_g(),
            slip_ratio: g.slip_ratio,
            void_fraction: g.void_fraction,
            beta_l: g.beta_l,
            beta_g: g.beta_g,
            gamma: g.gamma,
            groups_note: g.note,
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

/// A case's slip ratio, void fraction, β_l, β_g and γ as reports show
/// them: the fixed groups; under velocity-dependent slip those of the rated
/// operating point, or none; each with the reason when it is not the
/// case's own fixed value. Never NaN.
#[derive(Clone, Debug, PartialEq)]
pub struct CaseGroups {
    /// K (–).
    pub slip_ratio: Option<f64>,
    /// α (–).
    pub void_fraction: Option<f64>,
    /// β_l (–).
    pub beta_l: Option<f64>,
    /// β_g (–).
    pub beta_g: Option<f64>,
    /// γ (–).
    pub gamma: Option<f64>,
    /// The Γ_l of the operating point the values are taken at, when they are.
    pub at_gamma_l: Option<f64>,
    /// Why the values are those of one operating point, or why one is missing.
    pub note: Option<String>,
}

impl CaseGroups {
    /// The groups of `c`.
    pub fn of(c: &Case) -> CaseGroups {
        let s = c.state();
        let finite = |v: f64| v.is_finite().then_some(v);
        if s.is_constant() {
            let void_fraction = finite(s.void_fraction());
            return CaseGroups {
                slip_ratio: finite(s.slip_ratio()),
                void_fraction,
                beta_l: finite(s.beta_l()),
                beta_g: finite(s.beta_g()),
                gamma: finite(s.gamma()),
                at_gamma_l: None,
                note: void_fraction.is_none().then(|| {
                    "a [dimensionless] case's groups do not determine the void fraction \
                     (it needs the density ratio)"
                        .to_string()
                }),
            };
        }
        let model = s.fluid().map_or("", |f| f.slip.name());
        match c.rated_operating_point() {
            Ok(Some(p)) => CaseGroups {
                slip_ratio: finite(p.slip_ratio),
                void_fraction: finite(p.void_fraction),
                beta_l: finite(p.beta_l),
                beta_g: finite(p.beta_g),
                gamma: finite(p.gamma),
                at_gamma_l: Some(p.gamma_l),
                note: Some(format!(
                    "velocity-dependent slip ({model}): slip_ratio, void_fraction, beta_l, beta_g \
                     and gamma are those of the rated operating point Gamma_l = {} that \
                     fluid.mass_flow_gas and fluid.mass_flow_liquid fix; each result uses those of \
                     its own Gamma_l",
                    pipedyn_numeric::display_number(p.gamma_l)
                )),
            },
            Ok(None) => CaseGroups::none(format!(
                "velocity-dependent slip ({model}): slip_ratio, void_fraction, beta_l, beta_g and \
                 gamma change with Gamma_l, and the case fixes no operating point (give \
                 fluid.mass_flow_gas and fluid.mass_flow_liquid for one); each result uses those \
                 of its own Gamma_l"
            )),
            Err(e) => CaseGroups::none(format!(
                "velocity-dependent slip ({model}): slip_ratio, void_fraction, beta_l, beta_g and \
                 gamma change with Gamma_l, and the rated operating point has none: {e}"
            )),
        }
    }

    fn none(note: String) -> CaseGroups {
        CaseGroups {
            slip_ratio: None,
            void_fraction: None,
            beta_l: None,
            beta_g: None,
            gamma: None,
            at_gamma_l: None,
            note: Some(note),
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
