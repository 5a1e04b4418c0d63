"""Argument checks of the Python front: each raises ValueError naming the
Python argument and what it must be (the Rust library checks ranges again,
with the same names)."""

from __future__ import annotations

import math
from typing import Any, Iterable, Optional

import numpy as np


def array1(values: Any, name: str, *, allow_empty: bool = False) -> np.ndarray:
    """A 1-D float64 array from a number, a sequence or an array.

    Rejects arrays of more than one dimension (never flattened), values that
    are not real numbers (complex, strings, objects), and an empty list
    unless ``allow_empty``.
    """
    if isinstance(values, (str, bytes)):
        raise ValueError(f"{name} must be a number or a 1-D array of numbers, not a string")
    arr = np.asarray(values)
    if arr.dtype.kind not in "biuf":
        raise ValueError(
            f"{name} must hold real numbers (dtype float or int), not dtype {arr.dtype}"
        )
    if arr.ndim == 0:
        arr = arr.reshape(1)
    if arr.ndim != 1:
        raise ValueError(f"{name} must be a 1-D array, not shape {arr.shape}")
    if arr.size == 0 and not allow_empty:
        raise ValueError(f"{name} has 0 values: give at least one")
    return np.ascontiguousarray(arr, dtype=np.float64)


def number(value: Any, name: str) -> float:
    """A real number (a Python or NumPy scalar; bool refused)."""
    if isinstance(value, (bool, np.bool_)):
        raise ValueError(f"{name} must be a number, not a bool")
    if isinstance(value, (int, float, np.integer, np.floating)):
        return float(value)
    arr = np.asarray(value)
    if arr.ndim == 0 and arr.dtype.kind in "iuf":
        return float(arr)
    raise ValueError(f"{name} must be a single real number, not {type(value).__name__}")


def opt_number(value: Any, name: str) -> Optional[float]:
    """:func:`number`, or None."""
    return None if value is None else number(value, name)


def integer(value: Any, name: str) -> int:
    """An integer (bool refused; a float only if integral)."""
    if isinstance(value, (bool, np.bool_)):
        raise ValueError(f"{name} must be an integer, not a bool")
    if isinstance(value, (int, np.integer)):
        return int(value)
    if isinstance(value, (float, np.floating)) and math.isfinite(value) and float(value).is_integer():
        return int(value)
    raise ValueError(f"{name} must be an integer, not {value!r}")


def opt_integer(value: Any, name: str) -> Optional[int]:
    """:func:`integer`, or None."""
    return None if value is None else integer(value, name)


def integers(values: Iterable[Any], name: str) -> list:
    """A list of integers (a 1-D sequence)."""
    arr = np.asarray(values)
    if arr.ndim == 0:
        arr = arr.reshape(1)
    if arr.ndim != 1:
        raise ValueError(f"{name} must be a 1-D list of integers, not shape {arr.shape}")
    return [integer(v, f"{name}[{i}]") for i, v in enumerate(arr.tolist())]


def boolean(value: Any, name: str) -> bool:
    """A bool (numbers refused)."""
    if isinstance(value, (bool, np.bool_)):
        return bool(value)
    raise ValueError(f"{name} must be True or False, not {value!r}")


def toml_value(value: Any, name: str) -> str:
    """A Python value as a TOML value for a case key override."""
    import json

    if isinstance(value, (bool, np.bool_)):
        return "true" if value else "false"
    if isinstance(value, (int, np.integer)):
        return str(int(value))
    if isinstance(value, (float, np.floating)):
        v = float(value)
        if math.isnan(v):
            return "nan"
        if math.isinf(v):
            return "inf" if v > 0 else "-inf"
        return repr(v)
    if isinstance(value, str):
        # A JSON string is a valid TOML basic string.
        return json.dumps(value)
    raise ValueError(
        f"{name} must be a bool, a number or a string, not {type(value).__name__}"
    )
