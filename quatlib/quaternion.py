"""A small `Quaternion` class over the array functions, so that notebook code reads like the slides.

Everything it does is a call to a quatlib function on its `.array` (shape (..., 4)).
"""

import numpy as np

from . import algebra, rotations, matrices
from ._checks import as_quaternion


def _format_number(x):
    """Four decimals with trailing zeros removed and no negative zero: 0.70710678 -> '0.7071'."""
    text = f"{x:.4f}".rstrip("0").rstrip(".")
    return "0" if text in ("-0", "") else text


def format_quaternion(q):
    """Text 'w + xi + yj + zk' of one quaternion, e.g. '0.7071 + 0.7071i + 0j + 0k'.

    >>> format_quaternion([0.5, -0.5, 0, 1])
    '0.5 - 0.5i + 0j + 1k'
    """
    w, x, y, z = (_format_number(float(c)) for c in as_quaternion(q))
    text = w
    for value, unit in ((x, "i"), (y, "j"), (z, "k")):
        sign, magnitude = ("-", value[1:]) if value.startswith("-") else ("+", value)
        text += f" {sign} {magnitude}{unit}"
    return text


class Quaternion:
    """Quaternion (or array of them) w + xi + yj + zk with operators.

    ``*`` is the Hamilton product (or scaling by a number), ``+``/``-`` add componentwise,
    ``abs(q)`` is the norm, ``~q`` or ``q.conjugate()`` the conjugate.

    >>> i, j = Quaternion([0, 1, 0, 0]), Quaternion([0, 0, 1, 0])
    >>> i * j
    0 + 0i + 0j + 1k
    >>> q = Quaternion.from_axis_angle([1, 0, 0], np.pi / 2)
    >>> q
    0.7071 + 0.7071i + 0j + 0k
    >>> abs(q * ~q)
    1.0
    >>> q.rotate([0, 1, 0]).round(12) + 0.0
    array([0., 0., 1.])
    """

    __array_priority__ = 1000   # let `numpy_array * Quaternion` call our __rmul__

    def __init__(self, components):
        self.array = as_quaternion(components).copy()

    @classmethod
    def from_axis_angle(cls, axis, angle):
        """The rotation by `angle` radians about `axis` (see quatlib.from_axis_angle)."""
        return cls(rotations.from_axis_angle(axis, angle))

    @property
    def w(self):
        return self.array[..., 0]

    @property
    def vector(self):
        """The imaginary part [x, y, z]."""
        return self.array[..., 1:]

    @property
    def shape(self):
        """Leading shape: () for one quaternion."""
        return self.array.shape[:-1]

    def __array__(self, dtype=None, copy=None):
        return self.array if dtype is None else self.array.astype(dtype)

    def __mul__(self, other):
        if isinstance(other, Quaternion):
            return Quaternion(algebra.multiply(self.array, other.array))
        if np.ndim(other) == 0:
            return Quaternion(self.array * float(other))
        return NotImplemented

    def __rmul__(self, other):
        if np.ndim(other) == 0:
            return Quaternion(float(other) * self.array)
        return NotImplemented

    def __add__(self, other):
        return Quaternion(self.array + np.asarray(other))

    def __sub__(self, other):
        return Quaternion(self.array - np.asarray(other))

    def __neg__(self):
        return Quaternion(-self.array)

    def __invert__(self):
        return self.conjugate()

    def __abs__(self):
        length = algebra.norm(self.array)
        return float(length) if length.ndim == 0 else length

    def __eq__(self, other):
        if not isinstance(other, Quaternion):
            return NotImplemented
        return bool(np.array_equal(self.array, other.array))

    __hash__ = None

    def conjugate(self):
        return Quaternion(algebra.conjugate(self.array))

    def inverse(self):
        return Quaternion(algebra.inverse(self.array))

    def normalized(self):
        return Quaternion(algebra.normalize(self.array))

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
