"""The typed results of :class:`pipedyn.Case`'s analyses.

Each is a frozen dataclass built from the Rust library's typed report (its
serde form handed over as Python objects, not JSON text): the main values as
typed fields and NumPy arrays, and ``raw``, the report's every field under
the names of ``pipedyn <command> --json``. Conventions (docs/model.md):
dimensionless unless a name says otherwise (``_m_per_s``, ``_hz``,
``_per_s``, ``_s``, ``_m``); ω = Re ω + i·Im ω with **Im ω < 0 growth**; an
*order* is a rank by Re ω at one Γ_l, a *mode* a branch followed from
Γ_l = 0. An error estimate is None (or NaN in an array) where none could be
made, or with ``estimate=False``.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Mapping, Optional, Tuple

import numpy as np


class GammaL(float):
    """A Γ_l (dimensionless liquid velocity) that prints as ``pipedyn critical`` does.

    ``str()`` and ``print()`` give 6 decimals, the command's table format
    (``6.488936``); everything else is the full double: ``repr()``,
    ``float()``, arithmetic (which returns plain floats), comparisons and any
    explicit format such as ``f"{x:.12f}"``.
    """

    __slots__ = ()

    def __str__(self) -> str:
        return f"{float(self):.6f}"

    def __format__(self, spec: str) -> str:
        return str(self) if spec == "" else float.__format__(float(self), spec)

    def __repr__(self) -> str:
        return float.__repr__(float(self))


def omega(d: Optional[Mapping[str, Any]]) -> Optional[complex]:
    """``{"re", "im"}`` as a complex, None stays None."""
    return None if d is None else complex(d["re"], d["im"])


def fnan(v: Optional[float]) -> float:
    """None → NaN (for arrays)."""
    return float("nan") if v is None else float(v)


@dataclass(frozen=True)
class Critical:
    """The first loss of stability up to ``gamma_max`` (``pipedyn critical``).

    ``gamma_l`` is Γ_l,cr (a :class:`GammaL`; None if the system stays
    stable); ``kind`` ``"divergence"`` or ``"flutter"``; ``order`` the
    1-based rank at onset (an order, not a mode); ``mode`` the 1-based mode
    that goes unstable (``coupled_with`` its partner in a coupled-mode
    flutter); ``omega`` ω at onset; ``u_l_m_per_s`` U_l,cr in m/s (None for a
    dimensionless case); ``gamma_l_divergence`` the first det K = 0;
    ``error`` the error estimates ``{"gamma_l_cr", "omega",
    "gamma_l_divergence"}``; ``discretization`` what was computed with.
    """

    gamma_l: Optional[GammaL]
    kind: Optional[str]
    order: Optional[int]
    omega: Optional[complex]
    u_l_m_per_s: Optional[float]
    gamma_max: float
    raw: dict = field(repr=False, compare=False, default_factory=dict)
    mode: Optional[int] = None
    coupled_with: Optional[int] = None
    gamma_l_divergence: Optional[float] = None
    error: dict = field(default_factory=dict)
    discretization: str = ""
    warnings: Tuple[str, ...] = ()

    @classmethod
    def from_report(cls, d: dict) -> "Critical":
        g = d["gamma_l_cr"]
        return cls(
            gamma_l=None if g is None else GammaL(g),
            kind=d["kind"],
            order=d["order"],
            omega=omega(d["omega"]),
            u_l_m_per_s=d["u_l_cr_m_per_s"],
            gamma_max=d["gamma_max"],
            raw=d,
            mode=d["mode"],
            coupled_with=d["coupled_with"],
            gamma_l_divergence=d["gamma_l_divergence"],
            error=dict(d["error_estimate"]),
            discretization=d["discretization"],
            warnings=tuple(d["warnings"]),
        )
