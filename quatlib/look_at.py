"""The orientation that points a body (a camera, a head, a turret) at a target, keeping it upright.

Given the direction to look along and an "up" direction, the body is turned so that its own
forward axis points along `forward` and its own up axis lies in the plane of `forward` and
`up`, on `up`'s side: the horizon stays level. The body's axes default to the airplane's of the
lessons (forward +x, up +z); an OpenGL camera looks along its -z with +y up.
"""

import numpy as np

from ._checks import as_vector, broadcast, unit, vector_length
from .matrices import _from_matrix


def look_at(forward, up=(0.0, 0.0, 1.0), *, body_forward=(1.0, 0.0, 0.0), body_up=(0.0, 0.0, 1.0)):
    """Unit quaternion that turns `body_forward` onto `forward` with `body_up` towards `up`.

    The world frame [f, u, f x u] is built from f = forward / |forward| and u = the part of `up`
    perpendicular to f, normalised; the body frame [b, c, b x c] likewise from `body_forward` and
    `body_up`; the rotation takes the second frame onto the first. All four vectors broadcast
    over leading axes (..., 3). ValueError if forward or up is zero, or if they are parallel (no
    up direction is then defined: looking straight up or down), and likewise for the body axes.

    >>> q = look_at([0, 1, 0])                      # look along +y, keep +z up: yaw 90 degrees
    >>> np.round(q, 4)
    array([0.7071, 0.    , 0.    , 0.7071])
    >>> camera = look_at([0, 1, 0], body_forward=(0, 0, -1), body_up=(0, 1, 0))   # OpenGL
    >>> from quatlib import rotate
    >>> np.round(rotate(camera, [[0, 0, -1], [0, 1, 0]]), 12) + 0.0
    array([[0., 1., 0.],
           [0., 0., 1.]])
    """
    named = [(name, as_vector(v, name)) for name, v in (("forward", forward), ("up", up),
             ("body_forward", body_forward), ("body_up", body_up))]
    leading = broadcast(*((name, v, 1) for name, v in named))
    (_, forward), (_, up), (_, body_forward), (_, body_up) = named
    world = _frame(forward, up, "forward", "up", leading)
    body = _frame(body_forward, body_up, "body_forward", "body_up", leading)
    # rotation = world body^T, which takes body's columns onto world's; written out entry by
    # entry (matmul's summation order depends on the batch's layout).
    rotation = np.empty(leading + (3, 3))
    for i in range(3):
        for j in range(3):
            rotation[..., i, j] = ((world[..., i, 0] * body[..., j, 0]
                                    + world[..., i, 1] * body[..., j, 1])
                                   + world[..., i, 2] * body[..., j, 2])
    return _from_matrix(rotation)


def _frame(forward, up, forward_name, up_name, leading):
    """Columns [f, u, f x u] (leading + (3, 3)): f along forward, u the unit part of up across f."""
    f = np.broadcast_to(unit(forward, forward_name, "there is no direction to look along"),
                        leading + (3,))
    u = np.broadcast_to(unit(up, up_name, "it must give the up direction"), leading + (3,))
    along = (u[..., 0] * f[..., 0] + u[..., 1] * f[..., 1]) + u[..., 2] * f[..., 2]
    across = u - along[..., np.newaxis] * f
    across_length = vector_length(across)
    if np.any(across_length <= 1e-12):
        raise ValueError(f"{forward_name} and {up_name} are parallel (looking straight along "
                         f"the up direction): the roll about {forward_name} is undefined; "
                         f"give another {up_name}")
    u = across / across_length[..., np.newaxis]
    return np.stack([f, u, np.cross(f, u)], axis=-1)
