//! The animated SVG of `pipedyn response --animate` plays in a real browser:
//! headless Chromium renders it at two animation times and the screenshots
//! differ, while two renderings at the same time are identical (so the
//! difference comes from the animation, not from the renderer).
//!
//! Needs Debian's `chromium` (`apt-get install -y chromium`; `.ci/run`
//! installs it). Without it this test fails and says so: it never skips.

use std::fs;
use std::path::{Path, PathBuf};
use std::process::Command;

fn chromium() -> PathBuf {
    for name in ["chromium", "chromium-browser", "google-chrome"] {
        if let Ok(out) = Command::new("sh")
            .args(["-c", &format!("command -v {name}")])
            .output()
        {
            let path = String::from_utf8_lossy(&out.stdout).trim().to_string();
            if out.status.success() && !path.is_empty() {
                return PathBuf::from(path);
            }
        }
    }
    panic!(
        "headless Chromium is required for this test and was not found: install Debian's \
         `chromium` (apt-get update && apt-get install -y chromium)"
    );
}

/// An HTML page that inlines the SVG, pauses its animations and seeks to
/// `seconds`.
fn page(svg: &str, seconds: f64) -> String {
    format!(
        "<!doctype html><html><body style=\"margin:0\">{svg}<script>\
window.addEventListener('load', () => {{ const s = document.querySelector('svg'); \
s.pauseAnimations(); s.setCurrentTime({seconds}); }});</script></body></html>"
    )
}

fn screenshot(browser: &Path, dir: &Path, svg: &str, seconds: f64, tag: &str) -> Vec<u8> {
    let html = dir.join(format!("page-{tag}.html"));
    let png = dir.join(format!("shot-{tag}.png"));
    fs::write(&html, page(svg, seconds)).unwrap();
    let out = Command::new(browser)
        .args([
            "--headless",
            "--no-sandbox",
            "--disable-gpu",
            "--hide-scrollbars",
            "--window-size=520,720",
            "--virtual-time-budget=3000",
            &format!("--screenshot={}", png.display()),
            &format!("file://{}", html.display()),
        ])
        .output()
        .unwrap_or_else(|e| panic!("headless Chromium ({}) cannot run: {e}", browser.display()));
    assert!(
        out.status.success() && png.exists(),
        "headless Chromium could not take a screenshot (status {:?}): {}",
        out.status.code(),
        String::from_utf8_lossy(&out.stderr)
    );
    fs::read(&png).unwrap()
}

#[test]
fn animated_svg_plays_in_headless_chromium() {
    let browser = chromium();
    let dir = tempfile::tempdir().unwrap();
    let svg_path = dir.path().join("pipe.svg");
    // 40 frames of 0.05 s: τ = 0 … 3.9; at τ ≈ 0 the pipe is straight.
    let out = Command::new(env!("CARGO_BIN_EXE_pipedyn"))
        .args([
            "response",
            "--gamma-l",
            "4",
            "--tau",
            "0:3.9:0.1",
            "--animate",
            svg_path.to_str().unwrap(),
        ])
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let svg = fs::read_to_string(&svg_path).unwrap();
    assert!(svg.contains("<animate") && !svg.contains("<script"));
    assert!(svg.contains("τ = 0.000") && svg.contains("U_l = "));
    let a = screenshot(&browser, dir.path(), &svg, 0.1, "a");
    let a2 = screenshot(&browser, dir.path(), &svg, 0.1, "a2");
    let b = screenshot(&browser, dir.path(), &svg, 1.05, "b");
    assert_eq!(
        a, a2,
        "two renderings at the same time differ: not deterministic"
    );
    assert_ne!(
        a, b,
        "the frames at 0.1 s and 1.05 s render identically: no animation"
    );
}
