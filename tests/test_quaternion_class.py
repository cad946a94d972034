"""Tests of the Quaternion class and its fixed-format repr."""

import numpy as np
import pytest
from numpy.testing import assert_allclose

import quatlib
from quatlib import Quaternion


def test_repr_is_fixed_format():
    assert repr(Quaternion([np.sqrt(0.5), np.sqrt(0.5), 0, 0])) == "0.7071 + 0.7071i + 0j + 0k"
    assert repr(Quaternion([1, -2.5, 0.125, -1e-9])) == "1 - 2.5i + 0.125j + 0k"
    assert repr(Quaternion([-0.0, 0, 0, -1])) == "0 + 0i + 0j - 1k"


def test_repr_of_an_array():
    text = repr(Quaternion(np.eye(4)[:2]))
    assert text.splitlines() == ["Quaternion array of shape (2,):", "  1 + 0i + 0j + 0k",
                                 "  0 + 1i + 0j + 0k"]


def test_operators_call_the_array_functions(rng):
    p, q = rng.normal(size=(2, 4))
    P, Q = Quaternion(p), Quaternion(q)
    assert_allclose((P * Q).array, quatlib.multiply(p, q))
    assert_allclose((~P).array, quatlib.conjugate(p))
    assert_allclose(P.inverse().array, quatlib.inverse(p))
    assert abs(P) == pytest.approx(float(quatlib.norm(p)))
    assert_allclose((P + Q).array, p + q)
    assert_allclose((P - Q).array, p - q)
    assert_allclose((-P).array, -p)
    assert_allclose((2 * P).array, 2 * p)
    assert_allclose((P * 2).array, 2 * p)
    assert_allclose(np.asarray(P), p)


def test_rotation_helpers():
    q = Quaternion.from_axis_angle([0, 0, 1], np.pi / 2)
    assert_allclose(q.rotate([1, 0, 0]), [0, 1, 0], atol=1e-15)
    assert_allclose(q.to_matrix() @ [1, 0, 0], [0, 1, 0], atol=1e-15)
    assert_allclose(q.w, np.sqrt(0.5))
    assert_allclose(q.vector, [0, 0, np.sqrt(0.5)])
    assert q.shape == ()
    assert_allclose(Quaternion([0, 3, 0, 4]).normalized().array, [0, 0.6, 0, 0.8])


def test_array_of_quaternions():
    Q = Quaternion(quatlib.from_axis_angle([1, 0, 0], np.linspace(0, 1, 5)))
    assert Q.shape == (5,)
    assert_allclose(abs(Q), np.ones(5))


def test_equality_and_copy():
    a = np.array([1.0, 0, 0, 0])
    q = Quaternion(a)
    a[0] = 5.0                       # the class keeps its own copy
    assert q == Quaternion([1, 0, 0, 0])
    assert q != Quaternion([0, 1, 0, 0])


def test_bad_shape_is_refused():
    with pytest.raises(ValueError, match=r"shape \(\.\.\., 4\)"):
        Quaternion([1, 2, 3])
