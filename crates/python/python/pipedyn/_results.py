"""The typed results of :class:`pipedyn.Case`'s analyses.

Each is a frozen dataclass built from the Rust library's typed report (its
serde form handed over as Python objects, not JSON text): the main values as
typed fields and NumPy arrays, and ``raw``, the report's every field under
the names of ``pipedyn <command> --json``. Here: the results at one Γ_l,
over Γ_l grids, of time and shape analyses and of the registry; those over
another parameter are in :mod:`pipedyn._parametric`. Conventions
(docs/model.md):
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


def _complex_array(re, im) -> np.ndarray:
    return np.asarray(re, dtype=float) + 1j * np.asarray(im, dtype=float)


def _float_array(values) -> np.ndarray:
    return np.array([fnan(v) for v in values], dtype=float)


@dataclass(frozen=True)
class Plugin:
    """A registered model: its ``name``, ``description`` and ``params`` (name, description)."""

    name: str
    description: str
    params: Tuple[Tuple[str, str], ...]


@dataclass(frozen=True)
class Plugins:
    """Every registered boundary model, slip model and term (``pipedyn plugins``).

    Lists of :class:`Plugin`; ``plugins["boundary"]`` works as well.
    """

    boundary: Tuple[Plugin, ...]
    slip: Tuple[Plugin, ...]
    terms: Tuple[Plugin, ...]
    raw: dict = field(repr=False, compare=False, default_factory=dict)

    def __getitem__(self, kind: str):
        if kind not in ("boundary", "slip", "terms"):
            raise KeyError(kind)
        return getattr(self, kind)

    def names(self, kind: str) -> list:
        """The names of one kind (``"boundary"``, ``"slip"``, ``"terms"``)."""
        return [p.name for p in self[kind]]

    @classmethod
    def from_report(cls, d: dict) -> "Plugins":
        def entries(xs):
            return tuple(Plugin(x["name"], x["description"],
                                tuple((p["name"], p["description"]) for p in x["params"]))
                         for x in xs)
        return cls(entries(d["boundary"]), entries(d["slip"]), entries(d["terms"]), raw=d)


@dataclass(frozen=True)
class Modes:
    """The beam eigenvalues μ_i of the case's ends (``pipedyn modes``).

    ``mu`` μ_i, ``mu_over_pi`` μ_i/π, ``beam_omega`` the beam's own ω_i =
    μ_i² (–), ``beam_hz`` in Hz (NaN without units), ``error`` each μ_i's
    error estimate (NaN where none). ``np.asarray(modes)`` is ``mu``.
    """

    mu: np.ndarray
    mu_over_pi: np.ndarray
    beam_omega: np.ndarray
    beam_hz: np.ndarray
    error: np.ndarray
    raw: dict = field(repr=False, compare=False, default_factory=dict)

    def __array__(self, dtype=None, copy=None):
        return self.mu if dtype is None else self.mu.astype(dtype)

    def __len__(self) -> int:
        return len(self.mu)

    @classmethod
    def from_report(cls, d: dict) -> "Modes":
        return cls(
            mu=np.asarray(d["mu"], dtype=float),
            mu_over_pi=np.asarray(d["mu_over_pi"], dtype=float),
            beam_omega=np.asarray(d["beam_omega"], dtype=float),
            beam_hz=_float_array(d["beam_hz"]),
            error=_float_array(d["error_estimate"]),
            raw=d,
        )


@dataclass(frozen=True)
class Frequencies:
    """The complex frequencies at one Γ_l (``pipedyn frequencies``).

    ``omega`` every root with Re ω ≥ 0, ascending in Re ω (complex; as
    computed: damping is never rounded away), ``re_hz``/``im_per_s`` their SI
    values (NaN without units); the lowest orders: ``orders_omega``,
    ``slots`` (slot codes), ``error`` (their error estimates, NaN where
    none); ``pattern`` the slot pattern; ``u_l_m_per_s`` U_l.
    ``np.asarray(result)`` is ``omega``.
    """

    gamma_l: float
    u_l_m_per_s: Optional[float]
    omega: np.ndarray
    re_hz: np.ndarray
    im_per_s: np.ndarray
    orders_omega: np.ndarray
    slots: Tuple[str, ...]
    error: np.ndarray
    pattern: str
    raw: dict = field(repr=False, compare=False, default_factory=dict)
    warnings: Tuple[str, ...] = ()

    def __array__(self, dtype=None, copy=None):
        return self.omega if dtype is None else self.omega.astype(dtype)

    def __len__(self) -> int:
        return len(self.omega)

    @classmethod
    def from_report(cls, d: dict) -> "Frequencies":
        w = d["omega"]
        o = d["orders"]
        return cls(
            gamma_l=d["gamma_l"],
            u_l_m_per_s=d["u_l_m_per_s"],
            omega=np.array([complex(x["re"], x["im"]) for x in w], dtype=complex),
            re_hz=_float_array([x["re_hz"] for x in w]),
            im_per_s=_float_array([x["im_per_s"] for x in w]),
            orders_omega=np.array([complex(x["re"], x["im"]) for x in o], dtype=complex),
            slots=tuple(x["slot"] for x in o),
            error=_float_array([x["error_estimate"] for x in o]),
            pattern=d["pattern"],
            raw=d,
            warnings=tuple(d["warnings"]),
        )


@dataclass(frozen=True)
class Event:
    """A change of slot pattern along Γ_l (``pipedyn events``' ``events[i]``).

    ``from_``/``to`` the patterns, ``label`` the paper's name where its
    rules apply (``V_cr1`` …), ``error`` the estimate of ``gamma_l``.
    """

    gamma_l: float
    u_l_m_per_s: Optional[float]
    from_: str
    to: str
    label: Optional[str]
    labels: Tuple[str, ...]
    raw: dict = field(repr=False, compare=False, default_factory=dict)
    error: Optional[float] = None

    @classmethod
    def from_report(cls, e: dict) -> "Event":
        return cls(
            gamma_l=e["gamma_l"],
            u_l_m_per_s=e.get("u_l_m_per_s"),
            from_=e["from"],
            to=e["to"],
            label=e.get("label"),
            labels=tuple(e.get("labels") or ()),
            raw=e,
            error=e.get("error_estimate"),
        )


@dataclass(frozen=True)
class Instability:
    """A change of one mode's stability (``events``' ``instabilities[i]``).

    ``transition`` ``"onset"``, ``"restabilization"`` or a change of kind,
    ``kind`` of the root after it, ``mode`` the mode (a branch followed from
    Γ_l = 0) and ``order`` its rank there, ``error`` the estimate of
    ``gamma_l``.
    """

    gamma_l: float
    u_l_m_per_s: Optional[float]
    transition: str
    kind: Optional[str]
    mode: Optional[int]
    order: Optional[int]
    label: str
    error: Optional[float]
    raw: dict = field(repr=False, compare=False, default_factory=dict)

    @classmethod
    def from_report(cls, e: dict) -> "Instability":
        return cls(
            gamma_l=e["gamma_l"],
            u_l_m_per_s=e.get("u_l_m_per_s"),
            transition=e.get("transition"),
            kind=e.get("kind"),
            mode=e.get("mode"),
            order=e.get("order"),
            label=e.get("label"),
            error=e.get("error_estimate"),
            raw=e,
        )


class Events(list):
    """The :class:`Event` list of ``pipedyn events`` (ascending in Γ_l), with
    ``instabilities`` (each mode's :class:`Instability` changes), ``raw`` and
    ``warnings``."""

    instabilities: Tuple[Instability, ...]
    raw: dict
    warnings: Tuple[str, ...]

    @classmethod
    def from_report(cls, d: dict) -> "Events":
        out = cls(Event.from_report(e) for e in d["events"])
        out.instabilities = tuple(Instability.from_report(i) for i in d["instabilities"])
        out.raw = d
        out.warnings = tuple(d["warnings"])
        return out


@dataclass(frozen=True)
class Sweep:
    """ω of the lowest orders over a grid of Γ_l (``pipedyn sweep``).

    Arrays of shape ``(len(gamma_l), orders)``: ``omega`` (complex; NaN
    where a point failed), ``error`` its error estimates (NaN where none, or
    with ``estimate=False``), ``re_hz``, ``im_per_s`` (NaN without units),
    ``branch`` the mode each order belongs to (0: unlabelled), ``slot`` the
    slot codes (str), ``mode_omega`` ω of mode j + 1 (a branch followed from
    Γ_l = 0: ``mode_omega[:, 0]`` is mode 1, whatever its rank). Per point:
    ``gamma_l``, ``u_l_m_per_s``, ``pattern``. ``events`` the pattern changes
    in the range (with ``events=True``), ``failed`` ``(index, message)`` of
    the failed points. ``np.asarray(sweep)`` is ``omega``.
    """

    gamma_l: np.ndarray
    omega: np.ndarray
    error: np.ndarray
    re_hz: np.ndarray
    im_per_s: np.ndarray
    branch: np.ndarray
    slot: np.ndarray
    mode_omega: np.ndarray
    u_l_m_per_s: np.ndarray
    pattern: Tuple[Optional[str], ...]
    events: Tuple[Event, ...]
    failed: Tuple[Tuple[int, str], ...]
    raw: dict = field(repr=False, compare=False, default_factory=dict)
    warnings: Tuple[str, ...] = ()

    def __array__(self, dtype=None, copy=None):
        return self.omega if dtype is None else self.omega.astype(dtype)

    @property
    def shape(self) -> tuple:
        """``(len(gamma_l), orders)``."""
        return self.omega.shape

    @classmethod
    def from_arrays(cls, gamma_l: np.ndarray, d: dict) -> "Sweep":
        k = d["orders"]
        slot = np.full((len(gamma_l), k), "", dtype="U2")
        for i, row in enumerate(d["slot"]):
            slot[i, : len(row)] = row
        raw = {key: d[key] for key in ("case", "estimate", "orders")}
        return cls(
            gamma_l=gamma_l,
            omega=d["omega"],
            error=d["error"],
            re_hz=d["re_hz"],
            im_per_s=d["im_per_s"],
            branch=d["branch"],
            slot=slot,
            mode_omega=d["mode_omega"],
            u_l_m_per_s=d["u_l_m_per_s"],
            pattern=tuple(d["pattern"]),
            events=tuple(Event.from_report(e) for e in d["events"]),
            failed=tuple(tuple(f) for f in d["failed"]),
            raw=raw,
            warnings=tuple(d["warnings"]),
        )


@dataclass(frozen=True)
class Response:
    """The exact free response w(X = at, τ) (``pipedyn response``).

    ``tau``, ``w`` (–), ``t_s`` (s) and ``w_m`` (m) (NaN without units),
    ``at`` X = x/L, ``residual`` and ``cancellation`` of the modal solution,
    ``error`` its error estimate, ``energy`` (with ``energy=True``) a
    structured array of kinetic, strain, gravity, flow work and total per
    τ, ``field_x``/``field_w`` (with ``field=True``) w(x, τ) of shape
    (len(tau), points), ``initial`` how the initial shapes were given and
    their projection errors. ``np.asarray(response)`` is ``w``.
    """

    gamma_l: float
    u_l_m_per_s: Optional[float]
    at: float
    tau: np.ndarray
    w: np.ndarray
    t_s: np.ndarray
    w_m: np.ndarray
    residual: float
    cancellation: float
    error: Optional[float]
    energy: Optional[np.ndarray]
    field_x: Optional[np.ndarray]
    field_w: Optional[np.ndarray]
    initial: Optional[dict]
    raw: dict = field(repr=False, compare=False, default_factory=dict)
    warnings: Tuple[str, ...] = ()

    def __array__(self, dtype=None, copy=None):
        return self.w if dtype is None else self.w.astype(dtype)

    @classmethod
    def from_report(cls, d: dict) -> "Response":
        energy = None
        if d.get("energy") is not None:
            names = list(d["energy"][0].keys()) if d["energy"] else ["tau", "kinetic", "strain",
                                                                      "gravity", "total"]
            energy = np.array([tuple(e[n] for n in names) for e in d["energy"]],
                              dtype=[(n, "f8") for n in names])
        return cls(
            gamma_l=d["gamma_l"],
            u_l_m_per_s=d["u_l_m_per_s"],
            at=d["at"],
            tau=np.asarray(d["tau"], dtype=float),
            w=np.asarray(d["w"], dtype=float),
            t_s=_float_array(d["t_s"]),
            w_m=_float_array(d["w_m"]),
            residual=d["residual"],
            cancellation=d["cancellation"],
            error=d["error_estimate"],
            energy=energy,
            field_x=d.get("field_x"),
            field_w=d.get("field_w"),
            initial=d.get("initial"),
            raw={k: v for k, v in d.items() if k not in ("field_x", "field_w")},
            warnings=tuple(d["warnings"]),
        )


@dataclass(frozen=True)
class Shapes:
    """The mode shapes at one Γ_l (``pipedyn shapes``).

    ``x`` the grid (x/L), ``re``/``im`` arrays (orders, points) of each
    order's complex shape, ``omega`` ω per order, ``hz`` Re ω in Hz,
    ``slots``, ``x_max`` where |w| is largest, ``error`` the estimates
    ``{"omega", "shape"}`` per order.
    """

    gamma_l: float
    u_l_m_per_s: Optional[float]
    x: np.ndarray
    re: np.ndarray
    im: np.ndarray
    omega: np.ndarray
    hz: np.ndarray
    slots: Tuple[str, ...]
    x_max: np.ndarray
    error: Tuple[dict, ...]
    raw: dict = field(repr=False, compare=False, default_factory=dict)
    warnings: Tuple[str, ...] = ()

    @classmethod
    def from_report(cls, d: dict) -> "Shapes":
        s = d["shapes"]
        return cls(
            gamma_l=d["gamma_l"],
            u_l_m_per_s=d["u_l_m_per_s"],
            x=np.asarray(d["x"], dtype=float),
            re=np.array([e["re"] for e in s], dtype=float).reshape(len(s), -1),
            im=np.array([e["im"] for e in s], dtype=float).reshape(len(s), -1),
            omega=np.array([omega(e["omega"]) for e in s], dtype=complex),
            hz=_float_array([e["hz"] for e in s]),
            slots=tuple(e["slot"] for e in s),
            x_max=np.array([e["x_max"] for e in s], dtype=float),
            error=tuple(e["error_estimate"] for e in s),
            raw=d,
            warnings=tuple(d["warnings"]),
        )


@dataclass(frozen=True)
class Tables:
    """The paper's Tables 1, 2 and 5 as lists of rows (dicts), as ``reproduce --json``."""

    table1: list
    table2: list
    table5: list
    within_tolerance: bool
    raw: dict = field(repr=False, compare=False, default_factory=dict)
