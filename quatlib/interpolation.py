"""Interpolating orientations: lerp, nlerp, slerp, squad, and all four over a sequence of keys.

`t` broadcasts against the leading axes of the quaternions, so a 1D array of t values between two
quaternions of shape (4,) gives a path of shape (len(t), 4).
"""

import numpy as np

from ._blocks import in_blocks
from ._checks import (as_flag, as_quaternion, as_real, broadcast, check_result, dot, normalized,
                      squared_norm, unit)
from .algebra import _exp, _inverse, _log, _multiply

ANTIPODAL_TOLERANCE = 1e-12
NONZERO_KEYS = "interpolation needs nonzero quaternions"
#: nlerp, slerp and squad extrapolate for t outside [0, 1], up to |t| <= T_MAX: further out the
#: answer would have lost most of its digits (their error grows like |t| times the rounding).
T_MAX = 1e6


def lerp(a, b, t):
    """Linear interpolation (1 - t) a + t b, as on the slides: a chord through the 4D ball.

    Between unit quaternions its result is shorter than 1 inside the interval, so it is not a
    rotation until normalised (see `nlerp`).

    >>> lerp([1, 0, 0, 0], [0, 1, 0, 0], 0.5)
    array([0.5, 0.5, 0. , 0. ])
    """
    a, b, t = _arguments(a, b, t)
    with np.errstate(over="ignore", invalid="ignore"):
        out = _chord(a, b, t)
    return check_result(out, ("a", "b", "t"), "are too large: the interpolated quaternion")


def _arguments(a, b, t, names=("a", "b")):
    a, b, t = as_quaternion(a, names[0]), as_quaternion(b, names[1]), as_real(t, "t")
    broadcast((names[0], a, 1), (names[1], b, 1), ("t", t, 0))
    return a, b, t


def _bounded(t):
    """t, after checking |t| <= T_MAX (ValueError naming the first t beyond)."""
    if t.size and np.abs(t).max() > T_MAX:
        index = tuple(int(i) for i in np.argwhere(np.abs(t) > T_MAX)[0])
        value = t[index]
        where = f"t[{', '.join(map(str, index))}] = {value}" if index else f"t = {value}"
        raise ValueError(f"t must lie in [-{T_MAX:g}, {T_MAX:g}] (farther out, extrapolation "
                         f"has lost most of its digits); got {where}")
    return t


def _chord(a, b, t):
    t = t[..., np.newaxis]
    return (1.0 - t) * a + t * b


def _same_hemisphere(a, b):
    """b, or -b where a . b < 0: the representative of b's rotation nearest to a."""
    return np.where((dot(a, b) < 0)[..., np.newaxis], -b, b)


def nlerp(a, b, t, shortest=True):
    """Normalised lerp: lerp(a, b, t) / |lerp(a, b, t)|.

    On the unit sphere, but not at constant speed: it moves slower near the ends and faster in
    the middle. With `shortest` (the default) b is replaced by -b when a . b < 0. a and b need
    not be unit length (they are normalised first). With ``shortest=False``, antipodal a and b
    (b = -a) meet at zero halfway (t = 0.5), where there is no direction: ValueError.

    >>> np.round(nlerp([1, 0, 0, 0], [0, 1, 0, 0], 0.5), 4)
    array([0.7071, 0.7071, 0.    , 0.    ])
    """
    shortest = as_flag(shortest, "shortest")
    a, b, t = _arguments(a, b, t)
    t = _bounded(t)
    a, b = unit(a, "a", NONZERO_KEYS), unit(b, "b", NONZERO_KEYS)
    if shortest:
        b = _same_hemisphere(a, b)
    chord = _chord(a, b, t)
    if np.any(squared_norm(chord) == 0):
        raise ValueError("a and b are antipodal (b = -a) and shortest=False: their chord "
                         "passes through zero at t = 0.5, which has no direction to normalise")
    return normalized(chord)


def slerp(a, b, t, shortest=True):
    """Spherical linear interpolation along the great arc from a (t = 0) to b (t = 1)::

        slerp(t, a, b) = sin((1 - t) theta) / sin(theta) a + sin(t theta) / sin(theta) b,
        theta = arccos(a . b), the 4D angle between a and b (half the 3D rotation angle).

    Constant angular speed. With `shortest` (the default) b is replaced by -b when a . b < 0, so
    the 3D rotation takes the short way (theta <= pi/2); with ``shortest=False`` it follows the
    arc to b as given, which may be the long way round.

    theta is computed as 2 atan2(|a - b|, |a + b|) and the weights as ratios of np.sinc, so
    equal or nearly equal a and b give lerp's weights with no division by ~0. Antipodal a and b
    (a = -b) with ``shortest=False`` have no unique arc and raise ValueError. a and b need not
    be unit length. t outside [0, 1] extrapolates along the arc (|t| <= T_MAX = 1e6).

    >>> a, b = [1, 0, 0, 0], [0, 0, 0, 1]                 # identity, 180 degrees about z
    >>> np.round(slerp(a, b, 0.5), 4)                     # 90 degrees about z
    array([0.7071, 0.    , 0.    , 0.7071])
    >>> slerp(a, b, np.linspace(0, 1, 50)).shape
    (50, 4)
    """
    shortest = as_flag(shortest, "shortest")
    a, b, t = _arguments(a, b, t)
    t = _bounded(t)
    a, b = unit(a, "a", NONZERO_KEYS), unit(b, "b", NONZERO_KEYS)
    return _slerp_path(a, b, t, shortest)


def _slerp_path(a, b, t, shortest, names=("a", "b")):
    """The kernel of slerp: unit a and b, finite t, broadcasting together."""
    leading = broadcast((names[0], a, 1), (names[1], b, 1), ("t", t, 0))
    return in_blocks(lambda out, *block: _slerp(out, *block, shortest, names), (a, b, t),
                     (1, 1, 0), (4,), leading)


def _unit(q):
    return q / np.sqrt(squared_norm(q))[..., np.newaxis]


def _slerp(out, a, b, t, shortest, names=("a", "b")):
    """Fill `out` with slerp between unit a and b; `names` are the caller's, for the errors."""
    if shortest:
        b = _same_hemisphere(a, b)
    gap = np.sqrt(squared_norm(a - b))
    span = np.sqrt(squared_norm(a + b))
    if not shortest and np.any(span <= ANTIPODAL_TOLERANCE):
        first, second = names
        raise ValueError(f"{first} and {second} are antipodal ({second} = -{first}): no unique "
                         f"arc joins them (every great half-circle does)" + (
                             "; with shortest=False slerp keeps b as given" if names == ("a", "b")
                             else "; make the keys sign-consistent first (align_signs)"))
    theta = (2.0 * np.arctan2(gap, span))[..., np.newaxis]
    t = t[..., np.newaxis]
    # sin(u theta) / sin(theta) = u sinc(u theta / pi) / sinc(theta / pi): exact as theta -> 0.
    sinc_theta = np.sinc(theta / np.pi)
    weight_a = (1.0 - t) * np.sinc((1.0 - t) * theta / np.pi) / sinc_theta
    weight_b = t * np.sinc(t * theta / np.pi) / sinc_theta
    path = weight_a * a + weight_b * b
    # The long way near theta = pi divides by a small sin(theta), and extrapolation adds large
    # weights of opposite signs: there, and only there, restore unit length. Decided element by
    # element, so that an element's result does not depend on the others in its batch.
    renormalise = (theta > np.pi / 2) | (t < 0) | (t > 1)
    if np.any(renormalise):
        path = np.where(renormalise, _unit(path), path)
    out[...] = path


def squad(q0, q1, a0, a1, t):
    """Spherical cubic interpolation between keys q0 and q1 with control quaternions a0 and a1::

        squad(q0, q1, a0, a1, t) = slerp(slerp(q0, q1, t), slerp(a0, a1, t), 2 t (1 - t))

    Exactly the slides' nested slerp. None of the three slerps changes signs (each is
    ``shortest=False``): a sign flip inside squad makes the curve jump in the middle of a
    segment. Give it keys that are already sign-consistent (`align_signs`) and controls from
    `squad_controls`, or use ``interpolate(keys, s, 'squad')``, which does both. Antipodal keys
    (q1 = -q0) or controls (a1 = -a0) have no unique arc: ValueError.

    >>> q0, q1 = [1, 0, 0, 0], [np.sqrt(0.5), 0, np.sqrt(0.5), 0]
    >>> bool(np.allclose(squad(q0, q1, q0, q1, 0.25), slerp(q0, q1, 0.25)))
    True
    """
    names = ("q0", "q1", "a0", "a1")
    arrays = [as_quaternion(q, name) for q, name in zip((q0, q1, a0, a1), names)]
    t = _bounded(as_real(t, "t"))
    leading = broadcast(*((name, q, 1) for name, q in zip(names, arrays)), ("t", t, 0))
    arrays = [unit(q, name, NONZERO_KEYS) for q, name in zip(arrays, names)]
    return in_blocks(_squad, (*arrays, t), (1, 1, 1, 1, 0), (4,), leading)


def _squad(out, q0, q1, a0, a1, t):
    keys, controls = np.empty(out.shape), np.empty(out.shape)
    _slerp(keys, q0, q1, t, False, ("q0", "q1"))
    _slerp(controls, a0, a1, t, False, ("a0", "a1"))
    _slerp(out, keys, controls, 2.0 * t * (1.0 - t), False,
           ("slerp(q0, q1, t)", "slerp(a0, a1, t)"))


def align_signs(keys):
    """Flip the signs of keys (..., n, 4) so that each has a non-negative dot with the previous.

    The rotations are unchanged (q and -q are one rotation); interpolating between neighbours
    then takes the short way.

    >>> align_signs([[1, 0, 0, 0], [-1, 0, 0, 0], [1, 0, 0, 0]])
    array([[1., 0., 0., 0.],
           [1., 0., 0., 0.],
           [1., 0., 0., 0.]])
    """
    return _align_signs(_keys(keys, 1))


def _keys(keys, fewest):
    keys = as_quaternion(keys, "keys")
    if keys.ndim < 2 or keys.shape[-2] < fewest:
        raise ValueError(f"keys must have shape (..., n, 4) with n >= {fewest}; "
                         f"got shape {keys.shape}")
    return keys


def _align_signs(keys):
    step_signs = np.where(dot(keys[..., 1:, :], keys[..., :-1, :]) < 0,
                          -1.0, 1.0)
    ones = np.ones(keys.shape[:-2] + (1,))
    signs = np.cumprod(np.concatenate([ones, step_signs], axis=-1), axis=-1)
    return keys * signs[..., np.newaxis] + 0.0   # + 0.0 turns -0.0 into 0.0


def squad_controls(keys):
    """Control quaternions a_i for squad from keys q_i of shape (..., n, 4), by the slides::

        a_i = q_i exp( -( log(q_i^-1 q_{i-1}) + log(q_i^-1 q_{i+1}) ) / 4 )

    with a_0 = q_0 and a_{n-1} = q_{n-1} at the ends. The keys are normalised and used with the
    signs given; align them first (`align_signs`) unless you want the long way between some
    neighbours.

    >>> keys = [[1, 0, 0, 0], [np.sqrt(0.5), np.sqrt(0.5), 0, 0], [0, 1, 0, 0]]
    >>> np.round(squad_controls(keys), 4)   # keys on one great circle: controls are the keys
    array([[1.    , 0.    , 0.    , 0.    ],
           [0.7071, 0.7071, 0.    , 0.    ],
           [0.    , 1.    , 0.    , 0.    ]])
    """
    return _squad_controls(unit(_keys(keys, 2), "keys", NONZERO_KEYS))


def _squad_controls(keys):
    middle = keys[..., 1:-1, :]
    to_previous = _log(_multiply(_inverse(middle, "keys"), keys[..., :-2, :]), "keys")
    to_next = _log(_multiply(_inverse(middle, "keys"), keys[..., 2:, :]), "keys")
    controls = _multiply(middle, _exp(-(to_previous + to_next) / 4.0))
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
    if not isinstance(method, str) or method not in METHODS:
        raise ValueError(f"unknown interpolation method {method!r}; choose one of {METHODS}")
    keys = as_quaternion(keys, "keys")
    if keys.ndim != 2 or keys.shape[0] < 2:
        raise ValueError(f"keys must have shape (n, 4) with n >= 2; got shape {keys.shape}")
    keys = _align_signs(unit(keys, "keys", NONZERO_KEYS))
    s = as_real(s, "s")
    last = keys.shape[0] - 1
    outside = ~((s >= 0) & (s <= last))
    if np.any(outside):
        raise ValueError(f"s must lie in [0, {last}] (one unit per key); "
                         f"got {s[outside].flat[0]!r}")
    controls = _squad_controls(keys) if method == "squad" else None

    def segments(out, s):
        i = np.minimum(np.floor(s).astype(np.intp), last - 1)
        t = s - i
        start, end = keys[i], keys[i + 1]
        if method == "lerp":
            out[...] = _chord(start, end, t)
        elif method == "nlerp":
            out[...] = _unit(_chord(start, end, t))
        elif method == "slerp":
            _slerp(out, start, end, t, False, ("keys", "keys"))
        else:
            _squad(out, start, end, controls[i], controls[i + 1], t)

    return in_blocks(segments, (s,), (0,), (4,), s.shape)
