"""Swing-twist decomposition: a rotation split into a turn about an axis and a turn across it.

For a unit q and a unit axis a, q = swing * twist, where twist is a rotation about a and swing
a rotation about an axis perpendicular to a. As a product, twist is applied first: twist turns
the body about its own axis a, then swing tips that axis to where q sends it, the shortest way.
Used to limit how far a joint twists (a forearm, a neck), or to take the roll out of a camera.
"""

import numpy as np

from ._checks import as_quaternion, as_vector, broadcast, unit
from .algebra import _conjugate, _multiply
from .rotations import NOT_A_ROTATION


def swing_twist(q, axis):
    """(swing, twist) with q = multiply(swing, twist), twist about `axis`, swing across it.

    The twist is the projection of q onto the rotations about the axis: its scalar part and the
    part of its vector along the axis, normalised (the closest rotation about the axis). When
    both are 0, q is a 180-degree turn about an axis perpendicular to `axis`: the twist is then
    not determined, and the identity is returned as twist (and q as swing). q and `axis`
    broadcast over leading axes; the axis need not be unit length but must not be zero.

    >>> q = [0.5, 0.5, 0.5, 0.5]                            # 120 degrees about (1, 1, 1)
    >>> swing, twist = swing_twist(q, [0, 0, 1])
    >>> np.round(twist, 4)                                  # about z
    array([0.7071, 0.    , 0.    , 0.7071])
    >>> from quatlib import multiply
    >>> bool(np.allclose(multiply(swing, twist), q)), round(float(swing[3]), 12)
    (True, 0.0)
    """
    q, a = as_quaternion(q, "q"), as_vector(axis, "axis")
    leading = broadcast(("q", q, 1), ("axis", a, 1))
    q = np.broadcast_to(unit(q, "q", NOT_A_ROTATION), leading + (4,))
    a = np.broadcast_to(unit(a, "axis", "a twist needs an axis to turn about"), leading + (3,))
    along = (q[..., 1] * a[..., 0] + q[..., 2] * a[..., 1]) + q[..., 3] * a[..., 2]
    twist = np.concatenate([q[..., :1], along[..., np.newaxis] * a], axis=-1)
    w, x, y, z = (twist[..., i] for i in range(4))
    twist_length = np.sqrt(((w * w + x * x) + y * y) + z * z)
    undetermined = twist_length <= 1e-15
    identity = np.zeros_like(twist)
    identity[..., 0] = 1.0
    twist = np.where(undetermined[..., np.newaxis], identity,
                     twist / np.where(undetermined, 1.0, twist_length)[..., np.newaxis])
    swing = _multiply(q, _conjugate(twist))
    return swing, twist
