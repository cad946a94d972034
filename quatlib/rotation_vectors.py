"""Rotation vectors: axis times angle, the "exponential coordinates" of a rotation.

The rotation by theta about the unit axis a has the rotation vector v = theta a, and its unit
quaternion is the exponential of half of it (lesson 07)::

    q = exp(<0, v / 2>) = < cos(|v| / 2), (v / |v|) sin(|v| / 2) >,     v = 2 vec(log q)

scipy's `Rotation.from_rotvec` / `as_rotvec` use the same convention.
"""

import numpy as np

from ._checks import as_quaternion, as_vector, unit
from .algebra import _exp, _log
from .rotations import NOT_A_ROTATION, _canonical


def from_rotation_vector(v):
    """Unit quaternion (..., 4) of the rotation vectors v (..., 3): exp(<0, v/2>).

    |v| is the angle in radians, v / |v| the axis; v = 0 is the identity. Exact for tiny |v|
    (no division by |v|).

    >>> np.round(from_rotation_vector([0, 0, np.pi / 2]), 4)       # 90 degrees about z
    array([0.7071, 0.    , 0.    , 0.7071])
    >>> from_rotation_vector([0, 0, 0])
    array([1., 0., 0., 0.])
    """
    return _from_rotation_vector(as_vector(v, "v"))


def _from_rotation_vector(v):
    """The kernel of from_rotation_vector, for finite v."""
    half = np.concatenate([np.zeros(v.shape[:-1] + (1,)), 0.5 * v], axis=-1)
    return _exp(half)


def to_rotation_vector(q):
    """Rotation vector (..., 3) of the rotation q: axis times angle, with the angle in [0, pi].

    q need not be unit length; q and -q give the same vector. At exactly 180 degrees, v and -v
    are the same rotation: the one returned comes from the sign of q with its first nonzero
    component positive (`canonical`), so one rotation always gives one vector.

    >>> np.round(to_rotation_vector([np.sqrt(0.5), 0, 0, np.sqrt(0.5)]), 4)   # 90 deg about z
    array([0.    , 0.    , 1.5708])
    >>> np.round(to_rotation_vector([-np.sqrt(0.5), 0, 0, -np.sqrt(0.5)]), 4)  # -q: the same
    array([0.    , 0.    , 1.5708])
    """
    return _to_rotation_vector(unit(as_quaternion(q, "q"), "q", NOT_A_ROTATION))


def _to_rotation_vector(q, name="q"):
    """The kernel of to_rotation_vector, for unit q."""
    return 2.0 * _log(_canonical(q), name)[..., 1:]
