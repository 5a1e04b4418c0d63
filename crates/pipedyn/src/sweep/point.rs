//! One point of a sweep as reports give it ([`SweepPoint`]): Γ_l with U_l,
//! the slot pattern, each order's ω with SI values, branch and error
//! estimate, and each mode's representative root.

use pipedyn_stability::RootKind;
use serde::ser::SerializeMap;
use serde::{Serialize, Serializer};

use super::SweepData;
use crate::estimate::ErrorEstimate;
use crate::report::{Omega, OrderOmega, estimate_value};
use crate::units::Units;

/// One Γ_l of a sweep: its orders, or why its solve failed.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct SweepPoint {
    /// Γ_l (–).
    pub gamma_l: f64,
    /// U_l (m/s), where the case has units and constant slip.
    pub u_l_m_per_s: Option<f64>,
    /// The slot codes of the orders (`SSSS`, …); `None` for a failed point.
    pub pattern: Option<String>,
    /// The lowest orders (empty for a failed point).
    pub orders: Vec<SweepOrder>,
    /// Modes 1..=k (branches followed from the first point; empty for a
    /// failed point).
    pub modes: Vec<ModeRoot>,
    /// The solver's message for a failed point.
    pub error: Option<String>,
}

/// One order at one point of a sweep.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct SweepOrder {
    /// The order's ω with SI values.
    #[serde(flatten)]
    pub omega: OrderOmega,
    /// The 1-based mode (branch) of the order's root; `None` where the
    /// branches could not be followed.
    pub branch: Option<usize>,
    /// The estimated error |Δω| (–); `None` where not estimated or where it
    /// could not be made.
    #[serde(serialize_with = "estimate_value")]
    pub error_estimate: Option<ErrorEstimate>,
}

/// One mode (branch) at one point of a sweep: its representative root
/// and kind, `None` where not labelled. Serialized as
/// `{mode, re, im, re_hz, im_per_s, kind}`, or `{mode, re: null, im: null,
/// kind: null}` where not labelled.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ModeRoot {
    /// 1-based mode.
    pub mode: usize,
    /// Its root with SI values.
    pub omega: Option<Omega>,
    /// The root's kind.
    pub kind: Option<RootKind>,
}

impl Serialize for ModeRoot {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let mut m = s.serialize_map(None)?;
        m.serialize_entry("mode", &self.mode)?;
        match &self.omega {
            Some(w) => {
                m.serialize_entry("re", &w.re)?;
                m.serialize_entry("im", &w.im)?;
                m.serialize_entry("re_hz", &w.re_hz)?;
                m.serialize_entry("im_per_s", &w.im_per_s)?;
            }
            None => {
                m.serialize_entry("re", &None::<f64>)?;
                m.serialize_entry("im", &None::<f64>)?;
            }
        }
        m.serialize_entry("kind", &self.kind)?;
        m.end()
    }
}

/// The points of `data` with SI values under `units`.
pub fn points(data: &SweepData, units: &Units) -> Vec<SweepPoint> {
    data.gamma
        .iter()
        .zip(&data.points)
        .zip(data.branch.iter().zip(&data.modes))
        .enumerate()
        .map(|(row, ((&g, p), (b, modes)))| match p {
            Ok(o) => SweepPoint {
                gamma_l: g,
                u_l_m_per_s: units.u_l(g),
                pattern: Some(o.iter().map(|x| x.slot.code()).collect()),
                orders: o
                    .iter()
                    .enumerate()
                    .map(|(i, x)| SweepOrder {
                        omega: OrderOmega::new(i, x, units),
                        branch: b.get(i).copied().flatten(),
                        error_estimate: data.error(row, i),
                    })
                    .collect(),
                modes: modes
                    .iter()
                    .enumerate()
                    .map(|(m, r)| ModeRoot {
                        mode: m + 1,
                        omega: r.map(|(w, _)| Omega::new(w, units)),
                        kind: r.map(|(_, kind)| kind),
                    })
                    .collect(),
                error: None,
            },
            Err(e) => SweepPoint {
                gamma_l: g,
                u_l_m_per_s: units.u_l(g),
                pattern: None,
                orders: Vec::new(),
                modes: Vec::new(),
                error: Some(e.clone()),
            },
        })
        .collect()
}
