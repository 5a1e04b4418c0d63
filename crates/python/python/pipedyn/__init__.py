"""pipedyn: linear dynamics and stability of pipes conveying gas-liquid two-phase flow.

A NumPy front to the pipedyn Rust library (Fu et al., J. Mar. Sci. Eng. 2025,
13, 1524, and beyond). Every analysis of the ``pipedyn`` command line is a
method of :class:`Case` and returns exactly the numbers ``pipedyn <command>
--json`` prints: the same Rust code runs in-process, with the GIL released and
in parallel inside Rust.

Conventions (docs/model.md): everything is dimensionless unless a name says
otherwise (``u_l_m_per_s``, ``hz``). Γ_l (``gamma_l``) is the dimensionless
liquid velocity. A complex frequency ω = Re ω + i·Im ω belongs to
w̄ ∝ e^(iωτ): Re ω is the frequency, **Im ω < 0 is growth**.

Errors: bad input raises :class:`ValueError`, a failed computation
:class:`RuntimeError`, each with the command line's one-line message.

>>> import pipedyn
>>> print(pipedyn.Case.paper().critical().gamma_l)
6.488936
"""

from __future__ import annotations

import json
import math
import warnings
from dataclasses import dataclass, field
from os import PathLike, fspath
from typing import Any, Iterable, Mapping, Optional, Sequence, Tuple, Union

import numpy as np

from . import _pipedyn

__all__ = [
    "Case",
    "Critical",
    "GammaL",
    "Event",
    "ConvergenceRow",
    "Tables",
    "plugins",
    "reproduce",
    "__version__",
]

__version__: str = _pipedyn.__version__


def _run(args: Sequence[str], case_toml: Optional[str] = None) -> dict:
    """Runs ``pipedyn <args> --json`` in-process and parses its object."""
    return json.loads(_pipedyn.run_json([str(a) for a in args], case_toml))


def _number(v: float) -> str:
    """A float as text that parses back to the same double."""
    v = float(v)
    if math.isnan(v):
        return "nan"
    if math.isinf(v):
        return "inf" if v > 0 else "-inf"
    return repr(v)


def _toml_value(v: Any) -> str:
    """A Python value as a TOML value for ``--set KEY=VALUE``."""
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, (int, np.integer)):
        return str(int(v))
    if isinstance(v, (float, np.floating)):
        return _number(float(v))
    if isinstance(v, str):
        # A JSON string is a valid TOML basic string.
        return json.dumps(v)
    raise TypeError(f"case value must be a bool, number or string, not {type(v).__name__}")


def _values(values: Iterable[float], name: str) -> str:
    """A comma list of numbers for a range flag."""
    arr = np.asarray(values, dtype=float).ravel()
    if arr.size == 0:
        raise ValueError(f"{name} is empty: give at least one value")
    return ",".join(_number(x) for x in arr)


def _omega(d: Mapping[str, Any]) -> complex:
    return complex(d["re"], d["im"])


class GammaL(float):
    """A Γ_l (dimensionless liquid velocity) that prints as ``pipedyn critical`` does.

    ``str()`` and ``print()`` give 6 decimals, the command's table format
    (``6.488936``); everything else is the full double the command's JSON
    holds: ``repr()``, ``float()``, arithmetic (which returns plain floats),
    comparisons and any explicit format such as ``f"{x:.12f}"``.
    """

    __slots__ = ()

    def __str__(self) -> str:
        return f"{float(self):.6f}"

    def __format__(self, spec: str) -> str:
        return str(self) if spec == "" else float.__format__(float(self), spec)

    def __repr__(self) -> str:
        return float.__repr__(float(self))


@dataclass(frozen=True)
class Critical:
    """The first loss of stability up to ``gamma_max``.

    ``gamma_l`` is Γ_l,cr (a :class:`GammaL`: prints with 6 decimals, is the
    full double otherwise; None if the system stays stable); ``kind`` is
    ``"divergence"`` or ``"flutter"``; ``order`` the 1-based rank at onset
    (an order, not a mode); ``mode`` the 1-based mode that goes unstable
    (its branch followed from Γ_l = 0; ``coupled_with`` the partner mode of
    a coupled-mode flutter); ``omega`` the complex frequency at onset;
    ``u_l_m_per_s`` the liquid velocity in m/s (None for a dimensionless
    case).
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


@dataclass(frozen=True)
class Event:
    """A change of stability along Γ_l, with the fields of ``events --json``."""

    gamma_l: float
    u_l_m_per_s: Optional[float]
    from_: str
    to: str
    label: Optional[str]
    labels: Tuple[str, ...]
    raw: dict = field(repr=False, compare=False, default_factory=dict)


@dataclass(frozen=True)
class ConvergenceRow:
    """One truncation order of ``convergence``: ω of the reported orders."""

    n_w: int
    omega: np.ndarray
    raw: dict = field(repr=False, compare=False, default_factory=dict)


@dataclass(frozen=True)
class Tables:
    """The paper's Tables 1, 2 and 5 as lists of rows (dicts), as ``reproduce --json``."""

    table1: list
    table2: list
    table5: list
    within_tolerance: bool
    raw: dict = field(repr=False, compare=False, default_factory=dict)


class Case:
    """A validated case: the pipe, the fluid, the end conditions and the solver settings.

    Build one with :meth:`paper` (the paper's pipe, Table 3), :meth:`from_file`
    or :meth:`from_toml`, then derive variants with :meth:`with_` using the
    dotted keys of ``--set`` (``case.with_(**{"fluid.eps_g": 0.9})``). A case
    is immutable; every method leaves it unchanged.
    """

    __slots__ = ("_path", "_toml", "_overrides")

    def __init__(self, *, _path: Optional[str] = None, _toml: Optional[str] = None,
                 _overrides: Tuple[Tuple[str, str], ...] = ()) -> None:
        self._path = _path
        self._toml = _toml
        self._overrides = _overrides
        # Validate now, so that a bad key fails where it was written.
        self._call(["modes"])

    # ---------------------------------------------------------- building

    @classmethod
    def paper(cls) -> "Case":
        """The paper's case (Fu et al. 2025, Table 3: ε_g = 0.5, r1 = r2 = 0.5, N_W = 10)."""
        return cls()

    @classmethod
    def from_file(cls, path: Union[str, PathLike]) -> "Case":
        """A case file (TOML, SI units; the same format as ``--case``)."""
        return cls(_path=fspath(path))

    @classmethod
    def from_toml(cls, text: str) -> "Case":
        """A case from TOML text (the same format as a case file)."""
        if not isinstance(text, str):
            raise TypeError("from_toml takes the TOML text as a str")
        return cls(_toml=text)

    def with_(self, **overrides: Any) -> "Case":
        """A copy with case keys overridden, e.g. ``with_(**{"fluid.eps_g": 0.9})``.

        Keys are the dotted keys of ``--set``; values are numbers, booleans or
        strings. Raises ValueError for an unknown key or a value out of range.
        """
        extra = tuple((str(k), _toml_value(v)) for k, v in overrides.items())
        return Case(_path=self._path, _toml=self._toml, _overrides=self._overrides + extra)

    def set(self, key: str, value: Any) -> "Case":
        """A copy with one case key overridden (``with_`` for a single key)."""
        return self.with_(**{key: value})

    def _case_args(self) -> list:
        args = []
        if self._path is not None:
            args += ["--case", self._path]
        for k, v in self._overrides:
            args += ["--set", f"{k}={v}"]
        return args

    def _call(self, args: Sequence[str]) -> dict:
        return _run(list(args) + self._case_args(), self._toml)

    def __repr__(self) -> str:
        src = self._path or ("<toml>" if self._toml is not None else "paper")
        sets = ", ".join(f"{k}={v}" for k, v in self._overrides)
        return f"Case({src}{', ' + sets if sets else ''})"

    def summary(self) -> dict:
        """The case's main parameters (β_l, β_g, γ, K, α, ends, N_W …) as a dict."""
        return self._call(["modes"])["case"]

    # ---------------------------------------------------------- analyses

    def modes(self) -> np.ndarray:
        """Eigenvalues μ_i of the end conditions (the beam's auxiliary problem), float array."""
        return np.asarray(self._call(["modes"])["mu"], dtype=float)

    def frequencies(self, gamma_l: float) -> np.ndarray:
        """The complex frequencies ω with Re ω ≥ 0 at Γ_l, ascending in Re ω (complex array)."""
        d = self._call(["frequencies", "--gamma-l", _number(gamma_l)])
        return np.array([_omega(w) for w in d["omega"]], dtype=complex)

    def critical(self, gamma_max: Optional[float] = None) -> Critical:
        """The first loss of stability on [0, gamma_max] (default: solver.gamma_max)."""
        args = ["critical"]
        if gamma_max is not None:
            args += ["--gamma-max", _number(gamma_max)]
        d = self._call(args)
        om = d.get("omega")
        g = d["gamma_l_cr"]
        return Critical(
            gamma_l=None if g is None else GammaL(g),
            kind=d.get("kind"),
            order=d.get("order"),
            omega=None if om is None else _omega(om),
            u_l_m_per_s=d["u_l_cr_m_per_s"],
            gamma_max=d["gamma_max"],
            raw=d,
            mode=d.get("mode"),
            coupled_with=d.get("coupled_with"),
        )

    def events(self, gamma_max: Optional[float] = None, *, orders: Optional[int] = None,
               step: Optional[float] = None, resolution: Optional[float] = None) -> list:
        """Every change of stability on [0, gamma_max], ascending in Γ_l (list of Event)."""
        args = ["events"]
        for flag, v in (("--gamma-max", gamma_max), ("--step", step), ("--resolution", resolution)):
            if v is not None:
                args += [flag, _number(v)]
        if orders is not None:
            args += ["--orders", str(int(orders))]
        d = self._call(args)
        return [
            Event(
                gamma_l=e["gamma_l"],
                u_l_m_per_s=e.get("u_l_m_per_s"),
                from_=e.get("from"),
                to=e.get("to"),
                label=e.get("label"),
                labels=tuple(e.get("labels") or ()),
                raw=e,
            )
            for e in d["events"]
        ]

    def sweep(self, gamma_l: Iterable[float], orders: int = 4, *, error_estimate: bool = False):
        """ω of the lowest ``orders`` orders at each Γ_l: complex array of shape (len(gamma_l), orders).

        The numbers of ``pipedyn sweep --no-events --json`` (its
        ``points[i].orders[j]``), computed in parallel in Rust with the GIL
        released and handed over as a flat buffer (no JSON). A point whose
        solve failed is a row of NaN and raises a :class:`RuntimeWarning`
        naming it.

        ``error_estimate=True`` returns ``(omega, error)``: ``error`` the
        float array of the same shape with each root's estimated error
        (``points[i].orders[j].error_estimate``, docs/model.md §17; NaN where
        none could be made), at about 0.7× more work.
        """
        grid = np.ascontiguousarray(np.asarray(gamma_l, dtype=np.float64).ravel())
        k, raw, errors, failed = _pipedyn.sweep(
            self._case_args(), self._toml, grid.tobytes(), int(orders), bool(error_estimate)
        )
        out = np.frombuffer(raw, dtype=np.complex128).reshape(grid.size, k)
        if failed:
            i, msg = failed[0]
            warnings.warn(
                f"{len(failed)} of {grid.size} sweep points failed (NaN rows); "
                f"first at gamma_l = {grid[i]!r}: {msg}",
                RuntimeWarning,
                stacklevel=2,
            )
        if error_estimate:
            return out, np.frombuffer(errors, dtype=np.float64).reshape(grid.size, k)
        return out

    def map(self, x: Tuple[str, Iterable[float]], y: Tuple[str, Iterable[float]],
            gamma_max: Optional[float] = None, *, divergence_only: bool = False) -> "_map.Map":
        """The first loss of stability over a grid of two case keys (``pipedyn map --json``).

        ``x`` and ``y`` are ``(key, values)``, e.g. ``("boundary.top.r", np.linspace(0, 1, 11))``.
        Returns a :class:`pipedyn._map.Map` of arrays of shape (len(y), len(x)):
        ``gamma_l`` (Γ_l,cr of the first instability of any kind, NaN where
        stable up to gamma_max or failed), ``kind`` ("divergence", "flutter",
        "stable" or "failed"), ``omega`` (ω at onset) and ``order``, with the
        masks ``stable`` and ``failed`` and each failed cell's reason in
        ``errors``. ``divergence_only=True``: the first divergence alone
        (det K = 0, blind to flutter, as before), Γ_l,cr and kind only.
        """
        from . import _map

        args = ["map", "--x", f"{x[0]}={_values(x[1], 'x')}", "--y", f"{y[0]}={_values(y[1], 'y')}"]
        if gamma_max is not None:
            args += ["--gamma-max", _number(gamma_max)]
        if divergence_only:
            args.append("--divergence-only")
        return _map.Map.from_json(self._call(args))

    def curve(self, key: str, values: Iterable[float], gamma_max: Optional[float] = None,
              gamma_l: Optional[float] = None, *, resolution: Optional[float] = None) -> np.ndarray:
        """Every stability change over one case key (``pipedyn curve --json``): a structured array.

        One row per change, fields ``value`` (the key's value), ``gamma_l``,
        ``transition`` (``"onset"``, ``"restabilization"``, ``"kind-change"``),
        ``kind`` (``"divergence"``, ``"flutter"``: the root that changes),
        ``re_omega`` and ``im_omega`` (ω of that root at the change; Im ω < 0
        is growth). By default (or with ``gamma_max``) every Γ_l on
        [0, gamma_max] for each value; with ``gamma_l`` Γ_l is held fixed and
        each key value where the stability changes is located by bisection
        (to ``resolution``; ``gamma_l`` is then the fixed Γ_l). Values
        without a change have no row. Raises ValueError for bad input (both
        ``gamma_max`` and ``gamma_l``, an unknown key) and RuntimeError if a
        value failed.

        >>> c = Case.paper().curve("fluid.eps_g", [0.2, 0.5], gamma_max=10)
        >>> str(c["transition"][0]), str(c["kind"][0])
        ('onset', 'divergence')
        """
        args = ["curve", "--x", f"{key}={_values(values, 'values')}"]
        for flag, v in (("--gamma-max", gamma_max), ("--gamma-l", gamma_l),
                        ("--resolution", resolution)):
            if v is not None:
                args += [flag, _number(v)]
        d = self._call(args)
        dtype = [("value", "f8"), ("gamma_l", "f8"), ("transition", "U15"), ("kind", "U10"),
                 ("re_omega", "f8"), ("im_omega", "f8")]
        return np.array([(c["value"], c["gamma_l"], c["transition"], c["kind"],
                          c["omega"]["re"], c["omega"]["im"]) for c in d["changes"]], dtype=dtype)

    def response(self, gamma_l: float, tau: Iterable[float], at: float = 0.5,
                 v0: Optional[float] = None) -> np.ndarray:
        """Free response w(x = at, τ) from w = 0, ∂w/∂τ = v0 sin(πx), exact (float array)."""
        args = ["response", "--gamma-l", _number(gamma_l), "--tau", _values(tau, "tau"),
                "--at", _number(at)]
        if v0 is not None:
            args += ["--v0", _number(v0)]
        return np.asarray(self._call(args)["w"], dtype=float)

    def convergence(self, gamma_l: Optional[float] = None, *, orders: Optional[int] = None) -> list:
        """Frequencies against truncation order N_W (list of ConvergenceRow, ω of each order)."""
        args = ["convergence"]
        if gamma_l is not None:
            args += ["--gamma-l", _number(gamma_l)]
        if orders is not None:
            args += ["--orders", str(int(orders))]
        d = self._call(args)
        rows = []
        for r in d["rows"]:
            n_w = r.get("modes", r.get("n_w"))
            rows.append(ConvergenceRow(
                n_w=n_w,
                omega=np.array([complex(a, b) for a, b in zip(r["re"], r["im"])], dtype=complex),
                raw=r,
            ))
        return rows

    def reproduce(self) -> Tables:
        """The paper's Tables 1, 2 and 5 (always on the paper's case; see :func:`reproduce`)."""
        return reproduce()


def reproduce() -> Tables:
    """Tables 1, 2 and 5 of the paper, computed and compared (``reproduce --json``)."""
    d = _run(["reproduce", "--no-figures"])
    return Tables(
        table1=d["table1"]["rows"],
        table2=d["table2"]["rows"],
        table5=d["table5"]["rows"],
        within_tolerance=bool(d["within_tolerance"]),
        raw=d,
    )


def plugins() -> dict:
    """Every registered boundary and slip model: ``{"boundary": [...], "slip": [...]}``.

    Each entry has ``name``, ``params`` and ``description``.
    """
    d = _run(["plugins"])
    return {"boundary": d["boundary"], "slip": d["slip"]}
