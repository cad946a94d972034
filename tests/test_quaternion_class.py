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


def test_a_real_number_is_the_quaternion_r_0_0_0():
    q = Quaternion([0, 1, 0, 0])
    assert (q + 1) == Quaternion([1, 1, 0, 0])
    assert (1 + q) == Quaternion([1, 1, 0, 0])
    assert (q - 1) == Quaternion([-1, 1, 0, 0])
    assert (1 - q) == Quaternion([1, -1, 0, 0])
    assert (2 * q) == Quaternion([0, 2, 0, 0]) and (q * 2) == Quaternion([0, 2, 0, 0])
    assert (q / 2) == Quaternion([0, 0.5, 0, 0])
    assert (q + np.float64(0.5)) == Quaternion([0.5, 1, 0, 0])


def test_division_is_multiplication_by_the_inverse(rng):
    p, q = rng.normal(size=(2, 4))
    P, Q = Quaternion(p), Quaternion(q)
    assert_allclose((P / Q).array, quatlib.multiply(p, quatlib.inverse(q)))
    assert_allclose((2 / Q).array, 2 * quatlib.inverse(q))
    assert_allclose(((P / Q) * Q).array, p, atol=1e-12)
    with pytest.raises(ValueError, match="zero norm"):
        P / Quaternion([0, 0, 0, 0])
    with pytest.raises(ZeroDivisionError):
        P / 0


def test_power_operator(rng):
    q = quatlib.normalize(rng.normal(size=4))
    Q = Quaternion(q)
    assert_allclose((Q ** 2).array, quatlib.multiply(q, q), atol=1e-12)
    assert_allclose((Q ** 0.5).array, quatlib.power(q, 0.5))
    assert (Q ** 0) == Quaternion([1, 0, 0, 0])


@pytest.mark.parametrize("other", [np.array([1.0, 0, 0, 0]), [1.0, 0, 0, 0], "1", None, True, 1j])
def test_arithmetic_with_anything_but_a_quaternion_or_a_real_number_is_a_type_error(other):
    q = Quaternion([0, 1, 0, 0])
    for operation in (lambda: q * other, lambda: other * q, lambda: q + other,
                      lambda: other + q, lambda: q - other, lambda: other - q,
                      lambda: q / other, lambda: q ** other):
        with pytest.raises(TypeError):
            operation()


def test_a_numpy_array_times_a_quaternion_is_not_elementwise():
    with pytest.raises(TypeError):
        np.array([1.0, 2.0, 3.0, 4.0]) * Quaternion([0, 1, 0, 0])


@pytest.mark.parametrize("bad", [np.nan, np.inf])
def test_arithmetic_with_a_non_finite_real_is_refused(bad):
    with pytest.raises(ValueError):
        Quaternion([0, 1, 0, 0]) + bad
    with pytest.raises(ValueError):
        Quaternion([0, 1, 0, 0]) * bad


def test_array_copy_is_honoured():
    q = Quaternion([1.0, 2.0, 3.0, 4.0])
    copied = np.array(q, copy=True)
    assert not np.shares_memory(copied, q.array)
    copied[0] = 10.0
    assert q == Quaternion([1.0, 2.0, 3.0, 4.0])
    assert np.array(q, dtype=np.float32).dtype == np.float32


@pytest.mark.parametrize("view", [np.asarray, lambda q: np.array(q, copy=None),
                                  lambda q: np.array(q, copy=False),
                                  lambda q: q.w, lambda q: q.vector])
def test_views_of_a_quaternion_are_read_only_or_copies(view):
    q = Quaternion([[1.0, 2.0, 3.0, 4.0], [0.5, 0.5, 0.5, 0.5]])
    array = view(q)
    if np.shares_memory(array, q.array):
        assert not array.flags.writeable
        with pytest.raises(ValueError, match="read-only"):
            array[..., 0] = 10.0
    else:
        array[..., 0] = 10.0
    assert q == Quaternion([[1.0, 2.0, 3.0, 4.0], [0.5, 0.5, 0.5, 0.5]])
    # and the operators still work on the object
    assert (q * q).shape == (2,)


def test_np_array_of_a_quaternion_is_a_writable_copy():
    q = Quaternion([1.0, 2.0, 3.0, 4.0])
    copied = np.array(q)
    copied[1] = -7.0
    assert copied.flags.writeable and q == Quaternion([1.0, 2.0, 3.0, 4.0])


def test_quaternion_arrays_that_do_not_broadcast_say_so():
    a, b = Quaternion(np.ones((2, 4))), Quaternion(np.ones((3, 4)))
    for operation in (lambda: a + b, lambda: a - b, lambda: a * b, lambda: a / b):
        with pytest.raises(ValueError, match=r"shape \(2, 4\).*shape \(3, 4\) do not broadcast"):
            operation()
