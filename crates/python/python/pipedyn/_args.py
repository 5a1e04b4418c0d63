"""Argument checks of the Python front.

The rule (README, "Python"): every bad argument raises ``ValueError`` with
one line that starts with the Python argument's name (``gamma_l[3] = -1 is
out of range: …``). A value of the wrong *type* — a bool, a complex number,
a str or bytes, None, a list where one number belongs, a float where an
integer belongs, an array of objects, strings or dates — raises
:class:`ArgumentTypeError`, which is both ``TypeError`` (Python's convention)
and ``ValueError`` (the contract), so ``except ValueError`` catches every bad
input. A value of the right type but out of range, not finite, of the wrong
shape (a 2-D grid is refused, never flattened) or empty is a plain
``ValueError``. The Rust library checks the ranges, with the same names; the
checks here make sure that what reaches it is of the type it takes.

Integers are ``int`` or NumPy integers (what ``operator.index`` takes; bool
refused); a float is refused even when integral, as ``range()`` and NumPy's
shapes refuse it. Real numbers are ``int``, ``float``, NumPy integers and
floats of any width, or 0-d arrays of them; bool and complex are refused.
"""

from __future__ import annotations

import operator
from typing import Any, Callable, Optional

import numpy as np

#: Largest value of the native unsigned integers (``usize`` on a 64-bit build).
_USIZE_MAX = 2**64 - 1
#: Largest value of the ``u32`` arguments (``tables``).
U32_MAX = 2**32 - 1


class ArgumentTypeError(TypeError, ValueError):
    """A Python argument of the wrong type (issue 24, class 8).

    A subclass of both ``TypeError`` and ``ValueError``: ``except ValueError``
    catches every bad input of the package, ``except TypeError`` the wrong
    types alone. The message starts with the argument's name.
    """


def _type_name(value: Any) -> str:
    if isinstance(value, np.ndarray):
        return f"an array of shape {value.shape} and dtype {value.dtype}"
    return type(value).__name__


def shown(value: int) -> str:
    """An integer as a message shows it: digits up to 20, else ``1e+400``."""
    s = str(abs(value))
    sign = "-" if value < 0 else ""
    if len(s) <= 20:
        return sign + s
    mantissa = (s[0] + "." + s[1:6]).rstrip("0").rstrip(".")
    return f"{sign}{mantissa}e+{len(s) - 1}"


def _is_bool(value: Any) -> bool:
    return isinstance(value, (bool, np.bool_)) or (
        isinstance(value, np.ndarray) and value.dtype.kind == "b"
    )


def index(value: Any, name: str) -> int:
    """An integer of any size: ``int`` or a NumPy integer (``operator.index``;
    bool and every float refused)."""
    if _is_bool(value):
        raise ArgumentTypeError(f"{name} must be an integer, not a bool ({value!r})")
    if isinstance(value, (float, np.floating)):
        raise ArgumentTypeError(
            f"{name} must be an integer (int or NumPy integer), not the float {float(value)!r}"
        )
    try:
        return operator.index(value)
    except TypeError:
        raise ArgumentTypeError(
            f"{name} must be an integer (int or NumPy integer), not {_type_name(value)}"
        ) from None


class Args:
    """The checked arguments of one call into the native module.

    A value of the right type that the native side cannot even hold (an
    integer below 0 or past 2^64 − 1, an integer past the largest double)
    is handed over as a stand-in that the library's range check refuses
    (2^64 − 1; inf), and :meth:`call` puts the caller's value back into the
    library's message, so that ``orders = -1`` is refused as ``orders = -1
    is out of range: must be an integer in [1, 200]`` — the library's range,
    stated once, in Rust.
    """

    __slots__ = ("_said",)

    def __init__(self) -> None:
        self._said: list = []

    def call(self, fn: Callable, *args: Any, **kwargs: Any) -> Any:
        """``fn(*args, **kwargs)``, with stand-ins named as the caller gave them."""
        try:
            return fn(*args, **kwargs)
        except ValueError as e:
            msg = str(e)
            for said, given in self._said:
                if msg.startswith(said) and msg[len(said):len(said) + 1] in (" ", ":"):
                    raise ValueError(given + msg[len(said):]) from None
            raise

    def _stand_in(self, name: str, stand_in: str, given: str) -> None:
        self._said.append((f"{name} = {stand_in}", f"{name} = {given}"))

    # ------------------------------------------------------------ scalars

    def number(self, value: Any, name: str) -> float:
        """A real number (a Python or NumPy scalar, a 0-d array; bool and complex refused)."""
        if _is_bool(value):
            raise ArgumentTypeError(f"{name} must be a real number, not a bool ({value!r})")
        if isinstance(value, np.ndarray) and value.ndim == 0:
            value = value[()]
        if isinstance(value, (int, np.integer)):
            try:
                return float(value)
            except OverflowError:
                self._stand_in(name, "inf" if value > 0 else "-inf", shown(int(value)))
                return float("inf") if value > 0 else float("-inf")
        if isinstance(value, (float, np.floating)):
            return float(value)
        if isinstance(value, (complex, np.complexfloating)):
            raise ArgumentTypeError(f"{name} must be a real number, not complex ({value!r})")
        raise ArgumentTypeError(f"{name} must be a single real number, not {_type_name(value)}")

    def opt_number(self, value: Any, name: str) -> Optional[float]:
        """:meth:`number`, or None."""
        return None if value is None else self.number(value, name)

    def integer(self, value: Any, name: str, *, limit: int = _USIZE_MAX) -> int:
        """An integer: ``int`` or a NumPy integer (bool and every float refused).

        One outside [0, ``limit``] (the native type's range) goes over as
        ``limit``, which every integer option's range refuses, named as given.
        """
        v = index(value, name)
        if 0 <= v <= limit:
            return v
        self._stand_in(name, str(limit), shown(v))
        return limit

    def opt_integer(self, value: Any, name: str) -> Optional[int]:
        """:meth:`integer`, or None."""
        return None if value is None else self.integer(value, name)

    def boolean(self, value: Any, name: str) -> bool:
        """True or False (a NumPy bool too; numbers refused)."""
        if isinstance(value, (bool, np.bool_)):
            return bool(value)
        raise ArgumentTypeError(f"{name} must be True or False, not {_type_name(value)}")

    # ------------------------------------------------------------ arrays

    def integers(self, values: Any, name: str, *, limit: int = _USIZE_MAX) -> list:
        """A 1-D list of integers (a number alone is a list of one)."""
        arr = _asarray(values, name, "integers")
        if arr.ndim == 0:
            arr = arr.reshape(1)
        if arr.ndim != 1:
            raise ValueError(f"{name} must be a 1-D list of integers, not shape {arr.shape}")
        if arr.size and arr.dtype.kind not in "iuO":
            kind = {"b": "bool", "c": "complex", "f": "float"}.get(arr.dtype.kind, str(arr.dtype))
            raise ArgumentTypeError(f"{name} must hold integers (int or NumPy integer), not {kind}")
        # Each element checked on its own (an object array keeps Python ints
        # past int64, refused as out of range, and may hold anything else).
        return [self.integer(arr[i], f"{name}[{i}]", limit=limit) for i in range(arr.size)]


def _asarray(values: Any, name: str, what: str) -> np.ndarray:
    """``np.asarray``, with a ragged list refused naming the argument."""
    if isinstance(values, (str, bytes)):
        raise ArgumentTypeError(f"{name} must be a 1-D array of {what}, not {type(values).__name__}")
    try:
        arr = np.asarray(values)
    except (ValueError, TypeError):
        raise ValueError(
            f"{name} is ragged (its rows differ in length) or not an array: "
            f"must be a 1-D array of {what}"
        ) from None
    if arr.ndim == 0 and arr.dtype.kind == "O" and not isinstance(values, int):
        # A set, a dict, a generator, None: NumPy wraps it whole.
        raise ArgumentTypeError(f"{name} must be a 1-D array of {what}, not {_type_name(values)}")
    return arr


def array1(values: Any, name: str, *, allow_empty: bool = False) -> np.ndarray:
    """A 1-D float64 array from a real number, a sequence or an array.

    Refuses more than one dimension (never flattened: ``gamma_l must be a
    1-D array, not shape (2, 3)``), ragged lists, values that are not real
    numbers (bool, complex, strings, dates, objects), integers past the
    largest double, and no values unless ``allow_empty``. Any real dtype
    (float16 … uint64), any strides, read-only or not: the result is a
    contiguous float64 copy where needed.
    """
    arr = _asarray(values, name, "real numbers")
    if arr.ndim == 0:
        arr = arr.reshape(1)
    if arr.ndim != 1:
        raise ValueError(f"{name} must be a 1-D array, not shape {arr.shape}")
    if arr.dtype.kind == "O":
        arr = _object_reals(arr, name)
    elif arr.dtype.kind not in "iuf":
        kind = {"b": "bool", "c": "complex"}.get(arr.dtype.kind, str(arr.dtype))
        raise ArgumentTypeError(f"{name} must hold real numbers (dtype float or int), not {kind}")
    if arr.size == 0 and not allow_empty:
        raise ValueError(f"{name} has 0 values: give at least one")
    return np.ascontiguousarray(arr, dtype=np.float64)


def _object_reals(arr: np.ndarray, name: str) -> np.ndarray:
    """An object array (Python ints too large for int64, mixed lists) as float64."""
    out = np.empty(arr.size, dtype=np.float64)
    for i, v in enumerate(arr):
        if _is_bool(v) or not isinstance(v, (int, float, np.integer, np.floating)):
            raise ArgumentTypeError(
                f"{name} must hold real numbers, not {_type_name(v)} (at {name}[{i}])"
            )
        try:
            out[i] = float(v)
        except OverflowError:
            raise ValueError(
                f"{name}[{i}] = {shown(int(v))} is out of range: must be a finite number "
                "(it is past the largest double, about 1.8e308)"
            ) from None
    return out


def key(value: Any, name: str) -> str:
    """A case key (a str such as ``"fluid.eps_g"``)."""
    if not isinstance(value, str):
        raise ArgumentTypeError(
            f"{name} must be a case key (a str such as \"fluid.eps_g\"), not {_type_name(value)}"
        )
    return value


_I64 = 2**63


def toml_value(value: Any, name: str) -> str:
    """A Python value as a TOML value for a case key override (``name`` the key)."""
    import json
    import math

    if isinstance(value, np.ndarray) and value.ndim == 0:
        value = value[()]
    if isinstance(value, (bool, np.bool_)):
        return "true" if value else "false"
    if isinstance(value, (int, np.integer)):
        v = int(value)
        if -_I64 <= v < _I64:
            return str(v)
        raise ValueError(
            f"{name} = {shown(v)} is out of range: a case value must be an integer within "
            "±2^63 or a finite number"
        )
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
    raise ArgumentTypeError(
        f"{name} must be a bool, a real number or a string, not {_type_name(value)}"
    )
