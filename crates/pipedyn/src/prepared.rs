//! [`Prepared`]: a case made ready for analysis — validated, with
//! `solver.modes = "auto"` resolved once, and the switch for error
//! estimates. Every analysis of the facade takes one, so that no front can
//! show or check a fallback N_W other than the one computed with.

use pipedyn_numeric::display_number_below;
use pipedyn_stability::MAX_GAMMA_L;

use crate::accuracy::{AutoTruncation, auto_truncation};
use crate::case::{Case, Method};
use crate::error::AnalysisError;

/// Echoed numbers from this magnitude on are in scientific notation (as
/// in the command line's tables).
const ECHO_SCIENTIFIC_FROM: f64 = 1e12;

/// Where the built-in case comes from, as summaries name it.
pub const BUILT_IN_SOURCE: &str = "built-in paper case (fixtures/fu2025.toml)";

/// A validated case, where it came from, and how results are estimated.
#[derive(Clone, Debug)]
pub struct Prepared {
    /// The case. With `solver.modes = "auto"` (GITT) it is the case with
    /// the N_W that the adaptive truncation picked, so every analysis runs,
    /// checks and reports that N_W.
    pub case: Case,
    /// `built-in paper case (…)`, a file name, or what the caller says.
    pub source: String,
    /// What `solver.modes = "auto"` picked, and its estimated error
    /// (`None` otherwise).
    pub auto: Option<AutoTruncation>,
    /// False: results carry no error estimate (no coarser companion
    /// solves; benchmarks).
    pub estimate: bool,
    /// What the preparation warns of (a gas denser than its liquid, an
    /// `auto` truncation that did not meet the tolerance), one line each.
    pub warnings: Vec<String>,
}

impl Prepared {
    /// Checks `case` for the analyses and resolves `solver.modes = "auto"`
    /// (which can take seconds: it solves the case at several truncations).
    ///
    /// # Errors
    ///
    /// [`AnalysisError::Input`] if `solver.gamma_max` exceeds
    /// [`MAX_GAMMA_L`]; the truncation search's own errors.
    pub fn new(
        case: Case,
        source: impl Into<String>,
        estimate: bool,
    ) -> Result<Prepared, AnalysisError> {
        if case.gamma_max() > MAX_GAMMA_L {
            return Err(AnalysisError::Input(format!(
                "solver.gamma_max = {} is out of range: must be a finite number in (0, {MAX_GAMMA_L:e}]",
                display_number_below(case.gamma_max(), ECHO_SCIENTIFIC_FROM)
            )));
        }
        let mut warnings = Vec::new();
        if let Some(f) = case.state().fluid()
            && f.rho_gas > f.rho_liquid
        {
            warnings.push(format!(
                "fluid.rho_gas = {} kg/m³ is larger than fluid.rho_liquid = {} kg/m³: \
                 a gas denser than its liquid is unusual; check the case",
                display_number_below(f.rho_gas, ECHO_SCIENTIFIC_FROM),
                display_number_below(f.rho_liquid, ECHO_SCIENTIFIC_FROM)
            ));
        }
        let (case, auto) = if case.auto_modes() && case.method() == Method::Gitt {
            let pick = auto_truncation(&case)?;
            if !pick.met {
                warnings.push(format!(
                    "solver.modes = \"auto\" reached an estimated error of {:.1e}, not solver.tolerance = {:e} \
                     (best: {}); results carry their own estimates",
                    pick.estimate,
                    pick.tolerance,
                    pick.case_label()
                ));
            }
            (pick.case.clone(), Some(pick))
        } else {
            (case, None)
        };
        Ok(Prepared {
            case,
            source: source.into(),
            auto,
            estimate,
            warnings,
        })
    }

    /// The built-in case (Table 3 of the paper), estimated.
    pub fn paper() -> Prepared {
        Prepared {
            case: Case::default_case(),
            source: BUILT_IN_SOURCE.to_string(),
            auto: None,
            estimate: true,
            warnings: Vec::new(),
        }
    }
}
