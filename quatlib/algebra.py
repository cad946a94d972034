"""Quaternion algebra: the Hamilton product, conjugate, inverse, norm, dot, exp, log and power.

A quaternion is an array ``[w, x, y, z]`` = w + xi + yj + zk (the slides' q0 + i q1 + j q2 + k q3),
scalar first, with Hamilton's rules i^2 = j^2 = k^2 = ijk = -1 (so ij = k).
"""

import numpy as np

from ._blocks import components, fill, in_blocks, one
from ._checks import dot as _dot
from ._checks import (as_quaternion, as_real, broadcast, check_result, safe, scaled,
                      squared_norm, unit, vector_length)

_CONJUGATE_SIGNS = np.array([1.0, -1.0, -1.0, -1.0])
_IDENTITY = np.array([1.0, 0.0, 0.0, 0.0])
#: exp(w) overflows float64 for w above this (ln of the largest float, about 709.78).
LOG_MAX = float(np.log(np.finfo(np.float64).max))
_TINY = np.finfo(np.float64).smallest_subnormal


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
    return _multiply(as_quaternion(p, "p"), as_quaternion(q, "q"))


# Kernels: the functions below with a leading underscore take arguments that a public function
# has already converted and checked (finite float64 arrays of the right shapes), and check
# nothing about them again; `names` are the caller's names for the errors they can still raise
# (shapes that do not broadcast, results that overflow).

def _multiply(p, q, names=("p", "q")):
    leading = broadcast((names[0], p, 1), (names[1], q, 1))
    if p.size == 4 and q.size == 4:
        out = np.array(hamilton(one(p), one(q))).reshape(leading + (4,))
    else:
        with np.errstate(over="ignore", invalid="ignore"):
            out = in_blocks(_product_block, (p, q), (1, 1), (4,), leading)
    return check_result(out, names, "are too large: their product")


def hamilton(p, q):
    """The Hamilton product of p = (s, v1, v2, v3) and q = (s', u1, u2, u3), given as numbers or
    arrays of components, as a tuple of its four components."""
    s, v1, v2, v3 = p
    s_, u1, u2, u3 = q
    return (s * s_ - v1 * u1 - v2 * u2 - v3 * u3,     # s s' - v . v'
            s * u1 + s_ * v1 + v2 * u3 - v3 * u2,     # s v' + s' v + v x v'
            s * u2 + s_ * v2 + v3 * u1 - v1 * u3,
            s * u3 + s_ * v3 + v1 * u2 - v2 * u1)


def _product_block(out, p, q):
    fill(out, hamilton(components(p), components(q)))


def conjugate(q):
    """Conjugate q* = <s, -v>: negate the imaginary (vector) part.

    >>> conjugate([1, 2, 3, 4])
    array([ 1., -2., -3., -4.])
    """
    return _conjugate(as_quaternion(q))


def _conjugate(q):
    return q * _CONJUGATE_SIGNS


def norm(q):
    """Length |q| = sqrt(q0^2 + q1^2 + q2^2 + q3^2), shape (...).

    Accurate for every finite q, including |q| > 1e154 and |q| < 1e-154 where the plain sum of
    squares would overflow or underflow. Raises ValueError if |q| itself exceeds the largest
    float (about 1.8e308).

    >>> float(norm([1, 1, 1, 1]))
    2.0
    >>> float(norm([1e200, 0, 0, 0])), float(norm([0, 0, 0, -1e-200]))
    (1e+200, 1e-200)
    """
    return _norm(as_quaternion(q))


def _norm(q):
    n2 = squared_norm(q)
    if safe(n2):
        return np.sqrt(n2)
    q, k = scaled(q, "q")
    with np.errstate(over="ignore"):
        length = np.ldexp(np.sqrt(squared_norm(q)), k)
    return check_result(length, ("q",), "is too large: its norm", core_ndim=0)


def normalize(q):
    """Unit quaternion q / |q|, for any nonzero q. Raises ValueError for a zero quaternion.

    >>> normalize([0, 0, 3, 4])
    array([0. , 0. , 0.6, 0.8])
    """
    return unit(as_quaternion(q), "q", "a zero quaternion has no direction to normalise")


def inverse(q):
    """Multiplicative inverse q^-1 = q* / |q|^2 (equal to q* for a unit quaternion).

    Raises ValueError for a zero quaternion, which has no inverse, and for |q| below about
    5.6e-309, whose inverse is too large for float64.

    >>> inverse([0, 2, 0, 0])
    array([ 0. , -0.5, -0. , -0. ])
    """
    return _inverse(as_quaternion(q))


def _inverse(q, name="q"):
    n2 = squared_norm(q)
    if safe(n2):
        return q * (_CONJUGATE_SIGNS / n2[..., np.newaxis])
    q, k = scaled(q, name, "a zero quaternion has no inverse")
    with np.errstate(over="ignore"):
        out = np.ldexp(q * (_CONJUGATE_SIGNS / squared_norm(q)[..., np.newaxis]),
                       -k[..., np.newaxis])
    return check_result(out, (name,), "is too small: its inverse")


def dot(p, q):
    """4D dot product p . q = p0 q0 + p1 q1 + p2 q2 + p3 q3 = |p||q| cos(phi), shape (...).

    >>> float(dot([1, 0, 0, 0], [0.5, 0.5, 0.5, 0.5]))
    0.5
    """
    p, q = as_quaternion(p, "p"), as_quaternion(q, "q")
    broadcast(("p", p, 1), ("q", q, 1))
    out = _dot(p, q)
    return check_result(out, ("p", "q"), "are too large: their dot product", core_ndim=0)


def exp(q):
    """Quaternion exponential: exp(<s, v>) = e^s < cos|v|, (v/|v|) sin|v| >.

    For a pure quaternion <0, (theta/2) a> with |a| = 1 this is the unit quaternion of a rotation by
    theta about a. exp(0) is the identity; v -> 0 is exact. Raises ValueError if e^s overflows
    (s > 709.78); for s < -745, e^s underflows to 0 and so does the result.

    >>> exp([0, 0, 0, 0])
    array([1., 0., 0., 0.])
    >>> np.round(exp([0, np.pi / 4, 0, 0]), 4)   # 90 degrees about x
    array([0.7071, 0.7071, 0.    , 0.    ])
    """
    return _exp(as_quaternion(q))


def _exp(q):
    _require_exp_fits(q)
    with np.errstate(invalid="ignore"):               # cos and sin of |v| = infinity
        out = in_blocks(_exp_block, (q,), (1,), (4,), q.shape[:-1])
    return check_result(out, ("q",), "has a vector part too long: |v|")


def _require_exp_fits(q):
    if q.size and q[..., 0].max() > LOG_MAX:
        index = tuple(int(i) for i in np.argwhere(q[..., 0] > LOG_MAX)[0])
        at = f" (first at index {index})" if index else ""
        raise ValueError(f"q has a scalar part w > {LOG_MAX:.2f}{at}: exp(q), of length e^w, "
                         f"overflows float64")


def _exp_block(out, q):
    s, v = q[..., 0], q[..., 1:]
    angle = vector_length(v)
    scale = np.exp(s)
    out[..., 0] = scale * np.cos(angle)
    # (v / |v|) sin|v|; where v = 0 the vector part is 0 * (0 / tiny) = 0, as it should be.
    out[..., 1:] = (scale * np.sin(angle) / np.maximum(angle, _TINY))[..., np.newaxis] * v


def log(q):
    """Quaternion logarithm: log(q) = < ln|q|, (v/|v|) atan2(|v|, s) > for q = <s, v>.

    For a unit quaternion of a rotation by theta about a, log(q) = <0, (theta/2) a>. log(identity)
    is zero. For a negative real q (such as -1) the axis is undefined; the x axis is used.
    Raises ValueError for a zero quaternion (log 0 is -infinity); any other finite q works.

    >>> log([1, 0, 0, 0])
    array([0., 0., 0., 0.])
    >>> np.round(log([0, 0, 0, 1]), 4)           # 180 degrees about z: half angle pi/2
    array([0.    , 0.    , 0.    , 1.5708])
    """
    return _log(as_quaternion(q), "q")


def _log(q, name):
    n2 = squared_norm(q)
    if safe(n2):
        log_norm = 0.5 * np.log(n2)
    else:
        q, k = scaled(q, name, "the logarithm of zero is -infinity")
        log_norm = 0.5 * np.log(squared_norm(q)) + k * np.log(2.0)
    return in_blocks(_log_block, (q, log_norm), (1, 0), (4,), q.shape[:-1])


def _log_block(out, q, log_norm):
    s, v = q[..., 0], q[..., 1:]
    length = vector_length(v)
    half_angle = np.arctan2(length, s)
    # atan2(|v|, s) v / |v|, with the unit axis v / |v| first (where v = 0 it is 0 / 1 = 0):
    # dividing the angle by a subnormal |v| first would overflow.
    axis = v / np.where(length > 0, length, 1.0)[..., np.newaxis]
    out[..., 0] = log_norm
    out[..., 1:] = half_angle[..., np.newaxis] * axis
    negative_real = (length == 0) & (s < 0)
    if np.any(negative_real):
        out[..., 1] = np.where(negative_real, np.pi, out[..., 1])


def power(q, t):
    """Power q^t = exp(t log q): for a unit q, the rotation scaled to t times its angle.

    `t` broadcasts against the leading axes of q, so a vector of t gives a path. q^0 = 1 for
    every q, and 0^t = 0 for t > 0; 0^t for t < 0 raises ValueError, and so does a q^t too
    large for float64.

    >>> np.round(power([0, 1, 0, 0], 0.5), 4)    # half of 180 degrees about x
    array([0.7071, 0.7071, 0.    , 0.    ])
    >>> power([0, 1, 0, 0], [0, 1, 2]).round(12) + 0.0   # q^0 = 1, q^1 = q, q^2 = -1
    array([[ 1.,  0.,  0.,  0.],
           [ 0.,  1.,  0.,  0.],
           [-1.,  0.,  0.,  0.]])
    >>> power([0, 0, 0, 0], [0, 2])
    array([[1., 0., 0., 0.],
           [0., 0., 0., 0.]])
    """
    return _power(as_quaternion(q), as_real(t, "t"))


def _power(q, t):
    leading = broadcast(("q", q, 1), ("t", t, 0))
    zero = ~np.any(q != 0, axis=-1)
    logs = _log(np.where(zero[..., np.newaxis], _IDENTITY, q), "q")
    with np.errstate(over="ignore", invalid="ignore"):
        exponent = t[..., np.newaxis] * logs
    if not np.isfinite(exponent).all() or (exponent.size and exponent[..., 0].max() > LOG_MAX):
        bad = ~np.isfinite(exponent).all(axis=-1) | ~(exponent[..., 0] <= LOG_MAX)
        at = tuple(int(i) for i in np.argwhere(bad)[0])
        raise ValueError("q and t are too large: q^t = exp(t log q) overflows float64"
                         + (f" (first at index {at})" if at else ""))
    with np.errstate(invalid="ignore"):
        out = check_result(in_blocks(_exp_block, (exponent,), (1,), (4,), leading), ("q", "t"),
                           "are too large: q^t = exp(t log q)")
    if np.any(zero):
        zero, t = np.broadcast_arrays(zero, t)
        if np.any(zero & (t < 0)):
            at = tuple(int(i) for i in np.argwhere(zero & (t < 0))[0])
            raise ValueError("q has zero norm" + (f" (first at index {at})" if at else "")
                             + ": zero to a negative power is infinite")
        zero_to = np.where((t > 0)[..., np.newaxis], 0.0, _IDENTITY)
        out = np.where(zero[..., np.newaxis], zero_to, out)
    return out
