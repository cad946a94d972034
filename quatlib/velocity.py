"""Angular velocity of a sampled orientation trajectory."""

import numpy as np

from ._checks import as_quaternion, as_real, as_vector, check_result, normalized, unit
from .algebra import _conjugate, _multiply
from .rotation_vectors import _from_rotation_vector, _to_rotation_vector
from .rotations import NOT_A_ROTATION


def angular_velocity(qs, times):
    """World-frame angular velocity (..., n, 3), in radians per unit of `times`.

    For samples q_i of a path at times t_i, the rotation from sample i - 1 to sample i + 1, seen in
    the world frame, is r = q_{i+1} q_{i-1}^-1. Its rotation vector (axis times angle,
    2 log r) divided by t_{i+1} - t_{i-1} is the velocity at sample i; the first and last samples
    use their one neighbour. This is exact for a rotation at constant rate about a fixed axis
    (such as a slerp) and second-order accurate for smooth paths on an even grid. The shortest
    rotation between samples is used, so the sign of each sample does not matter.

    `qs` has shape (..., n, 4) with n >= 2; `times` (n,) must increase strictly.

    >>> import quatlib
    >>> times = np.linspace(0, 1, 11)
    >>> path = quatlib.from_axis_angle([0, 0, 1], 2.0 * times)   # 2 rad/s about z
    >>> np.round(angular_velocity(path, times)[5], 12) + 0.0
    array([0., 0., 2.])
    """
    qs, times = as_quaternion(qs, "qs"), as_real(times, "times")
    if qs.ndim < 2 or times.ndim != 1 or times.shape[0] != qs.shape[-2] or times.shape[0] < 2:
        raise ValueError(f"times must have shape (n,) with n >= 2 matching qs of shape "
                         f"(..., n, 4); got times {times.shape} and qs {qs.shape}")
    qs = unit(qs, "qs", NOT_A_ROTATION)
    with np.errstate(over="ignore"):
        steps = np.diff(times)
    if np.any(steps <= 0):
        raise ValueError(f"times must increase strictly; smallest step is {steps.min():.3g}")
    # Neighbours of each sample: i - 1 and i + 1, clamped at the ends.
    n = times.shape[0]
    before = np.maximum(np.arange(n) - 1, 0)
    after = np.minimum(np.arange(n) + 1, n - 1)
    with np.errstate(over="ignore"):
        spans = times[after] - times[before]
    if not np.isfinite(spans).all():
        raise ValueError("times are too far apart: their differences overflow float64")
    relative = normalized(_multiply(qs[..., after, :], _conjugate(qs[..., before, :])))
    with np.errstate(over="ignore"):
        rates = _to_rotation_vector(relative, "qs") / spans[:, np.newaxis]
    return check_result(rates, ("qs", "times"), "change too fast: the angular velocity")


FRAMES = ("world", "body")


def integrate_angular_velocity(q0, omega, dt, frame="world"):
    """Orientations (..., n + 1, 4) reached from q0 by turning at the rates `omega` (..., n, 3).

    Step k turns at the constant angular velocity omega[k] (radians per unit time) for the time
    dt[k] (a scalar or shape (n,)), which is the rotation exp(<0, omega[k] dt[k] / 2>)::

        frame="world":  q[k+1] = exp(omega[k] dt[k] / 2) q[k]     (omega in world axes)
        frame="body":   q[k+1] = q[k] exp(omega[k] dt[k] / 2)     (omega in the body's own
                                                                   axes, as a gyroscope reads it)

    This is exact when omega is constant over each step; for a smoothly varying omega, pass the
    rate at the middle of each step for second-order accuracy. The first row is q0 normalised.
    The n products are formed as a parallel prefix (log2 n rounds of vectorised products), so
    long recordings take milliseconds.

    >>> path = integrate_angular_velocity([1, 0, 0, 0], [[0, 0, np.pi / 2]] * 4, 0.25)
    >>> np.round(path[-1], 4)                                   # 90 degrees about z in 1 s
    array([0.7071, 0.    , 0.    , 0.7071])
    """
    if frame not in FRAMES:
        raise ValueError(f"frame must be one of {FRAMES}; got {frame!r}")
    q0 = unit(as_quaternion(q0, "q0"), "q0", NOT_A_ROTATION)
    omega = as_vector(omega, "omega")
    if omega.ndim < 2:
        raise ValueError(f"omega must have shape (..., n, 3), one angular velocity per step; "
                         f"got shape {omega.shape}")
    n = omega.shape[-2]
    dt = as_real(dt, "dt")
    if dt.ndim > 1 or (dt.ndim == 1 and dt.shape[0] != n):
        raise ValueError(f"dt must be a number or have shape ({n},) like omega's steps; "
                         f"got shape {dt.shape}")
    if np.any(dt < 0):
        raise ValueError(f"dt must not be negative; smallest is {dt.min():.3g}")
    with np.errstate(over="ignore"):
        turns = omega * np.reshape(dt, (-1, 1) if dt.ndim else ())
    steps = _from_rotation_vector(check_result(turns, ("omega", "dt"), "are too large: omega dt"))
    # prefix[k] = the turn from the start to after step k, built by doubling (Hillis-Steele).
    prefix = steps
    shift = 1
    while shift < n:
        earlier, later = prefix[..., :-shift, :], prefix[..., shift:, :]
        combined = _multiply(later, earlier) if frame == "world" else _multiply(earlier, later)
        prefix = np.concatenate([prefix[..., :shift, :], combined], axis=-2)
        shift *= 2
    leading = np.broadcast_shapes(q0.shape[:-1], prefix.shape[:-2])
    prefix = np.broadcast_to(prefix, leading + prefix.shape[-2:])
    q0 = np.broadcast_to(q0[..., np.newaxis, :], leading + (1, 4))
    path = _multiply(prefix, q0) if frame == "world" else _multiply(q0, prefix)
    return np.concatenate([q0, normalized(path)], axis=-2)
