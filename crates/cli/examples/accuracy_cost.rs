//! Accuracy against cost of GITT and Chebyshev collocation (issue 11):
//! writes docs/figures/accuracy-cost.svg and prints the Markdown table of
//! docs/benchmarks-by-hand.md § "Accuracy against cost".
//!
//! `cargo run --release -p pipedyn-cli --example accuracy_cost`
//!
//! For each case (the default case and CC, ε_g = 0.5) and each
//! discretization (GITT N_W = 4 … 40, collocation 16 … 64 points) it times
//! the whole computation from the parsed case (basis or nodes, assembly,
//! Γ_l,cr, and the lowest four orders at Γ_l = 4; best of 5 runs) and
//! measures the error against collocation with 44 points (past ~48 points rounding grows, docs/model.md §15): max of
//! |ΔΓ_l,cr| and max |Δω| over the four orders.

use pipedyn::Case;
use pipedyn::accuracy::{Discretization, max_order_error};
use plotters::prelude::*;
use std::time::Instant;

struct Point {
    method: &'static str,
    size: usize,
    seconds: f64,
    error: f64,
}

fn run(case: &Case) -> (Option<f64>, Vec<pipedyn::stability::OrderFrequency>, f64) {
    let mut best = f64::INFINITY;
    let mut out = None;
    for _ in 0..5 {
        let t = Instant::now();
        let d = Discretization::of(case).expect("valid case");
        let cr = d.critical_gamma(30.0).expect("critical");
        let o = d.orders(4.0, 4).expect("orders");
        best = best.min(t.elapsed().as_secs_f64());
        out = Some((cr, o));
    }
    let (cr, o) = out.expect("ran");
    (cr, o, best)
}

fn main() {
    let base = Case::default_case();
    let cases = [
        ("default (r1 = r2 = 0.5)", base.clone()),
        (
            "CC",
            base.with_overrides(&[
                ("boundary.top.r".into(), "1".into()),
                ("boundary.bottom.r".into(), "1".into()),
            ])
            .expect("CC"),
        ),
    ];
    let mut all: Vec<(&str, Vec<Point>)> = Vec::new();
    println!("| case | method | size | time (ms) | error |\n|---|---|---:|---:|---:|");
    for (name, case) in &cases {
        let reference = case
            .with_overrides(&[
                ("solver.method".into(), "collocation".into()),
                ("solver.points".into(), "44".into()),
            ])
            .expect("reference");
        let (rcr, ro, _) = run(&reference);
        let rcr = rcr.expect("divergence");
        let mut pts = Vec::new();
        for n in (4..=40).step_by(2) {
            let c = case
                .with_override("solver.modes", &n.to_string())
                .expect("N_W");
            let (cr, o, s) = run(&c);
            let e = (cr.expect("divergence") - rcr)
                .abs()
                .max(max_order_error(&o, &ro));
            pts.push(Point {
                method: "GITT",
                size: n,
                seconds: s,
                error: e,
            });
        }
        for p in (16..=64).step_by(4) {
            let c = case
                .with_overrides(&[
                    ("solver.method".into(), "collocation".into()),
                    ("solver.points".into(), p.to_string()),
                ])
                .expect("points");
            let (cr, o, s) = run(&c);
            let e = (cr.expect("divergence") - rcr)
                .abs()
                .max(max_order_error(&o, &ro));
            pts.push(Point {
                method: "collocation",
                size: p,
                seconds: s,
                error: e,
            });
        }
        for p in &pts {
            println!(
                "| {name} | {} | {} | {:.3} | {:.2e} |",
                p.method,
                p.size,
                1e3 * p.seconds,
                p.error
            );
        }
        all.push((name, pts));
    }
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../docs/figures/accuracy-cost.svg");
    let root = SVGBackend::new(&path, (900, 600)).into_drawing_area();
    root.fill(&WHITE).expect("fill");
    let floor = 1e-14_f64;
    let lg = |v: f64| v.max(floor).log10();
    let (mut x0, mut x1) = (f64::INFINITY, f64::NEG_INFINITY);
    for (_, pts) in &all {
        for p in pts {
            x0 = x0.min(lg(1e3 * p.seconds));
            x1 = x1.max(lg(1e3 * p.seconds));
        }
    }
    let mut chart = ChartBuilder::on(&root)
        .caption(
            "Error against cost: GITT (N_W = 4…40) and collocation (16…64 points)",
            ("sans-serif", 20),
        )
        .margin(15)
        .x_label_area_size(45)
        .y_label_area_size(60)
        .build_cartesian_2d((x0 - 0.1)..(x1 + 0.1), -14.5..0.0)
        .expect("chart");
    chart
        .configure_mesh()
        .x_desc("log10 time per evaluation (ms): Γ_l,cr + 4 orders at Γ_l = 4")
        .y_desc("log10 error (max |ΔΓ_l,cr|, |Δω|)")
        .draw()
        .expect("mesh");
    let colors = [RGBColor(31, 119, 180), RGBColor(214, 39, 40)];
    for (ci, (name, pts)) in all.iter().enumerate() {
        for (mi, method) in ["GITT", "collocation"].iter().enumerate() {
            let line: Vec<(f64, f64)> = pts
                .iter()
                .filter(|p| p.method == *method)
                .map(|p| (lg(1e3 * p.seconds), lg(p.error)))
                .collect();
            let color = colors[ci];
            let style = if mi == 0 {
                color.stroke_width(2)
            } else {
                color.mix(0.6).stroke_width(2)
            };
            chart
                .draw_series(LineSeries::new(line.clone(), style))
                .expect("line")
                .label(format!("{name}, {method}"))
                .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], style));
            if mi == 0 {
                chart
                    .draw_series(line.iter().map(|&p| Circle::new(p, 3, color.filled())))
                    .expect("pts");
            } else {
                chart
                    .draw_series(
                        line.iter()
                            .map(|&p| TriangleMarker::new(p, 4, color.filled())),
                    )
                    .expect("pts");
            }
        }
    }
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK)
        .draw()
        .expect("legend");
    root.present().expect("write svg");
    eprintln!("wrote {}", path.display());
}
