"""The ways of computing to_matrix in pure numpy that were tried, timed side by side with
quatlib's own, scipy's and the memory floor (README, Speed).

Every variant gives the same matrices (checked bit for bit against quatlib.to_matrix, up to the
sign of exact zeros for the BLAS variants) and none checks its input: they are the arithmetic
only, so quatlib's time, which includes its checks, is if anything at a disadvantage.

- "BLAS product": the ten numbers 1, s wx, ..., s (x^2 + y^2) in rows of a kept work array,
  then one matrix product with a 10 x 9 table of 0 and +-1 writes the block of matrices (the
  previous to_matrix), for blocks of 4096 and 16384 quaternions.
- "rows, buffer": quatlib's arithmetic, with the nine entries written into a contiguous
  (9, block) buffer and then copied, transposed, into the output.
- "(n, 4) layout": no transposition at all: every step on slices of the (n, 4), (n, 12)
  and (n, 9) arrays themselves (strided columns).
- "Python floats": the formula on plain floats, one quaternion after the other.
- "matrix floor": np.concatenate([q, q, q[:, :1]], axis=-1), one numpy call that reads the 4
  numbers of each quaternion and writes 9 into a new array.

Usage: python benchmarks/to_matrix_variants.py [--sizes 10,1000,...] [--rounds 7]
"""

import sys
import time

import numpy as np

import quatlib
from quatlib.matrices import _entries_of_one

LINEAR = np.array([
    [1, 0, 0, 0, 1, 0, 0, 0, 1], [0, 0, 0, 0, 0, -1, 0, 1, 0], [0, 0, 1, 0, 0, 0, -1, 0, 0],
    [0, -1, 0, 1, 0, 0, 0, 0, 0], [0, 1, 0, 1, 0, 0, 0, 0, 0], [0, 0, 1, 0, 0, 0, 1, 0, 0],
    [0, 0, 0, 0, 0, 1, 0, 1, 0], [-1, 0, 0, 0, 0, 0, 0, 0, 0], [0, 0, 0, 0, -1, 0, 0, 0, 0],
    [0, 0, 0, 0, 0, 0, 0, 0, -1]], dtype=np.float64)


def rows_kernel(size, finish):
    """Rows w, x, y, z and the ten numbers; `finish` is "blas" or "buffer"."""
    numbers = np.empty((10, size))
    numbers[0] = 1.0
    c_all, t_all, buf_all = np.empty((4, size)), np.empty((3, size)), np.empty((9, size))

    def block(out, q):
        n = len(q)
        num, (t0, t1, t2), c = numbers[:, :n], t_all[:, :n], c_all[:, :n]
        np.copyto(c, q.T)
        w, x, y, z = c
        np.multiply(w, w, out=t0)
        np.multiply(y, y, out=t1)
        t0 += t1
        np.multiply(x, x, out=t1)
        np.multiply(z, z, out=t2)
        t1 += t2
        t0 += t1
        np.divide(2.0, t0, out=t0)
        np.multiply(t0, x, out=t1)
        np.multiply(w, t1, out=num[1])
        np.multiply(x, t1, out=t2)
        np.multiply(t0, y, out=t1)
        np.multiply(w, t1, out=num[2])
        np.multiply(x, t1, out=num[4])
        np.multiply(y, t1, out=t1)
        np.add(t2, t1, out=num[9])
        sz = num[8]
        np.multiply(t0, z, out=sz)
        np.multiply(w, sz, out=num[3])
        np.multiply(x, sz, out=num[5])
        np.multiply(y, sz, out=num[6])
        np.multiply(z, sz, out=sz)
        np.add(t1, sz, out=num[7])
        np.add(t2, sz, out=num[8])
        if finish == "blas":
            np.matmul(num.T, LINEAR, out=out)
            return
        m = buf_all[:, :n]
        np.subtract(1.0, num[7:10], out=m[0::4])
        np.subtract(num[4:7:2], num[3:0:-2], out=m[1:6:4])
        np.add(num[4:7:2], num[3:0:-2], out=m[3:8:4])
        np.subtract(num[5], num[2], out=m[6])
        np.add(num[5], num[2], out=m[2])
        np.copyto(out, m.T)

    return block


def blocked(block, size):
    def to_matrix(q):
        out = np.empty((len(q), 9))
        for start in range(0, len(q), size):
            block(out[start:start + size], q[start:start + size])
        return out.reshape(-1, 3, 3)
    return to_matrix


def natural_layout(q):
    n = len(q)
    qq = q * q
    a = qq[:, :2] + qq[:, 2:]
    s = np.add(a[:, 0], a[:, 1])
    np.divide(2.0, s, out=s)
    sxyz = q[:, 1:] * s[:, np.newaxis]
    p = (q[:, :, np.newaxis] * sxyz[:, np.newaxis, :]).reshape(n, 12)
    out = np.empty((n, 9))
    np.subtract(p[:, 4:9:4], p[:, 2::-2], out=out[:, 1:6:4])
    np.add(p[:, 4:9:4], p[:, 2::-2], out=out[:, 3:8:4])
    np.subtract(p[:, 5], p[:, 1], out=out[:, 6])
    np.add(p[:, 5], p[:, 1], out=out[:, 2])
    sums = np.add(p[:, 3:8:4], p[:, 11:12])          # xx + zz, yy + zz: m11, m00
    np.subtract(1.0, sums, out=out[:, 4::-4])
    np.add(p[:, 3], p[:, 7], out=out[:, 8])
    np.subtract(1.0, out[:, 8], out=out[:, 8])
    return out.reshape(n, 3, 3)


def python_floats(q):
    entries = []
    for w, x, y, z in q.tolist():
        entries.append(_entries_of_one((w, x, y, z), 2.0 / ((w * w + y * y) + (x * x + z * z))))
    return np.array(entries).reshape(-1, 3, 3)


def variants():
    from scipy.spatial.transform import Rotation
    return {
        "quatlib.to_matrix": quatlib.to_matrix,
        "scipy": lambda q: Rotation.from_quat(q, scalar_first=True).as_matrix(),
        "BLAS product, blocks of 4096": blocked(rows_kernel(4096, "blas"), 4096),
        "BLAS product, blocks of 16384": blocked(rows_kernel(16384, "blas"), 16384),
        "rows, buffer, blocks of 4096": blocked(rows_kernel(4096, "buffer"), 4096),
        "(n, 4) layout": natural_layout,
        "Python floats": python_floats,
        "matrix floor": lambda q: np.concatenate([q, q, q[:, :1]], axis=-1),
    }


def main(argv):
    sizes = [10, 100, 1_000, 10_000, 100_000, 200_000, 1_000_000]
    if "--sizes" in argv:
        sizes = [int(float(s)) for s in argv[argv.index("--sizes") + 1].split(",")]
    rounds = int(argv[argv.index("--rounds") + 1]) if "--rounds" in argv else 7
    functions = variants()
    rng = np.random.default_rng(0)
    print(f"microseconds per call, best of {rounds} rounds (the variants take turns)")
    for n in sizes:
        q = quatlib.normalize(rng.normal(size=(n, 4)))
        expected = quatlib.to_matrix(q)
        chosen = {k: f for k, f in functions.items() if not (k == "Python floats" and n > 10_000)}
        calls = {}
        for name, f in chosen.items():
            got = f(q)
            if name not in ("scipy", "matrix floor"):
                assert np.array_equal(got, expected), name
            start = time.perf_counter()
            f(q)
            calls[name] = max(1, int(0.02 / max(time.perf_counter() - start, 1e-7)))
        best = dict.fromkeys(chosen, np.inf)
        for _ in range(rounds):
            for name, f in chosen.items():
                start = time.perf_counter()
                for _ in range(calls[name]):
                    f(q)
                best[name] = min(best[name], (time.perf_counter() - start) / calls[name])
        print(f"N = {n:,}: " + ", ".join(f"{k} {v * 1e6:.4g}" for k, v in best.items()),
              flush=True)


if __name__ == "__main__":
    main(sys.argv[1:])
