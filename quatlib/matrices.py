"""Rotation matrices <-> unit quaternions.

Convention: matrices act on column vectors, v' = M v (active rotation), so
``to_matrix(q) @ v == rotate(q, v)`` and ``to_matrix(p q) == to_matrix(p) @ to_matrix(q)``.

Note on the slides: their printed quaternion-to-matrix formula is the *transpose* of this one
(it is the matrix for row vectors, v' = v M), while their matrix-to-quaternion formulas
(q1 = (m21 - m12) / 4 q0, ...) are for column vectors, as here. Mixing the two inverts the
rotation; notebook 04 shows it with numbers.
"""

import numpy as np

from ._blocks import in_blocks
from ._checks import require_nonzero, squared_norm, as_quaternion

#: Largest allowed max |M^T M - I| for a matrix to count as a rotation.
ORTHONORMAL_TOLERANCE = 1e-6


def to_matrix(q):
    """Rotation matrix (..., 3, 3) of q, for column vectors. No trigonometry is involved::

        [[1 - 2(y^2 + z^2),  2(xy - wz),        2(xz + wy)      ],
         [2(xy + wz),        1 - 2(x^2 + z^2),  2(yz - wx)      ],
         [2(xz - wy),        2(yz + wx),        1 - 2(x^2 + y^2)]]

    q need not be unit length (2 is replaced by 2/|q|^2); a zero q raises ValueError.

    >>> np.round(to_matrix([np.sqrt(0.5), 0, 0, np.sqrt(0.5)]), 12) + 0.0   # 90 deg about z
    array([[ 0., -1.,  0.],
           [ 1.,  0.,  0.],
           [ 0.,  0.,  1.]])
    """
    q = as_quaternion(q)
    n2 = squared_norm(q)
    require_nonzero(n2, "q", "a zero quaternion is not a rotation")
    return in_blocks(_rotation_matrix, (q, 2.0 / n2), (1, 0), (3, 3))


def _rotation_matrix(q, s):
    w, x, y, z = np.moveaxis(q, -1, 0)
    sx, sy, sz = s * x, s * y, s * z
    wx, wy, wz = w * sx, w * sy, w * sz
    xx, xy, xz = x * sx, x * sy, x * sz
    yy, yz, zz = y * sy, y * sz, z * sz
    m = np.empty((3, 3) + q.shape[:-1])           # filled entry by entry, then moved last
    m[0, 0], m[0, 1], m[0, 2] = 1.0 - (yy + zz), xy - wz, xz + wy
    m[1, 0], m[1, 1], m[1, 2] = xy + wz, 1.0 - (xx + zz), yz - wx
    m[2, 0], m[2, 1], m[2, 2] = xz - wy, yz + wx, 1.0 - (xx + yy)
    return np.moveaxis(m, (0, 1), (-2, -1))


def _rotation_block(m):
    """The 3x3 block of a 3x3 or 4x4 matrix array, after checking its shape (and last row)."""
    m = np.asarray(m, dtype=np.float64)
    if m.ndim < 2 or m.shape[-2:] not in ((3, 3), (4, 4)):
        raise ValueError(
            f"m must be a rotation matrix of shape (..., 3, 3) or a homogeneous (..., 4, 4); "
            f"got shape {m.shape}"
        )
    if m.shape[-1] == 3:
        return m
    deviation = np.max(np.abs(m[..., 3, :] - [0.0, 0.0, 0.0, 1.0]), initial=0.0)
    if deviation > ORTHONORMAL_TOLERANCE:
        raise ValueError(f"a homogeneous rotation matrix must end in the row [0, 0, 0, 1]; "
                         f"its last row deviates by {deviation:.3g}")
    return m[..., :3, :3]


def _orthonormality_and_determinant(m):
    """(..., 2): max |M^T M - I| and det M of each 3x3 matrix."""
    m00, m01, m02 = m[..., 0, 0], m[..., 0, 1], m[..., 0, 2]
    m10, m11, m12 = m[..., 1, 0], m[..., 1, 1], m[..., 1, 2]
    m20, m21, m22 = m[..., 2, 0], m[..., 2, 1], m[..., 2, 2]
    # M^T M - I: column lengths minus 1 on the diagonal, column dot products off it.
    gram_minus_identity = [
        m00 * m00 + m10 * m10 + m20 * m20 - 1.0,
        m01 * m01 + m11 * m11 + m21 * m21 - 1.0,
        m02 * m02 + m12 * m12 + m22 * m22 - 1.0,
        m00 * m01 + m10 * m11 + m20 * m21,
        m00 * m02 + m10 * m12 + m20 * m22,
        m01 * m02 + m11 * m12 + m21 * m22,
    ]
    deviation = np.abs(gram_minus_identity[0])
    for entry in gram_minus_identity[1:]:
        deviation = np.maximum(deviation, np.abs(entry))
    determinant = (m00 * (m11 * m22 - m12 * m21) - m01 * (m10 * m22 - m12 * m20)
                   + m02 * (m10 * m21 - m11 * m20))
    return np.stack([deviation, determinant], axis=-1)


def _require_rotation(m, atol):
    """Raise ValueError, with the measured deviation or determinant, unless m is a rotation."""
    checks = in_blocks(_orthonormality_and_determinant, (m,), (2,), (2,))
    deviation, determinant = checks[..., 0], checks[..., 1]
    worst = np.max(deviation, initial=0.0)
    if not worst <= atol:
        raise ValueError(
            f"m is not a rotation matrix: max |M^T M - I| = {worst:.3g} exceeds the "
            f"tolerance {atol:g} (its columns are not orthonormal)"
        )
    if np.any(determinant <= 0):
        raise ValueError(
            f"m is not a rotation matrix: its determinant is {np.min(determinant):.6g} "
            f"(a reflection, not a rotation, has det < 0)"
        )


def from_matrix(m, atol=ORTHONORMAL_TOLERANCE):
    """Unit quaternion (w >= 0) of a rotation matrix, the numerically stable way.

    Accepts (..., 3, 3) or homogeneous (..., 4, 4) matrices (the translation column of a 4x4 is
    ignored). Following the slides, the four diagonal combinations::

        4 w^2 = 1 + m00 + m11 + m22     4 x^2 = 1 + m00 - m11 - m22
        4 y^2 = 1 - m00 + m11 - m22     4 z^2 = 1 - m00 - m11 + m22

    pick the largest component, which is computed by a square root; the other three come from
    the off-diagonal sums and differences divided by 4 times it (never by a small number), e.g.
    m21 - m12 = 4 w x,  m01 + m10 = 4 x y. So 180-degree rotations (w = 0) are exact.

    Raises ValueError if m is not a rotation: max |M^T M - I| > `atol`, or det(M) <= 0.

    >>> from_matrix(np.diag([1.0, -1.0, -1.0]))          # 180 degrees about x
    array([0., 1., 0., 0.])
    """
    m = _rotation_block(m)
    _require_rotation(m, atol)
    return in_blocks(_largest_component_first, (m,), (2,), (4,))


def _largest_component_first(m):
    m00, m01, m02 = m[..., 0, 0], m[..., 0, 1], m[..., 0, 2]
    m10, m11, m12 = m[..., 1, 0], m[..., 1, 1], m[..., 1, 2]
    m20, m21, m22 = m[..., 2, 0], m[..., 2, 1], m[..., 2, 2]
    four_w2, four_x2 = 1.0 + m00 + m11 + m22, 1.0 + m00 - m11 - m22
    four_y2, four_z2 = 1.0 - m00 + m11 - m22, 1.0 - m00 - m11 + m22
    four_wx, four_wy, four_wz = m21 - m12, m02 - m20, m10 - m01
    four_xy, four_xz, four_yz = m01 + m10, m02 + m20, m12 + m21
    # Row k is 4 q_k [w, x, y, z]: q scaled by its k-th component. Take the row of the largest.
    rows = [[four_w2, four_wx, four_wy, four_wz],
            [four_wx, four_x2, four_xy, four_xz],
            [four_wy, four_xy, four_y2, four_yz],
            [four_wz, four_xz, four_yz, four_z2]]
    largest = np.argmax(np.stack([four_w2, four_x2, four_y2, four_z2], axis=-1), axis=-1)
    q = np.stack([np.choose(largest, [row[j] for row in rows]) for j in range(4)], axis=-1)
    q = q / np.sqrt(squared_norm(q))[..., np.newaxis]
    return np.where(q[..., :1] < 0, -q, q) + 0.0


def from_matrix_naive(m, atol=ORTHONORMAL_TOLERANCE):
    """Unit quaternion of a rotation matrix by the trace-only formula (slides, first version)::

        q0 = sqrt(tr M) / 2   (tr of the 4x4 matrix, = 1 + m00 + m11 + m22)
        q1 = (m21 - m12) / (4 q0),  q2 = (m02 - m20) / (4 q0),  q3 = (m10 - m01) / (4 q0)

    Kept on purpose to show where it breaks: as the angle nears 180 degrees, q0 -> 0 and the
    divisions amplify rounding errors; at 180 degrees it cannot answer and raises ValueError.
    Use `from_matrix`.

    >>> np.round(from_matrix_naive(np.eye(3)), 12)
    array([1., 0., 0., 0.])
    """
    m = _rotation_block(m)
    _require_rotation(m, atol)
    trace4 = 1.0 + m[..., 0, 0] + m[..., 1, 1] + m[..., 2, 2]
    if np.any(trace4 <= 0):
        raise ValueError(
            f"the trace-only formula needs 1 + tr(M) > 0, got {np.min(trace4):.3g}: the matrix "
            f"is a rotation by (nearly) 180 degrees; use from_matrix"
        )
    q0 = 0.5 * np.sqrt(trace4)
    four_q0 = 4.0 * q0
    return np.stack([
        q0,
        (m[..., 2, 1] - m[..., 1, 2]) / four_q0,
        (m[..., 0, 2] - m[..., 2, 0]) / four_q0,
        (m[..., 1, 0] - m[..., 0, 1]) / four_q0,
    ], axis=-1)
