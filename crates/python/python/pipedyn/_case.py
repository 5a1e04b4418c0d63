"""The :class:`Case` of the Python front: a validated case bound to the Rust library."""

from __future__ import annotations

import warnings as _warnings
from os import PathLike, fspath
from typing import Any, Iterable, Mapping, Optional, Sequence, Tuple, Union

import numpy as np

from . import _args, _pipedyn, _results

__all__ = ["Case", "PipedynWarning", "plugins"]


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
    RuntimeError.
    """

    __slots__ = ("_native",)

    def __init__(self, path: Union[str, PathLike, None] = None, *, toml: Optional[str] = None,
                 overrides: Optional[Mapping[str, Any]] = None) -> None:
        if path is not None and toml is not None:
            raise ValueError("give path or toml, not both")
        if toml is not None:
            if not isinstance(toml, str):
                raise ValueError(f"toml must be the TOML text as a str, not {type(toml).__name__}")
            native = _pipedyn.NativeCase.from_toml(toml)
        elif path is not None:
            try:
                p = fspath(path)
            except TypeError:
                raise ValueError(
                    f"path must be a str or os.PathLike, not {type(path).__name__}"
                ) from None
            native = _pipedyn.NativeCase.from_file(p)
        else:
            native = _pipedyn.NativeCase.paper()
        if overrides:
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
    def from_file(cls, path: Union[str, PathLike]) -> "Case":
        """A case file (TOML, SI units; the same format as ``--case``)."""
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
        return self.with_(**{key: value})

    def to_toml(self) -> str:
        """The case as TOML text: every key, after overrides."""
        return self._native.to_toml()

    @property
    def source(self) -> str:
        """Where the case came from (the paper, a path, TOML text)."""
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
        d = _pipedyn.critical(self._native, gamma_max=_args.opt_number(gamma_max, "gamma_max"),
                              estimate=_args.boolean(estimate, "estimate"))
        _warn(d["warnings"])
        return _results.Critical.from_report(d)

    def modes(self, *, estimate: bool = True) -> "_results.Modes":
        """The beam eigenvalues μ_i of the end conditions (``pipedyn modes``)."""
        d = _pipedyn.modes(self._native, estimate=_args.boolean(estimate, "estimate"))
        return _results.Modes.from_report(d)

    def frequencies(self, gamma_l: Optional[float] = None, *, estimate: bool = True
                    ) -> "_results.Frequencies":
        """The complex frequencies at one Γ_l (default 4), ``pipedyn frequencies``.

        For many Γ_l use :meth:`sweep`.
        """
        if gamma_l is not None and np.ndim(gamma_l) != 0:
            raise ValueError("gamma_l must be a single real number; for many values use "
                             "Case.sweep(gamma_l)")
        d = _pipedyn.frequencies(self._native, gamma_l=_args.opt_number(gamma_l, "gamma_l"),
                                 estimate=_args.boolean(estimate, "estimate"))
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
        d = _pipedyn.events(
            self._native,
            gamma_max=_args.opt_number(gamma_max, "gamma_max"),
            orders=_args.opt_integer(orders, "orders"),
            step=_args.opt_number(step, "step"),
            resolution=_args.opt_number(resolution, "resolution"),
            estimate=_args.boolean(estimate, "estimate"),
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
        d = _pipedyn.sweep_arrays(self._native, grid.tolist(),
                                  orders=_args.opt_integer(orders, "orders"),
                                  events=_args.boolean(events, "events"),
                                  estimate=_args.boolean(estimate, "estimate"))
        _warn(d["warnings"])
        return _results.Sweep.from_arrays(grid, d)

    def convergence(self, gamma_l: Optional[float] = None, *,
                    n_w: Optional[Iterable[int]] = None, orders: Optional[int] = None,
                    estimate: bool = True) -> "_results.Convergence":
        """ω and Γ_l,cr against the truncation order N_W, with the collocation reference.

        ``pipedyn convergence``: ``gamma_l`` where ω is compared (default 4),
        ``n_w`` the truncation orders (``--modes``; default 6, 8, 10, 12),
        ``orders`` how many orders (default 4).
        """
        d = _pipedyn.convergence(
            self._native,
            gamma_l=_args.opt_number(gamma_l, "gamma_l"),
            n_w=None if n_w is None else _args.integers(n_w, "n_w"),
            orders=_args.opt_integer(orders, "orders"),
            estimate=_args.boolean(estimate, "estimate"),
        )
        _warn(d["warnings"])
        return _results.Convergence.from_report(d)

    def compare_slip(self, eps_g: Optional[Iterable[float]] = None, *,
                     divergence_only: bool = False, gamma_max: Optional[float] = None,
                     estimate: bool = True) -> "_results.CompareSlip":
        """Γ_l,cr against ε_g under every registered slip model (``pipedyn compare-slip``).

        ``eps_g`` the gas fractions, each in (0, 1) (default 0.05, 0.10, …,
        0.95); ``divergence_only`` searches det K = 0 alone (blind to flutter;
        it ignores ``[[terms]]``); ``gamma_max`` the upper end of each search.
        """
        d = _pipedyn.compare_slip(
            self._native,
            eps_g=None if eps_g is None else _args.array1(eps_g, "eps_g").tolist(),
            divergence_only=_args.boolean(divergence_only, "divergence_only"),
            gamma_max=_args.opt_number(gamma_max, "gamma_max"),
            estimate=_args.boolean(estimate, "estimate"),
        )
        _warn(d["warnings"])
        return _results.CompareSlip.from_report(d)


def _from_toml(text: str) -> Case:
    return Case(toml=text)


def _overrides(overrides: Mapping[str, Any]) -> list:
    if not isinstance(overrides, Mapping):
        raise ValueError(f"overrides must be a mapping of case keys to values, not "
                         f"{type(overrides).__name__}")
    return [(str(k), _args.toml_value(v, str(k))) for k, v in overrides.items()]


def plugins() -> "_results.Plugins":
    """Every registered boundary model, slip model and term (``pipedyn plugins``)."""
    return _results.Plugins.from_report(_pipedyn.plugins())
