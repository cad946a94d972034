"""Tests of quatlib.algebra: Hamilton's rules, the product, conjugate, inverse, norm, exp, log."""

import numpy as np
import pytest
from hypothesis import given
from numpy.testing import assert_allclose

import quatlib
from conftest import unit_quaternions, random_unit_quaternions

ONE, I, J, K = np.eye(4)


@pytest.mark.parametrize("a, b, product", [
    (I, I, -ONE), (J, J, -ONE), (K, K, -ONE),
    (I, J, K), (J, K, I), (K, I, J),
    (J, I, -K), (K, J, -I), (I, K, -J),
])
def test_hamilton_rules(a, b, product):
    assert_allclose(quatlib.multiply(a, b), product)


def test_ijk_is_minus_one():
    assert_allclose(quatlib.multiply(quatlib.multiply(I, J), K), -ONE)


def test_product_matches_scalar_vector_form(rng):
    p, q = rng.normal(size=(2, 100, 4))
    s, v, s_, v_ = p[:, 0], p[:, 1:], q[:, 0], q[:, 1:]
    expected_scalar = s * s_ - np.sum(v * v_, axis=1)
    expected_vector = s[:, None] * v_ + s_[:, None] * v + np.cross(v, v_)
    product = quatlib.multiply(p, q)
    assert_allclose(product[:, 0], expected_scalar, atol=1e-12)
    assert_allclose(product[:, 1:], expected_vector, atol=1e-12)


def test_multiply_broadcasts_and_keeps_inputs(rng):
    p = rng.normal(size=(5, 1, 4))
    q = rng.normal(size=(3, 4))
    p_copy, q_copy = p.copy(), q.copy()
    product = quatlib.multiply(p, q)
    assert product.shape == (5, 3, 4)
    assert_allclose(product[2, 1], quatlib.multiply(p[2, 0], q[1]))
    assert np.array_equal(p, p_copy) and np.array_equal(q, q_copy)


def test_multiply_accepts_lists_and_returns_float64():
    out = quatlib.multiply([1, 0, 0, 0], [0, 1, 0, 0])
    assert out.dtype == np.float64 and isinstance(out, np.ndarray)


@given(unit_quaternions(), unit_quaternions(), unit_quaternions())
def test_product_is_associative(p, q, r):
    left = quatlib.multiply(quatlib.multiply(p, q), r)
    right = quatlib.multiply(p, quatlib.multiply(q, r))
    assert_allclose(left, right, atol=1e-12)


def test_norm_of_product_is_product_of_norms(rng):
    p, q = rng.normal(size=(2, 1000, 4)) * 3
    assert_allclose(quatlib.norm(quatlib.multiply(p, q)), quatlib.norm(p) * quatlib.norm(q))


@given(unit_quaternions(), unit_quaternions())
def test_unit_times_unit_is_unit(p, q):
    assert abs(quatlib.norm(quatlib.multiply(p, q)) - 1.0) < 1e-12


@given(unit_quaternions(), unit_quaternions())
def test_conjugate_of_product_reverses_order(p, q):
    assert_allclose(quatlib.conjugate(quatlib.multiply(p, q)),
                    quatlib.multiply(quatlib.conjugate(q), quatlib.conjugate(p)), atol=1e-12)


def test_inverse_times_q_is_identity(rng):
    q = rng.normal(size=(100, 4)) * 5
    assert_allclose(quatlib.multiply(q, quatlib.inverse(q)), np.tile(ONE, (100, 1)), atol=1e-12)
    assert_allclose(quatlib.multiply(quatlib.inverse(q), q), np.tile(ONE, (100, 1)), atol=1e-12)


def test_inverse_of_unit_is_conjugate(rng):
    q = random_unit_quaternions(rng, 100)
    assert_allclose(quatlib.inverse(q), quatlib.conjugate(q), atol=1e-15)


def test_normalize_and_dot(rng):
    q = rng.normal(size=(50, 4))
    assert_allclose(quatlib.norm(quatlib.normalize(q)), 1.0)
    assert_allclose(quatlib.dot(q, q), quatlib.norm(q) ** 2)
    assert quatlib.dot(rng.normal(size=(3, 1, 4)), rng.normal(size=(2, 4))).shape == (3, 2)


def test_exp_and_log_of_identity():
    assert_allclose(quatlib.exp(np.zeros(4)), ONE)
    assert_allclose(quatlib.log(ONE), np.zeros(4))
    assert np.all(np.isfinite(quatlib.log(ONE)))


def test_log_of_tiny_rotation_has_no_nan():
    q = quatlib.from_axis_angle([0, 1, 0], 1e-300)
    out = quatlib.log(q)
    assert np.all(np.isfinite(out))
    assert_allclose(quatlib.exp(out), q, atol=1e-15)


def test_log_of_a_rotation_is_half_angle_times_axis():
    axis = np.array([2.0, -1.0, 2.0]) / 3.0
    q = quatlib.from_axis_angle(axis, 1.2)
    assert_allclose(quatlib.log(q), np.concatenate([[0.0], 0.6 * axis]), atol=1e-15)


def test_log_of_minus_one_is_a_half_turn():
    out = quatlib.log(-ONE)
    assert_allclose(quatlib.exp(out), -ONE, atol=1e-15)
    assert abs(np.linalg.norm(out[1:]) - np.pi) < 1e-15


@given(unit_quaternions())
def test_exp_inverts_log(q):
    assert_allclose(quatlib.exp(quatlib.log(q)), q, atol=1e-12)


def test_exp_log_round_trip_for_non_unit(rng):
    q = rng.normal(size=(100, 4)) * 4
    assert_allclose(quatlib.exp(quatlib.log(q)), q, rtol=1e-12, atol=1e-12)


def test_log_exp_round_trip_within_principal_range(rng):
    # exp(log) is the identity; log(exp(v)) = v for vector parts of length below pi.
    v = rng.normal(size=(100, 3))
    v *= (rng.uniform(0, np.pi - 1e-3, size=100) / np.linalg.norm(v, axis=1))[:, None]
    pure = np.concatenate([rng.normal(size=(100, 1)), v], axis=1)
    assert_allclose(quatlib.log(quatlib.exp(pure)), pure, atol=1e-12)


def test_power_scales_the_angle():
    axis = np.array([0.6, 0.0, 0.8])
    q = quatlib.from_axis_angle(axis, 1.0)
    t = np.array([0.0, 0.25, 1.0, 2.5])
    assert_allclose(quatlib.power(q, t), quatlib.from_axis_angle(axis, t), atol=1e-15)


def test_power_matches_repeated_multiplication(rng):
    q = random_unit_quaternions(rng, 10)
    cube = quatlib.multiply(q, quatlib.multiply(q, q))
    assert_allclose(quatlib.power(q, 3), cube, atol=1e-12)


def test_log_of_a_half_turn_with_a_tiny_vector_part():
    # |v| = 3.5e-162: squaring it underflows to a subnormal with few significant bits.
    q = np.array([-1.0, 0.0, 0.0, 3.534293e-162])
    assert_allclose(quatlib.exp(quatlib.log(q)), q, atol=1e-15)
    assert_allclose(quatlib.log(q), [0, 0, 0, np.pi])
