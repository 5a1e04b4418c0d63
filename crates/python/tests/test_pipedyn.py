"""The Python package against the command line's JSON, on the same cases.

Source of truth: the `pipedyn` binary built from the same workspace
(PIPEDYN_BIN, default <repo>/target/debug/pipedyn). The package binds the
Rust library directly (no command line, no JSON); every method must agree
with the command's JSON to 1e-12, with every option the command has, and
errors must name the Python argument.
"""

import json
import math
import os
import pathlib
import pickle
import subprocess
import sys
import warnings

import numpy as np
import pytest

import pipedyn

ROOT = pathlib.Path(__file__).resolve().parents[3]
BIN = os.environ.get("PIPEDYN_BIN", str(ROOT / "target" / "debug" / "pipedyn"))
TOL = 1e-12


def cli(*args):
    out = subprocess.run([BIN, *args, "--json"], capture_output=True, text=True, check=True)
    d = json.loads(out.stdout)
    d.pop("command", None)
    d.pop("files", None)
    d.pop("plot", None)  # convergence: the CLI-only path of --plot
    return d


def close(a, b, tol=TOL):
    a = np.asarray(a, dtype=complex)
    b = np.asarray(b, dtype=complex)
    assert a.shape == b.shape, (a.shape, b.shape)
    scale = max(1.0, float(np.nanmax(np.abs(b))) if b.size else 1.0)
    both_nan = np.isnan(a) & np.isnan(b)
    assert np.all(both_nan | (np.abs(a - b) <= tol * scale)), np.nanmax(np.abs(a - b))


def same(got, want, tol=TOL, path="$"):
    """A report (Python objects) equals the command's JSON: numbers to `tol`
    (NaN where JSON has null), everything else exactly."""
    if isinstance(want, dict):
        assert isinstance(got, dict), path
        assert set(got) - {"warnings", "field_x", "field_w"} == set(want), (path, set(got) ^ set(want))
        for k in want:
            same(got[k], want[k], tol, f"{path}.{k}")
    elif isinstance(want, list):
        assert len(got) == len(want), path
        for i, (g, w) in enumerate(zip(got, want)):
            same(g, w, tol, f"{path}[{i}]")
    elif want is None:
        assert got is None or (isinstance(got, float) and math.isnan(got)), (path, got)
    elif isinstance(want, bool) or isinstance(want, str):
        assert got == want, (path, got, want)
    elif isinstance(want, (int, float)):
        assert abs(got - want) <= tol * max(1.0, abs(want)), (path, got, want)
    else:
        assert got == want, path


@pytest.fixture(autouse=True)
def quiet():
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", pipedyn.PipedynWarning)
        yield


CANTILEVER = """dimensionless = { beta = 2.3e-4, gamma = 61.1 }
[boundary.top]
model = "clamped"
[boundary.bottom]
model = "free"
[solver]
modes = 10
"""

GREGORY = """dimensionless = { beta = 0.2, gamma = 0 }
[boundary.top]
model = "clamped"
[boundary.bottom]
model = "free"
[solver]
modes = 20
"""

DAMPED = """dimensionless = { beta = 0.3, gamma = 1 }
[boundary.top]
model = "clamped"
[boundary.bottom]
model = "free"
[[terms]]
model = "internal-damping"
alpha_star = 0.005
[[terms]]
model = "follower-load"
p = 1.0
[solver]
modes = 8
"""


@pytest.fixture
def case_file(tmp_path):
    def write(text, name="case.toml"):
        p = tmp_path / name
        p.write_text(text)
        return str(p)
    return write


def test_readme_command_prints_the_papers_critical_velocity():
    # The README's command, verbatim; Table 1's Γ_l,cr (r1 = r2 = 0.5, ε_g = 0.5).
    cmd = "import pipedyn; print(pipedyn.Case.paper().critical().gamma_l)"
    assert cmd in (ROOT / "README.md").read_text()
    out = subprocess.run([sys.executable, "-c", cmd], capture_output=True, text=True, check=True)
    assert out.stdout == "6.488936\n"
    g = pipedyn.Case.paper().critical().gamma_l
    assert float(g) == cli("critical")["gamma_l_cr"]
    assert repr(g) == repr(float(g)) and type(g + 0.0) is float
    assert f"{g:.12f}" == f"{float(g):.12f}" and f"{g}" == "6.488936"


def test_the_package_has_no_command_line_route():
    # Issue 23: Python binds the library, not the CLI.
    assert not hasattr(pipedyn._pipedyn, "run_json")
    src = (ROOT / "crates" / "python" / "src")
    text = "".join(p.read_text() for p in src.glob("*.rs"))
    assert "argv" not in text and "serde_json" not in text and "pipedyn_cli" not in text


# ---------------------------------------------------------------- every report against its JSON

@pytest.mark.parametrize("args,call", [
    (["critical"], lambda c: c.critical()),
    (["critical", "--gamma-max", "5"], lambda c: c.critical(gamma_max=5)),
    (["critical", "--no-estimate"], lambda c: c.critical(estimate=False)),
    (["modes"], lambda c: c.modes()),
    (["frequencies", "--gamma-l", "4"], lambda c: c.frequencies(4.0)),
    (["frequencies", "--gamma-l", "2.5", "--no-estimate"], lambda c: c.frequencies(2.5, estimate=False)),
    (["events", "--gamma-max", "15"], lambda c: c.events(15.0)),
    (["events", "--gamma-max", "10", "--orders", "3", "--step", "0.1", "--resolution", "1e-6"],
     lambda c: c.events(10.0, orders=3, step=0.1, resolution=1e-6)),
    (["convergence"], lambda c: c.convergence()),
    (["convergence", "--gamma-l", "2", "--modes", "4,6", "--orders", "3"],
     lambda c: c.convergence(2.0, n_w=[4, 6], orders=3)),
    (["compare-slip", "--eps-g", "0.3,0.6"], lambda c: c.compare_slip([0.3, 0.6])),
    (["compare-slip", "--eps-g", "0.4", "--divergence-only", "--gamma-max", "20"],
     lambda c: c.compare_slip([0.4], divergence_only=True, gamma_max=20)),
    (["map", "--x", "boundary.top.r=0,0.5,1", "--y", "boundary.bottom.r=0,0.5"],
     lambda c: c.map(x=("boundary.top.r", [0, 0.5, 1]), y=("boundary.bottom.r", [0, 0.5]))),
    (["map", "--x", "fluid.eps_g=0.3,0.7", "--y", "boundary.bottom.r=0.5", "--divergence-only",
      "--gamma-max", "20"],
     lambda c: c.map(x=("fluid.eps_g", [0.3, 0.7]), y=("boundary.bottom.r", [0.5]),
                     divergence_only=True, gamma_max=20)),
    (["shapes", "--gamma-l", "3", "--orders", "3", "--points", "11"],
     lambda c: c.shapes(3.0, orders=3, points=11)),
    (["response", "--gamma-l", "4", "--tau", "0,0.5,1,2.5", "--at", "0.3"],
     lambda c: c.response(4.0, [0, 0.5, 1, 2.5], at=0.3)),
    (["response", "--gamma-l", "2", "--tau", "0,1", "--w0", "mode:2", "--v0", "zero", "--energy"],
     lambda c: c.response(2.0, [0, 1], w0="mode:2", v0="zero", energy=True)),
    (["response", "--gamma-l", "1", "--tau", "0,0.25", "--v0", "0.5"],
     lambda c: c.response(1.0, [0, 0.25], v0=0.5)),
])
def test_every_report_matches_the_cli_json(args, call):
    got = call(pipedyn.Case.paper()).raw
    same(got, cli(*args))


def test_reports_of_non_gyroscopic_cases_match_the_cli(case_file):
    # The cantilever (flutter), a damped pipe under a follower load.
    for text in (GREGORY, DAMPED):
        path = case_file(text)
        case = pipedyn.Case(path)
        same(case.critical(gamma_max=10).raw, cli("critical", "--case", path, "--gamma-max", "10"))
        same(case.frequencies(2.0).raw, cli("frequencies", "--case", path, "--gamma-l", "2"))
        same(case.shapes(1.0).raw, cli("shapes", "--case", path, "--gamma-l", "1"))
        same(case.events(8.0).raw, cli("events", "--case", path, "--gamma-max", "8"))


def test_summary_lists_terms_and_the_pipe_length():
    # Issue 23: the case summary shows each [[terms]] entry and L.
    s = pipedyn.Case(toml=DAMPED).summary()
    assert [t["name"] for t in s["terms"]] == ["internal-damping", "follower-load"]
    assert s["terms"][1]["describe"] == "follower-load (p = 1)"
    assert pipedyn.Case.paper().summary()["length_m"] == cli("modes")["case"]["length_m"] > 0


def test_sweep_matches_the_cli():
    g = np.linspace(0, 15, 31)
    d = cli("sweep", "--gamma-l", ",".join(repr(float(x)) for x in g), "--no-events")
    got = pipedyn.Case.paper().sweep(g, orders=4)
    assert got.shape == (31, 4) and got.omega.dtype == np.complex128
    pts = d["points"]
    close(got.omega, [[complex(o["re"], o["im"]) for o in p["orders"]] for p in pts])
    close(got.error, [[o["error_estimate"] for o in p["orders"]] for p in pts])
    close(got.re_hz, [[o["re_hz"] for o in p["orders"]] for p in pts])
    close(got.im_per_s, [[o["im_per_s"] for o in p["orders"]] for p in pts])
    close(got.u_l_m_per_s, [p["u_l_m_per_s"] for p in pts])
    assert list(got.pattern) == [p["pattern"] for p in pts]
    assert got.slot.tolist() == [[o["slot"] for o in p["orders"]] for p in pts]
    assert got.branch.tolist() == [[o["branch"] or 0 for o in p["orders"]] for p in pts]
    close(got.mode_omega[:, 0], [complex(p["modes"][0]["re"], p["modes"][0]["im"]) for p in pts])
    assert np.all(got.error > 0) and np.all(got.error < 1e-1)


def test_sweep_events_and_no_estimate_match_the_cli():
    g = np.linspace(0, 10, 21)
    d = cli("sweep", "--gamma-l", "0:10:0.5", "--orders", "3", "--no-estimate")
    got = pipedyn.Case.paper().sweep(g, orders=3, events=True, estimate=False)
    assert np.isnan(got.error).all()
    assert len(got.events) == len(d["events"]) > 0
    for e, ref in zip(got.events, d["events"]):
        same(e.raw, ref)


def test_sweep_of_1500_points_has_every_point():
    # The speed of this sweep is measured in docs/benchmarks.md, not here.
    out = pipedyn.Case.paper().sweep(np.linspace(0, 15, 1500), estimate=False)
    assert out.shape == (1500, 4) and np.all(np.isfinite(out.omega))
    assert out.omega.flags.writeable


def test_map_of_a_cantilever_gives_kind_and_omega_with_masks(case_file):
    # Païdoussis 1970 (J. Mech. Eng. Sci. 12): the hanging cantilever conveying
    # air, β = 2.3e-4, γ = 61.1, flutters at Γ = 6.15, ω = 21.3, in its second mode.
    case = pipedyn.Case(toml=CANTILEVER)
    got = case.map(x=("dimensionless.beta", [2.3e-4, 0.9]), y=("dimensionless.beta_g", [0.0, 0.2]),
                   gamma_max=10)
    path = case_file(CANTILEVER)
    r = subprocess.run([BIN, "map", "--case", path, "--x", "dimensionless.beta=2.3e-4,0.9",
                        "--y", "dimensionless.beta_g=0,0.2", "--gamma-max", "10", "--json"],
                       capture_output=True, text=True)
    assert r.returncode == 3, r.stderr
    d = json.loads(r.stdout)
    assert got.kind.tolist() == [["flutter", "stable"], ["flutter", "failed"]]
    assert got.failed.tolist() == [[False, False], [False, True]]
    assert "dimensionless.beta + dimensionless.beta_g" in got.errors[1, 1]
    p = d["points"][0]
    close(got.gamma_l[0, 0], p["gamma_l_cr"])
    close(got.omega[0, 0], complex(p["omega"]["re"], p["omega"]["im"]))
    assert got.mode[0, 0] == p["mode"] == 2
    close(got.error[0, 0], p["error_estimate"])
    assert abs(got.gamma_l[0, 0] - 6.15) <= 0.05 and abs(got.omega[0, 0].real - 21.3) <= 0.5


def test_curve_matches_the_cli():
    args = ["--set", "solver.modes=6"]
    case = pipedyn.Case.paper().set("solver.modes", 6)
    got = case.curve("fluid.eps_g", [0.2, 0.5], gamma_max=10)
    want = cli("curve", "--x", "fluid.eps_g=0.2,0.5", "--gamma-max", "10", *args)["changes"]
    assert got.shape == (len(want),) and len(want) >= 2
    assert list(got["transition"]) == [c["transition"] for c in want]
    assert list(got["kind"]) == [c["kind"] for c in want]
    close(got["gamma_l"], [c["gamma_l"] for c in want])
    close(got["error"], [c["error_estimate"] for c in want])
    close(got["re_omega"] + 1j * got["im_omega"],
          [complex(c["omega"]["re"], c["omega"]["im"]) for c in want])
    fixed = case.curve("fluid.eps_g", [0.0, 0.5, 0.9], gamma_l=6.5, resolution=1e-7)
    want = cli("curve", "--x", "fluid.eps_g=0,0.5,0.9", "--gamma-l", "6.5", "--resolution",
               "1e-7", *args)["changes"]
    close(fixed["value"], [c["value"] for c in want])
    assert np.all(fixed["gamma_l"] == 6.5)
    with pytest.raises(ValueError, match="gamma_max"):
        case.curve("fluid.eps_g", [0.2], gamma_max=10, gamma_l=2)


def test_response_field_and_samples_match_the_cli(case_file, tmp_path):
    d = cli("response", "--gamma-l", "3", "--tau", "0,0.5", "--field", str(tmp_path / "f.csv"),
            "--points", "5")
    got = pipedyn.Case.paper().response(3.0, [0, 0.5], field=True, points=5)
    same(got.raw, d)
    rows = (tmp_path / "f.csv").read_text().strip().splitlines()[1:]
    # The field file: one row per (τ, x); the arrays (τ, x).
    vals = [float(r.split(",")[-1]) for r in rows]
    close(got.field_w.ravel(), vals)
    assert got.field_x.tolist() == [0.0, 0.25, 0.5, 0.75, 1.0]
    # Samples as a pair of arrays equal the same samples in a CSV file.
    x = np.linspace(0, 1, 11)
    path = case_file("x,v0\n" + "\n".join(f"{float(a)!r},{math.sin(math.pi * float(a))!r}" for a in x) + "\n", "v0.csv")
    a = pipedyn.Case.paper().response(2.0, [0.5, 1.0], v0=(x, np.sin(np.pi * x)))
    b = pipedyn.Case.paper().response(2.0, [0.5, 1.0], v0=path)
    close(a.w, b.w)
    assert a.raw["initial"]["v0_shape"] == b.raw["initial"]["v0_shape"]


def test_reproduce_matches_the_cli():
    d = cli("reproduce", "--no-figures")
    t = pipedyn.reproduce()
    assert t.within_tolerance is True
    same(t.table1, d["table1"]["rows"])
    same(t.table2, d["table2"]["rows"])
    same(t.table5, d["table5"]["rows"])


def test_plugins_match_the_cli():
    d = cli("plugins")
    p = pipedyn.plugins()
    for kind in ("boundary", "slip", "terms"):
        assert p.names(kind) == [e["name"] for e in d[kind]]
    same(p.raw, d)


# ---------------------------------------------------------------- parameter studies

def test_study_equals_critical_sample_by_sample():
    s = pipedyn.sampling
    samples = s.draw(12, {
        "fluid.eps_g": s.Uniform(0.1, 0.9),
        "boundary.top.r": s.Uniform(0.0, 1.0),
        "fluid.slip": s.Choice(["monette-pettigrew", "homogeneous", "zivi", "smith"]),
    }, seed=7)
    case = pipedyn.Case.paper()
    st = case.study(samples)
    assert len(st) == 12 and st.kind.dtype.kind == "U"
    for i in range(12):
        c = case.with_(**{k: (v[i].item() if hasattr(v[i], "item") else v[i])
                          for k, v in samples.items()}).critical()
        assert st.gamma_l[i] == float(c.gamma_l) and st.kind[i] == c.kind
        assert st.error[i] == c.error["gamma_l_cr"]
    # Chunked and joined is identical.
    parts = [case.study({k: v[a:b] for k, v in samples.items()}) for a, b in ((0, 5), (5, 12))]
    assert pipedyn.Study.concat(parts).equals(st)
    q = st.quantiles((0.5,))
    assert q[0.5] == float(np.quantile(st.gamma_l[np.isfinite(st.gamma_l)], 0.5))
    assert abs(sum(st.probabilities().values()) - 1) < 1e-15


def test_study_bad_input_names_the_argument():
    case = pipedyn.Case.paper()
    with pytest.raises(ValueError, match=r"samples\['fluid.eps_g'\] must be a 1-D array"):
        case.study({"fluid.eps_g": np.ones((2, 2))})
    with pytest.raises(ValueError, match="one value per sample"):
        case.study({"fluid.eps_g": [0.2, 0.3], "boundary.top.r": [0.5]})
    with pytest.raises(ValueError, match="analysis"):
        case.study({"fluid.eps_g": [0.2]}, analysis="nonsense")
    with pytest.raises(ValueError, match="nonsense"):
        case.study({"nonsense.key": [0.2]})


def test_sampling_is_reproducible():
    s = pipedyn.sampling
    spec = {"a": s.Normal(1.0, 0.1), "b": s.LogNormal(2.0, 0.2), "c": s.Choice(["x", "y"])}
    a, b = s.draw(50, spec, seed=3), s.draw(50, spec, seed=3)
    assert all(np.array_equal(a[k], b[k]) for k in spec)
    assert np.all(a["b"] > 0) and set(a["c"]) <= {"x", "y"}
    with pytest.raises(ValueError, match="n must be"):
        s.draw(0, spec)


# ---------------------------------------------------------------- the case object

def test_case_is_immutable_comparable_and_picklable(case_file):
    base = pipedyn.Case.paper()
    other = base.with_(**{"fluid.eps_g": 0.9})
    assert base != other and base == pipedyn.Case() and hash(base) == hash(pipedyn.Case())
    assert base.critical().gamma_l != other.critical().gamma_l
    assert pickle.loads(pickle.dumps(other)) == other
    text = (ROOT / "fixtures" / "fu2025.toml").read_text()
    assert pipedyn.Case(toml=text) == pipedyn.Case(case_file(text)) == base
    assert pipedyn.Case(overrides={"fluid.eps_g": 0.9}) == other
    assert other.overrides == (("fluid.eps_g", "0.9"),)


def test_bad_input_raises_value_error_naming_the_argument():
    case = pipedyn.Case.paper()
    cases = [
        (lambda: case.sweep([1.0], orders=20), r"^orders = 20 is out of range"),
        (lambda: case.sweep(np.ones((2, 3))), r"^gamma_l must be a 1-D array, not shape \(2, 3\)"),
        (lambda: case.sweep([0.0, -1.0]), r"^gamma_l\[1\] = -1 is out of range"),
        (lambda: case.sweep([1.0, float("nan")]), r"^gamma_l\[1\] = NaN is out of range"),
        (lambda: case.sweep([]), r"^gamma_l has 0 values"),
        (lambda: case.sweep(["a"]), r"^gamma_l must hold real numbers"),
        (lambda: case.frequencies(np.array([1.0, 2.0])), r"^gamma_l must be a single real number"),
        (lambda: case.frequencies(-1.0), r"^gamma_l = -1 is out of range"),
        (lambda: case.response(4.0, [0.0], at=2), r"^at = 2 is out of range"),
        (lambda: case.response(4.0, [-1.0]), r"^tau\[0\] = -1"),
        (lambda: case.critical(gamma_max=0), r"^gamma_max = 0 is out of range"),
        (lambda: case.critical(gamma_max="x"), r"^gamma_max must be a single real number"),
        (lambda: case.events(orders=2.5), r"^orders must be an integer"),
        (lambda: case.map(x={"boundary.top.r": [0.1]}, y=("boundary.bottom.r", [0.5])),
         r"^x must be a pair"),
        (lambda: case.convergence(n_w=[0, 6]), r"^n_w\[0\] = 0 is out of range"),
        (lambda: case.compare_slip([1.5]), r"^eps_g\[0\] = 1.5 is out of range"),
        (lambda: case.with_(**{"fluid.eps_g": [1, 2]}), r"fluid.eps_g must be a bool"),
        (lambda: case.with_(**{"fluid.eps_g": 1.5}), r"fluid.eps_g"),
        (lambda: case.with_(nonsense=1), r"nonsense"),
        (lambda: pipedyn.Case.from_toml("this is = not [ toml"), r"."),
        (lambda: pipedyn.Case(path=3), r"^path must be a str"),
        (lambda: case.response(1.0, [0.0], v0=(np.linspace(0.1, 1, 5), np.zeros(5))), r"^v0"),
    ]
    for call, pattern in cases:
        with pytest.raises(ValueError, match=pattern) as e:
            call()
        assert "\n" not in str(e.value), str(e.value)


def test_cli_exit_code_and_python_exception_agree():
    r = subprocess.run([BIN, "critical", "--set", "solver.modes=0"], capture_output=True, text=True)
    assert r.returncode == 2
    with pytest.raises(ValueError) as e:
        pipedyn.Case.paper().with_(**{"solver.modes": 0})
    assert str(e.value) in r.stderr


def test_warnings_are_python_warnings():
    with warnings.catch_warnings(record=True) as w:
        warnings.simplefilter("always")
        pipedyn.Case.paper().frequencies(4.0)
    assert any(issubclass(x.category, pipedyn.PipedynWarning) and "solver.tolerance" in str(x.message)
               for x in w)


def test_sweep_agrees_with_an_independent_numpy_implementation():
    # Source: benches/baseline/sweep_numpy.py, the model of docs/model.md
    # §2-§8 written again in NumPy (own root finder, own quadrature,
    # numpy.linalg.eigvals on the companion matrix, own classification).
    sys.path.insert(0, str(ROOT / "benches" / "baseline"))
    import sweep_numpy

    g = np.linspace(0, 15, 61)
    close(pipedyn.Case.paper().sweep(g, estimate=False).omega, sweep_numpy.sweep(g), tol=1e-10)


def test_cantilever_damping_reaches_python_as_computed():
    # Gregory & Païdoussis (1966), β = 0.2, γ = 0: below the flutter onset
    # (5.59) every branch is damped by the discharge end's Coriolis force,
    # never rounded to 0. Im ω of modes 1, 2 at Γ_l = 4: 4.7552, 2.5258 (the
    # collocation check of crates/cli/tests/roots_as_computed.rs).
    case = pipedyn.Case.from_toml(GREGORY)
    w = case.sweep([4.0], orders=2).omega[0]
    assert abs(w[0].imag - 4.7552) < 1e-3 and abs(w[1].imag - 2.5258) < 1e-3
    assert abs(case.frequencies(4.0).omega[0].imag - 4.7552) < 1e-3
    c = case.critical(gamma_max=8)
    assert c.kind == "flutter" and c.mode == 2 and abs(c.gamma_l - 5.59) < 0.01


def test_study_divergence_analysis_names_every_kind_in_full():
    # The first det K = 0 of each sample is `critical`'s first divergence;
    # below it (gamma_max = 1) the kind is "no_divergence", never truncated.
    case = pipedyn.Case.paper()
    st = case.study({"fluid.eps_g": [0.3, 0.7]}, analysis="divergence")
    for i, eps in enumerate((0.3, 0.7)):
        want = case.with_(**{"fluid.eps_g": eps}).critical().gamma_l_divergence
        assert st.gamma_l[i] == want and st.kind[i] == "divergence"
    low = case.study({"fluid.eps_g": [0.3]}, analysis="divergence", gamma_max=1.0)
    assert low.kind.tolist() == ["no_divergence"] and np.isnan(low.gamma_l[0])
    assert low.probabilities()["no_divergence"] == 1.0
