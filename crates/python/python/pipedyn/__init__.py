"""pipedyn: linear dynamics and stability of pipes conveying gas-liquid two-phase flow.

A NumPy front to the pipedyn Rust library (Fu et al., J. Mar. Sci. Eng. 2025,
13, 1524, and beyond). Every analysis of the ``pipedyn`` command line is a
method of :class:`Case` that calls the library's typed analysis directly
(PyO3: no command line, no JSON text; the GIL released, in parallel inside
Rust) and returns a typed result with the numbers ``pipedyn <command>
--json`` prints, under the same names.

Conventions (docs/model.md): everything is dimensionless unless a name says
otherwise (``u_l_m_per_s``, ``hz``). Γ_l (``gamma_l``) is the dimensionless
liquid velocity. A complex frequency ω = Re ω + i·Im ω belongs to
w̄ ∝ e^(iωτ): Re ω is the frequency, **Im ω < 0 is growth**.

Errors: bad input raises :class:`ValueError` naming the argument, a failed
computation :class:`RuntimeError`; a wrong type (a bool, complex, a str or
None where a number belongs, a float where an integer belongs) raises
:class:`ArgumentTypeError`, both TypeError and ValueError. Warnings (an error estimate above
``solver.tolerance`` …) are :class:`PipedynWarning`.

>>> import pipedyn
>>> print(pipedyn.Case.paper().critical().gamma_l)
6.488936
"""

from __future__ import annotations

from . import _pipedyn, sampling
from ._case import ArgumentTypeError, Case, PipedynWarning, plugins, reproduce
from ._map import Map
from ._parametric import CompareSlip, Convergence, ConvergenceRow, SlipModelRow, Study
from ._results import (
    Critical,
    Event,
    Events,
    Frequencies,
    GammaL,
    Instability,
    Modes,
    Plugin,
    Plugins,
    Response,
    Shapes,
    Sweep,
    Tables,
)

__all__ = [
    "ArgumentTypeError",
    "Case",
    "CompareSlip",
    "Convergence",
    "ConvergenceRow",
    "Critical",
    "Event",
    "Events",
    "Frequencies",
    "GammaL",
    "Instability",
    "Map",
    "Modes",
    "PipedynWarning",
    "Plugin",
    "Plugins",
    "Response",
    "Shapes",
    "SlipModelRow",
    "Study",
    "Sweep",
    "Tables",
    "plugins",
    "reproduce",
    "sampling",
    "__version__",
]

__version__: str = _pipedyn.__version__
