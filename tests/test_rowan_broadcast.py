"""rowan's broadcasting tests (tests/test_rotate.py and tests/test_multiply.py,
``TestRotate.test_broadcast`` and ``TestMultiply.test_broadcast``), redone against quatlib
through a thin adapter with rowan's names, and the same check for the other operations the two
libraries share.

rowan's own test asserts, for q of shape (8, 1, 4) and v of shape (1, 5, 3), that
``rotate(q, v)[i, j] == rotate(q[i, 0], v[0, j])`` exactly (np.all of ==), not to a
tolerance; so do these. Its data file is not copied: the quaternions and vectors here are random.
"""

import types

import numpy as np
import pytest

import quatlib

# rowan's names and signatures, mapped onto quatlib (both are scalar-first and Hamilton).
rowan_like = types.SimpleNamespace(
    rotate=quatlib.rotate,
    multiply=quatlib.multiply,
    divide=lambda qi, qj: quatlib.multiply(qi, quatlib.inverse(qj)),
    conjugate=quatlib.conjugate,
    inverse=quatlib.inverse,
    normalize=quatlib.normalize,
    norm=quatlib.norm,
    exp=quatlib.exp,
    log=quatlib.log,
    power=quatlib.power,
    to_matrix=quatlib.to_matrix,
    from_matrix=lambda mat, require_orthogonal=True: quatlib.from_matrix(mat),
    to_axis_angle=quatlib.to_axis_angle,
    from_axis_angle=quatlib.from_axis_angle,
    interpolate=types.SimpleNamespace(
        slerp=lambda q0, q1, t, ensure_shortest=True: quatlib.slerp(q0, q1, t,
                                                                     shortest=ensure_shortest)),
    geometry=types.SimpleNamespace(angle=lambda p, q: quatlib.angle_between(p, q)),
)

one = np.array([1.0, 0.0, 0.0, 0.0])
zero = np.zeros(4)
zero_vector = np.zeros(3)


@pytest.fixture
def input1():
    """Unit quaternions, as in rowan's test_arrays.npz (which holds 100 of them)."""
    q = np.random.default_rng(418).normal(size=(100, 4))
    return q / np.linalg.norm(q, axis=-1, keepdims=True)


@pytest.fixture
def vector_inputs():
    return np.random.default_rng(419).normal(size=(100, 3))


def test_rotate_broadcast(input1, vector_inputs):
    """rowan's TestRotate.test_broadcast, line for line."""
    shape = (45, 3, 13, 4)
    many_ones = np.zeros(shape)
    many_ones[..., 0] = 1
    output = rowan_like.rotate(many_ones, zero_vector)
    assert output.shape == (45, 3, 13, 3)

    with pytest.raises(ValueError):
        rowan_like.rotate(many_ones, np.repeat(zero_vector[np.newaxis, :], 2, axis=0))

    ones_quat = np.zeros((1, 1, 3, 8, 1, 4))
    ones_quat[..., 0] = 1
    zeros_vec = np.zeros((3, 5, 1, 1, 9, 3))
    assert rowan_like.rotate(ones_quat, zeros_vec).shape == (3, 5, 3, 8, 9, 3)

    num_first, num_second = 8, 5
    i1 = input1[:num_first, np.newaxis, :]
    i2 = vector_inputs[np.newaxis, :num_second, :]
    output = rowan_like.rotate(i1, i2)
    for i in range(num_first):
        for j in range(num_second):
            single_rot = rowan_like.rotate(i1[i, 0, :], i2[0, j, :])
            assert np.all(output[i, j, :] == single_rot)


def test_multiply_broadcast(input1):
    """rowan's TestMultiply.test_broadcast, line for line."""
    many_zeros = np.zeros((45, 3, 13, 4))
    assert rowan_like.multiply(many_zeros, zero).shape == (45, 3, 13, 4)
    with pytest.raises(ValueError):
        rowan_like.multiply(many_zeros, np.repeat(zero[np.newaxis, :], 2, axis=0))
    zeros_a = np.zeros((1, 1, 3, 8, 1, 4))
    zeros_b = np.zeros((3, 5, 1, 1, 9, 4))
    assert rowan_like.multiply(zeros_a, zeros_b).shape == (3, 5, 3, 8, 9, 4)

    num_first, num_second = 2, 5
    i1 = input1[:num_first, np.newaxis, :]
    i2 = input1[np.newaxis, :num_second, :]
    product = rowan_like.multiply(i1, i2)
    for i in range(num_first):
        for j in range(num_second):
            assert np.all(product[i, j, :] == rowan_like.multiply(i1[i, 0, :], i2[0, j, :]))


def _outer(n, m, draw):
    return draw(n)[:, np.newaxis], draw(m)[np.newaxis, :]


BINARY = {
    "divide": lambda a, b: rowan_like.divide(a, b),
    "slerp": lambda a, b: rowan_like.interpolate.slerp(a, b, 0.3),
    "slerp long": lambda a, b: rowan_like.interpolate.slerp(a, b, 1.4, ensure_shortest=False),
    "angle": lambda a, b: rowan_like.geometry.angle(a, b),
    "power": lambda a, b: rowan_like.power(a, b[..., 0] + 1.5),
}


@pytest.mark.parametrize("name", sorted(BINARY))
def test_the_other_binary_operations_broadcast_element_by_element(name, input1):
    """The same check as rowan's for rotate, for the other shared two-argument operations:
    (8, 1, 4) against (1, 5, 4), and each element against its own single call."""
    operation = BINARY[name]
    i1, i2 = input1[:8, np.newaxis, :], input1[np.newaxis, 10:15, :]
    output = operation(i1, i2)
    assert output.shape[:2] == (8, 5)
    for i in range(8):
        for j in range(5):
            assert np.all(output[i, j] == operation(i1[i, 0], i2[0, j]))


UNARY = ["conjugate", "inverse", "normalize", "norm", "exp", "log", "to_matrix",
         "to_axis_angle"]


@pytest.mark.parametrize("name", UNARY)
def test_the_unary_operations_give_each_element_its_single_answer(name, input1):
    operation = getattr(rowan_like, name)
    q = (input1[:40] * np.linspace(0.5, 2.0, 40)[:, np.newaxis]).reshape(8, 5, 4)
    q = np.broadcast_to(q[:, np.newaxis], (8, 3, 5, 4))           # a broadcast view too
    output = operation(q)
    for index in np.ndindex(8, 3, 5):
        single = operation(q[index])
        for got, alone in zip(output if isinstance(output, tuple) else (output,),
                              single if isinstance(single, tuple) else (single,)):
            assert np.all(got[index] == alone)


def test_from_matrix_and_from_axis_angle_broadcast(input1):
    matrices = rowan_like.to_matrix(input1[:40]).reshape(8, 5, 3, 3)
    out = rowan_like.from_matrix(matrices)
    axes, angles = input1[:8, np.newaxis, 1:], np.linspace(-3, 3, 5)[np.newaxis, :]
    turned = rowan_like.from_axis_angle(axes, angles)
    for i in range(8):
        for j in range(5):
            assert np.all(out[i, j] == rowan_like.from_matrix(matrices[i, j]))
            assert np.all(turned[i, j] == rowan_like.from_axis_angle(axes[i, 0], angles[0, j]))


def test_the_adapter_agrees_with_rowan_where_rowan_is_installed(input1, vector_inputs):
    """With the bench extra installed, rowan itself is the oracle for the adapter's results."""
    import rowan                                    # in the test extra: the oracle always runs
    q, v = input1[:8, np.newaxis, :], vector_inputs[np.newaxis, :5, :]
    np.testing.assert_allclose(rowan_like.rotate(q, v), rowan.rotate(q, v), atol=1e-14)
    p = input1[np.newaxis, 20:25, :]
    np.testing.assert_allclose(rowan_like.multiply(q, p), rowan.multiply(q, p), atol=1e-15)
    np.testing.assert_allclose(rowan_like.to_matrix(input1), rowan.to_matrix(input1), atol=1e-15)
    a, b = input1[:50], input1[50:]            # rowan's slerp does not broadcast (8, 1) with (1, 5)
    np.testing.assert_allclose(rowan_like.interpolate.slerp(a, b, 0.3),
                               rowan.interpolate.slerp(a, b, 0.3), atol=1e-14)
