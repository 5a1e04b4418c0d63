"""A parameter study of the paper's pipe, chunked over a dask.distributed cluster.

The first loss of stability Γ_l,cr of the paper's pipe (Fu et al. 2025,
Table 3) with uncertain gas fraction ε_g, torsion-spring ratios r1, r2 and
slip model: the samples are drawn once from a seed (pipedyn.sampling), split
into chunks, each chunk is one `Case.study` call on a worker (parallel inside
Rust there), and the results are joined in sample order. The distributed
result is identical to the serial `case.study(samples)`, which this script
checks.

    python examples/dask_study.py                      # a LocalCluster, 2 workers
    python examples/dask_study.py --samples 20000 --chunks 40
    python examples/dask_study.py --scheduler tcp://scheduler:8786

To use a real cluster, start `dask scheduler` on one machine and
`dask worker tcp://scheduler:8786` on each of the others, with the same
`pipedyn` package installed on every one of them (the case travels as its
TOML text), then pass `--scheduler tcp://scheduler:8786`.
"""

from __future__ import annotations

import argparse
import sys
import time

import numpy as np

import pipedyn
from pipedyn import sampling


def samples_of(n: int, seed: int) -> dict:
    """The study's samples: ε_g, r1, r2 uniform; the slip model one of four."""
    return sampling.draw(n, {
        "fluid.eps_g": sampling.Uniform(0.1, 0.9),
        "boundary.top.r": sampling.Uniform(0.0, 1.0),
        "boundary.bottom.r": sampling.Uniform(0.0, 1.0),
        "fluid.slip": sampling.Choice(["monette-pettigrew", "homogeneous", "zivi", "smith"]),
    }, seed=seed)


def chunked(samples: dict, chunks: int) -> list:
    """The samples split into `chunks` contiguous pieces, in order."""
    n = len(next(iter(samples.values())))
    bounds = np.linspace(0, n, chunks + 1).astype(int)
    return [{k: v[a:b] for k, v in samples.items()} for a, b in zip(bounds[:-1], bounds[1:])
            if b > a]


def run_chunk(case: pipedyn.Case, chunk: dict) -> pipedyn.Study:
    """One worker's share (a plain function: dask pickles it with the case)."""
    return case.study(chunk)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--samples", type=int, default=2000)
    ap.add_argument("--chunks", type=int, default=8)
    ap.add_argument("--workers", type=int, default=2, help="LocalCluster workers")
    ap.add_argument("--scheduler", default=None, help="address of an existing scheduler")
    ap.add_argument("--seed", type=int, default=2025)
    args = ap.parse_args(argv)

    from dask.distributed import Client, LocalCluster

    case = pipedyn.Case.paper()
    samples = samples_of(args.samples, args.seed)
    if args.scheduler:
        client = Client(args.scheduler)
        cluster = None
    else:
        # One thread per worker: pipedyn parallelizes inside each call.
        cluster = LocalCluster(n_workers=args.workers, threads_per_worker=1,
                               processes=True, dashboard_address=None)
        client = Client(cluster)
    try:
        t0 = time.perf_counter()
        futures = client.map(run_chunk, [case] * args.chunks, chunked(samples, args.chunks))
        distributed = pipedyn.Study.concat(client.gather(futures))
        t_dist = time.perf_counter() - t0
    finally:
        client.close()
        if cluster is not None:
            cluster.close()

    t0 = time.perf_counter()
    serial = case.study(samples)
    t_serial = time.perf_counter() - t0

    same = distributed.equals(serial)
    q = distributed.quantiles()
    p = distributed.probabilities()
    print(f"{args.samples} samples in {args.chunks} chunks: distributed {t_dist:.2f} s, "
          f"serial {t_serial:.2f} s")
    print("Γ_l,cr quantiles: " + ", ".join(f"{int(k * 100)}% {v:.4f}" for k, v in q.items()))
    print("kinds: " + ", ".join(f"{k} {v:.3f}" for k, v in p.items()))
    print("distributed == serial:", same)
    return 0 if same else 1


if __name__ == "__main__":
    sys.exit(main())
