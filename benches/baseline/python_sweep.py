#!/usr/bin/env python3
"""Times `Case.sweep(np.linspace(0, 15, 1500))` against plain NumPy, in one run.

Issue 14's speed figures (docs/benchmarks.md, section "Python"):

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
docs/benchmarks.md.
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
    """Median wall time of `repeats` calls after one warm-up call, and the last result."""
    result = fn()
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        result = fn()
        times.append(time.perf_counter() - t0)
    return statistics.median(times), result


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
    ap.add_argument("--markdown", action="store_true", help="also print docs/benchmarks.md rows")
    args = ap.parse_args()

    grid = np.linspace(0, 15, args.points)
    case = pipedyn.Case.paper()
    load_before = load()
    t_native, ours = median_seconds(lambda: case.sweep(grid), args.repeats)
    text = ",".join(repr(float(g)) for g in grid)
    t_json, _ = median_seconds(
        lambda: json.loads(_pipedyn.run_json(["sweep", "--gamma-l", text, "--orders", "4", "--no-events"])),
        max(3, args.repeats // 3),
    )
    t_loop, theirs = median_seconds(lambda: sweep_numpy.sweep(grid), args.numpy_repeats)
    t_batch, batched = median_seconds(lambda: sweep_numpy.sweep_batched(grid), args.numpy_repeats)
    load_after = load()

    scale = float(np.nanmax(np.abs(ours)))
    dev = float(np.nanmax(np.abs(theirs - ours))) / scale
    dev_batched = float(np.nanmax(np.abs(batched - ours))) / scale
    # Points where the two put a different number of roots on an axis
    # (a classification differing right at a coalescence).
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
        "pipedyn_native_s": t_native,
        "pipedyn_json_route_s": t_json,
        "numpy_loop_s": t_loop,
        "numpy_batched_s": t_batch,
        "numpy_loop_over_native": t_loop / t_native,
        "numpy_batched_over_native": t_batch / t_native,
        "max_rel_deviation_loop": dev,
        "max_rel_deviation_batched": dev_batched,
        "points_differing_beyond_1e-6": differ,
    }
    print(json.dumps(out, indent=1))
    if args.markdown:
        ms = lambda s: f"{1e3 * s:.1f} ms"  # noqa: E731
        print(f"| `Case.sweep` (native array route) | {ms(t_native)} | 1× |")
        print(f"| the same through the JSON route (`run_json`) | {ms(t_json)} | {t_json / t_native:.1f}× |")
        print(f"| NumPy, one `eigvals` per point (sweep_numpy.sweep) | {ms(t_loop)} | {t_loop / t_native:.0f}× |")
        print(f"| NumPy, one batched `eigvals` (sweep_numpy.sweep_batched) | {ms(t_batch)} | {t_batch / t_native:.0f}× |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
