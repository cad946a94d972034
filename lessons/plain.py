"""Answers as plain data: what a student's code gave, in a form that crosses a process boundary.

The exercise checks never look at the student's objects themselves. A student's value (or the
result of calling the student's function on one input) is first turned into plain data by
`to_plain`: numbers, strings, arrays of floats, lists and tuples of those, None, `...`, or a
record of the exception it raised. The grader's side turns that back into Python values with
`from_plain`, which accepts nothing else. In a student's kernel both steps run in one process
(`grader.check`); under `make grade` the first runs in the sandbox and only JSON comes back.
Either way the judge sees the same values, so an object whose `__eq__` always says True, or a
number that lies about itself, is just "not a number" to it.
"""

import math

import numpy as np

MAX_ITEMS = 100_000        # numbers in one answer; more is refused
MAX_DEPTH = 4              # nesting of lists and tuples
MAX_TEXT = 2_000           # characters kept of a string or an error message


class Raised:
    """The student's code raised an exception (or ran over its time)."""

    def __init__(self, type_name, message):
        self.type_name, self.message = type_name, message

    def __repr__(self):
        return f"Raised({self.type_name}: {self.message})"


class Missing:
    """The name the question asks for is not defined in the student's notebook."""

    def __repr__(self):
        return "Missing()"


class Unsupported:
    """A value that is neither a number, a string, an array nor a list or tuple of them."""

    def __init__(self, type_name):
        self.type_name = type_name

    def __repr__(self):
        return f"Unsupported({self.type_name})"


class ChangedInput:
    """The student's function changed one of its input arrays in place."""

    def __init__(self, index):
        self.index = index

    def __repr__(self):
        return f"ChangedInput({self.index})"


class Function:
    """A function: only whether its body is still blank (`...`) crosses over."""

    def __init__(self, blank):
        self.blank = blank

    def __repr__(self):
        return f"Function(blank={self.blank})"


class PlainDataError(ValueError):
    """Data that `to_plain` would never produce (a forged or truncated answer file)."""


def _short(text):
    text = str(text)
    return text if len(text) <= MAX_TEXT else text[:MAX_TEXT] + "..."


def _number(value):
    return {"t": "number", "v": _finite_or_name(float(value))}


def _finite_or_name(x):
    """JSON has no NaN or infinity: they travel as strings."""
    if math.isfinite(x):
        return x
    return "nan" if math.isnan(x) else ("inf" if x > 0 else "-inf")


def to_plain(value, depth=0):
    """The plain-data form of `value` (see the module's docstring)."""
    if value is None:
        return {"t": "none"}
    if value is Ellipsis:
        return {"t": "ellipsis"}
    if isinstance(value, (bool, np.bool_)):
        return {"t": "bool", "v": bool(value)}
    if isinstance(value, (int, float, np.integer, np.floating)):
        try:
            return _number(value)
        except (OverflowError, ValueError):
            return {"t": "unsupported", "type": type(value).__name__}
    if isinstance(value, str):
        return {"t": "str", "v": _short(value)}
    if isinstance(value, (list, tuple)) and depth < MAX_DEPTH:
        if len(value) > MAX_ITEMS:
            return {"t": "unsupported", "type": f"{type(value).__name__} of {len(value)} items"}
        return {"t": type(value).__name__ if type(value) in (list, tuple) else "list",
                "items": [to_plain(item, depth + 1) for item in value]}
    if isinstance(value, np.ndarray) and value.dtype.kind in "biuf":
        if value.size > MAX_ITEMS:
            return {"t": "unsupported", "type": f"array of {value.size} numbers"}
        flat = np.asarray(value, dtype=float).ravel()
        return {"t": "array", "shape": list(value.shape),
                "v": [_finite_or_name(float(x)) for x in flat]}
    if callable(value):
        return {"t": "function", "blank": False}
    if hasattr(value, "__array__") and depth < MAX_DEPTH:     # quatlib.Quaternion and the like
        try:
            array = np.asarray(value)
        except Exception:
            array = None
        if isinstance(array, np.ndarray) and array.dtype.kind in "biuf":
            return to_plain(array, depth + 1)
    return {"t": "unsupported", "type": type(value).__name__}


def raised(error):
    """The plain-data record of an exception."""
    return {"t": "raised", "type": type(error).__name__, "message": _short(error)}


def _float(x):
    if isinstance(x, bool) or not isinstance(x, (int, float, str)):
        raise PlainDataError(f"not a number: {x!r}")
    if isinstance(x, str):
        if x not in ("nan", "inf", "-inf"):
            raise PlainDataError(f"not a number: {x!r}")
        return float(x)
    return float(x)


def from_plain(data, depth=0):
    """Python values from plain data; PlainDataError for anything `to_plain` would not write."""
    if not isinstance(data, dict) or not isinstance(data.get("t"), str):
        raise PlainDataError(f"not an answer record: {str(data)[:80]}")
    kind = data["t"]
    if kind == "none":
        return None
    if kind == "ellipsis":
        return Ellipsis
    if kind == "missing":
        return Missing()
    if kind == "bool":
        if not isinstance(data.get("v"), bool):
            raise PlainDataError("bool without a bool")
        return data["v"]
    if kind == "number":
        return _float(data.get("v"))
    if kind == "str":
        if not isinstance(data.get("v"), str):
            raise PlainDataError("str without a string")
        return _short(data["v"])
    if kind in ("list", "tuple"):
        items = data.get("items")
        if not isinstance(items, list) or depth >= MAX_DEPTH or len(items) > MAX_ITEMS:
            raise PlainDataError(f"{kind} without a valid item list")
        values = [from_plain(item, depth + 1) for item in items]
        return values if kind == "list" else tuple(values)
    if kind == "array":
        shape, flat = data.get("shape"), data.get("v")
        if (not isinstance(shape, list) or not all(isinstance(n, int) and not isinstance(n, bool)
                                                   and 0 <= n <= MAX_ITEMS for n in shape)
                or not isinstance(flat, list) or len(flat) > MAX_ITEMS
                or len(flat) != math.prod(shape)):
            raise PlainDataError("array whose shape and numbers do not match")
        return np.array([_float(x) for x in flat], dtype=float).reshape(shape)
    if kind == "function":
        return Function(bool(data.get("blank")))
    if kind == "changed_input":
        index = data.get("index")
        if not isinstance(index, int) or isinstance(index, bool) or not 0 <= index < 100:
            raise PlainDataError("changed_input without an argument index")
        return ChangedInput(index)
    if kind == "raised":
        return Raised(_short(data.get("type", "Exception")), _short(data.get("message", "")))
    if kind == "unsupported":
        return Unsupported(_short(data.get("type", "object")))
    raise PlainDataError(f"unknown answer record {kind!r}")
