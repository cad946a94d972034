"""quatlib: quaternions for 3D orientation as numpy arrays.

Conventions (the same in every function):

- A quaternion is a float64 array of shape (..., 4), scalar first: [w, x, y, z] = w + xi + yj + zk.
- Hamilton's multiplication rules: i^2 = j^2 = k^2 = ijk = -1, so ij = k (not JPL's ij = -k).
- Rotations are active and act on column vectors: v' = M v = q v q^-1.
- multiply(p, q) applies q first, then p, as a matrix product P Q does.
- q and -q are the same rotation; canonical(q) picks the one with w >= 0.
- Every function broadcasts over leading axes and returns new arrays; inputs are never modified.
- Bad input raises an error whose message starts with the name of the argument: TypeError for
  anything but real numbers (None, bool, complex, str, bytes, objects), ValueError for a ragged
  list, a wrong shape, NaN or infinity (with the index of the first), arguments that do not
  broadcast, a zero where a direction is needed, and results that would overflow float64.
- "Zero" means exactly zero: norms are scaled, so no nonzero finite quaternion counts as zero.
  README.md, "What each function accepts and refuses", has the table for every function.
"""

from .algebra import multiply, conjugate, inverse, norm, normalize, dot, exp, log, power
from .rotations import identity, from_axis_angle, to_axis_angle, rotate, angle_between, canonical
from .matrices import to_matrix, from_matrix, from_matrix_naive
from .euler import from_euler, to_euler
from .interpolation import lerp, nlerp, slerp, squad, squad_controls, align_signs, interpolate
from .rotation_vectors import from_rotation_vector, to_rotation_vector
from .velocity import angular_velocity, integrate_angular_velocity
from .projection import stereographic, from_stereographic
from .look_at import look_at
from .swing_twist import swing_twist
from .sampling import random
from .averaging import mean
from .quaternion import Quaternion, format_quaternion
from . import splines  # noqa: F401  (quatlib.splines.catmull_rom, ...)
from . import dual  # noqa: F401  (quatlib.dual.sclerp, ...: rigid motions as dual quaternions)

__version__ = "0.1.0"

__all__ = [
    "multiply", "conjugate", "inverse", "norm", "normalize", "dot", "exp", "log", "power",
    "identity", "from_axis_angle", "to_axis_angle", "rotate", "angle_between", "canonical",
    "to_matrix", "from_matrix", "from_matrix_naive",
    "from_euler", "to_euler",
    "lerp", "nlerp", "slerp", "squad", "squad_controls", "align_signs", "interpolate",
    "from_rotation_vector", "to_rotation_vector",
    "angular_velocity", "integrate_angular_velocity",
    "stereographic", "from_stereographic",
    "look_at", "swing_twist", "random", "mean",
    "Quaternion", "format_quaternion",
]
