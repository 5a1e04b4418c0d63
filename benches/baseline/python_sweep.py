#!/usr/bin/env python3
"""Times `Case.sweep(np.linspace(0, 15, 1500))` against the Rust library's own sweep, and NumPy.

Issue 23's criterion (docs/benchmarks-by-hand.md, section "Python"):
`Case.sweep` over 1500 points costs at most 1.2× the Rust library's own
sweep of the same points, measured in one run:

- Rust: `pipedyn::sweep::sweep` timed in-process by
  `crates/pipedyn/examples/sweep_timing.rs` (release build; pass its path
  with `--rust-timer`), the same options (4 orders, no events, with or
  without estimates);
- Python: `pipedyn.Case.paper().sweep(grid, estimate=…)`, the native
  binding (the GIL released, NumPy arrays out).

The two alternate round by round (`--rounds`), so that both see the same
load; each round is the median of `--repeats` calls after one warm-up.
For reference it also times benches/baseline/sweep_numpy.py, an
independent NumPy implementation of the same sweep, and reports how far
its numbers are from pipedyn's.

Run from the repository root, in the venv where `pip install ./crates/python`
installed the package (release build), with NumPy on one BLAS thread:

    cargo build --release -p pipedyn --example sweep_timing
    OPENBLAS_NUM_THREADS=1 OMP_NUM_THREADS=1 MKL_NUM_THREADS=1 \\
        python benches/baseline/python_sweep.py --rust-timer target/release/examples/sweep_timing

Prints one JSON object and, with `--markdown`, the table rows of
docs/benchmarks-by-hand.md.
"""

import argparse
import datetime
import json
import os
import pathlib
import platform
import statistics
import sys
import time

import numpy as np

import pipedyn
import subprocess

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import sweep_numpy  # noqa: E402


def median_seconds(fn, repeats):
    """Median wall time and median CPU time (all threads of the process) of
    `repeats` calls after one warm-up call, and the last result.

    On a shared machine the wall time grows with the load; the CPU time
    does much less (it is what the computation itself costs).
    """
    result = fn()
    wall, cpu = [], []
    for _ in range(repeats):
        t0, c0 = time.perf_counter(), time.process_time()
        result = fn()
        wall.append(time.perf_counter() - t0)
        cpu.append(time.process_time() - c0)
    return statistics.median(wall), statistics.median(cpu), result


def load():
    """1-, 5- and 15-minute load averages (the machine is shared)."""
    try:
        return list(os.getloadavg())
    except OSError:
        return None


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--points", type=int, default=1500)
    ap.add_argument("--repeats", type=int, default=11, help="timed calls per round (median)")
    ap.add_argument("--rounds", type=int, default=5, help="alternating Rust/Python rounds")
    ap.add_argument("--rust-timer", default="target/release/examples/sweep_timing",
                    help="the sweep_timing example binary (release)")
    ap.add_argument("--numpy-repeats", type=int, default=3, help="timed calls of NumPy (median)")
    ap.add_argument("--markdown", action="store_true", help="also print docs/benchmarks-by-hand.md rows")
    ap.add_argument("--wait-idle", type=float, default=0.0, metavar="SECONDS",
                    help="first wait up to SECONDS for the 1-minute load to fall below 1.0")
    args = ap.parse_args()
    deadline = time.monotonic() + args.wait_idle
    while time.monotonic() < deadline and (load() or [0.0])[0] >= 1.0:
        time.sleep(5)

    grid = np.linspace(0, 15, args.points)
    case = pipedyn.Case.paper()
    load_before = load()
    ratios = {}
    rounds = {}
    for estimate in (False, True):
        rs, ps = [], []
        for _ in range(args.rounds):
            r = subprocess.run([args.rust_timer, str(args.points), str(args.repeats),
                                "1" if estimate else "0"], capture_output=True, text=True,
                               check=True)
            rs.append(json.loads(r.stdout)["median_s"])
            t, _, ours = median_seconds(lambda: case.sweep(grid, estimate=estimate),
                                        args.repeats)
            ps.append(t)
        key = "estimate" if estimate else "no_estimate"
        rounds[key] = {"rust_s": rs, "python_s": ps}
        ratios[key] = statistics.median(p / r for p, r in zip(ps, rs))
    ours = case.sweep(grid, estimate=False).omega
    t_loop, c_loop, theirs = median_seconds(lambda: sweep_numpy.sweep(grid), args.numpy_repeats)
    load_after = load()

    scale = float(np.nanmax(np.abs(ours)))
    dev = float(np.nanmax(np.abs(theirs - ours))) / scale
    differ = int(np.sum(np.any((np.abs(theirs - ours) > 1e-6 * scale), axis=1)))
    out = {
        "date_utc": datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M"),
        "machine": {
            "cpus": os.cpu_count(),
            "load_before": load_before,
            "load_after": load_after,
            "python": platform.python_version(),
            "numpy": np.__version__,
            "blas_threads": os.environ.get("OPENBLAS_NUM_THREADS"),
        },
        "points": args.points,
        "orders": ours.shape[1],
        "rounds": rounds,
        "python_over_rust": ratios,
        "numpy_loop_s": t_loop,
        "max_rel_deviation_numpy": dev,
        "points_differing_beyond_1e-6": differ,
    }
    print(json.dumps(out, indent=1))
    if args.markdown:
        ms = lambda s: f"{1e3 * s:.1f} ms"  # noqa: E731
        for key in ("no_estimate", "estimate"):
            r, p = rounds[key]["rust_s"], rounds[key]["python_s"]
            print(f"| {key.replace('_', ' ')} | {ms(statistics.median(r))} | "
                  f"{ms(statistics.median(p))} | {ratios[key]:.3f}× |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
