"""Type stub of the native module pipedyn._pipedyn (Rust, PyO3)."""

from typing import Optional, Sequence

__version__: str

def run_json(args: Sequence[str], case_toml: Optional[str] = None) -> str:
    """Runs ``pipedyn <args> --json`` in-process (GIL released); returns the JSON text.

    Raises ValueError for bad input (exit code 2) and RuntimeError for a failed
    computation, with the command line's one-line message.
    """
