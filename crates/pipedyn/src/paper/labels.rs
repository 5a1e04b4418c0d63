//! The paper's names for pattern changes (docs/model.md §12, Table 5).
//!
//! These names belong to Fu et al. 2025 and to its gyroscopic pipe; the
//! generic onsets and restabilizations of any system are
//! `pipedyn_stability::instability_events`.

use pipedyn_stability::{PatternChange, Slot, SlotPattern};
use serde::Serialize;
use std::fmt;

/// A named stability event, as the paper's Table 5 labels them.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize)]
pub enum EventLabel {
    /// First divergence of order 1 (SSSS → DSSS). Equals Γ_l,cr.
    #[serde(rename = "V_cr1")]
    Vcr1,
    /// That divergence ends: order 1 is no longer divergent.
    #[serde(rename = "V_cr1s")]
    Vcr1s,
    /// Coupled flutter of orders 1–2 begins.
    #[serde(rename = "V_12")]
    V12,
    /// That flutter ends.
    #[serde(rename = "V_12d")]
    V12d,
    /// Coupled flutter of orders 2–3 begins (after V_12d).
    #[serde(rename = "V_23")]
    V23,
    /// Flutter of orders 1–2 begins again (after V_12d).
    #[serde(rename = "V_12a")]
    V12a,
    /// Coupled flutter of orders 3–4 begins.
    #[serde(rename = "V_34")]
    V34,
}

impl EventLabel {
    /// All labels in Table 5's row order.
    pub const ALL: [EventLabel; 7] = [
        EventLabel::Vcr1,
        EventLabel::Vcr1s,
        EventLabel::V12,
        EventLabel::V12d,
        EventLabel::V23,
        EventLabel::V12a,
        EventLabel::V34,
    ];

    /// The paper's name, e.g. `V_cr1`.
    pub fn name(self) -> &'static str {
        match self {
            EventLabel::Vcr1 => "V_cr1",
            EventLabel::Vcr1s => "V_cr1s",
            EventLabel::V12 => "V_12",
            EventLabel::V12d => "V_12d",
            EventLabel::V23 => "V_23",
            EventLabel::V12a => "V_12a",
            EventLabel::V34 => "V_34",
        }
    }

    /// Parses `V_cr1`, `Vcr1`, `v_12d`, … (case-insensitive, underscore optional).
    pub fn parse(s: &str) -> Option<Self> {
        let key: String = s
            .chars()
            .filter(|c| *c != '_')
            .flat_map(char::to_lowercase)
            .collect();
        Self::ALL
            .into_iter()
            .find(|l| l.name().replace('_', "").to_lowercase() == key)
    }
}

impl fmt::Display for EventLabel {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// A pattern change with the paper's names for it (possibly several: the
/// end of divergence and the onset of flutter can coincide).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct StabilityEvent {
    /// Where and how the pattern changes.
    #[serde(flatten)]
    pub change: PatternChange,
    /// Paper labels of this change; empty where the paper has no name.
    pub labels: Vec<EventLabel>,
}

/// Names each change of an ascending list (docs/model.md §12):
///
/// - V_cr1: the first change that makes order 1 divergent;
/// - V_cr1s: after it, the first change that leaves order 1 non-divergent;
/// - V_12: the first change that makes orders 1–2 a flutter pair;
/// - V_12d: after it, the first change that ends that pair;
/// - V_23: after (or at) V_12d, the first change that makes orders 2–3 a
///   flutter pair;
/// - V_12a: after V_12d, orders 1–2 flutter again: the last such change
///   into F f F f (docs/model.md §12), or the first restart if none reaches it;
/// - V_34: the first change that makes orders 3–4 a flutter pair.
///
/// Each label is given at most once. Table 5's V_23 entries for r2 ≥ 0.3
/// repeat V_34; that mapping belongs to the table's reproduction, not here.
pub fn label_events(changes: &[PatternChange]) -> Vec<StabilityEvent> {
    let mut seen: Vec<EventLabel> = Vec::new();
    let mut out = Vec::with_capacity(changes.len());
    for c in changes {
        let (from, to) = (&c.from, &c.to);
        let divergent = |p: &SlotPattern| p.get(0) == Some(Slot::Divergent);
        let starts = |k: usize| !from.flutter_at(k) && to.flutter_at(k);
        let had = |l: EventLabel| seen.contains(&l);
        let ends_12 = had(EventLabel::V12) && from.flutter_at(0) && !to.flutter_at(0);
        // Orders 2–3 may start fluttering in the very change that ends 1–2.
        let after_12d = had(EventLabel::V12d) || ends_12;
        let candidates = [
            (EventLabel::Vcr1, !divergent(from) && divergent(to)),
            (
                EventLabel::Vcr1s,
                had(EventLabel::Vcr1) && divergent(from) && !divergent(to),
            ),
            (EventLabel::V12, starts(0)),
            (EventLabel::V12d, ends_12),
            (EventLabel::V23, after_12d && starts(1)),
            (EventLabel::V34, starts(2)),
        ];
        let labels: Vec<EventLabel> = candidates
            .into_iter()
            .filter(|&(l, cond)| cond && !had(l))
            .map(|(l, _)| l)
            .collect();
        seen.extend(&labels);
        out.push(StabilityEvent {
            change: c.clone(),
            labels,
        });
    }
    // V_12a: orders 1–2 flutter again after V_12d; docs/model.md §12 names the
    // last such change into F f F f, else the first restart.
    if let Some(d) = out
        .iter()
        .position(|e| e.labels.contains(&EventLabel::V12d))
    {
        let restarts: Vec<usize> = (d + 1..out.len())
            .filter(|&i| {
                let c = &out[i].change;
                !c.from.flutter_at(0) && c.to.flutter_at(0)
            })
            .collect();
        let into_ffff = restarts
            .iter()
            .rev()
            .find(|&&i| out[i].change.to.flutter_at(0) && out[i].change.to.flutter_at(2))
            .or(restarts.first());
        if let Some(&i) = into_ffff {
            out[i].labels.push(EventLabel::V12a);
            out[i].labels.sort();
        }
    }
    out
}

/// The Γ_l of `label` in a labelled list, if it occurs.
pub fn find_label(events: &[StabilityEvent], label: EventLabel) -> Option<f64> {
    events
        .iter()
        .find(|e| e.labels.contains(&label))
        .map(|e| e.change.gamma_l)
}
