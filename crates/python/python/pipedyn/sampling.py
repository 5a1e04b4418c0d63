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

from collections.abc import Sequence as _Sequence
from dataclasses import dataclass
from typing import Any, Mapping, Optional, Sequence, Union

import numpy as np

from ._args import ArgumentTypeError, Args, array1, index, shown


def _real(owner: str, field: str, value: Any) -> float:
    """A distribution's parameter as a float: a real number (bool, complex, str refused)."""
    return Args().number(value, f"{owner}.{field}")


def _set(obj: Any, **values: float) -> None:
    # Frozen dataclasses: the checked floats replace what was given.
    for k, v in values.items():
        object.__setattr__(obj, k, v)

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

    def __post_init__(self) -> None:
        _set(self, low=_real("Uniform", "low", self.low), high=_real("Uniform", "high", self.high))
        if not (np.isfinite(self.low) and np.isfinite(self.high) and self.high > self.low):
            raise ValueError(f"Uniform(low={self.low}, high={self.high}): need finite low < high")

    def sample(self, rng: np.random.Generator, n: int) -> np.ndarray:
        return rng.uniform(self.low, self.high, n)


@dataclass(frozen=True)
class Normal:
    """Normal with ``mean`` and standard deviation ``std`` (> 0)."""

    mean: float
    std: float

    def __post_init__(self) -> None:
        _set(self, mean=_real("Normal", "mean", self.mean), std=_real("Normal", "std", self.std))
        if not (np.isfinite(self.mean) and np.isfinite(self.std) and self.std > 0):
            raise ValueError(f"Normal(mean={self.mean}, std={self.std}): need finite mean, std > 0")

    def sample(self, rng: np.random.Generator, n: int) -> np.ndarray:
        return rng.normal(self.mean, self.std, n)


@dataclass(frozen=True)
class LogNormal:
    """Lognormal: ``log(x)`` is normal with mean ``log(median)`` and std ``sigma``."""

    median: float
    sigma: float

    def __post_init__(self) -> None:
        _set(self, median=_real("LogNormal", "median", self.median),
             sigma=_real("LogNormal", "sigma", self.sigma))
        if not (np.isfinite(self.median) and self.median > 0 and np.isfinite(self.sigma)
                and self.sigma > 0):
            raise ValueError(
                f"LogNormal(median={self.median}, sigma={self.sigma}): need finite median > 0, "
                "sigma > 0"
            )

    def sample(self, rng: np.random.Generator, n: int) -> np.ndarray:
        return rng.lognormal(np.log(self.median), self.sigma, n)


@dataclass(frozen=True)
class Choice:
    """One of ``options`` (e.g. slip model names), with probabilities ``p`` (default equal).

    ``options`` a list of strings or of real numbers (not mixed; bool refused);
    ``p`` one probability per option, each >= 0, summing to 1.
    """

    options: Sequence[Union[str, float]]
    p: Optional[Sequence[float]] = None

    def __post_init__(self) -> None:
        opts = self.options
        if isinstance(opts, (str, bytes)) or not isinstance(opts, (_Sequence, np.ndarray)):
            raise ArgumentTypeError(
                f"Choice.options must be a list of strings or of numbers, not {type(opts).__name__}")
        if len(opts) == 0:
            raise ValueError("Choice(options=[]): give at least one option")
        texts = [isinstance(o, str) for o in opts]
        if all(texts):
            opts = tuple(opts)
        elif any(texts):
            raise ArgumentTypeError("Choice.options mixes strings and numbers: give all strings "
                                    "or all real numbers")
        else:
            opts = tuple(array1(opts, "Choice.options").tolist())
        p = self.p
        if p is not None:
            p = array1(p, "Choice.p")
            if p.size != len(opts):
                raise ValueError(f"Choice.p has {p.size} values, options {len(opts)}: "
                                 "give one probability per option")
            if not (np.all(np.isfinite(p)) and np.all(p >= 0)
                    and abs(float(p.sum()) - 1.0) <= 1e-8):
                raise ValueError(f"Choice.p = {p.tolist()} is out of range: must be finite "
                                 "numbers >= 0 that sum to 1")
            p = tuple(p.tolist())
        _set(self, options=opts, p=p)

    def sample(self, rng: np.random.Generator, n: int) -> np.ndarray:
        idx = rng.choice(len(self.options), size=n, p=self.p)
        return np.asarray(self.options, dtype=object)[idx].astype(
            str if isinstance(self.options[0], str) else float
        )


Distribution = Union[Uniform, Normal, LogNormal, Choice]


def draw(n: int, spec: Mapping[str, Distribution], *, seed: Optional[int] = None) -> dict:
    """``n`` samples of each key of ``spec``: ``{key: 1-D array of length n}``.

    ``n`` an integer >= 1; ``seed`` None (fresh entropy) or an integer >= 0.
    Bad arguments raise ValueError naming them (ArgumentTypeError, also a
    TypeError, for a wrong type), as :class:`pipedyn.Case` does.
    """
    count = index(n, "n")
    if not 1 <= count < 2**63:
        raise ValueError(f"n must be an integer in [1, 2^63), not {shown(count)}")
    if seed is not None:
        seed = index(seed, "seed")
        if seed < 0:
            raise ValueError(f"seed must be an integer >= 0, not {shown(seed)}")
    if not isinstance(spec, Mapping):
        raise ArgumentTypeError(
            f"spec must be a mapping {{case key: distribution}}, not {type(spec).__name__}")
    rng = np.random.default_rng(seed)
    out = {}
    for key, dist in spec.items():
        if not isinstance(key, str):
            raise ArgumentTypeError(f"spec keys must be case keys (str), not {key!r}")
        if not isinstance(dist, (Uniform, Normal, LogNormal, Choice)):
            raise ArgumentTypeError(
                f"spec[{key!r}] must be Uniform, Normal, LogNormal or Choice, not {type(dist).__name__}"
            )
        out[key] = dist.sample(rng, count)
    return out


def quantiles(values: np.ndarray, q: Sequence[float] = (0.05, 0.25, 0.5, 0.75, 0.95)) -> dict:
    """``{q: value}`` over the finite values (NaN entries — stable or failed samples — ignored).

    NumPy's default (linear) definition; NaN for every q when no value is finite.
    """
    v = array1(values, "values", allow_empty=True)
    qs = array1(q, "q")
    if not np.all((qs >= 0) & (qs <= 1)):
        raise ValueError(f"q = {qs.tolist()} is out of range: every q must be in [0, 1]")
    q = qs.tolist()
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
