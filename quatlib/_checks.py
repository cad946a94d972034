"""Input checks shared by every module, with errors that name the caller's argument.

Every array argument goes through `real_array`: None, booleans, complex numbers, strings, bytes
and Python objects are refused with a TypeError naming the argument and its dtype, a ragged
nested list with a ValueError; ints and float16/32 become float64. `finite` refuses NaN and
infinity, naming the first offending entry, e.g. ``q contains NaN or infinity: q[1, 2] = nan``.

What "zero" means: only a quaternion (or axis) whose components are all exactly 0. Squared norms
leave the range where they are exact to rounding, [SAFE_MIN, SAFE_MAX], only for |q| < 1e-150
or |q| > 1e150; there `scaled` divides each quaternion by a power of two (which is exact) so that
its largest component lies in [0.5, 1). No nonzero finite input then has a norm that underflows
to 0 or overflows to infinity.
"""

import math

import numpy as np

#: Squared norms in [SAFE_MIN, SAFE_MAX] are accurate to rounding and so are their reciprocals.
SAFE_MIN = 2.0 ** -1000
SAFE_MAX = 2.0 ** 1000

_KINDS = {"b": "booleans", "c": "complex numbers", "U": "strings", "S": "bytes",
          "O": "Python objects (None, or a mix of numbers and other things)",
          "V": "structured records", "M": "datetimes", "m": "timedeltas"}


def real_array(x, name):
    """`x` as a float64 array; TypeError for anything but real numbers, ValueError if ragged."""
    if type(x) is np.ndarray and x.dtype == np.float64:
        return x
    if x is None:
        raise TypeError(f"{name} is None; it must be an array of real numbers")
    try:
        array = np.asarray(x)
    except ValueError:
        raise ValueError(f"{name} is ragged: its nested sequences have different lengths, "
                         f"so it is not an array") from None
    if array.dtype.kind not in "iuf":
        what = _KINDS.get(array.dtype.kind, "values that are not real numbers")
        raise TypeError(f"{name} must hold real numbers (int or float); "
                        f"got {what} (dtype {array.dtype})")
    return array.astype(np.float64, copy=False)


def finite(array, name):
    """`array`, after raising ValueError at its first NaN or infinite entry."""
    if not np.isfinite(array).all():
        raise ValueError(_not_finite(array, name))
    return array


def _not_finite(array, name):
    if array.ndim == 0:
        return f"{name} is {array}; it must be a finite number"
    index = np.unravel_index(np.argmin(np.isfinite(array)), array.shape)
    where = ", ".join(str(int(i)) for i in index)
    return f"{name} contains NaN or infinity: {name}[{where}] = {array[index]}"


def _with_core(x, name, core, description, check_finite=True):
    array = real_array(x, name)
    if array.shape[array.ndim - len(core):] != core or array.ndim < len(core):
        raise ValueError(f"{name} must be {description}; got shape {array.shape}")
    return finite(array, name) if check_finite else array


def as_quaternion(q, name="q", check_finite=True):
    """Finite float64 array of shape (..., 4), or an error naming `name`.

    With ``check_finite=False`` the caller checks finiteness itself (for instance through the
    squared norms, which are NaN or infinite wherever q is).
    """
    return _with_core(q, name, (4,), "a quaternion array of shape (..., 4) as [w, x, y, z]",
                      check_finite)


def as_dual_quaternion(dq, name="dq"):
    """Finite float64 array of shape (..., 8) as [real w, x, y, z, dual w, x, y, z], or an error
    naming `name`."""
    return _with_core(dq, name, (8,), "a dual quaternion array of shape (..., 8) as "
                      "[real w, x, y, z, dual w, x, y, z]")


def as_vector(v, name="v", check_finite=True):
    """Finite float64 array of shape (..., 3), or an error naming `name`."""
    return _with_core(v, name, (3,), "a 3D vector array of shape (..., 3)", check_finite)


def as_real(t, name="t"):
    """Finite float64 array of any shape (an interpolation parameter, angles, times)."""
    return finite(real_array(t, name), name)


def as_parameter(t, name="t"):
    """An interpolation parameter as a finite float64 array with a trailing axis of 1."""
    return as_real(t, name)[..., np.newaxis]


def as_flag(value, name):
    """`value` if it is True or False (a Python or numpy bool), else TypeError."""
    if not isinstance(value, (bool, np.bool_)):
        raise TypeError(f"{name} must be True or False; got {value!r}")
    return bool(value)


def as_tolerance(value, name):
    """A finite real number >= 0 as a float, else TypeError or ValueError naming `name`."""
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, (int, float, np.integer,
                                                                     np.floating)):
        raise TypeError(f"{name} must be a real number >= 0; got {value!r}")
    if not (math.isfinite(value) and value >= 0):
        raise ValueError(f"{name} must be a finite number >= 0; got {value!r}")
    return float(value)


def broadcast(*named):
    """Broadcast leading shape of (name, array, core_ndim) triples, or ValueError naming them."""
    shapes = [array.shape[:array.ndim - core] for _, array, core in named]
    if all(shape == shapes[0] for shape in shapes):
        return shapes[0]
    try:
        return np.broadcast_shapes(*shapes)
    except ValueError:
        listed = [f"{name} with shape {array.shape}" for name, array, _ in named]
        pairs = ", ".join(listed[:-1]) + " and " + listed[-1]
        leading = ", ".join(str(s) for s in shapes)
        raise ValueError(f"{pairs} do not broadcast together (their leading shapes "
                         f"{leading} must be equal or 1 where they differ)") from None


def squared_norm(q):
    """Sum of squares over the last axis, exact to rounding where it lies in the safe range.

    Written out component by component in one fixed order, (w^2 + y^2) + (x^2 + z^2) for a
    quaternion and (x^2 + z^2) + y^2 for a vector, so that every element is rounded the same way
    whatever the shape, memory layout or broadcasting of the array it sits in (numpy's einsum
    and BLAS pick their summation order by layout and size). The orders are the ones numpy's
    einsum uses for contiguous rows on x86-64, which earlier versions called.
    (Overflow gives infinity without a warning; `safe` then sends the caller to `scaled`.)
    """
    return dot(q, q)


def dot(a, b):
    """a . b over the last axis (of length 3 or 4, or any other), broadcasting, in the fixed
    order of `squared_norm`; overflow gives infinity without a warning."""
    n = a.shape[-1]
    if a.ndim == 1 and b.ndim == 1 and n == b.shape[0]:
        # one pair: plain floats (the same IEEE arithmetic, without numpy's per-call cost)
        p = [x * y for x, y in zip(a.tolist(), b.tolist())]
        if n == 4:
            return np.float64((p[0] + p[2]) + (p[1] + p[3]))
        if n == 3:
            return np.float64((p[0] + p[2]) + p[1])
    with np.errstate(over="ignore", invalid="ignore"):
        p = a * b
        if n == 4:
            return (p[..., 0] + p[..., 2]) + (p[..., 1] + p[..., 3])
        if n == 3:
            return (p[..., 0] + p[..., 2]) + p[..., 1]
        total = p[..., 0]
        for i in range(1, n):
            total = total + p[..., i]
        return total


#: The same; kept for the block formulas that used a faster variant.
squared_norm_fast = squared_norm


def safe(n2):
    """True if every squared norm lies in [SAFE_MIN, SAFE_MAX] (False for NaN)."""
    return n2.size == 0 or bool(SAFE_MIN <= n2.min() and n2.max() <= SAFE_MAX)


def scaled(q, name, why=None):
    """(q * 2**-k, k): each row scaled by a power of two so that max |component| is in [0.5, 1).

    Exact (a power of two only changes exponents), so anything that depends only on the
    direction of q is unchanged, and |q| = |q * 2**-k| * 2**k without overflow or underflow.
    With `why`, a row that is exactly zero raises ValueError naming `name` and its index.
    """
    largest = np.max(np.abs(q), axis=-1)
    if why is not None:
        require_nonzero(largest, name, why)
    _, k = np.frexp(largest)
    return np.ldexp(q, -k[..., np.newaxis]), k


def unit(q, name, why):
    """q / |q| over the last axis, for every nonzero finite q; exactly zero raises ValueError."""
    return normalized(q, name, why)


def normalized(q, name=None, why=None):
    """The arithmetic of `unit`, for a kernel whose q is known to be nonzero (with `why`, a zero
    q still raises ValueError naming `name`)."""
    n2 = squared_norm(q)
    if not safe(n2):
        q, _ = scaled(q, name, why)
        n2 = squared_norm(q)
    return q / np.sqrt(n2)[..., np.newaxis]


class NotSafe(Exception):
    """Raised by a block formula whose squared norms left [SAFE_MIN, SAFE_MAX] (or are zero):
    the caller runs it again on `scaled` input, which also names any zero quaternion."""


def require_safe(n2):
    """Raise NotSafe unless every squared norm in `n2` lies in the safe range."""
    if not safe(n2):
        raise NotSafe


def require_nonzero(norms, name, why):
    """Raise ValueError if any norm is exactly zero; the message gives the first index."""
    zero = norms == 0
    if np.any(zero):
        at = ""
        if np.ndim(norms):
            at = f" (first at index {tuple(int(i) for i in np.argwhere(zero)[0])})"
        raise ValueError(f"{name} has zero norm{at}: {why}")


def vector_length(v):
    """|v| over the last axis of length 3, accurate for every finite v (no spurious overflow or
    underflow; infinite only if |v| itself exceeds the largest float)."""
    length = np.sqrt(squared_norm(v))
    if length.size and not (1e-150 <= length.min() and length.max() <= 1e150):
        unsafe = ~((length >= 1e-150) & (length <= 1e150))
        with np.errstate(over="ignore"):               # |v| > 1.8e308 is infinite
            careful = np.hypot(np.hypot(v[..., 0], v[..., 1]), v[..., 2])
        length = np.where(unsafe, careful, length)
    return length


def check_result(out, names, what, core_ndim=1):
    """`out`, after checking that it is finite: the inputs were, so an infinite or NaN entry
    means the result overflowed float64. The message, "<names> <what> overflows float64",
    e.g. "p and q are too large: their product overflows float64", gives the first index."""
    if np.isfinite(out).all():
        return out
    index = tuple(int(i) for i in np.argwhere(~np.isfinite(out))[0])
    index = index[:len(index) - core_ndim]
    at = f" (first at index {index})" if index else ""
    listed = " and ".join(names) if len(names) < 3 else ", ".join(names[:-1]) + " and " + names[-1]
    raise ValueError(f"{listed} {what} overflows float64{at}")
