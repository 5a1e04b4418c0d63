"""The Python package against the command line's JSON, on the same cases.

Source of truth: the `pipedyn` binary built from the same workspace
(PIPEDYN_BIN, default <repo>/target/debug/pipedyn). Every method must agree
with it to 1e-12, and errors must carry its one-line message.
"""

import json
import math
import os
import pathlib
import subprocess
import sys

import numpy as np
import pytest

import pipedyn

ROOT = pathlib.Path(__file__).resolve().parents[3]
BIN = os.environ.get("PIPEDYN_BIN", str(ROOT / "target" / "debug" / "pipedyn"))
TOL = 1e-12


def cli(*args):
    out = subprocess.run([BIN, *args, "--json"], capture_output=True, text=True, check=True)
    return json.loads(out.stdout)


def close(a, b, tol=TOL):
    a = np.asarray(a, dtype=complex)
    b = np.asarray(b, dtype=complex)
    assert a.shape == b.shape, (a.shape, b.shape)
    scale = max(1.0, float(np.max(np.abs(b))) if b.size else 1.0)
    assert np.all(np.abs(a - b) <= tol * scale), np.max(np.abs(a - b))


def test_readme_command_prints_the_papers_critical_velocity():
    # The acceptance command of issue 14, verbatim from the README; the
    # value is Table 1's Γ_l,cr (r1 = r2 = 0.5, ε_g = 0.5) as the CLI prints it.
    cmd = "import pipedyn; print(pipedyn.Case.paper().critical().gamma_l)"
    assert cmd in (ROOT / "README.md").read_text()
    out = subprocess.run([sys.executable, "-c", cmd], capture_output=True, text=True, check=True)
    assert out.stdout == "6.488936\n"
    # The printed form is 6 decimals; the value is the CLI's full double.
    g = pipedyn.Case.paper().critical().gamma_l
    assert float(g) == cli("critical")["gamma_l_cr"]
    assert repr(g) == repr(float(g)) and type(g + 0.0) is float
    assert f"{g:.12f}" == f"{float(g):.12f}" and f"{g}" == "6.488936"


def test_modes_match_the_cli():
    close(pipedyn.Case.paper().modes(), cli("modes")["mu"])


def test_frequencies_match_the_cli():
    d = cli("frequencies", "--gamma-l", "4")
    got = pipedyn.Case.paper().frequencies(4.0)
    assert got.dtype == np.complex128
    close(got, [complex(w["re"], w["im"]) for w in d["omega"]])


def test_critical_matches_the_cli_with_overrides():
    case = pipedyn.Case.paper().with_(**{"fluid.eps_g": 0.9})
    d = cli("critical", "--set", "fluid.eps_g=0.9")
    cr = case.critical()
    assert abs(cr.gamma_l - d["gamma_l_cr"]) <= TOL
    assert abs(cr.u_l_m_per_s - d["u_l_cr_m_per_s"]) <= TOL
    if "kind" in d:
        assert cr.kind == d["kind"] and cr.order == d["order"]


def test_events_match_the_cli():
    d = cli("events", "--gamma-max", "15")
    got = pipedyn.Case.paper().events(15.0)
    assert len(got) == len(d["events"]) > 0
    for e, ref in zip(got, d["events"]):
        assert abs(e.gamma_l - ref["gamma_l"]) <= TOL
        assert (e.from_, e.to, e.label) == (ref["from"], ref["to"], ref["label"])


def test_sweep_matches_the_cli():
    g = np.linspace(0, 15, 31)
    d = cli("sweep", "--gamma-l", ",".join(repr(float(x)) for x in g), "--no-events")
    got = pipedyn.Case.paper().sweep(g, orders=4)
    assert got.shape == (31, 4)
    ref = [[complex(o["re"], o["im"]) for o in p["orders"]] for p in d["points"]]
    close(got, ref)


def test_sweep_error_estimates_match_the_cli():
    # Issue 22: every number carries its error, in Python too; the numbers
    # of `sweep --json`'s points[i].orders[j].error_estimate.
    g = np.linspace(0, 6, 7)
    d = cli("sweep", "--gamma-l", ",".join(repr(float(x)) for x in g), "--no-events")
    omega, err = pipedyn.Case.paper().sweep(g, orders=4, error_estimate=True)
    assert omega.shape == err.shape == (7, 4)
    ref = [[o["error_estimate"] for o in p["orders"]] for p in d["points"]]
    close(err, ref)
    assert np.all(err > 0) and np.all(err < 1e-2)


def test_map_matches_the_cli_row_per_y():
    xs, ys = [0.0, 0.5, 1.0], [0.0, 0.5]
    d = cli("map", "--x", "boundary.top.r=0,0.5,1", "--y", "boundary.bottom.r=0,0.5")
    got = pipedyn.Case.paper().map(x=("boundary.top.r", xs), y=("boundary.bottom.r", ys))
    assert got.shape == (2, 3) and got.gamma_l.shape == (2, 3)
    close(got.gamma_l, d["gamma_l_cr"])
    # The paper's pinned-spring pipe: the first instability is its first
    # divergence (order 1, ω ≈ 0 at onset), the same Γ_l,cr as divergence_only.
    assert (got.kind == "divergence").all() and (got.order == 1).all()
    assert np.all(np.abs(got.omega) < 1e-3)
    div = pipedyn.Case.paper().map(x=("boundary.top.r", xs), y=("boundary.bottom.r", ys),
                                   divergence_only=True)
    d_div = cli("map", "--x", "boundary.top.r=0,0.5,1", "--y", "boundary.bottom.r=0,0.5",
                "--divergence-only")
    close(div.gamma_l, d_div["gamma_l_cr"])
    assert np.all(np.abs(div.gamma_l - got.gamma_l) < 1e-9)
    assert (div.kind == "divergence").all() and np.isnan(div.omega).all()


# A hanging cantilever (clamped top, free bottom) conveying air, one phase:
# Païdoussis 1970, J. Mech. Eng. Sci. 12, β = 2.3e-4, γ = 61.1.
CANTILEVER = """dimensionless = { beta = 2.3e-4, gamma = 61.1 }
[boundary.top]
model = "clamped"
[boundary.bottom]
model = "free"
[solver]
modes = 10
"""


def test_map_of_a_cantilever_gives_kind_and_omega_with_masks(tmp_path):
    # β = 0.9 is stable up to Γ_l = 10; β + β_g = 1.1 is refused only in
    # combination (a failed cell, never "stable").
    case = pipedyn.Case.from_toml(CANTILEVER)
    got = case.map(x=("dimensionless.beta", [2.3e-4, 0.9]), y=("dimensionless.beta_g", [0.0, 0.2]),
                   gamma_max=10)
    path = tmp_path / "c.toml"
    path.write_text(CANTILEVER)
    # A failed cell makes the map incomplete: the CLI exits 3 (never 0) and
    # still prints every cell.
    r = subprocess.run([BIN, "map", "--case", str(path), "--x", "dimensionless.beta=2.3e-4,0.9",
                        "--y", "dimensionless.beta_g=0,0.2", "--gamma-max", "10", "--json"],
                       capture_output=True, text=True)
    assert r.returncode == 3, r.stderr
    d = json.loads(r.stdout)
    assert got.kind.tolist() == [["flutter", "stable"], ["flutter", "failed"]]
    assert got.failed.tolist() == [[False, False], [False, True]]
    assert got.stable.tolist() == [[False, True], [False, False]]
    assert "dimensionless.beta + dimensionless.beta_g" in got.errors[1, 1]
    # NaN exactly where stable or failed.
    assert (np.isnan(got.gamma_l) == (got.stable | got.failed)).all()
    assert (np.isnan(got.omega) == (got.stable | got.failed)).all()
    p = d["points"][0]
    close(got.gamma_l[0, 0], p["gamma_l_cr"])
    close(got.omega[0, 0], complex(p["omega"]["re"], p["omega"]["im"]))
    assert got.order[0, 0] == p["order"] and got.order[0, 1] == 0
    # Païdoussis 1970: the second mode flutters (not merely the second order).
    assert got.mode[0, 0] == p["mode"] == 2 and got.mode[0, 1] == 0
    # Païdoussis 1970: flutter at Γ = 6.15, ω = 21.3 (theory, 3 digits).
    assert abs(got.gamma_l[0, 0] - 6.15) <= 0.05
    assert abs(got.omega[0, 0].real - 21.3) <= 0.5


def test_response_matches_the_cli():
    tau = [0.0, 0.5, 1.0, 2.5]
    d = cli("response", "--gamma-l", "4", "--tau", "0,0.5,1,2.5", "--at", "0.3")
    close(pipedyn.Case.paper().response(4.0, tau, at=0.3), d["w"])


def test_convergence_matches_the_cli():
    d = cli("convergence")
    rows = pipedyn.Case.paper().convergence()
    assert [r.n_w for r in rows] == [r["modes"] for r in d["rows"]]
    for r, ref in zip(rows, d["rows"]):
        close(r.omega, [complex(a, b) for a, b in zip(ref["re"], ref["im"])])


def test_reproduce_matches_the_cli():
    d = cli("reproduce", "--no-figures")
    t = pipedyn.reproduce()
    assert t.within_tolerance is True
    assert t.table1 == d["table1"]["rows"]
    assert t.table2 == d["table2"]["rows"]
    assert t.table5 == d["table5"]["rows"]


def test_toml_and_file_cases_agree(tmp_path):
    text = (ROOT / "fixtures" / "fu2025.toml").read_text()
    path = tmp_path / "case.toml"
    path.write_text(text)
    a = pipedyn.Case.from_toml(text).critical().gamma_l
    b = pipedyn.Case.from_file(path).critical().gamma_l
    assert a == b == pipedyn.Case.paper().critical().gamma_l


def test_bad_input_raises_value_error_with_the_cli_message():
    with pytest.raises(ValueError) as e:
        pipedyn.Case.paper().with_(**{"fluid.eps_g": 1.5})
    assert "fluid.eps_g" in str(e.value)
    assert "\n" not in str(e.value)
    with pytest.raises(ValueError, match="nonsense"):
        pipedyn.Case.paper().with_(nonsense=1)
    with pytest.raises(ValueError):
        pipedyn.Case.from_toml("this is = not [ toml")
    with pytest.raises(ValueError):
        pipedyn.Case.paper().frequencies(-1.0)
    with pytest.raises(TypeError):
        pipedyn.Case.paper().with_(**{"fluid.eps_g": [1, 2]})


def test_cli_exit_code_and_python_exception_agree():
    r = subprocess.run([BIN, "critical", "--set", "solver.modes=0"], capture_output=True, text=True)
    assert r.returncode == 2
    with pytest.raises(ValueError) as e:
        pipedyn.Case.paper().with_(**{"solver.modes": 0})
    assert str(e.value) in r.stderr


def test_a_case_is_immutable():
    base = pipedyn.Case.paper()
    other = base.with_(**{"fluid.eps_g": 0.9})
    assert base.critical().gamma_l != other.critical().gamma_l
    assert base.critical().gamma_l == pipedyn.Case.paper().critical().gamma_l


def test_sweep_of_1500_points_has_every_point():
    # The speed of this sweep is measured in docs/benchmarks-by-hand.md
    # (benches/baseline/python_sweep.py), not asserted here.
    out = pipedyn.Case.paper().sweep(np.linspace(0, 15, 1500))
    assert out.shape == (1500, 4) and np.all(np.isfinite(out))
    assert out.dtype == np.complex128 and out.flags.writeable


def test_sweep_with_overrides_orders_and_toml_matches_the_cli(tmp_path):
    g = np.linspace(0.5, 14.5, 15)
    text = ",".join(repr(float(x)) for x in g)
    d = cli("sweep", "--gamma-l", text, "--orders", "3", "--set", "fluid.eps_g=0.9",
            "--set", "boundary.top.r=0.3", "--no-events")
    ref = [[complex(o["re"], o["im"]) for o in p["orders"]] for p in d["points"]]
    case = pipedyn.Case.paper().with_(**{"fluid.eps_g": 0.9, "boundary.top.r": 0.3})
    close(case.sweep(g, orders=3), ref)
    toml = (ROOT / "fixtures" / "fu2025.toml").read_text()
    d = cli("sweep", "--gamma-l", text, "--orders", "2", "--no-events")
    ref = [[complex(o["re"], o["im"]) for o in p["orders"]] for p in d["points"]]
    close(pipedyn.Case.from_toml(toml).sweep(list(g), orders=2), ref)


def test_sweep_bad_input_raises_value_error():
    case = pipedyn.Case.paper()
    with pytest.raises(ValueError, match=r"gamma_l\[1\] = -1"):
        case.sweep([0.0, -1.0])
    with pytest.raises(ValueError, match="gamma_l"):
        case.sweep([1.0, float("nan")])
    with pytest.raises(ValueError, match="gamma_l has 0 values"):
        case.sweep([])
    r = subprocess.run([BIN, "sweep", "--orders", "11", "--gamma-l", "1", "--json"],
                       capture_output=True, text=True)
    assert r.returncode == 2
    with pytest.raises(ValueError) as e:
        case.sweep([1.0], orders=11)
    assert str(e.value) in r.stderr


def test_sweep_agrees_with_an_independent_numpy_implementation():
    # Source: benches/baseline/sweep_numpy.py, the model of docs/model.md
    # §2-§8 written again in NumPy (own root finder, own quadrature,
    # numpy.linalg.eigvals on the companion matrix, own classification).
    sys.path.insert(0, str(ROOT / "benches" / "baseline"))
    import sweep_numpy

    g = np.linspace(0, 15, 61)
    ours = pipedyn.Case.paper().sweep(g)
    theirs = sweep_numpy.sweep(g)
    close(ours, theirs, tol=1e-10)


def test_curve_matches_the_cli():
    # Both modes of `pipedyn curve` on the paper's case (N_W = 6 for speed):
    # the arrays are the JSON's `changes`, field by field.
    args = ["--set", "solver.modes=6"]
    case = pipedyn.Case.paper().set("solver.modes", 6)
    got = case.curve("fluid.eps_g", [0.2, 0.5], gamma_max=10)
    want = cli("curve", "--x", "fluid.eps_g=0.2,0.5", "--gamma-max", "10", *args)["changes"]
    assert got.shape == (len(want),) and len(want) >= 2
    assert list(got["transition"]) == [c["transition"] for c in want]
    assert list(got["kind"]) == [c["kind"] for c in want]
    close(got["gamma_l"], [c["gamma_l"] for c in want])
    close(got["re_omega"] + 1j * got["im_omega"],
          [complex(c["omega"]["re"], c["omega"]["im"]) for c in want])
    fixed = case.curve("fluid.eps_g", [0.0, 0.5, 0.9], gamma_l=6.5)
    want = cli("curve", "--x", "fluid.eps_g=0,0.5,0.9", "--gamma-l", "6.5", *args)["changes"]
    close(fixed["value"], [c["value"] for c in want])
    assert np.all(fixed["gamma_l"] == 6.5)
    with pytest.raises(ValueError, match="gamma-max"):
        case.curve("fluid.eps_g", [0.2], gamma_max=10, gamma_l=2)


# The cantilever of Gregory & Païdoussis (1966), β = 0.2, γ = 0: below the
# flutter onset (5.59) every branch is damped by the discharge end's Coriolis
# force, and Python shows that damping as computed (never rounded to 0).
# The values 4.7552 and 2.5258 are Im ω of modes 1 and 2 at Γ_l = 4, the same
# as the CLI and the collocation check of crates/cli/tests/roots_as_computed.rs.
GREGORY = """dimensionless = { beta = 0.2, gamma = 0 }
[boundary.top]
model = "clamped"
[boundary.bottom]
model = "free"
[solver]
modes = 20
"""


def test_cantilever_damping_reaches_python_as_computed():
    case = pipedyn.Case.from_toml(GREGORY)
    w = case.sweep([4.0], orders=2)[0]
    assert abs(w[0].imag - 4.7552) < 1e-3 and abs(w[1].imag - 2.5258) < 1e-3
    f = case.frequencies(4.0)
    assert abs(f[0].imag - 4.7552) < 1e-3
    c = case.critical(gamma_max=8)
    assert c.kind == "flutter" and c.mode == 2
    assert abs(c.gamma_l - 5.59) < 0.01
