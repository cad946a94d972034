"""Run elementwise quaternion formulas over large arrays in cache-sized blocks.

A formula such as the Hamilton product is a chain of a few dozen numpy operations, each making a
temporary array. On a million quaternions every temporary is megabytes and lives in main memory;
on a block of a few thousand they all stay in the CPU cache. Same arithmetic, same results,
measured 2-3 times faster for 10^6 quaternions (see benchmarks/bench.py).
"""

import math

import numpy as np

#: Number of leading-axis elements handled per block.
BLOCK = 4096


def in_blocks(formula, arrays, core_ndims, out_core_shape):
    """Evaluate ``formula(*arrays)`` block by block along the broadcast leading axes.

    `core_ndims` gives, for each input, how many trailing axes belong to one element (1 for a
    quaternion or vector, 2 for a matrix, 0 for a parameter t); the result has trailing shape
    `out_core_shape`. `formula` must treat every leading position independently.
    """
    leading = np.broadcast_shapes(*(a.shape[:a.ndim - k] for a, k in zip(arrays, core_ndims)))
    if math.prod(leading) <= BLOCK:
        return np.ascontiguousarray(formula(*arrays))
    arrays = [np.broadcast_to(a, leading + a.shape[a.ndim - k:])
              for a, k in zip(arrays, core_ndims)]
    out = np.empty(leading + tuple(out_core_shape))
    rows = max(1, BLOCK // math.prod(leading[1:]))
    for start in range(0, leading[0], rows):
        block = slice(start, start + rows)
        out[block] = formula(*(a[block] for a in arrays))
    return out
