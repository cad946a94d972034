"""Benchmark quatlib against scipy's Rotation, rowan and numpy-quaternion (`make bench`).

Every path starts from plain float64 arrays and ends in plain float64 arrays, as a user's code
would: conversions into a library's own types (scipy's ``Rotation.from_quat(...,
scalar_first=True)``, numpy-quaternion's ``as_quat_array``) are part of its time. Each time is
the best of REPEATS runs on N quaternions. "floor" is np.add of two (N, 4) arrays: about the
cheapest thing numpy can do with that much memory; quatlib's multiple of it says how far each
operation is from being purely memory-bound.

Usage: python benchmarks/bench.py [N] [--markdown]
"""

import platform
import sys
import time

import numpy as np

import quatlib

REPEATS = 7
KEYS = 64


def best_time(function, *args, budget=2.0):
    """Best wall time over up to REPEATS calls (fewer if they exceed `budget` s), in ms."""
    best, spent = np.inf, 0.0
    for _ in range(REPEATS):
        start = time.perf_counter()
        function(*args)
        elapsed = time.perf_counter() - start
        best, spent = min(best, elapsed), spent + elapsed
        if spent > budget:
            break
    return 1e3 * best


def inputs(n, rng):
    p = quatlib.normalize(rng.normal(size=(n, 4)))
    q = quatlib.normalize(rng.normal(size=(n, 4)))
    return {
        "p": p, "q": q,
        "v": rng.normal(size=(n, 3)),
        "m": quatlib.to_matrix(q),
        "t": rng.uniform(0, 1, size=n),
        "pure": np.concatenate([np.zeros((n, 1)), 0.5 * rng.normal(size=(n, 3))], axis=1),
        "keys": quatlib.align_signs(quatlib.normalize(rng.normal(size=(KEYS, 4)))),
        "s": np.sort(rng.uniform(0, KEYS - 1, size=n)),
    }


def quatlib_ops():
    return {
        "multiply": lambda d: quatlib.multiply(d["p"], d["q"]),
        "rotate": lambda d: quatlib.rotate(d["q"], d["v"]),
        "to_matrix": lambda d: quatlib.to_matrix(d["q"]),
        "from_matrix": lambda d: quatlib.from_matrix(d["m"]),
        "slerp": lambda d: quatlib.slerp(d["p"], d["q"], d["t"]),
        "log": lambda d: quatlib.log(d["q"]),
        "exp": lambda d: quatlib.exp(d["pure"]),
        "interpolate slerp (64 keys)": lambda d: quatlib.interpolate(d["keys"], d["s"], "slerp"),
        "interpolate squad (64 keys)": lambda d: quatlib.interpolate(d["keys"], d["s"], "squad"),
    }


def scipy_ops():
    from scipy.spatial.transform import Rotation, Slerp

    def R(x):
        return Rotation.from_quat(x, scalar_first=True)

    def keyed_slerp(d):
        spline = Slerp(np.arange(KEYS), R(d["keys"]))
        return spline(d["s"]).as_quat(scalar_first=True)

    return {
        "multiply": lambda d: (R(d["p"]) * R(d["q"])).as_quat(scalar_first=True),
        "rotate": lambda d: R(d["q"]).apply(d["v"]),
        "to_matrix": lambda d: R(d["q"]).as_matrix(),
        "from_matrix": lambda d: Rotation.from_matrix(d["m"]).as_quat(scalar_first=True),
        "interpolate slerp (64 keys)": keyed_slerp,
    }


def rowan_ops():
    import rowan

    def keyed_slerp(d):
        segment = np.minimum(d["s"].astype(int), KEYS - 2)
        return rowan.interpolate.slerp(d["keys"][segment], d["keys"][segment + 1],
                                       d["s"] - segment)

    return {
        "multiply": lambda d: rowan.multiply(d["p"], d["q"]),
        "rotate": lambda d: rowan.rotate(d["q"], d["v"]),
        "to_matrix": lambda d: rowan.to_matrix(d["q"]),
        "from_matrix": lambda d: rowan.from_matrix(d["m"], require_orthogonal=False),
        "slerp": lambda d: rowan.interpolate.slerp(d["p"], d["q"], d["t"]),
        "log": lambda d: rowan.log(d["q"]),
        "exp": lambda d: rowan.exp(d["pure"]),
        "interpolate slerp (64 keys)": keyed_slerp,
    }


def numpy_quaternion_ops():
    import quaternion as npq

    A, F = npq.as_quat_array, npq.as_float_array

    def rotate(d):
        Q = A(d["q"])
        return npq.as_vector_part(Q * npq.from_vector_part(d["v"]) * Q.conjugate())

    return {
        "multiply": lambda d: F(A(d["p"]) * A(d["q"])),
        "rotate": rotate,
        "to_matrix": lambda d: npq.as_rotation_matrix(A(d["q"])),
        "from_matrix": lambda d: F(npq.from_rotation_matrix(d["m"])),
        "log": lambda d: F(np.log(A(d["q"]))),
        "exp": lambda d: F(np.exp(A(d["pure"]))),
        "interpolate squad (64 keys)":
            lambda d: F(npq.squad(A(d["keys"]), np.arange(KEYS, dtype=float), d["s"])),
    }


def machine():
    import os
    cpu = platform.processor() or platform.machine()
    try:
        for line in open("/proc/cpuinfo"):
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    return (f"{cpu}, {os.cpu_count()} cores; Python {platform.python_version()}, "
            f"numpy {np.__version__}")


def main(n=1_000_000, markdown=False):
    rng = np.random.default_rng(0)
    data = inputs(n, rng)
    floor = best_time(np.add, data["p"], data["q"])
    peers = {}
    versions = {}
    for name, build, module in [("scipy", scipy_ops, "scipy"), ("rowan", rowan_ops, "rowan"),
                                ("numpy-quaternion", numpy_quaternion_ops, "quaternion")]:
        try:
            peers[name] = build()
            versions[name] = __import__(module).__version__
        except ImportError:
            print(f"({name} not installed: skipped; `make bench` installs it)", file=sys.stderr)
    names = list(peers)
    header = ["operation", "quatlib ms", "x floor"] + [f"{p} ms" for p in names] + \
             [f"{p} / quatlib" for p in names]
    rows = []
    for op, function in quatlib_ops().items():
        ours = best_time(function, data)
        print(f"  {op}: quatlib {ours:.1f} ms", file=sys.stderr)
        row = [op, f"{ours:.1f}", f"{ours / floor:.0f}"]
        theirs = []
        for peer in names:
            f = peers[peer].get(op)
            theirs.append(best_time(f, data) if f else None)
        row += [f"{t:.1f}" if t else "n/a" for t in theirs]
        row += [f"{t / ours:.2f}" if t else "n/a" for t in theirs]
        rows.append(row)
    print(f"N = {n:,} quaternions; best of {REPEATS}; floor (np.add of two (N, 4) arrays) = "
          f"{floor:.2f} ms")
    print(f"machine: {machine()}")
    print("peers: " + ", ".join(f"{k} {v}" for k, v in versions.items()))
    print("ratio > 1 means quatlib is faster.\n")
    if markdown:
        print("| " + " | ".join(header) + " |")
        print("|" + "---|" * len(header))
        for row in rows:
            print("| " + " | ".join(row) + " |")
    else:
        widths = [max(len(str(r[i])) for r in rows + [header]) for i in range(len(header))]
        for row in [header] + rows:
            print("  ".join(str(c).rjust(w) if i else str(c).ljust(w)
                            for i, (c, w) in enumerate(zip(row, widths))))


if __name__ == "__main__":
    args = [a for a in sys.argv[1:] if not a.startswith("--")]
    main(int(float(args[0])) if args else 1_000_000, markdown="--markdown" in sys.argv)
