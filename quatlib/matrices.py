"""Rotation matrices <-> unit quaternions.

Convention: matrices act on column vectors, v' = M v (active rotation), so
``to_matrix(q) @ v == rotate(q, v)`` and ``to_matrix(p q) == to_matrix(p) @ to_matrix(q)``.

Note on the slides: their printed quaternion-to-matrix formula is the *transpose* of this one
(it is the matrix for row vectors, v' = v M), while their matrix-to-quaternion formulas
(q1 = (m21 - m12) / 4 q0, ...) are for column vectors, as here. Mixing the two inverts the
rotation; notebook 04 shows it with numbers.
"""

import math
import threading

import numpy as np

from ._blocks import in_blocks, one
from ._checks import (SAFE_MAX, SAFE_MIN, NotSafe, as_quaternion, as_tolerance, real_array,
                      finite, scaled, squared_norm)

#: Largest allowed max |M^T M - I| for a matrix to count as a rotation.
ORTHONORMAL_TOLERANCE = 1e-6

def to_matrix(q):
    """Rotation matrix (..., 3, 3) of q, for column vectors. No trigonometry is involved::

        [[1 - 2(y^2 + z^2),  2(xy - wz),        2(xz + wy)      ],
         [2(xy + wz),        1 - 2(x^2 + z^2),  2(yz - wx)      ],
         [2(xz - wy),        2(yz + wx),        1 - 2(x^2 + y^2)]]

    q need not be unit length (2 is replaced by s = 2/|q|^2); a zero q raises ValueError.
    Each entry is computed as 1 minus a sum, or as a sum or difference, of the nine numbers
    w (s x), w (s y), w (s z), x (s y), x (s z), y (s z), x (s x), y (s y), z (s z), rounded
    in the same order for one quaternion (plain floats) and for many (numpy, in blocks).

    >>> np.round(to_matrix([np.sqrt(0.5), 0, 0, np.sqrt(0.5)]), 12) + 0.0   # 90 deg about z
    array([[ 0., -1.,  0.],
           [ 1.,  0.,  0.],
           [ 0.,  0.,  1.]])
    """
    # NaN or infinity in q makes |q|^2 NaN or infinite, which the blocks' check of |q|^2
    # catches: the finite check is done only then, instead of once more over all of q.
    q = as_quaternion(q, check_finite=False)
    if q.size <= 4 * FEW:
        few = _few(q)
        if few is not None:
            return few
    flat = q.reshape(-1, 4)
    out = np.empty((flat.shape[0], 9))
    block = _thread_block()
    try:
        with np.errstate(over="ignore", invalid="ignore", divide="ignore"):
            _all_blocks(block, out, flat)
    except NotSafe:                        # |q| < 1e-150 or > 1e150 somewhere, zero, or NaN
        flat = scaled(finite(q, "q"), "q", "a zero quaternion is not a rotation")[0].reshape(-1, 4)
        _all_blocks(block, out, flat)
    return out.reshape(q.shape[:-1] + (3, 3))


#: Up to this many quaternions, to_matrix computes with plain Python floats (about 1.5 us each
#: here), which beats a dozen numpy calls of about 1 to 2 us each (see README, Speed).
FEW = 24


def _few(q):
    """to_matrix of a few quaternions with plain floats, or None if one of them is outside the
    safe range (zero, tiny, huge, NaN or infinite): the blocks handle those."""
    entries = []
    for w, x, y, z in q.reshape(-1, 4).tolist():
        n2 = (w * w + y * y) + (x * x + z * z)     # summed in the order of squared_norm
        if not SAFE_MIN <= n2 <= SAFE_MAX:
            return None
        entries.append(_entries_of_one((w, x, y, z), 2.0 / n2))
    return np.array(entries).reshape(q.shape[:-1] + (3, 3))


def _all_blocks(block, out, flat):
    for start in range(0, flat.shape[0], MATRIX_BLOCK):
        block(out[start:start + MATRIX_BLOCK], flat[start:start + MATRIX_BLOCK])


def _entries_of_one(q, s):
    """The nine entries of M, row by row, for one q = (w, x, y, z) as floats and s = 2/|q|^2,
    rounded exactly as `_matrix_block` rounds them."""
    w, x, y, z = q
    sx, sy, sz = s * x, s * y, s * z
    wx, wy, wz = w * sx, w * sy, w * sz
    xy, xz, yz = x * sy, x * sz, y * sz
    xx, yy, zz = x * sx, y * sy, z * sz
    return (1.0 - (yy + zz), xy - wz, xz + wy,
            xy + wz, 1.0 - (xx + zz), yz - wx,
            xz - wy, yz + wx, 1.0 - (xx + yy))


#: Quaternions per block of to_matrix: its work arrays are 26 rows of this many numbers
#: (3.4 MB, kept per thread). Measured here (2 cores, busy): blocks of 8192 and 16384 were
#: 1.2 to 1.5 times as fast as 4096 and 2048 from 10^4 quaternions on (fewer numpy calls per
#: quaternion), and 16384 does 10^4 in one block.
MATRIX_BLOCK = 16384

#: Each thread's block formula of to_matrix, made on its first call and reused by all later
#: ones (see `_matrix_block`).
_per_thread = threading.local()


def _thread_block():
    try:
        return _per_thread.block
    except AttributeError:
        _per_thread.block = _matrix_block(MATRIX_BLOCK)
        return _per_thread.block


def _matrix_block(size):
    """The block formula of to_matrix for blocks of up to `size` quaternions.

    The quaternions are copied into four contiguous rows w, x, y, z; every step after that is
    one numpy call over one to twelve whole rows (15 calls a block), ending with five calls that
    write the nine entries straight into the block of the output (no matrix product: BLAS picks
    its own threads and kernels by size, and there is nothing left to sum). The work arrays
    are made once and kept: freshly allocated memory, which the allocator hands
    back to the system when it is freed, costs a page fault per 4 kB on first write, as much as
    the arithmetic on it.
    """
    columns = np.empty((4, size))          # w, x, y, z
    squares = np.empty((4, size))          # w^2 + y^2, x^2 + z^2, then |q|^2 and s = 2 / |q|^2
    scaled_xyz = np.empty((3, size))       # s x, s y, s z
    products = np.empty((4, 3, size))      # c (s d) for c in w, x, y, z and d in x, y, z
    sums = np.empty((3, size))             # s (y^2 + z^2), s (x^2 + z^2), s (x^2 + y^2)
    views = {}

    def views_of(n):
        """The slices of the work arrays that a block of n quaternions uses (kept for the full
        block size and the last size seen: making them costs about as much as a numpy call)."""
        if n not in views:
            if len(views) > 1:
                views.pop(next(k for k in views if k != size))
            c, sq, sxyz = columns[:, :n], squares[:, :n], scaled_xyz[:, :n]
            p, sm = products[:, :, :n], sums[:, :n]
            r = p.reshape(12, n)       # row 3 i + j: c_i (s d_j); wx 0, wy 1, wz 2, xx 3, xy 4,
            views[n] = (            # xz 5, yy 7, yz 8, zz 11
                c, sq, sq[0:2], sq[2:4], sq[0], sq[1], sq[2], sq[3], sq[2:4], c[1:4], sxyz,
                c[:, np.newaxis], sxyz[np.newaxis], p, r[7:2:-4], r[11], sm[0:2], r[3], r[7],
                sm[2], sm, r[4:9:4], r[2::-2], r[5], r[1])
        return views[n]

    def block(out, q):
        (c, sq, sq01, sq23, sq0, sq1, n2, s, n2_and_s, xyz, sxyz, c_column, sxyz_row, p,
         yy_xx, zz, sums01, xx, yy, sum2, all_sums, xy_yz, wz_wx, xz, wy) = views_of(len(q))
        np.copyto(c, q.T)                             # contiguous rows, not strided columns
        np.multiply(c, c, out=sq)
        np.add(sq01, sq23, out=sq01)                  # w^2 + y^2, x^2 + z^2
        np.add(sq0, sq1, out=n2)                      # |q|^2, in the order of squared_norm
        np.divide(2.0, n2, out=s)                     # s
        # |q|^2 <= 2^1000 and s <= 2^1000 (|q|^2 >= 2^-999), else NotSafe (NaN included):
        # one reduction instead of a min and a max.
        if not n2_and_s.max() <= SAFE_MAX:
            raise NotSafe
        np.multiply(xyz, s, out=sxyz)                 # s x, s y, s z
        np.multiply(c_column, sxyz_row, out=p)        # all twelve c (s d), nine of them used
        np.add(yy_xx, zz, out=sums01)                 # yy + zz, xx + zz
        np.add(xx, yy, out=sum2)                      # xx + yy
        m = out.T                                     # (9, n): row k is entry k of each matrix
        np.subtract(1.0, all_sums, out=m[0::4])       # m00, m11, m22
        np.subtract(xy_yz, wz_wx, out=m[1:6:4])       # m01 = xy - wz, m12 = yz - wx
        np.add(xy_yz, wz_wx, out=m[3:8:4])            # m10 = xy + wz, m21 = yz + wx
        np.subtract(xz, wy, out=m[6])                 # m20 = xz - wy
        np.add(xz, wy, out=m[2])                      # m02 = xz + wy

    return block


def _rotation_block(m):
    """The 3x3 block of a 3x3 or 4x4 matrix array, after checking its type, shape, values and
    (for a 4x4) its last row."""
    m = real_array(m, "m")
    if m.ndim < 2 or m.shape[-2:] not in ((3, 3), (4, 4)):
        raise ValueError(
            f"m must be a rotation matrix of shape (..., 3, 3) or a homogeneous (..., 4, 4); "
            f"got shape {m.shape}"
        )
    finite(m, "m")
    if m.shape[-1] == 3:
        return m
    deviation = np.max(np.abs(m[..., 3, :] - [0.0, 0.0, 0.0, 1.0]), initial=0.0)
    if deviation > ORTHONORMAL_TOLERANCE:
        raise ValueError(f"a homogeneous rotation matrix must end in the row [0, 0, 0, 1]; "
                         f"its last row deviates by {deviation:.3g}")
    return m[..., :3, :3]


def _gram_and_determinant(m):
    """The six entries of M^T M - I (column lengths minus 1, then column dot products) and
    det M, for the entries m = (m00, m01, ..., m22) given as numbers or arrays."""
    m00, m01, m02, m10, m11, m12, m20, m21, m22 = m
    gram_minus_identity = (
        m00 * m00 + m10 * m10 + m20 * m20 - 1.0,
        m01 * m01 + m11 * m11 + m21 * m21 - 1.0,
        m02 * m02 + m12 * m12 + m22 * m22 - 1.0,
        m00 * m01 + m10 * m11 + m20 * m21,
        m00 * m02 + m10 * m12 + m20 * m22,
        m01 * m02 + m11 * m12 + m21 * m22,
    )
    determinant = (m00 * (m11 * m22 - m12 * m21) - m01 * (m10 * m22 - m12 * m20)
                   + m02 * (m10 * m21 - m11 * m20))
    return gram_minus_identity, determinant


def _entries(m):
    return tuple(m[..., i, j] for i in range(3) for j in range(3))


def _checks_block(out, m):
    gram, determinant = _gram_and_determinant(_entries(m))
    deviation = np.abs(gram[0])
    for entry in gram[1:]:
        deviation = np.maximum(deviation, np.abs(entry))
    out[..., 0] = deviation
    out[..., 1] = determinant


def _require_rotation(worst, determinant, atol):
    """Raise ValueError, with the measured deviation or determinant, unless m is a rotation."""
    if not worst <= atol:
        raise ValueError(
            f"m is not a rotation matrix: max |M^T M - I| = {worst:.3g} exceeds the "
            f"tolerance {atol:g} (its columns are not orthonormal)"
        )
    if determinant <= 0:
        raise ValueError(
            f"m is not a rotation matrix: its determinant is {determinant:.6g} "
            f"(a reflection, not a rotation, has det < 0)"
        )


def _rotation(m, atol):
    """m's 3x3 rotation block after every check, and its entries as floats if it is just one."""
    m = _rotation_block(m)
    atol = as_tolerance(atol, "atol")
    if m.size == 9:
        entries = one(m)
        gram, determinant = _gram_and_determinant(entries)
        _require_rotation(max(abs(g) for g in gram), determinant, atol)
        return m, entries
    with np.errstate(over="ignore", invalid="ignore"):   # huge entries: not a rotation
        checks = in_blocks(_checks_block, (m,), (2,), (2,), m.shape[:-2])
    _require_rotation(np.max(checks[..., 0], initial=0.0), np.min(checks[..., 1], initial=1.0),
                      atol)
    return m, None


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
    return _from_matrix(*_rotation(m, atol))


def _from_matrix(m, entries=None):
    """The kernel of from_matrix, for rotation matrices (..., 3, 3) already checked;
    `entries` are the nine entries as floats when m is a single matrix (or None)."""
    if m.size == 9:
        entries = one(m) if entries is None else entries
        rows = _scaled_rows(entries)
        largest = max(range(4), key=lambda k: rows[k][k])
        row = rows[largest]
        w, x, y, z = row
        length = math.sqrt((w * w + y * y) + (x * x + z * z))   # in the order einsum sums
        sign = -1.0 if row[0] < 0 else 1.0
        return np.array([sign * c / length + 0.0 for c in row]).reshape(m.shape[:-2] + (4,))
    return in_blocks(_largest_component_first, (m,), (2,), (4,), m.shape[:-2])


def _scaled_rows(m):
    """Row k is 4 q_k [w, x, y, z]: q scaled by its k-th component, from the entries of m."""
    m00, m01, m02, m10, m11, m12, m20, m21, m22 = m
    four_w2, four_x2 = 1.0 + m00 + m11 + m22, 1.0 + m00 - m11 - m22
    four_y2, four_z2 = 1.0 - m00 + m11 - m22, 1.0 - m00 - m11 + m22
    four_wx, four_wy, four_wz = m21 - m12, m02 - m20, m10 - m01
    four_xy, four_xz, four_yz = m01 + m10, m02 + m20, m12 + m21
    return [[four_w2, four_wx, four_wy, four_wz],
            [four_wx, four_x2, four_xy, four_xz],
            [four_wy, four_xy, four_y2, four_yz],
            [four_wz, four_xz, four_yz, four_z2]]


def _largest_component_first(out, m):
    rows = _scaled_rows(_entries(m))
    # Take the row of the largest component.
    largest = np.argmax(np.stack([rows[k][k] for k in range(4)], axis=-1), axis=-1)
    q = np.stack([np.choose(largest, [row[j] for row in rows]) for j in range(4)], axis=-1)
    q = q / np.sqrt(squared_norm(q))[..., np.newaxis]
    out[...] = np.where(q[..., :1] < 0, -q, q) + 0.0


def from_matrix_naive(m, atol=ORTHONORMAL_TOLERANCE):
    """Unit quaternion of a rotation matrix by the trace-only formula (slides, first version)::

        q0 = sqrt(tr M) / 2   (tr of the 4x4 matrix, = 1 + m00 + m11 + m22)
        q1 = (m21 - m12) / (4 q0),  q2 = (m02 - m20) / (4 q0),  q3 = (m10 - m01) / (4 q0)

    exactly as printed, without normalising the result. Kept on purpose to show where it breaks:
    as the angle nears 180 degrees, q0 -> 0 and the divisions amplify rounding errors (the
    result drifts off unit length, by about epsilon / delta^2 at 180 degrees - delta); at 180
    degrees it cannot answer and raises ValueError. Use `from_matrix`.

    >>> np.round(from_matrix_naive(np.eye(3)), 12)
    array([1., 0., 0., 0.])
    """
    m, _ = _rotation(m, atol)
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
