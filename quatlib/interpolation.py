"""Interpolating orientations: lerp, nlerp, slerp, squad, and all four over a sequence of keys.

`t` broadcasts against the leading axes of the quaternions, so a 1D array of t values between two
quaternions of shape (4,) gives a path of shape (len(t), 4).
"""

import numpy as np

from ._blocks import in_blocks
from ._checks import as_parameter, as_quaternion, require_nonzero, squared_norm
from .algebra import multiply, inverse, exp, log, normalize, dot

ANTIPODAL_TOLERANCE = 1e-12


def lerp(a, b, t):
    """Linear interpolation (1 - t) a + t b, as on the slides: a chord through the 4D ball.

    Between unit quaternions its result is shorter than 1 inside the interval, so it is not a
    rotation until normalised (see `nlerp`).

    >>> lerp([1, 0, 0, 0], [0, 1, 0, 0], 0.5)
    array([0.5, 0.5, 0. , 0. ])
    """
    a = as_quaternion(a, "a")
    b = as_quaternion(b, "b")
    t = as_parameter(t)
    return (1.0 - t) * a + t * b


def _same_hemisphere(a, b):
    """b, or -b where a . b < 0: the representative of b's rotation nearest to a."""
    return np.where((dot(a, b) < 0)[..., np.newaxis], -b, b)


def nlerp(a, b, t, shortest=True):
    """Normalised lerp: lerp(a, b, t) / |lerp(a, b, t)|.

    On the unit sphere, but not at constant speed: it moves slower near the ends and faster in
    the middle. With `shortest` (the default) b is replaced by -b when a . b < 0.

    >>> np.round(nlerp([1, 0, 0, 0], [0, 1, 0, 0], 0.5), 4)
    array([0.7071, 0.7071, 0.    , 0.    ])
    """
    a = normalize(as_quaternion(a, "a"))
    b = normalize(as_quaternion(b, "b"))
    if shortest:
        b = _same_hemisphere(a, b)
    return normalize(lerp(a, b, t))


def slerp(a, b, t, shortest=True):
    """Spherical linear interpolation along the great arc from a (t = 0) to b (t = 1)::

        slerp(t, a, b) = sin((1 - t) theta) / sin(theta) a + sin(t theta) / sin(theta) b,
        theta = arccos(a . b), the 4D angle between a and b (half the 3D rotation angle).

    Constant angular speed. With `shortest` (the default) b is replaced by -b when a . b < 0, so
    the 3D rotation takes the short way (theta <= pi/2); with ``shortest=False`` it follows the
    arc to b as given, which may be the long way round.

    theta is computed as 2 atan2(|a - b|, |a + b|) and the weights as ratios of np.sinc, so
    equal or nearly equal a and b give lerp's weights with no division by ~0. Antipodal a and b
    (a = -b) with ``shortest=False`` have no unique arc and raise ValueError.

    >>> a, b = [1, 0, 0, 0], [0, 0, 0, 1]                 # identity, 180 degrees about z
    >>> np.round(slerp(a, b, 0.5), 4)                     # 90 degrees about z
    array([0.7071, 0.    , 0.    , 0.7071])
    >>> slerp(a, b, np.linspace(0, 1, 50)).shape
    (50, 4)
    """
    a = _nonzero(a, "a")
    b = _nonzero(b, "b")
    t = np.asarray(t, dtype=np.float64)
    return in_blocks(lambda *block: _slerp(*block, shortest), (a, b, t), (1, 1, 0), (4,))


def _nonzero(q, name):
    q = as_quaternion(q, name)
    require_nonzero(squared_norm(q), name, "interpolation needs nonzero quaternions")
    return q


def _unit(q):
    return q / np.sqrt(squared_norm(q))[..., np.newaxis]


def _slerp(a, b, t, shortest):
    a, b = _unit(a), _unit(b)
    if shortest:
        b = _same_hemisphere(a, b)
    gap = np.sqrt(squared_norm(a - b))
    span = np.sqrt(squared_norm(a + b))
    if not shortest and np.any(span <= ANTIPODAL_TOLERANCE):
        raise ValueError("slerp with shortest=False between antipodal quaternions (a = -b) is "
                         "undefined: every great half-circle joins them")
    theta = (2.0 * np.arctan2(gap, span))[..., np.newaxis]
    t = t[..., np.newaxis]
    # sin(u theta) / sin(theta) = u sinc(u theta / pi) / sinc(theta / pi): exact as theta -> 0.
    sinc_theta = np.sinc(theta / np.pi)
    weight_a = (1.0 - t) * np.sinc((1.0 - t) * theta / np.pi) / sinc_theta
    weight_b = t * np.sinc(t * theta / np.pi) / sinc_theta
    path = weight_a * a + weight_b * b
    if np.any(theta > np.pi / 2):
        # The long way near theta = pi divides by a small sin(theta); restore unit length.
        path = _unit(path)
    return path


def squad(q0, q1, a0, a1, t):
    """Spherical cubic interpolation between keys q0 and q1 with control quaternions a0 and a1::

        squad(q0, q1, a0, a1, t) = slerp(slerp(q0, q1, t), slerp(a0, a1, t), 2 t (1 - t))

    Exactly the slides' nested slerp. None of the three slerps changes signs (each is
    ``shortest=False``): a sign flip inside squad makes the curve jump in the middle of a
    segment. Give it keys that are already sign-consistent (`align_signs`) and controls from
    `squad_controls`, or use ``interpolate(keys, s, 'squad')``, which does both.

    >>> q0, q1 = [1, 0, 0, 0], [np.sqrt(0.5), 0, np.sqrt(0.5), 0]
    >>> bool(np.allclose(squad(q0, q1, q0, q1, 0.25), slerp(q0, q1, 0.25)))
    True
    """
    arrays = [_nonzero(q, name) for q, name in ((q0, "q0"), (q1, "q1"), (a0, "a0"), (a1, "a1"))]
    t = np.asarray(t, dtype=np.float64)
    return in_blocks(_squad, (*arrays, t), (1, 1, 1, 1, 0), (4,))


def _squad(q0, q1, a0, a1, t):
    keys = _slerp(q0, q1, t, shortest=False)
    controls = _slerp(a0, a1, t, shortest=False)
    return _slerp(keys, controls, 2.0 * t * (1.0 - t), shortest=False)


def align_signs(keys):
    """Flip the signs of keys (..., n, 4) so that each has a non-negative dot with the previous.

    The rotations are unchanged (q and -q are one rotation); interpolating between neighbours
    then takes the short way.

    >>> align_signs([[1, 0, 0, 0], [-1, 0, 0, 0], [1, 0, 0, 0]])
    array([[1., 0., 0., 0.],
           [1., 0., 0., 0.],
           [1., 0., 0., 0.]])
    """
    keys = as_quaternion(keys, "keys")
    if keys.ndim < 2:
        raise ValueError(f"keys must have shape (..., n, 4); got shape {keys.shape}")
    step_signs = np.where(dot(keys[..., 1:, :], keys[..., :-1, :]) < 0, -1.0, 1.0)
    ones = np.ones(keys.shape[:-2] + (1,))
    signs = np.cumprod(np.concatenate([ones, step_signs], axis=-1), axis=-1)
    return keys * signs[..., np.newaxis] + 0.0   # + 0.0 turns -0.0 into 0.0


def squad_controls(keys):
    """Control quaternions a_i for squad from keys q_i of shape (..., n, 4), by the slides::

        a_i = q_i exp( -( log(q_i^-1 q_{i-1}) + log(q_i^-1 q_{i+1}) ) / 4 )

    with a_0 = q_0 and a_{n-1} = q_{n-1} at the ends. The keys are used with the signs given;
    align them first (`align_signs`) unless you want the long way between some neighbours.

    >>> keys = [[1, 0, 0, 0], [np.sqrt(0.5), np.sqrt(0.5), 0, 0], [0, 1, 0, 0]]
    >>> np.round(squad_controls(keys), 4)   # keys on one great circle: controls are the keys
    array([[1.    , 0.    , 0.    , 0.    ],
           [0.7071, 0.7071, 0.    , 0.    ],
           [0.    , 1.    , 0.    , 0.    ]])
    """
    keys = normalize(as_quaternion(keys, "keys"))
    if keys.ndim < 2 or keys.shape[-2] < 2:
        raise ValueError(f"squad needs keys of shape (..., n, 4) with n >= 2; got {keys.shape}")
    middle = keys[..., 1:-1, :]
    to_previous = log(multiply(inverse(middle), keys[..., :-2, :]))
    to_next = log(multiply(inverse(middle), keys[..., 2:, :]))
    controls = multiply(middle, exp(-(to_previous + to_next) / 4.0))
    return np.concatenate([keys[..., :1, :], controls, keys[..., -1:, :]], axis=-2)


METHODS = ("lerp", "nlerp", "slerp", "squad")


def interpolate(keys, s, method="slerp"):
    """Interpolate a sequence of keys (n, 4) at global parameters s in [0, n - 1].

    Key i sits at s = i; between keys i and i + 1 the local parameter is t = s - i. `method` is
    one of 'lerp', 'nlerp', 'slerp', 'squad'. The keys are first normalised and made
    sign-consistent (`align_signs`), so each segment takes the short way. Returns (..., 4)
    for s of shape (...).

    >>> keys = [[1, 0, 0, 0], [0, 0, 0, 1], [-1, 0, 0, 0]]      # 0, 180, 360 degrees about z
    >>> np.round(interpolate(keys, [0.5, 1.5], 'slerp'), 4)     # 90 and 270 degrees about z
    array([[ 0.7071,  0.    ,  0.    ,  0.7071],
           [-0.7071,  0.    ,  0.    ,  0.7071]])
    """
    if method not in METHODS:
        raise ValueError(f"unknown interpolation method {method!r}; choose one of {METHODS}")
    keys = as_quaternion(keys, "keys")
    if keys.ndim != 2 or keys.shape[0] < 2:
        raise ValueError(f"keys must have shape (n, 4) with n >= 2; got shape {keys.shape}")
    keys = align_signs(normalize(keys))
    s = np.asarray(s, dtype=np.float64)
    last = keys.shape[0] - 1
    outside = ~((s >= 0) & (s <= last))
    if np.any(outside):
        raise ValueError(f"s must lie in [0, {last}] (one unit per key); "
                         f"got {np.asarray(s)[outside].flat[0]!r}")
    controls = squad_controls(keys) if method == "squad" else None

    def segments(s):
        i = np.minimum(np.floor(s).astype(np.intp), last - 1)
        t = s - i
        start, end = keys[i], keys[i + 1]
        if method == "lerp":
            return lerp(start, end, t)
        if method == "nlerp":
            return _unit(lerp(start, end, t))
        if method == "slerp":
            return _slerp(start, end, t, shortest=False)
        return _squad(start, end, controls[i], controls[i + 1], t)

    return in_blocks(segments, (s,), (0,), (4,))
