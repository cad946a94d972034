"""Euler angles <-> quaternions, with scipy's naming of sequences so students can cross-check.

`seq` is up to three axis letters. Lowercase ('xyz') means *extrinsic*: each rotation is about a
fixed axis of the world. Uppercase ('XYZ') means *intrinsic*: each rotation is about an axis of
the body as already rotated. Angles are in radians. Extrinsic 'xyz' with angles (a, b, c) is the
same rotation as intrinsic 'ZYX' with angles (c, b, a).

Three angles cannot describe every orientation smoothly: when the middle angle reaches 0 or pi
(symmetric sequences such as 'zxz') or +-pi/2 (sequences of three different axes such as 'xyz'),
the first and third axes line up (gimbal lock) and only their sum or difference is determined.
`to_euler` then sets the third angle to zero, as scipy does.
"""

import numpy as np

from ._checks import as_quaternion, as_real, unit
from .algebra import _multiply
from .rotations import NOT_A_ROTATION, _from_axis_angle

_AXES = {"x": 0, "y": 1, "z": 2}
GIMBAL_LOCK_TOLERANCE = 1e-7


def _parse_sequence(seq, lengths):
    """Return (extrinsic, [axis indices]) for a valid sequence, else raise ValueError."""
    if not isinstance(seq, str) or len(seq) not in lengths:
        raise ValueError(f"Euler sequence must be a string of {' or '.join(map(str, lengths))} "
                         f"axis letters such as 'xyz' or 'ZYX'; got {seq!r}")
    if not (seq.islower() or seq.isupper()) or any(c not in _AXES for c in seq.lower()):
        raise ValueError(f"Euler sequence {seq!r} must use only x, y, z, all lowercase "
                         f"(extrinsic) or all uppercase (intrinsic)")
    if any(a == b for a, b in zip(seq, seq[1:])):
        raise ValueError(f"Euler sequence {seq!r} repeats an axis back to back, "
                         f"which loses a degree of freedom")
    return seq.islower(), [_AXES[c] for c in seq.lower()]


def from_euler(seq, angles):
    """Quaternion of a sequence of rotations about coordinate axes.

    `angles` has shape (..., len(seq)) (or (...) for a one-letter sequence). Extrinsic 'xyz'
    applies x first, then y, then z about the fixed axes: q = q_z q_y q_x. Intrinsic 'XYZ'
    applies X, then Y about the new y, then Z about the newest z: q = q_X q_Y q_Z.

    >>> np.round(from_euler('z', np.pi / 2), 4)
    array([0.7071, 0.    , 0.    , 0.7071])
    >>> bool(np.allclose(from_euler('xyz', [0.1, 0.2, 0.3]), from_euler('ZYX', [0.3, 0.2, 0.1])))
    True
    """
    extrinsic, axes = _parse_sequence(seq, (1, 2, 3))
    angles = as_real(angles, "angles")
    if len(seq) == 1 and (angles.ndim == 0 or angles.shape[-1] != 1):
        angles = angles[..., np.newaxis]
    if angles.ndim == 0 or angles.shape[-1] != len(seq):
        raise ValueError(f"angles for sequence {seq!r} must have shape (..., {len(seq)}); "
                         f"got shape {angles.shape}")
    q = None
    for n, axis in enumerate(axes):
        step = _from_axis_angle(np.eye(3)[axis], angles[..., n])
        if q is None:
            q = step
        elif extrinsic:
            q = _multiply(step, q)     # about a world axis: applied after what came before
        else:
            q = _multiply(q, step)     # about a body axis: applied before, in world terms
    return q


def to_euler(q, seq):
    """Euler angles (..., 3), in radians, of the rotation q for a three-letter sequence.

    q need not be unit length: it is normalised first (any nonzero q; zero raises ValueError).
    Ranges: first and third angles in [-pi, pi]; the middle one in [0, pi] for symmetric
    sequences ('zxz') and in [-pi/2, pi/2] for the others ('xyz'). The method is the direct
    quaternion formula of Bernardes and Looney (2022), "Quaternion to Euler angles conversion: a
    direct, general and computationally efficient method", PLoS ONE 17(11), the same one scipy
    uses.

    Gimbal lock: where the middle angle is within GIMBAL_LOCK_TOLERANCE (1e-7 rad) of 0 or pi
    (symmetric sequences) or of +-pi/2 (the others), the third angle is set to 0 and the first
    takes the whole turn about the aligned axes, as scipy does. The angles read back through
    `from_euler` then give a rotation off from q by up to twice the middle angle's distance from
    the lock, so at most 2e-7 rad (a rotation 2e-8 rad from the lock reads back up to 4e-8 off);
    outside that band, and exactly at the lock, the round trip is exact to rounding.

    >>> np.round(to_euler(from_euler('xyz', [0.1, 0.2, 0.3]), 'xyz'), 12)
    array([0.1, 0.2, 0.3])
    """
    extrinsic, axes = _parse_sequence(seq, (3,))
    q = unit(as_quaternion(q), "q", NOT_A_ROTATION)
    i, j, k = axes if extrinsic else axes[::-1]    # intrinsic = extrinsic read backwards
    symmetric = i == k
    if symmetric:
        k = 3 - i - j
    sign = (i - j) * (j - k) * (k - i) // 2        # +1 for a cyclic (i, j, k), else -1
    w, qi, qj, qk = q[..., 0], q[..., 1 + i], q[..., 1 + j], q[..., 1 + k] * sign
    if symmetric:
        a, b, c, d = w, qi, qj, qk
    else:
        a, b, c, d = w - qj, qi + qk, qj + w, qk - qi

    middle = 2.0 * np.arctan2(np.hypot(c, d), np.hypot(a, b))
    half_sum = np.arctan2(b, a)
    half_diff = np.arctan2(d, c)
    locked_at_zero = np.abs(middle) <= GIMBAL_LOCK_TOLERANCE
    locked_at_pi = np.abs(middle - np.pi) <= GIMBAL_LOCK_TOLERANCE
    locked = locked_at_zero | locked_at_pi

    first = half_sum - half_diff                  # the algorithm's own (extrinsic) first angle
    third = half_sum + half_diff
    if not extrinsic:
        first, third = third, first
    locked_first = np.where(locked_at_zero, 2.0 * half_sum,
                            2.0 * half_diff * (-1.0 if extrinsic else 1.0))
    first = np.where(locked, locked_first, first)
    third = np.where(locked, 0.0, third)
    if not symmetric:
        if extrinsic:
            third = third * sign
        else:
            first = first * sign
        middle = middle - np.pi / 2
    angles = np.stack([first, middle, third], axis=-1)
    return _wrap_to_pi(angles)


def _wrap_to_pi(angles):
    """Map angles into [-pi, pi], leaving those already inside unchanged."""
    return np.where(angles < -np.pi, angles + 2 * np.pi,
                    np.where(angles > np.pi, angles - 2 * np.pi, angles))
