#!/usr/bin/env python3
"""NumPy baseline for the QEP benchmark of issue #5.

Loads the companion-form problems that `cargo xtask bench-report` dumps
(target/bench-baseline/matrices_N.json: K and C of the default case at
Γ_l = 4 for truncation order N, the scale α and the 2N × 2N companion
matrix [[0, I], [-K/α², -C/α]] exactly as pipedyn's QepSolver forms it,
and pipedyn's own frequencies), then for each N:

- rebuilds the companion from K, C and α with the same floating-point
  operations and checks it is bit-for-bit the dumped one;
- times `numpy.linalg.eigvals(companion)` with timeit (median over
  repeats, seconds per call), and, for reference, companion construction
  from K and C plus eigvals;
- compares NumPy's frequencies ω = -i α ν with pipedyn's (nearest-match
  pairing; deviation relative to max |ω|).

Prints one JSON object on stdout. Run it the way the report does:

    env -u OPENBLAS_CORETYPE -u OPENBLAS_L2_SIZE OPENBLAS_NUM_THREADS=1 \\
        OMP_NUM_THREADS=1 MKL_NUM_THREADS=1 \\
        python3 benches/baseline/qep_numpy.py --dir target/bench-baseline

Exit status 3 (with a JSON error on stdout) if numpy is not installed.
"""

import argparse
import glob
import json
import os
import platform
import statistics
import sys
import timeit

try:
    import numpy as np
except ImportError:  # reported clearly by the caller
    print(json.dumps({"error": "numpy is not installed (pip install numpy)"}))
    sys.exit(3)


def blas_info():
    """Which BLAS/LAPACK numpy links and how many threads it runs."""
    info = {"numpy": np.__version__, "python": platform.python_version()}
    try:
        cfg = np.show_config(mode="dicts")
        deps = cfg.get("Build Dependencies", {})
        for key in ("blas", "lapack"):
            d = deps.get(key, {})
            info[key] = {k: d.get(k) for k in ("name", "version", "openblas configuration") if d.get(k)}
    except Exception as e:  # older numpy: no dict mode
        info["show_config_error"] = repr(e)
    try:
        from threadpoolctl import threadpool_info

        info["threadpools"] = [
            {k: p.get(k) for k in ("internal_api", "version", "num_threads", "threading_layer", "architecture")}
            for p in threadpool_info()
        ]
    except ImportError:
        info["threadpools"] = None  # threadpoolctl not installed
    info["env"] = {
        k: os.environ.get(k)
        for k in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS", "OPENBLAS_CORETYPE", "OPENBLAS_L2_SIZE")
    }
    return info


def companion_from(k, c, alpha):
    """[[0, I], [-K/α², -C/α]] with the operations of QepSolver::linearize."""
    n = k.shape[0]
    sk, sc = 1.0 / (alpha * alpha), 1.0 / alpha
    a = np.zeros((2 * n, 2 * n))
    a[:n, n:] = np.eye(n)
    a[n:, :n] = -k * sk
    a[n:, n:] = -c * sc
    return a


def median_time(fn, repeats):
    """Median seconds per call: timeit's autorange picks the loop count
    (≥ 0.2 s per repeat), then `repeats` repeats."""
    timer = timeit.Timer(fn)
    number, _ = timer.autorange()
    runs = timer.repeat(repeat=repeats, number=number)
    return statistics.median(runs) / number, number


def max_deviation(ours, theirs):
    """Largest |ω_ours - ω_numpy| over a nearest-match pairing, and the
    same divided by max |ω| (the spectra are sorted differently and
    gyroscopic spectra have all Re λ ≈ 0, so plain sorting can mis-pair)."""
    left = list(theirs)
    worst = 0.0
    for w in ours:
        j = min(range(len(left)), key=lambda i: abs(left[i] - w))
        worst = max(worst, abs(left[j] - w))
        left.pop(j)
    scale = max(abs(w) for w in ours)
    return worst, worst / scale


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--dir", default="target/bench-baseline", help="where matrices_N.json are")
    ap.add_argument("--repeats", type=int, default=15, help="timeit repeats (median taken)")
    args = ap.parse_args()

    files = glob.glob(os.path.join(args.dir, "matrices_*.json"))
    if not files:
        print(json.dumps({"error": f"no matrices_*.json in {args.dir}"}))
        return 2
    results = []
    for path in sorted(files, key=lambda p: int(p.rsplit("_", 1)[1].split(".")[0])):
        with open(path) as f:
            d = json.load(f)
        n = d["n"]
        k = np.array(d["stiffness"], dtype=np.float64)
        c = np.array(d["damping"], dtype=np.float64)
        comp = np.array(d["companion"], dtype=np.float64)
        alpha = float(d["alpha"])
        rebuilt = companion_from(k, c, alpha)
        identical = bool(np.array_equal(rebuilt, comp))

        t_eig, loops_eig = median_time(lambda: np.linalg.eigvals(comp), args.repeats)
        t_full, _ = median_time(lambda: np.linalg.eigvals(companion_from(k, c, alpha)), args.repeats)

        nu = np.linalg.eigvals(comp)
        omega_np = -1j * alpha * nu  # e^(λτ) with λ = α ν, ω = -iλ
        ours = [complex(re, im) for re, im in d["frequencies"]]
        dev_abs, dev_rel = max_deviation(ours, omega_np)
        results.append(
            {
                "n": n,
                "size": 2 * n,
                "companion_identical": identical,
                "eigvals_s": t_eig,
                "eigvals_loops": loops_eig,
                "build_and_eigvals_s": t_full,
                "max_abs_deviation": dev_abs,
                "max_rel_deviation": dev_rel,
            }
        )
    print(json.dumps({"blas": blas_info(), "repeats": args.repeats, "results": results}, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
