"""One answer whatever the batch: every element of a result has the same bits whether it is
computed alone, in a batch, through broadcasting over any leading axes, in any memory layout,
or in any block of `quatlib._blocks.in_blocks`.

The functions and their arguments are listed in `_bitcases.py`. For random leading shapes
(several axes, some of them broadcast, some batches larger than one block), each argument gets
its own shape that broadcasts to the common one, and a random layout (C order, Fortran order,
or a strided view). The whole result must equal, bit for bit, the result of the same
arguments materialised to the full shape, the result of the flattened batch, and, for a sample
of elements (the first and last, and those on both sides of a block boundary), the function
called on that element alone.
"""

import math

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings, strategies as st

from quatlib._blocks import BLOCK

from _bitcases import CASES


def _as_tuple(result):
    return result if isinstance(result, tuple) else (result,)


def _same_bits(a, b):
    a, b = np.asarray(a), np.asarray(b)
    return a.shape == b.shape and a.dtype == b.dtype and a.tobytes() == b.tobytes()


def _assert_same(result, expected, what):
    for a, b in zip(_as_tuple(result), _as_tuple(expected), strict=True):
        if not _same_bits(a, b):
            a, b = np.asarray(a, float), np.asarray(b, float)
            difference = np.max(np.abs(a - b)) if a.shape == b.shape else "shapes differ"
            raise AssertionError(f"{what}: not the same bits (largest difference {difference}, "
                                 f"shapes {a.shape} and {b.shape})")


def _laid_out(array, layout):
    """The same values in another memory layout: C order, Fortran order or a strided view."""
    if layout == "C":
        return np.array(array, order="C")
    if layout == "F":
        return np.array(array, order="F")
    wide = np.zeros(array.shape[:-1] + (2 * array.shape[-1],)) if array.ndim else None
    if wide is None:
        return array
    wide[..., ::2] = array
    return wide[..., ::2]


@st.composite
def configurations(draw):
    """(leading shape, [per-argument leading shape], [per-argument layout], seed)."""
    ndim = draw(st.integers(0, 3))
    leading = [draw(st.integers(1, 5)) for _ in range(ndim)]
    if ndim and draw(st.booleans()):
        # cross the block boundary: more than BLOCK elements along the first axis's blocks
        rest = math.prod(leading[1:])
        leading[0] = BLOCK // rest + draw(st.integers(1, 3))
    leading = tuple(leading)
    return leading, draw(st.integers(0, 2 ** 32 - 1))


def _argument_shapes(draw_bool, leading, count):
    """A leading shape per argument that broadcasts to `leading`: some axes set to 1, some
    leading axes dropped. The first argument keeps the full shape, so the result has it."""
    shapes = [leading]
    for _ in range(count - 1):
        shape = [1 if draw_bool() else n for n in leading]
        drop = 0
        while drop < len(shape) and shape[drop] == 1 and draw_bool():
            drop += 1
        shapes.append(tuple(shape[drop:]))
    return shapes


def _element(array, core_ndim, index):
    """array's element at `index` of the broadcast leading shape."""
    leading = array.shape[:array.ndim - core_ndim]
    own = index[len(index) - len(leading):] if leading else ()
    return array[tuple(i if n > 1 else 0 for i, n in zip(own, leading))]


def _sample_indices(leading, rng):
    if not leading:
        return [()]
    total = math.prod(leading)
    rows = max(1, BLOCK // math.prod(leading[1:]))
    flat = {0, total - 1, int(rng.integers(total))}
    boundary = rows * math.prod(leading[1:])          # first element of the second block
    if boundary < total:
        flat |= {boundary - 1, boundary}
    return [np.unravel_index(i, leading) for i in sorted(flat)]


@pytest.mark.parametrize("name", sorted(CASES))
@settings(max_examples=25, suppress_health_check=[HealthCheck.too_slow])
@given(configuration=configurations())
def test_every_element_has_the_same_bits_alone_and_in_any_batch(name, configuration):
    function, specs = CASES[name]
    leading, seed = configuration
    rng = np.random.default_rng(seed)
    shapes = _argument_shapes(lambda: bool(rng.integers(2)), leading, len(specs))
    order = rng.permutation(len(specs))                # which argument has the full shape
    shapes = [shapes[k] for k in order]
    args = [draw(rng, shape) for (core, draw), shape in zip(specs, shapes)]
    args = [_laid_out(a, ("C", "F", "strided")[rng.integers(3)]) for a in args]
    result = function(*args)

    full = [np.array(np.broadcast_to(a, leading + core), order="C")
            for a, (core, _) in zip(args, specs)]
    _assert_same(result, function(*full), f"{name}: broadcast vs materialised, {shapes}")

    if len(leading) > 1:
        flat = [a.reshape((-1,) + core) for a, (core, _) in zip(full, specs)]
        expected = tuple(r.reshape(leading + r.shape[1:]) for r in _as_tuple(function(*flat)))
        _assert_same(result, expected if isinstance(result, tuple) else expected[0],
                     f"{name}: {leading} vs flattened")

    for index in _sample_indices(leading, rng):
        alone = function(*(_element(a, len(core), index) for a, (core, _) in zip(args, specs)))
        got = tuple(r[index] for r in _as_tuple(result))
        _assert_same(got if isinstance(result, tuple) else got[0], alone,
                     f"{name}: element {index} of {leading} vs alone")


def test_the_cases_cover_every_public_array_function():
    import quatlib
    from quatlib import splines

    covered = {name.split()[0] for name in CASES}
    # no array arguments, one quaternion only, or a class: nothing to broadcast
    exempt = {"identity", "random", "format_quaternion", "Quaternion"}
    public = set(quatlib.__all__) - exempt
    assert public - covered == set()
    assert {"bezier", "catmull_rom", "kochanek_bartels"} <= covered
    assert callable(splines.bezier)


@pytest.mark.parametrize("layout", ["C", "F", "strided"])
def test_to_matrix_has_the_same_bits_across_its_own_block_boundary(layout):
    """to_matrix works in blocks of its own size (MATRIX_BLOCK, larger than BLOCK), and with
    plain floats for a few quaternions: elements on both sides of a block boundary, and at the
    end of the last block, match the single-quaternion answer and the few-quaternion one."""
    from quatlib.matrices import FEW, MATRIX_BLOCK
    import quatlib

    n = 2 * MATRIX_BLOCK + 3
    q = _laid_out(np.random.default_rng(5).normal(size=(n, 4)), layout)
    matrices = quatlib.to_matrix(q)
    for i in (0, MATRIX_BLOCK - 1, MATRIX_BLOCK, 2 * MATRIX_BLOCK, n - 1):
        _assert_same(matrices[i], quatlib.to_matrix(q[i]), f"element {i}")
    _assert_same(matrices[:FEW], quatlib.to_matrix(q[:FEW]), "the first FEW")
    _assert_same(matrices[:FEW + 1], quatlib.to_matrix(q[:FEW + 1]), "the first FEW + 1")
    broadcast = np.broadcast_to(q[:3, np.newaxis], (3, MATRIX_BLOCK, 4))
    _assert_same(quatlib.to_matrix(broadcast)[2, -1], quatlib.to_matrix(q[2]), "broadcast")
