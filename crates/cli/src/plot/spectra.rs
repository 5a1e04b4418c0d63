//! The figures of a sweep: Re ω and Im ω against Γ_l (the paper's
//! Figures 5–14) and the Argand diagram, one curve per mode (branch).

use pipedyn::paper::StabilityEvent;
use pipedyn::stability::ComplexFrequency;
use pipedyn::sweep::SweepData;

use super::{Panel, Secondary, Series, Style, VLine, figure, order_color};
use crate::common::{CliError, Units};

/// The legend name of order `k` (0-based): `1st order`, `2nd order`, …,
/// `11th order`, `21st order`.
pub fn order_name(k: usize) -> String {
    let n = k + 1;
    let suffix = match (n % 10, n % 100) {
        (_, 11..=13) => "th",
        (1, _) => "st",
        (2, _) => "nd",
        (3, _) => "rd",
        _ => "th",
    };
    format!("{n}{suffix} order")
}

/// What the curves of a frequency figure follow.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Curves {
    /// One curve per order (rank at each Γ_l): the paper's Figures 5–14,
    /// drawn as the paper draws them.
    Orders,
    /// One curve per mode (branch followed from the first point): a curve
    /// keeps its colour through every crossing of the orders.
    Modes,
}

/// The two panels of a Figure 5–14-like plot.
pub fn frequency_panels(
    data: &SweepData,
    events: &[StabilityEvent],
    units: &Units,
    curves: Curves,
) -> [Panel; 2] {
    let mut re = Vec::new();
    let mut im = Vec::new();
    for m in 0..data.k {
        let pick = |f: fn(ComplexFrequency) -> f64| -> Vec<(f64, f64)> {
            data.gamma
                .iter()
                .enumerate()
                .map(|(i, &g)| {
                    let w = match curves {
                        Curves::Modes => data.modes[i].get(m).copied().flatten().map(|(w, _)| w),
                        Curves::Orders => data.points[i]
                            .as_ref()
                            .ok()
                            .and_then(|o| o.get(m))
                            .map(|o| o.omega),
                    };
                    (g, w.map_or(f64::NAN, f))
                })
                .collect()
        };
        let name = match curves {
            Curves::Modes => mode_name(m),
            Curves::Orders => order_name(m),
        };
        re.push(Series {
            name: name.clone(),
            color: order_color(m),
            style: Style::Line,
            points: pick(|w| w.re),
        });
        im.push(Series {
            name,
            color: order_color(m),
            style: Style::Line,
            points: pick(|w| w.im),
        });
    }
    let (lo, hi) = (
        data.gamma.first().copied().unwrap_or(0.0),
        data.gamma.last().copied().unwrap_or(1.0),
    );
    let vlines: Vec<VLine> = events
        .iter()
        .map(|e| VLine {
            x: e.change.gamma_l,
            label: e
                .labels
                .iter()
                .map(|l| l.name())
                .collect::<Vec<_>>()
                .join(", "),
        })
        .collect();
    let top = units.u_per_gamma().map(|f| Secondary {
        label: "U_l (m/s)".into(),
        factor: f,
    });
    let x_label = "Γ_l, dimensionless liquid velocity (–)".to_string();
    let x_range = (hi > lo).then_some((lo, hi));
    [
        Panel {
            caption: "(a) real part".into(),
            x_label: x_label.clone(),
            y_label: "Re ω (–)".into(),
            series: re,
            vlines: vlines.clone(),
            label_vlines: true,
            top: top.clone(),
            right: units.hz(1.0).map(|f| Secondary {
                label: "Re ω (Hz)".into(),
                factor: f,
            }),
            x_range,
            y_range: None,
        },
        Panel {
            caption: "(b) imaginary part (Im ω < 0: growth)".into(),
            x_label,
            y_label: "Im ω (–)".into(),
            series: im,
            vlines,
            label_vlines: false,
            top,
            right: units.per_s(1.0).map(|f| Secondary {
                label: "Im ω (1/s)".into(),
                factor: f,
            }),
            x_range,
            y_range: None,
        },
    ]
}

/// A Figure 5–14-like SVG.
pub fn frequency_figure(
    title: &str,
    data: &SweepData,
    events: &[StabilityEvent],
    units: &Units,
    curves: Curves,
) -> Result<String, CliError> {
    figure(
        title,
        &frequency_panels(data, events, units, curves),
        1000,
        470,
    )
    .map_err(CliError::Compute)
}

/// The legend name of mode `m` (0-based): `mode 1`, `mode 2`, ….
pub fn mode_name(m: usize) -> String {
    format!("mode {}", m + 1)
}

/// An Argand diagram (Im ω against Re ω along the sweep) in the style of
/// Païdoussis's figures: one line per mode (branch), with a dot where Γ_l
/// passes each whole number.
pub fn argand_figure(title: &str, data: &SweepData, units: &Units) -> Result<String, CliError> {
    let mut series = Vec::new();
    for m in 0..data.k {
        let path: Vec<(f64, f64, f64)> = data
            .gamma
            .iter()
            .zip(&data.modes)
            .map(|(&g, p)| match p.get(m).copied().flatten() {
                Some((w, _)) => (g, w.re, w.im),
                None => (g, f64::NAN, f64::NAN),
            })
            .collect();
        series.push(Series {
            name: mode_name(m),
            color: order_color(m),
            style: Style::Line,
            points: path.iter().map(|&(_, x, y)| (x, y)).collect(),
        });
        // The first point at or past each whole Γ_l.
        let mut marks = Vec::new();
        let mut next = path.first().map_or(0.0, |p| p.0.ceil());
        for &(g, x, y) in &path {
            if g >= next {
                marks.push((x, y));
                next = g.floor() + 1.0;
            }
        }
        series.push(Series {
            name: String::new(),
            color: order_color(m),
            style: Style::Points,
            points: marks,
        });
    }
    let panel = Panel {
        caption: format!(
            "Γ_l from {} to {} (dots: Γ_l = 0, 1, 2, …)",
            data.gamma.first().copied().unwrap_or(0.0),
            data.gamma.last().copied().unwrap_or(0.0)
        ),
        x_label: "Re ω (–)".into(),
        y_label: "Im ω (–)  (< 0: growth)".into(),
        series,
        top: units.hz(1.0).map(|f| Secondary {
            label: "Re ω (Hz)".into(),
            factor: f,
        }),
        right: units.per_s(1.0).map(|f| Secondary {
            label: "Im ω (1/s)".into(),
            factor: f,
        }),
        ..Default::default()
    };
    figure(title, &[panel], 1000, 720).map_err(CliError::Compute)
}
