"""Hostile Python input (issue 24, class 8): every public method and argument
of `pipedyn.Case` fed huge ints, negatives, NaN, inf, empty and 0-d arrays,
strings, bytes, None, bools, complex numbers, nested and ragged lists, 2-D
and 3-D arrays, object arrays, float16/int8/uint64 dtypes, non-contiguous
and read-only arrays and NumPy scalars.

The contract (README, "Python"): bad input raises ValueError, one line,
starting with the Python argument's name; a wrong type raises
`pipedyn.ArgumentTypeError`, which is TypeError and ValueError at once.
Never IndexError, OverflowError or a bare TypeError; never a silent cast
(bool to 1, 1.5 to 1, complex to its real part, a 2-D grid flattened).

Source of the expected values: the rule above, and for accepted input the
same call with plain Python floats and ints (the conversion must change
nothing).
"""

import os
import pathlib
import pickle
import warnings

import numpy as np
import pytest

import pipedyn
from pipedyn import ArgumentTypeError

ROOT = pathlib.Path(__file__).resolve().parents[3]

CASE = pipedyn.Case.paper()


def _read_only():
    a = np.array([1.0, 2.0])
    a.flags.writeable = False
    return a


# Each hostile value with its class: "real" a real scalar of the right type
# (its range is the library's to judge), "int" an integer scalar, "float" a
# float scalar (wrong for an integer argument), "bool", "complex", "text",
# "none", "grid" a 1-D array of reals (or a list), "intgrid" a 1-D array of
# integers, "shape" an array of the wrong shape, "empty", "bad" anything else
# (a container that is no array of reals).
HOSTILE = {
    "10**400": (10**400, "int"),
    "-1": (-1, "int"),
    "0": (0, "int"),
    "np.int8(3)": (np.int8(3), "int"),
    "np.int64(3)": (np.int64(3), "int"),
    "np.uint64(2**64-1)": (np.uint64(2**64 - 1), "int"),
    "nan": (float("nan"), "float"),
    "inf": (float("inf"), "float"),
    "-inf": (float("-inf"), "float"),
    "1.5": (1.5, "float"),
    "2.0": (2.0, "float"),
    "1e300": (1e300, "float"),
    "np.float16(1.5)": (np.float16(1.5), "float"),
    "np.float64(2.0)": (np.float64(2.0), "float"),
    "0-d array": (np.array(1.0), "float"),
    "True": (True, "bool"),
    "np.True_": (np.bool_(True), "bool"),
    "1+2j": (1 + 2j, "complex"),
    "np.complex128(1)": (np.complex128(1), "complex"),
    "'1'": ("1", "text"),
    "b'1'": (b"1", "bytes"),
    "None": (None, "none"),
    "[]": ([], "empty"),
    "np.array([])": (np.array([]), "empty"),
    "[[1, 2], [3, 4]]": ([[1.0, 2.0], [3.0, 4.0]], "shape"),
    "ragged": ([[1.0], [2.0, 3.0]], "shape"),
    "2-D": (np.ones((2, 2)), "shape"),
    "3-D": (np.ones((2, 2, 2)), "shape"),
    "object array": (np.array([1.0], dtype=object), "grid"),
    "float16 array": (np.array([1.0], dtype=np.float16), "grid"),
    "uint64 array": (np.array([2**64 - 1], dtype=np.uint64), "intgrid"),
    "int8 array": (np.array([-1], dtype=np.int8), "intgrid"),
    "non-contiguous": (np.arange(6.0)[::2], "grid"),
    "read-only": (_read_only(), "grid"),
    "[10**400]": ([10**400], "intgrid"),
    "[-1]": ([-1], "intgrid"),
    "[True, False]": ([True, False], "bad"),
    "complex array": (np.array([1 + 1j]), "bad"),
    "str array": (np.array(["a"]), "bad"),
    "datetime array": (np.array(["2020-01-01"], dtype="datetime64[D]"), "bad"),
    "dict": ({"a": 1}, "bad"),
    "set": ({1.0}, "bad"),
    "generator": ("generator", "bad"),  # made fresh per call
}

# What each kind of argument makes of each class: "type" (ArgumentTypeError),
# "value" (ValueError, not a TypeError), "either" (accepted, or a ValueError
# from the library's range check), "refused" (either error).
ALLOWED = {"type": {"type"}, "value": {"value"}, "either": {"accepted", "value"},
           "refused": {"type", "value"}}
_SCALAR_BAD = {"bool": "type", "complex": "type", "text": "type", "bytes": "type",
               "empty": "type", "shape": "type", "grid": "type", "intgrid": "type",
               "bad": "type"}
EXPECT = {
    "number": {**_SCALAR_BAD, "int": "either", "float": "either", "none": "either"},
    "integer": {**_SCALAR_BAD, "int": "either", "float": "type", "none": "either"},
    "bool": {k: "type" for k in ("int", "float", "complex", "text", "bytes", "none", "empty",
                                 "shape", "grid", "intgrid", "bad")} | {"bool": "either"},
    "grid": {"int": "either", "float": "either", "bool": "type", "complex": "type",
             "text": "type", "bytes": "type", "none": "type", "empty": "value",
             "shape": "value", "grid": "either", "intgrid": "either", "bad": "type"},
    "intlist": {"int": "either", "float": "type", "bool": "type", "complex": "type",
                "text": "type", "bytes": "type", "none": "either", "empty": "value",
                "shape": "value", "grid": "type", "intgrid": "either", "bad": "type"},
    "key": {k: "type" for k in ("int", "float", "bool", "complex", "bytes", "none", "empty",
                                "shape", "grid", "intgrid", "bad")} | {"text": "value"},
    "shape": {**_SCALAR_BAD, "int": "either", "float": "either", "none": "either",
              "text": "either"},
}
EXPECT["optgrid"] = {**EXPECT["grid"], "none": "either"}
# A study's column: numbers, strings or bools (TOML values), judged by the
# library; one value alone is refused for its shape.
EXPECT["samples"] = {"int": "value", "float": "value", "bool": "value", "complex": "value",
                     "text": "type", "bytes": "type", "none": "type", "empty": "value",
                     "shape": "value", "grid": "either", "intgrid": "either", "bad": "refused"}
EXPECT["pair"] = {k: "type" for k in EXPECT["grid"]}

Q = dict(estimate=False)
G = ("boundary.bottom.r", [0.5])
X = ("boundary.top.r", [0.5])

# (name, call taking the hostile value, kind, prefixes the message may start with)
ARGS = [
    ("critical.gamma_max", lambda v: CASE.critical(v, estimate=False), "number", ("gamma_max",)),
    ("critical.estimate", lambda v: CASE.critical(10.0, estimate=v), "bool", ("estimate",)),
    ("modes.estimate", lambda v: CASE.modes(estimate=v), "bool", ("estimate",)),
    ("frequencies.gamma_l", lambda v: CASE.frequencies(v, **Q), "number", ("gamma_l",)),
    ("frequencies.estimate", lambda v: CASE.frequencies(1.0, estimate=v), "bool", ("estimate",)),
    ("events.gamma_max", lambda v: CASE.events(v, orders=2, step=0.5, **Q), "number",
     ("gamma_max",)),
    ("events.orders", lambda v: CASE.events(2.0, orders=v, step=0.5, **Q), "integer",
     ("orders",)),
    ("events.step", lambda v: CASE.events(2.0, orders=2, step=v, **Q), "number",
     ("step", "gamma_max / step")),
    ("events.resolution", lambda v: CASE.events(2.0, orders=2, step=0.5, resolution=v, **Q),
     "number", ("resolution",)),
    ("events.estimate", lambda v: CASE.events(2.0, orders=2, step=0.5, estimate=v), "bool",
     ("estimate",)),
    ("sweep.gamma_l", lambda v: CASE.sweep(v, orders=2, **Q), "grid", ("gamma_l",)),
    ("sweep.orders", lambda v: CASE.sweep([1.0], orders=v, **Q), "integer", ("orders",)),
    ("sweep.events", lambda v: CASE.sweep([1.0], orders=2, events=v, **Q), "bool", ("events",)),
    ("sweep.estimate", lambda v: CASE.sweep([1.0], orders=2, estimate=v), "bool",
     ("estimate",)),
    ("map.x", lambda v: CASE.map(v, G, 10.0, divergence_only=True, **Q), "pair", ("x",)),
    ("map.y", lambda v: CASE.map(X, v, 10.0, divergence_only=True, **Q), "pair", ("y",)),
    ("map.x[1]", lambda v: CASE.map(("boundary.top.r", v), G, 10.0, divergence_only=True, **Q),
     "grid", ("x[1]", "x: ")),
    ("map.gamma_max", lambda v: CASE.map(X, G, v, divergence_only=True, **Q), "number",
     ("gamma_max",)),
    ("map.divergence_only", lambda v: CASE.map(X, G, 10.0, divergence_only=v, **Q), "bool",
     ("divergence_only",)),
    ("curve.key", lambda v: CASE.curve(v, [0.5], 10.0, **Q), "key", ("key",)),
    ("curve.values", lambda v: CASE.curve("fluid.eps_g", v, 10.0, **Q), "grid", ("values",)),
    ("curve.gamma_max", lambda v: CASE.curve("fluid.eps_g", [0.5], v, **Q), "number",
     ("gamma_max",)),
    ("curve.gamma_l", lambda v: CASE.curve("fluid.eps_g", [0.5], gamma_l=v, resolution=0.1,
                                           **Q), "number", ("gamma_l", "resolution needs")),
    ("curve.resolution", lambda v: CASE.curve("fluid.eps_g", [0.5], gamma_l=6.0, resolution=v,
                                              **Q), "number", ("resolution",)),
    ("response.gamma_l", lambda v: CASE.response(v, [0.0], **Q), "number", ("gamma_l",)),
    ("response.tau", lambda v: CASE.response(1.0, v, **Q), "optgrid", ("tau",)),
    ("response.at", lambda v: CASE.response(1.0, [0.0], at=v, **Q), "number", ("at",)),
    ("response.v0", lambda v: CASE.response(1.0, [0.0], v0=v, **Q), "shape", ("v0",)),
    ("response.w0", lambda v: CASE.response(1.0, [0.0], w0=v, **Q), "shape", ("w0",)),
    ("response.w0[0]", lambda v: CASE.response(1.0, [0.0], w0=(v, [0.0, 0.0]), **Q), "grid",
     ("w0",)),
    ("response.w0[1]", lambda v: CASE.response(1.0, [0.0], w0=([0.0, 1.0], v), **Q), "grid",
     ("w0",)),
    ("response.points", lambda v: CASE.response(1.0, [0.0], field=True, points=v, **Q),
     "integer", ("points",)),
    ("response.field", lambda v: CASE.response(1.0, [0.0], field=v, **Q), "bool", ("field",)),
    ("response.energy", lambda v: CASE.response(1.0, [0.0], energy=v, **Q), "bool",
     ("energy",)),
    ("shapes.gamma_l", lambda v: CASE.shapes(v, orders=2, points=5, **Q), "number",
     ("gamma_l",)),
    ("shapes.orders", lambda v: CASE.shapes(1.0, orders=v, points=5, **Q), "integer",
     ("orders",)),
    ("shapes.points", lambda v: CASE.shapes(1.0, orders=2, points=v, **Q), "integer",
     ("points",)),
    ("study.samples[k]", lambda v: CASE.study({"fluid.eps_g": v}, analysis="divergence",
                                              gamma_max=10.0, **Q), "samples", ("samples",)),
    ("study.gamma_max", lambda v: CASE.study({"fluid.eps_g": [0.5]}, analysis="divergence",
                                             gamma_max=v, **Q), "number", ("gamma_max",)),
    ("study.estimate", lambda v: CASE.study({"fluid.eps_g": [0.5]}, analysis="divergence",
                                            gamma_max=10.0, estimate=v), "bool", ("estimate",)),
    ("convergence.gamma_l", lambda v: CASE.convergence(v, n_w=[4], orders=2, **Q), "number",
     ("gamma_l",)),
    ("convergence.n_w", lambda v: CASE.convergence(1.0, n_w=v, orders=1, **Q), "intlist",
     ("n_w",)),
    ("convergence.orders", lambda v: CASE.convergence(1.0, n_w=[4], orders=v, **Q), "integer",
     ("orders",)),
    ("compare_slip.eps_g", lambda v: CASE.compare_slip(v, divergence_only=True, gamma_max=10.0,
                                                       **Q), "optgrid", ("eps_g",)),
    ("compare_slip.gamma_max", lambda v: CASE.compare_slip([0.5], divergence_only=True,
                                                           gamma_max=v, **Q), "number",
     ("gamma_max",)),
    ("compare_slip.divergence_only", lambda v: CASE.compare_slip([0.5], divergence_only=v,
                                                                 gamma_max=10.0, **Q), "bool",
     ("divergence_only",)),
    ("set.key", lambda v: CASE.set(v, 0.5), "key", ("key", "unknown key")),
    ("reproduce.tables", lambda v: pipedyn.reproduce(v), "intlist", ("tables",)),
]


def _fresh(name, value):
    return (x for x in [1.0]) if name == "generator" else value


@pytest.mark.parametrize("arg,call,kind,prefixes", ARGS, ids=[a[0] for a in ARGS])
def test_every_argument_refuses_hostile_values_with_a_value_error_naming_it(
        arg, call, kind, prefixes):
    """Issue 24 class 8: no IndexError, OverflowError or bare TypeError; a
    wrong type is ArgumentTypeError; every message one line, naming the argument."""
    wrong = []
    for name, (value, cls) in HOSTILE.items():
        if arg == "reproduce.tables" and cls == "none":
            continue  # reproduce() with every table: valid, and 2 s of work
        want = EXPECT[kind][cls]
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            try:
                call(_fresh(name, value))
                got, msg = "accepted", ""
            except ArgumentTypeError as e:
                got, msg = "type", str(e)
            except ValueError as e:
                got, msg = "value", str(e)
            except Exception as e:  # noqa: BLE001 — the point of the test
                got, msg = type(e).__name__, str(e)
        ok = got in ALLOWED[want]
        if msg and (not msg.startswith(prefixes) or "\n" in msg):
            ok = False
        if not ok:
            wrong.append(f"{arg} <- {name}: want {want}, got {got}: {msg!r}")
    assert not wrong, "\n".join(wrong)


@pytest.mark.parametrize("value,name", [
    (True, "path"), (3, "path"), ([1], "path"),
])
def test_case_constructor_refuses_wrong_types(value, name):
    """Issue 24 class 8: Case(path=…), Case(toml=…), Case(overrides=…) name the argument."""
    with pytest.raises(ArgumentTypeError, match=r"^path must be a str, bytes or os.PathLike"):
        pipedyn.Case(value)
    with pytest.raises(ArgumentTypeError, match=r"^toml must be the TOML text as a str"):
        pipedyn.Case(toml=value)
    with pytest.raises(ArgumentTypeError, match=r"^overrides must be a mapping"):
        pipedyn.Case(overrides=value)


def test_empty_or_falsy_overrides_are_not_silently_ignored():
    """Issue 24 class 8: overrides=0 or [] was skipped as falsy; now a type error.
    An empty mapping is no override, as documented."""
    for bad in (0, [], "", 0.0):
        with pytest.raises(ArgumentTypeError, match=r"^overrides must be a mapping"):
            pipedyn.Case(overrides=bad)
    assert pipedyn.Case(overrides={}) == CASE


@pytest.mark.parametrize("value", [True, np.bool_(False), 1 + 0j, np.complex64(0.5),
                                   [0.5], np.array([0.5]), None, b"0.5", {"a": 1}])
def test_case_values_of_the_wrong_type_are_refused(value):
    """Issue 24 class 8: with_/set values: bool is a TOML bool (fluid.eps_g refuses
    it), complex, lists, arrays, None, bytes are refused naming the key."""
    with pytest.raises(ValueError, match=r"^fluid\.eps_g") as e:
        CASE.set("fluid.eps_g", value)
    assert "\n" not in str(e.value)
    if not isinstance(value, (bool, np.bool_)):
        assert isinstance(e.value, TypeError)


def test_huge_and_negative_integers_get_the_librarys_range_not_overflow_error():
    """Issue 24 class 8: orders=10**400 and orders=-1 raised OverflowError."""
    cases = [
        (lambda: CASE.sweep([1.0], orders=10**400),
         "orders = 1e+400 is out of range: must be an integer in [1, 200]"),
        (lambda: CASE.sweep([1.0], orders=-1),
         "orders = -1 is out of range: must be an integer in [1, 200]"),
        (lambda: CASE.shapes(1.0, points=-5),
         "points = -5 is out of range: must be an integer in [2, 100000]"),
        (lambda: CASE.convergence(n_w=[6, -1]),
         "n_w[1] = -1 is out of range: must be an integer in [1, 200]"),
        (lambda: pipedyn.reproduce([2**40]),
         "tables[0] = 1099511627776 is out of range: must be 1, 2 or 5"),
        (lambda: CASE.critical(10**400),
         "gamma_max = 1e+400 is out of range: must be a finite number in (0, 1e6]"),
        (lambda: CASE.frequencies(-(10**400)),
         "gamma_l = -1e+400 is out of range: must be a finite number in [0, 1e6]"),
        (lambda: CASE.sweep([1.0, 10**400]),
         "gamma_l[1] = 1e+400 is out of range: must be a finite number"),
        (lambda: CASE.set("fluid.eps_g", 10**400), "fluid.eps_g = 1e+400 is out of range"),
        (lambda: CASE.response(1.0, [0.0], w0=10**400), "w0 = 1e+400: must be a finite number"),
        (lambda: CASE.response(1.0, [0.0], at=-(10**400)), "at = -1e+400 is out of range"),
    ]
    for call, start in cases:
        with pytest.raises(ValueError) as e:
            call()
        assert not isinstance(e.value, (OverflowError, TypeError)), repr(e.value)
        assert str(e.value).startswith(start), str(e.value)


@pytest.mark.parametrize("call,name", [
    (lambda g: CASE.sweep(g), "gamma_l"),
    (lambda g: CASE.curve("fluid.eps_g", g, 10.0), "values"),
    (lambda g: CASE.response(1.0, g), "tau"),
    (lambda g: CASE.compare_slip(g), "eps_g"),
    (lambda g: CASE.map(("boundary.top.r", g), G), r"x\[1\]"),
    (lambda g: CASE.map(G, ("boundary.top.r", g)), r"y\[1\]"),
    (lambda g: CASE.response(1.0, [0.0], v0=(g, g)), r"v0\[0\]"),
    (lambda g: CASE.study({"fluid.eps_g": g}), r"samples\['fluid.eps_g'\]"),
])
def test_two_dimensional_grids_are_refused_never_flattened(call, name):
    """Issue 24 class 8: a 2-D grid is refused, naming the argument and the shape."""
    grid = np.full((2, 3), 0.5)
    with pytest.raises(ValueError, match=rf"^{name} must be a 1-D array, not shape \(2, 3\)"):
        call(grid)
    with pytest.raises(ValueError, match=rf"^{name} must be a 1-D array, not shape \(1, 1, 1\)"):
        call(np.full((1, 1, 1), 0.5))


def test_integer_arguments_refuse_floats_and_bools():
    """Issue 24 class 8: orders=1.5 became 1. Integers are int or NumPy integers
    (operator.index); every float is refused, integral or not, and bool."""
    for v in (1.5, 2.0, np.float64(2.0), np.float32(3.0), float("nan")):
        with pytest.raises(ArgumentTypeError, match=r"^orders must be an integer .*not the float"):
            CASE.events(orders=v)
    for v in (True, np.bool_(True)):
        with pytest.raises(ArgumentTypeError, match=r"^orders must be an integer, not a bool"):
            CASE.sweep([1.0], orders=v)
    with pytest.raises(ArgumentTypeError, match=r"^n_w must hold integers .*not float"):
        CASE.convergence(n_w=[6, 8.0])
    with pytest.raises(ArgumentTypeError, match=r"^n_w\[1\] must be an integer .*float"):
        CASE.convergence(n_w=np.array([6, 8.0], dtype=object))
    with pytest.raises(ArgumentTypeError, match=r"^tables must hold integers .*not bool"):
        pipedyn.reproduce([True])
    # NumPy integers of any width are integers: the same result as a Python int.
    want = CASE.shapes(2.0, orders=2, points=5, estimate=False)
    got = CASE.shapes(2.0, orders=np.int8(2), points=np.uint16(5), estimate=False)
    assert got.re.shape == (2, 5)
    assert np.array_equal(got.re, want.re) and np.array_equal(got.im, want.im)
    assert np.array_equal(got.omega, want.omega)


def test_bool_is_not_a_number():
    """Issue 24 class 8: frequencies(True) meant Γ_l = 1."""
    for call, name in [
        (lambda: CASE.frequencies(True), "gamma_l"),
        (lambda: CASE.frequencies(np.bool_(True)), "gamma_l"),
        (lambda: CASE.critical(True), "gamma_max"),
        (lambda: CASE.response(True, [0.0]), "gamma_l"),
        (lambda: CASE.response(1.0, [0.0], at=False), "at"),
        (lambda: CASE.response(1.0, [0.0], v0=True), "v0"),
        (lambda: CASE.events(2.0, step=True), "step"),
    ]:
        with pytest.raises(ArgumentTypeError, match=rf"^{name} must be a real number, not a bool"):
            call()
    for call, name in [
        (lambda: CASE.sweep([True, False]), "gamma_l"),
        (lambda: CASE.sweep(np.array([True])), "gamma_l"),
        (lambda: CASE.response(1.0, [True]), "tau"),
        (lambda: CASE.map(("boundary.top.r", [True]), G), r"x\[1\]"),
        (lambda: CASE.compare_slip([True]), "eps_g"),
    ]:
        with pytest.raises(ArgumentTypeError, match=rf"^{name} must hold real numbers.*bool"):
            call()


def test_complex_input_is_refused_not_cast():
    """Issue 24 class 8: complex input was cast to its real part."""
    for call, pattern in [
        (lambda: CASE.frequencies(4 + 0j), r"^gamma_l must be a real number, not complex"),
        (lambda: CASE.frequencies(np.complex128(4)), r"^gamma_l must be a real number, not complex"),
        (lambda: CASE.critical(np.complex64(10)), r"^gamma_max must be a real number, not complex"),
        (lambda: CASE.sweep(np.array([1 + 0j])), r"^gamma_l must hold real numbers.*complex"),
        (lambda: CASE.sweep([1.0, 2j]), r"^gamma_l must hold real numbers.*complex"),
        (lambda: CASE.response(1.0, [0.0], w0=1j), r"^w0 must be a real number, not complex"),
        (lambda: CASE.set("fluid.eps_g", 0.5 + 0j), r"^fluid\.eps_g must be a bool, a real"),
    ]:
        with pytest.raises(ArgumentTypeError, match=pattern):
            call()


def test_wrong_types_are_both_type_error_and_value_error():
    """Issue 24 class 8: the rule stated in the README — a wrong type is
    ArgumentTypeError, a subclass of TypeError and of ValueError."""
    assert issubclass(ArgumentTypeError, TypeError)
    assert issubclass(ArgumentTypeError, ValueError)
    with pytest.raises(TypeError):
        CASE.critical("10")
    with pytest.raises(ValueError):
        CASE.critical("10")
    # A value of the right type out of range is a ValueError, not a TypeError.
    with pytest.raises(ValueError) as e:
        CASE.critical(-1.0)
    assert not isinstance(e.value, TypeError)


def test_ragged_and_odd_containers_name_the_argument():
    """Issue 24 class 8: NumPy's own 'inhomogeneous shape' error did not name the argument."""
    with pytest.raises(ValueError, match=r"^gamma_l is ragged"):
        CASE.sweep([[1.0], [2.0, 3.0]])
    with pytest.raises(ValueError, match=r"^n_w is ragged"):
        CASE.convergence(n_w=[[6], [8, 10]])
    for odd in ({1.0}, {"a": 1.0}, (x for x in [1.0]), None):
        with pytest.raises(ArgumentTypeError, match=r"^gamma_l must be a 1-D array of real"):
            CASE.sweep(odd)


def test_accepted_numpy_inputs_give_the_same_result_as_python_floats():
    """Issue 24 class 8: float16/int8/uint64 dtypes, NumPy scalars, 0-d,
    non-contiguous and read-only arrays are converted without changing a value.
    Reference: the same call with a plain Python list of floats."""
    want = CASE.sweep([0.0, 2.0, 4.0], orders=2, estimate=False).omega
    ro = np.array([0.0, 2.0, 4.0])
    ro.flags.writeable = False
    for grid in (np.arange(6.0)[::2], ro, np.array([0, 2, 4], dtype=np.int8),
                 np.array([0, 2, 4], dtype=np.uint64), np.array([0, 2, 4], dtype=np.float16),
                 np.array([0.0, 2, 4], dtype=object), [0, 2, 4]):
        got = CASE.sweep(grid, orders=np.int64(2), estimate=np.bool_(False)).omega
        assert np.array_equal(got, want), grid
    one = CASE.frequencies(2.5, estimate=False).omega
    for v in (np.float64(2.5), np.float32(2.5), np.float16(2.5), np.array(2.5)):
        assert np.array_equal(CASE.frequencies(v, estimate=False).omega, one), repr(v)
    assert np.array_equal(CASE.frequencies(np.int8(2), estimate=False).omega,
                          CASE.frequencies(2.0, estimate=False).omega)


# ---------------------------------------------------------------- case files

TEXT = (ROOT / "fixtures" / "fu2025.toml").read_text()


def test_a_case_file_is_read_once_at_construction(tmp_path, monkeypatch):
    """Issue 24 class 8: editing the file after Case(path) changes nothing; a
    relative path survives os.chdir; the source is the absolute path (display only)."""
    monkeypatch.chdir(tmp_path)
    pathlib.Path("c.toml").write_text(TEXT.replace("eps_g = 0.5", "eps_g = 0.9", 1))
    by_init = pipedyn.Case("c.toml")
    by_name = pipedyn.Case.from_file(pathlib.Path("c.toml"))
    by_bytes = pipedyn.Case(b"c.toml")
    reference = CASE.set("fluid.eps_g", 0.9)
    want = reference.critical().gamma_l
    assert by_init == by_name == by_bytes == reference
    for c in (by_init, by_name, by_bytes):
        assert c.source == str(tmp_path / "c.toml")
    # Edited, then moved out of reach of the relative path, then deleted.
    pathlib.Path("c.toml").write_text(TEXT)
    assert by_init.critical().gamma_l == want
    (tmp_path / "elsewhere").mkdir()
    os.chdir(tmp_path / "elsewhere")
    assert by_name.critical().gamma_l == want
    os.remove(tmp_path / "c.toml")
    assert by_bytes.critical().gamma_l == want
    assert repr(by_init).startswith(f"Case({str(tmp_path / 'c.toml')!r}")
    # Pickling goes by the TOML text, not the path.
    assert pickle.loads(pickle.dumps(by_init)) == reference
    # A path that does not exist (now) is a ValueError naming it.
    with pytest.raises(ValueError, match=r"cannot read case file .*c\.toml"):
        pipedyn.Case("c.toml")


# ---------------------------------------------------------------- sampling

def test_sampling_refuses_hostile_input_with_value_errors_naming_it():
    """Issue 24 class 8: Choice("ab") raised IndexError, Uniform("0", 1) and
    Normal(0, 10**400) a bare TypeError, draw(10**400) NumPy's unnamed error,
    seed=1.5 a bare TypeError; now each is a ValueError naming the argument."""
    s = pipedyn.sampling
    u = s.Uniform(0, 1)
    cases = [
        (lambda: s.draw(10**400, {"a": u}), r"^n must be an integer in \[1, 2\^63\), not 1e\+400"),
        (lambda: s.draw(-3, {"a": u}), r"^n must be an integer in \[1, 2\^63\), not -3"),
        (lambda: s.draw(2.0, {"a": u}), r"^n must be an integer .*not the float 2\.0"),
        (lambda: s.draw(True, {"a": u}), r"^n must be an integer, not a bool"),
        (lambda: s.draw(5, {"a": u}, seed=-1), r"^seed must be an integer >= 0, not -1"),
        (lambda: s.draw(5, {"a": u}, seed=1.5), r"^seed must be an integer"),
        (lambda: s.draw(5, [("a", u)]), r"^spec must be a mapping"),
        (lambda: s.draw(5, {1: u}), r"^spec keys must be case keys"),
        (lambda: s.draw(5, {"a": 3}), r"^spec\['a'\] must be Uniform"),
        (lambda: s.Uniform("0", 1), r"^Uniform\.low must be a single real number"),
        (lambda: s.Uniform(0, 1 + 1j), r"^Uniform\.high must be a real number, not complex"),
        (lambda: s.Uniform(1, 0), r"^Uniform\(low=1\.0, high=0\.0\): need finite low < high"),
        (lambda: s.Normal(0, True), r"^Normal\.std must be a real number, not a bool"),
        (lambda: s.Normal(0, 10**400), r"^Normal\(mean=0\.0, std=inf\): need finite"),
        (lambda: s.LogNormal(-1, 0.1), r"^LogNormal\(median=-1\.0"),
        (lambda: s.Choice("ab"), r"^Choice\.options must be a list of strings or of numbers"),
        (lambda: s.Choice([]), r"^Choice\(options=\[\]\): give at least one option"),
        (lambda: s.Choice([1, "a"]), r"^Choice\.options mixes strings and numbers"),
        (lambda: s.Choice(["a", "b"], p=[1.0]), r"^Choice\.p has 1 values, options 2"),
        (lambda: s.Choice(["a", "b"], p=[0.7, 0.7]), r"^Choice\.p = \[0\.7, 0\.7\] is out of"),
        (lambda: s.Choice(["a", "b"], p=[[0.5, 0.5]]), r"^Choice\.p must be a 1-D array"),
        (lambda: s.quantiles([1.0, 2.0], q=[1.5]), r"^q = \[1\.5\] is out of range"),
        (lambda: s.quantiles([[1.0, 2.0]]), r"^values must be a 1-D array, not shape \(1, 2\)"),
    ]
    for call, pattern in cases:
        with pytest.raises(ValueError, match=pattern) as e:
            call()
        assert "\n" not in str(e.value)


def test_sampling_draws_what_it_drew_before_the_checks():
    """Issue 24 class 8: the checks convert without changing a draw: the same seed gives the
    same samples as NumPy's generator called directly (the reference)."""
    s = pipedyn.sampling
    got = s.draw(np.int64(100), {"a": s.Uniform(0, 1), "b": s.Choice(["x", "y"], p=(0.25, 0.75)),
                                 "c": s.LogNormal(2, 0.3)}, seed=np.uint8(7))
    rng = np.random.default_rng(7)
    assert np.array_equal(got["a"], rng.uniform(0.0, 1.0, 100))
    assert np.array_equal(got["b"], np.array(["x", "y"])[rng.choice(2, size=100, p=[0.25, 0.75])])
    assert np.array_equal(got["c"], rng.lognormal(np.log(2.0), 0.3, 100))


def test_case_paths_of_any_bytes_and_non_files(tmp_path):
    """Issue 24 class 8: a bytes path (even not UTF-8) is a path, read once;
    a FIFO or a directory is refused at once with a ValueError naming the file."""
    p = os.path.join(os.fsencode(tmp_path), b"caf\xff.toml")
    with open(p, "wb") as f:
        f.write(TEXT.encode())
    case = pipedyn.Case(p)
    # The source is for display: the undecodable byte shows as U+FFFD.
    assert case == CASE and case.source == str(tmp_path / "caf\ufffd.toml")
    fifo = tmp_path / "fifo.toml"
    os.mkfifo(fifo)
    with pytest.raises(ValueError, match=r"^cannot read case file .*fifo\.toml.*not a regular"):
        pipedyn.Case(fifo)
    with pytest.raises(ValueError, match=r"^cannot read case file .*not a regular"):
        pipedyn.Case.from_file(tmp_path)
