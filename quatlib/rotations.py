"""Unit quaternions as 3D rotations: axis-angle, rotating vectors, the angle between orientations.

Rotations are *active* (they move vectors; the frame stays put) and right-handed: a positive angle
about an axis turns counter-clockwise when the axis points at you. The unit quaternion of a
rotation by theta about the unit axis a is (slides, "Quaternions as Rotations")::

    q = < cos(theta/2), a sin(theta/2) >

q and -q are the same rotation (the double cover); `canonical` picks the one with w >= 0.
"""

import numpy as np

from ._blocks import in_blocks
from ._checks import as_quaternion, as_vector, require_nonzero, squared_norm, vector_length
from .algebra import multiply, conjugate, normalize


def identity(shape=()):
    """The identity rotation 1 = [1, 0, 0, 0], repeated over `shape`.

    >>> identity()
    array([1., 0., 0., 0.])
    >>> identity(2).shape
    (2, 4)
    """
    shape = (shape,) if isinstance(shape, (int, np.integer)) else tuple(shape)
    out = np.zeros(shape + (4,))
    out[..., 0] = 1.0
    return out


def from_axis_angle(axis, angle):
    """Unit quaternion < cos(theta/2), a sin(theta/2) > of a rotation by `angle` (radians).

    `axis` (..., 3) need not be unit length (it is normalised) but must not be zero;
    `angle` (...) broadcasts against it.

    >>> np.round(from_axis_angle([0, 0, 1], np.pi / 2), 4)   # 90 degrees about z
    array([0.7071, 0.    , 0.    , 0.7071])
    """
    axis = as_vector(axis, "axis")
    length = np.sqrt(squared_norm(axis))
    require_nonzero(length, "axis", "a rotation needs a nonzero axis")
    half = 0.5 * np.asarray(angle, dtype=np.float64)
    unit_axis = axis / length[..., np.newaxis]
    vector = np.sin(half)[..., np.newaxis] * unit_axis
    scalar = np.broadcast_to(np.cos(half), vector.shape[:-1])
    return np.concatenate([scalar[..., np.newaxis], vector], axis=-1)


def to_axis_angle(q):
    """Axis and angle of the rotation q: returns ``(axis, angle)``, shapes (..., 3) and (...).

    The angle is in [0, pi] (q and -q give the same answer). The identity has every axis; the
    x axis [1, 0, 0] is returned for it. Raises ValueError for a zero quaternion.

    >>> axis, angle = to_axis_angle([0.7071068, 0, 0, 0.7071068])
    >>> axis, round(float(np.degrees(angle)), 3)
    (array([0., 0., 1.]), 90.0)
    """
    q = canonical(normalize(q))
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
    q = as_quaternion(q)
    v = as_vector(v)
    n2 = squared_norm(q)
    require_nonzero(n2, "q", "a zero quaternion is not a rotation")
    return in_blocks(_sandwich, (q, v, 2.0 / n2), (1, 1, 0), (3,))


def _sandwich(q, v, scale):
    w, u1, u2, u3 = q[..., 0], q[..., 1], q[..., 2], q[..., 3]
    v1, v2, v3 = v[..., 0], v[..., 1], v[..., 2]
    # c = u x v, then v' = v + (2/|q|^2) (w c + u x c)
    c1 = u2 * v3 - u3 * v2
    c2 = u3 * v1 - u1 * v3
    c3 = u1 * v2 - u2 * v1
    out = np.empty(np.broadcast_shapes(q.shape[:-1] + (3,), v.shape))
    out[..., 0] = v1 + scale * (w * c1 + u2 * c3 - u3 * c2)
    out[..., 1] = v2 + scale * (w * c2 + u3 * c1 - u1 * c3)
    out[..., 2] = v3 + scale * (w * c3 + u1 * c2 - u2 * c1)
    return out


def angle_between(p, q):
    """The 3D rotation angle, in [0, pi], that turns orientation p into orientation q.

    It is twice the 4D angle between the quaternions, taken with |p . q| because q and -q are
    the same orientation: angle = 2 arccos(|p . q|) for unit p, q. It is computed as
    2 atan2(|vec r|, |w r|) with r = p* q, which stays accurate for nearly equal orientations
    where arccos near 1 loses half its digits.

    >>> p = from_axis_angle([1, 0, 0], 0.25)
    >>> round(float(angle_between(p, -p)), 12)            # blind to the sign of q
    0.0
    >>> round(float(angle_between(identity(), p)), 12)
    0.25
    """
    relative = multiply(conjugate(normalize(p)), normalize(q))
    return 2.0 * np.arctan2(np.sqrt(squared_norm(relative[..., 1:])), np.abs(relative[..., 0]))


def canonical(q):
    """The representative of {q, -q} whose first nonzero component is positive (so w >= 0).

    >>> canonical([-0.5, 0.5, -0.5, 0.5])
    array([ 0.5, -0.5,  0.5, -0.5])
    >>> canonical([0, -1, 0, 0])                          # w = 0: the next component decides
    array([0., 1., 0., 0.])
    """
    q = as_quaternion(q)
    first_nonzero = np.argmax(q != 0, axis=-1)[..., np.newaxis]
    leading = np.take_along_axis(q, first_nonzero, axis=-1)
    return np.where(leading < 0, -q, q) + 0.0   # + 0.0 turns -0.0 into 0.0
