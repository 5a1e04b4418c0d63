"""Type stub of the native module pipedyn._pipedyn (Rust, PyO3)."""

from typing import List, Optional, Sequence, Tuple

__version__: str

def run_json(args: Sequence[str], case_toml: Optional[str] = None) -> str:
    """Runs ``pipedyn <args> --json`` in-process (GIL released); returns the JSON text.

    Raises ValueError for bad input (exit code 2) and RuntimeError for a failed
    computation, with the command line's one-line message.
    """

def sweep(
    case_args: Sequence[str],
    case_toml: Optional[str],
    gamma: bytes,
    orders: Optional[int] = None,
    estimate: bool = False,
) -> Tuple[int, bytearray, bytearray, List[Tuple[int, str]]]:
    """ω of the lowest orders along Γ_l, as ``pipedyn sweep --no-events`` (GIL released).

    ``gamma`` is the grid as native-endian float64 bytes. Returns ``(orders,
    omega, errors, failed)``: ``omega`` holds ``len(gamma) // 8 × orders``
    complex128 values (row per Γ_l, NaN where a point failed); ``errors``,
    with ``estimate``, as many float64 error estimates (NaN where none could
    be made; empty without); ``failed`` lists ``(index, message)`` of the
    failed points.
    """
