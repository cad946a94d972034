"""Unit quaternions as 3D rotations: axis-angle, rotating vectors, the angle between orientations.

Rotations are *active* (they move vectors; the frame stays put) and right-handed: a positive angle
about an axis turns counter-clockwise when the axis points at you. The unit quaternion of a
rotation by theta about the unit axis a is (slides, "Quaternions as Rotations")::

    q = < cos(theta/2), a sin(theta/2) >

q and -q are the same rotation (the double cover); `canonical` picks the one with w >= 0.
"""

import math

import numpy as np

from ._blocks import components, fill, in_blocks, one, rows
from ._checks import (SAFE_MAX, SAFE_MIN, NotSafe, as_quaternion, as_real, as_vector, broadcast,
                      check_result, finite, require_safe, scaled, squared_norm_fast, unit,
                      vector_length)
from .algebra import hamilton

NOT_A_ROTATION = "a zero quaternion is not a rotation"


def identity(shape=()):
    """The identity rotation 1 = [1, 0, 0, 0], repeated over `shape` (an int >= 0 or a tuple).

    >>> identity()
    array([1., 0., 0., 0.])
    >>> identity(2).shape
    (2, 4)
    """
    out = np.zeros(_as_shape(shape) + (4,))
    out[..., 0] = 1.0
    return out


def _as_shape(shape):
    items = (shape,) if not isinstance(shape, (tuple, list)) else tuple(shape)
    for n in items:
        if isinstance(n, (bool, np.bool_)) or not isinstance(n, (int, np.integer)):
            raise TypeError(f"shape must be an int >= 0 or a tuple of them; got {shape!r}")
        if n < 0:
            raise ValueError(f"shape must not be negative; got {shape!r}")
    return tuple(int(n) for n in items)


def from_axis_angle(axis, angle):
    """Unit quaternion < cos(theta/2), a sin(theta/2) > of a rotation by `angle` (radians).

    `axis` (..., 3) need not be unit length (it is normalised) but must not be zero;
    `angle` (...) broadcasts against it.

    >>> np.round(from_axis_angle([0, 0, 1], np.pi / 2), 4)   # 90 degrees about z
    array([0.7071, 0.    , 0.    , 0.7071])
    """
    axis, angle = as_vector(axis, "axis"), as_real(angle, "angle")
    broadcast(("axis", axis, 1), ("angle", angle, 0))
    return _from_axis_angle(unit(axis, "axis", "a rotation needs a nonzero axis"), angle)


def _from_axis_angle(unit_axis, angle):
    """The kernel of from_axis_angle, for a unit axis and a finite angle that broadcast."""
    half = 0.5 * angle
    vector = np.sin(half)[..., np.newaxis] * unit_axis
    scalar = np.broadcast_to(np.cos(half), vector.shape[:-1])
    return np.concatenate([scalar[..., np.newaxis], vector], axis=-1)


def to_axis_angle(q):
    """Axis and angle of the rotation q: returns ``(axis, angle)``, shapes (..., 3) and (...).

    The angle is in [0, pi] (q and -q give the same answer). The identity has every axis; the
    x axis [1, 0, 0] is returned for it. q need not be unit length; a zero q raises ValueError.

    >>> axis, angle = to_axis_angle([0.7071068, 0, 0, 0.7071068])
    >>> axis, round(float(np.degrees(angle)), 3)
    (array([0., 0., 1.]), 90.0)
    """
    q = _canonical(unit(as_quaternion(q), "q", NOT_A_ROTATION))
    vector = q[..., 1:]
    sin_half = vector_length(vector)
    angle = 2.0 * np.arctan2(sin_half, q[..., 0])
    has_axis = sin_half > 0
    axis = np.where(has_axis[..., np.newaxis],
                    vector / np.where(has_axis, sin_half, 1.0)[..., np.newaxis],
                    [1.0, 0.0, 0.0])
    return axis, angle


def rotate(q, v):
    """Rotate vectors: v' = q v q^-1, with v written as the pure quaternion <0, v>.

    Evaluated without two full quaternion products, using the expansion for q = <w, u>::

        q v q^-1 = v + 2 w (u x v) + 2 u x (u x v)        (for |q| = 1)

    q need not be unit length (q and c q rotate alike); a zero q raises ValueError.
    Broadcasts q (..., 4) against v (..., 3).

    >>> q = from_axis_angle([0, 0, 1], np.pi / 2)
    >>> np.round(rotate(q, [1, 0, 0]), 12) + 0.0          # x turns into y
    array([0., 1., 0.])
    """
    # NaN or infinity in q shows up in |q|^2, which the blocks check; in v, it shows up in v'.
    # Either way the finite checks run only then, instead of once more over all the input.
    q, v = as_quaternion(q, check_finite=False), as_vector(v, check_finite=False)
    leading = broadcast(("q", q, 1), ("v", v, 1))
    if q.size == 4 and v.size == 3:
        w, x, y, z = one(q)
        n2 = (w * w + y * y) + (x * x + z * z)     # summed in the order numpy's einsum uses
        if SAFE_MIN <= n2 <= SAFE_MAX:
            rotated = sandwich((w, x, y, z), one(v), 2.0 / n2)
            if all(map(math.isfinite, rotated)):
                return np.array(rotated).reshape(leading + (3,))
    with np.errstate(over="ignore", invalid="ignore"):
        try:
            out = in_blocks(_rotate_block, (q, v), (1, 1), (3,), leading)
        except NotSafe:                   # |q| < 1e-150 or > 1e150 somewhere, zero, or NaN
            q = scaled(finite(q, "q"), "q", NOT_A_ROTATION)[0]
            out = in_blocks(_rotate_block, (q, v), (1, 1), (3,), leading)
        if not np.isfinite(out).all():
            # Near the top of the float range an intermediate can overflow although v' fits:
            # rotate v scaled by a power of two (exactly), then scale back.
            v, k = scaled(finite(v, "v"), "v")
            out = in_blocks(_rotate_block, (q, v), (1, 1), (3,), leading)
            out = np.ldexp(out, np.broadcast_to(k, leading)[..., np.newaxis])
            return check_result(out, ("v",), "is too large: the rotated vector")
    return out


def _rotate_block(out, q, v):
    n2 = squared_norm_fast(q)
    require_safe(n2)
    fill(out, sandwich(rows(q), rows(v), 2.0 / n2))


def sandwich(q, v, scale):
    """q v q^-1 for q = (w, u1, u2, u3), v = (v1, v2, v3) and scale = 2 / |q|^2, given as numbers
    or arrays of components: v + scale (w c + u x c) with c = u x v."""
    w, u1, u2, u3 = q
    v1, v2, v3 = v
    c1 = u2 * v3 - u3 * v2
    c2 = u3 * v1 - u1 * v3
    c3 = u1 * v2 - u2 * v1
    return (v1 + scale * (w * c1 + u2 * c3 - u3 * c2),
            v2 + scale * (w * c2 + u3 * c1 - u1 * c3),
            v3 + scale * (w * c3 + u1 * c2 - u2 * c1))


def angle_between(p, q):
    """The 3D rotation angle, in [0, pi], that turns orientation p into orientation q.

    It is twice the 4D angle between the quaternions, taken with |p . q| because q and -q are
    the same orientation: angle = 2 arccos(|p . q|) for unit p, q. It is computed as
    2 atan2(|vec r|, |w r|) with r = p* q, which stays accurate for nearly equal orientations
    where arccos near 1 loses half its digits. p and q need not be unit length.

    >>> p = from_axis_angle([1, 0, 0], 0.25)
    >>> round(float(angle_between(p, -p)), 12)            # blind to the sign of q
    0.0
    >>> round(float(angle_between(identity(), p)), 12)
    0.25
    """
    p, q = as_quaternion(p, "p"), as_quaternion(q, "q")
    broadcast(("p", p, 1), ("q", q, 1))
    p = unit(p, "p", NOT_A_ROTATION) * [1.0, -1.0, -1.0, -1.0]
    q = unit(q, "q", NOT_A_ROTATION)
    relative = np.stack(hamilton(components(p), components(q)), axis=-1)
    return 2.0 * np.arctan2(vector_length(relative[..., 1:]), np.abs(relative[..., 0]))


def canonical(q):
    """The representative of {q, -q} whose first nonzero component is positive (so w >= 0).

    >>> canonical([-0.5, 0.5, -0.5, 0.5])
    array([ 0.5, -0.5,  0.5, -0.5])
    >>> canonical([0, -1, 0, 0])                          # w = 0: the next component decides
    array([0., 1., 0., 0.])
    """
    return _canonical(as_quaternion(q))


def _canonical(q):
    first_nonzero = np.argmax(q != 0, axis=-1)[..., np.newaxis]
    leading = np.take_along_axis(q, first_nonzero, axis=-1)
    return np.where(leading < 0, -q, q) + 0.0   # + 0.0 turns -0.0 into 0.0
