"""Benchmark quatlib against scipy's Rotation, rowan and numpy-quaternion (`make bench`).

Every path starts from plain float64 arrays and ends in plain float64 arrays, as a user's code
would: conversions into a library's own types (scipy's ``Rotation.from_quat(...,
scalar_first=True)``, numpy-quaternion's ``as_quat_array``) are part of its time. Every shared
operation is timed at each size in SIZES; size 1 is a single call on one quaternion (shape (4,),
a (3, 3) matrix, a scalar t), the way a user writes it. Each time is the best of REPEATS
rounds in which the libraries take turns, a round calling each as many times as fill about
20 ms (once for large inputs). "floor"
is np.add of two (N, 4) arrays: about the cheapest thing numpy can do with that much memory;
quatlib's multiple of it says how far each operation is from being purely memory-bound.
"matrix floor" is the memory floor of to_matrix: one numpy call that reads the 4 numbers of
each quaternion and writes 9 into a new (N, 9) array (np.concatenate([q, q, q[:, :1]])),
which any to_matrix that returns a new array must at least do.

A ratio peer / quatlib above 1 means quatlib is faster. The run ends with the ratios of every
operation at every size, and lists any (operation, size, peer) where quatlib is slower.

Usage: python benchmarks/bench.py [--sizes 1,1e3,...] [--ops to_matrix,...] [--json FILE]
       [--markdown]
       python benchmarks/bench.py --spread FILE [FILE ...]   (min and max ratios over runs)
"""

import json
import platform
import random
import sys
import time

import numpy as np

import quatlib

SIZES = [1, 10, 100, 1_000, 10_000, 100_000, 200_000, 1_000_000]
REPEATS = 7
KEYS = 64
REPEAT_SECONDS = 0.02
#: A peer whose single call takes longer than this at some size is not timed at larger sizes.
SLOW_CALL_SECONDS = 2.0
#: The peers quatlib must beat on every shared operation at every size.
REQUIRED = ("scipy", "rowan")


def best_times(functions, data):
    """{library: best time per call in ms} over REPEATS rounds. The libraries take turns within
    each round, so that a burst of load from elsewhere on the machine hits them alike, in an
    order shuffled from round to round; a round calls each one as many times as fill about
    REPEAT_SECONDS (once for large inputs)."""
    calls = {}
    for name, function in functions.items():
        start = time.perf_counter()
        function(data)
        calls[name] = max(1, int(REPEAT_SECONDS / max(time.perf_counter() - start, 1e-7)))
    best = dict.fromkeys(functions, np.inf)
    order = random.Random(0)
    for _ in range(REPEATS):
        # Shuffled, so that which library runs right after which (and inherits the state it
        # leaves in the memory allocator and the caches) changes from round to round.
        names = list(functions)
        order.shuffle(names)
        for name in names:
            function = functions[name]
            start = time.perf_counter()
            for _ in range(calls[name]):
                function(data)
            best[name] = min(best[name], (time.perf_counter() - start) / calls[name])
    return {name: 1e3 * seconds for name, seconds in best.items()}


def inputs(n, rng):
    """The arguments at size n; n = 1 gives single elements without a batch axis."""
    shape = () if n == 1 else (n,)
    p = quatlib.normalize(rng.normal(size=shape + (4,)))
    q = quatlib.normalize(rng.normal(size=shape + (4,)))
    pure = np.concatenate([np.zeros(shape + (1,)), 0.5 * rng.normal(size=shape + (3,))], axis=-1)
    return {
        "p": p, "q": q,
        "v": rng.normal(size=shape + (3,)),
        "m": quatlib.to_matrix(q),
        "t": rng.uniform(0, 1, size=shape),
        "pure": pure,
        "keys": quatlib.align_signs(quatlib.normalize(rng.normal(size=(KEYS, 4)))),
        "s": np.sort(rng.uniform(0, KEYS - 1, size=(n,))).reshape(shape),
        "floor": rng.normal(size=(n, 4)),
    }


FLOORS = {
    "floor": lambda d: np.add(d["floor"], d["floor"]),
    "matrix floor": lambda d: np.concatenate([d["q"], d["q"], d["q"][..., :1]], axis=-1),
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
        # Not the same curve as scipy's RotationSpline (C2, cubic in rotation vectors), the
        # same job: a smooth path through every key
        "rotation spline (64 keys)": lambda d: quatlib.splines.catmull_rom(d["keys"], d["s"]),
    }


def scipy_ops():
    from scipy.spatial.transform import Rotation, RotationSpline, Slerp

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
        "rotation spline (64 keys)": lambda d: RotationSpline(np.arange(KEYS), R(d["keys"]))(
            d["s"]).as_quat(scalar_first=True),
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


def peers():
    found, versions = {}, {}
    for name, build, module in [("scipy", scipy_ops, "scipy"), ("rowan", rowan_ops, "rowan"),
                                ("numpy-quaternion", numpy_quaternion_ops, "quaternion")]:
        try:
            found[name] = build()
            versions[name] = __import__(module).__version__
        except ImportError:
            print(f"({name} not installed: skipped; `make bench` installs it)", file=sys.stderr)
    return found, versions


def measure(sizes, ops=None):
    """{size: {"floor": ms, "matrix floor": ms, op: {library: ms}}}, timing every library on
    every operation (or on `ops` only)."""
    others, versions = peers()
    libraries = {"quatlib": quatlib_ops(), **others}
    results, too_slow = {}, set()
    for n in sizes:
        data = inputs(n, np.random.default_rng(0))
        row = best_times(FLOORS, data)
        for op in libraries["quatlib"]:
            if ops is not None and op not in ops:
                continue
            functions = {library: ops[op] for library, ops in libraries.items()
                         if op in ops and (library, op) not in too_slow}
            row[op] = best_times(functions, data)
            too_slow |= {(library, op) for library, ms in row[op].items()
                         if ms > 1e3 * SLOW_CALL_SECONDS}
            print(f"  N = {n:>9,}  {op}: " + ", ".join(
                f"{lib} {ms:.4g} ms" for lib, ms in row[op].items()), file=sys.stderr)
        results[n] = row
    return {"machine": machine(), "versions": versions, "date": time.strftime("%Y-%m-%d"),
            "results": results}


def ratios(row, op):
    return {lib: ms / row[op]["quatlib"] for lib, ms in row[op].items() if lib != "quatlib"}


def table(header, rows, markdown):
    if markdown:
        lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
        lines += ["| " + " | ".join(row) + " |" for row in rows]
    else:
        widths = [max(len(r[i]) for r in rows + [header]) for i in range(len(header))]
        lines = ["  ".join(c.rjust(w) if i else c.ljust(w)
                           for i, (c, w) in enumerate(zip(row, widths))) for row in [header] + rows]
    return "\n".join(lines)


def report(run, markdown=False):
    results = {int(n): row for n, row in run["results"].items()}
    libraries = ["scipy", "rowan", "numpy-quaternion"]
    libraries = [lib for lib in libraries if any(lib in row[op] for row in results.values()
                                                 for op in row if op not in FLOORS)]
    print(f"machine: {run['machine']}")
    print("peers: " + ", ".join(f"{k} {v}" for k, v in run["versions"].items()))
    print(f"best of {REPEATS} repeats; a ratio above 1 means quatlib is faster.\n")
    for n, row in results.items():
        print(f"N = {n:,}" + (" (one call on a single quaternion)" if n == 1 else "")
              + f"; floor (np.add of two (N, 4) arrays) = {row['floor']:.3g} ms"
              + f"; matrix floor = {row['matrix floor']:.3g} ms")
        header = ["operation", "quatlib ms", "x floor"] + [f"{lib} ms" for lib in libraries] + \
                 [f"{lib} / quatlib" for lib in libraries]
        rows = []
        for op, times in row.items():
            if op in FLOORS:
                continue
            r = ratios(row, op)
            rows.append([op, f"{times['quatlib']:.4g}", f"{times['quatlib'] / row['floor']:.0f}"]
                        + [f"{times[lib]:.4g}" if lib in times else "n/a" for lib in libraries]
                        + [f"{r[lib]:.2f}" if lib in r else "n/a" for lib in libraries])
        print(table(header, rows, markdown) + "\n")
    print_ratio_summary([run], markdown)


def print_ratio_summary(runs, markdown=False):
    """Ratios vs the REQUIRED peers, operation x size; with several runs, min-max over them."""
    sizes = sorted({int(n) for run in runs for n in run["results"]})
    ops = [op for op in runs[0]["results"][next(iter(runs[0]["results"]))] if op not in FLOORS]
    slower = []
    for peer in REQUIRED:
        rows = []
        for op in ops:
            cells = []
            for n in sizes:
                values = [ratios(run["results"][n if n in run["results"] else str(n)], op)
                          .get(peer) for run in runs]
                values = [v for v in values if v is not None]
                if not values:
                    cells.append("n/a")
                    continue
                low, high = min(values), max(values)
                cells.append(f"{low:.2f}" if len(values) == 1 else f"{low:.2f}-{high:.2f}")
                if low < 1:
                    slower.append(f"{op} at N = {n:,} vs {peer}: {low:.2f}")
            if any(c != "n/a" for c in cells):
                rows.append([op] + cells)
        title = f"{peer} / quatlib" + (f", min-max over {len(runs)} runs" if len(runs) > 1 else "")
        print(title)
        print(table(["operation"] + [f"N = {n:,}" for n in sizes], rows, markdown) + "\n")
    print("quatlib slower than scipy or rowan: " + ("; ".join(slower) if slower else "nowhere"))
    if "to_matrix" in ops:
        print_to_matrix_spread(runs, sizes, markdown)


def print_to_matrix_spread(runs, sizes, markdown=False):
    """to_matrix's times (best and worst of the runs' best-of-REPEATS) against scipy and the
    matrix floor, and quatlib / matrix floor."""
    def cell(values, unit=1e3):
        low, high = min(values), max(values)
        return f"{low * unit:.3g}" if len(values) == 1 else f"{low * unit:.3g}-{high * unit:.3g}"

    rows = []
    for n in sizes:
        got = [run["results"][n if n in run["results"] else str(n)] for run in runs]
        ours = [r["to_matrix"]["quatlib"] for r in got]
        theirs = [r["to_matrix"]["scipy"] for r in got if "scipy" in r["to_matrix"]]
        floor = [r["matrix floor"] for r in got]
        rows.append([f"{n:,}", cell(ours), cell(theirs) if theirs else "n/a", cell(floor),
                     cell([r["to_matrix"]["quatlib"] / r["matrix floor"] for r in got], 1)])
    print(f"\nto_matrix, microseconds per call (lowest-highest over {len(runs)} runs)")
    print(table(["N", "quatlib us", "scipy us", "matrix floor us", "quatlib / floor"], rows,
                markdown))


def main(argv):
    if "--spread" in argv:
        files = [a for a in argv[argv.index("--spread") + 1:] if not a.startswith("--")]
        runs = []
        for name in files:
            with open(name) as f:
                runs.append(json.load(f))
        print(f"{len(runs)} runs on {runs[0]['machine']}; peers "
              + ", ".join(f"{k} {v}" for k, v in runs[0]["versions"].items()) + "\n")
        print_ratio_summary(runs, "--markdown" in argv)
        return
    sizes = SIZES
    if "--sizes" in argv:
        sizes = [int(float(s)) for s in argv[argv.index("--sizes") + 1].split(",")]
    ops = None
    if "--ops" in argv:
        ops = argv[argv.index("--ops") + 1].split(",")
    run = measure(sizes, ops)
    if "--json" in argv:
        with open(argv[argv.index("--json") + 1], "w") as f:
            json.dump(run, f, indent=1)
    report(run, markdown="--markdown" in argv)


if __name__ == "__main__":
    main(sys.argv[1:])
