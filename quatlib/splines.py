"""Rotation splines: Bezier curves on S^3 (De Casteljau with slerp), Catmull-Rom and
Kochanek-Bartels (tension, continuity, bias) splines through keys at any increasing times.

A cubic segment from key q_i to key q_{i+1}, lasting D_i = t_{i+1} - t_i, is the Bezier curve of
four control quaternions [q_i, c1, c2, q_{i+1}] evaluated by De Casteljau's algorithm with slerp
(Shoemake 1985). Its world-frame angular velocity leaving q_i is 3 rotvec(c1 q_i^-1) / D_i and
arriving at q_{i+1} is 3 rotvec(q_{i+1} c2^-1) / D_i, so choosing

    c1 = R(w_out,i D_i / 3) q_i,        c2 = R(-w_in,i+1 D_i / 3) q_{i+1}

(R(v) = exp(<0, v/2>) is the rotation with rotation vector v, `from_rotation_vector`) makes the curve leave q_i with the angular
velocity w_out,i and arrive at q_{i+1} with w_in,i+1. The tangents come from the chord rates
r_i = rotvec(q_{i+1} q_i^-1) / D_i of the neighbouring segments, weighted by the durations so
that uneven key times keep the velocity continuous:

    Catmull-Rom:       w_i = (D_i r_{i-1} + D_{i-1} r_i) / (D_{i-1} + D_i)   (both sides)
    Kochanek-Bartels:  w_out,i = (1-T) [(1+B)(1+C) D_i r_{i-1} + (1-B)(1-C) D_{i-1} r_i] / (D_{i-1} + D_i)
                       w_in,i  = (1-T) [(1+B)(1-C) D_i r_{i-1} + (1-B)(1+C) D_{i-1} r_i] / (D_{i-1} + D_i)

With T = C = B = 0 Kochanek-Bartels is Catmull-Rom; C != 0 makes w_in != w_out, a deliberate
corner. End conditions ("natural"): the first segment's c1 is the midpoint of the great arc from
q_0 to its c2, and the last segment's c2 the midpoint from its c1 to q_{n-1} (the spherical form
of a zero second derivative at the ends). With only two keys the curve is slerp.

Keys are normalised and made sign-consistent first (`align_signs`), so every segment takes the
short way. Parameters s outside [t_0, t_{n-1}] are refused (no extrapolation).
"""

import numpy as np

from ._blocks import components, in_blocks
from ._checks import (as_quaternion, as_real, check_result, dot, normalized, squared_norm,
                      unit)
from .algebra import _conjugate, _exp_block, _log, _multiply, hamilton
from .interpolation import ANTIPODAL_TOLERANCE, _align_signs, _bounded, _slerp, _slerp_path
from .rotations import NOT_A_ROTATION
from .rotation_vectors import _from_rotation_vector, _to_rotation_vector


def bezier(controls, t):
    """Bezier curve on the unit quaternions by De Casteljau's algorithm with slerp.

    `controls` (m, 4), m >= 2, are the control quaternions (degree m - 1), used with the signs
    given (every slerp is ``shortest=False``); `t` (any shape) runs from 0 (the first control)
    to 1 (the last). Returns t.shape + (4,). With two controls it is slerp.

    >>> from quatlib import slerp
    >>> a, b = [1, 0, 0, 0], [np.sqrt(0.5), 0, 0, np.sqrt(0.5)]
    >>> bool(np.allclose(bezier([a, b], 0.3), slerp(a, b, 0.3)))
    True
    """
    controls = _unit_keys(controls, "controls")
    t = _bounded(as_real(t, "t"))
    span = np.sqrt(squared_norm(controls[1:] + controls[:-1]))
    if np.any(span <= ANTIPODAL_TOLERANCE):
        k = int(np.argmax(span <= ANTIPODAL_TOLERANCE))
        raise ValueError(f"controls[{k}] and controls[{k + 1}] are antipodal: no unique arc "
                         f"joins them (every great half-circle does); negate one of them")
    level = np.broadcast_to(controls, t.shape + controls.shape)
    weight = t[..., np.newaxis]
    while level.shape[-2] > 1:
        out = np.empty(level[..., 1:, :].shape)
        _slerp(out, level[..., :-1, :], level[..., 1:, :], weight, False,
               names=("a control", "the next control"))
        level = out
    return level[..., 0, :]


def catmull_rom(keys, s, times=None):
    """Catmull-Rom rotation spline through `keys` (n, 4) at `times` (default 0, 1, ..., n-1).

    Passes through every key; the angular velocity is continuous at every interior key, for
    uneven times too (the tangents are weighted by the segment durations, see the module
    docstring). Evaluated at `s` (any shape, in the units of `times`, within [t_0, t_{n-1}]).

    >>> keys = [[1, 0, 0, 0], [np.sqrt(0.5), 0, 0, np.sqrt(0.5)], [0, 0, 0, 1]]
    >>> np.round(catmull_rom(keys, [0.5, 1.5]), 4)        # keys on one axis: constant rate
    array([[0.9239, 0.    , 0.    , 0.3827],
           [0.3827, 0.    , 0.    , 0.9239]])
    """
    keys, times, s = _spline_arguments(keys, s, times)
    zeros = np.zeros(len(times))
    return _evaluate(segment_controls(keys, times, zeros, zeros, zeros), times, s)


def kochanek_bartels(keys, s, tension=0.0, continuity=0.0, bias=0.0, times=None):
    """Kochanek-Bartels (TCB) rotation spline through `keys` (n, 4) at `times`.

    `tension`, `continuity` and `bias` are numbers or arrays of shape (n,), one per key (the end
    keys' values are not used). Tension > 0 shortens the tangents (tighter turns, slower at the
    keys), bias > 0 leans them towards the previous key, continuity != 0 gives different
    incoming and outgoing angular velocities: a corner. With all three 0 it is `catmull_rom`.

    >>> keys = [[1, 0, 0, 0], [0.9, 0.3, 0.3, 0.1], [0.7, 0.1, 0.7, 0.1]]
    >>> bool(np.allclose(kochanek_bartels(keys, 0.7), catmull_rom(keys, 0.7)))
    True
    """
    keys, times, s = _spline_arguments(keys, s, times)
    tcb = [_per_key(value, name, len(times)) for value, name in
           ((tension, "tension"), (continuity, "continuity"), (bias, "bias"))]
    controls = segment_controls(keys, times, *tcb)
    return _evaluate(controls, times, s)


def _spline_arguments(keys, s, times):
    """keys (unit, sign-consistent), times and s of a spline, each checked once."""
    keys = _align_signs(_unit_keys(keys, "keys"))
    times = _key_times(times, keys.shape[0])
    s = as_real(s, "s")
    outside = ~((s >= times[0]) & (s <= times[-1]))
    if np.any(outside):
        raise ValueError(f"s must lie in [{times[0]:g}, {times[-1]:g}] (the key times); "
                         f"got {s[outside].flat[0]!r}")
    return keys, times, s


def segment_controls(keys, times, tension=0.0, continuity=0.0, bias=0.0):
    """The four Bezier controls of every segment, shape (n - 1, 4, 4): [q_i, c1, c2, q_{i+1}].

    `keys` must be unit and sign-consistent, `times` strictly increasing (as prepared by
    `kochanek_bartels`); `tension`, `continuity`, `bias` are arrays of shape (n,).
    """
    n = keys.shape[0]
    durations = np.diff(times)
    controls = np.empty((n - 1, 4, 4))
    controls[:, 0], controls[:, 3] = keys[:-1], keys[1:]
    if n == 2:
        controls[0, 1:3] = _slerp_path(keys[0], keys[1], np.array([1 / 3, 2 / 3]), False,
                                       ("keys", "keys"))
        return controls
    chords = normalized(_multiply(keys[1:], _conjugate(keys[:-1])))
    rates = _to_rotation_vector(chords, "keys") / durations[:, None]
    before, after = durations[:-1, None], durations[1:, None]       # D_{i-1}, D_i at keys 1..n-2
    r_in, r_out = rates[:-1], rates[1:]
    t, c, b = (np.asarray(x)[1:-1, None] for x in (tension, continuity, bias))
    total = before + after
    with np.errstate(over="ignore", invalid="ignore"):
        leaving = (1 - t) * ((1 + b) * (1 + c) * after * r_in + (1 - b) * (1 - c) * before * r_out) / total
        arriving = (1 - t) * ((1 + b) * (1 - c) * after * r_in + (1 - b) * (1 + c) * before * r_out) / total
    too_large = ("tension", "continuity", "bias")
    check_result(np.stack([leaving, arriving]), too_large, "are too large: a tangent")
    # segment i leaves interior key i (i = 1..n-2) and arrives at interior key i + 1 (0..n-3)
    controls[1:, 1] = _multiply(_from_rotation_vector(leaving * after / 3), keys[1:-1])
    controls[:-1, 2] = _multiply(_from_rotation_vector(-arriving * before / 3), keys[1:-1])
    # natural ends (the inner controls are products of unit quaternions: normalised first)
    half = np.array(0.5)
    controls[0, 1] = _slerp_path(keys[0], normalized(controls[0, 2]), half, False,
                                 ("keys", "a control"))
    controls[-1, 2] = _slerp_path(normalized(controls[-1, 1]), keys[-1], half, False,
                                  ("a control", "keys"))
    return controls


def _evaluate(controls, times, s):
    """De Casteljau on each point's segment. The first level's slerps are c_k (c_k^-1 c_k+1)^u
    with the logarithms computed once per segment; the two later levels use `_arc`."""
    first = _log(_multiply(_conjugate(controls[:, :-1]), controls[:, 1:]), "keys")   # (n-1, 3, 4)
    last = len(times) - 2

    def segments(out, s):
        i = np.clip(np.searchsorted(times, s, side="right") - 1, 0, last)
        u = (s - times[i]) / (times[i + 1] - times[i])
        c, steps = controls[i], first[i]
        level = [_product(c[..., k, :], _exp(u[..., np.newaxis] * steps[..., k, :]))
                 for k in range(3)]
        level = [_arc(level[k], level[k + 1], u) for k in range(2)]
        out[...] = _arc(level[0], level[1], u)

    return in_blocks(segments, (s,), (0,), (4,), s.shape)


def _product(p, q):
    return np.stack(hamilton(components(p), components(q)), axis=-1)


def _exp(q):
    out = np.empty(q.shape)
    _exp_block(out, q)
    return out


def _arc(a, b, u):
    """slerp(a, b, u) for unit a, b less than 180 degrees apart in 4D, without checks.

    With d = a . b and the part of b perpendicular to a, p = b - d a (|p| = sin theta),
    the great arc is a cos(u theta) + p sin(u theta) / |p|, theta = atan2(|p|, d).
    """
    d = dot(a, b)
    perpendicular = b - d[..., np.newaxis] * a
    sine = np.sqrt(squared_norm(perpendicular))
    angle = u * np.arctan2(sine, d)
    ratio = np.sin(angle) / np.where(sine > 0, sine, 1.0)
    return a * np.cos(angle)[..., np.newaxis] + perpendicular * ratio[..., np.newaxis]


def _unit_keys(keys, name):
    keys = as_quaternion(keys, name)
    if keys.ndim != 2 or keys.shape[0] < 2:
        raise ValueError(f"{name} must have shape (n, 4) with n >= 2; got shape {keys.shape}")
    return unit(keys, name, NOT_A_ROTATION)


def _key_times(times, n):
    if times is None:
        return np.arange(n, dtype=np.float64)
    times = as_real(times, "times")
    if times.shape != (n,):
        raise ValueError(f"times must have shape ({n},), one per key; got shape {times.shape}")
    steps = np.diff(times)
    if np.any(steps <= 0):
        k = int(np.argmax(steps <= 0))
        raise ValueError(f"times must increase strictly; times[{k}] = {times[k]:g} and "
                         f"times[{k + 1}] = {times[k + 1]:g}")
    return times


def _per_key(value, name, n):
    value = as_real(value, name)
    if value.ndim == 0:
        return np.full(n, float(value))
    if value.shape != (n,):
        raise ValueError(f"{name} must be a number or have shape ({n},), one per key; "
                         f"got shape {value.shape}")
    return value

