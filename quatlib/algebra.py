"""Quaternion algebra: the Hamilton product, conjugate, inverse, norm, dot, exp, log and power.

A quaternion is an array ``[w, x, y, z]`` = w + xi + yj + zk (the slides' q0 + i q1 + j q2 + k q3),
scalar first, with Hamilton's rules i^2 = j^2 = k^2 = ijk = -1 (so ij = k).
"""

import numpy as np

from ._blocks import in_blocks
from ._checks import as_parameter, as_quaternion, require_nonzero, squared_norm, vector_length

_CONJUGATE_SIGNS = np.array([1.0, -1.0, -1.0, -1.0])


def multiply(p, q):
    """Hamilton product p q.

    In scalar/vector form, with p = <s, v> and q = <s', v'>::

        p q = < s s' - v . v',  s v' + s' v + v x v' >

    As rotations, ``multiply(p, q)`` applies q first, then p (like matrices acting on column
    vectors: (P Q) x = P (Q x)). Broadcasts over leading axes.

    >>> i, j = [0, 1, 0, 0], [0, 0, 1, 0]
    >>> multiply(i, j)          # ij = k
    array([0., 0., 0., 1.])
    >>> multiply(j, i)          # ji = -k: the product does not commute
    array([ 0.,  0.,  0., -1.])
    """
    return in_blocks(_hamilton_product, (as_quaternion(p, "p"), as_quaternion(q, "q")),
                     (1, 1), (4,))


def _hamilton_product(p, q):
    s, v1, v2, v3 = p[..., 0], p[..., 1], p[..., 2], p[..., 3]
    s_, u1, u2, u3 = q[..., 0], q[..., 1], q[..., 2], q[..., 3]
    out = np.empty(np.broadcast_shapes(p.shape, q.shape))
    out[..., 0] = s * s_ - v1 * u1 - v2 * u2 - v3 * u3   # s s' - v . v'
    out[..., 1] = s * u1 + s_ * v1 + v2 * u3 - v3 * u2   # s v' + s' v + v x v'
    out[..., 2] = s * u2 + s_ * v2 + v3 * u1 - v1 * u3
    out[..., 3] = s * u3 + s_ * v3 + v1 * u2 - v2 * u1
    return out


def conjugate(q):
    """Conjugate q* = <s, -v>: negate the imaginary (vector) part.

    >>> conjugate([1, 2, 3, 4])
    array([ 1., -2., -3., -4.])
    """
    return as_quaternion(q) * _CONJUGATE_SIGNS


def norm(q):
    """Length |q| = sqrt(q0^2 + q1^2 + q2^2 + q3^2), shape (...).

    >>> float(norm([1, 1, 1, 1]))
    2.0
    """
    return np.sqrt(squared_norm(as_quaternion(q)))


def normalize(q):
    """Unit quaternion q / |q|. Raises ValueError for a zero quaternion.

    >>> normalize([0, 0, 3, 4])
    array([0. , 0. , 0.6, 0.8])
    """
    q = as_quaternion(q)
    length = np.sqrt(squared_norm(q))
    require_nonzero(length, "q", "a zero quaternion has no direction to normalise")
    return q / length[..., np.newaxis]


def inverse(q):
    """Multiplicative inverse q^-1 = q* / |q|^2 (equal to q* for a unit quaternion).

    Raises ValueError for a zero quaternion, which has no inverse.

    >>> inverse([0, 2, 0, 0])
    array([ 0. , -0.5, -0. , -0. ])
    """
    q = as_quaternion(q)
    n2 = squared_norm(q)
    require_nonzero(n2, "q", "a zero quaternion has no inverse")
    return q * (_CONJUGATE_SIGNS / n2[..., np.newaxis])


def dot(p, q):
    """4D dot product p . q = p0 q0 + p1 q1 + p2 q2 + p3 q3 = |p||q| cos(phi), shape (...).

    >>> float(dot([1, 0, 0, 0], [0.5, 0.5, 0.5, 0.5]))
    0.5
    """
    p = as_quaternion(p, "p")
    q = as_quaternion(q, "q")
    return np.einsum("...i,...i->...", *np.broadcast_arrays(p, q))


def exp(q):
    """Quaternion exponential: exp(<s, v>) = e^s < cos|v|, (v/|v|) sin|v| >.

    For a pure quaternion <0, (theta/2) a> with |a| = 1 this is the unit quaternion of a rotation by
    theta about a. exp(0) is the identity; there is no division by |v|, so small v are exact.

    >>> exp([0, 0, 0, 0])
    array([1., 0., 0., 0.])
    >>> np.round(exp([0, np.pi / 4, 0, 0]), 4)   # 90 degrees about x
    array([0.7071, 0.7071, 0.    , 0.    ])
    """
    return in_blocks(_exp, (as_quaternion(q),), (1,), (4,))


def _exp(q):
    s, v = q[..., 0], q[..., 1:]
    angle = np.sqrt(squared_norm(v))
    scale = np.exp(s)
    out = np.empty(q.shape)
    out[..., 0] = scale * np.cos(angle)
    # sin|v| / |v| written as np.sinc so that v -> 0 is exact: sinc(x) = sin(pi x) / (pi x).
    out[..., 1:] = (scale * np.sinc(angle / np.pi))[..., np.newaxis] * v
    return out


def log(q):
    """Quaternion logarithm: log(q) = < ln|q|, (v/|v|) atan2(|v|, s) > for q = <s, v>.

    For a unit quaternion of a rotation by theta about a, log(q) = <0, (theta/2) a>. log(identity)
    is zero. For a negative real q (such as -1) the axis is undefined; the x axis is used.
    Raises ValueError for a zero quaternion (log 0 is -infinity).

    >>> log([1, 0, 0, 0])
    array([0., 0., 0., 0.])
    >>> np.round(log([0, 0, 0, 1]), 4)           # 180 degrees about z: half angle pi/2
    array([0.    , 0.    , 0.    , 1.5708])
    """
    q = as_quaternion(q)
    require_nonzero(squared_norm(q), "q", "the logarithm of zero is -infinity")
    return in_blocks(_log, (q,), (1,), (4,))


def _log(q):
    s, v = q[..., 0], q[..., 1:]
    n2 = squared_norm(q)
    length = vector_length(v)
    half_angle = np.arctan2(length, s)
    # atan2(|v|, s) / |v|, with its limit 1/s as v -> 0 (s > 0).
    has_axis = length > 0
    ratio = np.where(has_axis, half_angle / np.where(has_axis, length, 1.0),
                     1.0 / np.where(s > 0, s, 1.0))
    out = np.empty(q.shape)
    out[..., 0] = 0.5 * np.log(n2)
    out[..., 1:] = ratio[..., np.newaxis] * v
    negative_real = (length == 0) & (s < 0)
    if np.any(negative_real):
        out[..., 1] = np.where(negative_real, np.pi, out[..., 1])
    return out


def power(q, t):
    """Power q^t = exp(t log q): for a unit q, the rotation scaled to t times its angle.

    `t` broadcasts against the leading axes of q, so a vector of t gives a path.

    >>> np.round(power([0, 1, 0, 0], 0.5), 4)    # half of 180 degrees about x
    array([0.7071, 0.7071, 0.    , 0.    ])
    >>> power([0, 1, 0, 0], [0, 1, 2]).round(12) + 0.0   # q^0 = 1, q^1 = q, q^2 = -1
    array([[ 1.,  0.,  0.,  0.],
           [ 0.,  1.,  0.,  0.],
           [-1.,  0.,  0.,  0.]])
    """
    return exp(as_parameter(t) * log(q))
