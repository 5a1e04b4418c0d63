"""Sampling helpers for parameter studies (:meth:`pipedyn.Case.study`).

A study's samples are a dict ``{case key: 1-D array}``, one entry per
sample. These helpers draw them reproducibly from a seed with NumPy's
``default_rng``::

    from pipedyn import sampling as s
    samples = s.draw(10_000, {
        "fluid.eps_g": s.Uniform(0.1, 0.9),
        "boundary.top.r": s.Uniform(0.0, 1.0),
        "pipe.eii": s.LogNormal(median=2.9e5, sigma=0.1),
        "fluid.slip": s.Choice(["monette-pettigrew", "homogeneous", "zivi", "smith"]),
    }, seed=1)

The keys are drawn in the order given, each from the same generator, so the
same seed and specification give the same samples on every machine (the
basis of a distributed study matching its serial run). :func:`quantiles` and
:func:`probabilities` summarize a study's results.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Mapping, Optional, Sequence, Union

import numpy as np

__all__ = [
    "Uniform",
    "Normal",
    "LogNormal",
    "Choice",
    "draw",
    "quantiles",
    "probabilities",
]


@dataclass(frozen=True)
class Uniform:
    """Uniform on [low, high)."""

    low: float
    high: float

    def sample(self, rng: np.random.Generator, n: int) -> np.ndarray:
        if not (np.isfinite(self.low) and np.isfinite(self.high) and self.high > self.low):
            raise ValueError(f"Uniform(low={self.low}, high={self.high}): need finite low < high")
        return rng.uniform(self.low, self.high, n)


@dataclass(frozen=True)
class Normal:
    """Normal with ``mean`` and standard deviation ``std`` (> 0)."""

    mean: float
    std: float

    def sample(self, rng: np.random.Generator, n: int) -> np.ndarray:
        if not (np.isfinite(self.mean) and np.isfinite(self.std) and self.std > 0):
            raise ValueError(f"Normal(mean={self.mean}, std={self.std}): need finite mean, std > 0")
        return rng.normal(self.mean, self.std, n)


@dataclass(frozen=True)
class LogNormal:
    """Lognormal: ``log(x)`` is normal with mean ``log(median)`` and std ``sigma``."""

    median: float
    sigma: float

    def sample(self, rng: np.random.Generator, n: int) -> np.ndarray:
        if not (np.isfinite(self.median) and self.median > 0 and np.isfinite(self.sigma)
                and self.sigma > 0):
            raise ValueError(
                f"LogNormal(median={self.median}, sigma={self.sigma}): need median > 0, sigma > 0"
            )
        return rng.lognormal(np.log(self.median), self.sigma, n)


@dataclass(frozen=True)
class Choice:
    """One of ``options`` (e.g. slip model names), with probabilities ``p`` (default equal)."""

    options: Sequence[Union[str, float]]
    p: Optional[Sequence[float]] = None

    def sample(self, rng: np.random.Generator, n: int) -> np.ndarray:
        if len(self.options) == 0:
            raise ValueError("Choice(options=[]): give at least one option")
        idx = rng.choice(len(self.options), size=n, p=self.p)
        return np.asarray(self.options, dtype=object)[idx].astype(
            str if isinstance(self.options[0], str) else float
        )


Distribution = Union[Uniform, Normal, LogNormal, Choice]


def draw(n: int, spec: Mapping[str, Distribution], *, seed: Optional[int] = None) -> dict:
    """``n`` samples of each key of ``spec``: ``{key: 1-D array of length n}``."""
    if isinstance(n, bool) or not isinstance(n, (int, np.integer)) or n < 1:
        raise ValueError(f"n must be a positive integer, not {n!r}")
    rng = np.random.default_rng(seed)
    out = {}
    for key, dist in spec.items():
        if not hasattr(dist, "sample"):
            raise ValueError(
                f"spec[{key!r}] must be Uniform, Normal, LogNormal or Choice, not {type(dist).__name__}"
            )
        out[str(key)] = dist.sample(rng, int(n))
    return out


def quantiles(values: np.ndarray, q: Sequence[float] = (0.05, 0.25, 0.5, 0.75, 0.95)) -> dict:
    """``{q: value}`` over the finite values (NaN entries — stable or failed samples — ignored).

    NumPy's default (linear) definition; NaN for every q when no value is finite.
    """
    v = np.asarray(values, dtype=float)
    v = v[np.isfinite(v)]
    if v.size == 0:
        return {float(x): float("nan") for x in q}
    return {float(x): float(np.quantile(v, x)) for x in q}


#: The kinds of a study's samples: ``critical`` gives divergence, flutter,
#: stable or failed; ``divergence`` gives divergence, no_divergence or failed.
KINDS = ("divergence", "flutter", "stable", "no_divergence", "failed")


def probabilities(kind: np.ndarray) -> dict:
    """The fraction of samples of each kind of :data:`KINDS`."""
    k = np.asarray(kind)
    n = max(k.size, 1)
    return {name: float(np.count_nonzero(k == name)) / n for name in KINDS}
