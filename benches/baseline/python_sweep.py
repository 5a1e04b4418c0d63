#!/usr/bin/env python3
"""Times `Case.sweep(np.linspace(0, 15, 1500))` against plain NumPy, in one run.

Issue 14's speed figures (docs/benchmarks-by-hand.md, section "Python"):

- pipedyn: `pipedyn.Case.paper().sweep(grid)` (the native array route: Rust
  computes the points in parallel with the GIL released), and for reference
  the same sweep through the JSON route (`_pipedyn.run_json`, what `sweep`
  used before);
- NumPy: benches/baseline/sweep_numpy.py, an independent implementation of
  the same sweep (model, GITT matrices, one `numpy.linalg.eigvals` per
  point, the paper's order classification), in its loop form and its
  batched form (one `eigvals` over the whole stack).

Every figure includes building the model (the eigenfunctions and GITT
matrices), as `Case.sweep` rebuilds it per call. Each is the median of
`--repeats` timed calls after one warm-up call. It also reports how far the
NumPy result is from pipedyn's (largest |Δω| relative to max |ω|) and how
many points classify differently, so the comparison is of the same numbers.

Run from the repository root, in the venv where `pip install ./crates/python`
installed the package, with NumPy on one BLAS thread:

    OPENBLAS_NUM_THREADS=1 OMP_NUM_THREADS=1 MKL_NUM_THREADS=1 \\
        python benches/baseline/python_sweep.py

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
from pipedyn import _pipedyn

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
    ap.add_argument("--repeats", type=int, default=21, help="timed calls of pipedyn (median)")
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
    t_native, c_native, ours = median_seconds(lambda: case.sweep(grid), args.repeats)
    text = ",".join(repr(float(g)) for g in grid)
    t_json, c_json, _ = median_seconds(
        lambda: json.loads(_pipedyn.run_json(["sweep", "--gamma-l", text, "--orders", "4", "--no-events"])),
        max(3, args.repeats // 3),
    )
    t_loop, c_loop, theirs = median_seconds(lambda: sweep_numpy.sweep(grid), args.numpy_repeats)
    t_batch, c_batch, batched = median_seconds(lambda: sweep_numpy.sweep_batched(grid), args.numpy_repeats)
    load_after = load()

    scale = float(np.nanmax(np.abs(ours)))
    dev = float(np.nanmax(np.abs(theirs - ours))) / scale
    dev_batched = float(np.nanmax(np.abs(batched - ours))) / scale
    # Points where some order differs by more than 1e-6 of max |ω| (a
    # root classified differently right at a coalescence would show here).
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
        "wall_s": {"pipedyn_native": t_native, "pipedyn_json_route": t_json,
                   "numpy_loop": t_loop, "numpy_batched": t_batch},
        "cpu_s": {"pipedyn_native": c_native, "pipedyn_json_route": c_json,
                  "numpy_loop": c_loop, "numpy_batched": c_batch},
        "numpy_loop_over_native_wall": t_loop / t_native,
        "numpy_batched_over_native_wall": t_batch / t_native,
        "numpy_loop_over_native_cpu": c_loop / c_native,
        "numpy_batched_over_native_cpu": c_batch / c_native,
        "max_rel_deviation_loop": dev,
        "max_rel_deviation_batched": dev_batched,
        "points_differing_beyond_1e-6": differ,
    }
    print(json.dumps(out, indent=1))
    if args.markdown:
        ms = lambda s: f"{1e3 * s:.1f} ms"  # noqa: E731
        rows = [
            ("`Case.sweep` (native array route, 2 threads)", t_native, c_native),
            ("the same through the JSON route (`_pipedyn.run_json`)", t_json, c_json),
            ("NumPy, one `eigvals` per point (`sweep_numpy.sweep`)", t_loop, c_loop),
            ("NumPy, one batched `eigvals` (`sweep_numpy.sweep_batched`)", t_batch, c_batch),
        ]
        for name, t, c in rows:
            print(f"| {name} | {ms(t)} | {t / t_native:.1f}× | {ms(c)} | {c / c_native:.1f}× |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
