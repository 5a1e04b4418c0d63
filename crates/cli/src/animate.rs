//! An animated SVG of the deflected pipe hanging from its top.
//!
//! Plain SVG with SMIL: one group per frame (the pipe's centre line and the
//! τ label), each made visible during its own slice of the loop by a
//! discrete `<animate attributeName="visibility">`. A browser plays it with
//! no script; a viewer without SMIL shows the first frame.

use std::fmt::Write as _;

use pipedyn::response::Profile;

/// What to animate.
#[derive(Clone, Debug)]
pub struct Animation<'a> {
    /// Title line (case and Γ_l).
    pub title: &'a str,
    /// Second line (U_l in m/s, initial condition).
    pub subtitle: &'a str,
    /// Positions x/L along the pipe, 0 (top) to 1 (bottom).
    pub x: &'a [f64],
    /// Frames: τ, t in s (if the case has units) and w(x_j, τ) at every
    /// x_j (`pipedyn::response::ResponseReport::frames`).
    pub frames: &'a [Profile],
    /// Display time of one frame, in seconds.
    pub frame_seconds: f64,
}

const WIDTH: f64 = 520.0;
const HEIGHT: f64 = 720.0;
const TOP: f64 = 110.0;
const BOTTOM: f64 = 680.0;
const CENTRE: f64 = 260.0;
/// Half-width of the drawing band for the largest |w|.
const SWING: f64 = 190.0;

fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

/// The SVG text. Deflections are scaled so that the largest |w| over all
/// frames spans ±190 px; the scale is printed.
pub fn animated_svg(a: &Animation<'_>) -> Result<String, String> {
    if a.frames.is_empty() || a.x.len() < 2 {
        return Err("animation needs at least one frame and two points along the pipe".into());
    }
    let peak = a
        .frames
        .iter()
        .flat_map(|p| p.w.iter())
        .fold(0.0_f64, |m, w| m.max(w.abs()));
    if !peak.is_finite() {
        return Err("the deflection is not finite; nothing to animate".into());
    }
    let scale = if peak > 0.0 { SWING / peak } else { 1.0 };
    let n = a.frames.len();
    let dur = a.frame_seconds * n as f64;
    let mut s = String::new();
    let _ = writeln!(
        s,
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{WIDTH}\" height=\"{HEIGHT}\" \
viewBox=\"0 0 {WIDTH} {HEIGHT}\" font-family=\"sans-serif\">"
    );
    let _ = writeln!(s, "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>");
    let _ = writeln!(
        s,
        "<text x=\"{}\" y=\"28\" font-size=\"15\" text-anchor=\"middle\">{}</text>",
        WIDTH / 2.0,
        escape(a.title)
    );
    let _ = writeln!(
        s,
        "<text x=\"{}\" y=\"48\" font-size=\"13\" text-anchor=\"middle\">{}</text>",
        WIDTH / 2.0,
        escape(a.subtitle)
    );
    // The support at the top, the undeflected axis, the scale.
    let _ = writeln!(
        s,
        "<rect x=\"{}\" y=\"{}\" width=\"120\" height=\"10\" fill=\"#888\"/>",
        CENTRE - 60.0,
        TOP - 10.0
    );
    let _ = writeln!(
        s,
        "<line x1=\"{CENTRE}\" y1=\"{TOP}\" x2=\"{CENTRE}\" y2=\"{BOTTOM}\" stroke=\"#bbb\" \
stroke-dasharray=\"6 4\"/>"
    );
    let _ = writeln!(
        s,
        "<text x=\"12\" y=\"{}\" font-size=\"12\" fill=\"#555\">x/L = 0 (top)</text>",
        TOP + 4.0
    );
    let _ = writeln!(
        s,
        "<text x=\"12\" y=\"{}\" font-size=\"12\" fill=\"#555\">x/L = 1</text>",
        BOTTOM + 4.0
    );
    let _ = writeln!(
        s,
        "<text x=\"{}\" y=\"{}\" font-size=\"12\" fill=\"#555\" text-anchor=\"end\">\
deflection drawn at {:.3} × the length scale (max |w| = {:.3e})</text>",
        WIDTH - 12.0,
        HEIGHT - 12.0,
        scale / (BOTTOM - TOP),
        peak
    );
    for (k, p) in a.frames.iter().enumerate() {
        let (tau, w) = (p.tau, &p.w);
        let visible = if k == 0 { "visible" } else { "hidden" };
        let _ = writeln!(s, "<g visibility=\"{visible}\">");
        let _ = write!(
            s,
            "<polyline fill=\"none\" stroke=\"#1f77b4\" stroke-width=\"5\" \
stroke-linejoin=\"round\" points=\""
        );
        for (x, wj) in a.x.iter().zip(w) {
            let px = CENTRE + scale * wj;
            let py = TOP + (BOTTOM - TOP) * x;
            let _ = write!(s, "{px:.2},{py:.2} ");
        }
        let _ = writeln!(s, "\"/>");
        let t = p.t_s.map(|t| format!(", t = {t:.4} s")).unwrap_or_default();
        let _ = writeln!(
            s,
            "<text x=\"{}\" y=\"80\" font-size=\"14\" text-anchor=\"middle\">τ = {tau:.3}{t}</text>",
            WIDTH / 2.0
        );
        if n > 1 {
            let k0 = k as f64 / n as f64;
            let k1 = (k + 1) as f64 / n as f64;
            let _ = writeln!(
                s,
                "<animate attributeName=\"visibility\" values=\"hidden;visible;hidden\" \
keyTimes=\"0;{k0:.6};{k1:.6}\" calcMode=\"discrete\" dur=\"{dur:.3}s\" \
repeatCount=\"indefinite\"/>"
            );
        }
        let _ = writeln!(s, "</g>");
    }
    s.push_str("</svg>\n");
    Ok(s)
}
