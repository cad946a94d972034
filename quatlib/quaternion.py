"""A small `Quaternion` class over the array functions, so that notebook code reads like the slides.

Everything it does is a call to a quatlib function on its `.array` (shape (..., 4)).
"""

import numpy as np

from . import algebra, rotations, matrices
from ._checks import as_quaternion, as_real, broadcast, check_result, unit


def _format_number(x):
    """Four decimals with trailing zeros removed and no negative zero: 0.70710678 -> '0.7071'."""
    text = f"{x:.4f}".rstrip("0").rstrip(".")
    return "0" if text in ("-0", "") else text


def format_quaternion(q):
    """Text 'w + xi + yj + zk' of one quaternion, e.g. '0.7071 + 0.7071i + 0j + 0k'.

    >>> format_quaternion([0.5, -0.5, 0, 1])
    '0.5 - 0.5i + 0j + 1k'
    """
    q = as_quaternion(q)
    if q.shape != (4,):
        raise ValueError(f"q must be one quaternion of shape (4,); got shape {q.shape} "
                         f"(repr(Quaternion(q)) prints an array of them)")
    w, x, y, z = (_format_number(c) for c in q.tolist())
    text = w
    for value, unit in ((x, "i"), (y, "j"), (z, "k")):
        sign, magnitude = ("-", value[1:]) if value.startswith("-") else ("+", value)
        text += f" {sign} {magnitude}{unit}"
    return text


def _result(array, what):
    """A Quaternion around a sum, difference, product or quotient, once it is known to be
    finite: the operands were, so an infinite entry means the result overflowed float64."""
    with np.errstate(over="ignore", invalid="ignore"):
        return Quaternion._of(check_result(array, ("the quaternions",),
                                           f"are too large: {what}"))


def _read_only(array):
    view = array.view()
    view.flags.writeable = False
    return view


def _real_number(x):
    """x as a float if it is a real number (not a bool), else None; NaN or inf: ValueError."""
    if isinstance(x, (bool, np.bool_)) or not isinstance(x, (int, float, np.integer,
                                                              np.floating)):
        return None
    return float(as_real(x, "the real number"))


class Quaternion:
    """Quaternion (or array of them) w + xi + yj + zk with operators.

    ``*`` is the Hamilton product, ``/`` multiplies by the inverse on the right (p / q = p q^-1),
    ``**`` is `power`, ``abs(q)`` the norm, ``~q`` or ``q.conjugate()`` the conjugate. A real
    number r in ``+ - * /`` is the quaternion (r, 0, 0, 0), so ``q + 1`` adds 1 to w and
    ``2 * q`` scales. Anything else (lists, numpy arrays, complex numbers, bools) is a TypeError:
    wrap arrays in Quaternion(...) first.

    >>> i, j = Quaternion([0, 1, 0, 0]), Quaternion([0, 0, 1, 0])
    >>> i * j
    0 + 0i + 0j + 1k
    >>> i + 1
    1 + 1i + 0j + 0k
    >>> q = Quaternion.from_axis_angle([1, 0, 0], np.pi / 2)
    >>> q
    0.7071 + 0.7071i + 0j + 0k
    >>> abs(q * ~q)
    1.0
    >>> q.rotate([0, 1, 0]).round(12) + 0.0
    array([0., 0., 1.])
    """

    __array_ufunc__ = None   # numpy defers to our operators: `array * q` is not elementwise

    def __init__(self, components):
        self.array = as_quaternion(components, "components").copy()

    @classmethod
    def _of(cls, array):
        """A Quaternion around a new array that a kernel computed (checked already, owned by
        nobody else): no second check, no copy."""
        q = cls.__new__(cls)
        q.array = array
        return q

    @classmethod
    def from_axis_angle(cls, axis, angle):
        """The rotation by `angle` radians about `axis` (see quatlib.from_axis_angle)."""
        return cls._of(rotations.from_axis_angle(axis, angle))

    @property
    def w(self):
        """The scalar part, a read-only view."""
        return _read_only(self.array[..., 0])

    @property
    def vector(self):
        """The imaginary part [x, y, z], a read-only view."""
        return _read_only(self.array[..., 1:])

    @property
    def shape(self):
        """Leading shape: () for one quaternion."""
        return self.array.shape[:-1]

    def __array__(self, dtype=None, copy=None):
        if dtype is not None and np.dtype(dtype) != self.array.dtype:
            if copy is False:
                raise ValueError("converting a Quaternion to another dtype needs a copy")
            return self.array.astype(dtype)
        # A copy if asked for, else a read-only view: writing into np.asarray(q) must not
        # change q behind its back.
        return self.array.copy() if copy else _read_only(self.array)

    def _plus_real(self, r):
        return _result(self.array + [r, 0.0, 0.0, 0.0], "the sum")

    def _same_shape(self, other):
        broadcast(("the left quaternion", self.array, 1), ("the right one", other.array, 1))
        return other.array

    def __add__(self, other):
        if isinstance(other, Quaternion):
            return _result(self.array + self._same_shape(other), "the sum")
        r = _real_number(other)
        return NotImplemented if r is None else self._plus_real(r)

    __radd__ = __add__

    def __sub__(self, other):
        if isinstance(other, Quaternion):
            return _result(self.array - self._same_shape(other), "the difference")
        r = _real_number(other)
        return NotImplemented if r is None else self._plus_real(-r)

    def __rsub__(self, other):
        r = _real_number(other)
        return NotImplemented if r is None else (-self)._plus_real(r)

    def __mul__(self, other):
        if isinstance(other, Quaternion):
            return Quaternion._of(algebra._multiply(self.array, other.array))
        r = _real_number(other)
        return NotImplemented if r is None else _result(self.array * r, "the product")

    def __rmul__(self, other):
        r = _real_number(other)
        return NotImplemented if r is None else _result(r * self.array, "the product")

    def __truediv__(self, other):
        if isinstance(other, Quaternion):
            return Quaternion._of(algebra._multiply(self.array, algebra._inverse(other.array)))
        r = _real_number(other)
        if r == 0:
            raise ZeroDivisionError("division of a quaternion by the real number 0")
        return NotImplemented if r is None else _result(self.array / r, "the quotient")

    def __rtruediv__(self, other):
        r = _real_number(other)
        return NotImplemented if r is None else _result(r * algebra._inverse(self.array),
                                                        "the quotient")

    def __pow__(self, t):
        r = _real_number(t)
        return NotImplemented if r is None else Quaternion._of(algebra._power(self.array,
                                                                              np.asarray(r)))

    def __neg__(self):
        return Quaternion._of(-self.array)

    def __invert__(self):
        return self.conjugate()

    def __abs__(self):
        length = algebra._norm(self.array)
        return float(length) if length.ndim == 0 else length

    def __eq__(self, other):
        if not isinstance(other, Quaternion):
            return NotImplemented
        return bool(np.array_equal(self.array, other.array))

    __hash__ = None

    def conjugate(self):
        return Quaternion._of(algebra._conjugate(self.array))

    def inverse(self):
        return Quaternion._of(algebra._inverse(self.array))

    def normalized(self):
        return Quaternion._of(unit(self.array, "q",
                                   "a zero quaternion has no direction to normalise"))

    def rotate(self, v):
        """q v q^-1 for vectors v (..., 3)."""
        return rotations.rotate(self.array, v)

    def to_matrix(self):
        return matrices.to_matrix(self.array)

    def __repr__(self):
        if self.array.ndim == 1:
            return format_quaternion(self.array)
        rows = [format_quaternion(q) for q in self.array.reshape(-1, 4)]
        return f"Quaternion array of shape {self.shape}:\n" + "\n".join("  " + r for r in rows)
