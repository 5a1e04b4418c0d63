"""The results of analyses over a parameter: truncation order N_W
(:class:`Convergence`), ε_g and slip model (:class:`CompareSlip`), one case
key (:func:`curve_array`) and samples of case keys (:class:`Study`).

Conventions as in :mod:`pipedyn._results`.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Optional, Tuple

import numpy as np

from ._results import _complex_array, _float_array, fnan, omega


@dataclass(frozen=True)
class ConvergenceRow:
    """One truncation order N_W of ``convergence``.

    ``omega`` ω of the reported orders (complex), ``re_hz`` Re ω in Hz,
    ``slots`` their slot codes, ``relative_change`` of Re ω against the
    largest N_W, ``error`` |ω − ω_ref| (max over orders) against the
    collocation reference, ``gamma_l_cr`` and its error, ``error_estimate``
    the row's own estimates ``{"omega", "gamma_l_cr"}`` (None for a failed
    row), ``failure`` why the row failed (None otherwise).
    """

    n_w: int
    omega: np.ndarray
    raw: dict = field(repr=False, compare=False, default_factory=dict)
    re_hz: np.ndarray = field(default_factory=lambda: np.zeros(0))
    slots: Tuple[str, ...] = ()
    relative_change: np.ndarray = field(default_factory=lambda: np.zeros(0))
    gamma_l_cr: Optional[float] = None
    error: Optional[float] = None
    gamma_l_cr_error: Optional[float] = None
    error_estimate: Optional[dict] = None
    failure: Optional[str] = None

    @classmethod
    def from_report(cls, r: dict) -> "ConvergenceRow":
        return cls(
            n_w=r["modes"],
            omega=_complex_array(r["re"], r["im"]),
            raw=r,
            re_hz=_float_array(r["re_hz"]),
            slots=tuple(o["slot"] for o in r["orders"]),
            relative_change=_float_array(r["relative_change"]),
            gamma_l_cr=r["gamma_l_cr"],
            error=r["error"],
            gamma_l_cr_error=r["gamma_l_cr_error"],
            error_estimate=r["error_estimate"],
            failure=r["failure"],
        )


@dataclass(frozen=True)
class Convergence:
    """ω and Γ_l,cr against the truncation order N_W (``pipedyn convergence``).

    ``rows`` one :class:`ConvergenceRow` per N_W (the object iterates over
    them), ``reference`` the collocation reference ``{"method", "main",
    "check", "self_error"}``, ``gamma_l`` where ω is compared and
    ``u_l_m_per_s`` its U_l.
    """

    gamma_l: float
    u_l_m_per_s: Optional[float]
    rows: Tuple[ConvergenceRow, ...]
    reference: dict
    raw: dict = field(repr=False, compare=False, default_factory=dict)
    warnings: Tuple[str, ...] = ()

    def __iter__(self):
        return iter(self.rows)

    def __len__(self) -> int:
        return len(self.rows)

    def __getitem__(self, i):
        return self.rows[i]

    @classmethod
    def from_report(cls, d: dict) -> "Convergence":
        return cls(
            gamma_l=d["gamma_l"],
            u_l_m_per_s=d["u_l_m_per_s"],
            rows=tuple(ConvergenceRow.from_report(r) for r in d["rows"]),
            reference=d["reference"],
            raw=d,
            warnings=tuple(d["warnings"]),
        )


@dataclass(frozen=True)
class SlipModelRow:
    """One slip model of ``compare_slip``: arrays over ``eps_g``.

    ``gamma_l`` Γ_l,cr (NaN where stable, failed or skipped), ``kind``
    (``"divergence"``, ``"flutter"``, ``"stable"``, ``"failed"``; with
    ``divergence_only`` a found Γ_l,cr is ``"divergence"``), ``omega`` ω at
    onset, ``order`` and ``mode`` (0 where none), ``error`` the error
    estimates (NaN where none), ``messages`` why a cell failed (None
    elsewhere), ``skipped`` why the whole model was skipped (None if not).
    """

    model: str
    velocity_dependent: bool
    skipped: Optional[str]
    gamma_l: np.ndarray
    kind: np.ndarray
    omega: np.ndarray
    order: np.ndarray
    mode: np.ndarray
    error: np.ndarray
    messages: Tuple[Optional[str], ...]
    raw: dict = field(repr=False, compare=False, default_factory=dict)

    @classmethod
    def from_report(cls, m: dict, n: int) -> "SlipModelRow":
        g = m.get("gamma_l_cr") or [None] * n
        onset = m.get("onset") or [None] * n
        errors = m.get("errors") or [None] * n
        kinds = []
        for i in range(n):
            if errors[i] is not None:
                kinds.append("failed")
            elif g[i] is None:
                kinds.append("stable")
            elif onset[i] is not None:
                kinds.append(onset[i]["kind"])
            else:
                kinds.append("divergence")
        return cls(
            model=m["model"],
            velocity_dependent=bool(m["velocity_dependent"]),
            skipped=m["skipped"],
            gamma_l=_float_array(g),
            kind=np.array(kinds, dtype=str) if n else np.zeros(0, dtype=str),
            omega=np.array([complex("nan") if o is None else omega(o["omega"]) for o in onset],
                           dtype=complex),
            order=np.array([0 if o is None else o["order"] for o in onset], dtype=int),
            mode=np.array([0 if o is None else o["mode"] for o in onset], dtype=int),
            error=_float_array(m.get("error_estimate") or [None] * n),
            messages=tuple(errors),
            raw=m,
        )


@dataclass(frozen=True)
class CompareSlip:
    """Γ_l,cr against ε_g under every registered slip model (``pipedyn compare-slip``).

    ``eps_g`` the ε_g values, ``models`` one :class:`SlipModelRow` per model
    (also by name: ``result["zivi"]``), ``search`` what each cell searched,
    ``failed`` the number of failed cells.
    """

    eps_g: np.ndarray
    models: Tuple[SlipModelRow, ...]
    gamma_max: float
    search: str
    failed: int
    raw: dict = field(repr=False, compare=False, default_factory=dict)
    warnings: Tuple[str, ...] = ()

    def __getitem__(self, name: str) -> SlipModelRow:
        for m in self.models:
            if m.model == name:
                return m
        raise KeyError(name)

    @classmethod
    def from_report(cls, d: dict) -> "CompareSlip":
        n = len(d["eps_g"])
        return cls(
            eps_g=np.asarray(d["eps_g"], dtype=float),
            models=tuple(SlipModelRow.from_report(m, n) for m in d["models"]),
            gamma_max=d["gamma_max"],
            search=d["search"],
            failed=d["failed"],
            raw=d,
            warnings=tuple(d["warnings"]),
        )


#: The fields of :meth:`pipedyn.Case.curve`'s structured array.
CURVE_DTYPE = [("value", "f8"), ("gamma_l", "f8"), ("transition", "U15"), ("kind", "U10"),
               ("re_omega", "f8"), ("im_omega", "f8"), ("mode", "i8"), ("error", "f8")]


def curve_array(d: dict) -> np.ndarray:
    """The curve report's ``changes`` as a structured array (:data:`CURVE_DTYPE`)."""
    return np.array([(c["value"], c["gamma_l"], c["transition"], c["kind"],
                      c["omega"]["re"], c["omega"]["im"], c.get("mode") or 0,
                      fnan(c.get("error_estimate"))) for c in d["changes"]], dtype=CURVE_DTYPE)


@dataclass(frozen=True, eq=False)
class Study:
    """One scalar analysis over N samples of case keys (:meth:`pipedyn.Case.study`).

    Arrays of length N, in sample order: ``gamma_l`` Γ_l,cr (NaN where
    stable or failed), ``kind`` (``"divergence"``, ``"flutter"``,
    ``"stable"``, ``"failed"``; with ``analysis="divergence"``:
    ``"divergence"``, ``"no_divergence"``, ``"failed"``), ``omega`` ω at onset (NaN where none),
    ``error`` the estimate of Γ_l,cr (NaN where none), ``u_l_m_per_s``,
    ``order`` and ``mode`` (0 where none), ``messages`` why a sample failed
    (None elsewhere); ``samples`` the inputs ``{key: array}``. A study
    computed in pieces and joined with :meth:`concat` equals the whole one
    (:meth:`equals`).
    """

    samples: dict
    gamma_l: np.ndarray
    kind: np.ndarray
    omega: np.ndarray
    error: np.ndarray
    u_l_m_per_s: np.ndarray
    order: np.ndarray
    mode: np.ndarray
    messages: Tuple[Optional[str], ...]
    analysis: str = "critical"
    summary: dict = field(default_factory=dict, repr=False)
    warnings: Tuple[str, ...] = ()

    def __len__(self) -> int:
        return len(self.gamma_l)

    def quantiles(self, q=(0.05, 0.25, 0.5, 0.75, 0.95)) -> dict:
        """Quantiles of Γ_l,cr over the samples with an onset (NumPy's linear definition)."""
        from .sampling import quantiles

        return quantiles(self.gamma_l, q)

    def probabilities(self) -> dict:
        """The fraction of samples of each kind."""
        from .sampling import probabilities

        return probabilities(self.kind)

    def equals(self, other: "Study") -> bool:
        """True if every array is identical (NaN equal to NaN) and the samples are the same."""
        def same(a, b):
            a, b = np.asarray(a), np.asarray(b)
            if a.shape != b.shape:
                return False
            if a.dtype.kind in "fc":
                return bool(np.array_equal(a, b, equal_nan=True))
            return bool(np.array_equal(a, b))
        return (self.samples.keys() == other.samples.keys()
                and all(same(self.samples[k], other.samples[k]) for k in self.samples)
                and all(same(getattr(self, f), getattr(other, f))
                        for f in ("gamma_l", "kind", "omega", "error", "u_l_m_per_s", "order",
                                  "mode"))
                and self.messages == other.messages)

    @classmethod
    def concat(cls, parts) -> "Study":
        """The studies of consecutive chunks of samples joined, in order."""
        parts = list(parts)
        if not parts:
            raise ValueError("parts is empty: give at least one Study")
        keys = list(parts[0].samples)
        return cls(
            samples={k: np.concatenate([p.samples[k] for p in parts]) for k in keys},
            gamma_l=np.concatenate([p.gamma_l for p in parts]),
            kind=np.concatenate([p.kind for p in parts]),
            omega=np.concatenate([p.omega for p in parts]),
            error=np.concatenate([p.error for p in parts]),
            u_l_m_per_s=np.concatenate([p.u_l_m_per_s for p in parts]),
            order=np.concatenate([p.order for p in parts]),
            mode=np.concatenate([p.mode for p in parts]),
            messages=tuple(m for p in parts for m in p.messages),
            analysis=parts[0].analysis,
            warnings=tuple(w for p in parts for w in p.warnings),
        )

    @classmethod
    def from_arrays(cls, samples: dict, d: dict) -> "Study":
        return cls(
            samples=samples,
            gamma_l=d["gamma_l_cr"],
            kind=np.asarray(d["kind"], dtype="U13"),
            omega=d["omega"],
            error=d["error_estimate"],
            u_l_m_per_s=d["u_l_cr_m_per_s"],
            order=d["order"],
            mode=d["mode"],
            messages=tuple(d["message"]),
            analysis=d["analysis"],
            summary=d["summary"],
            warnings=tuple(d["warnings"]),
        )
