"""The result of :meth:`pipedyn.Case.map`: the first loss of stability over a grid.

Built from the library's typed map report (the fields of ``pipedyn map
--json``, handed over as Python objects); every
array has shape ``(len(y), len(x))``, row ``i`` at ``y[i]``, column ``j`` at
``x[j]``. ω = Re ω + i·Im ω at onset (Im ω ≈ 0 there; Im ω < 0 is growth).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Mapping

import numpy as np

#: The values of :attr:`Map.kind`.
KINDS = ("divergence", "flutter", "stable", "failed")


@dataclass(frozen=True)
class Map:
    """Γ_l,cr, kind and ω at onset over a grid of two case keys.

    - ``gamma_l``: Γ_l,cr (–), float; NaN exactly where ``kind`` is
      ``"stable"`` (no instability up to ``gamma_max``) or ``"failed"``.
    - ``kind``: ``"divergence"``, ``"flutter"``, ``"stable"`` or ``"failed"``
      (str array). With ``divergence_only`` a found Γ_l,cr is
      ``"divergence"`` by definition (the first det K = 0; flutter is not
      searched).
    - ``omega``: ω at onset (complex); NaN where there is no onset, and
      everywhere with ``divergence_only`` (that search gives Γ_l,cr alone).
    - ``order``: the 1-based order (a rank at Γ_l,cr) of the onset root (int);
      0 where there is none
    - ``mode``: the 1-based mode that goes unstable (its branch followed from
      Γ_l = 0; int); 0 where there is none
      and with ``divergence_only``.
    - ``failed``: bool mask of the failed cells, whose reasons are in
      ``errors`` (str, None elsewhere); ``stable``: bool mask of the stable ones.
    - ``x``, ``y``: the axis values; ``x_key``, ``y_key``: their case keys.
    - ``error``: each Γ_l,cr's error estimate (NaN where none);
      ``u_l_m_per_s``: U_l,cr in m/s (NaN without units).
    - ``raw``: the report's every field (the names of ``pipedyn map --json``).
    """

    x_key: str
    x: np.ndarray
    y_key: str
    y: np.ndarray
    gamma_l: np.ndarray
    kind: np.ndarray
    omega: np.ndarray
    order: np.ndarray
    mode: np.ndarray
    failed: np.ndarray
    stable: np.ndarray
    errors: np.ndarray
    gamma_max: float
    divergence_only: bool
    raw: dict = field(repr=False, compare=False, default_factory=dict)
    error: np.ndarray = field(default_factory=lambda: np.zeros((0, 0)))
    u_l_m_per_s: np.ndarray = field(default_factory=lambda: np.zeros((0, 0)))
    warnings: tuple = ()

    @property
    def shape(self) -> tuple:
        """``(len(y), len(x))``."""
        return self.gamma_l.shape

    @classmethod
    def from_json(cls, d: Mapping) -> "Map":
        """From the object ``pipedyn map --json`` prints (``points`` are y-major)."""
        xs = np.asarray(d["x"]["values"], dtype=float)
        ys = np.asarray(d["y"]["values"], dtype=float)
        shape = (ys.size, xs.size)
        divergence_only = d.get("search") is None
        gamma = np.full(shape, np.nan)
        omega = np.full(shape, complex(np.nan, np.nan))
        order = np.zeros(shape, dtype=int)
        mode = np.zeros(shape, dtype=int)
        kind = np.full(shape, "stable", dtype="<U10")
        errors = np.full(shape, None, dtype=object)
        error = np.full(shape, np.nan)
        u_l = np.full(shape, np.nan)
        points = d["points"]
        if len(points) != xs.size * ys.size:
            raise RuntimeError(f"map: {len(points)} points for a {shape[0]} x {shape[1]} grid")
        for k, p in enumerate(points):
            i, j = divmod(k, xs.size)
            if p.get("error") is not None:
                kind[i, j] = "failed"
                errors[i, j] = p["error"]
                continue
            g = p.get("gamma_l_cr")
            if g is None:
                continue
            gamma[i, j] = g
            if p.get("error_estimate") is not None:
                error[i, j] = p["error_estimate"]
            if p.get("u_l_cr_m_per_s") is not None:
                u_l[i, j] = p["u_l_cr_m_per_s"]
            if divergence_only:
                kind[i, j] = "divergence"
                continue
            kind[i, j] = p["kind"]
            om = p.get("omega")
            if om is not None:
                omega[i, j] = complex(om["re"], om["im"])
            if p.get("order") is not None:
                order[i, j] = int(p["order"])
            if p.get("mode") is not None:
                mode[i, j] = int(p["mode"])
        return cls(
            x_key=d["x"]["key"],
            x=xs,
            y_key=d["y"]["key"],
            y=ys,
            gamma_l=gamma,
            kind=kind,
            omega=omega,
            order=order,
            mode=mode,
            failed=kind == "failed",
            stable=kind == "stable",
            errors=errors,
            gamma_max=float(d["gamma_max"]),
            divergence_only=divergence_only,
            raw=dict(d),
            error=error,
            u_l_m_per_s=u_l,
            warnings=tuple(d.get("warnings", ())),
        )
