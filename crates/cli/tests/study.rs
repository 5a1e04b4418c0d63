//! `pipedyn study`: CSV samples in, summary / JSON / CSV out; bad samples
//! are exit 2 with one line naming the row and column, and leave no file.

mod common;

use std::fs;
use std::path::Path;

use common::{assert_bad, json, num, ok, run};

const SAMPLES: &str = "fluid.eps_g,boundary.top.r,boundary.bottom.r,fluid.slip\n\
0.5,0.5,0.5,monette-pettigrew\n\
0.2,0.1,0.9,homogeneous\n\
0.8,1,0,\"zivi\"\n\
0.3,0.7,0.2,smith\n";

fn write(dir: &Path, name: &str, text: &str) -> String {
    let p = dir.join(name);
    fs::write(&p, text).unwrap();
    p.display().to_string()
}

#[test]
fn csv_in_summary_json_and_csv_out() {
    let dir = tempfile::tempdir().unwrap();
    let samples = write(dir.path(), "s.csv", SAMPLES);
    let out = dir.path().join("o.csv");
    let out_s = out.display().to_string();
    let r = ok(&["study", "--samples", &samples, "--out", &out_s, "--quiet"]);
    assert!(
        r.stdout
            .contains("study: 4 samples of fluid.eps_g, boundary.top.r"),
        "{}",
        r.stdout
    );
    assert!(
        r.stdout.contains("divergence        4  1.0000"),
        "{}",
        r.stdout
    );
    assert!(r.stdout.contains("50 % quantile"), "{}", r.stdout);
    assert!(r.stdout.contains("wrote CSV: "), "{}", r.stdout);
    let csv = fs::read_to_string(&out).unwrap();
    let lines: Vec<&str> = csv.lines().collect();
    assert_eq!(
        lines[0],
        "fluid.eps_g,boundary.top.r,boundary.bottom.r,fluid.slip,gamma_l_cr,kind,order,mode,\
         omega_re,omega_im,error_estimate,u_l_cr_m_per_s,message"
    );
    assert_eq!(lines.len(), 5);
    // The paper's row: Γ_l,cr = 6.488936 (Table 1), as `critical` prints it.
    assert!(
        lines[1].starts_with("0.5,0.5,0.5,monette-pettigrew,6.48893"),
        "{}",
        lines[1]
    );
    assert!(lines[3].starts_with("0.8,1,0,zivi,"), "{}", lines[3]);
    assert!(
        lines
            .iter()
            .skip(1)
            .all(|l| l.contains(",divergence,1,1,") && l.ends_with(','))
    );

    let v = json(&["study", "--samples", &samples]);
    assert_eq!(v["command"], "study");
    assert_eq!(v["analysis"], "critical");
    assert_eq!(v["samples"]["keys"][3], "fluid.slip");
    assert_eq!(v["samples"]["rows"][2][3], "zivi");
    assert_eq!(v["kind"].as_array().unwrap().len(), 4);
    assert_eq!(v["summary"]["counts"]["divergence"], 4);
    assert_eq!(v["summary"]["probability"]["divergence"], 1.0);
    assert_eq!(v["files"]["csv"], serde_json::Value::Null);
    // Each sample is `critical` on its case, exactly.
    let c = json(&[
        "critical",
        "--set",
        "fluid.eps_g=0.2",
        "--set",
        "boundary.top.r=0.1",
        "--set",
        "boundary.bottom.r=0.9",
        "--set",
        "fluid.slip=homogeneous",
    ]);
    assert_eq!(v["gamma_l_cr"][1], c["gamma_l_cr"]);
    assert_eq!(v["error_estimate"][1], c["error_estimate"]["gamma_l_cr"]);
    assert_eq!(v["omega_im"][1], c["omega"]["im"]);
    assert_eq!(v["mode"][1], c["mode"]);
    let q = v["summary"]["quantiles"].as_array().unwrap();
    assert!(q.windows(2).all(|w| num(&w[0]) <= num(&w[1])));

    // The first divergence alone, without estimates.
    let v = json(&[
        "study",
        "--samples",
        &samples,
        "--analysis",
        "divergence",
        "--no-estimate",
    ]);
    assert_eq!(v["analysis"], "divergence");
    assert_eq!(v["gamma_max"], 30.0);
    assert_eq!(v["gamma_l_cr"][1], c["gamma_l_divergence"]);
    assert_eq!(v["error_estimate"][0], serde_json::Value::Null);
    assert_eq!(v["order"][0], 0);
}

#[test]
fn a_cantilever_study_flutters() {
    let dir = tempfile::tempdir().unwrap();
    let case = write(
        dir.path(),
        "cantilever.toml",
        "[dimensionless]\nbeta = 0.2\ngamma = 0\n\
         [boundary.top]\nmodel = \"clamped\"\n[boundary.bottom]\nmodel = \"free\"\n\
         [solver]\nmodes = 8\n",
    );
    let samples = write(dir.path(), "s.csv", "dimensionless.beta\n0.2\n0.5\n");
    let v = json(&[
        "study",
        "--case",
        &case,
        "--samples",
        &samples,
        "--gamma-max",
        "15",
        "--no-estimate",
    ]);
    assert_eq!(v["kind"][0], "flutter");
    assert_eq!(v["kind"][1], "flutter");
    assert!(num(&v["omega_re"][0]) > 0.1);
    assert_eq!(v["summary"]["counts"]["flutter"], 2);
}

#[test]
fn a_failed_sample_is_reported_and_exits_3() {
    let dir = tempfile::tempdir().unwrap();
    let case = write(
        dir.path(),
        "c.toml",
        "[dimensionless]\nbeta = 0.3\nbeta_g = 0.1\ngamma = 10\ngas_velocity_ratio = 1\n\
         [boundary.top]\nmodel = \"rotational-spring\"\nr = 0.5\n\
         [boundary.bottom]\nmodel = \"rotational-spring\"\nr = 0.5\n[solver]\nmodes = 6\n",
    );
    let samples = write(
        dir.path(),
        "s.csv",
        "dimensionless.beta,dimensionless.beta_g\n0.3,0.1\n0.6,0.6\n",
    );
    let out = dir.path().join("o.csv").display().to_string();
    let r = run(&[
        "study",
        "--case",
        &case,
        "--samples",
        &samples,
        "--out",
        &out,
        "--no-estimate",
    ]);
    assert_eq!(r.code, 3, "{}", r.stderr);
    assert!(r.stderr.contains("1 of 2 samples failed"), "{}", r.stderr);
    assert!(r.stdout.contains("failed            1"), "{}", r.stdout);
    let csv = fs::read_to_string(&out).unwrap();
    assert!(
        csv.lines().nth(2).unwrap().starts_with("0.6,0.6,,failed,"),
        "{csv}"
    );
}

#[test]
fn bad_samples_exit_2_with_one_line_and_no_file() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("o.csv").display().to_string();
    let bad = |name: &str, text: &str, needle: &str| {
        let f = write(dir.path(), name, text);
        assert_bad(&["study", "--samples", &f, "--out", &out], needle);
        assert!(!Path::new(&out).exists(), "{name}: an output file was left");
    };
    bad(
        "range.csv",
        "fluid.eps_g,boundary.top.r\n0.5,0.5\n1.5,0.3\n",
        "range.csv`: row 2, column `fluid.eps_g`: fluid.eps_g = 1.5 is out of range: must be in [0, 1)",
    );
    bad(
        "text.csv",
        "fluid.eps_g\nabc\n",
        "row 1, column `fluid.eps_g`: fluid.eps_g: must be a number, found a string \"abc\"; fluid.eps_g must be in [0, 1)",
    );
    bad(
        "key.csv",
        "fluid.epsg\n0.5\n",
        "row 1, column `fluid.epsg`: unknown key `fluid.epsg`",
    );
    bad("empty.csv", "", "the file is empty");
    bad("header.csv", "fluid.eps_g\n", "no samples");
    bad(
        "ragged.csv",
        "fluid.eps_g,boundary.top.r\n0.5,0.5\n0.3\n",
        "row 2: 1 value for 2 columns",
    );
    bad(
        "cell.csv",
        "fluid.eps_g,boundary.top.r\n0.5,\n",
        "row 1, column `boundary.top.r`: the value is empty",
    );
    bad(
        "twice.csv",
        "fluid.eps_g,fluid.eps_g\n0.5,0.5\n",
        "column `fluid.eps_g`: the key appears twice",
    );
    bad("slip.csv", "fluid.slip\nfoo\n", "unknown slip model `foo`");
    assert_bad(
        &["study", "--samples", "/nonexistent/s.csv"],
        "cannot read --samples `/nonexistent/s.csv`",
    );
    let good = write(dir.path(), "good.csv", SAMPLES);
    assert_bad(
        &["study", "--samples", &good, "--analysis", "flutter"],
        "expected `critical` or `divergence`",
    );
    assert_bad(
        &["study", "--samples", &good, "--gamma-max", "-1"],
        "--gamma-max",
    );
}
