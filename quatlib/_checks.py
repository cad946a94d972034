"""Input checks shared by every module: shapes, zero norms, clear error messages."""

import numpy as np

# A quaternion or axis whose norm is at or below this cannot be normalised safely.
TINY = 1e-12


def as_quaternion(q, name="q"):
    """Return `q` as a float64 array of shape (..., 4), or raise ValueError naming the shape."""
    array = np.asarray(q, dtype=np.float64)
    if array.ndim == 0 or array.shape[-1] != 4:
        raise ValueError(
            f"{name} must be a quaternion array of shape (..., 4) as [w, x, y, z]; "
            f"got shape {array.shape}"
        )
    return array


def as_vector(v, name="v"):
    """Return `v` as a float64 array of shape (..., 3), or raise ValueError naming the shape."""
    array = np.asarray(v, dtype=np.float64)
    if array.ndim == 0 or array.shape[-1] != 3:
        raise ValueError(
            f"{name} must be a 3D vector array of shape (..., 3); got shape {array.shape}"
        )
    return array


def as_parameter(t, name="t"):
    """Return an interpolation parameter as a float64 array with a trailing axis of 1."""
    return np.asarray(t, dtype=np.float64)[..., np.newaxis]


def squared_norm(q):
    """Sum of squares over the last axis."""
    return np.einsum("...i,...i->...", q, q)


def vector_length(v):
    """|v| over the last axis of length 3, without the underflow of squaring tiny components.

    (3.5e-162)**2 is a subnormal number with only a few significant bits, so where the sum of
    squares is that small the length is recomputed with np.hypot, which scales internally.
    """
    length = np.sqrt(squared_norm(v))
    underflowed = length < 1e-150
    if np.any(underflowed):
        careful = np.hypot(np.hypot(v[..., 0], v[..., 1]), v[..., 2])
        length = np.where(underflowed, careful, length)
    return length


def require_nonzero(norms, name, what):
    """Raise ValueError if any norm is (numerically) zero, or NaN or infinite.

    `what` says why a zero norm matters; the message gives the index of the first offender.
    """
    bad = ~(norms > TINY) | ~np.isfinite(norms)
    if np.any(bad):
        where = np.argwhere(np.atleast_1d(bad))[0]
        at = f" (first at index {tuple(int(i) for i in where)})" if np.ndim(norms) else ""
        first = np.atleast_1d(norms)[tuple(where)]
        if not np.isfinite(first):
            raise ValueError(f"{name} contains NaN or infinity{at}")
        raise ValueError(f"{name} has zero norm{at}: {what}")
