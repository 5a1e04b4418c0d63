"""The :class:`Case` of the Python front: a validated case bound to the Rust library."""

from __future__ import annotations

import re as _re
import warnings as _warnings
from os import PathLike, fsdecode, fspath, path as _path
from typing import Any, Iterable, Mapping, Optional, Sequence, Tuple, Union

import numpy as np

from . import _args, _parametric, _pipedyn, _results
from ._args import ArgumentTypeError

__all__ = ["ArgumentTypeError", "Case", "PipedynWarning", "plugins", "reproduce"]


class PipedynWarning(UserWarning):
    """A warning of the library: an estimate above ``solver.tolerance``, an
    ``auto`` truncation short of it, a suspicious case value."""


def _warn(lines: Sequence[str], stacklevel: int = 3) -> None:
    for line in lines:
        _warnings.warn(line, PipedynWarning, stacklevel=stacklevel)


class Case:
    """A validated case: the pipe, the fluid, the end conditions and the solver settings.

    ``Case()`` is the paper's pipe (Table 3 of Fu et al. 2025); ``Case(path)``
    reads a case file (TOML, SI units; the format of ``--case``);
    ``Case(toml=text)`` takes the TOML text; keyword ``overrides`` applies
    case keys as ``--set`` does (``Case(overrides={"fluid.eps_g": 0.9})``).
    :meth:`paper`, :meth:`from_file` and :meth:`from_toml` say the same by
    name, and :meth:`with_` derives variants. A case is immutable; two cases
    are equal when every key of their case files is.

    Every analysis is a method returning a typed result (a frozen dataclass
    with NumPy fields and ``raw``, the report's every field under the names
    of ``pipedyn <command> --json``). Warnings are :class:`PipedynWarning`.
    Bad input raises ValueError naming the argument; a failed computation
    RuntimeError. A wrong type raises :class:`ArgumentTypeError` (both
    TypeError and ValueError). A case file is read once, here: a later edit
    of the file, or ``os.chdir``, changes nothing; :attr:`source` is its
    absolute path, for display.
    """

    __slots__ = ("_native",)

    def __init__(self, path: Union[str, PathLike, None] = None, *, toml: Optional[str] = None,
                 overrides: Optional[Mapping[str, Any]] = None) -> None:
        if path is not None and toml is not None:
            raise ValueError("give path or toml, not both")
        if toml is not None:
            if not isinstance(toml, str):
                raise ArgumentTypeError(
                    f"toml must be the TOML text as a str, not {type(toml).__name__}")
            native = _pipedyn.NativeCase.from_toml(toml)
        elif path is not None:
            native = _pipedyn.NativeCase.from_file(_case_path(path))
        else:
            native = _pipedyn.NativeCase.paper()
        if overrides is not None:
            native = native.with_overrides(_overrides(overrides))
        self._native = native

    @classmethod
    def _wrap(cls, native: Any) -> "Case":
        obj = cls.__new__(cls)
        obj._native = native
        return obj

    # ---------------------------------------------------------- building

    @classmethod
    def paper(cls) -> "Case":
        """The paper's case (Fu et al. 2025, Table 3: ε_g = 0.5, r1 = r2 = 0.5, N_W = 10)."""
        return cls()

    @classmethod
    def from_file(cls, path: Union[str, bytes, PathLike]) -> "Case":
        """A case file (TOML, SI units; the same format as ``--case``), read once, now.

        ``Case(path)`` by name: the case is the file's text as it is at this
        call; :attr:`source` is the file's absolute path (for display only).
        """
        return cls(path)

    @classmethod
    def from_toml(cls, text: str) -> "Case":
        """A case from TOML text (the same format as a case file)."""
        return cls(toml=text)

    def with_(self, **overrides: Any) -> "Case":
        """A copy with case keys overridden, e.g. ``with_(**{"fluid.eps_g": 0.9})``.

        Keys are the dotted keys of ``--set``; values are numbers, booleans or
        strings. Raises ValueError for an unknown key or a value out of range.
        """
        return Case._wrap(self._native.with_overrides(_overrides(overrides)))

    def set(self, key: str, value: Any) -> "Case":
        """A copy with one case key overridden (``with_`` for a single key)."""
        return self.with_(**{_args.key(key, "key"): value})

    def to_toml(self) -> str:
        """The case as TOML text: every key, after overrides."""
        return self._native.to_toml()

    @property
    def source(self) -> str:
        """Where the case came from (the paper, a file's absolute path, TOML text); display only."""
        return self._native.source

    @property
    def overrides(self) -> Tuple[Tuple[str, str], ...]:
        """The overrides applied, in order, as ``(key, TOML value)``."""
        return tuple(self._native.overrides)

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, Case):
            return NotImplemented
        return self.to_toml() == other.to_toml()

    def __hash__(self) -> int:
        return hash(self.to_toml())

    def __repr__(self) -> str:
        sets = ", ".join(f"{k}={v}" for k, v in self.overrides)
        return f"Case({self.source!r}{', ' + sets if sets else ''})"

    def __reduce__(self):
        # Pickled by its TOML text (dask ships cases to workers this way).
        return (_from_toml, (self.to_toml(),))

    def summary(self) -> dict:
        """The case's main parameters: the ``case`` object of every report (β_l, β_g, γ, K, α,
        ends, terms with their descriptions, pipe length, N_W …), as a dict."""
        _warn(self._native.preparation_warnings())
        return dict(self._native.summary())

    # ---------------------------------------------------------- analyses

    def critical(self, gamma_max: Optional[float] = None, *, estimate: bool = True
                 ) -> "_results.Critical":
        """The first loss of stability on [0, gamma_max] (default: solver.gamma_max).

        ``pipedyn critical``. ``estimate=False`` skips the error estimates
        (``--no-estimate``).
        """
        a = _args.Args()
        d = a.call(_pipedyn.critical, self._native,
                   gamma_max=a.opt_number(gamma_max, "gamma_max"),
                   estimate=a.boolean(estimate, "estimate"))
        _warn(d["warnings"])
        return _results.Critical.from_report(d)

    def modes(self, *, estimate: bool = True) -> "_results.Modes":
        """The beam eigenvalues μ_i of the end conditions (``pipedyn modes``)."""
        d = _pipedyn.modes(self._native, estimate=_args.Args().boolean(estimate, "estimate"))
        return _results.Modes.from_report(d)

    def frequencies(self, gamma_l: Optional[float] = None, *, estimate: bool = True
                    ) -> "_results.Frequencies":
        """The complex frequencies at one Γ_l (default 4), ``pipedyn frequencies``.

        For many Γ_l use :meth:`sweep`.
        """
        if isinstance(gamma_l, (list, tuple)) or (isinstance(gamma_l, np.ndarray)
                                                  and gamma_l.ndim != 0):
            raise ArgumentTypeError("gamma_l must be a single real number; for many values use "
                                    "Case.sweep(gamma_l)")
        a = _args.Args()
        d = a.call(_pipedyn.frequencies, self._native,
                   gamma_l=a.opt_number(gamma_l, "gamma_l"),
                   estimate=a.boolean(estimate, "estimate"))
        _warn(d["warnings"])
        return _results.Frequencies.from_report(d)

    def events(self, gamma_max: Optional[float] = None, *, orders: Optional[int] = None,
               step: Optional[float] = None, resolution: Optional[float] = None,
               estimate: bool = True) -> "_results.Events":
        """Every change of stability on [0, gamma_max], ascending in Γ_l (``pipedyn events``).

        A list of :class:`Event` with ``.instabilities``. ``orders`` how many
        orders are followed, ``step`` the coarse scan step, ``resolution`` the
        width each event is bracketed to.
        """
        a = _args.Args()
        d = a.call(
            _pipedyn.events,
            self._native,
            gamma_max=a.opt_number(gamma_max, "gamma_max"),
            orders=a.opt_integer(orders, "orders"),
            step=a.opt_number(step, "step"),
            resolution=a.opt_number(resolution, "resolution"),
            estimate=a.boolean(estimate, "estimate"),
        )
        _warn(d["warnings"])
        return _results.Events.from_report(d)

    def sweep(self, gamma_l: Iterable[float], orders: Optional[int] = None, *,
              events: bool = False, estimate: bool = True) -> "_results.Sweep":
        """ω of the lowest ``orders`` orders at each Γ_l (``pipedyn sweep``), as arrays.

        ``gamma_l`` a 1-D array of Γ_l (never flattened from more
        dimensions); ``orders`` default ``solver.orders``; ``events=True``
        also searches the range for pattern changes; ``estimate=False`` skips
        the error estimates (about 1.5× faster). Computed in parallel in Rust
        with the GIL released; the numbers come as NumPy arrays, not JSON. A
        point whose solve failed is a row of NaN and raises a
        :class:`PipedynWarning` naming it.
        """
        grid = _args.array1(gamma_l, "gamma_l")
        a = _args.Args()
        d = a.call(_pipedyn.sweep_arrays, self._native, grid.tolist(),
                   orders=a.opt_integer(orders, "orders"),
                   events=a.boolean(events, "events"),
                   estimate=a.boolean(estimate, "estimate"))
        _warn(d["warnings"])
        return _results.Sweep.from_arrays(grid, d)

    def map(self, x: Tuple[str, Iterable[float]], y: Tuple[str, Iterable[float]],
            gamma_max: Optional[float] = None, *, divergence_only: bool = False,
            estimate: bool = True) -> "_map.Map":
        """The first loss of stability over a grid of two case keys (``pipedyn map``).

        ``x`` and ``y`` are ``(key, values)``, e.g. ``("boundary.top.r",
        np.linspace(0, 1, 11))``. Returns a :class:`pipedyn._map.Map` of arrays
        of shape (len(y), len(x)). ``divergence_only=True``: the first det K = 0
        alone (blind to flutter).
        """
        from . import _map

        xk, xv = _axis(x, "x")
        yk, yv = _axis(y, "y")
        a = _args.Args()
        d = a.call(_pipedyn.map, self._native, xk, xv, yk, yv,
                   gamma_max=a.opt_number(gamma_max, "gamma_max"),
                   divergence_only=a.boolean(divergence_only, "divergence_only"),
                   estimate=a.boolean(estimate, "estimate"))
        _warn(d["warnings"])
        return _map.Map.from_json(d)

    def curve(self, key: str, values: Iterable[float], gamma_max: Optional[float] = None,
              gamma_l: Optional[float] = None, *, resolution: Optional[float] = None,
              estimate: bool = True) -> np.ndarray:
        """Every stability change over one case key (``pipedyn curve``): a structured array.

        One row per change, fields ``value`` (the key's value), ``gamma_l``,
        ``transition`` (``"onset"``, ``"restabilization"``, ``"kind-change"``),
        ``kind`` (``"divergence"``, ``"flutter"``: the root that changes),
        ``re_omega`` and ``im_omega`` (ω of that root at the change; Im ω < 0
        is growth), ``mode`` and ``error`` (the estimate of ``gamma_l``, or of
        ``value`` with ``gamma_l`` fixed). By default (or with
        ``gamma_max``) every Γ_l on [0, gamma_max] for each value; with
        ``gamma_l`` Γ_l is held fixed and each key value where the stability
        changes is located by bisection (to ``resolution``). Values without a
        change have no row. Raises ValueError for bad input (both
        ``gamma_max`` and ``gamma_l``, an unknown key) and RuntimeError if a
        value failed.

        >>> c = Case.paper().curve("fluid.eps_g", [0.2, 0.5], gamma_max=10)
        >>> str(c["transition"][0]), str(c["kind"][0])
        ('onset', 'divergence')
        """
        key = _args.key(key, "key")
        a = _args.Args()
        grid = _args.array1(values, "values").tolist()
        try:
            d = a.call(_pipedyn.curve, self._native, key, grid,
                       gamma_max=a.opt_number(gamma_max, "gamma_max"),
                       gamma_l=a.opt_number(gamma_l, "gamma_l"),
                       resolution=a.opt_number(resolution, "resolution"),
                       estimate=a.boolean(estimate, "estimate"))
        except ValueError as e:
            # The library names the key's axis `x` (the CLI's --x); here it is
            # `key` (an unknown key) or `values`.
            msg = str(e)
            if msg.startswith("x: "):
                rest = msg[3:]
                raise ValueError(("key: " if rest.startswith("unknown key") else "values: ")
                                 + rest) from None
            raise
        _warn(d["warnings"])
        if d.get("failed"):
            raise RuntimeError(f"curve: {d['failed']} value(s) of {key} failed: "
                               + "; ".join(str(p.get("error")) for p in d.get("points", [])
                                           if p.get("error")))
        return _parametric.curve_array(d)

    def response(self, gamma_l: Optional[float] = None, tau: Optional[Iterable[float]] = None,
                 at: Optional[float] = None, *, v0: Any = None, w0: Any = None,
                 points: Optional[int] = None, field: bool = False, energy: bool = False,
                 estimate: bool = True) -> "_results.Response":
        """The exact free response w(X = at, τ) (``pipedyn response``).

        ``gamma_l`` (default 4), ``tau`` the times (default 290…300 by 0.01),
        ``at`` X = x/L (default 0.5). The initial shapes ``w0`` (displacement,
        default zero) and ``v0`` (velocity, default sin(πx)) are each a number
        A (A·sin(πx)), a text (``"zero"``, ``"sin:K"``, ``"mode:K"``, a CSV
        file of (x/L, value) rows) or a pair ``(x, values)`` of samples with x
        from 0 to 1. ``field=True`` adds w(x, τ) on ``points`` points,
        ``energy=True`` the energies.
        """
        tau_arr = None if tau is None else _args.array1(tau, "tau").tolist()
        a = _args.Args()
        kw = dict(gamma_l=a.opt_number(gamma_l, "gamma_l"),
                  at=a.opt_number(at, "at"),
                  w0=_shape(a, w0, "w0"), v0=_shape(a, v0, "v0"),
                  points=a.opt_integer(points, "points"),
                  field=a.boolean(field, "field"),
                  energy=a.boolean(energy, "energy"),
                  estimate=a.boolean(estimate, "estimate"))
        d = a.call(_pipedyn.response, self._native, tau_arr, **kw)
        _warn(d["warnings"])
        return _results.Response.from_report(d)

    def shapes(self, gamma_l: Optional[float] = None, *, orders: Optional[int] = None,
               points: Optional[int] = None, estimate: bool = True) -> "_results.Shapes":
        """The complex mode shapes of the lowest orders at one Γ_l (``pipedyn shapes``)."""
        a = _args.Args()
        d = a.call(_pipedyn.shapes, self._native, gamma_l=a.opt_number(gamma_l, "gamma_l"),
                   orders=a.opt_integer(orders, "orders"),
                   points=a.opt_integer(points, "points"),
                   estimate=a.boolean(estimate, "estimate"))
        _warn(d["warnings"])
        return _results.Shapes.from_report(d)

    def study(self, samples: Mapping[str, Any], *, analysis: str = "critical",
              gamma_max: Optional[float] = None, estimate: bool = True) -> "_parametric.Study":
        """One scalar analysis over N samples of case keys, in parallel in Rust.

        ``samples`` is ``{case key: 1-D array of N values}`` (numbers, or
        strings such as slip model names; :mod:`pipedyn.sampling` draws
        them); each sample is this case with that row's overrides.
        ``analysis`` ``"critical"`` (the first loss of stability, with kind
        and ω at onset) or ``"divergence"`` (the first det K = 0). A sample
        that fails is ``"failed"`` with its message and does not stop the
        others. The results are identical however the samples are chunked
        (see examples/dask_study.py).
        """
        if not isinstance(samples, Mapping):
            raise ArgumentTypeError("samples must be a mapping {case key: 1-D array}, not "
                                    f"{type(samples).__name__}")
        if not samples:
            raise ValueError("samples has no keys: must be a non-empty mapping "
                             "{case key: 1-D array}")
        cols = {}
        n = None
        for k, v in samples.items():
            if not isinstance(k, str):
                raise ArgumentTypeError(f"samples keys must be case keys (str), not {k!r}")
            arr = _args._asarray(v, f"samples[{k!r}]", "numbers or strings")
            if arr.ndim != 1:
                raise ValueError(f"samples[{k!r}] must be a 1-D array, not shape {arr.shape}")
            if arr.dtype.kind not in "biufUSO":
                raise ArgumentTypeError(f"samples[{k!r}] must hold numbers or strings, not "
                                        f"dtype {arr.dtype}")
            if arr.dtype.kind == "O":
                for i, x in enumerate(arr):
                    if isinstance(x, int) and not isinstance(x, bool) and abs(x) >= 2**1024:
                        raise ValueError(f"samples[{k!r}][{i}] = {_args.shown(x)} is out of "
                                         "range: must be a finite number")
            if n is None:
                n = arr.size
            elif arr.size != n:
                raise ValueError(f"samples[{k!r}] has {arr.size} values, the first key {n}: "
                                 "every key needs one value per sample")
            cols[k] = arr
        if n == 0:
            raise ValueError("samples has 0 rows: give at least one sample")
        if not isinstance(analysis, str):
            raise ArgumentTypeError("analysis must be \"critical\" or \"divergence\", not "
                                    f"{type(analysis).__name__}")
        a = _args.Args()
        try:
            d = a.call(_pipedyn.study, self._native,
                       [(k, v.tolist()) for k, v in cols.items()],
                       analysis=analysis,
                       gamma_max=a.opt_number(gamma_max, "gamma_max"),
                       estimate=a.boolean(estimate, "estimate"))
        except ValueError as e:
            # The library counts a sample as a CSV row (`row 1, column `k``, 1-based);
            # here it is samples[k][0].
            m = _re.match(r"row (\d+), column `(.*?)`: (.*)", str(e))
            if m:
                raise ValueError(f"samples[{m.group(2)!r}][{int(m.group(1)) - 1}]: "
                                 f"{m.group(3)}") from None
            raise
        _warn(d["warnings"])
        return _parametric.Study.from_arrays(cols, d)

    def convergence(self, gamma_l: Optional[float] = None, *,
                    n_w: Optional[Iterable[int]] = None, orders: Optional[int] = None,
                    estimate: bool = True) -> "_parametric.Convergence":
        """ω and Γ_l,cr against the truncation order N_W, with the collocation reference.

        ``pipedyn convergence``: ``gamma_l`` where ω is compared (default 4),
        ``n_w`` the truncation orders (``--modes``; default 6, 8, 10, 12),
        ``orders`` how many orders (default 4).
        """
        a = _args.Args()
        d = a.call(
            _pipedyn.convergence,
            self._native,
            gamma_l=a.opt_number(gamma_l, "gamma_l"),
            n_w=None if n_w is None else a.integers(n_w, "n_w"),
            orders=a.opt_integer(orders, "orders"),
            estimate=a.boolean(estimate, "estimate"),
        )
        _warn(d["warnings"])
        return _parametric.Convergence.from_report(d)

    def compare_slip(self, eps_g: Optional[Iterable[float]] = None, *,
                     divergence_only: bool = False, gamma_max: Optional[float] = None,
                     estimate: bool = True) -> "_parametric.CompareSlip":
        """Γ_l,cr against ε_g under every registered slip model (``pipedyn compare-slip``).

        ``eps_g`` the gas fractions, each in (0, 1) (default 0.05, 0.10, …,
        0.95); ``divergence_only`` searches det K = 0 alone (blind to flutter;
        it ignores ``[[terms]]``); ``gamma_max`` the upper end of each search.
        """
        a = _args.Args()
        d = a.call(
            _pipedyn.compare_slip,
            self._native,
            eps_g=None if eps_g is None else _args.array1(eps_g, "eps_g").tolist(),
            divergence_only=a.boolean(divergence_only, "divergence_only"),
            gamma_max=a.opt_number(gamma_max, "gamma_max"),
            estimate=a.boolean(estimate, "estimate"),
        )
        _warn(d["warnings"])
        return _parametric.CompareSlip.from_report(d)


def _from_toml(text: str) -> Case:
    return Case(toml=text)


def _case_path(path: Any) -> str:
    """A case file's path as the native side takes it: absolute (so that the
    case's source stays true after ``os.chdir``), bytes decoded as the OS does."""
    if isinstance(path, (str, bytes, PathLike)):
        p = fspath(path)
        return _path.abspath(fsdecode(p))
    raise ArgumentTypeError(
        f"path must be a str, bytes or os.PathLike, not {type(path).__name__}")


def _overrides(overrides: Mapping[str, Any]) -> list:
    if not isinstance(overrides, Mapping):
        raise ArgumentTypeError(f"overrides must be a mapping of case keys to values, not "
                                f"{type(overrides).__name__}")
    return [(_args.key(k, "overrides key"), _args.toml_value(v, k))
            for k, v in overrides.items()]


def plugins() -> "_results.Plugins":
    """Every registered boundary model, slip model and term (``pipedyn plugins``)."""
    return _results.Plugins.from_report(_pipedyn.plugins())


def _axis(axis: Any, name: str) -> tuple:
    if not (isinstance(axis, tuple) and len(axis) == 2):
        what = (f"a tuple of {len(axis)} items" if isinstance(axis, tuple)
                else type(axis).__name__)
        raise ArgumentTypeError(f"{name} must be a pair (case key, values), e.g. "
                                f"(\"boundary.top.r\", [0, 0.5, 1]), not {what}")
    return _args.key(axis[0], f"{name}[0]"), _args.array1(axis[1], f"{name}[1]").tolist()


def _shape(a: "_args.Args", v: Any, name: str) -> Any:
    """An initial shape as the library takes it (None, a float, a str, or a pair of lists)."""
    if v is None or isinstance(v, str):
        return v
    if isinstance(v, PathLike):
        p = fspath(v)
        return fsdecode(p)
    if isinstance(v, tuple):
        if len(v) != 2:
            raise ValueError(f"{name} as samples must be a pair (x, values), not {len(v)} items")
        return (_args.array1(v[0], f"{name}[0]").tolist(), _args.array1(v[1], f"{name}[1]").tolist())
    return a.number(v, name)


def reproduce(tables: Optional[Iterable[int]] = None) -> "_results.Tables":
    """Tables 1, 2 and 5 of the paper, computed and compared (``pipedyn reproduce``).

    ``tables`` a selection of 1, 2 and 5 (default all); an unselected table's
    rows are empty.
    """
    a = _args.Args()
    d = a.call(_pipedyn.reproduce,
               None if tables is None else a.integers(tables, "tables", limit=_args.U32_MAX))
    return _results.Tables(
        table1=(d["table1"] or {}).get("rows", []),
        table2=(d["table2"] or {}).get("rows", []),
        table5=(d["table5"] or {}).get("rows", []),
        within_tolerance=bool(d["within_tolerance"]),
        raw=d,
    )
