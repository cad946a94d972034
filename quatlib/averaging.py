"""The average of several orientations, blind to the signs of their quaternions.

Averaging the components of q_1 ... q_n fails when some are given as -q (the same rotations,
lesson 05): opposite quaternions cancel. Markley's method ("Averaging quaternions", Markley,
Cheng, Crassidis and Oshman, J. Guidance, Control and Dynamics, 2007) maximises the weighted sum
of (q . q_i)^2, which does not see signs: the average is the eigenvector of the largest
eigenvalue of M = sum w_i q_i q_i^T. scipy's `Rotation.mean` computes the same.
"""

import numpy as np

from ._checks import as_quaternion, as_real, broadcast, unit
from .rotations import NOT_A_ROTATION, _canonical


def mean(quaternions, weights=None):
    """Average rotation (4,) of quaternions (n, 4) (or (..., n, 4) for several averages).

    `weights` (n,) or (..., n) are >= 0 and not all 0 (default: equal). The result has w >= 0.
    ValueError when the average is not unique (the two largest eigenvalues of M are equal: for
    example two rotations 180 degrees apart with equal weights).

    >>> a = np.array([np.cos(0.2), np.sin(0.2), 0, 0])      # +0.4 rad about x
    >>> b = np.array([np.cos(0.2), -np.sin(0.2), 0, 0])     # -0.4 rad about x
    >>> np.round(mean([a, b]), 12) + 0.0                    # half-way: the identity
    array([1., 0., 0., 0.])
    >>> np.round(mean([a, -b]), 12) + 0.0                   # -b is the same rotation as b
    array([1., 0., 0., 0.])
    """
    q = unit(as_quaternion(quaternions, "quaternions"), "quaternions", NOT_A_ROTATION)
    if q.ndim < 2 or q.shape[-2] == 0:
        raise ValueError(f"quaternions must have shape (..., n, 4) with n >= 1; got shape {q.shape}")
    n = q.shape[-2]
    if weights is None:
        w = np.ones(q.shape[:-1])
    else:
        w = as_real(weights, "weights")
        if w.shape[-1:] != (n,):
            raise ValueError(f"weights must have shape (..., {n}), one per quaternion; "
                             f"got shape {w.shape}")
        if np.any(w < 0):
            raise ValueError(f"weights must be >= 0; smallest is {w.min():g}")
        largest = w.max(axis=-1, keepdims=True)
        if np.any(largest == 0):
            raise ValueError("weights are all 0: there is nothing to average")
        w = w / largest                                     # the average ignores their scale
    leading = broadcast(("quaternions", q, 2), ("weights", w, 1))
    q = np.broadcast_to(q, leading + q.shape[-2:])
    w = np.broadcast_to(w, leading + (n,))
    # M = sum_n w_n q_n q_n^T, each entry summed along a contiguous row (numpy's pairwise sum),
    # so that the rounding does not depend on the batch's layout (einsum's order does).
    weighted = w[..., np.newaxis] * q
    m = np.empty(leading + (4, 4))
    for i in range(4):
        for j in range(i, 4):
            m[..., i, j] = m[..., j, i] = np.ascontiguousarray(
                weighted[..., i] * q[..., j]).sum(axis=-1)
    values, vectors = np.linalg.eigh(m)
    gap = values[..., -1] - values[..., -2]
    if np.any(gap <= 1e-12 * values[..., -1]):
        raise ValueError("the average is not unique: the two largest eigenvalues of "
                         "sum w q q^T are equal (for example two rotations 180 degrees apart)")
    return _canonical(vectors[..., -1])
